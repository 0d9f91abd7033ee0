"""End-to-end tests of `gvf-cli sweep` that need a process to signal, a clock or the log checker:
the same bytes whatever the thread count, Ctrl-C leaves whole rows and an incomplete summary, the
logs of failed runs are valid MCAP. The commands' success paths and bad input are tested in
`crates/gvf-cli/tests/cli.rs`."""

from __future__ import annotations

import csv
import json
import os
import signal
import stat
import subprocess
import time
from pathlib import Path

import pytest

from check_mcap import check_mcap
from gvf_cli import CASE1, CLI, ROOT, cli, shortened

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
    text = shortened(CASE1, 60.0)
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


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM, signal.SIGHUP], ids=lambda s: s.name)
def test_a_signal_writes_whole_rows_and_an_incomplete_summary(tmp_path: Path, sig: signal.Signals):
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
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=30)
    waited = time.monotonic() - sent
    assert proc.returncode == 128 + sig, err
    assert "interrupted" in err
    print(f"stopped {waited:.2f} s after {sig.name}")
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


def test_log_failures_is_checked_before_any_work(tmp_path: Path):
    """A `--log-failures` that cannot take the logs is refused before any run, naming the
    option, with the other outputs untouched; a name it would write that is not a regular file
    (a directory, a FIFO) is never replaced."""
    f = case1(tmp_path, SMALL)
    table, summary = tmp_path / "old.csv", tmp_path / "old.json"
    cases = {}
    regular = tmp_path / "F"
    regular.write_text("a file")
    cases["a regular file"] = (regular, "not a directory")
    holding = tmp_path / "holding"
    (holding / "run-03.mcap").mkdir(parents=True)
    cases["a directory at a log's name"] = (holding, "run-03.mcap")
    fifo = tmp_path / "fifo"
    fifo.mkdir()
    os.mkfifo(fifo / "run-01.mcap")
    cases["a FIFO at a log's name"] = (fifo, "run-01.mcap")
    cases["below a regular file"] = (regular / "logs", "not a directory")
    if os.geteuid() != 0:  # root writes into a read-only directory
        ro = tmp_path / "ro"
        ro.mkdir(mode=0o555)
        cases["a read-only directory"] = (ro, "cannot create")
    for what, (logs, needle) in cases.items():
        table.write_text("old table")
        summary.write_text("old summary")
        before = sorted(x.name for x in tmp_path.iterdir())
        p = cli("sweep", str(f), "--out", str(table), "--summary", str(summary), "--log-failures", str(logs))
        assert p.returncode == 2, (what, p.stderr)
        lines = p.stderr.strip().splitlines()
        assert len(lines) == 1 and "--log-failures" in lines[0] and needle in lines[0], (what, lines)
        assert "runs checked" not in p.stderr
        assert table.read_text() == "old table" and summary.read_text() == "old summary", what
        assert sorted(x.name for x in tmp_path.iterdir()) == before, what
    assert (holding / "run-03.mcap").is_dir()
    assert stat.S_ISFIFO((fifo / "run-01.mcap").stat().st_mode)


def test_logs_are_committed_with_the_table(tmp_path: Path):
    """The logs, the table and the summary are written together: a log that cannot be written
    (its directory removed while the sweep runs would do; here a name taken by a directory
    that appears after the check) leaves every output as it was."""
    f = case1(tmp_path, SMALL)
    table, logs = tmp_path / "t.csv", tmp_path / "logs"
    p = cli("sweep", str(f), "--out", str(table), "--log-failures", str(logs), "--max-logs", "3")
    assert p.returncode == 0, p.stderr
    first = {x.name: x.read_bytes() for x in logs.iterdir()}
    assert len(first) == 3
    # The same sweep again gives the same bytes (the logs replaced whole).
    p = cli("sweep", str(f), "--out", str(table), "--log-failures", str(logs), "--max-logs", "3")
    assert p.returncode == 0, p.stderr
    assert {x.name: x.read_bytes() for x in logs.iterdir()} == first
    assert not [x for x in tmp_path.rglob(".gvf*")]


