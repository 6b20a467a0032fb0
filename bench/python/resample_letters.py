"""Letters of 1000 samples for timing the strategies on longer demonstrations (L1000 in
docs/algorithm.md, Section 8): the first 60 of the pbdlib files `*_demo01..03.csv` and the
first 60 of the UCI files `[a-z]_01..03.csv` (sorted by name), each resampled to 1000 samples
by linear interpolation over the sample index. Standard library only.

    python3 bench/python/resample_letters.py ../shared/data OUT
"""

import csv
import glob
import os
import sys


def resampled(points, m):
    """`points` (a list of (x, y)) at m evenly spaced fractional sample indices."""
    n = len(points)
    out = []
    for k in range(m):
        t = k * (n - 1) / (m - 1)
        i = min(int(t), n - 2)
        f = t - i
        out.append(tuple(points[i][c] * (1 - f) + points[i + 1][c] * f for c in range(2)))
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: resample_letters.py SHARED_DATA OUT")
    data, out = sys.argv[1], sys.argv[2]
    files = sorted(glob.glob(os.path.join(data, "pbdlib_2dletters", "*_demo0[1-3].csv")))[:60]
    files += sorted(glob.glob(os.path.join(data, "uci_chartraj", "[a-z]_0[1-3].csv")))[:60]
    if len(files) != 120:
        sys.exit(f"{data}: expected 120 letter files, found {len(files)}")
    os.makedirs(out, exist_ok=True)
    for path in files:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))[1:]
        points = [(float(r[0]), float(r[1])) for r in rows]
        name = os.path.basename(os.path.dirname(path))[:4] + "_" + os.path.basename(path)
        with open(os.path.join(out, name), "w") as f:
            f.write("x,y\n")
            for x, y in resampled(points, 1000):
                f.write(f"{x!r},{y!r}\n")


if __name__ == "__main__":
    main()
