"""gvf.Sweep: the table of a sweep as NumPy columns equal to the CLI's CSV and to the runs done
alone, errors naming the key, Ctrl-C as KeyboardInterrupt (Sweep.run and Scenario.run), and a
Dask LocalCluster giving the local table bit for bit."""

from __future__ import annotations

import csv
import math
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import gvf
from repo_paths import REPO


CASE1 = REPO / "scenarios" / "paper-case1-static-sinusoid.toml"

GRID = """
[sweep]
[sweep.start]
x = [55.0, 95.0, 5]
y = [-30.0, 10.0, 3]
heading = [0.0, 3.0]
[[sweep.vary]]
key = "obstacles[1].circulation"
values = ["ccw", "auto"]
"""

RANDOM = """
[sweep]
mode = "random"
samples = 120
seed = 5
[sweep.start]
x = [0.0, 100.0]
y = [-40.0, 40.0]
heading = "uniform"
"""


def case1(sweep: str, duration: str = "60.0") -> str:
    return CASE1.read_text().replace("duration = 250.0", f"duration = {duration}") + sweep


def same_table(a, b):
    assert list(a) == list(b)
    for k in a:
        assert a[k].dtype == b[k].dtype, k
        assert a[k].tobytes() == b[k].tobytes(), k


def test_table_columns_and_runs_done_alone():
    s = gvf.Sweep.from_toml(case1(GRID))
    assert len(s) == 60
    r = s.run(progress=False)
    assert len(r) == 60 and [c for c, _ in s.columns] == list(r.table)
    assert r.table["index"].tolist() == list(range(60))
    assert r.table["obstacles[1].circulation"].tolist()[:2] == ["ccw", "auto"]
    assert r.summary["complete"] and r.summary["completed"] == 60
    for i in (0, 17, 59):
        alone = r.scenario(i).run().report["vehicles"][0]
        m = alone["metrics"]
        assert r.table["O1"][i] == alone["objectives"]["O1"]
        assert r.table["final_abs_phi"][i] == m["final_abs_phi"]
        assert r.table["control_effort"][i] == m["control_effort"]
        assert r.table["obstacles[0].min_clearance_m"][i] == m["min_clearance_m"][0]
        t = m["convergence_time_s"]
        assert (math.isnan(r.table["convergence_time_s"][i]) and t is None) or r.table["convergence_time_s"][i] == t
    # Thread count does not matter; progress callbacks see the count grow.
    seen = []
    same_table(r.table, s.run(threads=1, progress=lambda done, total: seen.append((done, total))).table)
    assert all(t == 60 for _, t in seen)
    df = r.to_pandas()
    assert len(df) == 60 and df["outcome"].isin(["converged", "circling", "rejoining", "repulsive", "diverged"]).all()


def test_from_dict_is_from_toml():
    tomllib = pytest.importorskip("tomllib")  # Python >= 3.11
    d = tomllib.loads(case1(RANDOM))
    same_table(
        gvf.Sweep.from_dict(d).run(progress=False).table,
        gvf.Sweep.from_toml(case1(RANDOM)).run(progress=False).table,
    )


