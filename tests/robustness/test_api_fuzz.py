"""Seeded fuzzing of the public API: bad arguments give an ArmPostureError, nothing else.

Every public callable (the ``__all__`` lists of :data:`.test_coverage.PACKAGES` and
:data:`.test_coverage.SUBMODULE_FUNCTIONS`, as ``test_coverage`` builds them) is
called :data:`CASES_PER_CALLABLE` times per seed, each time with one argument
replaced by a random bad value (:func:`_bad_value`: None, text, bytes, complex,
booleans, NaN, inf, negative and huge numbers, empty, ragged and mismatched
arrays, arrays of other shapes, other objects). The other arguments are the good
ones of the callable's robustness :class:`~._cases.Spec` when it has one, else
plausible values chosen from the parameter's name (:func:`_plausible`).

A case fails when the call

* raises an exception that is not an :class:`armposture.ArmPostureError` (a
  generic ``ValueError``, ``TypeError``, ``IndexError``, ... from inside the
  library), unless the pair is in :data:`ALLOWED` with its reason;
* runs longer than :data:`TIME_LIMIT_S` (a hang);
* opens a file for writing, creates, renames or removes one outside a temporary
  folder or the user cache (the calls run with the working folder in ``tmp_path``,
  so a relative path lands there), or opens a network connection.

A bad value the callable accepts is not a failure here (many bad values are valid
for some argument: ``0`` for an angle, ``[1, 2]`` for a list of seeds); the
documented answers are checked by ``test_bad_arguments.py``.
"""

from __future__ import annotations

import inspect
import os
import signal
import sys
import tempfile
import time
import traceback
import warnings
import zlib
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import armposture
from armposture import ArmPostureError

from ._cases import specs
from .test_coverage import EXEMPT, _public

SEEDS = (0, 1)
#: Calls per public callable and seed.
CASES_PER_CALLABLE = 8
#: A call running longer than this is a hang [s]. The slowest good calls take < 1 s
#: here; the limit is generous so that a slow or loaded CI machine does not flake,
#: while a real hang (a bad size starting a minutes-long computation) is still caught.
TIME_LIMIT_S = 30.0

#: (qualified name, exception class name) -> why that generic exception is the
#: documented behaviour. Empty: every bad argument gives an ArmPostureError.
ALLOWED: dict[tuple[str, str], str] = {}

#: (qualified name, exception class name, file under src/) -> reason: generic exceptions
#: found by these seeds and not fixed yet. Not allowed behaviour: bugs, listed so that
#: a new one fails the test; an entry that no seed finds any more fails too (remove
#: it when fixing the bug). Empty: none is known.
KNOWN_BUGS: dict[tuple[str, str, str], str] = {}

#: Callables not fuzzed, with the reason.
SKIPPED: dict[str, str] = {
    **{q: "an exception class: any argument is its message" for q, r in EXEMPT.items()
       if r.startswith("an exception class")},
    "armposture.kinematics.ArmKinematics": "a typing Protocol (no constructor)",
    "armposture.criteria.closed_form_kernel": EXEMPT["armposture.criteria.closed_form_kernel"],
}

#: Callables whose sizes (durations, trial counts, delays) have no upper bound: a huge
#: valid value runs long by design, so running past :data:`SLOW_LIMIT_S` is no failure.
SLOW_BY_DESIGN: dict[str, str] = {
    "armposture.wrist.identify_ps_axis": "duration, n_trials, rate have no upper bound "
    "(a 1000 s identification experiment is valid and takes long)",
    "armposture.wrist.identification.simulate_backdriven_test": "duration and delay_steps "
    "have no upper bound (a long back-driven test is valid and takes long)",
}
SLOW_LIMIT_S = 1.0

#: Arguments fixed for every call of a callable: sizes kept small so that a bad value
#: the callable accepts does not start a long computation, and no viewer server.
FIXED: dict[str, dict[str, Any]] = {
    "armposture.drawing.simulate": {"draws": 2, "step_deg": 120.0, "samples": 8},
    "armposture.viz.ArmViewer": {"serve": False},
    "armposture.reaching.simulate_protocol": {"n_subjects": 1, "repeats": 1},
    "armposture.reaching.simulate_subject": {"repeats": 1, "targets": (25,)},
    "armposture.criteria.check_against_pinocchio": {"samples": 2},
    "armposture.wrist.identification.recovery_robustness": {
        "seeds": (0,), "n_trials": 1, "duration": 1.0},
    "armposture.wrist.torque_tables.coupling_sensitivity": {
        "seeds": (0,), "scales": (0.0,), "levers": (0.1,)},
}


