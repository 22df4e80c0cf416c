"""Every script of experiments/ has ``main(argv=None, ...)`` and a test that runs it.

DEVELOPING.md: experiments are tested code. A new script without a test, or a test
that only checks that ``main`` exists, fails here.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = sorted((ROOT / "experiments").glob("*.py"))
TESTS = [p for p in (ROOT / "tests").rglob("test_*.py") if p.name != Path(__file__).name]


def _main(path: Path) -> ast.FunctionDef | None:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return next((n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == "main"),
                None)


def test_there_are_experiments():
    assert len(SCRIPTS) >= 10


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_experiment_has_main_with_optional_argv(script):
    main = _main(script)
    assert main is not None, f"{script.name} has no top-level main()"
    args = main.args
    assert args.args and args.args[0].arg == "argv", f"{script.name}: main(argv=None, ...)"
    assert len(args.defaults) == len(args.args), f"{script.name}: every argument has a default"
    assert isinstance(args.defaults[0], ast.Constant) and args.defaults[0].value is None


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_experiment_is_run_by_a_test(script):
    # loaded through the ``experiment`` fixture, or by file name, then main() called
    run = re.compile(rf"""experiment\(["']{script.stem}["']\)\.main\(""")
    by_path = re.compile(rf"""["']{script.stem}(\.py)?["']""")
    for test in TESTS:
        text = test.read_text(encoding="utf-8")
        if run.search(text) or (by_path.search(text) and ".main(" in text):
            return
    pytest.fail(f"no test runs experiments/{script.name}")
