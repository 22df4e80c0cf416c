"""Arms shared by the kinematics tests (loaded once per session)."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

import armposture  # noqa: E402
from armposture.external import load_gepetto_human_arm  # noqa: E402


@pytest.fixture(scope="session", params=["right", "left"])
def exo(request):
    """The EXO-UL7 arm, each side."""
    return armposture.load_exo_ul7(request.param)


@pytest.fixture(scope="session")
def exo_right():
    return armposture.load_exo_ul7("right")


@pytest.fixture(scope="session")
def exo_left():
    return armposture.load_exo_ul7("left")


@pytest.fixture(scope="session")
def human_arm():
    """An arm this project did not write: the Gepetto human model's right arm."""
    return load_gepetto_human_arm("right")
