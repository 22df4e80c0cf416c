import math

import numpy as np
import pytest

from armposture import elbow_position, swivel_frame
from armposture.criteria import criterion_one
from armposture.exceptions import NonFiniteError, SingularConfigurationError, UnreachableError

L1, L2 = 0.30, 0.27


def test_hand_worked_case():
    # S = 0, W = (0, 0.4, -0.1): n = (0, 4, -1)/sqrt(17), u = (0, -1, -4)/sqrt(17),
    # v = n x u = (-1, 0, 0). f = W - M = (0.23, 0.32, -0.23):
    # f.u = (-0.32 + 0.92)/sqrt(17), f.v = -0.23.
    phi = criterion_one([0, 0, 0], [0, 0.4, -0.1], [-0.23, 0.08, 0.13])
    assert float(phi) == pytest.approx(math.atan2(-0.23, 0.6 / math.sqrt(17)), abs=1e-12)
    # the elbow swings laterally (+x) for this right-arm posture: negative swivel
    assert phi < 0


def _random_case(rng, n):
    d = rng.uniform(0.1, 0.55, n)
    direction = rng.normal(size=(n, 3))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    wrist = d[:, None] * direction
    target = np.array([-0.227, 0.08, 0.13])
    return wrist, target


def test_elbow_lies_in_the_plane_through_the_target_on_the_far_side():
    rng = np.random.default_rng(1)
    wrist, target = _random_case(rng, 500)
    phi = criterion_one(np.zeros(3), wrist, target)
    elbow = elbow_position(np.zeros(3), wrist, phi, L1, L2)
    normal = np.cross(wrist, target)
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    assert np.max(np.abs(np.sum(elbow * normal, axis=1))) < 1e-12
    n = wrist / np.linalg.norm(wrist, axis=1, keepdims=True)
    centre_dir = elbow - np.sum(elbow * n, axis=1, keepdims=True) * n
    target_perp = target - np.sum(target * n, axis=1, keepdims=True) * n
    assert np.all(np.sum(centre_dir * target_perp, axis=1) < 0)
    mirror = criterion_one(np.zeros(3), wrist, target, elbow="toward_target")
    e2 = elbow_position(np.zeros(3), wrist, mirror, L1, L2)
    c2 = e2 - np.sum(e2 * n, axis=1, keepdims=True) * n
    assert np.all(np.sum(c2 * target_perp, axis=1) > 0)
    diff = np.angle(np.exp(1j * (mirror - phi)))
    assert np.allclose(np.abs(diff), math.pi, atol=1e-12)


def test_printed_eq99_is_the_mirror_about_u():
    rng = np.random.default_rng(2)
    wrist, target = _random_case(rng, 200)
    n, u, v = swivel_frame(np.zeros(3), wrist)
    f = wrist - target
    fp = f - np.sum(f * n, axis=1, keepdims=True) * n
    printed = np.arctan2(np.sum(n * np.cross(fp, u), axis=1), np.sum(fp * u, axis=1))
    ours = criterion_one(np.zeros(3), wrist, target)
    assert np.allclose(printed, -ours, atol=1e-12)


def test_max_abs_choice_is_mirror_exactly_inside_the_shoulder_mouth_sphere():
    rng = np.random.default_rng(3)
    wrist, target = _random_case(rng, 2000)
    away = criterion_one(np.zeros(3), wrist, target)
    choice = criterion_one(np.zeros(3), wrist, target, elbow="max_abs_projection")
    inside = np.linalg.norm(wrist - target / 2, axis=1) < np.linalg.norm(target) / 2
    mirrored = np.abs(np.angle(np.exp(1j * (choice - away)))) > 1.0
    assert inside.any() and (~inside).any()
    assert np.array_equal(mirrored, inside)


def test_batch_equals_loop_and_broadcasting():
    rng = np.random.default_rng(4)
    wrist, target = _random_case(rng, 50)
    shoulder = rng.normal(scale=0.01, size=(50, 3))
    batch = criterion_one(shoulder, wrist + shoulder, target)
    loop = [float(criterion_one(s, w + s, target)) for s, w in zip(shoulder, wrist, strict=True)]
    assert np.array_equal(batch, np.array(loop))
    grid = criterion_one(np.zeros(3), wrist.reshape(5, 10, 3), target)
    assert grid.shape == (5, 10)
    assert np.array_equal(grid.reshape(-1), criterion_one(np.zeros(3), wrist, target))


def test_left_arm_is_the_mirror_image():
    rng = np.random.default_rng(5)
    wrist, target = _random_case(rng, 300)
    mirror = np.array([-1.0, 1.0, 1.0])
    right = criterion_one(np.zeros(3), wrist, target)
    left = criterion_one(np.zeros(3), wrist * mirror, target * mirror)
    assert np.allclose(left, -right, atol=1e-12)


def test_bad_input():
    with pytest.raises(SingularConfigurationError, match="target is at the wrist"):
        criterion_one([0, 0, 0], [0.1, 0.3, 0.0], [0.1, 0.3, 0.0])
    with pytest.raises(SingularConfigurationError, match="line through shoulder and wrist"):
        criterion_one([0, 0, 0], [0.1, 0.3, 0.0], [0.2, 0.6, 0.0])
    with pytest.raises(NonFiniteError):
        criterion_one([0, 0, 0], [np.nan, 0.3, 0.0], [-0.2, 0.1, 0.1])
    with pytest.raises(UnreachableError, match="out of reach"):
        criterion_one([0, 0, 0], [0.0, 0.7, 0.0], [-0.2, 0.1, 0.1], upper_arm_length=L1,
                      forearm_length=L2)
    with pytest.raises(SingularConfigurationError):
        criterion_one([0, 0, 0], [0.0, 0.0, -0.4], [-0.2, 0.1, 0.1])  # n parallel to a
