"""Recognise handwritten letters from their decompositions: train a ``decomp.Classifier`` on
one demonstration of each letter, label the others, and print the accuracy and the mistakes.

    python decomp-py/examples/classify_letters.py [FOLDER]

FOLDER holds CSV files named ``LABEL_NN.csv`` (default: the repository's 40 UCI letters,
``tests/fixtures/uci``; ``data/uci_chartraj`` has 10 of each of 20 letters).
"""

import collections
import pathlib
import sys
from typing import Optional, Union

import numpy as np
import numpy.typing as npt

import decomp

Folder = Union[str, pathlib.Path]


def letters(folder: Folder) -> list[tuple[str, npt.NDArray[np.float64]]]:
    """(label, samples) of every ``LABEL_NN.csv`` in ``folder``, in file order, read as the
    command line reads them (``decomp.read``)."""
    files = sorted(p for p in pathlib.Path(folder).glob("*.csv") if not p.name.startswith("_"))
    return [(p.name.split("_")[0], decomp.read(p).strokes[0]) for p in files]


def main(folder: Optional[Folder] = None) -> tuple[int, int]:
    root = pathlib.Path(__file__).resolve().parents[2]
    data = letters(folder or root / "tests" / "fixtures" / "uci")
    # The first demonstration of each letter is the reference, the rest are classified.
    seen: set[str] = set()
    train: list[tuple[str, npt.NDArray[np.float64]]] = []
    test: list[tuple[str, npt.NDArray[np.float64]]] = []
    for label, points in data:
        (test if label in seen else train).append((label, points))
        seen.add(label)
    model = decomp.Classifier.train([p for _, p in train], [l for l, _ in train], set="minjerk-51")
    predictions = model.predict_many([p for _, p in test])
    right = sum(p.label == l for p, (l, _) in zip(predictions, test))
    mistakes = collections.Counter((l, p.label) for p, (l, _) in zip(predictions, test) if p.label != l)
    print(f"{model!r}")
    print(f"{right} of {len(test)} right ({100.0 * right / max(len(test), 1):.1f} %)")
    for (truth, given), n in mistakes.most_common():
        print(f"  {truth} read as {given}: {n}")
    return right, len(test)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None)
