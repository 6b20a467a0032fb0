"""Decompose a corpus on a Dask cluster: here a LocalCluster of two worker processes on
loopback; on a real cluster, pass the scheduler's address to ``Client`` instead (every worker
needs ``decomp`` installed, e.g. ``pip install ./decomp-py`` in the workers' environment).

    python decomp-py/examples/dask_corpus.py [FOLDER_OF_CSV]

Prints the segment counts and checks that they equal ``decompose_many`` on one machine.
"""

import pathlib
import sys
from typing import Any

import decomp


def on_cluster(client: Any, demonstrations: list[decomp.Demonstration], set: str, strategy: str) -> list[decomp.Drawing]:
    """Each demonstration a task: ``client.map`` ships them (read with ``decomp.read``, any
    layout the command line reads: a robot log's columns, a tablet's strokes), the workers
    decompose them, and the results (which pickle as their JSON) come back in order."""
    futures = client.map(lambda d: decomp.decompose(d, set, strategy), demonstrations, pure=False)
    results: list[decomp.Drawing] = client.gather(futures)
    return results


def main() -> int:
    from distributed import Client, LocalCluster

    here = pathlib.Path(__file__).resolve().parents[2]
    folder = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else here / "tests/fixtures/uci"
    files = sorted(p for p in folder.glob("*.csv") if not p.name.startswith("_"))
    arrays = [decomp.read(p) for p in files]
    # distributed has no type annotations: its two calls are checked by running them.
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",  # type: ignore[no-untyped-call]
                      dashboard_address=None) as cluster, Client(cluster) as client:  # type: ignore[no-untyped-call]
        results = on_cluster(client, arrays, "minjerk-51", "refined")
    local = decomp.decompose_many(arrays, set="minjerk-51", strategy="refined", jobs=2)
    same = [r.to_json() for r in results] == [r.to_json() for r in local]
    for path, r in zip(files, results):
        print(f"{path.name}: {r.movements} segments")
    print(f"{len(results)} demonstrations on the cluster; identical to decompose_many: {same}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
