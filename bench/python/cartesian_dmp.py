"""movement_primitives' CartesianDMP on pose demonstrations, measured as decomp's
`decomp-eval --example pose_dmp` measures its own Cartesian DMPs: each demonstration learned
from itself (`imitate`), rolled out open loop over its own duration and rate from its own start
to its own goal, and the errors at its samples. Prints one markdown row per folder and weight
count: position max error (median and 90th percentile, % of the chord), angular max error
(median and 90th percentile, degrees), mean learn and rollout times.

    python -m pip install movement_primitives numpy scipy pytransform3d
    python bench/python/cartesian_dmp.py [--basis 10,30] DIR...

The files are `t,x,y,z,qx,qy,qz,qw` CSV (`pose_dmp write DIR` makes them). docs/quality.md,
"Orientation DMPs", has the figures.
"""

import argparse
import glob
import os
import time

import numpy as np
from movement_primitives.dmp import CartesianDMP


def angle_between(a, b):
    """Angles (radians) between unit quaternions given as rows [w, x, y, z]."""
    d = np.abs(np.sum(a * b, axis=1)).clip(0.0, 1.0)
    return 2.0 * np.arccos(d)


def measure(path, basis):
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    t = data[:, 0] - data[0, 0]
    positions = data[:, 1:4]
    # pytransform3d writes quaternions scalar first.
    q = data[:, [7, 4, 5, 6]]
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    n = len(t)
    dt = t[-1] / (n - 1)
    y = np.hstack([positions, q])
    dmp = CartesianDMP(execution_time=t[-1], dt=dt, n_weights_per_dim=basis)
    clock = time.perf_counter()
    dmp.imitate(t, y)
    learn = time.perf_counter() - clock
    clock = time.perf_counter()
    _, out = dmp.open_loop()
    rollout = time.perf_counter() - clock
    m = min(n, len(out))
    chord = np.linalg.norm(positions[-1] - positions[0])
    position = np.linalg.norm(out[:m, :3] - positions[:m], axis=1).max()
    angle = angle_between(out[:m, 3:], q[:m]).max()
    return 100.0 * position / chord, np.degrees(angle), learn, rollout


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--basis", default="10,30")
    parser.add_argument("dirs", nargs="+")
    args = parser.parse_args()
    print("| data | basis | learned | position max error, median / 90th pct "
          "| angular max error, median / 90th pct | learn | rollout |")
    print("|---|---|---|---|---|---|---|")
    for folder in args.dirs:
        files = sorted(glob.glob(os.path.join(folder, "*.csv")))
        for basis in [int(b) for b in args.basis.split(",")]:
            rows = np.array([measure(f, basis) for f in files])
            pos, ang = rows[:, 0], rows[:, 1]
            print(f"| {os.path.basename(os.path.normpath(folder))} | {basis} | {len(files)} "
                  f"| {np.percentile(pos, 50, method='nearest'):.3f} / "
                  f"{np.percentile(pos, 90, method='nearest'):.3f} % "
                  f"| {np.percentile(ang, 50, method='nearest'):.3f} / "
                  f"{np.percentile(ang, 90, method='nearest'):.3f} deg "
                  f"| {1e3 * rows[:, 2].mean():.2f} ms | {1e3 * rows[:, 3].mean():.2f} ms |")


if __name__ == "__main__":
    main()
