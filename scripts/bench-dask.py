"""Dask against a local run (the target: a 2-worker LocalCluster within 1.5x the local
time): the runs of scenarios/sweeps/case2-random-starts.toml (10,000 case-2 runs of 450 s) with
``Sweep.run(threads=2)`` and with ``Sweep.run(client=...)`` on a ``LocalCluster(n_workers=2,
threads_per_worker=1, processes=True)``, each timed from the call to the table (the cluster's
start is timed apart); the two tables must be the same bytes. Needs the gvf wheel and
``dask distributed`` (``scripts/test-all.sh`` builds ``.venv``):

    .venv/bin/python scripts/bench-dask.py [RUNS]

About 1 minute on a quiet 2-core machine.
"""

from __future__ import annotations

import os
import re
import sys
import time
from pathlib import Path

import distributed

import gvf

FILE = Path(__file__).resolve().parents[1] / "scenarios" / "sweeps" / "case2-random-starts.toml"


def main() -> None:
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 10000
    text, n = re.subn(r"(?m)^samples = 10000$", f"samples = {runs}", FILE.read_text())
    assert n == 1, "the sweep file's samples line"
    sweep = gvf.Sweep.from_toml(text)
    print(f"load: {os.getloadavg()}")
    t0 = time.perf_counter()
    local = sweep.run(threads=2, progress=False)
    t_local = time.perf_counter() - t0
    print(f"local, 2 threads: {runs} runs in {t_local:.2f} s ({runs / t_local:.0f} runs/s)")
    t0 = time.perf_counter()
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster, distributed.Client(cluster, timeout="60s") as client:
        print(f"cluster started in {time.perf_counter() - t0:.2f} s")
        t0 = time.perf_counter()
        remote = sweep.run(client=client, progress=False)
        t_dask = time.perf_counter() - t0
    print(f"Dask, 2 workers: {runs} runs in {t_dask:.2f} s ({runs / t_dask:.0f} runs/s), {t_dask / t_local:.2f}x local")
    same = all(local.table[k].tobytes() == remote.table[k].tobytes() for k in local.table)
    print(f"tables identical: {same and local.summary == remote.summary}")
    print(f"load: {os.getloadavg()}")


if __name__ == "__main__":
    main()
