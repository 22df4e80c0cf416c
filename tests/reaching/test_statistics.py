import math

import numpy as np
import pytest

from armposture.exceptions import DegenerateFitError
from armposture.reaching import (
    consistency_summary,
    mean_target_category,
    mean_target_errors,
    posture_differences,
    slope_category,
    systematic_errors,
    trajectory_slope,
)
from armposture.reaching.protocol import TrialSpec
from armposture.reaching.subject import Trial


def _trial(start, end, phi_start, phi_end, subject="A", n=50, rate=100.0):
    t = np.arange(n) / rate
    s = np.clip((t - 0.15) / (t[-1] - 0.3), 0, 1)
    phi = phi_start + (phi_end - phi_start) * s
    z = np.zeros((n, 3))
    return Trial(subject, TrialSpec(1, 1, start, end), t, z, z, z, z, phi)


def test_posture_difference_by_hand():
    d = math.radians
    trials = [
        _trial(25, 33, d(-30), d(-40)),
        _trial(25, 33, d(-34), d(-44)),  # start at 25: mean -32; end at 33: mean -42
        _trial(33, 25, d(-41), d(-35)),  # start at 33: -41; end at 25: -35
    ]
    sw = [t.swivel for t in trials]
    diffs = posture_differences(trials, sw)
    assert diffs["A"][25] == pytest.approx(d(3.0))  # |-32 - (-35)|
    assert diffs["A"][33] == pytest.approx(d(1.0))  # |-41 - (-42)|
    summ = consistency_summary(diffs)
    assert summ["A"]["median"] == pytest.approx(d(2.0)) and summ["A"]["max"] == pytest.approx(d(3))


def test_posture_difference_across_pi():
    # postures either side of +-180 deg are 2 deg apart, not 358
    trials = [_trial(25, 33, math.radians(179), 0.0), _trial(33, 25, 0.0, math.radians(-179))]
    diffs = posture_differences(trials, [t.swivel for t in trials])
    assert diffs["A"][25] == pytest.approx(math.radians(2.0))


def test_systematic_error_and_mean_target():
    trials = [_trial(25, 33, 0.1, 0.2), _trial(33, 25, 0.25, 0.05)]
    meas = [t.swivel for t in trials]
    est = [t.swivel + 0.3 for t in trials]
    err = systematic_errors(trials, meas, est)
    assert err[("A", 25)]["start"] == pytest.approx(0.3)
    assert err[("A", 33)]["end"] == pytest.approx(0.3)
    mt = mean_target_errors(trials, meas, est)
    assert mt[("A", 25)] == pytest.approx(0.3) and mt[("A", 33)] == pytest.approx(0.3)
    assert mean_target_category(math.radians(5)) == "green"
    assert mean_target_category(math.radians(15)) == "yellow"
    assert mean_target_category(math.radians(25)) == "red"


def test_slope_definition_and_categories():
    rng = np.random.default_rng(0)
    est = np.linspace(-0.5, 0.2, 80)
    meas = 0.92 * est + 0.1 + rng.normal(scale=1e-4, size=est.size)
    assert trajectory_slope(meas, est) == pytest.approx(0.92, abs=1e-3)
    # regression of measured ON estimated: not the inverse slope
    assert trajectory_slope(2.0 * est, est) == pytest.approx(2.0)
    assert math.isnan(trajectory_slope(meas, np.full_like(est, 0.3)))
    assert slope_category(0.92) == "green" and slope_category(-0.66) == "red"
    assert slope_category(0.0) == "yellow" and slope_category(math.nan) == "undefined"
    with pytest.raises(DegenerateFitError):
        trajectory_slope([0.1, 0.2], [0.1, 0.2])
    # a 2 pi offset between the two series does not change the slope
    assert trajectory_slope(meas, est + 2 * math.pi) == pytest.approx(0.92, abs=1e-3)


def test_failed_estimate_gives_undefined_slope_not_a_crash():
    from armposture.reaching import trajectory_slopes

    trials = [_trial(25, 33, 0.1, 0.2), _trial(33, 25, 0.25, 0.05)]
    meas = [t.swivel for t in trials]
    est = [trials[0].swivel * 0.5, np.full(trials[1].time.shape, np.nan)]
    p = trajectory_slopes(trials, meas, est)
    assert p[0] == pytest.approx(2.0) and math.isnan(p[1])
