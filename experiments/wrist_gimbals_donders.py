"""Gimbals and Donders surfaces: eq 7, C5 = -1/2 (Fick) and +1/2 (Helmholtz), rotations near pi.

    python experiments/wrist_gimbals_donders.py [--quick] [-o out/wrist_gimbals]

Prints the fitted coefficients and thickness of the Fick, Helmholtz and
PS-blocked robot mechanisms (paper 000, eqs 5-7 and 10), the round-trip error of
matrix -> rotation vector -> quaternion -> matrix for random rotations and for
rotations within 1e-10..1e-2 rad of pi, and the time of a Donders fit of 10^6
samples. Writes ``gimbals.json``.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("-o", "--out", default="out/wrist_gimbals")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)

    import numpy as np
    from scipy.spatial.transform import Rotation

    from armposture.io_utils import atomic_write_text
    from armposture.wrist import (
        fick_matrix,
        fit_donders,
        helmholtz_matrix,
        matrix_from_quat_wxyz,
        quat_wxyz_from_rotvec,
        robot_matrix,
        rotvec_from_matrix,
    )

    rng = np.random.default_rng(args.seed)
    n = 1000 if args.quick else 100_000
    v, h = rng.uniform(-0.6, 0.6, (2, n))
    out: dict = {}
    for name, R in (("fick", fick_matrix(v, h)), ("helmholtz", helmholtz_matrix(v, h)),
                    ("robot_ps_blocked", robot_matrix(0.0, h, v))):
        fit = fit_donders(rotvec_from_matrix(R))
        out[name] = {"coefficients": fit.coefficients.tolist(), "thickness": float(fit.thickness)}
        print(f"{name:18s} C = {np.array2string(fit.coefficients, precision=12)}, "
              f"thickness {fit.thickness:.2e}")
    R = Rotation.random(n, rng=rng).as_matrix()
    axis = rng.normal(size=(n, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    near = Rotation.from_rotvec(axis * (np.pi - 10.0 ** rng.uniform(-10, -2, n))[:, None])
    for name, M in (("random", R), ("near_pi", near.as_matrix())):
        back = matrix_from_quat_wxyz(quat_wxyz_from_rotvec(rotvec_from_matrix(M)))
        err = float(np.abs(back - M).max())
        out[f"round_trip_{name}"] = err
        print(f"round trip matrix -> rotvec -> quaternion -> matrix ({name}): max error {err:.1e}")
    m = 100_000 if args.quick else 1_000_000
    r = rng.normal(size=(m, 3)) * 0.3
    fit_donders(r)
    t0 = time.perf_counter()
    fit_donders(r)
    out["fit_seconds"] = time.perf_counter() - t0
    out["fit_samples"] = m
    print(f"Donders fit of {m} samples: {out['fit_seconds'] * 1e3:.0f} ms")
    atomic_write_text(Path(args.out) / "gimbals.json", json.dumps(out, indent=2))
    return out


if __name__ == "__main__":
    main()
