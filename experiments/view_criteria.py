"""Criterion I postures over the reaching workspace, in one meshcat scene.

For a few wrist targets on the sphere of paper 004's protocol (in front of the right
shoulder), the Criterion I swivel angle toward the mouth (closed form, eq 99) is
turned into joint angles by the EXO-UL7 inverse kinematics, and each posture is
drawn as its own arm, next to the lowest-elbow posture (phi = 0) of the first target.

    python experiments/view_criteria.py --out criteria.html     # offline page
    python experiments/view_criteria.py --serve 60              # live viewer, 60 s
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import numpy as np


def workspace_targets(count: int, radius: float) -> np.ndarray:
    """Wrist targets in front of the right shoulder, shape ``(count, 3)`` [m].

    Azimuths from 20 deg lateral to 30 deg medial, elevations from -40 to +10 deg,
    on a sphere of ``radius`` about the shoulder (base frame: x right, y forward, z up).
    """
    az = np.radians(np.linspace(20.0, -30.0, count))
    el = np.radians(np.linspace(-40.0, 10.0, count))
    return radius * np.stack([np.cos(el) * np.sin(az), np.cos(el) * np.cos(az), np.sin(el)],
                             axis=1)


def main(argv=None):
    from armposture import load_exo_ul7
    from armposture.criteria import criterion_one, mouth_target
    from armposture.viz import ArmViewer, PostureStyle

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--targets", type=int, default=4)
    parser.add_argument("--height", type=float, default=1.75, help="body height [m]")
    parser.add_argument("--out", type=Path, default=Path("criteria_postures.html"))
    parser.add_argument("--serve", type=float, default=None, metavar="SECONDS",
                        help="serve the live viewer (127.0.0.1) this long instead")
    args = parser.parse_args(argv)

    arm = load_exo_ul7("right", height=args.height)
    mouth = arm.shoulder + mouth_target(args.height, "right")
    reach = arm.upper_arm_length + arm.forearm_length
    wrists = arm.shoulder + workspace_targets(args.targets, 0.8 * reach)
    swivel = np.asarray(criterion_one(arm.shoulder, wrists, mouth), float)
    palette = (0x1F77B4, 0x2A5D8F, 0x4C9BD6, 0x0B3C66, 0x6BAED6, 0x08519C)
    viewer = ArmViewer(arm, serve=args.serve is not None)
    try:
        for k, (w, phi) in enumerate(zip(wrists, swivel, strict=True)):
            q = arm.inverse(w, phi, limits="ignore")
            style = PostureStyle(f"Criterion I, target {k + 1} ({math.degrees(phi):.0f} deg)",
                                 palette[k % len(palette)])
            viewer.add_posture(f"target_{k + 1}", q, style=style, elbow_circle=True,
                               swivel=k == 0)
        viewer.add_posture("measured", arm.inverse(wrists[0], 0.0, limits="ignore"),
                           style=PostureStyle("lowest elbow, target 1 (phi = 0)", 0x3C3C3C,
                                              opacity=0.5))
        viewer.add_target(mouth)
        if args.serve is not None:
            print(f"viewer: {viewer.url}", flush=True)
            time.sleep(args.serve)
            return {"url": viewer.url, "swivel_deg": np.degrees(swivel).tolist()}
        path = viewer.save_html(args.out, title="Criterion I over the workspace",
                                caption="EXO-UL7 right arm, 1.75 m subject; mouth target")
        print(f"wrote {path}")
        return {"path": path, "swivel_deg": np.degrees(swivel).tolist()}
    finally:
        viewer.close()


if __name__ == "__main__":
    main()
