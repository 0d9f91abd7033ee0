"""End-to-end tests of `gvf-cli sweep`: the same bytes whatever the thread count, bad sweep specs
rejected with the key before anything is written, Ctrl-C leaves whole rows and an incomplete
summary, and the logs of failed runs are valid MCAP."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import time
from pathlib import Path

import pytest

from check_mcap import check_mcap
from gvf_cli import CASE1, CLI, ROOT, cli

SWEEPS = sorted((ROOT / "scenarios" / "sweeps").glob("*.toml"))

# Case 1 shortened to 60 s so that a few dozen runs take a moment; starts from both sides of
# O2 include some that end circling in a reactive band.
SMALL = """
[sweep]
[sweep.start]
x = [55.0, 95.0, 5]
y = [-30.0, 10.0, 3]
heading = [0.0, 3.14159]
[[sweep.vary]]
key = "obstacles[1].circulation"
values = ["ccw", "auto"]
"""


def case1(tmp: Path, sweep: str, name: str = "s.toml") -> Path:
    text = CASE1.read_text().replace("duration = 250.0", "duration = 60.0")
    p = tmp / name
    p.write_text(text + sweep)
    return p


def test_same_bytes_whatever_the_thread_count(tmp_path: Path):
    f = case1(tmp_path, SMALL)
    out = {}
    for n in ("1", "2"):
        table, summary = tmp_path / f"t{n}.csv", tmp_path / f"s{n}.json"
        p = cli("sweep", str(f), "--out", str(table), "--summary", str(summary), "--threads", n)
        assert p.returncode == 0, p.stderr
        assert "60 runs" in p.stdout
        out[n] = (table.read_bytes(), summary.read_bytes())
    assert out["1"] == out["2"]
    rows = list(csv.DictReader((tmp_path / "t1.csv").open()))
    assert [int(r["index"]) for r in rows] == list(range(60))
    s = json.loads((tmp_path / "s1.json").read_text())
    assert s["complete"] and s["completed"] == s["runs"] == 60
    counts = {c["outcome"]: c["count"] for c in s["outcomes"]}
    assert sum(counts.values()) == 60
    for c in s["outcomes"]:
        assert c["count"] == sum(r["outcome"] == c["outcome"] for r in rows)
        lo, hi = c["wilson95"]
        assert 0.0 <= lo <= c["rate"] <= hi <= 1.0
        assert all(rows[i]["outcome"] == c["outcome"] for i in c["examples"])
    # A converged run met O1; no run counted converged entered a repulsive circle.
    for r in rows:
        if r["outcome"] == "converged":
            assert r["O1"] == "true" and r["repulsive_entries"] == "0"


BAD = [
    ('[[sweep.vary]]\nkey = "gains.k_o3"\nvalues = [0.1]', "gains.k_o3"),
    ('[[sweep.vary]]\nkey = "obstacles[5].reactive_radius"\nvalues = [1.0]', "obstacles[5].reactive_radius"),
    ('[[sweep.vary]]\nkey = "gains.k_o1"\nrange = [0.5, 0.1, 4]', "sweep.vary[0].range"),
    ('[[sweep.vary]]\nkey = "gains.k_o1"\nrange = [0.1, 0.5, 0]', "sweep.vary[0].range"),
    ('[[sweep.vary]]\nkey = "gains.k_o1"\nvalues = ["high"]', "gains.k_o1"),
    ('mode = "random"\nsamples = 0\n[sweep.start]\nx = [0.0, 1.0]', "sweep.samples"),
    # Some runs make the vehicle (1 m/s) slower than the target.
    ('[[sweep.vary]]\nkey = "target.velocity[0]"\nvalues = [0.0, 0.5, 1.5]', "vehicles[0].speed"),
]


@pytest.mark.parametrize("spec,key", BAD, ids=[k for _, k in BAD])
def test_bad_sweep_specs_exit_2_naming_the_key(tmp_path: Path, spec: str, key: str):
    extra = "[target]\nvelocity = [0.0, 0.0]\n" if "target" in spec else ""
    f = case1(tmp_path, f"\n{extra}[sweep]\n{spec}\n")
    out = tmp_path / "out.csv"
    p = cli("sweep", str(f), "--out", str(out), "--summary", str(tmp_path / "s.json"))
    assert p.returncode == 2, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), p.stderr
    assert f"{key}:" in lines[0], lines[0]
    assert sorted(x.name for x in tmp_path.iterdir()) == ["s.toml"]


def test_sigint_writes_whole_rows_and_an_incomplete_summary(tmp_path: Path):
    # 20,000 full-length case-1 runs: far more than can finish before the signal.
    f = tmp_path / "s.toml"
    f.write_text(
        CASE1.read_text()
        + '\n[sweep]\nmode = "random"\nsamples = 20000\nseed = 3\n[sweep.start]\nx = [0.0, 100.0]\ny = [-40.0, 40.0]\nheading = "uniform"\n'
    )
    table, summary = tmp_path / "t.csv", tmp_path / "s.json"
    proc = subprocess.Popen(
        [CLI, "sweep", str(f), "--out", str(table), "--summary", str(summary)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert proc.stderr is not None
    checked = proc.stderr.readline()  # the runs are checked; now they run
    assert "20000 runs checked" in checked, checked
    time.sleep(1.5)
    assert proc.poll() is None, proc.communicate()
    sent = time.monotonic()
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=30)
    waited = time.monotonic() - sent
    assert proc.returncode == 130, err
    assert "interrupted" in err
    print(f"stopped {waited:.2f} s after SIGINT")
    header, *rows = list(csv.reader(table.open()))
    assert all(len(r) == len(header) for r in rows)
    s = json.loads(summary.read_text())
    assert not s["complete"] and s["runs"] == 20000
    assert 0 < s["completed"] == len(rows) < 20000
    assert len({r[0] for r in rows}) == len(rows)
    assert sorted(x.name for x in tmp_path.iterdir()) == ["s.json", "s.toml", "t.csv"]


def test_failure_logs_are_mcap(tmp_path: Path):
    f = case1(tmp_path, SMALL)
    logs = tmp_path / "logs"
    p = cli("sweep", str(f), "--out", str(tmp_path / "t.csv"), "--log-failures", str(logs), "--max-logs", "2")
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader((tmp_path / "t.csv").open()))
    failed = [int(r["index"]) for r in rows if r["outcome"] != "converged"]
    assert failed, "the small sweep has failures to log"
    names = sorted(x.name for x in logs.iterdir())
    assert names == [f"run-{i:02d}.mcap" for i in failed[:2]]
    for n in names:
        check_mcap(logs / n)


@pytest.mark.parametrize("path", SWEEPS, ids=[p.stem for p in SWEEPS])
def test_shipped_sweep_files_are_valid(path: Path, tmp_path: Path):
    # Validation only (every run checked, none run): the sweeps are the README's measurements.
    text = path.read_text()
    assert text.lstrip().startswith("#"), "each sweep file opens with a comment"
    p = cli("check", str(path))
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith("ok: sweep of ") and "every run valid" in p.stdout, p.stdout


@pytest.mark.parametrize("spec,key", BAD, ids=[k for _, k in BAD])
def test_check_of_a_bad_sweep_exits_2_naming_the_key(tmp_path: Path, spec: str, key: str):
    extra = "[target]\nvelocity = [0.0, 0.0]\n" if "target" in spec else ""
    f = case1(tmp_path, f"\n{extra}[sweep]\n{spec}\n")
    p = cli("check", str(f))
    assert p.returncode == 2, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and f"{key}:" in lines[0], p.stderr
    assert p.stdout == ""


def test_table_has_avoidable_and_stopped_columns(tmp_path: Path):
    f = case1(tmp_path, SMALL)
    table, summary = tmp_path / "t.csv", tmp_path / "s.json"
    p = cli("sweep", str(f), "--out", str(table), "--summary", str(summary))
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader(table.open()))
    s = json.loads(summary.read_text())
    for j in (0, 1):
        assert {r[f"obstacles[{j}].avoidable"] for r in rows} <= {"true", "false"}
    assert all(r["stopped"] == "" for r in rows), "no run of case 1 diverges"
    entries = [
        int(r["index"])
        for r in rows
        if any(r[f"obstacles[{j}].avoidable"] == "true" and r[f"obstacles[{j}].repulsive_entries"] != "0" for j in (0, 1))
    ]
    assert s["avoidable_entries"]["count"] == len(entries)
    assert s["avoidable_entries"]["examples"] == entries[:5]
    assert s["avoidable_starts"] == sum(all(r[f"obstacles[{j}].avoidable"] == "true" for j in (0, 1)) for r in rows)
    assert f"avoidable entries {len(entries)} of 60 runs" in p.stdout


STARTS = """
[sweep]
[sweep.start]
x = [55.0, 95.0, 5]
y = [-30.0, 10.0, 3]
heading = [0.0, 3.14159]
"""


def test_plot_of_a_start_sweep_is_an_outcome_map_with_the_counts(tmp_path: Path):
    f = case1(tmp_path, STARTS)
    table, summary, fig = tmp_path / "t.csv", tmp_path / "s.json", tmp_path / "map.svg"
    p = cli("sweep", str(f), "--out", str(table), "--summary", str(summary), "--plot", str(fig))
    assert p.returncode == 0, p.stderr
    assert f"plot: {fig}" in p.stdout
    svg = fig.read_text()
    assert svg.startswith("<svg") and svg.rstrip().endswith("</svg>")
    assert "outcome of each start" in svg and "30 of 30 runs" in svg
    s = json.loads(summary.read_text())
    for c in s["outcomes"]:
        assert f'{c["outcome"]}: {c["count"]} ({100 * c["rate"]:.1f} %)' in svg, c
    # Each obstacle is labelled with its name.
    assert ">\nO1\n</text>" in svg and ">\nO2\n</text>" in svg


def test_plot_of_a_parameter_sweep_is_a_png(tmp_path: Path):
    f = case1(tmp_path, SMALL)
    fig = tmp_path / "metrics.png"
    p = cli("sweep", str(f), "--out", str(tmp_path / "t.csv"), "--plot", str(fig), "-q")
    assert p.returncode == 0, p.stderr
    data = fig.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert width == 1400 and height > 1000, (width, height)


@pytest.mark.parametrize("name", ["map.gif", "map"])
def test_plot_with_a_bad_extension_is_exit_2_before_running(tmp_path: Path, name: str):
    f = case1(tmp_path, STARTS)
    p = cli("sweep", str(f), "--out", str(tmp_path / "t.csv"), "--plot", str(tmp_path / name))
    assert p.returncode == 2
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and "--plot" in lines[0], p.stderr
    assert sorted(x.name for x in tmp_path.iterdir()) == ["s.toml"]


def test_no_plot_when_the_sweep_is_invalid(tmp_path: Path):
    f = case1(tmp_path, STARTS.replace("[-30.0, 10.0, 3]", "[10.0, -30.0, 3]"))
    p = cli("sweep", str(f), "--out", str(tmp_path / "t.csv"), "--plot", str(tmp_path / "m.svg"))
    assert p.returncode == 2
    assert sorted(x.name for x in tmp_path.iterdir()) == ["s.toml"]


def test_outputs_get_the_permissions_of_a_new_file(tmp_path: Path):
    # 0666 less the umask (the CLI runs with umask 022 here), like every other output.
    f = case1(tmp_path, SMALL)
    table, summary = tmp_path / "t.csv", tmp_path / "s.json"
    p = subprocess.run(
        ["sh", "-c", 'umask 022 && exec "$0" "$@"', CLI, "sweep", str(f), "--out", str(table),
         "--summary", str(summary)],
        capture_output=True, text=True, timeout=300,
    )
    assert p.returncode == 0, p.stderr
    assert [oct(os.stat(x).st_mode & 0o777) for x in (table, summary)] == ["0o644", "0o644"]


def test_base_is_relative_to_the_sweep_file(tmp_path: Path):
    (tmp_path / "sweeps").mkdir()
    (tmp_path / "case1.toml").write_text(CASE1.read_text().replace("duration = 250.0", "duration = 30.0"))
    f = tmp_path / "sweeps" / "s.toml"
    f.write_text('# a sweep\nbase = "../case1.toml"\n' + SMALL)
    p = cli("check", str(f))
    assert p.returncode == 0 and p.stdout.startswith("ok: sweep of 60 runs"), p.stdout + p.stderr
    f.write_text('base = "../nope.toml"\n' + SMALL)
    p = cli("sweep", str(f), "--out", str(tmp_path / "t.csv"))
    assert p.returncode == 2 and p.stderr.count("\n") == 1 and "base: " in p.stderr, p.stderr
    assert not (tmp_path / "t.csv").exists()
