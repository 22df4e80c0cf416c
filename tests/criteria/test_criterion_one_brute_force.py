import math

import numpy as np
import pytest

import armposture
from armposture.criteria import (
    criterion_one,
    criterion_one_brute_force,
    manipulability_projection,
    mouth_target,
)
from armposture.exceptions import UnreachableError


@pytest.fixture(scope="module")
def arm():
    return armposture.load_exo_ul7("right")


def _shell(arm, n, seed):
    """Wrist positions uniform in the volume of the reachable shell."""
    rng = np.random.default_rng(seed)
    l1, l2 = arm.upper_arm_length, arm.forearm_length
    r = rng.uniform(abs(l1 - l2) ** 3, (l1 + l2) ** 3, n) ** (1.0 / 3.0)
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    w = r[:, None] * d
    # the swivel angle is undefined with n along the reference: keep away from it
    return w[np.abs(d[:, 2]) < 0.999]


def _angle(a, b):
    return np.abs(np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b)))))


def test_closed_form_equals_brute_force_within_the_grid_step(arm):
    target = mouth_target(1.75)
    wrist = _shell(arm, 150, seed=11)
    step = math.radians(0.5)
    bf = criterion_one_brute_force(arm, wrist, target, resolution=step,
                                   jacobian="shoulder_angular_velocity")
    cf = criterion_one(arm.shoulder, wrist, target)
    # the grid contains a point within half a step of the true maximiser
    assert np.max(_angle(bf.swivel, cf)) <= step / 2 + 1e-9
    # the maximum of eq 98 at the closed form is not below any grid value
    for i in range(0, len(wrist), 15):
        q = arm.inverse(wrist[i], float(cf[i]), limits="ignore")
        value, u1 = manipulability_projection(arm, q, target)
        assert value >= np.nanmax(bf.values[i]) - 1e-12
        assert abs(np.linalg.norm(u1) - 1.0) < 1e-12


def test_the_angular_velocity_jacobian_is_pinocchio_s_shoulder_block(arm):
    # J_v,shoulder = -[W - S]x J_w,shoulder when the shoulder axes meet at S
    import pinocchio as pin

    rng = np.random.default_rng(3)
    data = arm.model.createData()
    fid = arm.model.getFrameId("wrist")
    for q in arm.random_configurations(5, rng):
        J = pin.computeFrameJacobian(arm.model, data, q, fid,
                                     pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        pin.updateFramePlacement(arm.model, data, fid)
        r = data.oMf[fid].translation - arm.shoulder
        skew = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
        assert np.allclose(J[:3, :3], -skew @ J[3:, :3], atol=1e-12)


def test_mirror_elbow_fraction_on_10000_wrists(arm):
    """The unrestricted |u1.d| brute force and the mirror elbow (README, eq 98)."""
    target = mouth_target(1.75)
    wrist = _shell(arm, 10000, seed=2026)
    assert len(wrist) > 9900
    bf = criterion_one_brute_force(arm, wrist, target, resolution=math.radians(10.0),
                                   absolute=True)
    away = criterion_one(arm.shoulder, wrist, target)
    mirror = _angle(bf.swivel, away) > math.pi / 2
    fraction = float(mirror.mean())
    # measured 1.5 % (seed 2026 gives the same order); the seeds README says "about 2 %"
    assert 0.005 < fraction < 0.04
    # the closed-form rule of "max_abs_projection" predicts which wrists these are
    rule = criterion_one(arm.shoulder, wrist, target, elbow="max_abs_projection",
                         upper_arm_length=arm.upper_arm_length,
                         forearm_length=arm.forearm_length)
    predicted = _angle(rule, away) > math.pi / 2
    assert np.mean(predicted == mirror) > 0.999
    # they lie inside the sphere on the shoulder-mouth diameter, except where the angle
    # at the wrist is obtuse (||W - S||^2 < L1^2 - L2^2, beyond the elbow limit), where
    # the orientation of u1 along n reverses and so does the rule
    inside = np.linalg.norm(wrist - target / 2, axis=1) < np.linalg.norm(target) / 2
    obtuse = np.sum(wrist**2, axis=1) < arm.upper_arm_length**2 - arm.forearm_length**2
    assert np.mean((inside ^ obtuse) == mirror) > 0.999
    print(f"mirror-elbow fraction: {fraction:.4f} of {len(wrist)} wrists "
          f"({int(np.sum(mirror & obtuse))} of them with an obtuse angle at the wrist)")


def test_joint_rate_ellipsoid_differs_from_the_lemma(arm):
    # the EXO-UL7 gimbal's joint-rate ellipsoid is not isotropic at the shoulder
    target = mouth_target(1.75)
    wrist = _shell(arm, 40, seed=5)
    bf = criterion_one_brute_force(arm, wrist, target, resolution=math.radians(2.0),
                                   jacobian="joint_rates")
    cf = criterion_one(arm.shoulder, wrist, target)
    assert np.median(_angle(bf.swivel, cf)) > math.radians(2.0)


def test_feasible_only_and_bad_input(arm):
    target = mouth_target(1.75)
    w = np.array([0.1, 0.35, -0.2])
    bf = criterion_one_brute_force(arm, w, target, resolution=math.radians(5.0),
                                   feasible_only=True)
    assert np.isnan(bf.values).any() and np.isfinite(bf.value)
    q = arm.inverse(w, float(bf.swivel), limits="ignore")
    assert arm.within_limits(q)
    with pytest.raises(UnreachableError):
        criterion_one_brute_force(arm, [0.0, 0.7, 0.0], target, resolution=0.1)
