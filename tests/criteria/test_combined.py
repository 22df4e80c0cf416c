import math

import numpy as np
import pytest

from armposture.criteria import combine, fit_weight, fit_weight_to_recording, mouth_target
from armposture.exceptions import DegenerateFitError

from .conftest import minimum_jerk


def test_combine_is_the_shorter_arc_weighted_mean():
    assert float(combine(0.2, -0.4, 1.0)) == pytest.approx(0.2)
    assert float(combine(0.2, -0.4, 0.0)) == pytest.approx(-0.4)
    assert float(combine(0.2, -0.4, 0.25)) == pytest.approx(0.25 * 0.2 + 0.75 * -0.4)
    # across +-pi: 170 deg and -170 deg average to 180 deg, not 0
    mid = float(combine(math.radians(170), math.radians(-170), 0.5))
    assert abs(abs(mid) - math.pi) < 1e-12


def test_fit_recovers_a_known_weight_and_reports_the_unconstrained_value():
    rng = np.random.default_rng(8)
    one = rng.uniform(-1.5, 0.0, 200)
    two = one + rng.uniform(-0.6, 0.6, 200)
    measured = combine(one, two, 0.3) + rng.normal(scale=1e-3, size=200)
    fit = fit_weight(measured, one, two)
    assert fit.weight == pytest.approx(0.3, abs=0.01)
    assert fit.rms < fit.rms_one and fit.rms < fit.rms_two
    beyond = combine(one, two, 0.0) + 0.5 * np.angle(np.exp(1j * (two - one)))  # w = -0.5
    fit2 = fit_weight(beyond, one, two)
    assert fit2.unconstrained == pytest.approx(-0.5, abs=1e-9) and fit2.weight == 0.0


def test_fit_degenerate():
    with pytest.raises(DegenerateFitError):
        fit_weight([0.1, 0.2], [0.1, 0.2], [0.1, 0.2])
    with pytest.raises(DegenerateFitError):
        fit_weight([0.1], [0.1], [0.3])


def test_fit_to_a_recording_of_centres(arm):
    t, w = minimum_jerk([0.15, 0.25, -0.25], [0.0, 0.40, 0.0], duration=0.5, rate=50.0)
    shoulder = np.array([0.3, -0.1, 1.2])  # a laboratory origin: only W - S matters
    swivel = np.linspace(-0.4, -0.6, len(t))
    q = arm.inverse(w, swivel)
    _, e, wr = arm.joint_centres(q)
    fit, series = fit_weight_to_recording(arm, t, shoulder + 0 * wr, shoulder + e,
                                          shoulder + wr, mouth_target(1.75))
    assert np.allclose(series["measured"], swivel, atol=1e-9)
    assert 0.0 <= fit.weight <= 1.0 and fit.samples == len(t)
    assert fit.rms <= min(fit.rms_one, fit.rms_two) + 1e-12
