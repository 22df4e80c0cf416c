"""The README stays honest: its quick start runs and prints what it says."""

from __future__ import annotations

import contextlib
import io
import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def _python_blocks() -> list[str]:
    return re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)


def test_quick_start_runs_and_prints_what_the_comments_say():
    quick, stream = _python_blocks()[:2]
    out = io.StringIO()
    namespace: dict = {}
    with contextlib.redirect_stdout(out):
        exec(compile(quick, "README quick start", "exec"), namespace)
        exec(compile(stream, "README streaming", "exec"), namespace)
    lines = out.getvalue().splitlines()
    assert lines[0].startswith("True") and "-0.5" in lines[0]
    assert abs(float(lines[1]) + 0.5) < 1e-9
    assert lines[2].startswith("SwivelSet(")
    swivel, shape = lines[3].split(" ", 1)
    assert -3.15 < float(swivel) < 3.15 and shape == "(7,)"


def test_readme_names_the_commands_that_exist():
    from armposture.cli import SUBCOMMANDS

    text = README.read_text()
    for name in SUBCOMMANDS:
        assert f"{name}" in text
    assert "python -m pytest -q" in text