def _methods() -> dict[str, tuple[Callable[[], Any], dict[str, Any]]]:
    """Public methods fuzzed too: name -> (bound method factory, good arguments)."""
    from armposture.criteria import SwivelStream
    from armposture.viz import ArmViewer

    w = np.array([0.2, 0.3, -0.2])
    q = np.array([0.1, 0.5, 0.2, 1.2, 0.0, 0.0, 0.0])
    return {
        "Arm.inverse": (lambda: _arm().inverse, {"wrist": w, "swivel": 0.3}),
        "Arm.inverse_all": (lambda: _arm().inverse_all, {"wrist": w, "swivel": 0.3}),
        "Arm.joint_centres": (lambda: _arm().joint_centres, {"q": q}),
        "Arm.swivel": (lambda: _arm().swivel, {"q": q}),
        "Arm.feasible_swivel": (lambda: _arm().feasible_swivel, {"wrist": w}),
        "Arm.nearest_feasible": (lambda: _arm().nearest_feasible, {"wrist": w, "swivel": 0.3}),
        "SwivelStream.update": (lambda: SwivelStream(_arm()).update, {"time": 0.0, "wrist": w}),
        "ArmViewer.add_posture": (lambda: ArmViewer(_arm(), serve=False).add_posture,
                                  {"name": "a", "q": q}),
        "ArmViewer.animate": (lambda: ArmViewer(_arm(), serve=False).animate,
                              {"trajectories": {"a": np.tile(q, (3, 1))}}),
    }


class _Hang(BaseException):
    """Raised by the alarm; a BaseException so that no ``except Exception`` hides it."""


class _ForbiddenSideEffect(BaseException):
    """A write outside the temporary folders, or a network connection."""


def _bad_value(rs: np.random.RandomState) -> tuple[str, Any]:
    """A random bad value and a short description of it."""
    kind = rs.randint(12)
    if kind == 0:
        fixed = [None, "abc", "", b"x", 1j, True, False, object(), {"a": 1}, {1, 2},
                 lambda: 0, Ellipsis, [], (), [[1, 2], [3]], ["a", "b", "c"]]
        v = fixed[rs.randint(len(fixed))]
        return repr(v)[:30], v
    if kind == 1:
        v = [float("nan"), float("inf"), -float("inf"), -1.0, -1, 0, -0.0, 1e300, -1e300,
             1e-300, 10**30, np.int64(-5), 3.5, 1000.0][rs.randint(14)]
        return repr(v), v
    if kind == 2:  # empty arrays of common shapes
        shape = [(0,), (0, 3), (0, 7), (0, 3, 3), (3, 0), (0, 0)][rs.randint(6)]
        return f"zeros{shape}", np.zeros(shape)
    # arrays of a random shape and content
    ndim = rs.randint(4)
    shape = tuple(int(rs.choice([1, 2, 3, 4, 6, 7, 9])) for _ in range(ndim))
    fill = rs.randint(8)
    if fill == 0:
        arr = np.zeros(shape)
    elif fill == 1:
        arr = np.full(shape, np.nan)
    elif fill == 2:
        arr = np.full(shape, np.inf)
    elif fill == 3:
        arr = -np.ones(shape)
    elif fill == 4:
        arr = np.full(shape, 1e200)
    elif fill == 5:
        arr = rs.normal(size=shape).astype(complex) * 1j
    elif fill == 6:
        arr = np.full(shape, "a")
    else:
        arr = rs.normal(size=shape)
        if arr.size:
            arr.flat[rs.randint(arr.size)] = np.nan
    fills = ["zeros", "nan", "inf", "-1", "1e200", "complex", "text", "nan-one"]
    return f"array{shape}[{fills[fill]}]", arr


