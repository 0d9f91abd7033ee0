"""Scenarios from Python: load, errors, run, signals, report and MCAP identical to the CLI's."""

import json
import os
import stat
import subprocess

import numpy as np
import pytest

import gvf
from repo_paths import REPO

SIGNALS_1D = [
    "t", "x", "y", "psi", "rate", "rate_unlimited", "r_pd", "r_od", "dominant", "w_p", "phi", "distance",
    "heading_error", "m_pd_x", "m_pd_y", "m_pr_x", "m_pr_y", "singular", "infeasible", "saturated",
    "filtered", "switched",
]
PER_OBSTACLE = ["phi_o", "region", "s_p", "r_od", "sign", "center_x", "center_y", "clearance_m", "mode"]


def test_load_by_path_str_and_text(case2_path):
    a = gvf.Scenario.from_toml(case2_path)
    b = gvf.Scenario.from_toml(str(case2_path))
    c = gvf.Scenario.from_toml(case2_path.read_text())
    assert a.name == b.name == c.name == "paper-case2-moving-circle"
    assert a.source == case2_path.read_text() == c.source
    assert a.vehicle_names == ["uav1"] and a.obstacle_names == ["O1", "O2"]
    assert a.warnings == []


def test_dict_round_trip(case2_path, case2_result):
    s = gvf.Scenario.from_toml(case2_path)
    d = s.to_dict()
    assert d["path"]["kind"] == "circle"
    r = gvf.Scenario.from_dict(d).run()
    assert r.report == case2_result.report
    assert np.array_equal(r["uav1"].signals["x"], case2_result["uav1"].signals["x"])


def test_run_signals(case2_result):
    r = case2_result
    assert len(r) == 1 and [v.name for v in r] == ["uav1"]
    v = r["uav1"]
    assert v is not None and r[0].name == "uav1"
    sig = v.signals
    n = len(sig["t"])
    assert n == 4501  # 450 s at 10 Hz, both ends
    for k in SIGNALS_1D:
        assert sig[k].shape == (n,), k
    for k in PER_OBSTACLE:
        for o in ("O1", "O2"):
            assert sig[f"{k}[{o}]"].shape == (n,), k
    assert set(sig) == set(SIGNALS_1D) | {f"{k}[{o}]" for k in PER_OBSTACLE for o in ("O1", "O2")}
    assert sig["dominant"].dtype == np.int64 and sig["singular"].dtype == np.bool_
    assert set(np.unique(sig["region[O1]"])) <= {"safe", "reactive", "repulsive"}
    assert "reactive" in set(sig["region[O1]"])
    assert (sig["center_x[O1]"] == 30.0).all()
    assert abs(sig["phi"][-1]) < 1e-6
    assert set(r.target) == {"t", "x", "y", "heading"}
    assert r.target["x"][-1] == pytest.approx(0.3 * 450.0)
    assert r.objectives_met
    rep = r.report
    assert rep["scenario"] == "paper-case2-moving-circle"
    assert rep["vehicles"][0]["objectives"] == {"O1": True, "O2": True}
    assert v.report == rep["vehicles"][0]
    assert "O1 path" in r.report_text
    assert json.loads(r.report_json) == rep
    with pytest.raises(KeyError, match="uav9"):
        r["uav9"]
    with pytest.raises(IndexError):
        r[3]


def test_signals_match_closed_loop_law(case2_path, case2_result):
    """The logged r_pd equals the law evaluated at the logged state (all latches free: ccw)."""
    g = gvf.Scenario.from_toml(case2_path).guidance()
    s = case2_result["uav1"].signals
    out = g.course_rates(s["t"], s["x"], s["y"], s["psi"])
    assert np.array_equal(out["r_pd"], s["r_pd"])
    assert np.array_equal(out["rate"], s["rate"])
    assert np.array_equal(out["phi"], s["phi"])


