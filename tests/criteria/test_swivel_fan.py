import math

import numpy as np
import pytest

from armposture.criteria import SwivelFan
from armposture.criteria.swivel_fan import postures
from armposture.exceptions import JointLimitError


def test_fan_postures_reach_the_wrist_with_the_requested_swivel(arm):
    fan = SwivelFan(arm)
    rng = np.random.default_rng(12)
    grid = np.linspace(-math.pi, math.pi, 37)[:-1]
    for q0 in arm.random_configurations(40, rng, margin=0.05):
        q0[4:] = 0.0
        _, _, w = arm.joint_centres(q0)
        q4, ok = fan.joint_angles(w, q0, grid)
        q = np.zeros((grid.size, 7))
        q[:, :4] = q4
        _, _, wr = arm.joint_centres(q)
        assert np.max(np.linalg.norm(wr - w, axis=1)) < 1e-12
        assert np.max(np.abs(np.angle(np.exp(1j * (arm.swivel(q) - grid))))) < 1e-10
        assert np.array_equal(ok, arm.within_limits(fan.wrap_into_limits(q4) @ np.eye(4, 7)))


def test_fan_equals_arm_inverse_on_the_same_branch(arm):
    fan = SwivelFan(arm)
    rng = np.random.default_rng(13)
    for q0 in arm.random_configurations(20, rng, margin=0.1):
        q0[4:] = 0.0
        _, _, w = arm.joint_centres(q0)
        phi0 = float(arm.swivel(q0))
        phis = phi0 + np.array([-0.02, 0.0, 0.01, 0.03])
        q4, ok = fan.joint_angles(w, q0, phis)
        for phi, qf, inside in zip(phis, q4, ok, strict=True):
            if not inside:
                continue
            qi = np.asarray(arm.inverse(w, phi, q_reference=q0))[:4]
            assert np.max(np.abs(np.angle(np.exp(1j * (qi - qf))))) < 1e-9


def test_postures_nearest_feasible(arm):
    wrist = np.array([[0.1, 0.35, -0.2], [0.1, 0.35, -0.2]])
    feasible = arm.feasible_swivel(wrist[0])
    lo, hi = feasible.intervals[0]
    outside = hi + 0.3 if hi + 0.3 < math.pi else lo - 0.3
    with pytest.raises(JointLimitError, match="sample 1"):
        postures(arm, wrist, [0.5 * (lo + hi), outside])
    q, used, clamped = postures(arm, wrist, [0.5 * (lo + hi), outside], on_infeasible="nearest")
    assert clamped.tolist() == [False, True]
    assert np.all(arm.within_limits(q))
    assert min(abs(used[1] - lo), abs(used[1] - hi)) < math.radians(0.5) + 1e-9
