"""End-to-end tests of `gvf-cli`: every shipped scenario runs and writes a valid log, the paper's
cases meet their objectives, and every class of bad input gets a one-line error naming the key,
exit status 2 and no output file."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from check_mcap import check_mcap
from gvf_cli import CASE1, CASE2, ROOT, cli

SCENARIOS = sorted((ROOT / "scenarios").glob("*.toml"))


def run_scenario(path: Path, tmp: Path, *extra: str):
    log = tmp / f"{path.stem}.mcap"
    report = tmp / f"{path.stem}.json"
    p = cli("run", str(path), "--output", str(log), "--report", str(report), *extra)
    return p, log, report


def test_scenarios_exist():
    names = {p.stem for p in SCENARIOS}
    assert {"paper-case1-static-sinusoid", "paper-case2-moving-circle"} <= names
    assert len(SCENARIOS) >= 7


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_every_scenario_runs_and_logs(path: Path, tmp_path: Path):
    assert path.read_text().lstrip().startswith("#"), "each scenario opens with a comment"
    p, log, report = run_scenario(path, tmp_path)
    assert p.returncode == 0, p.stderr
    assert "O1" in p.stdout and "O2" in p.stdout
    rep = json.loads(report.read_text())
    assert rep["vehicles"], rep
    for v in rep["vehicles"]:
        assert set(v["objectives"]) == {"O1", "O2"}
        for key in [
            "final_abs_phi", "max_abs_phi_after_convergence", "convergence_time_s", "min_clearance_m",
            "reactive_entries", "reactive_exits", "repulsive_entries", "max_abs_turn_rate",
            "control_effort", "saturated_fraction",
        ]:
            assert key in v["metrics"], key
    summary = check_mcap(log)
    assert summary["message_count"] > 0


@pytest.mark.parametrize("path", [CASE1, CASE2], ids=["case1", "case2"])
def test_paper_cases_meet_objectives(path: Path, tmp_path: Path):
    p, _, report = run_scenario(path, tmp_path, "--strict")
    assert p.returncode == 0, p.stdout + p.stderr
    rep = json.loads(report.read_text())
    (v,) = rep["vehicles"]
    assert v["objectives"] == {"O1": True, "O2": True}
    m = v["metrics"]
    assert m["repulsive_entries"] == 0
    assert min(m["min_clearance_m"]) > 0.5
    assert m["reactive_entries"] >= 2, "the approach must cross both obstacles' reactive areas"
    assert m["reactive_entries"] == m["reactive_exits"]
    assert m["final_abs_phi"] < 1e-6


def test_same_scenario_gives_identical_log(tmp_path: Path):
    a, b = tmp_path / "a.mcap", tmp_path / "b.mcap"
    assert cli("run", str(CASE2), "--output", str(a), "-q").returncode == 0
    assert cli("run", str(CASE2), "--output", str(b), "-q").returncode == 0
    assert a.read_bytes() == b.read_bytes()


def test_default_output_is_stem_in_cwd(tmp_path: Path):
    p = cli("run", str(CASE2), "-q", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "paper-case2-moving-circle.mcap").exists()


def test_check_validates_without_running(tmp_path: Path):
    p = cli("check", str(CASE2), cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert "22500 steps" in p.stdout
    assert not list(tmp_path.iterdir())


def test_strict_exits_3_when_an_objective_fails(tmp_path: Path):
    text = CASE2.read_text().replace("duration = 450.0", "duration = 5.0")
    sc = tmp_path / "short.toml"
    sc.write_text(text)
    p = cli("run", str(sc), "--output", str(tmp_path / "s.mcap"), "--strict")
    assert p.returncode == 3, p.stdout + p.stderr
    assert "FAIL" in p.stdout


BASE = CASE2.read_text()

BAD = {
    "unknown_key": (BASE.replace("radius = 6.0", "radius = 6.0\nradious = 2.0", 1), "path.radious"),
    "wrong_type": (BASE.replace("duration = 450.0", 'duration = "long"'), "simulation.duration"),
    "missing_value": (BASE.replace("radius = 6.0\n", "", 1), "path.radius"),
    "radii_order": (
        BASE.replace("repulsive_radius = 2.0", "repulsive_radius = 6.0"),
        "obstacles[1].repulsive_radius",
    ),
    "slower_than_target": (BASE.replace("velocity = [0.3, 0.0]", "velocity = [1.0, 0.0]"), "vehicles[0].speed"),
    "dt_zero": (BASE.replace("dt = 0.02", "dt = 0.0"), "simulation.dt"),
    "dt_negative": (BASE.replace("dt = 0.02", "dt = -0.02"), "simulation.dt"),
    "dt_above_duration": (BASE.replace("dt = 0.02", "dt = 500.0"), "simulation.dt"),
    "nan": (BASE.replace("heading = -1.5708", "heading = nan"), "vehicles[0].heading"),
    "inf": (BASE.replace("reactive_radius = 8.0", "reactive_radius = inf"), "obstacles[0].reactive_radius"),
    "negative_gain": (BASE.replace("k_o1 = 0.1", "k_o1 = -0.1"), "gains.k_o1"),
    "bad_toml": (BASE.replace("[simulation]", "[simulation"), ""),
}


@pytest.mark.parametrize("case", sorted(BAD), ids=sorted(BAD))
def test_bad_input_exit_2_no_file(case: str, tmp_path: Path):
    text, key = BAD[case]
    sc = tmp_path / "bad.toml"
    sc.write_text(text)
    out = tmp_path / "bad.mcap"
    p = cli("run", str(sc), "--output", str(out), "--report", str(tmp_path / "r.json"))
    assert p.returncode == 2, p.stdout + p.stderr
    lines = [ln for ln in p.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, p.stderr
    assert key in lines[0], lines[0]
    assert not out.exists() and not (tmp_path / "r.json").exists()
    assert sorted(x.name for x in tmp_path.iterdir()) == ["bad.toml"]


def test_bad_input_does_not_overwrite_existing_log(tmp_path: Path):
    sc = tmp_path / "bad.toml"
    sc.write_text(BAD["radii_order"][0])
    out = tmp_path / "keep.mcap"
    out.write_bytes(b"previous")
    assert cli("run", str(sc), "--output", str(out)).returncode == 2
    assert out.read_bytes() == b"previous"


def test_unreadable_file_exit_2(tmp_path: Path):
    p = cli("run", str(tmp_path / "missing.toml"), "--output", str(tmp_path / "x.mcap"))
    assert p.returncode == 2
    assert "missing.toml" in p.stderr and "cannot read" in p.stderr
    assert not (tmp_path / "x.mcap").exists()


def test_bad_usage_exit_2():
    assert cli("run").returncode == 2
    assert cli("frobnicate").returncode == 2


def test_unwritable_output_exit_1(tmp_path: Path):
    p = cli("run", str(CASE2), "--output", str(tmp_path / "no" / "such" / "dir" / "x.mcap"))
    assert p.returncode == 1, p.stderr
    assert "cannot write" in p.stderr


def test_overlapping_reactive_areas_warn_then_run(tmp_path: Path):
    text = BASE.replace("center = [40.0, 50.0]", "center = [33.0, 27.0]")
    sc = tmp_path / "overlap.toml"
    sc.write_text(text)
    p = cli("run", str(sc), "--output", str(tmp_path / "o.mcap"))
    assert p.returncode == 0, p.stderr
    assert "warning" in p.stderr and "overlapping reactive areas" in p.stderr
    assert (tmp_path / "o.mcap").exists()


@pytest.mark.parametrize("ext", ["svg", "png"])
def test_plot_is_written(ext: str, tmp_path: Path):
    fig = tmp_path / f"case1.{ext}"
    p = cli("run", str(CASE1), "--output", str(tmp_path / "c1.mcap"), "--plot", str(fig))
    assert p.returncode == 0, p.stderr
    data = fig.read_bytes()
    if ext == "png":
        assert data[:8] == b"\x89PNG\r\n\x1a\n"
    else:
        assert b"<svg" in data[:400] and b"paper-case1-static-sinusoid" in data
    assert sorted(x.name for x in tmp_path.iterdir()) == sorted(["c1.mcap", fig.name])


def test_plot_with_unknown_extension_is_usage_error(tmp_path: Path):
    p = cli("run", str(CASE1), "--output", str(tmp_path / "c1.mcap"), "--plot", str(tmp_path / "fig.gif"))
    assert p.returncode == 2
    assert "--plot" in p.stderr
    assert not list(tmp_path.iterdir())
