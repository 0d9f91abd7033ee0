"""End-to-end tests of `gvf-cli` with the independent log checker: every shipped scenario runs and
writes a log whose every message decodes with Foxglove's published descriptors. The commands'
success paths, exit statuses and bad input are tested in `crates/gvf-cli/tests/cli.rs`."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from check_mcap import check_mcap
from gvf_cli import ROOT, cli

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