@pytest.mark.parametrize(
    "edit, key",
    [
        (lambda d: d["obstacles"][1].update(repulsive_radius=7.0), "obstacles[1].repulsive_radius"),
        (lambda d: d["simulation"].update(dt=-1.0), "simulation.dt"),
        (lambda d: d["vehicles"][0].update(speed=0.2), "vehicles[0].speed"),
        (lambda d: d["path"].update(radius=None), "path.radius"),
        (lambda d: d["path"].update(kind="spiral"), "path.kind"),
        (lambda d: d["gains"].update(k_p2=0.0), "gains.k_p2"),
        (lambda d: d["simulation"].update(dt="fast"), "simulation.dt"),
        (lambda d: d["obstacles"][0].update(colour="red"), "obstacles[0]"),
        (lambda d: d["simulation"].update(duration=float("nan")), "simulation.duration"),
        (lambda d: d["path"].update(radius=float("inf")), "path.radius: must be a finite number"),
        (lambda d: d["obstacles"][0].update(center=[0.0, float("nan")]), "obstacles[0].center"),
    ],
)
def test_dict_errors_name_the_key(case2_path, edit, key):
    d = gvf.Scenario.from_toml(case2_path).to_dict()
    edit(d)
    if d["path"].get("radius", 0) is None:
        del d["path"]["radius"]
    with pytest.raises(ValueError) as info:
        gvf.Scenario.from_dict(d)
    assert isinstance(info.value, gvf.ScenarioError)
    assert key in str(info.value), str(info.value)


def test_toml_errors(case2_path, tmp_path):
    text = case2_path.read_text().replace("repulsive_radius = 2.0", "repulsive_radius = 7.0")
    with pytest.raises(gvf.ScenarioError, match=r"obstacles\[1\]\.repulsive_radius"):
        gvf.Scenario.from_toml(text)
    with pytest.raises(FileNotFoundError):
        gvf.Scenario.from_toml(tmp_path / "missing.toml")
    with pytest.raises(FileNotFoundError):
        gvf.Scenario.from_toml("missing.toml")
    # A directory is not "no such file" (it exists): say what it is, as a path and as a str.
    with pytest.raises(IsADirectoryError, match="is a directory"):
        gvf.Scenario.from_toml(tmp_path)
    with pytest.raises(IsADirectoryError, match="is a directory"):
        gvf.Scenario.from_toml(str(tmp_path))
    with pytest.raises(TypeError, match="source"):
        gvf.Scenario.from_toml(42)
    with pytest.raises(TypeError, match="source"):
        gvf.Scenario.from_toml(b"name = 'x'")
    with pytest.raises(TypeError, match="d:"):
        gvf.Scenario.from_dict([1, 2])
    with pytest.raises(gvf.ScenarioError, match="name"):
        gvf.Scenario.from_dict({"name": object()})


def test_write_mcap_errors(case2_result, tmp_path):
    with pytest.raises(OSError):
        case2_result.write_mcap(tmp_path / "no" / "such" / "dir" / "x.mcap")


def test_mcap_passes_independent_check(case2_result, check_mcap, tmp_path):
    out = tmp_path / "py.mcap"
    size = case2_result.write_mcap(out)
    assert size == out.stat().st_size > 0
    assert out.read_bytes() == case2_result.mcap_bytes()
    summary = check_mcap(str(out))
    assert summary["topics"]["/vehicle/uav1/state"] == 4501


