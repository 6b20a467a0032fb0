"""Decompose a corpus on a Dask cluster: here a LocalCluster of two worker processes on
loopback; on a real cluster, pass the scheduler's address to ``Client`` instead (every worker
needs ``decomp`` installed, e.g. ``pip install ./decomp-py`` in the workers' environment).

    python decomp-py/examples/dask_corpus.py [FOLDER_OF_CSV]

Prints the segment counts and checks that they equal ``decompose_many`` on one machine.
"""

import pathlib
import sys

import numpy as np

import decomp


def read(path):
    return np.loadtxt(path, delimiter=",", skiprows=1)


def on_cluster(client, arrays, **options):
    """Each demonstration a task: ``client.map`` ships the arrays, the workers decompose them,
    and the results (which pickle as their JSON) come back in order."""
    futures = client.map(lambda a: decomp.decompose(a, **options), arrays, pure=False)
    return client.gather(futures)


def main():
    from distributed import Client, LocalCluster

    here = pathlib.Path(__file__).resolve().parents[2]
    folder = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else here / "tests/fixtures/uci"
    files = sorted(p for p in folder.glob("*.csv") if not p.name.startswith("_"))
    arrays = [read(p) for p in files]
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        results = on_cluster(client, arrays, set="minjerk-51", strategy="refined")
    local = decomp.decompose_many(arrays, set="minjerk-51", strategy="refined", jobs=2)
    same = [r.to_json() for r in results] == [r.to_json() for r in local]
    for path, r in zip(files, results):
        print(f"{path.name}: {len(r.segments)} segments")
    print(f"{len(results)} demonstrations on the cluster; identical to decompose_many: {same}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
