"""Fick, Helmholtz and wrist-robot gimbals: eq 7 and the C5 = -1/2, +1/2 of eq 9."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from armposture.exceptions import SingularConfigurationError
from armposture.wrist import fit_donders, rotvec_from_matrix
from armposture.wrist import gimbals as g


def angles(seed, n=400, lim=0.8):
    rng = np.random.default_rng(seed)
    return rng.uniform(-lim, lim, (2, n))


def test_elementary_rotations_match_scipy_active_convention():
    for axis, f in zip("xyz", (g.rot_x, g.rot_y, g.rot_z), strict=True):
        np.testing.assert_allclose(f(0.3), Rotation.from_euler(axis, 0.3).as_matrix(), atol=1e-15)
    # Right-hand rule: +90 deg about z takes x to y; about y takes z to x; about x takes y to z.
    np.testing.assert_allclose(g.rot_z(np.pi / 2) @ [1, 0, 0], [0, 1, 0], atol=1e-15)
    np.testing.assert_allclose(g.rot_y(np.pi / 2) @ [0, 0, 1], [1, 0, 0], atol=1e-15)
    np.testing.assert_allclose(g.rot_x(np.pi / 2) @ [0, 1, 0], [0, 0, 1], atol=1e-15)


def test_gimbal_orders_are_eq5_and_eq6():
    v, h = angles(1, 5)
    np.testing.assert_allclose(g.fick_matrix(v, h), g.rot_z(v) @ g.rot_y(h))
    np.testing.assert_allclose(g.helmholtz_matrix(v, h), g.rot_y(h) @ g.rot_z(v))
    # Fick: outer axis vertical; intrinsic z then y (scipy "ZY", uppercase = intrinsic).
    np.testing.assert_allclose(
        g.fick_matrix(v, h), Rotation.from_euler("ZY", np.c_[v, h]).as_matrix(), atol=1e-15
    )


@pytest.mark.parametrize("kind,sign", [("fick", -1.0), ("helmholtz", +1.0)])
def test_eq7_identity_and_closed_form(kind, sign):
    v, h = angles(2)
    M = g.fick_matrix if kind == "fick" else g.helmholtz_matrix
    closed = g.fick_rotvec if kind == "fick" else g.helmholtz_rotvec
    r = rotvec_from_matrix(M(v, h))
    np.testing.assert_allclose(r, closed(v, h), atol=1e-15)
    np.testing.assert_allclose(r[:, 0], sign * r[:, 1] * r[:, 2], atol=1e-15)


@pytest.mark.parametrize("kind,c5", [("fick", -0.5), ("helmholtz", +0.5)])
def test_donders_fit_of_gimbals_gives_c5_half_and_zero_thickness(kind, c5):
    v, h = angles(3, 1000, 0.6)
    M = g.fick_matrix if kind == "fick" else g.helmholtz_matrix
    fit = fit_donders(rotvec_from_matrix(M(v, h)))
    np.testing.assert_allclose(fit.coefficients, [0, 0, 0, 0, c5, 0], atol=1e-9)
    assert fit.thickness < 1e-9


def test_robot_mechanism_eq10_and_helmholtz_when_ps_blocked():
    rng = np.random.default_rng(4)
    q = rng.uniform(-0.7, 0.7, (3, 200))
    R = g.robot_matrix(*q)
    np.testing.assert_allclose(R, g.rot_x(q[0]) @ g.rot_y(q[1]) @ g.rot_z(q[2]))
    back = g.robot_angles_from_matrix(R)
    np.testing.assert_allclose(np.array(back), q, atol=1e-13)
    # PS blocked: Ry(AA) Rz(FE) is the Helmholtz gimbal with theta_h = AA, theta_v = FE.
    np.testing.assert_allclose(g.robot_matrix(0.0, q[1], q[2]), g.helmholtz_matrix(q[2], q[1]))
    with pytest.raises(SingularConfigurationError):
        g.robot_angles_from_matrix(g.robot_matrix(0.2, np.pi / 2, 0.1))


def test_gimbal_angle_extraction_round_trip():
    v, h = angles(5, 100)
    t = np.random.default_rng(6).uniform(-0.5, 0.5, 100)
    R = g.fick_matrix(v, h) @ g.rot_x(t)
    np.testing.assert_allclose(np.array(g.fick_angles_from_matrix(R)), [v, h, t], atol=1e-13)
    R = g.helmholtz_matrix(v, h) @ g.rot_x(t)
    np.testing.assert_allclose(np.array(g.helmholtz_angles_from_matrix(R)), [v, h, t], atol=1e-13)
