"""Fault injection into the streaming estimator: every update answers validly
or raises the specific error and leaves the stream as it was; the first valid sample after
any fault is answered. CI sizes here; the full 100,000 updates per criterion run with
``python tests/controller/faults.py --updates 100000`` (counts in the closing note).
"""

from __future__ import annotations

import copy
import math
import pickle

import numpy as np
import pytest

from armposture.criteria import SwivelStream
from armposture.exceptions import (
    ArmPostureError,
    JointLimitError,
    NonFiniteError,
    ShapeError,
    TrajectoryError,
    UnreachableError,
)

from .faults import FAULTS, VALID, run

#: Attributes of a stream that are not its state: the arm, the second-reference arm, the
#: Criterion II stepper and the compiled Criterion I function (stateless engines; the
#: last holds scratch buffers for ctypes).
ENGINES = ("arm", "_alt", "_stepper", "_g", "_c1")


@pytest.mark.parametrize(("criterion", "updates", "filt"), [
    ("one", 20_000, "none"),
    ("two", 1_500, "butterworth"),
    ("combined", 1_500, "butterworth"),
    ("two", 1_000, "none"),
])
def test_randomised_fault_schedule_keeps_every_invariant(arm, criterion, updates, filt):
    rep = run(arm, criterion, updates, seed=7, filter=filt)
    assert rep.violations == [], rep.summary()
    assert rep.updates >= 0.99 * updates  # (time faults before the first answer are skipped)
    # every class of the schedule occurred, every fault was met with its error
    for name in VALID + FAULTS:
        assert rep.classes[name] > 0, name
    for name in VALID:
        assert rep.answered[name] == rep.classes[name], rep.summary()
    assert rep.first_valid_after_fault[0] > updates // 100
    assert rep.first_valid_after_fault[1] == rep.first_valid_after_fault[0]


def _snapshot(stream):
    return pickle.dumps(stream.state), copy.deepcopy({k: v for k, v in vars(stream).items()
                                                      if k == "_state"})


@pytest.mark.parametrize("criterion", ["one", "two", "combined"])
def test_a_failed_update_leaves_the_stream_exactly_as_it_was(arm, criterion):
    stream = SwivelStream(arm, criterion, filter="butterworth", on_infeasible="raise")
    for k in range(30):
        stream.update(0.01 * k, [0.15, 0.3 + 0.002 * k, -0.2])
    reach = arm.upper_arm_length + arm.forearm_length
    faults = [
        (0.30, [0.1, math.nan, 0.0], NonFiniteError),
        (0.30, [0.1, 0.3, 0.0, 1.0], ShapeError),
        (0.29, [0.15, 0.36, -0.2], TrajectoryError),
        (0.30, [0.0, reach * 1.2, 0.0], UnreachableError),
        (0.30, "abc", ArmPostureError),
    ]
    for t, w, err in faults:
        before_state = stream.state
        before = _snapshot(stream)
        all_before = pickle.dumps({k: v for k, v in vars(stream).items()
                                   if k not in ENGINES})
        with pytest.raises(err):
            stream.update(t, w)
        assert stream.state is before_state
        assert _snapshot(stream)[0] == before[0]
        assert pickle.dumps({k: v for k, v in vars(stream).items()
                             if k not in ENGINES}) == all_before
    # and the stream goes on as if the faults had never been sent
    ref = SwivelStream(arm, criterion, filter="butterworth", on_infeasible="raise")
    for k in range(30):
        ref.update(0.01 * k, [0.15, 0.3 + 0.002 * k, -0.2])
    a, b = stream.update(0.30, [0.15, 0.36, -0.2]), ref.update(0.30, [0.15, 0.36, -0.2])
    assert a.swivel == b.swivel and np.array_equal(a.q, b.q)


