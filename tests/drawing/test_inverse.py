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


@pytest.mark.parametrize("chi,psi,sigma", [(0, 0, -60), (30, -20, -90), (-20, 15, -120)])
def test_rules_alone_satisfy_eqs_a2_and_a3(arm, chi, psi, sigma):
    req = FigureRequest(chi * DEG, psi * DEG, sigma * DEG, 0.05, [0.05, 0.32, -0.12])
    p = rule_parameters(req, arm.upper_arm_length, arm.forearm_length)
    assert float(p.delta2) == np.pi
    v = {n: float(getattr(p, n)) for n in ("theta0", "theta1", "eta0", "eta1", "beta0",
                                           "beta1", "alpha0", "alpha1", "delta1", "delta3")}
    s = np.sin
    # eq A2, written out here independently of the module
    num = (v["eta1"] * s(v["theta0"]) * s(v["eta0"]) * s(v["delta1"])
           + v["alpha1"] * s(v["beta0"]) * s(v["alpha0"]) * s(v["delta3"]))
    den = (v["eta1"] * s(v["theta0"]) * np.cos(v["eta0"]) * s(v["delta1"])
           + v["alpha1"] * s(v["beta0"]) * np.cos(v["alpha0"]) * s(v["delta3"]))
    assert np.degrees(abs(np.angle(np.exp(2j * (np.arctan2(num, den) - chi * DEG))))) / 2 < 0.5
    # the exact motion of the rules alone is close to the request in this range
    t = np.linspace(0.0, 1.0, 64, endpoint=False)
    pl = plane_of_motion(t, wrist_trajectory(p, t, 1.0, arm.upper_arm_length,
                                             arm.forearm_length), frame="st")
    assert abs(np.degrees(pl.azimuth) - chi) < 5.0
    assert abs(np.degrees(pl.elevation) - psi) < 5.0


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


def test_postures_the_joint_limits_reject_are_flagged(arm):
    req = FigureRequest(0.0, 0.0, -90 * DEG, 0.05, [0.10, -0.20, -0.30])
    sol = solve_figure(req, arm.upper_arm_length, arm.forearm_length)
    t = np.linspace(0.0, 1.0, 40, endpoint=False)
    jt = joint_trajectory(arm, sol.parameters, t, 1.0)
    assert 0.0 < jt.rejected_fraction <= 1.0
    branches = arm.inverse_all(jt.wrist, jt.swivel)
    assert np.array_equal(np.asarray(branches.within_limits).any(axis=-1), jt.within_limits)
    assert not np.any(arm.within_limits(jt.q[~jt.within_limits]))
    # the flagged rows still put the wrist where eq 14 does (limits disregarded)
    _, _, w = arm.joint_centres(jt.q)
    assert np.allclose(w, jt.wrist, atol=1e-9)


def test_joint_trajectory_is_continuous_at_the_front(arm):
    req = FigureRequest(0.0, -20 * DEG, -90 * DEG, 0.05, [0.05, 0.32, -0.12])
    sol = solve_figure(req, arm.upper_arm_length, arm.forearm_length)
    jt = joint_trajectory(arm, sol.parameters, np.linspace(0.0, 1.0, 60, endpoint=False), 1.0)
    step = np.angle(np.exp(1j * np.diff(jt.q, axis=0, append=jt.q[:1])))
    assert np.degrees(np.abs(step)).max() < 10.0
