"""Domain-aware assertions for the kinematics tests."""

from __future__ import annotations

import numpy as np


def angle_diff(a, b):
    """Difference of angles wrapped into (-pi, pi]."""
    return np.remainder(np.asarray(a) - np.asarray(b) + np.pi, 2 * np.pi) - np.pi


def assert_angles_close(a, b, atol):
    """Angles equal modulo 2 pi."""
    d = np.abs(angle_diff(a, b))
    assert np.all(d <= atol), f"max angle difference {d.max():.3g} rad > {atol}"
