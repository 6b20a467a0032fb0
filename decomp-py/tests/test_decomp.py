"""The Python package: the API, agreement with the command line, parallel runs, pickling and
every bad input."""

import json
import os
import pathlib
import pickle
import subprocess

import numpy as np
import pytest

import decomp

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "fixtures"


def letter(name="uci/a_01.csv"):
    return np.loadtxt(FIXTURES / name, delimiter=",", skiprows=1)


def cli():
    """The decomp binary: $DECOMP_BIN, or the workspace's debug or release build."""
    for candidate in [os.environ.get("DECOMP_BIN"), ROOT / "target/debug/decomp", ROOT / "target/release/decomp"]:
        if candidate and pathlib.Path(candidate).is_file():
            return str(candidate)
    pytest.fail("no decomp binary: build it with `cargo build -p decomp-cli` or set DECOMP_BIN")


def test_a_letter_reads_as_contiguous_segments_with_a_reproduction():
    points = letter()
    r = decomp.decompose(points, set="minjerk-51", strategy="refined")
    n = len(points)
    assert r.decomposition_points[0] == 0 and r.decomposition_points[-1] == n - 1
    segments = r.segments
    assert [s.start for s in segments] == r.decomposition_points[:-1]
    assert all(a.end == b.start for a, b in zip(segments, segments[1:]))
    assert r.reproduction.shape == (n, 2) and r.reproduction.dtype == np.float64
    assert np.array_equal(r.demonstration, points)
    worst = np.max(np.linalg.norm(r.reproduction - points, axis=1))
    assert abs(worst - r.max_error) <= 1e-9 * (1 + worst)
    assert 0 < r.rmse <= r.max_error and r.brush > 0
    assert r.termination == "converged" and r.set == "minjerk-51" and r.strategy == "refined"
    t = segments[0].transform
    assert set(t) == {"origin", "scale", "angle", "rotation", "mirrored"}
    assert "segments of minjerk-51" in repr(r)


def test_a_segments_kind_says_what_drew_it():
    # Two minimum-jerk moves in 3D with a still pose between them (noise 0.2 mm), as a robot logs it.
    rng = np.random.default_rng(3)
    u = np.linspace(0, 1, 500)
    s = u**3 * (10 - 15 * u + 6 * u**2)
    a, b, c = np.array([0.40, 0.0, 0.30]), np.array([0.55, 0.15, 0.25]), np.array([0.45, 0.30, 0.40])
    path = np.vstack([a + np.outer(s, b - a), np.tile(b, (400, 1)), b + np.outer(s, c - b)])
    path += 2e-4 * rng.standard_normal(path.shape)
    r = decomp.decompose(path, set="minjerk-51", min_rest="200")
    kinds = [seg.kind for seg in r.segments]
    assert set(kinds) <= {"movement", "rest"} and "movement" in kinds
    # The still pose (samples 500..899) reads as rest, nothing else does.
    rests = [(seg.start, seg.end) for seg in r.segments if seg.kind == "rest"]
    assert rests and all(400 <= a and b <= 1000 for a, b in rests), rests
    assert sum(min(b, 899) - max(a, 500) for a, b in rests) >= 350, rests
    assert all(seg.rest == (seg.kind == "rest") for seg in r.segments)
    written = json.loads(r.to_json())
    assert [seg["kind"] for seg in written["segments"]] == kinds
    assert f"{kinds.count('movement')} segments of" in repr(r)


