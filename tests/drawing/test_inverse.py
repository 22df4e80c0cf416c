import numpy as np
import pytest

import armposture
from armposture.drawing import plane_of_motion, wrist_trajectory
from armposture.drawing.angles import st_from_base
from armposture.drawing.inverse import (
    FigureRequest,
    joint_trajectory,
    rule_parameters,
    solve_figure,
)
from armposture.exceptions import InputError

DEG = np.pi / 180


@pytest.fixture(scope="module")
def arm():
    return armposture.load_exo_ul7("right")


@pytest.mark.parametrize("chi,psi", [(0, 0), (30, -30), (-45, 20), (60, 40), (-20, -44)])
def test_inverse_reaches_the_requested_plane_within_5_deg(arm, chi, psi):
    req = FigureRequest(chi * DEG, psi * DEG, -90 * DEG, 0.05, [0.05, 0.32, -0.12])
    sol = solve_figure(req, arm.upper_arm_length, arm.forearm_length)
    assert float(sol.parameters.delta2) == np.pi  # the rule is kept exactly
    assert float(sol.rules.delta2) == np.pi
    # check with the public analysis of the generated wrist trajectory, not the solver's
    t = np.linspace(0.0, 1.0, 80, endpoint=False)
    w = wrist_trajectory(sol.parameters, t, 1.0, arm.upper_arm_length, arm.forearm_length)
    pl = plane_of_motion(t, w, frame="st")
    b_req = np.array([np.cos(psi * DEG) * np.cos(chi * DEG),
                      np.cos(psi * DEG) * np.sin(chi * DEG), -np.sin(psi * DEG)])
    err = np.degrees(np.arccos(min(1.0, abs(pl.normal @ b_req))))
    assert err < 5.0
    assert sol.converged
    assert abs(np.angle(np.exp(1j * (pl.slant + np.pi / 2)))) < 5 * DEG
    assert pl.lateral_amplitude == pytest.approx(0.05, rel=0.02)
    assert np.allclose(w.mean(axis=0), st_from_base([0.05, 0.32, -0.12]), atol=1e-3)


def test_rules_alone_set_the_phases_by_the_paper(arm):
    req = FigureRequest(0.0, 0.0, -60 * DEG, 0.05, [0.05, 0.32, -0.12])
    p = rule_parameters(req, arm.upper_arm_length, arm.forearm_length)
    assert float(p.delta2) == np.pi
    assert np.cos(float(p.delta3) - (-60 * DEG + np.pi)) == pytest.approx(1.0)
    # azimuth 0: delta1 solves eq A2, whose numerator then vanishes
    num = (float(p.eta1) * np.sin(float(p.theta0)) * np.sin(float(p.eta0))
           * np.sin(float(p.delta1))
           + float(p.alpha1) * np.sin(float(p.beta0)) * np.sin(float(p.alpha0))
           * np.sin(float(p.delta3)))
    assert abs(num) < 1e-12


def test_joint_trajectory_reproduces_the_postures_of_eq14(arm):
    req = FigureRequest(10 * DEG, -20 * DEG, -90 * DEG, 0.05, [0.05, 0.32, -0.12])
    sol = solve_figure(req, arm.upper_arm_length, arm.forearm_length)
    t = np.linspace(0.0, 1.0, 40, endpoint=False)
    jt = joint_trajectory(arm, sol.parameters, t, 1.0)
    assert jt.q.shape == (40, 7)
    assert jt.within_limits.all()
    s, e, w = arm.joint_centres(jt.q)
    assert np.allclose(e, jt.elbow, atol=1e-9)
    assert np.allclose(w, jt.wrist, atol=1e-9)
    assert np.allclose(arm.swivel(jt.q), jt.swivel, atol=1e-9)
    w_st = wrist_trajectory(sol.parameters, t, 1.0, arm.upper_arm_length, arm.forearm_length)
    assert np.allclose(st_from_base(jt.wrist - arm.shoulder), w_st, atol=1e-12)


def test_left_arm_is_the_mirror_image():
    left = armposture.load_exo_ul7("left")
    right = armposture.load_exo_ul7("right")
    c = np.array([0.05, 0.32, -0.12])
    rq = FigureRequest(20 * DEG, -10 * DEG, -90 * DEG, 0.05, c, "right")
    lq = FigureRequest(20 * DEG, -10 * DEG, -90 * DEG, 0.05, c * [-1, 1, 1], "left")
    rs = solve_figure(rq, right.upper_arm_length, right.forearm_length)
    ls = solve_figure(lq, left.upper_arm_length, left.forearm_length)
    for name in ("theta0", "eta0", "beta0", "alpha0", "delta1", "delta3"):
        assert float(getattr(ls.parameters, name)) == pytest.approx(
            float(getattr(rs.parameters, name)), abs=1e-6)
    t = np.linspace(0.0, 1.0, 20, endpoint=False)
    jr = joint_trajectory(right, rs.parameters, t, 1.0)
    jl = joint_trajectory(left, ls.parameters, t, 1.0)
    assert np.allclose(jl.wrist, jr.wrist * [-1, 1, 1], atol=1e-6)
    assert np.allclose(jl.swivel, -jr.swivel, atol=1e-5)


def test_bad_requests():
    with pytest.raises(InputError):
        FigureRequest(100 * DEG, 0.0, 0.0, 0.05, [0, 0.3, -0.1])
    with pytest.raises(InputError):
        FigureRequest(0.0, 0.0, 0.0, -0.05, [0, 0.3, -0.1])
    with pytest.raises(InputError):
        FigureRequest(0.0, 0.0, 0.0, 0.05, [0, 0.3])
    with pytest.raises(InputError):
        FigureRequest(np.nan, 0.0, 0.0, 0.05, [0, 0.3, -0.1])
