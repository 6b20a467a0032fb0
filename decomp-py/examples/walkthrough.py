"""A walk through the package, as a notebook would take it: read a real file, decompose it, look
at the segments as a table and a picture, learn a primitive set from a corpus, recognise letters,
and run a learned DMP to a new goal.

    python decomp-py/examples/walkthrough.py [OUT_FOLDER]

Reads the UCI letters shipped in ``data/uci_chartraj`` (CC BY 4.0, see ``data/README.md``) and
writes ``a_01.png``, ``a_01.svg``, ``primitives.png`` and ``learned.ron`` into OUT_FOLDER
(default: a temporary folder). pandas and matplotlib are optional dependencies of the package;
this walk through uses both (``pip install pandas matplotlib``).
"""

import pathlib
import sys
import tempfile
from typing import Optional

import matplotlib

matplotlib.use("Agg")  # no window: the pictures go to files
import matplotlib.pyplot as plt
import numpy as np

import decomp

ROOT = pathlib.Path(__file__).resolve().parents[2]
LETTERS = ROOT / "data" / "uci_chartraj"


def main(out: Optional[pathlib.Path] = None) -> dict[str, float]:
    out = out or pathlib.Path(tempfile.mkdtemp(prefix="decomp-walkthrough-"))
    out.mkdir(parents=True, exist_ok=True)

    # 1. Read a file as the command line reads it, and decompose it.
    demo = decomp.read(LETTERS / "a_01.csv")
    print(demo)
    drawing = decomp.decompose(demo, set="minjerk-51", strategy="optimal")
    print(drawing)
    letter = drawing[0]
    print(f"max error {letter.max_error:.3f} ({letter.max_error / letter.brush:.2f} brush), "
          f"{letter.iterations} iterations, stopped: {letter.termination}")

    # 2. The segments as a table, and the reading as a picture (matplotlib and SVG).
    table = drawing.to_dataframe()
    print(table[["segment", "start", "end", "primitive", "scale", "angle", "max_error"]])
    ax = drawing.plot()
    ax.figure.savefig(out / "a_01.png", dpi=100)
    (out / "a_01.svg").write_text(drawing.svg())
    decomp.plot_set("minjerk-7").savefig(out / "primitives.png", dpi=100)

    # 3. A corpus: the first five of each letter to learn from, the rest to test on.
    files = sorted(p for p in LETTERS.glob("*.csv") if not p.name.startswith("_"))
    train = [p for p in files if int(p.stem.split("_")[1]) <= 5]
    test = [p for p in files if int(p.stem.split("_")[1]) > 5]
    strokes = {p: decomp.read(p).strokes[0] for p in files}
    readings = decomp.decompose_many([strokes[p] for p in test], set="minjerk-51", jobs=2)
    mean = float(np.mean([r.movements for r in readings if isinstance(r, decomp.Result)]))
    print(f"{len(test)} held-out letters, {mean:.2f} segments each with minjerk-51")

    # 4. Learn a repertoire of 12 primitives from the training letters; it reads the held-out
    #    ones like any set, and its RON text is a set file for the command line.
    learned = decomp.learn([strokes[p] for p in train], 12, rounds=4, seed=1)
    (out / "learned.ron").write_text(learned.ron)
    again = decomp.decompose_many([strokes[p] for p in test], set=learned.set, jobs=2)
    mean_learned = float(np.mean([r.movements for r in again if isinstance(r, decomp.Result)]))
    print(f"learned set of {len(learned.set)}: {mean_learned:.2f} segments each")

    # 5. Recognise letters from their decompositions alone.
    model = decomp.Classifier.train([strokes[p] for p in train],
                                    [p.stem.split("_")[0] for p in train], set="minjerk-51")
    predictions = model.predict_many([strokes[p] for p in test])
    right = sum(q.label == p.stem.split("_")[0] for q, p in zip(predictions, test))
    accuracy = right / len(test)
    print(f"recognised {right} of {len(test)} held-out letters ({100 * accuracy:.1f} %)")

    # 6. A DMP learned from a letter, run from a new start to a new goal.
    dmps = decomp.dmp_learn([strokes[LETTERS / "c_01.csv"]], names=["c"])
    times, positions, _ = dmps.rollout(0, [0.0, 0.0], [2.0, 1.0], 1.5, 0.01)
    print(f"rollout of `c`: {len(times)} samples, ends {np.linalg.norm(positions[-1] - [2, 1]):.1e} "
          "from its goal")
    plt.close("all")
    print(f"pictures and the learned set in {out}")
    return {"segments": mean, "segments_learned": mean_learned, "accuracy": accuracy}


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else None)
