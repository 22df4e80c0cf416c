"""The swivel-angle definition (paper 004 section 2.3) and its inverse."""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers import angle_diff

import armposture
from armposture import (
    NonFiniteError,
    ShapeError,
    SingularConfigurationError,
    UnreachableError,
    elbow_position,
    swivel_angle,
)

L1, L2 = 0.30, 0.25


def test_zero_is_the_lowest_elbow_and_sign_follows_right_hand_rule():
    # wrist straight ahead (+y) of the shoulder; reference a = (0, 0, -1)
    s = np.zeros(3)
    w = np.array([0.0, 0.45, 0.0])
    below = np.array([0.0, 0.2, -0.1])
    right = np.array([0.1, 0.2, 0.0])  # towards +x, the subject's right
    left = np.array([-0.1, 0.2, 0.0])
    assert float(swivel_angle(s, below, w)) == pytest.approx(0.0, abs=1e-15)
    # v = n x u = y x (-z) = -x: an elbow to the subject's left is +pi/2
    assert float(swivel_angle(s, left, w)) == pytest.approx(math.pi / 2, abs=1e-15)
    assert float(swivel_angle(s, right, w)) == pytest.approx(-math.pi / 2, abs=1e-15)
    above = np.array([0.0, 0.2, 0.1])
    assert abs(float(swivel_angle(s, above, w))) == pytest.approx(math.pi, abs=1e-15)


def test_elbow_position_is_on_the_triangle_with_the_law_of_cosines():
    rng = np.random.default_rng(1)
    s = rng.normal(size=(500, 3)) * 0.1
    direction = rng.normal(size=(500, 3))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    d = rng.uniform(abs(L1 - L2) + 1e-3, L1 + L2 - 1e-3, size=500)
    w = s + direction * d[:, None]
    phi = rng.uniform(-math.pi, math.pi, 500)
    e = elbow_position(s, w, phi, L1, L2)
    np.testing.assert_allclose(np.linalg.norm(e - s, axis=1), L1, atol=1e-14)
    np.testing.assert_allclose(np.linalg.norm(w - e, axis=1), L2, atol=1e-14)
    np.testing.assert_allclose(angle_diff(swivel_angle(s, e, w), phi), 0.0, atol=1e-12)


def test_printed_eq_69_is_not_the_law_of_cosines():
    # eq 69 as printed: cos(alpha) = (L1^2 - L2^2 - W^2) / (-2 L2^2 W)
    d = 0.4
    printed = (L1**2 - L2**2 - d**2) / (-2 * L2**2 * d)
    geometric = (L1**2 + d**2 - L2**2) / (2 * L1 * d)
    # the geometric form puts the elbow at L1 from the shoulder and L2 from the wrist
    e = np.array([L1 * geometric, L1 * math.sqrt(1 - geometric**2), 0.0])
    assert np.linalg.norm(e - [d, 0, 0]) == pytest.approx(L2, abs=1e-15)
    assert abs(printed) > 1.0  # the printed form is not even a cosine here


def test_batch_equals_loop_exactly():
    rng = np.random.default_rng(2)
    s = np.zeros(3)
    w = rng.normal(size=(64, 3))
    w *= 0.4 / np.linalg.norm(w, axis=1, keepdims=True)
    phi = rng.uniform(-3, 3, 64)
    batch_e = elbow_position(s, w, phi, L1, L2)
    batch_phi = swivel_angle(s, batch_e, w)
    for i in range(64):
        assert np.array_equal(elbow_position(s, w[i], phi[i], L1, L2), batch_e[i])
        assert swivel_angle(s, batch_e[i], w[i]) == batch_phi[i]


def test_mirror_image_flips_the_sign():
    rng = np.random.default_rng(3)
    w = np.array([0.2, 0.3, -0.1])
    e = elbow_position(np.zeros(3), w, 0.7, L1, L2)
    m = np.array([-1.0, 1.0, 1.0])
    assert float(swivel_angle(np.zeros(3), e * m, w * m)) == pytest.approx(-0.7, abs=1e-14)
    del rng


def test_reference_vector_is_a_parameter():
    w = np.array([0.0, 0.0, -0.45])  # straight down: parallel to the default reference
    e = np.array([0.0, 0.1, -0.2])
    with pytest.raises(SingularConfigurationError, match="parallel to the swivel reference"):
        swivel_angle(np.zeros(3), e, w)
    phi = swivel_angle(np.zeros(3), e, w, reference=(0.0, 1.0, 0.0))
    assert float(phi) == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize("distance", [L1 + L2 + 1e-6, abs(L1 - L2) - 1e-6, 2.0])
def test_out_of_reach_names_the_distance(distance):
    with pytest.raises(UnreachableError, match=f"{distance:.6g}"):
        elbow_position(np.zeros(3), [distance, 0, 0], 0.0, L1, L2)


def test_stretched_arm_is_defined_and_flagged():
    w = np.array([L1 + L2, 0.0, 0.0])
    e = elbow_position(np.zeros(3), w, 1.0, L1, L2)
    np.testing.assert_allclose(e, [L1, 0, 0], atol=1e-7)
    with pytest.raises(SingularConfigurationError, match="stretched"):
        swivel_angle(np.zeros(3), [L1, 0, 0], w)
    phi, flag = swivel_angle(np.zeros((2, 3)), [[L1, 0, 0], [0.1, 0.1, -0.1]],
                             [w, [0.3, 0.0, 0.0]], return_degenerate=True)
    assert flag.tolist() == [True, False]
    assert phi[0] == 0.0 and np.isfinite(phi).all()


def test_wrist_at_shoulder_and_bad_arrays():
    with pytest.raises(SingularConfigurationError, match="wrist is at the shoulder"):
        swivel_angle(np.zeros(3), [0.1, 0, 0], np.zeros(3))
    with pytest.raises(NonFiniteError, match="wrist"):
        swivel_angle(np.zeros(3), [0.1, 0, 0], [np.nan, 0.2, 0])
    with pytest.raises(ShapeError, match=r"\(\.\.\., 3\)"):
        swivel_angle(np.zeros(3), [0.1, 0], [0.2, 0.2, 0.0])
    with pytest.raises(armposture.InputError, match="positive"):
        elbow_position(np.zeros(3), [0.3, 0, 0], 0.0, -0.3, 0.25)


def test_shapes_that_do_not_broadcast_are_named():
    with pytest.raises(armposture.InputError, match=r"shoulder \(2, 3\), elbow \(3, 3\)"):
        swivel_angle(np.zeros((2, 3)), np.ones((3, 3)), [0.0, 1.0, 0.0])
