"""Kinematics of paper 004 (Tables 1-2, eqs 2-4, 13, 23-24) against armposture.model.dh."""

from __future__ import annotations

import math

import numpy as np
import pytest

from armposture.exceptions import InputError
from armposture.model import dh

from . import _helpers as h

L1, L2 = 0.30, 0.26
SIDES = ("right", "left")

# Eqs 3 and 4 as printed (4 decimals).
EQ3_LEFT = np.array(
    [[0.0000, -0.7071, 0.7071], [-0.6756, -0.5213, -0.5213], [0.7373, -0.4777, -0.4777]]
)
EQ4_RIGHT = np.array(
    [[0.0000, -0.7071, -0.7071], [-0.6756, 0.5213, -0.5213], [0.7373, 0.4777, -0.4777]]
)


def full_angles(side: str, q) -> np.ndarray:
    return np.asarray(q) + np.asarray(h.OFFSET[side])


def random_q(rng, n: int) -> np.ndarray:
    return rng.uniform(-math.pi, math.pi, size=(n, 7))


@pytest.mark.parametrize(("side", "printed"), [("left", EQ3_LEFT), ("right", EQ4_RIGHT)])
def test_base_rotation_reproduces_eqs_3_and_4(side, printed):
    rot = dh.base_rotation(side)
    # Printed to 4 decimals: agreement to half a unit of the last digit.
    np.testing.assert_allclose(rot, printed, atol=0.5e-4 + 1e-12)
    np.testing.assert_allclose(dh.base_transform(side)[:3, 3], 0.0)
    np.testing.assert_allclose(rot, h.t_base(side)[:3, :3], atol=1e-15)


@pytest.mark.parametrize(("side", "printed"), [("left", EQ3_LEFT), ("right", EQ4_RIGHT)])
def test_printed_eq_2_rotx_rotz_rotz_does_not_give_eqs_3_and_4(side, printed):
    """Departure from the paper: eq 2 reads Rotx Rotz Rotz; that product is not eq 3/4."""
    ax, ay, az = (v * h.DEG for v in h.BASE_DEG[side])
    as_printed = (h.rx(ax) @ h.rz(ay) @ h.rz(az))[:3, :3]
    assert np.abs(as_printed - printed).max() > 0.1


def test_printed_eq_2_stray_ones_would_translate_the_base():
    """Eq 2's factors carry 1s in the translation column; the printed result (eqs 3-4) has none."""
    ax, ay, az = (v * h.DEG for v in h.BASE_DEG["left"])
    fx, fy, fz = h.rx(ax), h.ry(ay), h.rz(az)
    fx[1:3, 3] = 1.0
    fy[[0, 2], 3] = 1.0
    fz[0:2, 3] = 1.0
    assert np.linalg.norm((fx @ fy @ fz)[:3, 3]) > 1.0
    assert np.all(dh.base_transform("left")[:3, 3] == 0.0)


@pytest.mark.parametrize("side", SIDES)
def test_dh_frames_equal_independent_product(side):
    rng = np.random.default_rng(11)
    params = dh.dh_parameters(side, L1, L2)
    for q in random_q(rng, 50):
        mine = dh.dh_frames(params, q, dh.base_transform(side))
        ref = h.frames(side, q, L1, L2)
        np.testing.assert_allclose(mine, np.array(ref), atol=1e-14)


@pytest.mark.parametrize("side", SIDES)
def test_elbow_in_frame_0_is_eq_13(side):
    rng = np.random.default_rng(13)
    for q in random_q(rng, 200):
        f = h.frames(side, q, L1, L2, base=False)
        th = full_angles(side, q)
        c1, s1, c2, s2 = math.cos(th[0]), math.sin(th[0]), math.cos(th[1]), math.sin(th[1])
        np.testing.assert_allclose(f[3][:3, 3], [L1 * c1 * s2, L1 * c2, L1 * s1 * s2], atol=1e-14)


@pytest.mark.parametrize("side", SIDES)
def test_elbow_does_not_move_with_q3_and_wrist_not_with_q5(side):
    rng = np.random.default_rng(17)
    for q in random_q(rng, 100):
        base = h.frames(side, q, L1, L2)
        moved = q.copy()
        moved[2] += rng.uniform(-3, 3)
        np.testing.assert_allclose(
            h.frames(side, moved, L1, L2)[3][:3, 3], base[3][:3, 3], atol=1e-14
        )
        moved = q.copy()
        moved[4] += rng.uniform(-3, 3)
        np.testing.assert_allclose(
            h.frames(side, moved, L1, L2)[5][:3, 3], base[5][:3, 3], atol=1e-14
        )


@pytest.mark.parametrize("side", SIDES)
def test_wrist_in_frame_2_is_eq_23_left_and_eq_24_right(side):
    rng = np.random.default_rng(19)
    for q in random_q(rng, 200):
        f = h.frames(side, q, L1, L2, base=False)
        wrist_in_2 = (np.linalg.inv(f[2]) @ f[5][:, 3])[:3]
        th = full_angles(side, q)
        c3, s3, c4, s4 = math.cos(th[2]), math.sin(th[2]), math.cos(th[3]), math.sin(th[3])
        z = -L2 * s3 * s4 if side == "left" else L2 * s3 * s4
        np.testing.assert_allclose(wrist_in_2, [-L2 * c3 * s4, -L1 - L2 * c4, z], atol=1e-14)


