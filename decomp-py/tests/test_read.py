"""Files read in Python as the command line reads them: `decomp.read` and `Demonstration`,
`decompose` of a whole demonstration as a `Drawing` whose JSON is the command line's, and
the whole record on `Result`."""

import json
import pickle
import subprocess

import numpy as np
import pytest

import decomp
from test_decomp import FIXTURES, cli


def cli_json(path, *flags):
    out = subprocess.run(
        [cli(), "decompose", str(path), "--format", "json", *flags], capture_output=True, text=True
    )
    assert out.returncode == 0, out.stderr
    return out.stdout


def keywords(flags):
    """`--set minjerk-7 --time-unit ms` as {"set": "minjerk-7", "time_unit": "ms"}."""
    return {flags[k].lstrip("-").replace("-", "_"): flags[k + 1] for k in range(0, len(flags), 2)}


READ_FLAGS = {"columns", "delimiter", "pen", "time_unit", "format"}


def read_and_decompose(path, flags=()):
    kw = keywords(list(flags))
    read = {k: v for k, v in kw.items() if k in READ_FLAGS}
    solve = {k: v for k, v in kw.items() if k not in READ_FLAGS}
    return decomp.decompose(decomp.read(str(path), **read), **solve)


@pytest.mark.parametrize("folder", ["uci", "pbdlib"])
def test_every_fixture_reads_to_the_command_lines_json(folder):
    files = sorted((FIXTURES / folder).glob("*.csv"))
    files = [f for f in files if not f.name.startswith("_")]
    assert len(files) >= 20
    for path in files[::3]:
        assert read_and_decompose(path).to_json() == cli_json(path), path


def tablet(tmp_path):
    """A tablet export: `;`, CRLF, a byte-order mark, epoch milliseconds, a pen column and two
    strokes split by a pen lift."""
    rows = ["\ufefftimestamp_ms;pen_x;pen_y;pressure"]
    t0 = 1_700_000_000_000
    for k in range(60):
        rows.append(f"{t0 + 5 * k};{k * 0.1:.3f};{np.sin(k / 9):.4f};{0 if 28 <= k <= 31 else 0.6}")
    path = tmp_path / "tablet.csv"
    path.write_bytes(("\r\n".join(rows) + "\r\n").encode())
    return path


def test_a_tablet_export_reads_its_strokes_times_and_notes_as_the_command_line_does(tmp_path):
    path = tablet(tmp_path)
    d = decomp.read(str(path), pen="pressure", columns="x=pen_x,y=pen_y,t=timestamp_ms")
    assert len(d) == 2 and d.dim == 2 and d.label == str(path)
    assert [s.shape for s in d.strokes] == [(28, 2), (28, 2)]
    # Times in seconds, from epoch milliseconds: 5 ms apart.
    assert all(np.allclose(np.diff(t), 0.005, atol=1e-6) for t in d.times)
    assert any("millisecond" in n for n in d.notes), d.notes
    flags = ["--pen", "pressure", "--columns", "x=pen_x,y=pen_y,t=timestamp_ms", "--set", "minjerk-7"]
    drawing = read_and_decompose(path, flags)
    assert isinstance(drawing, decomp.Drawing)
    assert drawing.to_json() == cli_json(path, *flags)
    assert len(drawing) == 2 and [r.times is not None for r in drawing.strokes] == [True, True]
    # The same drawing from arrays, with the same times.
    again = decomp.decompose(decomp.Demonstration(d.strokes, times=d.times, label=d.label), set="minjerk-7")
    assert again.to_json() == drawing.to_json()
    assert pickle.loads(pickle.dumps(drawing)).to_json() == drawing.to_json()
    assert decomp.Drawing.from_json(drawing.to_json()).to_json() == drawing.to_json()
    assert drawing.svg().startswith("<svg")


