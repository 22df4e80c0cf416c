"""Fault injection for :class:`armposture.criteria.SwivelStream`.

A seeded schedule mixes smooth reaches (minimum-jerk, 100 Hz) between random wrists
reached by postures inside the joint limits, steps and jumps between such wrists
(``W`` to ``-W`` where that is reachable too), and faults: out-of-reach samples, NaN
and inf, repeated and decreasing time stamps, a wrong shape, a reachable wrist with
an empty feasible set, and the singular wrists (the arm hanging along the swivel
reference, the mouth on the shoulder-wrist line, the fully stretched arm).

Every update is checked:

* an answer: the posture is inside the joint limits and its wrist centre is the
  answer's wrist (1e-9 m); without filter and without ``wrist_moved`` that wrist is
  the sample itself; a singular wrist is flagged ``singular``;
* an error: it is the specific :class:`ArmPostureError` subclass of the fault (NaN:
  ``NonFiniteError``, time: ``TrajectoryError``, reach: ``UnreachableError``, shape:
  ``ShapeError``, empty feasible set: ``JointLimitError``) and the stream's state is
  the same object with the same content (pickled bytes) as before;
* the first valid sample after any fault is answered.

Run the full size (100,000 updates per criterion)::

    python tests/controller/faults.py --updates 100000
"""

from __future__ import annotations

import argparse
import math
import pickle
import sys
import time as _time
from collections import Counter
from dataclasses import dataclass, field

import numpy as np

#: The classes of the schedule, valid ones first.
VALID = ("smooth", "step", "jump", "hanging", "mouth_line", "stretched")
FAULTS = ("out_of_reach", "nan", "inf", "repeated_time", "decreasing_time", "wrong_shape",
          "empty_feasible_set")
EXPECTED = {"out_of_reach": "UnreachableError", "nan": "NonFiniteError",
            "inf": "NonFiniteError", "repeated_time": "TrajectoryError",
            "decreasing_time": "TrajectoryError", "wrong_shape": "ShapeError",
            "empty_feasible_set": "JointLimitError"}


@dataclass
class Report:
    """Counts of one run.

    Attributes:
        criterion: the stream's criterion.
        updates: number of updates made.
        classes: samples per class of the schedule.
        answered: answers per class.
        errors: errors per (class, exception name).
        violations: invariant violations, as messages (empty when all hold).
        first_valid_after_fault: valid samples right after a fault, and how many were
            answered.
        seconds: wall time of the run [s].
    """

    criterion: str
    updates: int = 0
    classes: Counter = field(default_factory=Counter)
    answered: Counter = field(default_factory=Counter)
    errors: Counter = field(default_factory=Counter)
    violations: list = field(default_factory=list)
    first_valid_after_fault: list = field(default_factory=lambda: [0, 0])
    moved: int = 0
    singular: int = 0
    wrist_moved: int = 0
    seconds: float = 0.0

    def summary(self) -> str:
        """Human-readable lines."""
        lines = [f"criterion {self.criterion}: {self.updates} updates in {self.seconds:.1f} s, "
                 f"{len(self.violations)} invariant violations"]
        for name in VALID + FAULTS:
            errs = {k[1]: v for k, v in self.errors.items() if k[0] == name}
            lines.append(f"  {name:20s} {self.classes[name]:7d} samples, "
                         f"{self.answered[name]:7d} answered, errors {errs}")
        lines.append(f"  first valid sample after a fault: {self.first_valid_after_fault[1]} of "
                     f"{self.first_valid_after_fault[0]} answered")
        lines.append(f"  flags: moved {self.moved}, singular {self.singular}, wrist_moved "
                     f"{self.wrist_moved}")
        lines += [f"  VIOLATION {v}" for v in self.violations[:20]]
        return "\n".join(lines)


def feasible_wrists(arm, count: int, rng: np.random.Generator) -> np.ndarray:
    """Wrist centres of random postures inside the joint limits, shape ``(count, 3)`` [m]."""
    q = arm.random_configurations(count, rng, margin=0.02)
    q[:, 4:] = 0.0
    return np.asarray(arm.joint_centres(q)[2], float)