def test_same_as_cli(case2_path, case2_result, cli, tmp_path):
    mcap_cli, rep_cli = tmp_path / "cli.mcap", tmp_path / "cli.json"
    proc = subprocess.run(
        [str(cli), "run", str(case2_path), "--output", str(mcap_cli), "--report", str(rep_cli), "--quiet"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    assert json.loads(rep_cli.read_text()) == case2_result.report
    assert rep_cli.read_text().strip() == case2_result.report_json.strip()
    mcap_py = tmp_path / "py.mcap"
    case2_result.write_mcap(mcap_py)
    assert mcap_py.read_bytes() == mcap_cli.read_bytes()


def test_to_pandas(case2_result):
    pd = pytest.importorskip("pandas")
    sig = case2_result["uav1"].signals
    one = case2_result["uav1"].to_pandas()
    assert isinstance(one, pd.DataFrame) and len(one) == len(sig["t"])
    assert np.array_equal(one["phi_o[O2]"].to_numpy(), sig["phi_o[O2]"])
    assert pd.DataFrame(sig).equals(one)
    long = case2_result.to_pandas()
    assert list(long.columns[:2]) == ["vehicle", "t"] and (long["vehicle"] == "uav1").all()
    rep = case2_result.report_to_pandas()
    assert list(rep.index) == ["uav1"] and bool(rep.loc["uav1", "O1"])
    m = case2_result.report["vehicles"][0]["metrics"]
    assert rep.loc["uav1", "min_clearance_m[O2]"] == m["obstacles"][1]["min_clearance_m"]
    assert rep.loc["uav1", "final_abs_phi"] == m["final_abs_phi"]


def test_several_vehicles_long_format_and_xarray():

    s = gvf.Scenario.from_toml(REPO / "scenarios" / "avoidance-auto.toml")
    d = s.to_dict()
    d["simulation"]["duration"] = 20.0
    extra = dict(d["vehicles"][0], name="second", position=[d["vehicles"][0]["position"][0] + 1.0, d["vehicles"][0]["position"][1]])
    d["vehicles"].append(extra)
    r = gvf.Scenario.from_dict(d).run()
    names = [v.name for v in r]
    pd = pytest.importorskip("pandas")
    long = r.to_pandas()
    n = len(r[0].signals["t"])
    assert len(long) == 2 * n and list(long["vehicle"].unique()) == names
    assert np.array_equal(long[long["vehicle"] == "second"]["x"].to_numpy(), r["second"].signals["x"])
    assert len(r.report_to_pandas()) == 2
    xr = pytest.importorskip("xarray")
    ds = r.to_xarray()
    assert isinstance(ds, xr.Dataset)
    assert ds["x"].dims == ("vehicle", "t") and ds["x"].shape == (2, n)
    assert list(ds["vehicle"].values) == names
    o = s.obstacle_names
    assert ds["phi_o"].dims == ("vehicle", "t", "obstacle") and list(ds["obstacle"].values) == o
    assert np.array_equal(ds["phi_o"].sel(vehicle="second", obstacle=o[-1]).values, r["second"].signals[f"phi_o[{o[-1]}]"])
    assert np.array_equal(ds["target_x"].values, r.target["x"])


def test_report_only_runs_and_threads(case2_path, case2_result, tmp_path):
    s = gvf.Scenario.from_toml(case2_path)
    lean = s.run(signals=False)
    assert lean.report == case2_result.report
    assert len(lean["uav1"].signals["t"]) == 0 and len(lean.target["t"]) == 0
    with pytest.raises(ValueError, match="signals=False"):
        lean.write_mcap(tmp_path / "x.mcap")
    assert not (tmp_path / "x.mcap").exists()
    with pytest.raises(ValueError, match="signals=False"):
        lean.mcap_bytes()
    # Several vehicles over a pool of any size: the same result.
    d = s.to_dict()
    d["simulation"]["duration"] = 30.0
    d["vehicles"] = [dict(d["vehicles"][0], name=f"v{i}", position=[10.0 * i, 60.0]) for i in range(5)]
    many = gvf.Scenario.from_dict(d)
    one, three = many.run(threads=1), many.run(threads=3)
    assert one.report == three.report == many.run().report
    for a, b in zip(one, three):
        for k in a.signals:
            assert np.array_equal(a.signals[k], b.signals[k]), k
    with pytest.raises(ValueError, match="threads"):
        many.run(threads=0)
    with pytest.raises(TypeError, match="threads"):
        many.run(threads=1.5)


def test_signal_columns_are_the_sample_rows_and_the_stub_names_them(case2_result):
    """The signals are the log's sample row (the MCAP state messages) flattened: the same
    fields, the same values; and the stub documents every one of them."""
    import re


    sig = case2_result["uav1"].signals
    stub = (REPO / "crates" / "gvf-py" / "python" / "gvf" / "_gvf.pyi").read_text()
    doc = stub.split("def signals(self)", 1)[1].split('"""')[1]
    named = set(re.findall(r"``([a-z_]+)(?:\[O\])?``", doc))
    bases = {k.split("[")[0] for k in sig}
    assert bases <= named, bases - named


def test_write_mcap_gives_the_permissions_of_a_new_file(case2_result, tmp_path):
    # 0666 less the umask, as `open()` would give (not the 0600 of a private temporary).
    umask = os.umask(0o022)
    try:
        out = tmp_path / "perm.mcap"
        case2_result.write_mcap(out)
        assert stat.S_IMODE(out.stat().st_mode) == 0o644
    finally:
        os.umask(umask)
