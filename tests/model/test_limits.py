"""Joint limits: ranges, conventions (signs of q4..q7) and coverage of the AAOS shoulder range."""

from __future__ import annotations

import math

import numpy as np
import pytest

from armposture.exceptions import InputError
from armposture.model import hand_distal_axis, hand_palmar_axis, humerus_rotation, joint_limits

from . import _helpers as h

SIDES = ("right", "left")
L1, L2 = 0.3, 0.26


def test_limits_are_the_same_for_both_arms_and_ordered():
    lo_r, hi_r = joint_limits("right")
    lo_l, hi_l = joint_limits("left")
    np.testing.assert_array_equal(lo_r, lo_l)
    np.testing.assert_array_equal(hi_r, hi_l)
    assert lo_r.shape == hi_r.shape == (7,)
    assert np.all(hi_r - lo_r > math.radians(45))  # not tiny: random sampling needs room


def test_elbow_from_stretched_to_145_degrees():
    lo, hi = joint_limits("right")
    assert lo[3] == 0.0
    assert math.degrees(hi[3]) == pytest.approx(145.0)


@pytest.mark.parametrize("side", SIDES)
def test_q2_limits_stay_inside_the_s2_branch_of_eqs_15_16(side):
    """theta2 = q2 + offset2 keeps the sign of s2 that eqs 15-16 choose, away from s2 = 0."""
    lo, hi = joint_limits(side)
    theta2 = np.linspace(lo[1], hi[1], 1001) + h.OFFSET[side][1]
    s2 = np.sin(theta2)
    if side == "left":
        assert s2.min() > math.sin(math.radians(1.0))
    else:
        assert s2.max() < -math.sin(math.radians(1.0))


def _shoulder_q(side: str, rot_humerus: np.ndarray) -> np.ndarray:
    """Exact (q1, q2, q3) that rotate the hanging humerus frame by ``rot_humerus``."""
    zero = h.frames(side, np.zeros(7), L1, L2)
    target = h.t_base(side)[:3, :3].T @ rot_humerus @ zero[3][:3, :3]  # frame 3 in frame 0
    sign_d3 = 1.0 if side == "left" else -1.0
    e = sign_d3 * target[:, 2]  # eq 13: (c1 s2, c2, s1 s2)
    th2 = (1.0 if side == "left" else -1.0) * math.atan2(math.hypot(e[0], e[2]), e[1])
    th1 = math.atan2(e[2] / math.sin(th2), e[0] / math.sin(th2))
    r02 = (h.rx(h.ALPHA[side][0]) @ h.rz(th1) @ h.rx(h.ALPHA[side][1]) @ h.rz(th2))[:3, :3]
    m = h.rx(h.ALPHA[side][2])[:3, :3].T @ r02.T @ target
    th3 = math.atan2(m[1, 0], m[0, 0])
    q = np.array([th1, th2, th3]) - np.array(h.OFFSET[side][:3])
    q = (q + math.pi) % (2 * math.pi) - math.pi
    check = np.zeros(7)
    check[:3] = q
    np.testing.assert_allclose(
        h.frames(side, check, L1, L2)[3][:3, :3], rot_humerus @ zero[3][:3, :3], atol=1e-9
    )
    return q


def _aaos_samples(step_deg: float = 10.0):
    """AAOS shoulder range: plane of elevation -90..135 deg, elevation 0..180 (<= 60 behind
    the frontal plane), axial rotation -90 (lateral) .. 70 (medial)."""
    for p in np.arange(-90.0, 135.0 + 1e-9, step_deg):
        for e in np.arange(0.0, 180.0 + 1e-9, step_deg):
            if p < 0 and e > 60:
                continue
            for r in np.arange(-90.0, 70.0 + 1e-9, step_deg):
                yield p, e, r


@pytest.mark.parametrize("side", SIDES)
def test_box_covers_most_of_the_aaos_shoulder_range(side):
    lo, hi = joint_limits(side)
    inside = []
    reach_inside = []
    for p, e, r in _aaos_samples():
        rot = humerus_rotation(math.radians(p), math.radians(e), math.radians(r), side)
        q = _shoulder_q(side, rot)
        ok = bool(np.all(q >= lo[:3] - 1e-12) and np.all(q <= hi[:3] + 1e-12))
        inside.append(ok)
        # Reaching in front (the paper's workspace): plane 0..90 deg, elevation <= 120,
        # axial rotation within +-60 deg.
        if 0 <= p <= 90 and e <= 120 and abs(r) <= 60:
            reach_inside.append(ok)
    fraction = np.mean(inside)
    assert fraction >= 0.90, fraction  # measured 0.935 (10 deg grid)
    assert np.mean(reach_inside) >= 0.97, np.mean(reach_inside)  # measured 0.985


def test_humerus_rotation_is_a_rotation_and_mirrors():
    mirror = np.diag([-1.0, 1.0, 1.0])
    rot_r = humerus_rotation(0.4, 1.1, -0.3, "right")
    np.testing.assert_allclose(rot_r @ rot_r.T, np.eye(3), atol=1e-15)
    np.testing.assert_allclose(humerus_rotation(0.4, 1.1, -0.3, "left"), mirror @ rot_r @ mirror)
    # Abduction (plane 0) raises the right humerus laterally (+x), flexion (plane 90) forward.
    down = np.array([0.0, 0.0, -1.0])
    np.testing.assert_allclose(
        humerus_rotation(0.0, math.pi / 2, 0.0) @ down, [1, 0, 0], atol=1e-15
    )
    np.testing.assert_allclose(
        humerus_rotation(math.pi / 2, math.pi / 2, 0.0) @ down, [0, 1, 0], atol=1e-15
    )


def _hand_axes(side: str, q):
    """Distal and palmar unit vectors of the hand in the base frame."""
    f7 = h.frames(side, q, L1, L2)[7][:3, :3]
    distal = f7 @ hand_distal_axis(side)
    return distal, f7


@pytest.mark.parametrize("side", SIDES)
def test_wrist_sign_conventions(side):
    """q5 > 0 pronates, q6 > 0 flexes, q7 > 0 deviates radially (neutral forearm at q5 = 0)."""
    medial = np.array([-1.0, 0.0, 0.0]) if side == "right" else np.array([1.0, 0.0, 0.0])
    forward = np.array([0.0, 1.0, 0.0])
    # Palm normal (a fixed axis of frame 7) faces medially at q = 0 (neutral forearm).
    palm_in_7 = hand_palmar_axis(side)
    palm_zero = h.frames(side, np.zeros(7), L1, L2)[7][:3, :3] @ palm_in_7
    np.testing.assert_allclose(palm_zero, medial, atol=2e-4)
    np.testing.assert_allclose(np.cross(hand_distal_axis(side), palm_in_7) @ palm_in_7, 0.0)
    # Pronation from neutral turns the palm backward.
    q = np.zeros(7)
    q[4] = math.radians(30)
    palm = h.frames(side, q, L1, L2)[7][:3, :3] @ palm_in_7
    assert palm @ forward < -0.4
    # Flexion moves the fingers toward the palm side (medially here).
    q = np.zeros(7)
    q[5] = math.radians(30)
    distal, _ = _hand_axes(side, q)
    assert distal @ medial > 0.4
    # Radial deviation moves the fingers toward the thumb (forward in neutral).
    q = np.zeros(7)
    q[6] = math.radians(20)
    distal, _ = _hand_axes(side, q)
    assert distal @ forward > 0.3


def test_bad_side():
    with pytest.raises(InputError, match="side"):
        joint_limits("up")
