"""decomp: demonstrated trajectories read as sequences of movement primitives.

>>> import numpy as np, decomp
>>> t = np.linspace(0.0, 1.0, 50)
>>> r = decomp.decompose(np.column_stack([t, np.zeros_like(t)]))
>>> r.decomposition_points
[0, 49]

``decompose`` reads one ``(n, 2)`` or ``(n, 3)`` array of samples, ``decompose_many`` a list
of them in parallel, ``load_set`` a primitive set by name or RON file. Every solver option of
``decomp decompose`` on the command line is a keyword argument (``align``, ``stop_rule``,
``tolerance``, ``precision``, ``drawing_area``, ``brush``, ``area_floor``, ``noise``,
``anchors``, ``min_rest``, ``timeout``, ``max_iterations``), with the flag's default;
``solver_options()`` lists them, each with its default and help. A value is what the flag takes
or its Python form: ``min_rest=50`` or ``"0.25s"``, ``min_rest=False`` for ``off``,
``timeout=2.5``, ``None`` for the default. Errors raise ``DecompError``, a ``ValueError``.

>>> [o["default"] for o in decomp.solver_options() if o["name"] in ("strategy", "tolerance")]
['refined', '1.25']

``learn`` learns a primitive repertoire from demonstrations, as ``decomp learn`` does; its
``set`` decomposes like any other and its ``ron`` text is a set file:

>>> bumps = [np.column_stack([t, 0.2 * k * np.sin(np.pi * t)]) for k in (-2, -1, 1, 2)]
>>> learned = decomp.learn(bumps * 3, 3, first_readings=[1.0], rounds=2)
>>> len(learned.set), learned.pairing in ("time", "arclength"), "Sampled" in learned.ron
(3, True, True)

``Classifier.train`` learns to recognise labelled demonstrations from their decompositions
alone (the model ``decomp classify`` reads and writes):

>>> strokes = [np.column_stack([t, 0.1 * k * t]) for k in range(3)]
>>> hooks = [np.column_stack([t, 0.3 * np.sin(3.0 * t + 0.1 * k)]) for k in range(3)]
>>> model = decomp.Classifier.train(strokes + hooks, ["line"] * 3 + ["hook"] * 3)
>>> model.predict(np.column_stack([t, 0.3 * np.sin(3.0 * t + 0.15)])).label
'hook'
"""

from typing import Any, Optional, Union

import numpy as np
import numpy.typing as npt

from ._decomp import (
    Classifier,
    DecompError,
    Demonstration,
    Drawing,
    Prediction,
    Repertoire,
    Result,
    Segment,
    Set,
    Stream,
    __version__,
    decompose,
    decompose_many,
    dmp_learn,
    learn,
    load_set,
    read,
    solver_options,
    tabulate,
)


def plot_set(set: Union[Set, str], columns: Optional[int] = None, samples: int = 101) -> Any:
    """Draws a set's primitives as a gallery with matplotlib (an optional dependency), each in
    its chord frame from (0, 0) to (1, 0) and named.

    Parameters
    ----------
    set : Set or str
        The set, or a built-in name or set file.
    columns : int, optional
        Primitives a row (default: up to 8).
    samples : int, default 101
        Points drawn of each primitive.

    Returns
    -------
    matplotlib Figure
    """
    from ._plot import plot_set as draw

    return draw(load_set(set) if isinstance(set, str) else set, columns, samples)


class PrimitiveSet:
    """A primitive set written in Python: subclass it, set ``name``, ``precision`` (the brush
    as a fraction of the drawing area) and ``names``, and define ``eval(index, s)``, which
    returns primitive ``index`` at the normalised times ``s`` (a float64 array in [0, 1]) as a
    ``(len(s), dim)`` array in the chord frame: from (0, 0) at s = 0 to (1, 0) at s = 1.

    It is accepted wherever a set is (``decompose``, ``decompose_many``). Each call tabulates
    it once - ``eval`` runs once per primitive at ``samples`` times, never per sample of a
    decomposition - and validates it like any other set (finite points, ends on the chord);
    ``tabulated()`` gives the table as a ``decomp.Set`` to reuse. An exception raised in
    ``eval`` reaches the caller unchanged.

    >>> import numpy as np
    >>> class Bumps(PrimitiveSet):
    ...     name, precision, names = "bumps", 0.05, ["flat", "bump"]
    ...     def eval(self, index, s):
    ...         return np.column_stack([s, 0.3 * index * np.sin(np.pi * s)])
    >>> Bumps().tabulated().names
    ['flat', 'bump']
    """

    name: str = "python"
    precision: float = 0.05
    names: list[str] = []
    dim: int = 2
    mirror: bool = False
    samples: int = 257

    def eval(self, index: int, s: npt.NDArray[np.float64]) -> npt.ArrayLike:
        """Primitive ``index`` at the normalised times ``s``.

        Parameters
        ----------
        index : int
            The primitive (its place in ``names``).
        s : ndarray of shape (m,)
            Normalised times in [0, 1].

        Returns
        -------
        array_like of shape (m, dim)
            In the chord frame: (0, 0) at s = 0, (1, 0) at s = 1.
        """
        raise NotImplementedError("a PrimitiveSet defines eval(index, s)")

    def tabulated(self) -> Set:
        """The set tabulated once, as a ``decomp.Set``."""
        return tabulate(self)


__all__ = [
    "Classifier",
    "DecompError",
    "Demonstration",
    "Drawing",
    "Prediction",
    "Repertoire",
    "Result",
    "Segment",
    "Set",
    "__version__",
    "decompose",
    "decompose_many",
    "dmp_learn",
    "learn",
    "load_set",
    "read",
    "PrimitiveSet",
    "plot_set",
    "solver_options",
    "tabulate",
]
