"""Shared fixtures: the real recordings in ``../shared/data``, the experiment scripts."""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def shared_data_dir() -> Path | None:
    """The folder of real recordings, or None when it is absent.

    ``ARMPOSTURE_DATA`` overrides the default ``<repo>/../shared/data``.
    """
    env = os.environ.get("ARMPOSTURE_DATA")
    path = Path(env) if env else ROOT.parent / "shared" / "data"
    return path if path.is_dir() else None


@pytest.fixture(scope="session")
def shared_data() -> Path:
    """Path of the shared recordings; skips the test with a reason when absent."""
    path = shared_data_dir()
    if path is None:
        pytest.skip(
            "real recordings not found: set ARMPOSTURE_DATA or place them in ../shared/data"
        )
    return path


@pytest.fixture(scope="session")
def experiment():
    """Loader of ``experiments/<name>.py`` as a module (the experiments are scripts).

    ``experiment("drawing_inverse").main([...])`` runs one as its command line would.
    """

    def load(name: str):
        path = ROOT / "experiments" / f"{name}.py"
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        return module

    return load