def _numeric_shape(value: Any) -> tuple[int, ...] | None:
    """The shape of a numeric array-like argument, None for anything else."""
    if isinstance(value, bool) or not isinstance(value, np.ndarray | float | int | list | tuple):
        return None
    try:
        arr = np.asarray(value)
    except (ValueError, TypeError):
        return None
    return arr.shape if arr.dtype.kind in "fiu" else None


def _tail(shape: tuple[int, ...]) -> tuple[int, ...]:
    """The per-sample shape of a batch: (3,) of (n, 3) and of (3,); () of (n,)."""
    if len(shape) >= 2:
        return shape[1:]
    if len(shape) == 1 and shape[0] in (3, 4, 6, 7):
        return shape
    return ()


def _case(rs: np.random.RandomState, arg: str, base: dict[str, Any], mode: int) -> tuple[
        str, dict[str, Any]]:
    """One bad case for ``arg``: a description and the arguments it replaces.

    Mostly one random bad value (:func:`_bad_value`); else, from the good arguments'
    shapes, an empty batch (``(0, 3)`` for a point), two arrays whose batches do not
    broadcast (``(2, 3)`` and ``(3, 3)``), or every numeric argument zero (coincident
    points, zero lengths). ``mode`` picks one (7, 8, 9) or, otherwise, a random one.
    """
    shapes = {k: sh for k, v in base.items() if (sh := _numeric_shape(v)) is not None}
    if mode not in (7, 8, 9):
        mode = rs.randint(10)
    if mode == 7 and arg in shapes:
        return f"empty batch {(0, *_tail(shapes[arg]))}", {arg: np.zeros((0, *_tail(shapes[arg])))}
    if mode == 8 and arg in shapes and len(shapes) >= 2:
        others = sorted(k for k in shapes if k != arg)
        other = others[rs.randint(len(others))]
        a, b = (2, *_tail(shapes[arg])), (3, *_tail(shapes[other]))
        return f"mismatched {arg}{a} {other}{b}", {arg: np.zeros(a), other: np.zeros(b)}
    if mode == 9 and shapes:
        return "every numeric argument zero", {k: np.zeros(sh) for k, sh in shapes.items()}
    what, value = _bad_value(rs)
    return f"{arg}={what}", {arg: value}


_ARM: Any = None


def _arm() -> Any:
    global _ARM
    if _ARM is None:
        _ARM = armposture.load_exo_ul7("right")
    return _ARM


def _plausible(name: str) -> Any:
    """A good-looking value for a parameter without a spec, from its name."""
    w = np.array([0.2, 0.3, -0.2])
    t = np.linspace(0.0, 1.0, 40)
    table: dict[str, Any] = {
        "arm": _arm(), "model": _arm().model, "q": np.zeros(7), "side": "right",
        "shoulder": _arm().shoulder, "wrist": w, "wrists": w[None], "elbow": w / 2,
        "target": np.array([0.1, 0.4, -0.1]), "time": t, "rng": np.random.default_rng(0),
        "seed": 0, "height": 1.75, "body_mass": 75.0, "upper_arm_length": 0.3,
        "forearm_length": 0.25, "positions": np.stack([np.cos(t), np.sin(t), 0 * t], 1),
        "path": "out.txt", "directory": "out", "name": "x",
    }
    return table.get(name, 0.5)


def _base_kwargs(obj: Any, by_id: dict[int, Any]) -> dict[str, Any] | None:
    """Good keyword arguments: the spec's, else plausible ones for required parameters."""
    sp = by_id.get(id(obj)) or by_id.get(id(inspect.unwrap(obj)))
    if sp is not None:
        try:
            return dict(sp.good())
        except (Exception, pytest.skip.Exception):  # it needs the absent recordings
            return None
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return None
    out = {}
    for p in sig.parameters.values():
        if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD) or p.default is not p.empty:
            continue
        out[p.name] = _plausible(p.name)
    return out


