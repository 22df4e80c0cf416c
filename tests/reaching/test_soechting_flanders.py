"""The independent SIMULATED subject: Soechting-Flanders 1989 regression on the EXO-UL7 arm."""

import math
from dataclasses import fields, replace

import numpy as np
import pytest

from armposture.exceptions import InputError
from armposture.reaching import simulate_subject
from armposture.reaching.discrimination import CriterionOneSubject, wrist_axis_swivel
from armposture.reaching.estimators import criterion_two_config
from armposture.reaching.soechting_flanders import (
    IndependentSubject,
    arm_from_angles,
    default_independent_subjects,
    fingertip_axis_swivel,
    orientation_angles,
    target_spherical,
)
from armposture.reaching.statistics import consistency_summary, posture_differences

_DOWN = np.array([0.0, 0.0, -1.0])  # the swivel reference of paper 004


def test_regression_at_a_target_up_and_to_the_right_as_printed():
    # R = 40 cm, psi = 30 deg up, chi = 20 deg to the right (lateral for the right arm)
    r, psi, chi = 0.40, math.radians(30.0), math.radians(20.0)
    p = r * np.array([math.cos(psi) * math.sin(chi), math.cos(psi) * math.cos(chi),
                      math.sin(psi)])
    got = [math.degrees(float(a)) for a in orientation_angles(p)]
    # Koga et al. 1994 eq 2 by hand: theta, eta, beta, alpha
    want = [-4.0 + 1.10 * 40 + 0.90 * 30, 13.2 + 0.86 * 20 + 0.11 * 30,
            39.4 + 0.54 * 40 - 1.06 * 30, -10.0 + 1.08 * 20 - 0.35 * 30]
    assert got == pytest.approx(want, abs=1e-9)
    # the left arm sees the mirrored target the same way
    mirrored = p * np.array([-1.0, 1.0, 1.0])
    assert [math.degrees(float(a)) for a in orientation_angles(mirrored, "left")] == \
        pytest.approx(want, abs=1e-9)


def test_spherical_coordinates_of_the_axes():
    r, psi, chi = target_spherical(np.array([[0, 0.5, 0], [0.3, 0, 0], [0, 0.1, 0.1]]))
    assert r == pytest.approx([0.5, 0.3, math.sqrt(0.02)])
    assert np.degrees(psi) == pytest.approx([0.0, 0.0, 45.0])
    assert np.degrees(chi) == pytest.approx([0.0, 90.0, 0.0])


def test_arm_from_angles_is_eq_14_of_paper_002_in_the_base_frame():
    from armposture.drawing.angles import base_from_st, elbow_from_angles, wrist_from_angles

    rng = np.random.default_rng(3)
    th, et, be, al = rng.uniform(0.1, 2.5, size=(4, 50))
    for side in ("right", "left"):
        elbow, wrist = arm_from_angles(th, et, be, al, 0.31, 0.26, side)
        assert elbow == pytest.approx(base_from_st(elbow_from_angles(th, et, 0.31), side))
        assert wrist == pytest.approx(
            base_from_st(wrist_from_angles(th, et, be, al, 0.31, 0.26), side))


def test_simulated_elbow_is_on_the_exact_circle_at_the_predicted_arm_plane():
    s = IndependentSubject("S", trial_sd_deg=0.0, marker_noise=0.0, pointing_sd=0.0)
    trials = simulate_subject(s, seed=4, repeats=1)
    reach = s.l2 + s.hand
    for t in trials[:10]:
        elbow = np.asarray(t.info["true_elbow"])
        assert np.linalg.norm(elbow, axis=-1) == pytest.approx(s.l1)
        assert np.linalg.norm(t.fingertip - elbow, axis=-1) == pytest.approx(reach)
        # predicted elbow E' from the four angles; the plane (S, E', F') must hold E
        tip = t.fingertip[-1]
        e_pred, f_pred = arm_from_angles(*orientation_angles(tip, offsets_deg=s.offsets_deg),
                                         s.l1, reach)
        n = f_pred / np.linalg.norm(f_pred)
        # the simulated elbow's direction about its own axis equals E' about n'
        m = tip / np.linalg.norm(tip)
        def angle(e, axis):
            u = _DOWN - _DOWN.dot(axis) * axis
            u /= np.linalg.norm(u)
            return math.atan2(e.dot(np.cross(axis, u)), e.dot(u))

        assert angle(elbow[-1], m) == pytest.approx(angle(e_pred, n), abs=1e-9)


