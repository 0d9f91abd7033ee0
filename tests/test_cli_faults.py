"""Faults and hostile use of `gvf-cli`: an output never replaces the scenario, another
output or a file that is not a regular file; outputs are committed together or not at all; a
signal or a file-size limit leaves no temporary; a closed or full stdout/stderr is an exit
status, never a panic; an endless input is refused; a long name cannot hang the plot."""

from __future__ import annotations

import json
import os
import resource
import signal
import subprocess
import time
from pathlib import Path

import pytest

from gvf_cli import CASE1, CLI, cli, edited, shortened



MCAP_MAGIC = b"\x89MCAP0\r\n"


def files(d: Path) -> list[str]:
    return sorted(x.name for x in d.iterdir())


@pytest.fixture
def scenario(tmp_path: Path) -> Path:
    s = tmp_path / "s.toml"
    s.write_text(CASE1.read_text())
    return s


@pytest.mark.parametrize("option", ["--output", "--report"])
def test_output_equal_to_the_scenario_is_refused(option: str, scenario: Path):
    before = scenario.read_text()
    args = ["run", str(scenario), option, str(scenario.parent / "." / scenario.name)]
    if option != "--output":
        args += ["--output", str(scenario.parent / "s.mcap")]
    p = cli(*args)
    assert p.returncode == 2, p.stderr
    assert option in p.stderr and "scenario" in p.stderr
    assert scenario.read_text() == before
    assert files(scenario.parent) == ["s.toml"]


def test_plot_equal_to_the_scenario_is_refused(tmp_path: Path):
    s = tmp_path / "s.svg"
    s.write_text(CASE1.read_text())
    p = cli("run", str(s), "-o", str(tmp_path / "s.mcap"), "--plot", str(s))
    assert p.returncode == 2, p.stderr
    assert s.read_text() == CASE1.read_text()


def test_default_output_equal_to_the_scenario_is_refused(tmp_path: Path):
    # `run x.mcap` would write `x.mcap` in the current directory: the scenario itself.
    s = tmp_path / "x.mcap"
    s.write_text(CASE1.read_text())
    p = cli("run", "x.mcap", cwd=tmp_path)
    assert p.returncode == 2, p.stderr
    assert s.read_text() == CASE1.read_text()


def test_two_options_naming_one_file_are_refused(scenario: Path):
    d = scenario.parent
    (d / "sub").mkdir()
    p = cli("run", str(scenario), "-o", str(d / "same.mcap"), "--report", str(d / "sub" / ".." / "same.mcap"))
    assert p.returncode == 2, p.stderr
    assert "--output" in p.stderr and "--report" in p.stderr
    assert files(d) == ["s.toml", "sub"]


def test_a_failing_output_commits_none(scenario: Path):
    d = scenario.parent
    keep = d / "keep.mcap"
    keep.write_bytes(b"previous")
    p = cli("run", str(scenario), "-o", str(keep), "--report", str(d / "nodir" / "r.json"))
    assert p.returncode == 1, p.stderr
    assert "--report" in p.stderr and "cannot write" in p.stderr
    p = cli("run", str(scenario), "-o", str(keep), "--report", str(d / "r.json"), "--plot", str(d / "nodir" / "p.svg"))
    assert p.returncode == 1, p.stderr
    assert keep.read_bytes() == b"previous"
    assert files(d) == ["keep.mcap", "s.toml"], "no log, no report, no temporary"


def test_non_regular_output_is_left_untouched(scenario: Path):
    fifo = scenario.parent / "pipe.mcap"
    os.mkfifo(fifo)
    p = cli("run", str(scenario), "-o", str(fifo))
    assert p.returncode == 1, p.stderr
    assert "not a regular file" in p.stderr
    assert fifo.is_fifo()
    p = cli("run", str(scenario), "-o", str(scenario.parent / "ok.mcap"), "--report", str(scenario.parent))
    assert p.returncode == 1, p.stderr
    assert not (scenario.parent / "ok.mcap").exists()


def test_long_output_name_that_the_file_system_allows(scenario: Path):
    out = scenario.parent / ("l" * 250 + ".mcap")  # 255 bytes, the usual NAME_MAX
    p = cli("run", str(scenario), "-o", str(out), "-q")
    assert p.returncode == 0, p.stderr
    assert files(scenario.parent) == sorted([out.name, "s.toml"])