def _empty_set_wrists(arm, rng: np.random.Generator, count: int) -> np.ndarray:
    """Reachable wrists whose exact feasible swivel set is empty."""
    out = []
    reach = arm.upper_arm_length + arm.forearm_length
    while len(out) < count:
        w = arm.shoulder + rng.uniform(-1, 1, 3) * reach * 0.9
        d = float(np.linalg.norm(w - arm.shoulder))
        if not 0.1 < d < 0.95 * reach:
            continue
        if arm.feasible_swivel(w).empty:
            out.append(w)
    return np.array(out)


def _with_feasible(arm, rng, draw, inside: float = 1.0, tries: int = 200) -> np.ndarray:
    """A draw whose wrist (scaled by ``inside`` about the shoulder) has a feasible posture."""
    s = np.asarray(arm.shoulder, float)
    for _ in range(tries):
        w = draw()
        if not arm.feasible_swivel(s + inside * (w - s)).empty:
            return w
    raise RuntimeError("no feasible draw found")


def schedule(arm, stream_mouth, n: int, seed: int):
    """Yield ``(class, time, wrist)`` for ``n`` updates (wrist may be malformed)."""
    rng = np.random.default_rng(seed)
    qpool = arm.random_configurations(400, rng, margin=0.02)
    qpool[:, 4:] = 0.0
    pool = np.asarray(arm.joint_centres(qpool)[2], float)
    empty = _empty_set_wrists(arm, rng, 20)
    s = np.asarray(arm.shoulder, float)
    reach = arm.upper_arm_length + arm.forearm_length
    mouth_dir = (np.asarray(stream_mouth) - s) / np.linalg.norm(np.asarray(stream_mouth) - s)
    ref = np.asarray(arm.geometry.reference, float)
    t, w, q = 0.0, pool[0], qpool[0]
    made = 0
    while made < n:
        r = rng.random()
        if r < 0.12:  # a smooth reach to another posture (minimum jerk in joint space)
            k = rng.integers(len(pool))
            steps = int(rng.integers(10, 60))
            s_ = np.linspace(0, 1, steps + 1)[1:]
            p = 10 * s_**3 - 15 * s_**4 + 6 * s_**5
            path = np.asarray(arm.joint_centres(q + p[:, None] * (qpool[k] - q))[2], float)
            for wk in path:
                t += 0.01
                yield "smooth", t, wk
                made += 1
            w, q = pool[k], qpool[k]
            continue
        t += 0.01
        made += 1
        if r < 0.30 or r >= 0.93:
            k = rng.integers(len(pool))
            w, q = pool[k], qpool[k]
            yield "step", t, w
        elif r < 0.36:
            opposite = 2 * s - w
            if arm.feasible_swivel(opposite).empty:
                k = rng.integers(len(pool))
                w, q = pool[k], qpool[k]
                yield "step", t, w
            else:
                w = opposite
                q = np.asarray(arm.nearest_feasible(w, 0.0).q, float)
                yield "jump", t, w
        elif r < 0.42:
            d = rng.uniform(0.25, 0.5)
            yield "hanging", t, s + d * ref
        elif r < 0.48:
            yield "mouth_line", t, _with_feasible(arm, rng, lambda: s + rng.uniform(
                0.2, 0.5) * mouth_dir)
        elif r < 0.53:
            def stretched():
                u = rng.normal(size=3)
                return s + reach * u / np.linalg.norm(u)

            yield "stretched", t, _with_feasible(arm, rng, stretched, inside=1.0 - 1e-9)
        elif r < 0.61:
            u = rng.normal(size=3)
            far = rng.uniform(1.01, 1.5) if rng.random() < 0.8 else rng.uniform(0.0, 0.9)
            limit = reach if far > 1 else abs(arm.upper_arm_length - arm.forearm_length)
            yield "out_of_reach", t, s + far * limit * u / np.linalg.norm(u)
        elif r < 0.67:
            x = w.copy()
            x[rng.integers(3)] = math.nan
            yield "nan", t, x
        elif r < 0.71:
            x = w.copy()
            x[rng.integers(3)] = math.inf
            yield "inf", t, x
        elif r < 0.77:
            t -= 0.01
            yield "repeated_time", t, w
        elif r < 0.83:
            t -= 0.01
            yield "decreasing_time", t - rng.uniform(0.001, 0.5), w
        elif r < 0.88:
            yield "wrong_shape", t, np.append(w, 1.0)
        else:
            yield "empty_feasible_set", t, empty[rng.integers(len(empty))]


