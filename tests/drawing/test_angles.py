import numpy as np
import pytest

from armposture.drawing import (
    angles_from_positions,
    base_from_st,
    elbow_from_angles,
    st_from_base,
    wrist_from_angles,
)
from armposture.exceptions import InputError, NonFiniteError, ShapeError


def test_frames_round_trip_and_axes():
    rng = np.random.default_rng(1)
    p = rng.normal(size=(5, 4, 3))
    for side in ("right", "left"):
        assert np.allclose(base_from_st(st_from_base(p, side), side), p)
    # anterior is y, down is -z, lateral is +x for the right arm and -x for the left
    assert np.allclose(st_from_base([0, 1, 0]), [1, 0, 0])
    assert np.allclose(st_from_base([0, 0, -1]), [0, 0, 1])
    assert np.allclose(st_from_base([1, 0, 0], "right"), [0, 1, 0])
    assert np.allclose(st_from_base([-1, 0, 0], "left"), [0, 1, 0])


def test_st_frame_is_right_handed_for_the_right_arm():
    ex, ey, ez = (base_from_st(v, "right") for v in np.eye(3))
    assert np.allclose(np.cross(ex, ey), ez)


def test_eq14_is_the_geometry_of_two_segments():
    rng = np.random.default_rng(2)
    th, et, be, al = rng.uniform(-3, 3, size=(4, 100))
    th, be = np.abs(th), np.abs(be)
    l1, l2 = 0.3, 0.25
    e = elbow_from_angles(th, et, l1)
    w = wrist_from_angles(th, et, be, al, l1, l2)
    assert np.allclose(np.linalg.norm(e, axis=-1), l1)
    assert np.allclose(np.linalg.norm(w - e, axis=-1), l2)
    # theta from the downward vertical (Z down), beta from the upward vertical
    assert np.allclose(e[:, 2] / l1, np.cos(th))
    assert np.allclose(-(w - e)[:, 2] / l2, np.cos(be))
    back = angles_from_positions(e, w)
    assert np.allclose(back[0], th)
    assert np.allclose(back[2], be)
    assert np.allclose(np.cos(back[1] - et), 1.0)
    assert np.allclose(np.cos(back[3] - al), 1.0)


def test_hanging_arm_forearm_forward_in_base_frame():
    w_st = wrist_from_angles(0.0, 0.0, np.pi / 2, 0.0, 0.3, 0.25)
    assert np.allclose(base_from_st(w_st, "right"), [0.0, 0.25, -0.3])


def test_batch_equals_loop():
    rng = np.random.default_rng(3)
    a = rng.uniform(0, 2, size=(4, 7))
    batch = wrist_from_angles(*a, 0.3, 0.25)
    loop = np.array([wrist_from_angles(*a[:, i], 0.3, 0.25) for i in range(7)])
    assert np.array_equal(batch, loop)


def test_bad_input():
    with pytest.raises(NonFiniteError):
        wrist_from_angles(np.nan, 0, 1, 0, 0.3, 0.3)
    with pytest.raises(InputError):
        wrist_from_angles(0, 0, 1, 0, -0.3, 0.3)
    with pytest.raises(ShapeError):
        st_from_base([1.0, 2.0])
    with pytest.raises(InputError):
        st_from_base([1.0, 2.0, 3.0], "middle")
