"""docs/criteria.md and the docstring examples of armposture.criteria run as written."""

import contextlib
import doctest
import importlib
import io
import re
from pathlib import Path

import pytest

DOC = Path(__file__).resolve().parents[2] / "docs" / "criteria.md"
MODULES = ["criterion_one", "target", "combined", "streaming"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(f"armposture.criteria.{name}")
    result = doctest.testmod(module)
    assert result.attempted > 0 and result.failed == 0


def test_docs_example_runs_and_prints_what_it_says():
    blocks = re.findall(r"```python\n(.*?)```", DOC.read_text(), flags=re.S)
    assert blocks
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(blocks[0], "docs/criteria.md", "exec"), {})
    printed = out.getvalue()
    # the comments of the example give the printed values
    for expected in re.findall(r"# prints: (.*)", blocks[0]):
        assert expected.strip() in printed
