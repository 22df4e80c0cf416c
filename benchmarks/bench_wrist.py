"""Donders fit (eq 9) and rotation-vector conversion.

Target: a Donders fit of 10^6 samples in under 1 s. Baselines measured in the
same run: ``numpy.linalg.lstsq`` (SVD) on the eq 9 design matrix of the same
samples, and for the conversion a Python loop of scipy's
``Rotation.from_matrix(R).as_quat()`` per sample.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from _common import Result, best_time
from armposture.wrist import fit_donders, rotvec_from_matrix
from armposture.wrist.donders import donders_design


def run(quick: bool = False) -> list[Result]:
    rng = np.random.default_rng(0)
    n = 1_000_000
    r = rng.uniform(-0.3, 0.3, (n, 3))
    r[:, 0] = 0.5 * r[:, 1] * r[:, 2] + 0.01 * rng.normal(size=n)
    repeat = 2 if quick else 5
    fit = best_time(lambda: fit_donders(r), repeat=repeat)

    def lstsq():
        A = donders_design(r[:, 1], r[:, 2])
        return np.linalg.lstsq(A, r[:, 0], rcond=None)

    base = best_time(lstsq, repeat=repeat)
    results = [
        Result("wrist: Donders fit of 10^6 samples (per fit)", fit, 1, "numpy lstsq on design",
               base, 1.0),
    ]
    m = 100_000 if quick else 1_000_000
    R = Rotation.random(m, rng=rng).as_matrix()
    conv = best_time(lambda: rotvec_from_matrix(R), repeat=repeat) / m
    k = 2_000
    loop = best_time(lambda: [Rotation.from_matrix(R[i]).as_quat() for i in range(k)],
                     repeat=2) / k
    results.append(Result("wrist: rotvec_from_matrix, batched (per matrix)", conv, m,
                          "scipy Rotation per matrix, Python loop", loop))
    return results


if __name__ == "__main__":
    for res in run():
        print(res)