@pytest.mark.parametrize("side", SIDES)
def test_printed_table_violates_eqs_13_23_24(side):
    """Departure from the paper: Table 2's d4 = L1, d6 = L2 (as printed) break eqs 13 and 23-24."""
    rng = np.random.default_rng(23)
    q = random_q(rng, 1)[0]
    f = h.frames(side, q, L1, L2, printed=True, base=False)
    th = full_angles(side, q)
    c1, s1, c2, s2 = math.cos(th[0]), math.sin(th[0]), math.cos(th[1]), math.sin(th[1])
    eq13 = np.array([L1 * c1 * s2, L1 * c2, L1 * s1 * s2])
    # The printed table: frame 3's origin stays at the shoulder; frame 4's origin
    # (where L1 lands) moves with theta_3, and is not eq 13.
    assert np.linalg.norm(f[3][:3, 3]) < 1e-12
    assert np.linalg.norm(f[4][:3, 3] - eq13) > 1e-3
    moved = q.copy()
    moved[2] += 0.7
    f_moved = h.frames(side, moved, L1, L2, printed=True, base=False)
    assert np.linalg.norm(f_moved[4][:3, 3] - f[4][:3, 3]) > 1e-3
    # ... and the wrist of the printed table (origin of frame 6) is not eq 23/24.
    wrist_in_2 = (np.linalg.inv(f[2]) @ f[6][:, 3])[:3]
    c3, s3, c4, s4 = math.cos(th[2]), math.sin(th[2]), math.cos(th[3]), math.sin(th[3])
    z = -L2 * s3 * s4 if side == "left" else L2 * s3 * s4
    assert np.linalg.norm(wrist_in_2 - np.array([-L2 * c3 * s4, -L1 - L2 * c4, z])) > 1e-3
    # The module gives the printed column only on request.
    printed = dh.dh_parameters(side, L1, L2, as_printed=True)
    np.testing.assert_allclose(printed.d, h.d_column(side, L1, L2, printed=True))
    np.testing.assert_allclose(dh.dh_parameters(side, L1, L2).d, h.d_column(side, L1, L2))


@pytest.mark.parametrize("side", SIDES)
def test_zero_posture_hangs_straight_down(side):
    f = h.frames(side, np.zeros(7), L1, L2)
    # The printed offsets are rounded (0.01 deg and 0.1 deg), so "straight down"
    # holds to ~1e-4 rad: tolerance 2e-4 rad of direction error.
    tol = 2e-4
    np.testing.assert_allclose(f[3][:3, 3] / L1, [0, 0, -1], atol=tol)
    np.testing.assert_allclose(f[5][:3, 3] / (L1 + L2), [0, 0, -1], atol=tol)
    np.testing.assert_allclose(f[4][:3, 2], [1, 0, 0], atol=tol)  # elbow axis +x
    # q4 > 0 moves the hand forward (+y) and up.
    q = np.zeros(7)
    q[3] = 0.5
    wrist = h.frames(side, q, L1, L2)[5][:3, 3]
    assert wrist[1] > 0.4 * L2 and wrist[2] > -L1 - L2


@pytest.mark.parametrize("side", SIDES)
def test_offsets_are_the_rounded_exact_zero_posture_offsets(side):
    """The printed offsets are the exact hanging-arm angles, rounded as printed.

    theta1, theta2 put the elbow straight below the shoulder (eq 13 solved for the
    direction (0, 0, -1)); theta3 then puts the elbow axis along +x.
    """
    from scipy.optimize import brentq

    r = h.t_base(side)[:3, :3]
    down_in_0 = r.T @ np.array([0.0, 0.0, -1.0])  # eq 13: (c1 s2, c2, s1 s2)
    s2_sign = 1.0 if side == "left" else -1.0  # eqs 15-16
    th2 = s2_sign * math.acos(down_in_0[1])
    th1 = math.atan2(down_in_0[2] / math.sin(th2), down_in_0[0] / math.sin(th2))

    def elbow_axis_y(th3: float) -> float:
        q = np.zeros(7)
        q[:3] = np.array([th1, th2, th3]) - np.array(h.OFFSET[side][:3])
        return h.frames(side, q, L1, L2)[4][1, 2]

    off3 = h.OFFSET[side][2]
    th3 = brentq(elbow_axis_y, off3 - 2 * h.DEG, off3 + 2 * h.DEG, xtol=1e-14)

    def wrapped_deg(a: float) -> float:
        return (math.degrees(a) + 180.0) % 360.0 - 180.0

    # 32.94 and 28.54 are printed to 0.01 deg, 53.6 to 0.1 deg.
    assert abs(wrapped_deg(th1 - h.OFFSET[side][0])) <= 0.005
    assert abs(wrapped_deg(th2 - h.OFFSET[side][1])) <= 0.005
    assert abs(wrapped_deg(th3 - off3)) <= 0.05


def test_left_arm_is_mirror_image_of_right():
    rng = np.random.default_rng(29)
    mirror = np.diag([-1.0, 1.0, 1.0])
    for q in random_q(rng, 200):
        right = h.frames("right", q, L1, L2)
        left = h.frames("left", q, L1, L2)
        for i in range(8):
            np.testing.assert_allclose(left[i][:3, 3], mirror @ right[i][:3, 3], atol=1e-14)
        for i in range(1, 8):  # joint axes: omega_left = -M omega_right
            np.testing.assert_allclose(left[i][:3, 2], -mirror @ right[i][:3, 2], atol=1e-14)


@pytest.mark.parametrize("bad", ["Right", "both", None, 1])
def test_bad_side_raises_input_error(bad):
    with pytest.raises(InputError, match="side"):
        dh.dh_parameters(bad, L1, L2)
    with pytest.raises(InputError, match="side"):
        dh.base_rotation(bad)
