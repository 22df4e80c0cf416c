"""How much the joint-centre choices move the measured swivel angle (box-lifting trial).

The box-lifting trial has both epicondyles, both styloids and an acromion marker,
so it can measure the effect of the choices forced on the other recordings:

* elbow = lateral epicondyle only (wheelchair, tennis) instead of the midpoint;
* shoulder = functional sphere fit of the humerus markers in a thorax-marker frame
  instead of the acromion offset (17 % of the acromion-elbow distance, Rab 2002);
* the acromion offset fraction 0.12 or 0.22 instead of 0.17;
* lab axes instead of the ISB thorax frame.

    python experiments/mocap_marker_choices.py
"""

from __future__ import annotations

import argparse
from dataclasses import replace


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.parse_args(argv)

    import numpy as np

    from armposture import datasets
    from armposture.mocap import (
    PRESETS,
    AcromionOffset,
    EpicondyleOffset,
    FunctionalSphere,
    Marker,
    fill_gaps,
    joint_centres,
    read_c3d,
)
    from armposture.swivel import swivel_angle

    rec, _ = fill_gaps(read_c3d(datasets.fetch("box_lifting")), max_gap_frames=25)
    base = PRESETS["pyomeca_box_lifting"]
    variants = {
        "reference (midpoints, acromion offset 0.17, thorax frame)": base,
        "elbow = lateral epicondyle only": replace(base, elbow=Marker("EPICl")),
        "elbow = lateral epicondyle moved 35 mm medially (EpicondyleOffset)": replace(
            base, elbow=EpicondyleOffset("EPICl", 0.035)),
        "shoulder = functional sphere (humerus markers in STER/XIPH/T1 frame)": replace(
            base, shoulder=FunctionalSphere(("ARMl", "ARMm", "EPICl", "EPICm"),
                                            ("STER", "XIPH", "T1"))),
        "acromion offset 0.12": replace(base, shoulder=AcromionOffset("ACRO_tip", 0.12)),
        "acromion offset 0.22": replace(base, shoulder=AcromionOffset("ACRO_tip", 0.22)),
        "lab axes instead of thorax frame": replace(base, thorax=None),
    }

    def swivel(mapping):
        b = joint_centres(rec, mapping).in_base_frame()
        return swivel_angle(np.zeros(3), b["elbow"], b["wrist"])

    ref = swivel(base)
    width = np.linalg.norm(np.array(rec.markers["EPICl"]) - rec.markers["EPICm"], axis=1)
    print(f"epicondyle marker distance: {1e3 * width.mean():.1f} +- {1e3 * width.std():.1f} mm")
    out = {}
    for name, mapping in variants.items():
        d = np.degrees(np.angle(np.exp(1j * (swivel(mapping) - ref))))
        out[name] = {"mean_deg": float(d.mean()), "sd_deg": float(d.std()),
                     "max_abs_deg": float(np.abs(d).max())}
        print(f"{name:70s} shift {d.mean():+6.2f} deg (SD {d.std():5.2f}, "
              f"max |{np.abs(d).max():.2f}|)")
    return out


if __name__ == "__main__":
    main()
