"""Shared fixtures: the repository root, the case-2 scenario, the CLI binary."""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

import pytest

from repo_paths import CASE2, REPO


def cli_binary() -> Path | None:
    """``$GVF_CLI``, else ``<repo>/target/release/gvf-cli``, else ``gvf-cli`` on PATH."""
    env = os.environ.get("GVF_CLI")
    if env:
        return Path(env)
    default = REPO / "target" / "release" / "gvf-cli"
    if default.is_file():
        return default
    found = shutil.which("gvf-cli")
    return Path(found) if found else None


@pytest.fixture(scope="session")
def case2_path() -> Path:
    if not CASE2.is_file():
        pytest.skip(f"{CASE2} not found")
    return CASE2


@pytest.fixture(scope="session")
def case2_result(case2_path):
    import gvf

    return gvf.Scenario.from_toml(case2_path).run()


@pytest.fixture(scope="session")
def cli() -> Path:
    b = cli_binary()
    if b is None or not b.is_file():
        pytest.skip("gvf-cli not built (set GVF_CLI or run `cargo build --release -p gvf-cli`)")
    return b


@pytest.fixture(scope="session")
def check_mcap():
    tests_dir = REPO / "tests"
    if not (tests_dir / "check_mcap.py").is_file():
        pytest.skip("tests/check_mcap.py not found in the repository")
    sys.path.insert(0, str(tests_dir))
    try:
        from check_mcap import check_mcap as check
    except ImportError as e:  # mcap / jsonschema missing
        pytest.skip(f"check_mcap unavailable: {e}")
    return check
