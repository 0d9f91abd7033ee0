"""Shared by the end-to-end tests: this directory on the import path, so that every test file
imports the repository's paths and the `gvf-cli` runner from `gvf_cli` and the independent log
checker from `check_mcap`, in any pytest import mode."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
