"""The repository these tests run in: its root and the paper's case-2 scenario. A module of its
own (not `conftest`), so that test files import it by a name no other test directory uses."""

from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parents[3]
CASE2 = REPO / "scenarios" / "paper-case2-moving-circle.toml"
