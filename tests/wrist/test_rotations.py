"""Conventions and round trips of rotation vectors, matrices and quaternions."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from armposture.exceptions import (
    ArmPostureError,
    NonFiniteError,
    RotationError,
    ShapeError,
    SingularConfigurationError,
)
from armposture.wrist import rotations as rot


def assert_quat_close(p, q, atol):
    """q and -q are the same rotation."""
    p, q = np.asarray(p), np.asarray(q)
    d = np.minimum(np.abs(p - q).max(axis=-1), np.abs(p + q).max(axis=-1))
    assert np.all(d <= atol), float(d.max())


def random_matrices(n, seed):
    return Rotation.random(n, rng=np.random.default_rng(seed)).as_matrix()


def near_pi_matrices(n, seed):
    rng = np.random.default_rng(seed)
    axis = rng.normal(size=(n, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    theta = np.pi - 10.0 ** rng.uniform(-10, -2, n)
    return Rotation.from_rotvec(axis * theta[:, None]).as_matrix(), axis, theta


def test_definition_is_tan_half_angle_not_scipy_rotvec():
    # 90 degrees about z: r = tan(45 deg) e_z = e_z; scipy's rotvec would be (pi/2) e_z.
    R = Rotation.from_euler("z", 90, degrees=True).as_matrix()
    np.testing.assert_allclose(rot.rotvec_from_matrix(R), [0, 0, 1], atol=1e-15)
    np.testing.assert_allclose(Rotation.from_matrix(R).as_rotvec(), [0, 0, np.pi / 2])
    v = Rotation.random(50, rng=np.random.default_rng(1)).as_rotvec()
    np.testing.assert_allclose(
        rot.rotvec_from_scipy_rotvec(v),
        np.tan(np.linalg.norm(v, axis=1) / 2)[:, None] * v / np.linalg.norm(v, axis=1)[:, None],
        rtol=1e-13,
    )
    np.testing.assert_allclose(rot.scipy_rotvec_from_rotvec(rot.rotvec_from_scipy_rotvec(v)), v,
                               atol=1e-14)


def test_quaternion_is_scalar_first_and_matches_scipy():
    R = random_matrices(500, 2)
    q = rot.quat_wxyz_from_matrix(R)
    assert np.all(q[:, 0] >= 0)
    assert_quat_close(q, Rotation.from_matrix(R).as_quat(scalar_first=True), 1e-14)
    # Active rotation: R about z by +90 deg maps e_x to e_y.
    Rz = rot.matrix_from_quat_wxyz([np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)])
    np.testing.assert_allclose(Rz @ [1, 0, 0], [0, 1, 0], atol=1e-15)


def test_eq1_equals_robust_form_away_from_pi():
    R = random_matrices(1000, 3)
    theta = Rotation.from_matrix(R).magnitude()
    R = R[theta < 3.0]
    np.testing.assert_allclose(rot.rotvec_from_matrix_eq1(R), rot.rotvec_from_matrix(R),
                               rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("maker", ["random", "near_pi"])
def test_round_trip_matrix_rotvec_quaternion(maker):
    R = random_matrices(2000, 4) if maker == "random" else near_pi_matrices(2000, 5)[0]
    r = rot.rotvec_from_matrix(R)
    q = rot.quat_wxyz_from_rotvec(r)
    assert_quat_close(q, rot.quat_wxyz_from_matrix(R), 1e-12)
    np.testing.assert_allclose(rot.matrix_from_quat_wxyz(q), R, atol=1e-12)
    np.testing.assert_allclose(rot.matrix_from_rotvec(r), R, atol=1e-12)
    np.testing.assert_allclose(rot.rotvec_from_quat_wxyz(q), r, rtol=1e-12)
    # rotvec -> matrix -> rotvec is exact too (well conditioned in this direction).
    r2 = rot.rotvec_from_matrix(rot.matrix_from_rotvec(r))
    np.testing.assert_allclose(r2 / np.linalg.norm(r, axis=1, keepdims=True),
                               r / np.linalg.norm(r, axis=1, keepdims=True), atol=1e-8)


def test_near_pi_norm_and_axis():
    # Build the quaternion exactly (no matrix round-off): r = tan(theta/2) axis exactly.
    _, axis, theta = near_pi_matrices(300, 6)
    q = np.concatenate([np.cos(theta / 2)[:, None], np.sin(theta / 2)[:, None] * axis], 1)
    r = rot.rotvec_from_quat_wxyz(q)
    np.testing.assert_allclose(np.linalg.norm(r, axis=1), np.tan(theta / 2), rtol=1e-12)
    np.testing.assert_allclose(r / np.linalg.norm(r, axis=1, keepdims=True), axis, atol=1e-12)
    ang, ax = rot.angle_axis_from_rotvec(r)
    np.testing.assert_allclose(ang, theta, rtol=1e-14)


def test_exactly_pi_raises_not_inf():
    R = np.diag([1.0, -1.0, -1.0])  # 180 degrees about x
    with pytest.raises(SingularConfigurationError):
        rot.rotvec_from_matrix(R)
    with pytest.raises(SingularConfigurationError):
        rot.rotvec_from_quat_wxyz([0.0, 0.0, 1.0, 0.0])
    with pytest.raises(SingularConfigurationError):
        rot.rotvec_from_angle_axis(np.pi, [0, 0, 1])


def test_sign_of_quaternion_does_not_matter():
    q = rot.quat_wxyz_from_matrix(random_matrices(100, 7))
    np.testing.assert_allclose(rot.rotvec_from_quat_wxyz(-q), rot.rotvec_from_quat_wxyz(q))


def test_batch_equals_loop():
    R = random_matrices(20, 8).reshape(4, 5, 3, 3)
    batch = rot.rotvec_from_matrix(R)
    assert batch.shape == (4, 5, 3)
    loop = np.array([[rot.rotvec_from_matrix(R[i, j]) for j in range(5)] for i in range(4)])
    np.testing.assert_array_equal(batch, loop)


def test_composition_matches_matrix_product():
    rng = np.random.default_rng(9)
    a, b = rng.normal(size=(2, 100, 3)) * 0.5
    c = rot.compose_rotvec(a, b)
    np.testing.assert_allclose(
        rot.matrix_from_rotvec(c), rot.matrix_from_rotvec(a) @ rot.matrix_from_rotvec(b),
        atol=1e-13,
    )
    # Rodrigues' composition formula.
    formula = (a + b + np.cross(a, b)) / (1 - np.sum(a * b, axis=1))[:, None]
    np.testing.assert_allclose(c, formula, rtol=1e-10)


def test_mean_quaternion_sign_invariant():
    rng = np.random.default_rng(10)
    base = Rotation.from_euler("xyz", [0.2, -0.3, 0.4])
    noise = Rotation.from_rotvec(rng.normal(size=(400, 3)) * 0.02)
    q = (base * noise).as_quat(scalar_first=True)
    q[::2] *= -1
    m = rot.mean_quat_wxyz(q)
    assert_quat_close(m, base.as_quat(scalar_first=True), 5e-3)


def test_bad_inputs_raise_specific_errors():
    R = np.eye(3)
    R[0, 1] = 0.01
    with pytest.raises(RotationError, match="not orthonormal"):
        rot.rotvec_from_matrix(R)
    with pytest.raises(RotationError, match="reflection"):
        rot.rotvec_from_matrix(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(RotationError, match="norm"):
        rot.rotvec_from_quat_wxyz([1.0, 0.1, 0.0, 0.0])
    with pytest.raises(ShapeError):
        rot.rotvec_from_matrix(np.eye(4))
    with pytest.raises(ShapeError):
        rot.rotvec_from_quat_wxyz([1.0, 0.0, 0.0])
    with pytest.raises(NonFiniteError):
        rot.rotvec_from_quat_wxyz([np.nan, 0.0, 0.0, 0.0])
    # All are ArmPostureError and ValueError (input errors).
    assert issubclass(RotationError, ArmPostureError) and issubclass(RotationError, ValueError)
