"""The quadratic Donders surface (eq 9): exactness, batches, degenerate input."""

import numpy as np
import pytest

from armposture.exceptions import DegenerateFitError, NonFiniteError, ShapeError
from armposture.wrist import fit_donders
from armposture.wrist.donders import donders_design, donders_surface
from armposture.wrist.rotations import angle_vector_from_rotvec


def synthetic(seed, n=2000, C=(0.02, 0.1, -0.2, 0.3, 0.25, -0.4), noise=0.01):
    rng = np.random.default_rng(seed)
    yz = rng.uniform(-0.3, 0.3, (n, 2))
    x = donders_surface(C, yz[:, 0], yz[:, 1]) + noise * rng.normal(size=n)
    return np.c_[x, yz], np.asarray(C)


def test_recovers_coefficients_and_thickness():
    r, C = synthetic(0)
    fit = fit_donders(r)
    A = donders_design(r[:, 1], r[:, 2])
    se = 0.01 * np.sqrt(np.diag(np.linalg.inv(A.T @ A)))  # standard errors of OLS
    assert np.all(np.abs(fit.coefficients - C) < 4 * se)
    assert abs(fit.thickness - 0.01) < 0.0005
    assert fit.units == "tan(theta/2)" and fit.n_samples == 2000


def test_matches_lstsq_on_design_matrix():
    r, _ = synthetic(1, n=500, noise=0.05)
    A = donders_design(r[:, 1], r[:, 2])
    coef, ssr, *_ = np.linalg.lstsq(A, r[:, 0], rcond=None)
    fit = fit_donders(r)
    np.testing.assert_allclose(fit.coefficients, coef, rtol=1e-10, atol=1e-13)
    np.testing.assert_allclose(fit.thickness, np.sqrt(ssr[0] / (500 - 6)), rtol=1e-10)
    np.testing.assert_allclose(fit.residuals(r), r[:, 0] - A @ coef, atol=1e-12)


def test_exact_on_noise_free_surface_far_from_origin():
    # Samples centred away from the origin (not centred on the primary position).
    C = np.array([0.1, -0.3, 0.2, 0.5, -0.1, 0.7])
    rng = np.random.default_rng(2)
    yz = rng.uniform(0.4, 0.9, (300, 2))
    r = np.c_[donders_surface(C, *yz.T), yz]
    fit = fit_donders(r)
    np.testing.assert_allclose(fit.coefficients, C, atol=1e-11)
    assert fit.thickness < 1e-12


def test_batch_equals_loop():
    rs = np.stack([synthetic(s, n=100)[0] for s in range(6)]).reshape(2, 3, 100, 3)
    batch = fit_donders(rs)
    assert batch.coefficients.shape == (2, 3, 6) and batch.thickness.shape == (2, 3)
    for i in range(2):
        for j in range(3):
            single = fit_donders(rs[i, j])
            np.testing.assert_allclose(batch.coefficients[i, j], single.coefficients, atol=1e-14)
            np.testing.assert_allclose(batch.thickness[i, j], single.thickness, rtol=1e-13)


def test_degree_scaled_form_of_footnote1():
    r, _ = synthetic(3)
    fit_deg = fit_donders(r, degrees=True)
    direct = fit_donders(angle_vector_from_rotvec(r, degrees=True))
    np.testing.assert_allclose(fit_deg.coefficients, direct.coefficients)
    assert fit_deg.units == "deg"
    # Near the origin theta*axis ~ 2 r, so a thickness in degrees ~ 2 * degrees(thickness).
    ratio = fit_deg.thickness / np.degrees(fit_donders(r).thickness)
    assert 1.8 < ratio < 2.2


def test_identical_orientations_are_degenerate():
    r = np.tile([0.01, 0.2, -0.1], (50, 1))
    with pytest.raises(DegenerateFitError, match="no spread"):
        fit_donders(r)


def test_collinear_samples_are_degenerate():
    t = np.linspace(-0.3, 0.3, 40)
    r = np.c_[0.1 * t, t, 2 * t]
    with pytest.raises(DegenerateFitError, match="condition"):
        fit_donders(r)


def test_fewer_samples_than_coefficients():
    r, _ = synthetic(4, n=6)
    with pytest.raises(DegenerateFitError, match="at least 7"):
        fit_donders(r[:5])
    with pytest.raises(DegenerateFitError):
        fit_donders(r)  # 6 samples: no degree of freedom left for the thickness
    fit_donders(synthetic(4, n=7)[0])


def test_nan_and_shape_errors():
    r, _ = synthetic(5, n=20)
    r[3, 1] = np.nan
    with pytest.raises(NonFiniteError):
        fit_donders(r)
    with pytest.raises(ShapeError):
        fit_donders(np.zeros((10, 2)))
    with pytest.raises(ShapeError):
        fit_donders(np.zeros(3))


def test_torsion_on_surface_puts_the_rotation_on_eq9():
    from armposture.exceptions import SingularConfigurationError
    from armposture.wrist.donders import torsion_on_surface
    from armposture.wrist.pointing import rotvec_with_torsion

    rng = np.random.default_rng(6)
    a, phi = rng.uniform(0, 0.6, 300), rng.uniform(-np.pi, np.pi, 300)
    n = np.c_[np.cos(a), np.sin(a) * np.cos(phi), np.sin(a) * np.sin(phi)]
    C = np.array([0.01, 0.05, -0.03, 0.4, -0.3, -0.2])
    r = rotvec_with_torsion(n, torsion_on_surface(C, n))
    np.testing.assert_allclose(r[:, 0], donders_surface(C, r[:, 1], r[:, 2]), atol=1e-15)
    # Listing's plane (all C = 0) has zero torsion.
    np.testing.assert_array_equal(torsion_on_surface(np.zeros(6), n), 0.0)
    # A strongly curved surface can miss the torsion family of a direction (no real root).
    up = np.array([[np.cos(0.5), 0.0, np.sin(0.5)]])
    with pytest.raises(SingularConfigurationError):
        torsion_on_surface([1.0, 0, 0, 0, 0, 5.0], up)