@pytest.mark.parametrize("name", ["uci/a_01.csv", "uci/h_02.csv", "pbdlib/W_demo01.csv"])
@pytest.mark.parametrize("strategy", ["paper", "refined", "optimal"])
def test_to_json_is_the_command_lines_json_byte_for_byte(name, strategy):
    out = subprocess.run(
        [cli(), "decompose", str(FIXTURES / name), "--strategy", strategy, "--set", "minjerk-7", "--format", "json"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    r = decomp.decompose(letter(name), set="minjerk-7", strategy=strategy)
    assert r.to_json() == out


def test_options_are_keyword_arguments_checked_like_the_flags():
    points = letter()
    coarse = decomp.decompose(points, set="minjerk-7", precision=0.2)
    fine = decomp.decompose(points, set="minjerk-7", precision=0.02)
    assert len(coarse.segments) < len(fine.segments)
    r = decomp.decompose(points, strategy="paper", align="time", stop_rule="crossing", anchors="samples", noise=0)
    assert r.strategy == "paper" and r.noise == 0
    assert decomp.decompose(points, brush=0.5).brush == 0.5
    assert decomp.decompose(points, min_rest=False).termination == "converged"
    with pytest.raises(decomp.DecompError, match="unknown option `colour`"):
        decomp.decompose(points, colour="red")
    with pytest.raises(decomp.DecompError, match="strategy"):
        decomp.decompose(points, strategy="fastest")
    with pytest.raises(decomp.DecompError, match="tolerance"):
        decomp.decompose(points, stop_rule="within", tolerance=-1)
    with pytest.raises(decomp.DecompError, match="option `min_rest`: expected `off`"):
        decomp.decompose(points, min_rest="soon")
    with pytest.raises(decomp.DecompError, match="option `timeout`: must be a finite number"):
        decomp.decompose(points, timeout=0)
    with pytest.raises(decomp.DecompError, match="option `max_iterations`: must be a whole number"):
        decomp.decompose(points, max_iterations=2.5)
    with pytest.raises(decomp.DecompError, match="option `precision`: expected a string or a number, got list"):
        decomp.decompose(points, precision=[0.1])


def cli_solver_flags():
    """The solver options `decomp decompose --help` lists: flag -> what its `[default: ...]` says."""
    text = subprocess.run([cli(), "decompose", "--help"], check=True, capture_output=True, text=True).stdout
    lines = text.split("Solver options:\n", 1)[1].splitlines()
    flags, current = {}, None
    for line in lines:
        if line and not line.startswith(" "):
            break  # the next section
        words = line.split()
        if words and words[0].startswith("--"):
            current = words[0]
            flags[current] = None
        if current and "[default: " in line:
            flags[current] = line.split("[default: ", 1)[1].rsplit("]", 1)[0]
    return flags


def test_every_solver_flag_is_a_keyword_with_the_same_default_and_back():
    flags = cli_solver_flags()
    table = {o["flag"]: o for o in decomp.solver_options()}
    assert set(flags) == set(table), set(flags) ^ set(table)
    for flag, default in flags.items():
        o = table[flag]
        assert o["name"] == flag[2:].replace("-", "_")
        assert default == (o["default"] if o["default"] is not None else o["decided"]), flag
    # Each option with a default value, given it, reads as without it; in Python's own types too.
    points = letter()
    plain = decomp.decompose(points).to_json()
    given = {o["name"]: o["default"] for o in table.values() if o["default"] is not None}
    assert decomp.decompose(points, **given).to_json() == plain
    assert decomp.decompose(points, tolerance=1.25, min_rest=None, timeout=None).to_json() == plain
    assert decomp.decompose(points, min_rest=50).to_json() == decomp.decompose(points, min_rest="50").to_json()
    assert decomp.decompose(points, timeout=2.5).termination == "converged"


def test_decompose_many_equals_one_at_a_time_for_any_number_of_jobs():
    names = sorted(p.name for p in (FIXTURES / "uci").glob("*.csv") if not p.name.startswith("_"))[:12]
    arrays = [letter("uci/" + n) for n in names]
    one = [decomp.decompose(a).to_json() for a in arrays]
    for jobs in (1, 2):
        many = decomp.decompose_many(arrays, jobs=jobs)
        assert [r.to_json() for r in many] == one
    with pytest.raises(decomp.DecompError, match="demonstration 1"):
        decomp.decompose_many([arrays[0], np.zeros((1, 2))])
    with pytest.raises(decomp.DecompError, match="jobs"):
        decomp.decompose_many(arrays, jobs=0)


def test_sets_by_name_or_file_with_their_primitives():
    s = decomp.load_set("minjerk-7")
    assert (s.name, s.precision, len(s), s.dim) == ("minjerk-7", 0.05, 7, 2)
    assert s.names[0] == "straight"
    curve = s.sample(1, 11)
    assert curve.shape == (11, 2)
    assert np.allclose(curve[0], [0, 0]) and np.allclose(curve[-1], [1, 0])
    arcs = decomp.load_set(str(ROOT / "sets" / "arcs.ron"))
    r = decomp.decompose(letter(), set=arcs)
    assert r.set == arcs.name
    with pytest.raises(decomp.DecompError, match="no primitive set `minjerk-8`"):
        decomp.load_set("minjerk-8")
    with pytest.raises(decomp.DecompError, match="plugin"):
        decomp.load_set(str(ROOT / "sets" / "plugin-arcs.ron"))
    with pytest.raises(decomp.DecompError, match="does not exist"):
        s.sample(7)


def test_results_and_sets_pickle():
    r = decomp.decompose(letter())
    again = pickle.loads(pickle.dumps(r))
    assert again.to_json() == r.to_json()
    assert np.array_equal(again.reproduction, r.reproduction)
    s = pickle.loads(pickle.dumps(decomp.load_set("minjerk-7")))
    assert s.names == decomp.load_set("minjerk-7").names
    assert json.loads(r.to_json())["set"] == "minjerk-51"


def test_array_likes_are_converted_and_bad_ones_refused():
    points = letter()
    base = decomp.decompose(points).to_json()
    # Lists, integer arrays, other layouts and strides read the same samples.
    assert decomp.decompose(points.tolist()).to_json() == base
    assert decomp.decompose(np.asfortranarray(points)).to_json() == base
    wide = np.zeros((len(points), 4))
    wide[:, ::2] = points
    assert decomp.decompose(wide[:, ::2]).to_json() == base
    ints = np.array([[0, 0], [1, 1], [2, 0], [3, 1]])
    assert decomp.decompose(ints).samples == 4
    three = np.column_stack([points, np.linspace(0, 1, len(points))])
    assert decomp.decompose(three).dim == 3
    bad = points.copy()
    bad[5, 1] = np.nan
    with pytest.raises(decomp.DecompError, match="sample 5: y is not a finite number"):
        decomp.decompose(bad)
    bad[5, 1] = np.inf
    with pytest.raises(decomp.DecompError, match="not a finite number"):
        decomp.decompose(bad)
    with pytest.raises(decomp.DecompError, match=r"shape \(10, 65\)"):
        decomp.decompose(np.zeros((10, 65)))
    with pytest.raises(decomp.DecompError, match=r"shape \(10, 1\)"):
        decomp.decompose(np.zeros((10, 1)))
    with pytest.raises(decomp.DecompError, match="array of numbers"):
        decomp.decompose(np.zeros(10))
    with pytest.raises(decomp.DecompError, match="array of numbers"):
        decomp.decompose([["a", "b"], ["c", "d"]])
    with pytest.raises(decomp.DecompError, match="at least 2 samples"):
        decomp.decompose(np.zeros((1, 2)))
    with pytest.raises(ValueError):
        decomp.decompose(np.zeros((0, 2)))
    with pytest.raises(decomp.DecompError, match="set must be"):
        decomp.decompose(points, set=51)


class Arcs(decomp.PrimitiveSet):
    """Circular arcs through (0, 0) and (1, 0) of heights +-0.1 .. +-0.4, and the line."""

    name = "python-arcs"
    precision = 0.025
    heights = [0.0, 0.1, -0.1, 0.2, -0.2, 0.3, -0.3, 0.4, -0.4]
    names = ["straight" if h == 0 else f"arc({h:+.1f})" for h in heights]
    calls = 0

    def eval(self, index, s):
        Arcs.calls += 1
        h = self.heights[index]
        if h == 0:
            return np.column_stack([s, np.zeros_like(s)])
        r = (0.25 + h * h) / (2 * abs(h))
        half = np.arcsin(0.5 / r)
        a = -half + 2 * half * s
        x = 0.5 + r * np.sin(a)
        y = np.sign(h) * (r * np.cos(a) - (r - abs(h)))
        x[0], y[0], x[-1], y[-1] = 0.0, 0.0, 1.0, 0.0
        return np.column_stack([x, y])


def test_a_set_written_in_python_reads_what_it_drew():
    arcs = Arcs()
    table = arcs.tabulated()
    assert table.names == Arcs.names and table.precision == 0.025
    # Two arcs placed end to end: read back as those two arcs.
    s = np.linspace(0, 1, 120)
    first = arcs.eval(3, s) * 2.0
    second = arcs.eval(6, s)
    second = np.column_stack([first[-1, 0] + second[:, 1], first[-1, 1] - second[:, 0]])
    points = np.vstack([first, second[1:]])
    before = Arcs.calls
    r = decomp.decompose(points, set=arcs, strategy="optimal", anchors="samples")
    # Tabulated once per call: one eval per primitive, none per sample.
    assert Arcs.calls - before == len(Arcs.names)
    assert [s.primitive for s in r.segments] == ["arc(+0.2)", "arc(-0.3)"]
    assert r.decomposition_points == [0, 119, 238]
    many = decomp.decompose_many([points, points[::-1]], set=table)
    assert len(many) == 2 and many[0].set == "python-arcs"
    assert pickle.loads(pickle.dumps(table)).names == table.names


def test_a_python_set_that_fails_reports_why():
    class Broken(Arcs):
        def eval(self, index, s):
            raise KeyError("no such arc")

    with pytest.raises(KeyError, match="no such arc"):
        decomp.decompose(letter(), set=Broken())

    class Unanchored(Arcs):
        def eval(self, index, s):
            return np.column_stack([s, np.ones_like(s)])

    with pytest.raises(decomp.DecompError, match="start at"):
        decomp.decompose(letter(), set=Unanchored())

    class NotFinite(Arcs):
        def eval(self, index, s):
            return np.column_stack([s, np.full_like(s, np.nan)])

    with pytest.raises(decomp.DecompError, match="not finite"):
        decomp.decompose(letter(), set=NotFinite())

    class WrongShape(Arcs):
        def eval(self, index, s):
            return np.zeros((len(s), 3))

    with pytest.raises(decomp.DecompError, match=r"shape \(n, 2\)"):
        decomp.decompose(letter(), set=WrongShape())

    class Nameless(Arcs):
        names = []

    with pytest.raises(decomp.DecompError, match="1 to 1000 primitives"):
        decomp.decompose(letter(), set=Nameless())

    with pytest.raises(NotImplementedError):
        decomp.PrimitiveSet().eval(0, np.zeros(3))


def test_a_dask_cluster_of_two_processes_gives_the_results_of_decompose_many():
    from distributed import Client, LocalCluster

    names = sorted(p.name for p in (FIXTURES / "uci").glob("*.csv") if not p.name.startswith("_"))
    arrays = [letter("uci/" + n) for n in names[:20]]
    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster, Client(cluster) as client:
        futures = client.map(lambda a: decomp.decompose(a, set="minjerk-7"), arrays, pure=False)
        remote = client.gather(futures)
        # The workers are other processes: results came back pickled.
        pids = set(client.run(lambda: __import__("os").getpid()).values())
        assert len(pids) == 2 and os.getpid() not in pids
    local = decomp.decompose_many(arrays, set="minjerk-7", jobs=2)
    assert [r.to_json() for r in remote] == [r.to_json() for r in local]


def test_a_notebook_draws_the_result():
    import xml.etree.ElementTree as ET

    r = decomp.decompose(letter())
    svg = ET.fromstring(r._repr_svg_())
    ns = "{http://www.w3.org/2000/svg}"
    lines = svg.findall(f"{ns}polyline")
    # The demonstration, then one line per segment, its title naming its primitive first.
    assert len(lines) == 1 + len(r.segments)
    titles = [line.find(f"{ns}title").text for line in lines[1:]]
    assert all(t.startswith(s.primitive + ": samples ") for t, s in zip(titles, r.segments)), titles
    # The decomposition points between the two ends (a white dot each), title without a label.
    assert len(svg.findall(f"{ns}circle")) == len(r.decomposition_points)
    assert svg.findall(f"{ns}text")[-1].text.startswith("minjerk-51 | refined | ")
    with pytest.raises(ValueError, match="view `side` is not one of all, xy"):
        r.svg(view="side")


def still_pose_demonstration(tmp):
    """Two minimum-jerk moves in 3D with a still pose between them, written as a CSV file."""
    rng = np.random.default_rng(5)
    u = np.linspace(0, 1, 300)
    s = u**3 * (10 - 15 * u + 6 * u**2)
    a, b, c = np.array([0.40, 0.0, 0.30]), np.array([0.55, 0.15, 0.25]), np.array([0.45, 0.30, 0.40])
    path = np.vstack([a + np.outer(s, b - a), np.tile(b, (300, 1)), b + np.outer(s, c - b)])
    path += 2e-4 * rng.standard_normal(path.shape)
    f = tmp / "still.csv"
    f.write_text("x,y,z\n" + "".join(",".join(repr(float(v)) for v in p) + "\n" for p in path))
    return f, np.loadtxt(f, delimiter=",", skiprows=1)


@pytest.mark.parametrize(
    "flags, keywords",
    [
        ([], {}),
        (["--no-names", "--draw-brush", "--size", "500x300", "--view", "iso"], dict(names=False, brush=True, size=(500, 300), view="iso")),
    ],
)
def test_the_notebook_drawing_is_the_command_lines_svg(tmp_path, flags, keywords):
    cases = [(FIXTURES / "uci/b_01.csv", {}, [])]
    f, points = still_pose_demonstration(tmp_path)
    cases.append((f, {"min_rest": "100"}, ["--min-rest", "100"]))
    for path, options, option_flags in cases:
        out = tmp_path / "cli.svg"
        subprocess.run(
            [cli(), "decompose", str(path), "--set", "minjerk-7", *option_flags, "--svg", str(out), *flags],
            check=True,
            capture_output=True,
        )
        points = np.loadtxt(path, delimiter=",", skiprows=1)
        r = decomp.decompose(points, set="minjerk-7", label=str(path), **options)
        if option_flags:
            assert "rest" in [s.kind for s in r.segments], "the case draws a rest"
        drawn = r.svg(**keywords) if keywords else r._repr_svg_()
        assert drawn == out.read_text(), path


def uci_letters():
    """The fixture's 40 UCI letters and their labels (the file names' first letter)."""
    files = sorted(p for p in (FIXTURES / "uci").glob("*.csv") if not p.name.startswith("_"))
    return files, [np.loadtxt(p, delimiter=",", skiprows=1) for p in files], [p.name.split("_")[0] for p in files]


def test_a_classifier_labels_letters_as_the_command_line_does():
    files, letters, labels = uci_letters()
    model = decomp.Classifier.train(letters, labels, set="minjerk-7")
    assert len(model) == 40 and len(model.labels) == 20 and model.set_name == "minjerk-7"
    # A training letter is its own nearest reference.
    p = model.predict(letters[0])
    assert p.label == labels[0] and p.distance == 0.0 and p.runner_up != labels[0]
    assert p.runner_up_distance > 0.0 and "decomp.Prediction" in repr(p)
    # The command line's model, read here, predicts as the command line does.
    tmp = ROOT / "target" / "py-classify"
    tmp.mkdir(parents=True, exist_ok=True)
    subprocess.run(
        [cli(), "classify", "train", str(FIXTURES / "uci"), "--set", "minjerk-7", "--out", str(tmp / "m.json")],
        check=True,
        capture_output=True,
    )
    out = subprocess.run(
        [cli(), "classify", "predict", str(tmp / "m.json"), *map(str, files), "--json", "-"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    theirs = json.loads(out)["predictions"]
    ours = decomp.Classifier.from_json((tmp / "m.json").read_text()).predict_many(letters)
    assert [p.label for p in ours] == [p["label"] for p in theirs]
    assert [p.distance for p in ours] == [p["distance"] for p in theirs]
    assert [p.runner_up for p in ours] == [p["runner_up"] for p in theirs]
    # And a model written here is one the command line reads.
    (tmp / "py.json").write_text(model.to_json())
    out = subprocess.run(
        [cli(), "classify", "predict", str(tmp / "py.json"), *map(str, files), "--json", "-"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    assert [p["label"] for p in json.loads(out)["predictions"]] == [p.label for p in ours]


def test_a_classifier_is_the_same_for_any_number_of_jobs_and_pickles():
    _, letters, labels = uci_letters()
    one = decomp.Classifier.train(letters, labels, set="minjerk-7", jobs=1)
    two = decomp.Classifier.train(letters, labels, set="minjerk-7", jobs=2)
    assert one.to_json() == two.to_json()
    a = [(p.label, p.distance) for p in one.predict_many(letters, jobs=1)]
    b = [(p.label, p.distance) for p in two.predict_many(letters, jobs=2)]
    assert a == b
    again = pickle.loads(pickle.dumps(one))
    assert again.to_json() == one.to_json()
    assert [(p.label, p.distance) for p in again.predict_many(letters)] == a


def test_a_classifier_refuses_what_it_cannot_use():
    _, letters, labels = uci_letters()
    with pytest.raises(decomp.DecompError, match="2 demonstrations but 1 labels"):
        decomp.Classifier.train(letters[:2], labels[:1])
    with pytest.raises(decomp.DecompError, match="no labelled demonstration"):
        decomp.Classifier.train([], [])
    with pytest.raises(decomp.DecompError, match="empty label"):
        decomp.Classifier.train(letters[:2], ["a", " "])
    with pytest.raises(decomp.DecompError, match="demonstration 1"):
        decomp.Classifier.train([letters[0], np.zeros((1, 2))], ["a", "b"])
    model = decomp.Classifier.train(letters[:4], labels[:4], set="minjerk-7")
    with pytest.raises(decomp.DecompError, match="trained with set `minjerk-7`, not `minjerk-51`"):
        decomp.Classifier.from_json(model.to_json(), set="minjerk-51")
    with pytest.raises(decomp.DecompError, match="train it again"):
        decomp.Classifier.from_json(model.to_json().replace('"version": 1', '"version": 7'))
    with pytest.raises(decomp.DecompError, match="jobs must be at least 1"):
        model.predict_many(letters, jobs=0)


def test_the_classify_example_runs_and_beats_chance():
    import importlib.util

    spec = importlib.util.spec_from_file_location("classify_letters", ROOT / "decomp-py/examples/classify_letters.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    right, total = example.main()
    # One reference per letter, 20 letters: chance is 1 in 20.
    assert total == 20 and right >= 8


def test_learn_gives_the_command_lines_set_byte_for_byte():
    files, letters, _ = uci_letters()
    tmp = ROOT / "target" / "py-learn"
    tmp.mkdir(parents=True, exist_ok=True)
    out = tmp / "fixture5.ron"
    subprocess.run(
        [cli(), "learn", str(FIXTURES / "uci"), "--size", "5", "--first-readings", "1", "--rounds", "4", "--out", str(out)],
        check=True,
        capture_output=True,
    )
    learned = decomp.learn(letters, 5, first_readings=[1.0], rounds=4, name="fixture5")
    assert learned.ron == out.read_text()
    assert len(learned.set) == 5 and learned.set.name == "fixture5" and learned.set.mirror is True  # 2D: mirror images by default
    assert learned.pairing in ("time", "arclength") and learned.first_reading == 1.0
    rounds = learned.rounds
    assert [r["round"] for r in rounds][:5] == [0, 1, 2, 3, 4]
    assert learned.segments == min(r["segments"] for r in rounds)
    assert all(r["pairing"] == learned.pairing and r["first_reading"] == 1.0 for r in rounds)
    assert "decomp.Repertoire fixture5 (5 primitives" in repr(learned)
    # The set reads like the file the command line wrote, and pickles as its text.
    a = decomp.decompose(letters[0], learned.set).to_json()
    assert a == decomp.decompose(letters[0], str(out)).to_json()
    again = pickle.loads(pickle.dumps(learned.set))
    assert decomp.decompose(letters[0], again).to_json() == a
    assert decomp.decompose(letters[0], decomp.Set.from_ron(learned.ron)).to_json() == a
    copy = pickle.loads(pickle.dumps(learned))
    assert (copy.ron, copy.pairing, copy.first_reading, copy.rounds) == (
        learned.ron,
        learned.pairing,
        learned.first_reading,
        learned.rounds,
    )
    assert decomp.decompose(letters[0], copy.set).to_json() == a


def test_learn_is_the_same_for_any_number_of_jobs_and_with_mirror_images():
    _, letters, _ = uci_letters()
    kw = dict(first_readings=[1.5], rounds=2, mirror=True, pairings=["arclength"])
    one = decomp.learn(letters, 4, jobs=1, **kw)
    assert one.ron == decomp.learn(letters, 4, jobs=2, **kw).ron
    assert one.set.mirror is True and one.pairing == "arclength"


def test_learn_refuses_what_it_cannot_use():
    _, letters, _ = uci_letters()
    for kwargs, needle in [
        (dict(size=0), "--size 0"),
        (dict(size=5, pairings=["best"]), "unknown pairing `best`; expected one of: time, arclength"),
        (dict(size=5, pairings=[]), "no pairing was given"),
        (dict(size=5, pairings=["sideways"]), "sideways"),
        (dict(size=5, precision=-1.0), "precision"),
        (dict(size=5, first_readings=[]), "first readings"),
        (dict(size=500), "fewer than the 499 primitives"),
        (dict(size=5, jobs=0), "jobs"),
    ]:
        with pytest.raises(decomp.DecompError, match=needle):
            decomp.learn(letters[:3] if kwargs["size"] == 500 else letters, **kwargs)
    with pytest.raises(decomp.DecompError, match="corpus is empty"):
        decomp.learn([], 5)
    with pytest.raises(decomp.DecompError, match="mirror images apply to 2D"):
        decomp.learn([np.column_stack([letters[0], np.zeros(len(letters[0]))])], 3, mirror=True)
    with pytest.raises(decomp.DecompError):
        decomp.Set.from_ron("(name: broken")


def test_a_pose_reads_its_orientation_as_the_command_line_does(tmp_path):
    """A straight reach turning 60 degrees about x, then about z: two movements, split where
    the turn changes, in Python as on the command line."""
    n, turn = 200, np.radians(60)
    k = np.arange(n + 1)
    f = k / (n / 2)
    a = np.where(k <= n / 2, turn * f, turn)
    b = np.where(k <= n / 2, 0.0, turn * (f - 1))
    sa, ca, sb, cb = np.sin(a / 2), np.cos(a / 2), np.sin(b / 2), np.cos(b / 2)
    q = np.stack([cb * sa, sb * sa, sb * ca, cb * ca], axis=1)  # q_z(b) q_x(a), [x, y, z, w]
    q[k % 9 == 4] *= -1  # loggers flip signs
    points = np.stack([0.3 * k / n, np.full(n + 1, 0.1)], axis=1)
    path = tmp_path / "reach.csv"
    np.savetxt(path, np.hstack([points, q]), delimiter=",", header="x,y,qx,qy,qz,qw", comments="", fmt="%.17g")
    out = subprocess.run([cli(), "decompose", str(path), "--set", "minjerk-7", "--format", "json"], check=True, capture_output=True)
    cli_record = json.loads(out.stdout)
    cli_record = cli_record.get("strokes", [cli_record])[0]
    r = decomp.decompose(points, set="minjerk-7", orientations=q)
    record = json.loads(r.to_json())
    assert r.decomposition_points == cli_record["decomposition_points"] == [0, 100, 200]
    for s, c in zip(record["segments"], cli_record["segments"]):
        for key in ["start", "end", "angle", "max_error"]:
            assert s["orientation"][key] == pytest.approx(c["orientation"][key], abs=1e-12)
        assert s["orientation"]["angle"] == pytest.approx(turn)
    assert len(decomp.decompose(points, set="minjerk-7").segments) == 1
    with pytest.raises(decomp.DecompError, match=r"shape \(201, 4\)"):
        decomp.decompose(points, orientations=q[:, :3])


def test_a_joint_space_demonstration_reads_in_python_as_on_the_command_line(tmp_path):
    """A 7-joint arm's two reaches, an (n, 7) array: the same reading as the command line's
    on the same samples, its reproduction (n, 7) and each rotation 7 x 7."""
    s = np.linspace(0, 1, 101)
    blend = (10 * s**3 - 15 * s**4 + 6 * s**5)[:, None]
    a, b, c = np.zeros(7), np.array([0.5, -0.3, 0.2, 0.8, 0.1, -0.4, 0.3]), np.array([0.2, 0.4, -0.2, 1.2, 0.5, 0.0, -0.1])
    joints = np.vstack([a + (b - a) * blend, (b + (c - b) * blend)[1:]])
    path = tmp_path / "reach7.csv"
    np.savetxt(path, joints, delimiter=",", header="j1,j2,j3,j4,j5,j6,j7", comments="", fmt="%.17g")
    out = subprocess.run([cli(), "decompose", str(path), "--format", "json"], check=True, capture_output=True)
    cli_record = json.loads(out.stdout)
    cli_record = cli_record.get("strokes", [cli_record])[0]
    r = decomp.decompose(joints)
    assert r.decomposition_points == cli_record["decomposition_points"] == [0, 100, 200]
    assert r.reproduction.shape == (201, 7)
    record = json.loads(r.to_json())
    assert record["dim"] == 7
    for segment in record["segments"]:
        rotation = np.array(segment["transform"]["rotation"])
        assert rotation.shape == (7, 7)
        assert np.allclose(rotation @ rotation.T, np.eye(7))
    with pytest.raises(decomp.DecompError, match=r"2 <= D <= 64"):
        decomp.decompose(np.zeros((5, 65)))


def test_dmp_learn_learns_a_cartesian_dmp_as_the_command_line_does(tmp_path):
    """A reach whose wrist turns about a turning axis: dmp_learn with its orientations gives the
    set `decomp dmp learn` writes for the same samples, and that set reads the reach back as
    its one Cartesian DMP."""
    n = 150
    t = np.linspace(0.0, 1.0, n)
    s = t**3 * (10 - 15 * t + 6 * t**2)
    points = np.stack([0.3 * s, 0.05 * np.sin(np.pi * s), np.full(n, 0.2)], axis=1)
    ax, az = 0.4 * np.sin(np.pi * s), 1.2 * s
    angle = np.hypot(ax, az)
    half = np.sin(angle / 2) / np.where(angle > 0, angle, 1.0)
    q = np.stack([ax * half, np.zeros(n), az * half, np.cos(angle / 2)], axis=1)
    times = 0.01 * np.arange(n)
    path = tmp_path / "reach.csv"
    np.savetxt(path, np.hstack([times[:, None], points, q]), delimiter=",",
               header="t,x,y,z,qx,qy,qz,qw", comments="", fmt="%.17g")
    out = tmp_path / "reaches.ron"
    subprocess.run([cli(), "dmp", "learn", str(path), "--out", str(out), "--name", "reaches"],
                   check=True, capture_output=True)
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    learned = decomp.dmp_learn([data[:, 1:4]], orientations=[data[:, 4:]], times=[data[:, 0]],
                               names=["reach"], name="reaches")
    assert learned.ron == out.read_text()
    assert "orientation: Some((" in learned.ron
    r = decomp.decompose(data[:, 1:4], set=learned, orientations=data[:, 4:])
    assert [s.primitive for s in r.segments] == ["reach"]
    # Without orientations: a position DMP; lists of the wrong length are refused.
    assert "orientation" not in decomp.dmp_learn([points]).ron
    with pytest.raises(decomp.DecompError, match="names has 2 entries for 1 demonstrations"):
        decomp.dmp_learn([points], names=["a", "b"])
    with pytest.raises(decomp.DecompError, match="demonstration 0"):
        decomp.dmp_learn([points], orientations=[q[:10]])


def test_a_stream_reads_as_decomp_stream_does_whatever_its_chunks(tmp_path):
    """A letter pushed in chunks of 1 to 40 samples: the segments (with `final_at`) and the
    summary `decomp stream` writes for the same file, and the same whatever the chunks."""
    points = letter()
    out = subprocess.run(
        [cli(), "stream", "--brush", "0.2"],
        input=(FIXTURES / "uci/a_01.csv").read_bytes(),
        check=True,
        capture_output=True,
    )
    lines = [json.loads(line) for line in out.stdout.decode().splitlines()]
    stream = decomp.Stream(brush=0.2)
    written, k, chunk = [], 0, 1
    while k < len(points):
        written += stream.push(points[k : k + chunk])
        k += chunk
        chunk = chunk % 40 + 7
    early = len(written)
    rest, summary = stream.finish()
    written += rest
    assert written == lines[:-1]
    assert summary == {key: lines[-1]["end"][key] for key in summary}
    assert summary["samples"] == len(points) and early >= 1
    one = decomp.Stream(brush=0.2)
    singly = [s for p in points for s in one.push(p)] + one.finish()[0]
    assert singly == written
    with pytest.raises(decomp.DecompError, match="drawing_area= or brush="):
        decomp.Stream()
    with pytest.raises(decomp.DecompError, match="finished"):
        stream.push(points[:3])


def test_a_stream_with_a_model_labels_as_decomp_stream_does(tmp_path):
    """A model of the fixture letters given as a path or as a Classifier: the segment and label
    dicts (in order) are the lines `decomp stream --model` writes, the last labelling the whole
    reading; a model of another set is refused."""
    model = tmp_path / "m.json"
    subprocess.run([cli(), "classify", "train", str(FIXTURES / "uci"), "--out", str(model)], check=True, capture_output=True)
    out = subprocess.run(
        [cli(), "stream", "--brush", "0.45", "--model", str(model)],
        input=(FIXTURES / "uci/h_02.csv").read_bytes(),
        check=True,
        capture_output=True,
    )
    lines = [json.loads(line) for line in out.stdout.decode().splitlines()]
    points = letter("uci/h_02.csv")
    for given in [str(model), decomp.Classifier.from_json(model.read_text())]:
        stream = decomp.Stream(brush=0.45, model=given)
        written, k = [], 0
        while k < len(points):
            written += stream.push(points[k : k + 13])
            k += 13
        rest, _ = stream.finish()
        written += rest
        assert written == lines[:-1]
    labels = [w for w in written if "label" in w]
    assert len(labels) >= 2 and labels[-1]["final"] is True and labels[-1]["label"] == "h"
    with pytest.raises(decomp.DecompError, match="set `minjerk-51`"):
        decomp.Stream(brush=0.45, set="minjerk-7", model=str(model))
    with pytest.raises(decomp.DecompError, match="Classifier or the path"):
        decomp.Stream(brush=0.45, model=3)
