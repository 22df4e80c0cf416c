"""Swivel-angle criteria: Criterion I, the streaming estimator, Criterion II.

Targets: Criterion I closed form at most 0.5 us per sample batched and at least
1000x faster than the brute force (eq 98 on the default 0.5 degree grid with
Pinocchio's Jacobian), measured in the same run; the streaming estimator at most
50 us per update with Criterion I; Criterion II at most 1 ms per time step.
"""

from __future__ import annotations

import math

import numpy as np

import armposture
from _common import Result, best_time
from armposture.criteria import (
    SwivelStream,
    criterion_one,
    criterion_one_brute_force,
    criterion_two,
    mouth_target,
)
from armposture.studies.criteria import minimum_jerk_reach, reachable_wrists


def run(quick: bool = False) -> list[Result]:
    arm = armposture.load_exo_ul7("right")
    rng = np.random.default_rng(0)
    target = arm.shoulder + mouth_target(1.75)
    n = 20_000 if quick else 200_000
    wrist = reachable_wrists(arm, n, rng)
    closed = best_time(lambda: criterion_one(arm.shoulder, wrist, target), repeat=5) / n
    m = 5 if quick else 20
    brute = best_time(lambda: criterion_one_brute_force(arm, wrist[:m], target,
                                                        resolution=math.radians(0.5)),
                      repeat=2) / m
    results = [
        Result("Criterion I closed form, batched (per sample)", closed, n,
               "brute force eq 98, 0.5 deg grid", brute, 0.5e-6),
        Result("Criterion I closed form: 1000x faster than brute force", closed, n,
               "brute force eq 98, 0.5 deg grid", brute, brute / 1000.0),
    ]
    # streaming, Criterion I: one update per controller tick
    t, w = minimum_jerk_reach(np.array([0.15, 0.25, -0.25]), np.array([0.0, 0.40, 0.0]),
                              1.0, 1000.0)
    stream = SwivelStream(arm, "one")
    k = [0]

    def update():
        i = k[0] % len(t)
        if i == 0:
            stream.reset()
        stream.update(t[i], w[i])
        k[0] += 1

    number = 500 if quick else 2000
    per_update = best_time(update, repeat=5, number=number)
    w0 = w[100]

    def public_calls():
        phi = criterion_one(arm.shoulder, w0, target)
        arm.inverse(w0, float(phi))

    baseline = best_time(public_calls, repeat=5, number=number // 2)
    results.append(Result("streaming Criterion I, per update", per_update, 1,
                          "criterion_one + Arm.inverse, public calls", baseline, 50e-6))
    # Criterion II, per time step (100 Hz reach)
    t2, w2 = minimum_jerk_reach(np.array([0.15, 0.25, -0.25]), np.array([-0.05, 0.40, 0.05]),
                                0.5 if quick else 1.0, 100.0)
    steps = len(t2) - 1
    per_step = best_time(lambda: criterion_two(arm, t2, w2, -0.3), repeat=3) / steps
    grid = -math.pi + np.arange(90) * (2 * math.pi / 90)
    wb = np.broadcast_to(w2[10], (90, 3))
    naive_ik = best_time(lambda: arm.inverse(wb, grid, limits="ignore"), repeat=5, number=5)
    results.append(Result("Criterion II greedy, per time step", per_step, steps,
                          "IK alone of a naive step (batched Arm.inverse, 90 angles)",
                          naive_ik, 1e-3))
    return results
