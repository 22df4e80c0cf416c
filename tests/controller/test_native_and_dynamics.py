"""The vectorised dynamics and the compiled candidate kernel of Criterion II.

Both are checked against independent references: ``pinocchio.rnea`` posture by posture,
and the NumPy path of the same search.
"""

from __future__ import annotations

import shutil

import numpy as np
import pytest

import armposture
from armposture.criteria import criterion_two, load_criterion_two
from armposture.criteria.criterion_two import CandidateDynamics, GreedyStepper
from armposture.exceptions import JointLimitError, UnreachableError
from armposture.kinematics import Fan


def _rnea(arm, q4, qd4, qdd4, locked):
    import pinocchio as pin

    data = arm.model.createData()
    out = []
    for q, v, a in zip(q4, qd4, qdd4, strict=True):
        out.append(pin.rnea(arm.model, data, np.r_[q, locked], np.r_[v, 0, 0, 0],
                            np.r_[a, 0, 0, 0])[:4])
    return np.array(out)


@pytest.mark.parametrize(("side", "kw", "locked"), [
    ("right", {}, (0.0, 0.0, 0.0)),
    ("right", {}, (0.4, -0.3, 0.2)),
    ("left", dict(body_mass=60.0, height=1.62), (0.0, 0.2, -0.1)),
])
def test_vectorised_newton_euler_equals_pinocchio_rnea(side, kw, locked):
    arm = armposture.load_exo_ul7(side, **kw)
    dyn = CandidateDynamics(arm, locked)
    rng = np.random.default_rng(3)
    sign = 1.0 if side == "right" else -1.0
    for wrist in ([0.1 * sign, 0.35, -0.2], [0.25 * sign, 0.1, -0.3], [-0.1 * sign, 0.3, 0.1]):
        w = np.array(wrist)
        q0 = arm.nearest_feasible(w, 0.0).q
        fan = Fan(arm, w, q0, float(arm.swivel(q0)))
        phi = np.linspace(-np.pi, np.pi, 73)
        q = fan.angles(phi)[0][:, :4]
        qd = 3.0 * rng.standard_normal(q.shape)
        qdd = 300.0 * rng.standard_normal(q.shape)
        ctx = dyn.constants(w, float(phi[11]), q[11])
        ours = dyn.torques(ctx, phi, q, qd, qdd)
        ref = _rnea(arm, q, qd, qdd, np.asarray(locked))
        assert np.max(np.abs(ours - ref)) <= 1e-10 * max(1.0, np.max(np.abs(ref)))


def _reach(rate=100.0, duration=0.6):
    t = np.arange(0.0, duration + 0.5 / rate, 1.0 / rate)
    s = t / duration
    p = 10 * s**3 - 15 * s**4 + 6 * s**5
    a, b = np.array([0.15, 0.25, -0.25]), np.array([-0.05, 0.40, 0.05])
    return t, a + p[:, None] * (b - a)


needs_cc = pytest.mark.skipif(shutil.which("cc") is None, reason="no C compiler 'cc' on PATH")


@pytest.fixture
def arm(tmp_path, monkeypatch):
    """The right arm, with a fresh ARMPOSTURE_CACHE (the kernel is compiled anew)."""
    monkeypatch.setenv("ARMPOSTURE_CACHE", str(tmp_path))
    return armposture.load_exo_ul7("right")


@pytest.fixture
def stepper(arm):
    """The Criterion II stepper of ``arm`` on the compiled kernel."""
    return GreedyStepper(arm, load_criterion_two(), native=True)


@needs_cc
def test_compiled_candidates_equal_the_numpy_path(arm):
    cfg = load_criterion_two()
    native = GreedyStepper(arm, cfg, native=True)
    plain = GreedyStepper(arm, cfg, native=False)
    assert native.native is not None and plain.native is None
    rng = np.random.default_rng(5)
    w = np.array([0.12, 0.33, -0.18])
    q_prev = np.asarray(arm.nearest_feasible(w + [0.003, -0.002, 0.001], -0.4).q)[:4]
    qd_prev, tau_prev = rng.standard_normal(4), 5.0 * rng.standard_normal(4)
    phis = np.linspace(-np.pi, np.pi, 91)
    ctx_n = native._native_context(w, -0.4, q_prev, qd_prev, tau_prev, 0.01)
    fan, q_ref = plain._fan(w, q_prev, -0.4, 0)
    a = native.evaluate(ctx_n, phis, q_prev, qd_prev, tau_prev, 0.01)
    b = plain.evaluate((fan, q_ref, [None], w), phis, q_prev, qd_prev, tau_prev, 0.01)
    ok = np.isfinite(b[0])
    assert ok.sum() > 20 and np.array_equal(np.isfinite(a[0]), ok)
    assert np.allclose(a[0][ok], b[0][ok], rtol=1e-10, atol=1e-10)
    for x, y in zip(a[1:], b[1:], strict=True):
        assert np.allclose(x[ok], y[ok], rtol=1e-10, atol=1e-10)


