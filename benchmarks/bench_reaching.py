"""Benchmark: a 100,000-frame marker recording through Criterion I (target < 1 s).

The pipeline timed is what :func:`armposture.mocap.analysis.analyse_recording` does
per frame without gap filling and Criterion II: joint centres from the box-lifting
marker map (acromion offset, epicondyle and styloid midpoints, ISB thorax frame),
the base-frame transform, the measured swivel angle and Criterion I's closed form.
The markers are synthetic (a seeded random arm motion), so the benchmark needs no
data files. Baselines measured in the same run: one ``numpy.linalg.norm`` over the
same wrist array (a memory-bound floor), and a Python loop of single Criterion I
calls (per frame, on 2,000 frames).
"""

from __future__ import annotations

import numpy as np

from _common import Result, best_time

FRAMES = 100_000


def synthetic_recording(frames: int = FRAMES, seed: int = 0):
    """A box-lifting-like marker set in metres, lab axes 'x backward, y right, z up'."""
    from armposture.mocap import Recording

    rng = np.random.default_rng(seed)
    t = np.arange(frames) / 100.0
    shoulder = np.array([0.72, 0.35, 0.62])
    wob = 0.02 * np.stack([np.sin(0.3 * t), np.cos(0.2 * t), np.sin(0.1 * t)], axis=1)

    def m(offset, amp):
        return (shoulder + np.asarray(offset) + wob
                + amp * np.stack([np.sin(t + 1), np.sin(0.7 * t), np.cos(0.5 * t)], axis=1)
                + rng.normal(scale=0.001, size=(frames, 3)))

    markers = {
        "ACRO_tip": m([0.0, 0.0, 0.05], 0.0),
        "EPICl": m([-0.05, 0.12, -0.25], 0.05),
        "EPICm": m([-0.05, 0.06, -0.27], 0.05),
        "STYLr": m([-0.3, 0.1, -0.05], 0.12),
        "STYLu": m([-0.3, 0.08, -0.09], 0.12),
        "STER": m([-0.02, -0.18, 0.0], 0.0),
        "T1": m([0.14, -0.14, -0.01], 0.0),
        "XIPH": m([-0.05, -0.19, -0.17], 0.0),
        "T10": m([0.15, -0.14, -0.14], 0.0),
    }
    return Recording(markers, 100.0, "m", "synthetic", "x backward, y right, z up")


def pipeline(rec):
    """Joint centres -> base frame -> measured swivel and Criterion I, every frame."""
    from armposture.criteria import criterion_one, mouth_target
    from armposture.mocap import joint_centres
    from armposture.swivel import swivel_angle

    jc = joint_centres(rec, "pyomeca_box_lifting")
    base = jc.in_base_frame()
    origin = np.zeros(3)
    meas = swivel_angle(origin, base["elbow"], base["wrist"])
    est = criterion_one(origin, base["wrist"], mouth_target(1.75))
    return meas, est


def run(quick: bool = False) -> list[Result]:
    """Time the pipeline on 100,000 frames and its baselines."""
    from armposture.criteria import criterion_one, mouth_target

    rec = synthetic_recording()
    repeat = 2 if quick else 5
    full = best_time(lambda: pipeline(rec), repeat=repeat)
    wrist = np.array(rec.markers["STYLr"])
    floor = best_time(lambda: np.linalg.norm(wrist, axis=1), repeat=repeat)
    target = mouth_target(1.75)
    w = wrist[:2000] - rec.markers["ACRO_tip"][:2000]
    origin = np.zeros(3)
    c1 = best_time(lambda: criterion_one(origin, w, target), repeat=repeat)

    def loop():
        for x in w:
            criterion_one(origin, x, target)

    single = best_time(loop, repeat=1 if quick else 3)
    return [
        Result(f"recording -> centres -> swivel + Criterion I ({FRAMES} frames)", full / FRAMES,
               FRAMES, "numpy.linalg.norm over the same frames", floor / FRAMES, 1.0 / FRAMES),
        Result("Criterion I closed form, batched (2,000 frames)", c1 / 2000, 2000,
               "a Python loop of single calls", single / 2000),
    ]


if __name__ == "__main__":
    for r in run():
        print(f"{r.name}: {r.seconds * r.items:.3f} s total, {r.seconds * 1e6:.2f} us/frame, "
              f"baseline {r.baseline}: ratio {r.ratio:.3g}, within target: {r.within_limit}")
