"""The angle helpers' fast paths give the bits of the array formula; NaN stays, inf is refused."""

from __future__ import annotations

import math

import numpy as np
import pytest

from armposture.exceptions import NonFiniteError
from armposture.kinematics import angle_distance, in_reach, wrap_angle, wrap_angle_closed_below

X = np.random.default_rng(7).uniform(-30, 30, 400)


def test_numpy_scalars_and_floats_give_the_array_bits():
    for f in (wrap_angle, wrap_angle_closed_below):
        y = f(X)
        np.testing.assert_array_equal([f(np.float64(v)) for v in X], y)
        np.testing.assert_array_equal([f(float(v)) for v in X], y)


def test_angle_distance_of_floats_is_the_wrapped_difference():
    b = X[::-1].copy()
    expected = np.abs(wrap_angle(X - b))
    singles = [angle_distance(float(p), float(q)) for p, q in zip(X, b, strict=True)]
    np.testing.assert_array_equal(singles, expected)
    np.testing.assert_array_equal(angle_distance(X, b), expected)
    assert angle_distance(0.1, 0.1 + 2 * math.pi) == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize("f", [wrap_angle, wrap_angle_closed_below])
def test_nan_stays_nan_and_infinity_is_refused(f):
    assert math.isnan(f(math.nan))
    out = f(np.array([0.5, np.nan, 7.0]))
    assert math.isnan(out[1]) and np.isfinite(out[[0, 2]]).all()
    for bad in (math.inf, -math.inf, np.float64(np.inf), np.array([0.1, -np.inf])):
        with pytest.raises(NonFiniteError, match="x"):
            f(bad)


def test_angle_distance_refuses_infinity_even_when_both_are_infinite():
    for a, b in ((math.inf, 0.0), (0.0, -math.inf), (math.inf, math.inf)):
        with pytest.raises(NonFiniteError):
            angle_distance(a, b)
    assert math.isnan(angle_distance(math.nan, 0.3))


def test_in_reach_nan_is_out_and_infinity_refused():
    np.testing.assert_array_equal(in_reach(np.array([0.2, np.nan, 0.7]), 0.03, 0.57),
                                  [True, False, False])
    assert in_reach(math.nan, 0.03, 0.57) is False
    with pytest.raises(NonFiniteError, match="distance"):
        in_reach(math.inf, 0.03, 0.57)
