"""The simulation study of Figs 8-11: 24^3 phase combinations x 100 draws.

Target: the whole study in under 30 s on this machine (aim: 10 s). The vectorised
study (bilinear decomposition into elbow and forearm terms, matrix products) is
timed whole; the baseline, measured in the same run, is the per-combination Python
loop a reader would write first: for each motion, sample the wrist (eq 14, 32
samples per cycle) and call ``plane_of_motion`` on it, timed on a random subset and
given per motion.
"""

from __future__ import annotations

import time

import numpy as np

from _common import Result, best_time
from armposture.drawing import plane_of_motion, simulate, wrist_trajectory

MOTIONS = 24**3 * 100


def run(quick: bool = False) -> list[Result]:
    repeat = 1 if quick else 3
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        result = simulate(draws=100, seed=0, step_deg=15.0)
        times.append(time.perf_counter() - start)
    whole = min(times)
    rng = np.random.default_rng(0)
    t = np.linspace(0.0, 1.0, 32, endpoint=False)
    m = 100 if quick else 500
    picks = [tuple(int(v) for v in rng.integers(0, 24, 3)) + (int(rng.integers(0, 100)),)
             for _ in range(m)]
    picks = [p for p in picks if not result.degenerate[p]]
    params = [result.sinusoids(*p) for p in picks]

    def loop() -> None:
        for p in params:
            plane_of_motion(t, wrist_trajectory(p, t, 1.0, 1.0, 1.0), frame="st")

    per_loop = best_time(loop, repeat=2 if quick else 3) / len(params)
    return [
        Result(name="drawing study 24^3 x 100 (whole study)", seconds=whole, items=1,
               baseline="per-motion Python loop of plane_of_motion (extrapolated)",
               baseline_seconds=per_loop * MOTIONS, limit_seconds=30.0),
        Result(name="drawing study, per analysed motion", seconds=whole / MOTIONS,
               items=MOTIONS, baseline="per-motion Python loop of plane_of_motion",
               baseline_seconds=per_loop, limit_seconds=30.0 / MOTIONS),
    ]