def run(arm, criterion: str, n: int, seed: int = 0, **stream_kwargs) -> Report:
    """Run ``n`` updates of a seeded schedule through a stream and check every one."""
    from armposture.criteria import SwivelStream
    from armposture.exceptions import ArmPostureError

    stream = SwivelStream(arm, criterion, **stream_kwargs)
    filtered = stream_kwargs.get("filter", "butterworth") != "none" and criterion != "one"
    rep = Report(criterion)
    start = _time.perf_counter()
    after_fault = False
    last_time = None
    for cls, t, w in schedule(arm, stream._m, n, seed):
        if cls in ("repeated_time", "decreasing_time"):
            if stream.state.time is None:
                continue
            t = stream.state.time - (0.0 if cls == "repeated_time" else t % 0.5 + 1e-3)
        rep.updates += 1
        rep.classes[cls] += 1
        before = stream.state
        blob = pickle.dumps(before)
        try:
            out = stream.update(t, w)
        except ArmPostureError as exc:
            name = type(exc).__name__
            rep.errors[(cls, name)] += 1
            if cls in EXPECTED and name != EXPECTED[cls] and not (
                    filtered and cls == "empty_feasible_set"):
                rep.violations.append(f"{cls} at t={t}: {name} instead of {EXPECTED[cls]}")
            if cls not in EXPECTED:
                rep.violations.append(f"valid sample {cls} at t={t} w={list(w)} raised {name}: "
                                      f"{exc}")
            if stream.state is not before or pickle.dumps(stream.state) != blob:
                rep.violations.append(f"{cls} at t={t}: the failed update changed the stream")
            if after_fault and cls in ("smooth", "step", "jump"):
                rep.first_valid_after_fault[0] += 1
            after_fault = True
            continue
        except Exception as exc:  # noqa: BLE001 - the invariant: only library errors
            rep.violations.append(f"{cls} at t={t} w={list(np.ravel(w))}: "
                                  f"{type(exc).__name__}: {exc}")
            after_fault = True
            continue
        if after_fault and cls in ("smooth", "step", "jump"):
            rep.first_valid_after_fault[0] += 1
            rep.first_valid_after_fault[1] += 1
        after_fault = False
        rep.answered[cls] += 1
        if cls in EXPECTED and not (filtered and cls == "empty_feasible_set"):
            # (a filtered stream answers for the filtered wrist, which lags the sample)
            rep.violations.append(f"fault {cls} at t={t} was answered")
        if last_time is not None and not out.time > last_time:
            rep.violations.append(f"answer at t={out.time} after {last_time}")
        last_time = out.time
        rep.moved += bool(out.moved)
        rep.singular += bool(out.singular)
        rep.wrist_moved += bool(out.wrist_moved)
        if not bool(arm.within_limits(out.q)):
            rep.violations.append(f"{cls} at t={t}: posture outside the joint limits")
        reached = np.asarray(arm.joint_centres(out.q)[2], float)
        if not np.max(np.abs(reached - out.wrist)) <= 1e-9:
            rep.violations.append(f"{cls} at t={t}: the posture misses its wrist by "
                                  f"{np.max(np.abs(reached - out.wrist)):.3g} m")
        if not filtered and not out.wrist_moved and not np.array_equal(out.wrist, np.asarray(w)):
            rep.violations.append(f"{cls} at t={t}: answered another wrist than the sample")
        if criterion == "one" and cls in ("hanging", "mouth_line", "stretched") \
                and not out.singular:
            rep.violations.append(f"{cls} at t={t}: singular wrist not flagged")
    rep.seconds = _time.perf_counter() - start
    return rep


