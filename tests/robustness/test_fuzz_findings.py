"""The reviewer's fuzz findings, one case each: a specific ArmPostureError naming the argument.

Valid results of the same functions are checked by their packages' tests; here only
the bad calls (and the documented empty results) are.
"""

from __future__ import annotations

import numpy as np
import pytest

import armposture
from armposture import InputError, ShapeError
from armposture import criteria as C
from armposture import drawing as D
from armposture import mocap as M
from armposture import reaching as R
from armposture import wrist as Wr
from armposture.exceptions import DegenerateFitError

W = np.array([0.2, 0.3, -0.2])


@pytest.fixture(scope="module")
def arm():
    return armposture.load_exo_ul7("right")


CASES = [
    ("segment_length_stats coincident", lambda a: M.segment_length_stats(
        "upper_arm", np.zeros((2, 3)), np.zeros((2, 3))), DegenerateFitError, "coincide"),
    ("load_exo_ul7 array side", lambda a: armposture.load_exo_ul7(np.zeros(3)),
     InputError, "side"),
    ("brute force without arm", lambda a: C.criterion_one_brute_force(np.zeros(3), W, W),
     InputError, "arm"),
    ("combine mismatched", lambda a: C.combine(np.zeros(7), W), ShapeError, "swivel_two"),
    ("exo_ul7_sew array side", lambda a: C.exo_ul7_sew(np.zeros((0, 3))), InputError, "side"),
    ("simulate ranges", lambda a: D.simulate(0.0), InputError, "ranges"),
    ("primed_from_st mismatched", lambda a: D.primed_from_st(np.zeros(3), []),
     ShapeError, "elevation"),
    ("elbow_from_angles mismatched", lambda a: D.elbow_from_angles(np.zeros(7), W, 1.0),
     ShapeError, "eta"),
    ("PowerLawFit None gain", lambda a: D.PowerLawFit(1.0, None), InputError, "gain"),
    ("fick_rotvec mismatched", lambda a: Wr.fick_rotvec(-np.ones(7), np.zeros(3)),
     ShapeError, "theta_h"),
    ("helmholtz_matrix mismatched", lambda a: Wr.helmholtz_matrix(W, np.zeros(7)),
     ShapeError, "theta_h"),
    ("robot_matrix mismatched", lambda a: Wr.robot_matrix(W, 0, np.zeros(7)),
     ShapeError, "q_fe"),
    ("start_end trial", lambda a: R.start_end(float("nan"), 1.0), InputError, "trial"),
    ("swivel_frame mismatched", lambda a: armposture.swivel_frame(np.zeros((2, 3)),
                                                                 np.zeros((3, 3))),
     ShapeError, "wrist"),
]


@pytest.mark.parametrize("name, call, error, word", CASES, ids=[c[0] for c in CASES])
def test_bad_call_names_the_argument(arm, name, call, error, word):
    with pytest.raises(error, match=word):
        call(arm)


def test_swivel_frame_of_an_empty_batch_is_empty():
    # like swivel_angle and elbow_circle: an empty batch gives empty results
    n, u, v = armposture.swivel_frame(np.zeros((0, 3)), W)
    assert n.shape == u.shape == v.shape == (0, 3)


def test_animate_refuses_an_empty_trajectory(arm):
    pytest.importorskip("meshcat")
    from armposture.viz import ArmViewer

    with pytest.raises(ShapeError, match="at least one frame"):
        ArmViewer(arm, serve=False).animate({"a": np.zeros((0, 7))})


def test_power_law_fit_keeps_its_tuple_form():
    fit = D.PowerLawFit(2 / 3, 1.5)
    exponent, gain = fit
    assert (exponent, gain) == (2 / 3, 1.5) and fit.gain == 1.5
    assert fit._replace(gain=2.0) == (2 / 3, 2.0)
