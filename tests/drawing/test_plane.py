import numpy as np
import pytest

from armposture.drawing import (
    normal_from_plane,
    plane_of_motion,
    primed_from_st,
)
from armposture.exceptions import DegenerateFitError, NonFiniteError, ShapeError, TrajectoryError

DEG = np.pi / 180


def _figure_in_plane(chi, psi, sigma, n=128, a=0.06, c=0.05, harmonics=False):
    """A figure drawn in the primed frame (eq 13b) and rotated into the ST frame."""
    t = np.linspace(0.0, 1.2, n, endpoint=False)
    w = 2 * np.pi * t / 1.2
    y = a * np.cos(w)
    z = c * np.cos(w - (-sigma))  # lag(y') - lag(z') = sigma
    if harmonics:  # planar but not sinusoidal
        y = y + 0.01 * np.cos(3 * w + 0.3)
        z = z + 0.008 * np.sin(2 * w)
    primed = np.stack([0.02 + 0 * w, y, z], 1)
    rot = primed_from_st(chi, psi)
    return t, np.array([0.3, 0.1, 0.2]) + primed @ rot  # r = R^T r'


@pytest.mark.parametrize("chi,psi,sigma", [(0, 0, -90), (20, -30, -40), (-60, 40, 130),
                                           (75, 10, 60), (-10, -80, -120)])
def test_plane_recovered_for_known_planes(chi, psi, sigma):
    t, p = _figure_in_plane(chi * DEG, psi * DEG, sigma * DEG)
    pl = plane_of_motion(t, p, frame="st")
    assert pl.azimuth == pytest.approx(chi * DEG, abs=1e-9)
    assert pl.elevation == pytest.approx(psi * DEG, abs=1e-9)
    assert pl.slant == pytest.approx(sigma * DEG, abs=1e-9)
    assert np.allclose(pl.normal, normal_from_plane(chi * DEG, psi * DEG))
    assert pl.planarity < 1e-12
    assert pl.lateral_amplitude == pytest.approx(0.06)
    assert pl.vertical_amplitude == pytest.approx(0.05)


def test_planarity_of_planar_non_sinusoidal_figure_is_zero():
    t, p = _figure_in_plane(0.4, -0.7, 1.0, harmonics=True)
    pl = plane_of_motion(t, p, frame="st")
    assert pl.planarity < 1e-12
    assert np.allclose(pl.normal, normal_from_plane(0.4, -0.7))


def test_planarity_of_a_saddle_matches_the_closed_form():
    # x' = c sin 2w, y' = a cos w, z' = a sin w: b = x', epsilon = sqrt(2) c / a
    t = np.linspace(0, 1, 256, endpoint=False)
    w = 2 * np.pi * t
    a, c = 0.1, 0.01
    p = np.stack([c * np.sin(2 * w), a * np.cos(w), a * np.sin(w)], 1)
    pl = plane_of_motion(t, p, frame="st")
    assert pl.planarity == pytest.approx(np.sqrt(2) * c / a, rel=1e-12)


