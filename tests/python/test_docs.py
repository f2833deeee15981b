"""Every Python code block of docs/python.md, run in order in one namespace (the
walkthrough is a notebook: a block uses the names of the blocks before it)."""
from __future__ import annotations

import contextlib
import io
import re

import pytest


def blocks(text: str) -> list[str]:
    return re.findall(r"^```python\n(.*?)^```$", text, flags=re.S | re.M)


def test_walkthrough_runs(repo, tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    code = blocks((repo / "docs" / "python.md").read_text())
    assert len(code) >= 8
    monkeypatch.chdir(tmp_path)
    ns: dict = {}
    out = io.StringIO()
    for k, block in enumerate(code):
        with contextlib.redirect_stdout(out):
            exec(compile(block, f"docs/python.md block {k + 1}", "exec"), ns)
    printed = out.getvalue()
    assert "orbit injection at" in printed and "solved in" in printed
    for name in ("fig09_altitude_stages.png", "fig05_dynamic_pressure.png", "fig08_speed.png"):
        assert (tmp_path / "figures" / name).stat().st_size > 10000, name
    assert ns["report"].status == "solved"
