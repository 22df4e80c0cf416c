"""savgol_derivatives against scipy.signal.savgol_filter (the independent oracle)."""

import numpy as np
import pytest
from scipy.signal import savgol_filter

from armposture.criteria.config import load_criterion_two
from armposture.criteria.filtering import savgol_derivatives, smooth_trajectory
from armposture.exceptions import TrajectoryError


def _oracle(x, window, polyorder, delta):
    """The three calls of savgol_filter that the single pass replaces."""
    out = [savgol_filter(x, window, polyorder, deriv=0, axis=0, mode="interp")]
    for d in (1, 2):
        out.append(savgol_filter(x, window, polyorder, deriv=d, delta=delta, axis=0,
                                 mode="interp"))
    return out


def _close(got, ref):
    scale = max(float(np.max(np.abs(ref))), 1e-300)
    return float(np.max(np.abs(got - ref))) <= 1e-12 * scale


def test_random_signals_agree_with_savgol_filter():
    rng = np.random.default_rng(20261215)
    for _ in range(200):
        n = int(rng.integers(3, 160))
        extra = tuple(int(v) for v in rng.integers(1, 4, size=int(rng.integers(0, 3))))
        x = rng.standard_normal((n,) + extra) * 10.0 ** rng.uniform(-3, 3)
        order = int(rng.integers(0, min(6, n)))
        window = int(rng.integers(order + 1, n + 1))
        delta = float(10.0 ** rng.uniform(-3, 0))
        got = savgol_derivatives(x, window, order, delta)
        for d, ref in enumerate(_oracle(x, window, order, delta)):
            assert got[d].shape == x.shape
            assert _close(got[d], ref), (n, extra, order, window, delta, d)


@pytest.mark.parametrize(("n", "window", "order"), [
    (3, 3, 2),    # the shortest signal: the whole signal is one window
    (11, 11, 3),  # window == length: the two edge fits are the same window
    (12, 11, 3),  # the two edge windows overlap
    (5, 3, 0),    # derivatives above the order: zero
    (8, 4, 1),    # even window
    (40, 1, 0),   # a one-sample window: the signal itself, zero derivatives
])
def test_edge_cases_agree_with_savgol_filter(n, window, order):
    rng = np.random.default_rng(n * 100 + window)
    x = rng.standard_normal((n, 3))
    got = savgol_derivatives(x, window, order, 0.01)
    for d, ref in enumerate(_oracle(x, window, order, 0.01)):
        assert _close(got[d], ref), d


def test_one_dimensional_input_and_the_input_is_not_changed():
    x = np.sin(np.linspace(0.0, 3.0, 30))
    before = x.copy()
    got = savgol_derivatives(x, 7, 2, 0.1)
    for d, ref in enumerate(_oracle(x, 7, 2, 0.1)):
        assert got[d].shape == (30,)
        assert _close(got[d], ref)
    assert np.array_equal(x, before)


def test_a_cached_plan_serves_another_step_and_order_correctly():
    rng = np.random.default_rng(7)
    x = rng.standard_normal((50, 3))
    for delta, order in ((0.01, 3), (0.02, 3), (0.01, 2), (0.01, 3)):
        got = savgol_derivatives(x, 9, order, delta)
        for d, ref in enumerate(_oracle(x, 9, order, delta)):
            assert _close(got[d], ref), (delta, order, d)


def test_window_longer_than_the_signal_and_order_not_below_the_window_raise():
    x = np.zeros((5, 3))
    with pytest.raises(ValueError):  # the oracle refuses it too
        savgol_filter(x, 7, 2, axis=0, mode="interp")
    with pytest.raises(TrajectoryError, match="longer than the signal"):
        savgol_derivatives(x, 7, 2, 0.01)
    with pytest.raises(TrajectoryError, match="polyorder"):
        savgol_derivatives(x, 3, 3, 0.01)


def test_smooth_trajectory_uses_the_same_filter_and_names_the_window_setting():
    cfg = load_criterion_two()
    rng = np.random.default_rng(3)
    t = np.arange(60) * 0.01
    p = np.cumsum(rng.standard_normal((60, 3)), axis=0) * 1e-3
    sm = smooth_trajectory(t, p, cfg)
    window = cfg.window_samples(100.0)
    ref = _oracle(p, window, cfg.polyorder, float(np.mean(np.diff(t))))
    for got, r in zip((sm.position, sm.velocity, sm.acceleration), ref, strict=True):
        assert _close(got, r)
    short = t[: window - 1]
    with pytest.raises(TrajectoryError, match="filter.window"):
        smooth_trajectory(short, p[: window - 1], cfg)
