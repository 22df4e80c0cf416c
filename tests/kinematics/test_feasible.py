"""Exact feasible swivel intervals against a dense evaluation of the IK."""

from __future__ import annotations

import math

import numpy as np
import pytest

from armposture import UnreachableError

PHIS = np.linspace(-math.pi, math.pi, 4001)


def _dense(arm, w, hand):
    n = len(PHIS)
    sol = arm.inverse_all(np.broadcast_to(w, (n, 3)), PHIS,
                          None if hand is None else np.broadcast_to(hand, (n, 3, 3)))
    return sol.within_limits.any(axis=-1)


@pytest.mark.parametrize("with_hand", [False, True])
def test_intervals_match_dense_evaluation(exo, with_hand):
    rng = np.random.default_rng(17)
    q = exo.random_configurations(25, rng)
    _, _, w = exo.joint_centres(q)
    hands = exo.hand_rotation(q)
    true_phi = exo.swivel(q)
    for i in range(25):
        hand = hands[i] if with_hand else None
        fs = exo.feasible_swivel(w[i], hand)
        assert fs.contains(true_phi[i]), "the sampled posture's swivel must be feasible"
        dense = _dense(exo, w[i], hand)
        ends = fs.intervals.reshape(-1)
        away = np.min(np.abs(PHIS[:, None] - ends[None, :]), axis=1) > 2e-3
        assert np.array_equal(dense[away], fs.contains(PHIS)[away])


def test_interval_ends_are_joint_limits(exo_right):
    arm = exo_right
    rng = np.random.default_rng(23)
    q = arm.random_configurations(20, rng)
    _, _, w = arm.joint_centres(q)
    lo, hi = arm.lower_limits, arm.upper_limits
    checked = 0
    for i in range(20):
        for end in arm.feasible_swivel(w[i]).intervals.reshape(-1):
            if abs(abs(end) - math.pi) < 1e-12:
                continue  # the cut of the circle, not a limit
            sol = arm.inverse_all(w[i], end)
            gap = np.minimum(np.abs(sol.q - lo), np.abs(sol.q - hi))[..., :4].min()
            assert gap < 1e-9, f"interval end {end} is {gap:.3g} rad from every limit"
            checked += 1
    assert checked > 10


def test_nearest_projects_onto_the_set(exo_right):
    fs = exo_right.feasible_swivel([0.2, 0.3, -0.2])
    assert not fs.empty and 0 < fs.measure < 2 * math.pi
    inside = float(fs.intervals[0].mean())
    assert fs.nearest(inside) == inside
    outside = next(p for p in PHIS if not fs.contains(p))
    projected = fs.nearest(outside)
    assert fs.contains(projected)
    assert projected in fs.intervals.reshape(-1)


def test_unreachable_wrist_raises(exo_right):
    with pytest.raises(UnreachableError):
        exo_right.feasible_swivel([1.0, 0.0, 0.0])
