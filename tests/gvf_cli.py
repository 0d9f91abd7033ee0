"""The repository and the `gvf-cli` binary the end-to-end tests run: ``$GVF_CLI`` when set,
else the release build in ``target/``."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CLI = os.environ.get("GVF_CLI", str(ROOT / "target" / "release" / "gvf-cli"))
CASE1 = ROOT / "scenarios" / "paper-case1-static-sinusoid.toml"
CASE2 = ROOT / "scenarios" / "paper-case2-moving-circle.toml"


def cli(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    """Runs `gvf-cli ARGS...` and returns its exit status and captured text output."""
    return subprocess.run([CLI, *args], capture_output=True, text=True, cwd=cwd, timeout=300)