def test_the_issue_reproductions_are_answered(arm):
    # stuck for good: 50 samples, then the wrist held inside reach (Butterworth overshoot)
    stream = SwivelStream(arm, "two")
    for k in range(50):
        stream.update(0.01 * k, [0.0, 0.25, -0.1])
    outs = [stream.update(0.5 + 0.01 * k, [0.0, 0.55, 0.0]) for k in range(200)]
    assert all(bool(arm.within_limits(o.q)) for o in outs)
    assert np.allclose(outs[-1].wrist, [0.0, 0.55, 0.0], atol=1e-3)  # it gets there
    # a jump from W to -W
    stream = SwivelStream(arm, "two")
    w = np.array([0.2, 0.3, -0.2])
    for k in range(50):
        stream.update(0.01 * k, w)
    outs = [stream.update(0.5 + 0.01 * k, -w) for k in range(100)]
    assert all(bool(arm.within_limits(o.q)) for o in outs)
    # combined without filter: the sample that raised JointLimitError is answered, moved
    stream = SwivelStream(arm, "combined", filter="none")
    stream.update(0.0, [0.2, 0.3, -0.2])
    out = stream.update(0.01, [0.2073, -0.1222, -0.4014])
    assert bool(arm.within_limits(out.q))
    assert np.allclose(arm.joint_centres(out.q)[2], [0.2073, -0.1222, -0.4014], atol=1e-9)
    # the hanging arm: a posture, flagged; a 4-vector is refused
    out = SwivelStream(arm).update(0.0, [0.0, 0.0, -0.4])
    assert out.singular and bool(arm.within_limits(out.q))
    assert np.allclose(arm.joint_centres(out.q)[2], [0.0, 0.0, -0.4], atol=1e-9)
    with pytest.raises(ShapeError):
        SwivelStream(arm).update(0.0, [0.0, 0.3, -0.2, 1.0])


def test_singular_answers_are_continuous_with_the_last_one(arm):
    stream = SwivelStream(arm, "one")
    # approach the hanging pose: the elbow stays where it was
    for k in range(20):
        last = stream.update(0.01 * k, [0.02 * (1 - k / 20) + 1e-4, 0.0, -0.4])
    out = stream.update(0.2, [0.0, 0.0, -0.4])
    assert out.singular and out.swivel == last.swivel
    e_last = np.asarray(arm.joint_centres(last.q)[1])
    e_now = np.asarray(arm.joint_centres(out.q)[1])
    assert np.linalg.norm(e_now - e_last) < 0.01  # the wrist moved 0.1 mm: elbow ~ kept
    # the mouth on the shoulder-wrist line: the angle is held
    m = np.asarray(stream._m) - arm.shoulder
    stream2 = SwivelStream(arm, "one")
    w_line = arm.shoulder + 0.35 * m / np.linalg.norm(m)
    prev = stream2.update(0.0, w_line + [0.0, 0.0, -1e-3])
    out = stream2.update(0.01, w_line)
    assert out.singular and not prev.singular
    assert abs(math.remainder(out.swivel - prev.swivel, 2 * math.pi)) < 1e-12 or out.moved


def test_on_unreachable_nearest_moves_the_wrist_onto_the_shell(arm):
    stream = SwivelStream(arm, "one", on_unreachable="nearest")
    reach = arm.upper_arm_length + arm.forearm_length
    out = stream.update(0.0, [0.0, 2.0 * reach, 0.0])
    assert out.wrist_moved
    assert np.linalg.norm(out.wrist - arm.shoulder) == pytest.approx(reach, rel=1e-8)
    assert np.allclose(out.wrist / np.linalg.norm(out.wrist), [0.0, 1.0, 0.0])
    with pytest.raises(UnreachableError):
        SwivelStream(arm, "one").update(0.0, [0.0, 2.0 * reach, 0.0])
    with pytest.raises(JointLimitError):  # reachable, but no posture inside the limits
        bad = [-0.05043448980112819, 0.07691546800274213, -0.0723493672244325]
        assert arm.feasible_swivel(bad).empty
        SwivelStream(arm, "one").update(0.0, bad)


@pytest.mark.skipif(__import__("shutil").which("cc") is None, reason="no C compiler 'cc'")
def test_compiled_criterion_one_stream_answers_as_the_python_one(arm):
    from .faults import schedule

    fast = SwivelStream(arm, "one", native=True)
    slow = SwivelStream(arm, "one", native=False)
    assert fast._c1 is not None and slow._c1 is None
    same = 0
    for _cls, t, w in schedule(arm, fast._m, 3000, seed=3):
        try:
            a = fast.update(t, w)
        except ArmPostureError as exc:
            with pytest.raises(type(exc)):
                slow.update(t, w)
            continue
        b = slow.update(t, w)
        assert abs(math.remainder(a.swivel - b.swivel, 2 * math.pi)) <= 1e-9
        assert np.max(np.abs(a.q - b.q)) <= 1e-9
        assert (a.moved, a.singular, a.wrist_moved) == (b.moved, b.singular, b.wrist_moved)
        same += 1
    assert same > 2500
