"""The Python code of the README ("Python") and of `docs/python.md` (all but its "Sweeps") runs
as written from the repository root, here a temporary directory that links `scenarios/`."""

import re

import pytest
from repo_paths import REPO


def python_blocks(path, start, stop):
    """The ```python blocks of a file of the repository between `start` and `stop`."""
    section = (REPO / path).read_text().split(start, 1)[1].split(stop, 1)[0]
    return re.findall(r"```python\n(.*?)```", section, re.S)


@pytest.fixture
def in_tmp(tmp_path, monkeypatch):
    pytest.importorskip("pandas")
    pytest.importorskip("matplotlib")
    (tmp_path / "scenarios").symlink_to(REPO / "scenarios")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def run(blocks, name):
    namespace = {}
    for code in blocks:
        exec(compile(code, name, "exec"), namespace)


def test_readme_python_section_runs(in_tmp, capsys):
    blocks = python_blocks("README.md", "\n## Python\n", "\n## ")
    assert len(blocks) == 1
    run(blocks, "README.md")
    out = capsys.readouterr().out
    assert "final_distance_m" in out and "phi_o[O1]" in out
    assert (in_tmp / "case2.png").stat().st_size > 1000


def test_python_doc_runs(in_tmp, capsys):
    blocks = python_blocks("docs/python.md", "\n", "\n## Sweeps")
    assert len(blocks) >= 4
    run(blocks, "docs/python.md")
    out = capsys.readouterr().out
    assert "final_distance_m" in out and "phi_o[O1]" in out
    assert "-1.0" in out
    for f in ("case2.mcap", "field.png", "case2.png"):
        assert (in_tmp / f).stat().st_size > 1000, f
