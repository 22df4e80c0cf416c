import numpy as np
import pytest

from armposture.drawing import curvature, fit_power_law, fundamental, tangential_velocity
from armposture.exceptions import DegenerateFitError, NonFiniteError, ShapeError, TrajectoryError


def test_fundamental_of_a_sinusoid_and_distortion_of_a_square_wave():
    t = np.linspace(0.0, 3.0, 300, endpoint=False)  # 2 cycles of period 1.5 s
    x = 0.2 + 0.5 * np.cos(2 * np.pi * t / 1.5 - 1.0)
    f = fundamental(t, x)
    assert f.cycles == 2
    assert f.period == pytest.approx(1.5)
    assert f.mean[0] == pytest.approx(0.2)
    assert f.amplitude[0] == pytest.approx(0.5)
    assert f.phase[0] == pytest.approx(1.0)
    assert f.distortion[0] < 1e-12
    # square wave: the fundamental holds 8/pi^2 of the power -> sqrt(1 - 8/pi^2)
    n = 4000
    ts = np.arange(n) / n
    sq = np.where(ts < 0.5, 1.0, -1.0)
    fs = fundamental(ts, sq, cycles=1)
    assert fs.amplitude[0] == pytest.approx(4 / np.pi, rel=1e-5)
    assert fs.distortion[0] == pytest.approx(np.sqrt(1 - 8 / np.pi**2), rel=1e-3)


def test_fundamental_with_nonuniform_sampling():
    rng = np.random.default_rng(4)
    t = np.sort(rng.uniform(0, 1, 200))
    t = np.concatenate([[0.0], t, [1.0]])
    x = 1.0 + 0.3 * np.cos(2 * np.pi * t - 0.4)
    f = fundamental(t, x, cycles=1)
    assert f.amplitude[0] == pytest.approx(0.3, rel=1e-9)
    assert f.phase[0] == pytest.approx(0.4, rel=1e-9)


def _ellipse(n=400, a=0.2, b=0.08, period=1.3):
    t = np.linspace(0.0, period, n, endpoint=False)
    w = 2 * np.pi * t / period
    # an exact harmonic ellipse in an oblique plane
    u = np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5])
    v = np.cross(u, [0.2, 0.1, 1.0])
    v /= np.linalg.norm(v)
    p = np.array([0.1, 0.3, -0.1]) + a * np.cos(w)[:, None] * u + b * np.sin(w)[:, None] * v
    return t, p, a, b, period


def test_power_law_exponent_two_thirds_on_an_exact_ellipse():
    t, p, a, b, period = _ellipse()
    exponent, gain = fit_power_law(t, p)
    assert abs(exponent - 2.0 / 3.0) < 1e-6
    # v^3 kappa = |V x A| = a b p^3  ->  omega = (a b)^(1/3) p kappa^(2/3)
    assert gain == pytest.approx((a * b) ** (1 / 3) * 2 * np.pi / period, rel=1e-9)


def test_power_law_with_repeated_end_point_and_finite_differences():
    t, p, *_ = _ellipse(n=401)
    t = np.linspace(0.0, 1.3, 401)
    w = 2 * np.pi * t / 1.3
    p = np.stack([0.2 * np.cos(w), 0.08 * np.sin(w), 0 * w], 1)
    assert abs(fit_power_law(t, p).exponent - 2 / 3) < 1e-9
    # finite differences are only second-order accurate
    assert abs(fit_power_law(t, p, method="gradient").exponent - 2 / 3) < 1e-2


def test_curvature_and_speed_of_a_circle():
    t = np.linspace(0, 2, 100, endpoint=False)
    w = np.pi * t
    p = np.stack([0.1 * np.cos(w), 0.1 * np.sin(w), 0 * w], 1)
    assert np.allclose(curvature(t, p), 10.0)
    assert np.allclose(tangential_velocity(t, p), 0.1 * np.pi)
    with pytest.raises(DegenerateFitError, match="constant"):
        fit_power_law(t, p)


def test_power_law_bad_input():
    t, p, *_ = _ellipse()
    with pytest.raises(DegenerateFitError):
        fit_power_law(t, np.stack([t, 2 * t, 0 * t], 1) * 0 + np.cos(2 * np.pi * t / 1.3)[:, None])
    bad = p.copy()
    bad[10, 1] = np.nan
    with pytest.raises(NonFiniteError):
        fit_power_law(t, bad)
    with pytest.raises(ShapeError):
        fit_power_law(t, p[:, :2])
    with pytest.raises(TrajectoryError, match="at least"):
        fit_power_law(t[:5], p[:5])
    with pytest.raises(TrajectoryError, match="increase"):
        fit_power_law(t[::-1], p)
    with pytest.raises(TrajectoryError, match="not closed"):
        fit_power_law(t[:200], p[:200], method="spectral")