def test_json_strokes_quickdraw_and_dots_read_as_on_the_command_line(tmp_path):
    strokes = tmp_path / "strokes.json"
    wave = [[k * 0.1, float(np.sin(k / 5))] for k in range(40)]
    strokes.write_text(json.dumps([wave, [[2.0, 2.0]], [[x, y + 3] for x, y in wave]]))
    d = decomp.read(str(strokes))
    assert len(d) == 2 and d.dots == [(1, [2.0, 2.0])]
    drawing = decomp.decompose(d)
    assert drawing.to_json() == cli_json(strokes)
    assert [r.segments[0].kind for r in drawing.strokes][1] == "dot"
    quick = tmp_path / "cat.ndjson"
    xs, ys = list(range(0, 200, 10)), [int(50 + 40 * np.sin(k / 3)) for k in range(20)]
    ts = list(range(0, 400, 20))
    line = {"word": "cat", "drawing": [[xs, ys, ts], [xs[::-1], [y + 60 for y in ys], ts]]}
    quick.write_text(json.dumps(line) + "\n" + json.dumps(line) + "\n")
    d = decomp.read(str(quick))
    assert len(d) == 2 and d.notes, d.notes
    assert decomp.decompose(d, strategy="optimal").to_json() == cli_json(quick, "--strategy", "optimal")


def test_times_and_natural_options_match_the_command_line(tmp_path):
    t = np.linspace(0.0, 2.0, 401)
    x = np.where(t < 1.0, t, 1.0)  # a reach, then a pause of a second
    y = 0.3 * np.sin(np.pi * np.clip(t, 0, 1))
    path = tmp_path / "reach.csv"
    np.savetxt(path, np.column_stack([t, x, y]), delimiter=",", header="t,x,y", comments="")
    flags = ["--min-rest", "50"]
    r = decomp.decompose(np.column_stack([x, y]), times=t, min_rest=50)
    assert r.to_json() == cli_json(path, *flags)
    assert np.allclose(r.times, t)
    assert "rest" in [s.kind for s in r.segments]
    assert read_and_decompose(path, flags).to_json() == r.to_json()
    with pytest.raises(decomp.DecompError, match="400 time stamps for 401 samples"):
        decomp.decompose(np.column_stack([x, y]), times=t[:-1])


def test_a_result_carries_the_whole_record():
    path = FIXTURES / "uci/b_01.csv"
    r = read_and_decompose(path, ["--strategy", "optimal"])[0]
    written = json.loads(cli_json(path, "--strategy", "optimal"))
    assert r.history == written["history"] and r.iterations == written["iterations"]
    assert (r.alignment, r.stop_rule, r.anchors) == (written["alignment"], written["stop_rule"], written["anchors"])
    assert r.stop_level == pytest.approx(written["stop_level"])
    assert r.movements == sum(s["kind"] == "movement" for s in written["segments"])
    assert r.times is None and r.orientations is None