def test_file_size_limit_is_an_error_not_a_kill(scenario: Path):
    keep = scenario.parent / "keep.mcap"
    keep.write_bytes(b"previous")

    def limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (100_000, 100_000))

    p = subprocess.run([CLI, "run", str(scenario), "-o", str(keep), "-q"], capture_output=True, text=True,
                       preexec_fn=limit, timeout=300)
    assert p.returncode == 1, (p.returncode, p.stderr)
    assert "File too large" in p.stderr
    assert keep.read_bytes() == b"previous"
    assert files(scenario.parent) == ["keep.mcap", "s.toml"]


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_signal_while_writing_leaves_no_temporary(sig: int, tmp_path: Path):
    # A long run (an 8 MB log), signalled as soon as its temporary appears. The signal either
    # ends the process before the commit (the old file stays) or, when it lands during the
    # commit, after it (the new file is whole); never a temporary left, never a partial file.
    s = tmp_path / "long.toml"
    s.write_text(shortened(CASE1, 2000.0))
    assert "duration = 2000.0" in s.read_text()
    keep = tmp_path / "keep.mcap"
    signalled = 0
    for _ in range(5):
        keep.write_bytes(b"previous")
        p = subprocess.Popen([CLI, "run", str(s), "-o", str(keep), "-q"], stderr=subprocess.PIPE)
        seen = []
        deadline = time.monotonic() + 120
        while p.poll() is None and time.monotonic() < deadline and not seen:
            seen = [n for n in os.listdir(tmp_path) if n.startswith(".")]
        if seen:
            p.send_signal(sig)
        p.wait(timeout=120)
        assert files(tmp_path) == ["keep.mcap", "long.toml"], "no temporary left"
        assert p.returncode in (0, -sig), p.stderr.read()
        data = keep.read_bytes()
        if data == b"previous":
            signalled += 1
        else:  # the signal waited for the commit: the new log is whole
            assert data[:8] == data[-8:] == MCAP_MAGIC
        if signalled >= 2:
            break
    assert signalled, "no run was signalled before its commit"


def test_closed_stdout_is_exit_1_not_a_panic(scenario: Path):
    p = subprocess.Popen([CLI, "run", str(scenario), "-o", str(scenario.parent / "x.mcap")],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.close()  # `gvf-cli run s.toml | true`
    err = p.stderr.read().decode()
    assert p.wait(timeout=300) == 1, err
    assert "panicked" not in err and "Broken pipe" in err


def test_full_stdout_and_stderr_keep_the_exit_status(scenario: Path):
    with open("/dev/full", "w") as full:
        p = subprocess.run([CLI, "check", str(scenario)], stdout=full, stderr=subprocess.PIPE, text=True)
        assert p.returncode == 1, p.stderr
        assert "panicked" not in p.stderr
        bad = scenario.parent / "bad.toml"
        bad.write_text(edited(CASE1, lambda d: d["simulation"].update(dt=-1.0)))
        assert "dt = -1.0" in bad.read_text()
        p = subprocess.run([CLI, "check", str(bad)], stdout=subprocess.PIPE, stderr=full)
        assert p.returncode == 2
        p = subprocess.run([CLI, "--help"], stdout=full)
        assert p.returncode == 1


def test_endless_input_is_refused():
    p = cli("check", "/dev/zero")
    assert p.returncode == 2, p.stderr
    assert "larger than" in p.stderr


def test_unreadable_scenario_is_named_once(tmp_path: Path):
    p = cli("check", str(tmp_path / "nope.toml"))
    assert p.returncode == 2
    assert p.stderr.count("nope.toml") == 1, p.stderr
    p = cli("check", str(tmp_path))
    assert p.returncode == 2 and "cannot read" in p.stderr, p.stderr


def test_long_vehicle_name_does_not_hang_the_plot(tmp_path: Path):
    # The legend shortened the name one character at a time: 28 s for 20k characters. Names
    # are now at most 128 characters, which the legend must still shorten to fit.
    s = tmp_path / "long.toml"
    s.write_text(edited(CASE1, lambda d: d["vehicles"][0].update(name="v" * 128)))
    for ext in ["svg", "png"]:
        p = cli("run", str(s), "-o", str(tmp_path / "l.mcap"), "--plot", str(tmp_path / f"l.{ext}"), "-q")
        assert p.returncode == 0, p.stderr
        assert (tmp_path / f"l.{ext}").stat().st_size > 1000


def test_huge_vehicle_name_is_refused_before_anything_runs(tmp_path: Path):
    s = tmp_path / "huge.toml"
    s.write_text(edited(CASE1, lambda d: d["vehicles"][0].update(name="v" * 200_000)))
    p = cli("run", str(s), "-o", str(tmp_path / "h.mcap"), "--plot", str(tmp_path / "h.svg"))
    assert p.returncode == 2, p.stderr
    assert "vehicles[0].name" in p.stderr and "longer than 128" in p.stderr
    assert len(p.stderr.splitlines()) == 1 and len(p.stderr) < 300
    assert not (tmp_path / "h.mcap").exists() and not (tmp_path / "h.svg").exists()


def test_non_finite_state_is_reported_and_strict_fails(tmp_path: Path):
    # phi turns NaN once the vehicle is 20 m from x = 95: it used to exit 0 with nulls in the log.
    s = tmp_path / "nan.toml"
    s.write_text(edited(
        CASE1, lambda d: d.update(path={"kind": "expr", "phi": "y - 5 + 0*sqrt(1 - ((x - 95)/20)^2)"})))
    assert "sqrt" in s.read_text()
    p = cli("run", str(s), "-o", str(tmp_path / "n.mcap"), "--report", str(tmp_path / "r.json"), "--strict")
    assert p.returncode == 3, p.stdout + p.stderr
    assert "stopped:" in p.stdout and "not finite" in p.stdout
    (v,) = json.loads((tmp_path / "r.json").read_text())["vehicles"]
    assert "not finite" in v["stopped"] and v["objectives"]["O1"] is False
    assert all(isinstance(c, float) for c in v["metrics"]["min_clearance_m"])