def every_wrist(arm, n: int, seed: int = 0, estimators=("one", "stream_one", "two",
                                                        "stream_two", "stream_combined"),
                n_two: int | None = None) -> dict:
    """Each estimator's default on ``n`` random wrists with a non-empty feasible set.

    The wrists are those of random postures inside the joint limits; the Criterion II
    estimators see them as one trajectory (a jump between random wrists at each
    sample, filter ``"none"`` so that the wrist answered is the sample). Returns, per
    estimator, the samples, the failures (an exception, a posture outside the limits,
    a posture that misses the wrist by more than 1e-9 m), and the moved samples.
    """
    from dataclasses import replace

    from armposture.criteria import (
        SwivelStream,
        criterion_one,
        criterion_two,
        load_criterion_two,
        mouth_target,
    )

    rng = np.random.default_rng(seed)
    wrists = feasible_wrists(arm, n, rng)
    mouth = arm.shoulder + mouth_target(1.75, arm.side)
    out: dict = {}

    def check(name, q, w, moved, failures):
        q = np.atleast_2d(q)
        bad = ~np.asarray(arm.within_limits(q))
        bad |= np.max(np.abs(np.asarray(arm.joint_centres(q)[2]) - w), axis=-1) > 1e-9
        out[name] = dict(samples=len(w), failures=failures + int(bad.sum()),
                         moved=int(np.sum(moved)))

    if "one" in estimators:
        phi = criterion_one(arm.shoulder, wrists, mouth, arm.reference)
        qs, moved, fails = np.zeros((n, arm.nq)), np.zeros(n, bool), 0
        for i in range(n):
            try:
                got = arm.nearest_feasible(wrists[i], float(phi[i]))
                qs[i], moved[i] = got.q, got.moved
            except Exception:  # noqa: BLE001 - counted
                fails += 1
        check("one", qs, wrists, moved, fails)
        out["one"]["moved_swivel"] = [(i, float(phi[i])) for i in np.flatnonzero(moved)]
    m = n if n_two is None else n_two
    cfg = replace(load_criterion_two(), filter_method="none")
    t = np.arange(m) * 0.01
    for name in estimators:
        if not name.startswith("stream") and name != "two":
            continue
        count = n if name == "stream_one" else m
        w = wrists[:count]
        if name == "two":
            try:
                res = criterion_two(arm, t[:count], w, 0.0, config=cfg)
                check(name, res.q, w, res.moved, 0)
            except Exception:  # noqa: BLE001 - counted
                out[name] = dict(samples=count, failures=count, moved=0)
            continue
        stream = SwivelStream(arm, name.split("_")[1], filter="none")
        qs, moved, fails = np.zeros((count, arm.nq)), np.zeros(count, bool), 0
        for i in range(count):
            try:
                o = stream.update(0.01 * i, w[i])
                qs[i], moved[i] = o.q, o.moved
            except Exception:  # noqa: BLE001 - counted
                fails += 1
        check(name, qs, w, moved, fails)
    out["wrists"] = wrists
    return out


def main(argv: list[str] | None = None) -> int:
    """Command line: run the schedule for each criterion and print the counts."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--updates", type=int, default=20_000, help="updates per criterion")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--criteria", default="one,two,combined")
    parser.add_argument("--filter", default="butterworth", choices=("butterworth", "none"))
    parser.add_argument("--wrists", type=int, default=0,
                        help="instead: each estimator's default on this many random wrists")
    args = parser.parse_args(argv)
    import armposture

    arm = armposture.load_exo_ul7("right")
    if args.wrists:
        res = every_wrist(arm, args.wrists, args.seed)
        for name, r in res.items():
            if name != "wrists":
                print(name, {k: v for k, v in r.items() if k != "moved_swivel"}, flush=True)
        return 1 if any(r["failures"] for k, r in res.items() if k != "wrists") else 0
    bad = 0
    for crit in args.criteria.split(","):
        rep = run(arm, crit, args.updates, args.seed, filter=args.filter)
        print(rep.summary(), flush=True)
        bad += len(rep.violations)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
