"""A reach animated in meshcat: the elbow follows Criterion I, with its circle and ellipsoid.

The wrist moves on a minimum-jerk straight line from a rest position beside the body
to a target in front of the shoulder; at every frame the Criterion I swivel angle
toward the mouth gives the elbow, the EXO-UL7 inverse kinematics the joint angles.
A second arm keeps the lowest elbow (phi = 0) for contrast. The elbow circle and the
manipulability ellipsoid of the wrist follow the motion.

    python experiments/view_reach.py --out reach.html
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np


def reach_path(start, end, frames: int) -> np.ndarray:
    """Minimum-jerk straight path, shape ``(frames, 3)`` [m]."""
    s = np.linspace(0.0, 1.0, frames)
    blend = 10 * s**3 - 15 * s**4 + 6 * s**5
    return np.asarray(start) + (np.asarray(end) - np.asarray(start)) * blend[:, None]


def main(argv=None):
    from armposture import load_exo_ul7
    from armposture.criteria import criterion_one, mouth_target
    from armposture.viz import ArmViewer, PostureStyle

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--duration", type=float, default=2.0, help="reach time [s]")
    parser.add_argument("--out", type=Path, default=Path("reach.html"))
    parser.add_argument("--serve", type=float, default=None, metavar="SECONDS")
    args = parser.parse_args(argv)

    arm = load_exo_ul7("right")
    mouth = arm.shoulder + mouth_target(1.75, "right")
    reach = arm.upper_arm_length + arm.forearm_length
    path = reach_path(arm.shoulder + [0.05, 0.12, -0.9 * reach],
                      arm.shoulder + 0.85 * reach * np.array([0.2, 0.95, 0.0]), args.frames)
    swivel = np.asarray(criterion_one(arm.shoulder, path, mouth), float)
    predicted = np.stack([arm.inverse(w, p, limits="ignore") for w, p in zip(path, swivel,
                                                                              strict=True)])
    lowest = np.stack([arm.inverse(w, 0.0, limits="ignore") for w in path])
    viewer = ArmViewer(arm, serve=args.serve is not None)
    try:
        viewer.add_target(mouth)
        viewer.add_posture("lowest_elbow", lowest[0],
                           style=PostureStyle("lowest elbow (phi = 0)", 0x3C3C3C))
        viewer.animate({"criterion_1": predicted, "lowest_elbow": lowest},
                       fps=args.frames / args.duration, repetitions=1000, manipulability=True)
        if args.serve is not None:
            print(f"viewer: {viewer.url}", flush=True)
            time.sleep(args.serve)
            return {"url": viewer.url}
        out = viewer.save_html(args.out, title="Criterion I along a reach",
                               caption="grey: lowest elbow (phi = 0) on the same wrist path")
        print(f"wrote {out}")
        return {"path": out, "frames": args.frames}
    finally:
        viewer.close()


if __name__ == "__main__":
    main()