def test_table_equals_the_cli_csv(cli, tmp_path):
    f = tmp_path / "s.toml"
    f.write_text(case1(GRID))
    out = tmp_path / "t.csv"
    p = subprocess.run([str(cli), "sweep", str(f), "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader(out.open()))
    r = gvf.Sweep.from_toml(str(f)).run(progress=False)
    for name, kind in gvf.Sweep.from_toml(str(f)).columns:
        col = [row[name] for row in rows]
        if kind == "float":
            want = np.array([float(x) if x else np.nan for x in col])
            assert np.array_equal(want, r.table[name], equal_nan=True), name
        elif kind == "int":
            assert [int(x) for x in col] == r.table[name].tolist(), name
        elif kind == "bool":
            assert [x == "true" for x in col] == r.table[name].tolist(), name
        else:
            assert col == r.table[name].tolist(), name


@pytest.mark.parametrize(
    "spec,key",
    [
        ('[sweep]\n[[sweep.vary]]\nkey = "gains.k_o3"\nvalues = [0.1]', "gains.k_o3"),
        ('[sweep]\n[[sweep.vary]]\nkey = "obstacles[4].circulation"\nvalues = ["cw"]', "obstacles[4].circulation"),
        ('[sweep]\nmode = "random"\nsamples = 0\n[sweep.start]\nx = [0.0, 1.0]', "sweep.samples"),
    ],
)
def test_bad_specs_name_the_key(spec, key):
    with pytest.raises(gvf.ScenarioError, match=rf"^{key.replace('[', '.').replace(']', '.')}:"):
        gvf.Sweep.from_toml(case1("\n" + spec)).run(progress=False)


SMALL = """
[simulation]
duration = 30.0
[sweep]
[sweep.start]
x = [55.0, 95.0, 2]
y = [-30.0, 10.0, 2]
[[sweep.vary]]
key = "obstacles[*].circulation"
values = ["ccw", "hybrid"]
[[sweep.vary]]
key = "vehicles[0].max_turn_rate"
values = [{ unset = true }, 1.5]
"""


def test_base_is_found_relative_to_the_file_or_base_dir(tmp_path, monkeypatch):
    (tmp_path / "sweeps").mkdir()
    f = tmp_path / "sweeps" / "s.toml"
    f.write_text('base = "../case1.toml"\n' + SMALL)
    (tmp_path / "case1.toml").write_text(CASE1.read_text())
    s = gvf.Sweep.from_toml(f)
    assert len(s) == 2 * 2 * 2 * 2
    assert s.keys[-2:] == ["obstacles[*].circulation", "vehicles[0].max_turn_rate"]
    r = s.run(progress=False)
    assert list(r.table["obstacles[*].circulation"][:4]) == ["ccw", "ccw", "hybrid", "hybrid"]
    limit = r.table["vehicles[0].max_turn_rate"]
    assert np.isnan(limit[0]) and limit[1] == 1.5
    assert "max_turn_rate" not in s._inner.scenario_toml(0)
    assert "max_turn_rate = 1.5" in s._inner.scenario_toml(1)
    # The text is whole: it makes the same sweep anywhere (a Dask worker gets only the text).
    assert not any(line.startswith("base") for line in s.text.splitlines())
    same_table(gvf.Sweep.from_toml(s.text).run(progress=False).table, r.table)

    # From a dict: relative to base_dir, or to the working directory.
    d = {"base": "case1.toml", "sweep": {"start": {"x": [55.0, 95.0, 2]}}}
    assert len(gvf.Sweep.from_dict(d, base_dir=tmp_path)) == 2
    monkeypatch.chdir(tmp_path)
    assert len(gvf.Sweep.from_dict(d)) == 2
    assert len(gvf.Sweep.from_toml('base = "case1.toml"\n' + SMALL)) == 16


def test_bad_base_names_base(tmp_path):
    with pytest.raises(gvf.ScenarioError, match=r"^base: .*nope.toml: cannot read"):
        gvf.Sweep.from_dict({"base": "nope.toml", "sweep": {"start": {"x": [0.0, 1.0, 2]}}}, base_dir=tmp_path)
    (tmp_path / "a.toml").write_text('base = "a.toml"\n')
    with pytest.raises(gvf.ScenarioError, match=r"^base: .*cycle"):
        gvf.Sweep.from_toml(tmp_path / "a.toml")


def interrupt_after(seconds: float) -> threading.Timer:
    t = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    t.start()
    return t


def test_ctrl_c_interrupts_sweep_run():
    s = gvf.Sweep.from_toml(case1(RANDOM.replace("samples = 120", "samples = 100000"), duration="250.0"))
    timer = interrupt_after(1.0)
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        s.run(progress=False)
    timer.join()
    assert time.monotonic() - started < 10.0


def test_ctrl_c_interrupts_scenario_run():
    # 4e7 steps: minutes of work, stopped within a second of the signal.
    text = CASE1.read_text().replace("duration = 250.0", "duration = 800000.0\nlog_rate = 1.0")
    sc = gvf.Scenario.from_toml(text)
    timer = interrupt_after(0.5)
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        sc.run()
    timer.join()
    assert time.monotonic() - started < 5.0


def test_dask_local_cluster_gives_the_local_table():
    distributed = pytest.importorskip("distributed")
    s = gvf.Sweep.from_toml(case1(RANDOM))
    local = s.run(progress=False)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster, distributed.Client(cluster, timeout="60s") as client:
        remote = s.run(client=client, chunk=25)
    same_table(local.table, remote.table)
    assert local.summary == remote.summary
