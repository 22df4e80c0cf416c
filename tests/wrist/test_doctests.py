"""The docstring examples of the wrist modules run and give what they show."""

import doctest
import importlib

import pytest


@pytest.mark.parametrize("name", ["rotations", "donders", "gimbals", "pointing"])
def test_docstring_examples(name):
    mod = importlib.import_module(f"armposture.wrist.{name}")
    failures, _ = doctest.testmod(mod, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert failures == 0
