"""Python as notebooks use it: many demonstrations with failures in their places, tables,
matplotlib drawings in the SVG's colours, and DMP rollouts."""

import io
import subprocess

import numpy as np
import pytest

import decomp
from test_decomp import FIXTURES, cli, letter


def test_decompose_many_returns_each_failure_in_its_place():
    good = letter()
    items = [good, np.zeros((1, 2)), decomp.read(str(FIXTURES / "uci/b_01.csv")), [[0, 0], [np.nan, 1]]]
    with pytest.raises(decomp.DecompError, match="demonstration 1"):
        decomp.decompose_many(items)
    out = decomp.decompose_many(items, errors="return", jobs=2)
    assert [type(o).__name__ for o in out] == ["Result", "DecompError", "Drawing", "DecompError"]
    assert "demonstration 3" in str(out[3])
    assert out[0].to_json() == decomp.decompose(good).to_json()
    assert out[2].to_json() == decomp.decompose(items[2]).to_json()
    with pytest.raises(decomp.DecompError, match="errors"):
        decomp.decompose_many(items, errors="ignore")


def test_natural_python_values_for_options():
    t = np.linspace(0, 1, 120)
    xy = np.column_stack([t, 0.2 * np.sin(4 * t)])
    for kw in [{"min_rest": 50}, {"min_rest": "0.25s"}, {"min_rest": None}, {"min_rest": False},
               {"timeout": 2.5}, {"align": "time"}, {"tolerance": 1.5}, {"strategy": None}]:
        assert len(decomp.decompose(xy, **kw)) >= 1, kw


def test_to_dataframe_has_the_command_lines_csv_columns_and_values():
    pd = pytest.importorskip("pandas")
    path = FIXTURES / "uci/c_01.csv"
    csv = subprocess.run([cli(), "decompose", str(path), "--format", "csv"], check=True,
                         capture_output=True, text=True).stdout
    r = decomp.decompose(decomp.read(str(path)))
    assert r.to_csv() == csv
    frame = r.to_dataframe()
    expected = pd.read_csv(io.StringIO(csv))
    pd.testing.assert_frame_equal(frame, expected)
    assert list(frame["segment"]) == list(range(1, len(r[0]) + 1))
    assert list(frame["primitive"]) == [s.primitive for s in r[0].segments]
    assert frame["accepted"].dtype == bool
    assert r[0].to_dataframe().equals(frame)


def test_plot_draws_each_movement_in_the_svgs_colour():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    r = decomp.decompose(letter("uci/b_01.csv"), set="minjerk-7")
    ax = r.plot()
    segments = [ln for ln in ax.get_lines() if (ln.get_gid() or "").startswith("segment-")]
    movements = [s for s in r.segments if s.kind == "movement"]
    assert [ln.get_gid() for ln in segments] == [f"segment-{s.primitive}" for s in movements]
    svg = r.svg()
    for line in segments:
        colour = matplotlib.colors.to_hex(line.get_color()).upper()
        assert f'stroke="{colour}"' in svg, colour
    assert len(ax.texts) == len(movements)
    fig, given = plt.subplots()
    assert r.plot(given, names=False) is given and not given.texts
    drawing = decomp.decompose(decomp.read(str(FIXTURES / "uci/a_01.csv")))
    assert drawing.plot().get_title(loc="left").endswith("segments")
    gallery = decomp.plot_set("minjerk-7")
    assert [a.get_title() for a in gallery.axes if a.get_title()] == decomp.load_set("minjerk-7").names
    plt.close("all")


def test_a_dmp_set_rolls_out_from_start_to_goal():
    t = np.linspace(0, 1, 200)
    reach = np.column_stack([t, 0.3 * np.sin(np.pi * t)])
    dmps = decomp.dmp_learn([reach, reach[::-1]], names=["out", "back"])
    times, positions, velocities = dmps.rollout(0, [1.0, 1.0], [3.0, 2.0], 2.0, 0.01, run_for=8.0)
    assert times.shape == (801,) and positions.shape == velocities.shape == (801, 2)
    assert np.allclose(times[200], 2.0) and np.allclose(positions[0], [1.0, 1.0])
    # At the goal when the movement ends, and settled there once the phase has decayed.
    assert np.linalg.norm(positions[200] - [3.0, 2.0]) < 1e-3
    assert np.linalg.norm(positions[-1] - [3.0, 2.0]) < 1e-3 and np.linalg.norm(velocities[-1]) < 1e-3
    # Halfway through the movement it has left the chord as the reach did (to the left of it).
    chord = np.array([2.0, 1.0]) / np.sqrt(5.0)
    mid = positions[100] - [1.0, 1.0]
    assert chord[0] * mid[1] - chord[1] * mid[0] > 0.1
    with pytest.raises(decomp.DecompError, match="DMP set"):
        decomp.load_set("minjerk-7").rollout(0, [0, 0], [1, 0], 1.0)
    with pytest.raises(decomp.DecompError, match="primitive 5"):
        dmps.rollout(5, [0, 0], [1, 0], 1.0)
    with pytest.raises(decomp.DecompError, match="start"):
        dmps.rollout(0, [0, 0, 0], [1, 0], 1.0)


def test_the_walkthrough_runs_and_reads_as_it_says(tmp_path):
    pytest.importorskip("pandas")
    pytest.importorskip("matplotlib")
    import importlib.util

    path = FIXTURES.parents[1] / "decomp-py" / "examples" / "walkthrough.py"
    spec = importlib.util.spec_from_file_location("walkthrough", path)
    assert spec is not None and spec.loader is not None
    walkthrough = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(walkthrough)
    figures = walkthrough.main(tmp_path)
    for name in ["a_01.png", "a_01.svg", "primitives.png", "learned.ron"]:
        assert (tmp_path / name).stat().st_size > 0, name
    assert decomp.Set.from_ron((tmp_path / "learned.ron").read_text()).names
    # What it prints, measured: most held-out letters recognised, and the learned set reads
    # them with fewer segments than minjerk-51.
    assert figures["accuracy"] >= 0.9, figures
    assert figures["segments_learned"] < figures["segments"], figures
