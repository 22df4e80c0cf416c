"""Identification of g_PS, b_PS, B_PS (eqs 6-7) from noisy simulated tests."""

import numpy as np
import pytest

from armposture.exceptions import DegenerateFitError, ShapeError
from armposture.wrist import identification as ident
from armposture.wrist.force_control import GC


def test_recovers_paper_parameters_within_5_percent():
    res = ident.identify_ps_axis(np.random.default_rng(7), n_trials=5, duration=8.0)
    assert res.gravity == pytest.approx(2.254, rel=0.05)
    assert res.damping == pytest.approx(0.055, rel=0.05)
    assert res.inertia == pytest.approx(0.012, rel=0.05)
    assert all(f.r2 > 0.97 for f in res.gravity_fits)
    # The raw eq 7 regression under a sampled gravity compensation is biased by
    # g_hat * latency (+31 % here): the correction is what makes b right.
    assert res.damping_raw > 1.2 * 0.055


def test_latency_model_explains_raw_damping():
    # With a nearly continuous compensation (2 kHz, no delay) the raw regression is right.
    sim = ident.simulate_backdriven_test(np.random.default_rng(1), GC, rate=2000.0,
                                         delay_steps=0, duration=6.0)
    _, qd, qdd, tau = ident.filtered_derivatives(sim.q_measured, sim.tau_sensed, 2000.0)
    fit = ident.fit_inertia_friction(tau[2000:-2000], qd[2000:-2000], qdd[2000:-2000])
    assert fit.damping == pytest.approx(0.055 + ident.latency_damping(2.254, 2000.0, 0), rel=0.03)
    assert fit.inertia == pytest.approx(0.012, rel=0.03)


def test_regressions_are_exact_on_noise_free_data():
    q = np.linspace(-0.6, 0.6, 10)
    g = ident.fit_gravity(q, 2.254 * np.sin(q) + 0.1)
    assert (g.gravity, g.offset, g.r2) == pytest.approx((2.254, 0.1, 1.0))
    t = np.linspace(0, 5, 500)
    qd, qdd = np.sin(3 * t), np.cos(5 * t)
    f = ident.fit_inertia_friction(0.2 + 0.055 * qd + 0.012 * qdd, qd, qdd)
    assert (f.offset, f.damping, f.inertia) == pytest.approx((0.2, 0.055, 0.012))


def test_degenerate_regressions():
    with pytest.raises(DegenerateFitError):
        ident.fit_inertia_friction(np.ones(50), np.zeros(50), np.zeros(50))
    with pytest.raises(DegenerateFitError):
        ident.fit_gravity([0.1, 0.2], [1.0, 2.0])
    with pytest.raises(ShapeError):
        ident.fit_gravity([0.1, 0.2, 0.3], [1.0, 2.0])
