"""The docstring examples of armposture.drawing run and print what they show."""

import doctest
import importlib

import pytest

MODULES = ["angles", "sinusoids", "fourier", "kinematics", "plane"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(f"armposture.drawing.{name}")
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0
    assert result.failed == 0
