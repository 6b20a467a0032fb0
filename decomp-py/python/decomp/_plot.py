"""Results drawn with matplotlib in the colours and marks of the command line's SVG."""

from typing import TYPE_CHECKING, Any, Optional, Sequence

from ._decomp import _STYLE

if TYPE_CHECKING:
    from ._decomp import Result, Set

_PX = 72.0 / 100.0  # matplotlib's points per pixel at 100 dpi


def _axes(ax: Any) -> Any:
    if ax is not None:
        return ax
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("plot needs matplotlib: pip install matplotlib") from e
    _, ax = plt.subplots(figsize=(6.4, 4.8))
    return ax


def plot(results: "Sequence[Result]", ax: Any = None, names: bool = True, title: str = "") -> Any:
    """Draws `results` (one `Result` per stroke) on `ax`: the demonstration in grey, each
    movement in the palette's next colour, a ring at each rest, a dot for a stroke of one
    sample, white dots at the decomposition points; the first two coordinates of 3D and
    joint-space data. Returns the axes."""
    ax = _axes(ax)
    palette = _STYLE["palette"]
    colour = 0
    for r in results:
        demo, rep = r.demonstration, r.reproduction
        if len(demo):
            ax.plot(demo[:, 0], demo[:, 1], color=_STYLE["demonstration"],
                    linewidth=_STYLE["demonstration_width"] * _PX, solid_capstyle="round",
                    solid_joinstyle="round", zorder=1)
        for s in r.segments:
            if s.kind == "rest":
                p = rep[s.start]
                ax.plot([p[0]], [p[1]], marker="o", markersize=14 * _PX, markerfacecolor="none",
                        markeredgecolor=_STYLE["rest"], markeredgewidth=2 * _PX, zorder=3)
                continue
            c = palette[colour % len(palette)]
            colour += 1
            if s.kind == "dot":
                p = rep[0]
                ax.plot([p[0]], [p[1]], marker="o", markersize=8 * _PX, color=c, zorder=3)
                continue
            part = rep[s.start:s.end + 1]
            (line,) = ax.plot(part[:, 0], part[:, 1], color=c,
                              linewidth=_STYLE["segment_width"] * _PX * 1.5,
                              solid_capstyle="round", solid_joinstyle="round", zorder=2)
            line.set_gid(f"segment-{s.primitive}")
            if names:
                mid = rep[(s.start + s.end) // 2]
                ax.annotate(s.primitive, (mid[0], mid[1]), xytext=(4, 4),
                            textcoords="offset points", fontsize=8, color="#3C3C3C")
        if r.samples > 1:
            pts = rep[r.decomposition_points]
            ax.plot(pts[:, 0], pts[:, 1], linestyle="none", marker="o", markersize=6 * _PX,
                    markerfacecolor="white", markeredgecolor="black", markeredgewidth=0.7,
                    zorder=4)
    ax.set_aspect("equal", adjustable="datalim")
    if title:
        ax.set_title(title, fontsize=10, loc="left")
    return ax


def plot_set(set: "Set", columns: Optional[int] = None, samples: int = 101) -> Any:
    """A gallery of a set's primitives with matplotlib: each in its chord frame, from (0, 0) to
    (1, 0), in the palette's colours, named. Returns the figure."""
    import math

    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("plot_set needs matplotlib: pip install matplotlib") from e
    n = len(set)
    columns = columns or min(n, 8)
    rows = math.ceil(n / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(1.6 * columns, 1.4 * rows), squeeze=False)
    palette = _STYLE["palette"]
    for k, ax in enumerate(axes.flat):
        ax.set_axis_off()
        if k >= n:
            continue
        p = set.sample(k, samples)
        ax.plot([0, 1], [0, 0], color=_STYLE["demonstration"], linewidth=1)
        ax.plot(p[:, 0], p[:, 1], color=palette[k % len(palette)],
                linewidth=_STYLE["segment_width"] * _PX * 1.5)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(set.names[k], fontsize=7)
    fig.suptitle(f"{set.name}: {n} primitives", fontsize=9)
    return fig