@needs_cc
def test_compiled_branch_choice_is_the_one_of_arm_inverse(arm, stepper):
    """The C prepare step picks the branch Arm.inverse picks with q_reference (limits
    ignored) and unwraps it to within pi of the previous joints, as the NumPy path."""
    rng = np.random.default_rng(17)
    checked = 0
    for _ in range(40):
        w = rng.uniform([-0.2, 0.1, -0.3], [0.25, 0.4, 0.15])
        phi = float(rng.uniform(-np.pi, np.pi))
        try:
            q_all = np.asarray(arm.inverse_all(w, phi).q)
        except UnreachableError:
            continue
        for b in range(q_all.shape[0]):
            # a previous posture near branch b, shifted by whole turns on some joints
            q_prev = q_all[b, :4] + 0.05 * rng.standard_normal(4)
            q_prev += 2 * np.pi * rng.integers(-1, 2, size=4)
            ctx = stepper._native_context(w, phi, q_prev, np.zeros(4), np.zeros(4), 0.01)
            assert ctx is not None
            q_ref = stepper.reference(w, phi, q_prev, 0)
            np.testing.assert_allclose(ctx[1].params[2:6], q_ref, rtol=0, atol=1e-12)
            checked += 1
    assert checked > 40


@needs_cc
def test_the_step_in_c_is_the_python_search_on_the_same_kernel(arm, stepper):
    """armposture_c2_step (the whole greedy step in C, its state in the caller's
    buffer) against GreedyStepper._search on the compiled kernel: the same bits; and
    the state it leaves is the next step's."""
    rng = np.random.default_rng(29)
    compared = 0
    for _ in range(60):
        w = rng.uniform([-0.15, 0.15, -0.3], [0.2, 0.4, 0.1])
        phi_prev = float(rng.uniform(-np.pi, np.pi))
        try:
            got = arm.nearest_feasible(w + rng.normal(0.0, 0.002, 3), phi_prev)
        except (JointLimitError, UnreachableError):
            continue
        phi_prev = float(got.swivel)
        q_prev = np.asarray(got.q)[:4]
        qd_prev, tau_prev = rng.normal(0.0, 0.5, 4), rng.normal(0.0, 3.0, 4)
        phi_before = None if rng.random() < 0.3 else phi_prev - float(rng.normal(0.0, 0.01))
        ctx = stepper._native_context(w, phi_prev, q_prev, qd_prev, tau_prev, 0.01)
        if ctx is None:
            continue
        ref = stepper._search(ctx, w, phi_prev, q_prev, qd_prev, tau_prev, 0.01, phi_before,
                              restart=False)
        if ref is None:  # no candidate of the continuous branch: the NumPy restart path
            continue
        ours = stepper.step(w, phi_prev, q_prev, qd_prev, tau_prev, 0.01, 1, phi_before)
        assert ours[0] == ref[0]
        for a, b in zip(ours[1:], ref[1:], strict=True):
            assert np.array_equal(a, b)
        state = stepper._ws.state
        assert state[0] == ours[0] and state[1] == phi_prev and state[2] == 1.0
        np.testing.assert_array_equal(state[3:7], ours[2])
        np.testing.assert_array_equal(state[7:11], ours[3])
        np.testing.assert_array_equal(state[11:15], ours[5])
        compared += 1
    assert compared >= 30, compared


@needs_cc
def test_compiled_evaluation_grows_past_its_buffers(arm):
    cfg = load_criterion_two()
    native = GreedyStepper(arm, cfg, native=True)
    plain = GreedyStepper(arm, cfg, native=False)
    w = np.array([0.1, 0.35, -0.2])
    q_prev = np.asarray(arm.nearest_feasible(w, -0.5).q)[:4]
    qd_prev, tau_prev = np.full(4, 0.3), np.array([1.0, -2.0, 0.5, 3.0])
    phis = np.linspace(-np.pi, np.pi, 1001)
    ctx_n = native._native_context(w, -0.5, q_prev, qd_prev, tau_prev, 0.01)
    a = native.evaluate(ctx_n, phis, q_prev, qd_prev, tau_prev, 0.01)
    fan, q_ref = plain._fan(w, q_prev, -0.5, 0)
    b = plain.evaluate((fan, q_ref, [None], w), phis, q_prev, qd_prev, tau_prev, 0.01)
    ok = np.isfinite(b[0])
    assert ok.sum() > 200 and np.array_equal(np.isfinite(a[0]), ok)
    for x, y in zip(a, b, strict=True):
        assert np.allclose(x[ok], y[ok], rtol=1e-10, atol=1e-10)
    # a step after the grown evaluation still agrees with the NumPy path
    got_n = native.step(w, -0.5, q_prev, qd_prev, tau_prev, 0.01, 1)
    got_p = plain.step(w, -0.5, q_prev, qd_prev, tau_prev, 0.01, 1)
    assert abs(got_n[0] - got_p[0]) < 1e-9
    for x, y in zip(got_n[1:], got_p[1:], strict=True):
        assert np.allclose(x, y, rtol=1e-9, atol=1e-9)


@needs_cc
def test_criterion_two_is_the_same_with_and_without_the_compiled_kernel(arm, monkeypatch):
    t, w = _reach()
    with_native = criterion_two(arm, t, w, -0.3)
    monkeypatch.setenv("ARMPOSTURE_NATIVE", "0")
    without = criterion_two(arm, t, w, -0.3)
    assert np.allclose(with_native.swivel, without.swivel, atol=1e-10)
    assert np.allclose(with_native.work, without.work, rtol=1e-9, atol=1e-12)