def test_the_independent_subject_calls_neither_criterion(monkeypatch):
    import sys

    import armposture.criteria

    def boom(*args, **kwargs):
        raise AssertionError("a criterion was called")

    for module, name in (("armposture.criteria.criterion_one", "criterion_one"),
                         ("armposture.criteria.criterion_two", "criterion_two")):
        monkeypatch.setattr(sys.modules[module], name, boom)
        monkeypatch.setattr(armposture.criteria, name, boom)
    with pytest.raises(AssertionError, match="criterion was called"):  # the patch works
        simulate_subject(CriterionOneSubject("C"), seed=1, repeats=1)
    trials = simulate_subject(default_independent_subjects(0, 1)[0], seed=1, repeats=1)
    assert len(trials) == 56 and all(t.info["model"] == "soechting_flanders" for t in trials)


def test_same_seed_same_movements_at_every_rate():
    s = default_independent_subjects(0, 1)[0]
    ends = []
    for rate in (25.0, 100.0):
        trials = simulate_subject(replace(s, rate=rate), seed=2, repeats=1)
        ends.append([float(t.true_swivel[-1]) for t in trials])
    assert ends[0] == pytest.approx(ends[1], abs=1e-12)


def test_noise_free_subject_is_perfectly_consistent_by_construction():
    s = IndependentSubject("S", trial_sd_deg=0.0, marker_noise=0.0, pointing_sd=0.0)
    trials = simulate_subject(s, seed=0, repeats=1)
    summary = consistency_summary(posture_differences(trials, [t.swivel for t in trials]))
    assert summary["S"]["max"] < 1e-9
    s = replace(s, trial_sd_deg=3.0)
    trials = simulate_subject(s, seed=0, repeats=5)
    summary = consistency_summary(posture_differences(trials, [t.swivel for t in trials]))
    assert 0.05 < math.degrees(summary["S"]["median"]) < 5.0  # only the trial deviations


def test_criterion_one_generator_is_criterion_one_at_the_true_wrist():
    from armposture.criteria import criterion_one

    s = CriterionOneSubject("S", trial_sd_deg=0.0, marker_noise=0.0, pointing_sd=0.0)
    for t in simulate_subject(s, seed=1, repeats=1)[:8]:
        want = criterion_one(np.zeros(3), t.info["true_wrist"], s.mouth())
        assert np.abs(np.angle(np.exp(1j * (t.true_swivel - want)))).max() < 1e-8
        phi_tip = fingertip_axis_swivel(t.fingertip, s.l1, s.l2 + s.hand)
        assert wrist_axis_swivel(t.fingertip, phi_tip, s.l1, s.l2, s.hand).shape == (t.time.size,)


def test_criterion_two_window_is_set_in_seconds():
    for rate in (25.0, 50.0, 100.0, 200.0, 400.0):
        n = criterion_two_config(rate, 0.2).window_length
        assert n % 2 == 1 and abs((n - 1) / rate - 0.2) <= 2.0 / rate
    with pytest.raises(InputError, match="positive"):
        criterion_two_config(0.0)


def test_bad_subject_parameters_are_refused():
    with pytest.raises(InputError, match="rate"):
        IndependentSubject("S", rate=-1.0)
    with pytest.raises(InputError, match="trial_sd_deg"):
        IndependentSubject("S", trial_sd_deg=float("nan"))
    with pytest.raises(InputError, match="marker_noise"):
        IndependentSubject("S", marker_noise=-0.001)
    with pytest.raises(InputError, match="last axis of 4"):
        orientation_angles([0.0, 0.5, 0.0], offsets_deg=(1.0, 2.0))
    with pytest.raises(InputError, match="side"):
        orientation_angles([0.0, 0.5, 0.0], side="up")


def test_subject_fields_keep_their_documented_order():
    # positional construction (as default_independent_subjects does) depends on it
    assert [f.name for f in fields(IndependentSubject)] == [
        "name", "height", "body_mass", "sex", "offsets_deg", "trial_sd_deg", "marker_noise",
        "pointing_sd", "rate", "upper_arm_length", "forearm_length", "hand_length"]
    s = IndependentSubject("S", 1.6, 60.0, "female", (1.0, 2.0, 3.0, 4.0), 2.0, 0.001)
    assert (s.height, s.sex, s.offsets_deg, s.trial_sd_deg, s.marker_noise) == (
        1.6, "female", (1.0, 2.0, 3.0, 4.0), 2.0, 0.001)
