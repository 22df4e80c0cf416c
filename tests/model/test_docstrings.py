"""Every public function of armposture.model has a docstring, and its examples run."""

from __future__ import annotations

import doctest
import inspect

import pytest

import armposture.model as model_pkg
from armposture.model import anthropometry, dh, limits, urdf

MODULES = [dh, anthropometry, limits, urdf]


@pytest.mark.parametrize("module", MODULES, ids=lambda m: m.__name__)
def test_docstring_examples_run(module):
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
    assert result.failed == 0
    assert result.attempted > 0, f"{module.__name__} has no docstring example"


def test_public_names_are_documented():
    for name in model_pkg.__all__:
        obj = getattr(model_pkg, name)
        if inspect.isfunction(obj) or inspect.isclass(obj):
            assert inspect.getdoc(obj), name