def _fuzzable_parameters(obj: Any, base: dict[str, Any]) -> list[str]:
    try:
        params = inspect.signature(obj).parameters.values()
    except (TypeError, ValueError):
        return list(base)
    names = [p.name for p in params if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
    return names or list(base)


def _allowed_roots(tmp_path: Path) -> tuple[str, ...]:
    roots = {tmp_path, Path(tempfile.gettempdir()), Path.home() / ".cache", Path("/dev")}
    if os.environ.get("ARMPOSTURE_CACHE"):
        roots.add(Path(os.environ["ARMPOSTURE_CACHE"]))
    return tuple(str(r.resolve()) + os.sep for r in roots)


_WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_APPEND | os.O_TRUNC
_STATE: dict[str, Any] = {"active": False, "roots": (), "events": []}


def _audit(event: str, args: tuple) -> None:
    if not _STATE["active"]:
        return
    paths: list[Any] = []
    if event == "open":
        path, mode, flags = (tuple(args) + (None, None, None))[:3]
        writing = (isinstance(mode, str) and any(c in mode for c in "wax+")) or (
            isinstance(flags, int) and flags & _WRITE_FLAGS)
        if writing:
            paths = [path]
    elif event in ("os.rename", "os.replace"):
        paths = [args[1]]
    elif event in ("os.mkdir", "os.remove", "os.rmdir", "os.unlink", "shutil.rmtree"):
        paths = [args[0]]
    elif event == "socket.connect":
        _STATE["events"].append(f"network connection to {args[1]!r}")
        raise _ForbiddenSideEffect(f"network connection to {args[1]!r}")
    for p in paths:
        if isinstance(p, int) or p is None:
            continue
        try:
            full = os.path.realpath(os.fsdecode(p))
        except (TypeError, ValueError):
            continue
        if not (full + os.sep).startswith(_STATE["roots"]) and full != os.devnull:
            _STATE["events"].append(f"{event} {full}")
            raise _ForbiddenSideEffect(f"{event} outside the temporary folders: {full}")


_HOOKED = False


def _install_hook() -> None:
    global _HOOKED
    if not _HOOKED:
        sys.addaudithook(_audit)  # audit hooks cannot be removed: gated by _STATE
        _HOOKED = True


def _on_alarm(signum: int, frame: Any) -> None:
    raise _Hang()


def _where(exc: BaseException) -> str:
    tb = traceback.extract_tb(exc.__traceback__)
    inside = [f for f in tb if "armposture" in f.filename and "tests" not in f.filename]
    last = (inside or tb)[-1]
    return f"{last.filename.split('src/armposture/')[-1]}:{last.lineno}"


def fuzz(seed: int, tmp_path: Path, *, cases: int = CASES_PER_CALLABLE,
         only: Callable[[str], bool] | None = None
         ) -> tuple[dict[tuple[str, str, str], str], int, int]:
    """Run the fuzz cases of one seed.

    Returns:
        ``(failures, callables, calls)``: failures keyed by (callable, exception class
        or "hang" / "side effect", file:line or event) with a description each.
    """
    by_id: dict[int, Any] = {}
    for sp in specs():
        by_id.setdefault(id(sp.call), sp)
        by_id.setdefault(id(inspect.unwrap(sp.call)), sp)
    failures: dict[tuple[str, str, str], str] = {}
    n_callables = n_calls = 0
    _install_hook()
    _STATE["roots"] = _allowed_roots(tmp_path)
    old_handler = signal.signal(signal.SIGALRM, _on_alarm)
    try:
        methods = _methods()
        for qualified, obj in [*sorted(_public().items()), *methods.items()]:
            if qualified in SKIPPED or (only is not None and not only(qualified)):
                continue
            if qualified in methods:
                factory, good = methods[qualified]
                obj, base = factory(), dict(good)
            else:
                base = _base_kwargs(obj, by_id)
            if base is None:
                continue
            params = _fuzzable_parameters(obj, base)
            if not params:
                continue
            n_callables += 1
            # one stream per callable: a new public callable does not move the others' cases
            rs = np.random.RandomState([seed, zlib.crc32(qualified.encode())])
            first = rs.randint(len(params))
            # every parameter at least once (twice when there are few)
            for i in range(max(cases, min(2 * len(params), 3 * cases))):
                arg = params[(first + i) % len(params)]
                # the first cases: mismatched batches, an empty batch, all zero
                what, replaced = _case(rs, arg, base, (8, 7, 9)[i] if i < 3 else -1)
                kwargs = {**base, **FIXED.get(qualified, {}), **replaced}
                n_calls += 1
                _STATE["events"] = []
                _STATE["active"] = True
                signal.setitimer(signal.ITIMER_REAL,
                                 SLOW_LIMIT_S if qualified in SLOW_BY_DESIGN else TIME_LIMIT_S)
                t0 = time.perf_counter()
                try:
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")
                        obj(**kwargs)
                except ArmPostureError:
                    pass
                except _Hang:
                    if qualified in SLOW_BY_DESIGN:
                        continue
                    failures.setdefault((qualified, "hang", "-"),
                                        f"{qualified}({what}): still running after "
                                        f"{TIME_LIMIT_S} s")
                except _ForbiddenSideEffect as exc:
                    failures.setdefault((qualified, "side effect", str(exc)),
                                        f"{qualified}({what}): {exc}")
                except Exception as exc:
                    name = type(exc).__name__
                    if (qualified, name) not in ALLOWED:
                        where = _where(exc)
                        failures.setdefault(
                            (qualified, name, where.split(":")[0]),
                            f"{qualified}({what}): {name} at {where}: "
                            f"{str(exc)[:120]}")
                finally:
                    signal.setitimer(signal.ITIMER_REAL, 0.0)
                    _STATE["active"] = False
                    TIMES[qualified] = TIMES.get(qualified, 0.0) + time.perf_counter() - t0
                for event in _STATE["events"]:  # a write the library caught and hid
                    failures.setdefault((qualified, "side effect", event),
                                        f"{qualified}({what}): {event}")
    finally:
        _STATE["active"] = False
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, old_handler)
    return failures, n_callables, n_calls


