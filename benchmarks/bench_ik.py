"""Analytic swivel-angle IK against a numerical damped least-squares CLIK.

Targets: 2 us per pose batched, 20 us for one call from Python. The baseline is a
damped least-squares closed-loop IK on Pinocchio that reaches the same wrist and
elbow positions (the elbow from the swivel angle) to 1e-9 m, run on the same
targets in the same run.

Issue 10 (one kinematics core): the same calls (IK batched and single, 7 joints
with a hand rotation, Criterion I's closed form, the exact feasible set) timed on
this tree and on the source before the change (``ARMPOSTURE_BASELINE_SRC``,
default ``/work/baseline/src``, imported in the same process under the name
``armposture_before``; rows skipped when absent). The two sides are timed
alternately, many rounds, in CPU time (``time.process_time``: a shared machine's
descheduling does not count); the best of each side is kept and the ratio is
before / after (below 1: slower now).
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pinocchio as pin

import armposture
from _common import Result, best_time

HERE = Path(__file__).resolve().parent
BASELINE_SRC = Path(os.environ.get("ARMPOSTURE_BASELINE_SRC", "/work/baseline/src"))

#: Alternating rounds of the before/after comparison.
ROUNDS = 15

#: name of each timed call, and its label.
CORE_CALLS = {
    "ik_batch": "IK batched (per pose)",
    "ik_single": "IK single call",
    "ik_single_hand": "IK single call, 7 joints with hand rotation",
    "criterion_one": "Criterion I closed form, batched (per sample)",
    "feasible": "exact feasible swivel set (per wrist)",
}


def _import_before():
    """The package before the core rewrite, imported as ``armposture_before`` (or None)."""
    init = BASELINE_SRC / "armposture" / "__init__.py"
    if not init.is_file():
        return None
    if "armposture_before" in sys.modules:
        return sys.modules["armposture_before"]
    spec = importlib.util.spec_from_file_location(
        "armposture_before", init, submodule_search_locations=[str(init.parent)])
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["armposture_before"] = module
    spec.loader.exec_module(module)
    return module


def core_calls(package, quick: bool) -> dict[str, tuple[Callable[[], object], int]]:
    """The timed calls of one version of the package: ``name -> (call, items)``."""
    arm = package.load_exo_ul7("right")
    criterion_one = importlib.import_module(package.__name__ + ".criteria").criterion_one
    rng = np.random.default_rng(0)
    n = 2_000 if quick else 20_000
    q = arm.random_configurations(n, rng)
    q[:, 4:] = 0.0
    _, _, w = arm.joint_centres(q)
    phi = arm.swivel(q)
    hands = arm.hand_rotation(q[:200])
    ws = [w[i].copy() for i in range(200)]
    ps = [float(p) for p in phi[:200]]
    target = np.asarray(arm.shoulder) + np.array([-0.2, 0.1, 0.15])

    def singles():
        for wi, pi in zip(ws, ps, strict=True):
            arm.inverse(wi, pi)

    def singles_hand():
        for i in range(200):
            arm.inverse(ws[i], ps[i], hands[i])

    def feasible():
        for i in range(20):
            arm.feasible_swivel(ws[i])

    return {
        "ik_batch": (lambda: arm.inverse(w, phi), n),
        "ik_single": (singles, 200),
        "ik_single_hand": (singles_hand, 200),
        "criterion_one": (lambda: criterion_one(arm.shoulder, w, target), n),
        "feasible": (feasible, 20),
    }


def core_against_baseline(quick: bool) -> list[Result]:
    """The core calls, this tree against the source before the core rewrite, same process."""
    before = _import_before()
    if before is None:
        print(f"  no baseline source at {BASELINE_SRC}: core comparison skipped")
        return []
    sides = {"old": core_calls(before, quick), "new": core_calls(armposture, quick)}
    best = {side: dict.fromkeys(CORE_CALLS, float("inf")) for side in sides}
    for side in sides:  # warm up
        for call, _ in sides[side].values():
            call()
    for r in range(5 if quick else ROUNDS):
        for name in CORE_CALLS:
            for side in (("old", "new") if r % 2 else ("new", "old")):  # order alternates
                call, items = sides[side][name]
                start = time.process_time()
                call()
                best[side][name] = min(best[side][name],
                                       (time.process_time() - start) / items)
    return [Result(f"core: {label}", best["new"][k], 1,
                   "same call, source before the core rewrite", best["old"][k])
            for k, label in CORE_CALLS.items()]


def clik(arm, wrist, elbow, q0, tol=1e-9, damping=1e-4, max_iter=500):
    """Damped least-squares IK of the wrist and elbow positions (4 joints)."""
    model, data = arm.model, arm.data
    fw, fe = arm.geometry.frame_ids["wrist"], arm.geometry.frame_ids["elbow"]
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
    ] + core_against_baseline(quick)