def test_bad_files_and_options_are_refused_naming_the_file(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("x,y\n0,0\n1,oops\n2,2\n")
    with pytest.raises(decomp.DecompError, match=r"bad\.csv.*line 3"):
        decomp.read(str(bad))
    with pytest.raises(decomp.DecompError, match="missing.csv"):
        decomp.read(str(tmp_path / "missing.csv"))
    utf16 = tmp_path / "utf16.csv"
    utf16.write_bytes("x,y\n0,0\n1,1\n".encode("utf-16"))
    with pytest.raises(decomp.DecompError, match="UTF-16"):
        decomp.read(str(utf16))
    for kw in [{"delimiter": "|"}, {"time_unit": "hours"}, {"format": "xml"}, {"columns": "x=1"}]:
        with pytest.raises(decomp.DecompError, match=next(iter(kw))):
            decomp.read(str(FIXTURES / "uci/a_01.csv"), **kw)
    with pytest.raises(decomp.DecompError, match="stroke 1"):
        decomp.Demonstration([np.zeros((5, 2)), np.zeros((5, 3))])
    with pytest.raises(decomp.DecompError, match="own times"):
        decomp.decompose(decomp.read(str(FIXTURES / "uci/a_01.csv")), times=[0.0])


SHARED = FIXTURES.parents[2] / "shared" / "data"


@pytest.mark.skipif(not SHARED.is_dir(), reason="../shared/data is not on this machine")
@pytest.mark.parametrize("folder", ["uci_chartraj", "pbdlib_2dletters", "unipen_nici"])
def test_the_shared_data_reads_to_the_command_lines_json(folder):
    files = sorted(p for p in (SHARED / folder).glob("*.csv") if not p.name.startswith("_"))
    assert files
    for path in files[::25]:
        flags = ["--set", "minjerk-7", "--strategy", "optimal"]
        assert read_and_decompose(path, flags).to_json() == cli_json(path, *flags), path


def test_the_main_entry_points_document_their_parameters():
    for f in [decomp.decompose, decomp.decompose_many, decomp.read, decomp.Set.rollout]:
        doc = f.__doc__ or ""
        assert "Parameters\n----------" in doc and "Returns\n-------" in doc, f


def test_every_call_that_reads_one_stroke_takes_a_demonstration_of_one(tmp_path):
    files = sorted((FIXTURES / "uci").glob("[abc]_0*.csv"))
    demos = [decomp.read(str(p)) for p in files]
    labels = [p.name[0] for p in files]
    model = decomp.Classifier.train(demos, labels)
    arrays = decomp.Classifier.train([d.strokes[0] for d in demos], labels)
    assert model.to_json() == arrays.to_json()
    assert model.predict(demos[0]).label == labels[0]
    assert len(decomp.learn(demos * 2, 3, rounds=1).set) == 3
    two = decomp.read(str(tablet(tmp_path)), pen="pressure", columns="x=pen_x,y=pen_y,t=timestamp_ms")
    with pytest.raises(decomp.DecompError, match="2 strokes where one stroke is read"):
        model.predict(two)


def test_every_public_call_with_parameters_documents_them():
    import inspect

    missing = []
    for name in decomp.__all__:
        obj = getattr(decomp, name)
        calls = [(name, obj)] if callable(obj) and not inspect.isclass(obj) else []
        if inspect.isclass(obj) and obj.__module__ == "decomp":
            calls += [(f"{name}.{k}", v) for k, v in vars(obj).items()
                      if not k.startswith("_") and callable(getattr(obj, k))]
        for label, f in calls:
            f = getattr(f, "__func__", f)
            try:
                params = [p for p in inspect.signature(f).parameters if p not in ("self", "$self")]
            except (TypeError, ValueError):
                params = ["?"]  # no signature to read: the docstring must say
            if params and "Parameters\n----------" not in (inspect.getdoc(f) or ""):
                missing.append(label)
    assert not missing, missing


def test_a_list_of_strokes_is_a_drawing_and_a_list_of_rows_one_stroke():
    t = np.linspace(0.0, 1.0, 40)
    first = np.column_stack([t, np.sin(3 * t)])
    second = np.column_stack([t + 2.0, np.cos(3 * t)])
    drawing = decomp.decompose([first, second[:30]], set="minjerk-7")
    assert isinstance(drawing, decomp.Drawing) and len(drawing) == 2
    made = decomp.decompose(decomp.Demonstration([first, second[:30]]), set="minjerk-7")
    assert drawing.to_json() == made.to_json()
    # Rows given as a list (of pairs, or of 1-D arrays) are one stroke's samples.
    rows = decomp.decompose([list(p) for p in first], set="minjerk-7")
    assert isinstance(rows, decomp.Result)
    assert rows.to_json() == decomp.decompose(first, set="minjerk-7").to_json()
    with pytest.raises(decomp.DecompError, match="own times"):
        decomp.decompose([first, second], times=t)
