"""What the Python package costs over the solver, on this machine (docs/benchmarks.md).

    python decomp-py/examples/bench_overhead.py DATA_FOLDER DECOMP_BINARY

1. ``decompose_many(..., jobs=2)`` over every CSV of DATA_FOLDER against
   ``decomp batch DATA_FOLDER --jobs 2`` (fastest of 5 runs each; the batch also reads the files
   and writes a JSON result per file, so the Python figure is given with and without reading).
2. ``decompose`` of a 300-sample array (the first file resampled), fastest of 300 calls, against
   the solver's own time for the same array reported by ``decomp eval`` is not comparable, so the
   Rust figure comes from the bench crate: see docs/benchmarks.md for the command.
"""

import pathlib
import shutil
import subprocess
import sys
import tempfile
import time
from typing import Callable

import numpy as np
import numpy.typing as npt

import decomp


def fastest(f: Callable[[], object], runs: int) -> float:
    best = float("inf")
    for _ in range(runs):
        t0 = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    folder = pathlib.Path(sys.argv[1])
    binary = sys.argv[2]
    files = sorted(p for p in folder.glob("*.csv") if not p.name.startswith("_"))

    def read() -> list[npt.NDArray[np.float64]]:
        return [np.loadtxt(p, delimiter=",", skiprows=1) for p in files]

    arrays = read()
    solve = fastest(lambda: decomp.decompose_many(arrays, set="minjerk-51", jobs=2), 5)
    both = fastest(lambda: decomp.decompose_many(read(), set="minjerk-51", jobs=2), 5)
    out = tempfile.mkdtemp()

    def batch() -> None:
        shutil.rmtree(out, ignore_errors=True)
        subprocess.run([binary, "batch", str(folder), "--out", out, "--jobs", "2"], check=True,
                       capture_output=True)

    cli = fastest(batch, 5)
    shutil.rmtree(out, ignore_errors=True)
    print(f"{len(files)} files")
    print(f"decompose_many jobs=2: {solve:.3f} s (with np.loadtxt of every file: {both:.3f} s)")
    print(f"decomp batch --jobs 2: {cli:.3f} s (reads the files, writes a JSON result each)")
    print(f"ratio decompose_many / batch: {solve / cli:.2f} (with reading: {both / cli:.2f})")
    idx = np.linspace(0, len(arrays[0]) - 1, 300)
    a = np.column_stack([np.interp(idx, np.arange(len(arrays[0])), arrays[0][:, c]) for c in (0, 1)])
    s = decomp.load_set("minjerk-51")
    decomp.decompose(a, set=s)
    one = fastest(lambda: decomp.decompose(a, set=s), 300)
    print(f"decompose of a 300-sample array: {one * 1e6:.0f} us (fastest of 300)")
    np.savetxt("a300.csv", a, delimiter=",", header="x,y", comments="")
    print("the array is in a300.csv, for the solver's own time")


if __name__ == "__main__":
    main()
