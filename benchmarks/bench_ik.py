"""Analytic swivel-angle IK against a numerical damped least-squares CLIK (issue 2).

Targets: 2 us per pose batched, 20 us for one call from Python. The baseline is a
damped least-squares closed-loop IK on Pinocchio that reaches the same wrist and
elbow positions (the elbow from the swivel angle) to 1e-9 m, run on the same
targets in the same run.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

import armposture
from _common import Result, best_time


def clik(arm, wrist, elbow, q0, tol=1e-9, damping=1e-4, max_iter=500):
    """Damped least-squares IK of the wrist and elbow positions (4 joints)."""
    model, data = arm.model, arm.data
    fw, fe = arm._fid["wrist"], arm._fid["elbow"]
    q = q0.copy()
    for _ in range(max_iter):
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        err = np.concatenate([wrist - data.oMf[fw].translation, elbow - data.oMf[fe].translation])
        if np.max(np.abs(err)) < tol:
            return q, True
        pin.computeJointJacobians(model, data, q)
        jw = pin.getFrameJacobian(model, data, fw, pin.LOCAL_WORLD_ALIGNED)[:3, :4]
        je = pin.getFrameJacobian(model, data, fe, pin.LOCAL_WORLD_ALIGNED)[:3, :4]
        j = np.vstack([jw, je])
        dq = j.T @ np.linalg.solve(j @ j.T + damping * np.eye(6), err)
        step = np.max(np.abs(dq))
        q[:4] += dq if step < 0.3 else dq * (0.3 / step)
    return q, False


def run(quick: bool = False) -> list[Result]:
    arm = armposture.load_exo_ul7("right")
    rng = np.random.default_rng(0)
    n = 2_000 if quick else 20_000
    q = arm.random_configurations(n, rng)
    q[:, 4:] = 0.0
    _, e, w = arm.joint_centres(q)
    phi = arm.swivel(q)
    batch = best_time(lambda: arm.inverse(w, phi), repeat=3) / n
    ws = [w[i].copy() for i in range(200)]
    ps = [float(p) for p in phi[:200]]

    def singles():
        for wi, pi in zip(ws, ps, strict=True):
            arm.inverse(wi, pi)

    single = best_time(singles, repeat=7, number=5) / len(ws)
    q7 = arm.random_configurations(200, rng)
    _, _, w7 = arm.joint_centres(q7)
    phi7 = arm.swivel(q7)
    hands = arm.hand_rotation(q7)
    cases7 = [(w7[i].copy(), float(phi7[i]), hands[i].copy()) for i in range(200)]

    def singles7():
        for wi, pi, hi in cases7:
            arm.inverse(wi, pi, hi)

    single7 = best_time(singles7, repeat=5, number=3) / len(cases7)
    m = 20 if quick else 100
    start = 0.5 * (arm.lower_limits + arm.upper_limits)
    start[4:] = 0.0
    failures = []

    def numeric():
        failures.clear()
        for i in range(m):
            _, ok = clik(arm, w[i], e[i], start)
            failures.append(not ok)

    baseline = best_time(numeric, repeat=2) / m
    print(f"  CLIK from the middle of the joint ranges: {sum(failures)}/{m} targets not "
          "reached to 1e-9 m in 500 iterations (their time is included)")
    return [
        Result("IK: analytic, batched (per pose)", batch, n, "DLS CLIK (per pose)", baseline,
               2e-6),
        Result("IK: analytic, single call (mean over 200 targets)", single, 1,
               "DLS CLIK (per pose)", baseline, 20e-6),
        Result("IK: 7 joints with hand rotation, single call", single7, 1),
    ]