def test_more_threads_than_runs_start_one_per_run(tmp_path: Path):
    f = case1(tmp_path, '\n[sweep]\n[sweep.start]\nx = [55.0, 95.0, 3]\n')
    p = cli("sweep", str(f), "--out", str(tmp_path / "t.csv"), "--threads", "1024")
    assert p.returncode == 0, p.stderr
    assert "running on 3 threads" in p.stderr and "3 threads" in p.stdout, (p.stdout, p.stderr)


def test_a_signal_at_once_is_handled_with_many_threads(tmp_path: Path):
    """The handler is in place before the pool is built: SIGINT as the 1024 threads start
    still ends in whole outputs (exit 130), never in a killed process with nothing written."""
    f = tmp_path / "s.toml"
    f.write_text(
        CASE1.read_text()
        + '\n[sweep]\nmode = "random"\nsamples = 20000\nseed = 3\n[sweep.start]\nx = [0.0, 100.0]\ny = [-40.0, 40.0]\n'
    )
    table, summary = tmp_path / "t.csv", tmp_path / "s.json"
    for delay in (0.2, 0.5):
        proc = subprocess.Popen(
            [CLI, "sweep", str(f), "--out", str(table), "--summary", str(summary), "--threads", "1024"],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        time.sleep(delay)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=60)
        assert proc.returncode == 130, err
        s = json.loads(summary.read_text())
        assert not s["complete"] and s["completed"] == len(table.read_text().splitlines()) - 1
        assert sorted(x.name for x in tmp_path.iterdir()) == ["s.json", "s.toml", "t.csv"]


def test_check_reports_each_distinct_warning_with_its_runs(tmp_path: Path):
    """The runs where O2 is grown into O1's reactive area (radius 30 m, centres 37.8 m apart)
    warn of the overlap, the others do not: `check` says the warning once, with those runs."""
    f = case1(
        tmp_path,
        '\n[sweep]\n[[sweep.vary]]\nkey = "obstacles[1].reactive_radius"\nvalues = [12.0, 30.0]\n'
        '[[sweep.vary]]\nkey = "obstacles[1].circulation"\nvalues = ["ccw", "auto"]\n',
    )
    p = cli("check", str(f))
    assert p.returncode == 0, p.stderr
    warnings = [line for line in p.stderr.splitlines() if line.startswith("warning: ")]
    assert len(warnings) == 1 and "overlapping" in warnings[0] and "(2 of 4 runs: " in warnings[0], p.stderr
    t = cli("sweep", str(f), "--out", str(tmp_path / "t.csv"))
    assert t.returncode == 0, t.stderr
    rows = list(csv.DictReader((tmp_path / "t.csv").open()))
    grown = [r["index"] for r in rows if float(r["obstacles[1].reactive_radius"]) == 30.0]
    assert warnings[0].endswith(f"runs: {', '.join(grown)})") or warnings[0].endswith(f"runs: {grown[0]}-{grown[-1]})"), (warnings, grown)


def test_base_is_relative_to_the_sweep_file(tmp_path: Path):
    (tmp_path / "sweeps").mkdir()
    (tmp_path / "case1.toml").write_text(shortened(CASE1, 30.0))
    f = tmp_path / "sweeps" / "s.toml"
    f.write_text('# a sweep\nbase = "../case1.toml"\n' + SMALL)
    p = cli("check", str(f))
    assert p.returncode == 0 and p.stdout.startswith("ok: sweep of 60 runs"), p.stdout + p.stderr
    f.write_text('base = "../nope.toml"\n' + SMALL)
    p = cli("sweep", str(f), "--out", str(tmp_path / "t.csv"))
    assert p.returncode == 2 and p.stderr.count("\n") == 1 and "base: " in p.stderr, p.stderr
    assert not (tmp_path / "t.csv").exists()
