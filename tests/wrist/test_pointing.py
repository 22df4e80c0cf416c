"""Pointing vector (eq 8), Listing rotations, torsion family, reset to primary."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from armposture.exceptions import SingularConfigurationError
from armposture.wrist import matrix_from_rotvec, rotvec_from_matrix
from armposture.wrist import pointing as p
from armposture.wrist.gimbals import rot_x


def directions(seed, n=200, max_angle=1.0):
    rng = np.random.default_rng(seed)
    a = rng.uniform(0, max_angle, n)
    phi = rng.uniform(-np.pi, np.pi, n)
    return np.c_[np.cos(a), np.sin(a) * np.cos(phi), np.sin(a) * np.sin(phi)]


def test_pointing_vector_is_first_column():
    R = Rotation.random(10, rng=np.random.default_rng(0)).as_matrix()
    np.testing.assert_array_equal(p.pointing_vector(R), R[:, :, 0])
    np.testing.assert_array_equal(p.cursor_from_pointing(R[:, :, 0]), R[:, 1:, 0])


def test_listing_rotation_points_along_n_with_zero_torsion():
    n = directions(1)
    r = p.listing_rotvec(n)
    assert np.all(r[:, 0] == 0)
    np.testing.assert_allclose(matrix_from_rotvec(r)[:, :, 0], n, atol=1e-14)


def test_torsion_family_is_listing_then_rx():
    n = directions(2)
    t = np.random.default_rng(3).uniform(-0.4, 0.4, len(n))
    r = p.rotvec_with_torsion(n, t)
    R_expected = matrix_from_rotvec(p.listing_rotvec(n)) @ rot_x(2 * np.arctan(t))
    np.testing.assert_allclose(matrix_from_rotvec(r), R_expected, atol=1e-14)
    np.testing.assert_allclose(p.pointing_vector(matrix_from_rotvec(r)), n, atol=1e-14)
    np.testing.assert_allclose(p.torsion_from_rotvec(r), t)


def test_reset_to_primary_gives_identity_at_primary():
    R0 = Rotation.from_euler("xyz", [0.3, -0.2, 1.0]).as_matrix()
    R = Rotation.random(5, rng=np.random.default_rng(4)).as_matrix()
    rel = p.matrix_relative_to_primary(np.concatenate([R0[None], R]), R0)
    np.testing.assert_allclose(rel[0], np.eye(3), atol=1e-15)
    np.testing.assert_allclose(R0 @ rel[1:], R, atol=1e-14)
    assert np.allclose(rotvec_from_matrix(rel[0]), 0)


def test_primary_from_samples_is_mean():
    rng = np.random.default_rng(5)
    base = Rotation.from_euler("xyz", [0.1, 0.2, -0.3])
    R = (base * Rotation.from_rotvec(rng.normal(size=(500, 3)) * 0.05)).as_matrix()
    np.testing.assert_allclose(p.primary_from_samples(R), base.as_matrix(), atol=5e-3)


def test_backwards_pointing_is_singular():
    with pytest.raises(SingularConfigurationError):
        p.listing_rotvec([-1.0, 0.0, 0.0])
