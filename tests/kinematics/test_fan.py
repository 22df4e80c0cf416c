"""Postures along the elbow circle (armposture.fan.Fan) against the IK and FK."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import angle_diff

from armposture import UnreachableError
from armposture.fan import Fan


def test_fan_postures_put_the_wrist_in_place_at_each_swivel(exo):
    rng = np.random.default_rng(43)
    q = exo.random_configurations(30, rng)
    q[:, 4:] = 0.0
    _, _, w = exo.joint_centres(q)
    phi = exo.swivel(q)
    grid = np.linspace(-np.pi, np.pi, 73)
    for i in range(30):
        fan = Fan(exo, w[i], q[i], float(phi[i]))
        qq, within = fan.angles(grid)
        _, _, wf = exo.joint_centres(qq)
        np.testing.assert_allclose(wf, np.broadcast_to(w[i], wf.shape), atol=1e-9)
        np.testing.assert_allclose(angle_diff(exo.swivel(qq), grid), 0.0, atol=1e-9)
        np.testing.assert_array_equal(within, exo.within_limits(qq))
        # the reference itself is on the fan's branch
        q0, _ = fan.angles([phi[i]])
        np.testing.assert_allclose(angle_diff(q0[0, :4], q[i, :4]), 0.0, atol=1e-9)


def test_fan_agrees_with_the_feasible_set(exo_right):
    rng = np.random.default_rng(47)
    q = exo_right.random_configurations(10, rng)
    q[:, 4:] = 0.0
    _, _, w = exo_right.joint_centres(q)
    grid = np.linspace(-np.pi, np.pi, 721)
    for i in range(10):
        _, within = Fan(exo_right, w[i], q[i]).angles(grid)
        fs = exo_right.feasible_swivel(w[i])
        ends = fs.intervals.reshape(-1)
        away = np.min(np.abs(grid[:, None] - ends[None, :]), axis=1) > 1e-3
        # the fan follows one branch: where it is inside the limits, so is the set
        assert np.all(fs.contains(grid[away & within]))


def test_fan_errors(exo_right):
    with pytest.raises(UnreachableError):
        Fan(exo_right, [1.0, 0.0, 0.0], np.zeros(7))
