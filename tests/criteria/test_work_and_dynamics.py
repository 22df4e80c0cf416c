from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pinocchio as pin
import pytest

from armposture.criteria.criterion_two import LockedWristDynamics, joint_work, step_work
from armposture.criteria.symbolic_dynamics import SymbolicArm, check_against_pinocchio

URDF = Path(__file__).resolve().parents[2] / "urdf" / "exo_ul7_right.urdf"


@pytest.fixture(scope="module")
def model():
    if not URDF.is_file():
        pytest.skip(f"{URDF} not present")
    return pin.buildModelFromUrdf(str(URDF))


def test_eq101_same_sign_hand_worked():
    # trapezoids: (2+4)/2*0.1 = 0.3, (-1-3)/2*0.2 = -0.4, (0+5)/2*(-0.1) = -0.25, 0
    w = joint_work([2.0, -1.0, 0.0, 3.0], [4.0, -3.0, 5.0, 3.0], [0.1, 0.2, -0.1, 0.0])
    assert np.allclose(w, [0.3, -0.4, -0.25, 0.0], atol=1e-15)
    assert step_work([2.0, -1.0, 0.0, 3.0], [4.0, -3.0, 5.0, 3.0],
                     [0.1, 0.2, -0.1, 0.0]) == pytest.approx(0.95, abs=1e-15)


def test_eq102_zero_crossing_hand_worked():
    # T from -1 to 3 over dq = 0.2: zero at h = 1*0.2/4 = 0.05; triangles 0.05*1/2 and
    # 0.15*3/2 -> eq 102: 0.15*3/2 - 0.05*(-1)/2 = 0.25 (both parts counted)
    assert joint_work(-1.0, 3.0, 0.2) == pytest.approx(0.25, abs=1e-15)
    # T from 2 to -2 over dq = -0.4: h = 0.2, W = 0.2*(-2)/2 - 0.2*2/2 = -0.4
    assert joint_work(2.0, -2.0, -0.4) == pytest.approx(-0.4, abs=1e-15)
    # against a fine quadrature of |T| linear in q
    s = np.linspace(0.0, 1.0, 200001)
    area = np.trapezoid(np.abs(-1.0 + 4.0 * s), s) * 0.2
    assert abs(joint_work(-1.0, 3.0, 0.2)) == pytest.approx(area, rel=1e-8)


def test_work_is_continuous_at_a_torque_zero():
    eps = 1e-9
    assert joint_work(-eps, 3.0, 0.2) == pytest.approx(joint_work(0.0, 3.0, 0.2), abs=1e-8)
    assert joint_work(0.0, 0.0, 0.3) == 0.0


def test_rnea_equals_crba_plus_nonlinear_effects(model):
    data = model.createData()
    rng = np.random.default_rng(7)
    dyn = LockedWristDynamics(SimpleNamespace(model=model), locked_wrist=(0.1, -0.2, 0.05))
    for _ in range(20):
        q4 = rng.uniform(model.lowerPositionLimit[:4], model.upperPositionLimit[:4])
        v4, a4 = rng.normal(size=4), rng.normal(size=4)
        q = np.concatenate([q4, [0.1, -0.2, 0.05]])
        v = np.concatenate([v4, np.zeros(3)])
        a = np.concatenate([a4, np.zeros(3)])
        mass = pin.crba(model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        nle = pin.nonLinearEffects(model, data, q, v)
        expected = mass @ a + nle
        assert np.allclose(pin.rnea(model, data, q, v, a), expected, atol=1e-10)
        assert np.allclose(dyn.torques(q4, v4, a4), expected[:4], atol=1e-10)
    # at rest only gravity remains (wrist locked at the same angles)
    g = pin.computeGeneralizedGravity(model, data, np.array([0, 0, 0, 0, 0.1, -0.2, 0.05]))
    assert np.allclose(dyn.torques(np.zeros(4), np.zeros(4), np.zeros(4)), g[:4], atol=1e-12)


def test_casadi_rnea_matches_pinocchio(model):
    sym = SymbolicArm(model, frame="wrist")
    assert check_against_pinocchio(model, sym, samples=30, seed=3) < 1e-9
    data = model.createData()
    rng = np.random.default_rng(4)
    for _ in range(10):
        q = rng.uniform(model.lowerPositionLimit, model.upperPositionLimit)
        pin.framesForwardKinematics(model, data, q)
        ref = data.oMf[model.getFrameId("wrist")].translation
        assert np.allclose(np.asarray(sym.frame_position(q)).ravel(), ref, atol=1e-12)


def test_casadi_rnea_on_a_second_model():
    sample = pin.buildSampleModelManipulator()
    assert check_against_pinocchio(sample, samples=20, seed=5) < 1e-9