def test_sign_conventions_of_the_paper():
    t = np.linspace(0, 1, 64, endpoint=False)
    w = 2 * np.pi * t
    r = 0.1
    # base frame, right arm: x right, z up. Clockwise as the subject sees it:
    # right -> down -> left -> up.
    cw = np.stack([r * np.cos(w), 0.4 + 0 * w, -r * np.sin(w)], 1)
    pl = plane_of_motion(t, cw)
    assert pl.normal[0] == pytest.approx(1.0)  # b_x = +1 for clockwise (paper)
    assert pl.slant == pytest.approx(-np.pi / 2)
    ccw = cw[::-1].copy()
    assert plane_of_motion(t, ccw).slant == pytest.approx(np.pi / 2)
    # upper part of the figure anterior -> negative elevation (Fig 2 text)
    tilt = np.stack([r * np.cos(w), 0.4 + 0.3 * r * np.sin(w), r * np.sin(w)], 1)
    assert plane_of_motion(t, tilt).elevation < 0
    # medial part (x < 0 for the right arm) anterior -> positive azimuth
    yaw = np.stack([r * np.cos(w), 0.4 - 0.3 * r * np.cos(w), r * np.sin(w)], 1)
    assert plane_of_motion(t, yaw).azimuth > 0
    # mirror: the same figure drawn with the left arm, mirrored, gives the same numbers
    mirrored = yaw * np.array([-1.0, 1.0, 1.0])
    left = plane_of_motion(t, mirrored, side="left")
    right = plane_of_motion(t, yaw, side="right")
    for name in ("azimuth", "elevation", "slant", "planarity"):
        assert getattr(left, name) == pytest.approx(getattr(right, name), abs=1e-12)
    # right goes with down: the upper part is medial -> |slant| < 90 deg (Fig 2 text)
    slanted = np.stack([r * np.cos(w), 0.4 + 0 * w, -r * np.cos(w - 0.6)], 1)
    assert abs(plane_of_motion(t, slanted).slant) < np.pi / 2
    # left goes with down: the upper part is lateral -> |slant| > 90 deg
    slanted = np.stack([-r * np.cos(w), 0.4 + 0 * w, -r * np.cos(w - 0.6)], 1)
    assert abs(plane_of_motion(t, slanted).slant) > np.pi / 2


def test_several_cycles_repeated_end_and_nonuniform_sampling_agree():
    t, p = _figure_in_plane(0.3, 0.2, -0.8, n=64)
    ref = plane_of_motion(t, p, frame="st")
    t3 = np.concatenate([t, t + 1.2, t + 2.4])
    p3 = np.vstack([p, p, p])
    many = plane_of_motion(t3, p3, frame="st")
    assert many.cycles == 3
    assert many.elevation == pytest.approx(ref.elevation, abs=1e-12)
    te = np.append(t, 1.2)
    pe = np.vstack([p, p[:1]])
    assert plane_of_motion(te, pe, frame="st").slant == pytest.approx(ref.slant, abs=1e-12)
    # non-uniform samples of the same ellipse: finite differences, close but not exact
    rng = np.random.default_rng(5)
    tn = np.sort(np.concatenate([[0.0], rng.uniform(0, 1.2, 600)]))
    wn = 2 * np.pi * tn / 1.2
    primed = np.stack([0.02 + 0 * wn, 0.06 * np.cos(wn), 0.05 * np.cos(wn + -0.8)], 1)
    pn = np.array([0.3, 0.1, 0.2]) + primed @ primed_from_st(0.3, 0.2)
    nu = plane_of_motion(tn, pn, frame="st", cycles=1)
    assert nu.elevation == pytest.approx(0.2, abs=2e-3)
    assert nu.azimuth == pytest.approx(0.3, abs=2e-3)


def test_bad_input_raises_specific_errors():
    t, p = _figure_in_plane(0.0, 0.0, -1.0)
    with pytest.raises(TrajectoryError, match="not closed"):
        plane_of_motion(t[: len(t) // 2], p[: len(t) // 2], frame="st", cycles=1)
    with pytest.raises(TrajectoryError, match="at least 16"):
        plane_of_motion(t[:10], p[:10])
    with pytest.raises(TrajectoryError, match="increase"):
        plane_of_motion(np.zeros_like(t), p)
    line = np.outer(np.cos(2 * np.pi * t / 1.2), [0.1, 0.05, -0.02])
    with pytest.raises(DegenerateFitError, match="straight line"):
        plane_of_motion(t, line)
    with pytest.raises(DegenerateFitError, match="does not move"):
        plane_of_motion(t, np.ones_like(p))
    bad = p.copy()
    bad[3, 2] = np.nan
    with pytest.raises(NonFiniteError):
        plane_of_motion(t, bad)
    with pytest.raises(ShapeError):
        plane_of_motion(t, p.T)
    with pytest.raises(ShapeError):
        plane_of_motion(t[:-1], p)
