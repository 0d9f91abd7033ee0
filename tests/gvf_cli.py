"""The repository, the `gvf-cli` binary the end-to-end tests run (``$GVF_CLI`` when set, else
the release build in ``target/``), and the paper's cases as TOML text, parsed and edited."""

from __future__ import annotations

import os
import subprocess
import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any

import tomli_w

ROOT = Path(__file__).resolve().parents[1]
CLI = os.environ.get("GVF_CLI", str(ROOT / "target" / "release" / "gvf-cli"))
CASE1 = ROOT / "scenarios" / "paper-case1-static-sinusoid.toml"
CASE2 = ROOT / "scenarios" / "paper-case2-moving-circle.toml"


def cli(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    """Runs `gvf-cli ARGS...` and returns its exit status and captured text output."""
    return subprocess.run([CLI, *args], capture_output=True, text=True, cwd=cwd, timeout=300)


def edited(path: Path, edit: Callable[[dict[str, Any]], None]) -> str:
    """The scenario at `path` parsed, changed by `edit` (which mutates the dict), as TOML text."""
    doc = tomllib.loads(path.read_text())
    edit(doc)
    return tomli_w.dumps(doc)


def shortened(path: Path, duration: float) -> str:
    """The scenario at `path` with `simulation.duration` = `duration` s, as TOML text."""
    return edited(path, lambda d: d["simulation"].update(duration=duration))