#: Time spent per callable [s] (for tuning; printed by ``python -m``).
TIMES: dict[str, float] = {}

_RESULTS: dict[int, tuple[dict[tuple[str, str, str], str], int, int]] = {}


def _run(seed: int, tmp_path_factory: pytest.TempPathFactory) -> tuple[
        dict[tuple[str, str, str], str], int, int]:
    """The fuzz results of one seed, run once per session with the cwd in a tmp dir."""
    if seed not in _RESULTS:
        folder = tmp_path_factory.mktemp(f"fuzz{seed}")
        cwd = os.getcwd()
        os.chdir(folder)
        try:
            _RESULTS[seed] = fuzz(seed, folder)
        finally:
            os.chdir(cwd)
    return _RESULTS[seed]


@pytest.mark.parametrize("seed", SEEDS)
def test_bad_arguments_raise_armposture_errors(seed, tmp_path_factory):
    failures, n_callables, n_calls = _run(seed, tmp_path_factory)
    assert n_callables > 200 and n_calls >= n_callables * CASES_PER_CALLABLE
    new = sorted(v for k, v in failures.items() if k not in KNOWN_BUGS)
    assert not new, (
        f"{len(new)} generic exception(s), hang(s) or side effect(s) in {n_calls} "
        f"fuzzed calls of {n_callables} public callables (seed {seed}):\n" + "\n".join(new)
    )


def test_known_bugs_are_not_stale(tmp_path_factory):
    found = set()
    for seed in SEEDS:
        found |= set(_run(seed, tmp_path_factory)[0])
    stale = sorted(k for k in KNOWN_BUGS if k not in found)
    assert not stale, f"no longer found (fixed? remove from KNOWN_BUGS): {stale}"


def test_allow_list_entries_give_a_reason():
    for key, reason in ALLOWED.items():
        assert len(reason) > 20, key
    for key, reason in SKIPPED.items():
        assert len(reason) > 10, key
    for key, reason in KNOWN_BUGS.items():
        assert len(reason) > 20, key


if __name__ == "__main__":  # python -m tests.robustness.test_api_fuzz SEED [CASES]
    with tempfile.TemporaryDirectory() as d:
        os.chdir(d)
        t0 = time.perf_counter()
        out, nc, nk = fuzz(int(sys.argv[1]) if len(sys.argv) > 1 else 0, Path(d),
                           cases=int(sys.argv[2]) if len(sys.argv) > 2 else CASES_PER_CALLABLE)
        print(f"{nk} calls of {nc} callables in {time.perf_counter() - t0:.1f} s; "
              f"{len(out)} failures")
        for key, text in sorted(out.items()):
            print(("KNOWN " if key in KNOWN_BUGS else "") + repr(key) + " | " + text[:200])
        print("slowest:", sorted(TIMES.items(), key=lambda kv: -kv[1])[:12])
