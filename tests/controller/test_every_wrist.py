"""Every wrist with a non-empty feasible set gets a posture inside the limits.

10,000 random wrists for Criterion I (batch and stream), 600 for the Criterion II
estimators in CI (``python tests/controller/faults.py --wrists 10000`` runs them all at
10,000). Moved samples are at the exactly nearest feasible angle: checked against a dense
evaluation of every IK branch.
"""

from __future__ import annotations

import math

import numpy as np

from .faults import every_wrist


def test_every_estimator_default_answers_every_feasible_wrist(arm):
    res = every_wrist(arm, 10_000, seed=1, n_two=600)
    for name in ("one", "stream_one", "two", "stream_two", "stream_combined"):
        assert res[name]["failures"] == 0, (name, res[name])
    assert res["one"]["samples"] == res["stream_one"]["samples"] == 10_000
    assert res["one"]["moved"] > 500  # Criterion I's angle is infeasible for ~10 %
    assert res["stream_one"]["moved"] == res["one"]["moved"]
    # the moved samples are at the nearest feasible angle of a dense scan of all branches
    grid = np.linspace(-math.pi, math.pi, 14_401)  # 0.025 deg
    wrists = res["wrists"]
    for i, phi in res["one"]["moved_swivel"][:150]:
        w = wrists[i]
        got = arm.nearest_feasible(w, phi)
        sol = arm.inverse_all(np.broadcast_to(w, grid.shape + (3,)), grid)
        ok = np.any(sol.within_limits, axis=-1)
        dist = np.abs(np.remainder(grid[ok] - phi + math.pi, 2 * math.pi) - math.pi)
        d_got = abs(math.remainder(got.swivel - phi, 2 * math.pi))
        assert d_got <= dist.min() + 1e-9  # nothing feasible is closer on the dense grid
        assert dist.min() - d_got <= 2 * math.pi / 14_400  # and it is within a grid step
