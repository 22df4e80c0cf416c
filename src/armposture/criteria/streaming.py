"""A swivel-angle estimator for a controller loop, fed one wrist sample at a time.

:class:`SwivelStream` keeps everything a call needs (the arm, the target, the
dynamics, the filter) and does bounded work per :meth:`~SwivelStream.update`:
Criterion I is the closed form (eq 99) in Python floats plus the inverse kinematics
of the branch continuous with the last posture; Criterion II is one greedy step of
:func:`~armposture.criteria.criterion_two` (global search over the swivel circle,
fixed size); the combined estimator does both.

Guarantees (tested by the fault-injection suite ``tests/controller``):

* **A valid posture for every wrist with a non-empty feasible set.** When the
  criterion's angle has no posture inside the joint limits, the answer is the exact
  nearest feasible angle over every IK branch
  (:meth:`armposture.kinematics.Arm.nearest_feasible`), flagged ``moved=True``
  (``on_infeasible="raise"`` raises :class:`~armposture.exceptions.JointLimitError`
  instead). A wrist out of reach raises
  :class:`~armposture.exceptions.UnreachableError` (``on_unreachable="raise"``,
  the default) or is replaced by the nearest reachable wrist, flagged
  ``wrist_moved=True`` (``on_unreachable="nearest"``).
* **Transactional updates.** An update returns a :class:`StreamSample` or raises a
  specific :class:`~armposture.exceptions.ArmPostureError` (wrong shape, NaN, time
  not increasing, out of reach, no feasible posture) and then leaves the stream
  exactly as it was: every piece of state (:attr:`SwivelStream.state`) is replaced
  only once the whole update has succeeded, so the next valid sample is answered.
* **Filters cannot get the stream stuck.** A rejected sample never enters the
  filter; the filter output is projected into the reachable shell (an overshoot
  beyond it is moved radially back inside) and, where its feasible set is empty,
  moved along the segment toward the raw sample until it has one.
* **Singular configurations answer.** The arm hanging along the swivel reference
  (the swivel angle is undefined there), the mouth on the shoulder-wrist line
  (Criterion I is undefined) and the fully stretched arm give a posture continuous
  with the last one, flagged ``singular=True``: the swivel angle is held at its last
  value, the elbow is kept where it was (its angle about the shoulder-wrist axis
  measured from a second reference vector, orthogonal to the first), and a stretched
  wrist is moved 1e-9 (relative) inside the shell.

Criterion II needs velocities and accelerations; in a stream only past samples
exist, so the wrist is smoothed causally (``filter="butterworth"``: a
second-order-sections low-pass of ``criterion_two.toml``'s order and cut-off,
run sample by sample with its state; ``"none"``: raw samples) and differentiated
by the backward differences of the batch version. The first sample starts at
rest (zero joint velocity and acceleration). The stream assumes a constant
sampling rate for the filter; the differences use the actual time steps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from .._validation import as_array, as_float
from ..exceptions import (
    InputError,
    JointLimitError,
    NonFiniteError,
    ShapeError,
    SingularConfigurationError,
    TrajectoryError,
    UnreachableError,
)
from ..kinematics import Arm, nearest_feasible, wrap_angle_closed_below
from ..kinematics import ik_kernel as K
from ..kinematics.geometry import LIMIT_TOLERANCE, check_arm
from ..kinematics.reach import unreachable
from ..kinematics.swivel import FAST_SCALAR, GEOMETRY_TOLERANCE, swivel_angle
from ..model.anthropometry import DEFAULT_HEIGHT
from .config import load_combined, load_criterion_one, load_criterion_two
from .criterion_one import TARGET_TOLERANCE, closed_form_kernel
from .target import mouth_target

if TYPE_CHECKING:
    from .criterion_two import GreedyStepper

__all__ = ["SwivelStream", "StreamSample", "StreamState"]

TWO_PI = 2.0 * math.pi
#: Relative depth by which a wrist on (or beyond) the outer shell is moved inside [-].
STRETCH_MARGIN = 1e-9


class StreamSample(NamedTuple):
    """One output of :meth:`SwivelStream.update`.

    Attributes:
        time: the sample's time [s].
        swivel: the swivel angle [rad].
        q: joint angles ``(nq,)`` [rad] (wrist joints 0), inside the joint limits.
        moved: True if the criterion's angle was moved to the nearest feasible one.
        wrist: the wrist position the posture reaches ``(3,)`` [m]: the sample itself,
            or the causally filtered sample (Criterion II and the combined estimator
            with ``filter="butterworth"``; it lags the input), or the nearest
            reachable wrist (``wrist_moved``).
        singular: True at a singular configuration (module docstring): the swivel
            angle was held at its last value and the elbow kept where it was.
        wrist_moved: True if the wrist used is not the (filtered) sample: projected
            onto the reachable shell (``on_unreachable="nearest"``, a filter
            overshoot, a stretched arm) or toward the raw sample (empty feasible set).
        sew: the stereographic SEW angle of the posture [rad] when the stream was
            given one (:mod:`armposture.criteria.sew`; defined where the swivel angle
            is not, e.g. the arm hanging), else None.
    """

    time: float
    swivel: float
    q: np.ndarray
    moved: bool
    wrist: np.ndarray
    singular: bool = False
    wrist_moved: bool = False
    sew: float | None = None

    @property
    def clamped(self) -> bool:
        """Former name of :attr:`moved`."""
        return self.moved


@dataclass(frozen=True)
class StreamState:
    """Everything an update reads from the past; replaced as a whole after an update.

    Attributes:
        time: time of the last answered sample [s] (None before the first).
        swivel: the last output swivel angle [rad].
        q: the last output posture ``(nq,)`` [rad].
        two: Criterion II's state ``(phi, phi_before, q (4,), qd (4,), tau (4,))``
            [rad, rad, rad, rad/s, N m], or None.
        zi: the causal filter's state (per coordinate and second-order section, the
            two delays of the transposed direct form II), or None.
    """

    time: float | None = None
    swivel: float | None = None
    q: tuple[float, ...] | None = None
    two: tuple[float, float | None, tuple, tuple, tuple] | None = None
    zi: tuple | None = None


class SwivelStream:
    """Swivel angle and joint angles from one wrist sample at a time.

    Args:
        arm: an :class:`armposture.Arm`.
        criterion: ``"one"``, ``"two"`` or ``"combined"``.
        target: the mouth relative to the shoulder ``(3,)`` [m]; default
            :func:`~armposture.criteria.mouth_target` for ``height``.
        height: body height [m] for the default target.
        initial_swivel: swivel angle at the first sample for Criterion II [rad];
            default Criterion I's angle at the first sample.
        weight: weight of the combined estimator; default ``combined.toml``.
        filter: ``"butterworth"`` (causal, parameters of ``criterion_two.toml``)
            or ``"none"``; used by Criterion II and the combined estimator.
        rate: sampling rate of the stream [Hz] for the causal filter.
        on_infeasible: ``"nearest"`` (default: the exact nearest feasible angle,
            flagged ``moved``) or ``"raise"`` (:class:`JointLimitError`).
        on_unreachable: ``"raise"`` (default: :class:`UnreachableError`) or
            ``"nearest"`` (the nearest reachable wrist, flagged ``wrist_moved``).
        elbow: Criterion I's elbow choice; default ``criterion_one.toml``.
        native: use the compiled kernels of :mod:`armposture.criteria.native` (Criterion
            I: the exported C function; Criterion II: the candidate evaluation) when a
            C compiler is available (None, the default), always (True) or never (False).
            The answers are the same (tested); a compiled Criterion I answer whose
            branch is not continuous with the last posture is recomputed in Python.
        sew: a :class:`~armposture.criteria.sew.StereographicSEW` (for example
            :func:`~armposture.criteria.sew.exo_ul7_sew`): each sample also carries the
            posture's stereographic SEW angle, whose singularity lies outside the
            workspace.

    Example:
        >>> import armposture
        >>> from armposture.criteria import SwivelStream
        >>> stream = SwivelStream(armposture.load_exo_ul7("right"))
        >>> out = stream.update(0.0, [0.1, 0.35, -0.2])
        >>> out.q.shape, out.moved
        ((7,), False)
    """

    def __init__(
        self,
        arm: Arm,
        criterion: str = "one",
        *,
        target: Any = None,
        height: float = DEFAULT_HEIGHT,
        initial_swivel: float | None = None,
        weight: float | None = None,
        filter: str = "butterworth",
        rate: float = 100.0,
        on_infeasible: str = "nearest",
        on_unreachable: str = "raise",
        elbow: str | None = None,
        native: bool | None = None,
        sew: Any = None,
    ) -> None:
        for name, value, choices in (("criterion", criterion, ("one", "two", "combined")),
                                     ("on_infeasible", on_infeasible, ("raise", "nearest")),
                                     ("on_unreachable", on_unreachable, ("raise", "nearest")),
                                     ("filter", filter, ("butterworth", "none"))):
            if not isinstance(value, str) or value not in choices:
                raise InputError(f"{name} must be one of {', '.join(map(repr, choices))}, "
                                 f"got {value!r}.", argument=name)
        check_arm(arm)
        rate = as_float(rate, "rate", low=0.0, low_open=True, unit="Hz")
        height = as_float(height, "height", low=0.0, low_open=True, unit="m")
        self.arm = arm
        self.criterion = criterion
        if elbow is None or (isinstance(elbow, str) and not elbow):
            elbow = load_criterion_one().elbow_choice
        self.elbow = elbow
        if not isinstance(self.elbow, str) or self.elbow not in ("away_from_target",
                                                                  "toward_target"):
            raise InputError("the stream supports elbow 'away_from_target' or 'toward_target', "
                             f"got {self.elbow!r}.", argument="elbow")
        g = arm.geometry
        self._g = g
        s = tuple(float(v) for v in g.chain.shoulder)
        t = mouth_target(height, arm.side) if target is None else as_array(target, "target",
                                                                            finite=False)
        if t.shape != (3,) or not np.all(np.isfinite(t)):
            raise ShapeError(f"target must be a finite vector of shape (3,), got {t!r}.",
                             argument="target")
        self._s = s
        self._m = tuple(s[i] + float(t[i]) for i in range(3))
        self.on_infeasible = on_infeasible
        self.on_unreachable = on_unreachable
        self.weight = load_combined().weight if weight is None else as_float(weight, "weight")
        if not 0.0 <= self.weight <= 1.0:
            raise InputError(f"weight must be in [0, 1], got {self.weight}.", argument="weight")
        self.initial_swivel = (None if initial_swivel is None
                               else as_float(initial_swivel, "initial_swivel", unit="rad"))
        self.sew = sew
        self._alt = _second_reference_arm(arm)
        self._c1 = None
        if criterion == "one" and native is not False:
            from .native import swivel_one

            self._c1 = swivel_one(arm, self._m, self.elbow)
        self._stepper = None
        self._sos = None
        if criterion != "one":
            from .criterion_two import GreedyStepper

            cfg = load_criterion_two()
            self._stepper = GreedyStepper(arm, cfg, native=native)
            if filter == "butterworth":
                from scipy.signal import butter, sosfilt_zi

                if not 0.0 < cfg.cutoff_hz < rate / 2:
                    raise InputError(f"cut-off {cfg.cutoff_hz} Hz is not below half the rate "
                                     f"{rate} Hz.", argument="rate")
                self._sos = butter(cfg.order, cfg.cutoff_hz / (rate / 2), output="sos")
                self._sos_t = tuple((float(r[0] / r[3]), float(r[1] / r[3]), float(r[2] / r[3]),
                                     float(r[4] / r[3]), float(r[5] / r[3])) for r in self._sos)
                self._zi_t = tuple((float(a), float(b)) for a, b in sosfilt_zi(self._sos))
        self._state = StreamState()

    @property
    def state(self) -> StreamState:
        """The stream's state (immutable; replaced by each successful update)."""
        return self._state

    def reset(self) -> None:
        """Forget the past: the next update starts a new movement."""
        self._state = StreamState()

    # ------------------------------------------------------------------ input
    def _check(self, time: Any, wrist: Any) -> tuple[float, tuple[float, float, float]]:
        t = as_float(time, "time", unit="s")
        if isinstance(wrist, np.ndarray):
            if wrist.shape != (3,):
                raise ShapeError(f"wrist must have shape (3,), got {wrist.shape}.",
                                 argument="wrist")
            w = wrist.tolist()
        else:
            try:
                w = list(wrist)
            except TypeError:
                raise ShapeError(f"wrist must be 3 numbers [m], got {wrist!r}.",
                                 argument="wrist") from None
            if len(w) != 3:
                raise ShapeError(f"wrist must have 3 coordinates, got {len(w)}.",
                                 argument="wrist")
        try:
            x, y, z = float(w[0]), float(w[1]), float(w[2])
        except (TypeError, ValueError):
            raise InputError(f"wrist must be 3 numbers [m], got {wrist!r}.",
                             argument="wrist") from None
        if not (math.isfinite(t) and math.isfinite(x) and math.isfinite(y)
                and math.isfinite(z)):
            raise NonFiniteError(f"time and wrist must be finite, got {t!r} s and "
                                 f"{[x, y, z]!r} m; drop the sample.", argument="wrist")
        last = self._state.time
        if last is not None and not t > last:
            raise TrajectoryError(
                f"time stamps must increase strictly: got {t!r} s after {last!r} s.",
                argument="time")
        return t, (x, y, z)

    def _reach(self, w, *, project: bool) -> tuple[tuple[float, float, float], bool, bool]:
        """The wrist inside the solvable shell: ``(wrist, moved, stretched)``."""
        s, g = self._s, self._g
        dx, dy, dz = w[0] - s[0], w[1] - s[1], w[2] - s[2]
        d = math.sqrt(dx * dx + dy * dy + dz * dz)
        l1, l2 = g.chain.upper_arm_length, g.chain.forearm_length
        outer = (l1 + l2) * (1.0 - STRETCH_MARGIN)
        inner = abs(l1 - l2) * (1.0 + STRETCH_MARGIN)
        if inner <= d <= outer:
            return w, False, False
        if not (g.reach_lower <= d <= g.reach_upper) and not project:
            raise unreachable(d, l1, l2)
        stretched = d > outer and d <= g.reach_upper
        if d == 0.0:
            dx, dy, dz, d = 0.0, 1.0, 0.0, 1.0
        r = (outer if d > outer else inner) / d
        return (s[0] + r * dx, s[1] + r * dy, s[2] + r * dz), True, stretched

    def _filtered(self, w, zi):
        """One step of the causal low-pass: ``(filtered wrist, new state)``.

        Second-order sections in transposed direct form II (the recursion of
        ``scipy.signal.sosfilt``), in Python floats; the state is a tuple of floats
        per coordinate and section, started at the first sample's steady state
        (``scipy.signal.sosfilt_zi``).
        """
        if self._sos is None:
            return w, None
        sos = self._sos_t
        if zi is None:
            zi = tuple(tuple((a * w[c], b * w[c]) for a, b in self._zi_t) for c in range(3))
        out, new = [], []
        for c in range(3):
            x = w[c]
            zc = []
            for (b0, b1, b2, a1, a2), (z0, z1) in zip(sos, zi[c], strict=True):
                y = b0 * x + z0
                zc.append((b1 * x - a1 * y + z1, b2 * x - a2 * y))
                x = y
            out.append(x)
            new.append(tuple(zc))
        return tuple(out), tuple(new)

    # ------------------------------------------------------------------ pieces
    def _setup(self, w) -> Any:
        """The IK's wrist set-up, or None where the swivel angle is undefined."""
        try:
            ws = K.wrist_setup(FAST_SCALAR, self._g.chain, self._g.reference, w[0], w[1], w[2])
        except ZeroDivisionError:
            return None
        return ws if ws.frame.u_norm > GEOMETRY_TOLERANCE else None

    def _criterion_one(self, w, ws) -> float | None:
        """Criterion I's angle (eq 99), or None where it is undefined (``ws``: the set-up)."""
        if ws is None:
            return None
        m = self._m
        cf = closed_form_kernel(FAST_SCALAR, ws.frame, w[0], w[1], w[2], m[0], m[1], m[2],
                                -1.0 if self.elbow == "toward_target" else 1.0)
        s = self._s
        scale = max(abs(w[0] - s[0]), abs(w[1] - s[1]), abs(w[2] - s[2]), 1e-3)
        if not math.hypot(cf.fu, cf.fv) > TARGET_TOLERANCE * scale:
            return None
        return cf.phi

    def _branch(self, w, ws, phi: float, previous) -> list[float] | None:
        """Joints 1-4 of the branch continuous with ``previous`` at ``phi``, or None.

        The fast path of an update: the kernels of :meth:`Arm.inverse` on one branch
        (the elbow root and shoulder root closest to the previous posture); None when
        that posture is outside the limits, the wrist degenerate, or no previous.
        """
        if previous is None:
            return None
        g = self._g
        ch = g.chain
        if ws is None:
            return None
        try:
            elbow = K.elbow_point(FAST_SCALAR, ch, ws, math.cos(phi), math.sin(phi))
            r1 = K.elbow_angle(ch, ws.half, 1.0)
            r2 = K.elbow_angle(ch, ws.half, -1.0)
            p4 = previous[3]
            q4 = r1 if (abs(math.remainder(r1 - p4, TWO_PI))
                        <= abs(math.remainder(r2 - p4, TWO_PI))) else r2
            _, _, st, rc, rt = K.shoulder_setup(FAST_SCALAR, ch, q4, w[0], w[1], w[2], elbow)
            q4 = K.wrap_into(FAST_SCALAR, q4, g.lower[3], g.upper[3])
            if not st > 1e-7:
                return None
            lo, hi = g.lower, g.upper
            best, best_d = None, math.inf
            for t1, t2, t3, g2, _ in K.euler3_pair(FAST_SCALAR, ch.shoulder_euler, rc, rt):
                if g2 < -1e-9:
                    return None
                q = [K.wrap_into(FAST_SCALAR, t1, lo[0], hi[0]),
                     K.wrap_into(FAST_SCALAR, t2, lo[1], hi[1]),
                     K.wrap_into(FAST_SCALAR, t3, lo[2], hi[2]), q4]
                dist = (abs(math.remainder(q[0] - previous[0], TWO_PI))
                        + abs(math.remainder(q[1] - previous[1], TWO_PI))
                        + abs(math.remainder(q[2] - previous[2], TWO_PI)))
                if dist < best_d:
                    best, best_d = q, dist
        except (ZeroDivisionError, ValueError):
            return None
        if best is None or not all(lo[j] - LIMIT_TOLERANCE <= best[j] <= hi[j] + LIMIT_TOLERANCE
                                   for j in range(4)):
            return None
        return best

    def _full(self, q4) -> np.ndarray:
        q = np.zeros(self.arm.nq)
        q[:4] = q4[:4]
        return q

    def _posture(self, w, ws, phi: float, previous) -> tuple[float, np.ndarray, bool]:
        """The posture at the feasible angle nearest ``phi``: ``(phi, q, moved)``."""
        q4 = self._branch(w, ws, phi, previous)
        if q4 is not None:
            return phi, self._full(q4), False
        prev = None if previous is None else np.asarray(previous, float)
        got = nearest_feasible(self.arm, np.array(w), phi, prev)
        return float(got.swivel), np.asarray(got.q, float), bool(got.moved)

    def _singular_posture(self, w, previous) -> tuple[np.ndarray, bool]:
        """A posture at a singular wrist, the elbow kept where it was: ``(q, moved)``."""
        arm = self._alt
        if previous is not None:
            elbow = np.asarray(self.arm.joint_centres(np.asarray(previous, float))[1], float)
            phi_d, degenerate = swivel_angle(self._s, elbow, w, arm.reference,
                                             return_degenerate=True)
            phi = 0.0 if bool(degenerate) else float(phi_d)
        else:
            phi = 0.0
        prev = None if previous is None else np.asarray(previous, float)
        got = nearest_feasible(arm, np.array(w), phi, prev)
        return np.asarray(got.q, float), bool(got.moved)

    def _answer(self, w, ws, phi: float | None, previous, last_swivel):
        """``(swivel, q, moved, singular)`` for the requested angle (None: undefined).

        Where the swivel angle is undefined (the shoulder-wrist axis along the
        reference) the elbow is kept where it was; where only ``phi`` is undefined
        (Criterion I with the mouth on the shoulder-wrist line) the last angle is held.
        """
        held = last_swivel if last_swivel is not None else 0.0
        if ws is None:
            q, moved = self._singular_posture(w, previous)
            return held, q, moved, True
        if phi is None:
            return (*self._posture(w, ws, held, previous), True)
        return (*self._posture(w, ws, phi, previous), False)

    # ------------------------------------------------------------------ update
    def update(self, time: float, wrist: Any) -> StreamSample:
        """Feed one sample; returns the swivel angle and the joint angles.

        Args:
            time: time stamp [s], strictly greater than the previous one.
            wrist: wrist centre ``(3,)`` [m], base frame.

        Returns:
            A :class:`StreamSample`.

        Raises:
            ShapeError, InputError: not three numbers.
            NonFiniteError: NaN or inf in the sample.
            TrajectoryError: the time does not increase.
            UnreachableError: the wrist out of reach (``on_unreachable="raise"``).
            JointLimitError: no swivel angle has a posture inside the joint limits at
                this wrist, or ``on_infeasible="raise"`` and the angle would be moved.

        On any of them the stream is left exactly as it was.
        """
        t, w = self._check(time, wrist)
        st = self._state
        w, wrist_moved, stretched = self._reach(w, project=self.on_unreachable == "nearest")
        stepper = self._stepper  # None exactly for Criterion I (no dynamics)
        if stepper is None:
            if self._c1 is not None:
                code, phi, q4 = self._c1(w)
                prev = st.q
                if (code == 0 or (code == 1 and self.on_infeasible == "nearest")) and (
                        prev is None or _continuous(q4, prev)):
                    q = self._full(q4)
                    psi = self._sew(q, w)
                    self._state = StreamState(t, phi, tuple(q.tolist()), None, None)
                    return StreamSample(t, phi, q, code == 1, np.array(w), stretched,
                                        wrist_moved, psi)
            ws = self._setup(w)
            phi, q, moved, singular = self._answer(w, ws, self._criterion_one(w, ws), st.q,
                                                   st.swivel)
            self._reject_moved(moved, w)
            psi = self._sew(q, w)
            self._state = StreamState(t, phi, tuple(q.tolist()), None, None)
            return StreamSample(t, phi, q, moved, np.array(w), singular or stretched,
                                wrist_moved, psi)
        wf, zi = self._filtered(w, st.zi)
        if zi is None:
            return self._update_dynamic(stepper, t, w, None, wrist_moved, stretched)
        wf, projected, s2 = self._reach(wf, project=True)
        wrist_moved, stretched = wrist_moved or projected, stretched or s2
        for k in range(5):
            # no posture at the filtered wrist (an empty feasible set, or the filter
            # passing the shoulder inside the inner shell): toward the raw sample
            x, s3 = wf, False
            if k > 0:
                f = 0.25 * k
                x, _, s3 = self._reach((wf[0] + f * (w[0] - wf[0]), wf[1] + f * (w[1] - wf[1]),
                                        wf[2] + f * (w[2] - wf[2])), project=True)
            try:
                return self._update_dynamic(stepper, t, x, zi, wrist_moved or k > 0,
                                            stretched or s3)
            except (JointLimitError, UnreachableError, SingularConfigurationError):
                if k == 4:
                    raise
        raise AssertionError("not reached")  # pragma: no cover

    def _sew(self, q: np.ndarray, w) -> float | None:
        """The stereographic SEW angle of the posture, or None.

        None without a :class:`StereographicSEW`, or where it is undefined (the elbow
        on the shoulder-wrist line, the wrist on its half-line).
        """
        if self.sew is None:
            return None
        elbow = np.asarray(self.arm.joint_centres(q)[1], float)
        try:
            return float(self.sew.angle(self._s, elbow, w))
        except SingularConfigurationError:
            return None

    def _reject_moved(self, moved: bool, w) -> None:
        if moved and self.on_infeasible == "raise":
            raise JointLimitError(
                f"the criterion's swivel angle has no posture inside the joint limits at wrist "
                f"{list(w)} (on_infeasible='raise'; 'nearest' gives the nearest feasible one).",
                argument="wrist")

    def _update_dynamic(self, stepper: GreedyStepper, t, wf, zi, wrist_moved,
                        stretched) -> StreamSample:
        st = self._state
        ws = self._setup(wf)
        phi1 = self._criterion_one(wf, ws)
        singular = stretched
        moved = False
        two: tuple[float, float | None, tuple, tuple, tuple]
        if st.two is None:
            start = self.initial_swivel if self.initial_swivel is not None else phi1
            phi_two, q, moved, sing = self._answer(wf, ws, start, st.q, st.swivel)
            singular = singular or sing
            zero = (0.0, 0.0, 0.0, 0.0)
            tau0 = tuple(stepper.torques(q[:4], zero, zero).tolist())
            two = (float(phi_two), None, tuple(q[:4].tolist()), zero, tau0)
        else:
            phi_prev, phi_before, q_prev, qd_prev, tau_prev = st.two
            dt = t - st.time
            q_prev_a, qd_prev_a = np.array(q_prev), np.array(qd_prev)
            if ws is not None:
                phi_two, _, q4, qd, _, tau = stepper.step(
                    np.array(wf), phi_prev, q_prev_a, qd_prev_a, np.array(tau_prev), dt, 0,
                    phi_before)
            else:  # the swivel angle is undefined: keep the elbow, hold the angle
                q_s, moved = self._singular_posture(wf, self._full(q_prev_a))
                q4 = q_s[:4]
                qd = (q4 - q_prev_a) / dt
                tau = stepper.torques(q4, qd, (qd - qd_prev_a) / dt)
                phi_two, singular = phi_prev, True
            q4 = stepper.wrap_into_limits(np.asarray(q4, float))
            two = (float(phi_two), phi_prev, tuple(q4.tolist()),
                   tuple(np.asarray(qd).tolist()), tuple(np.asarray(tau).tolist()))
            q = self._full(np.asarray(q4))
        phi = two[0]
        if self.criterion == "combined":
            if phi1 is None:
                phi1, singular = (st.swivel if st.swivel is not None else phi), True
            c = wrap_angle_closed_below(phi1 + (1.0 - self.weight)
                                        * wrap_angle_closed_below(phi - phi1))
            phi, q, moved_c, sing = self._answer(wf, ws, c, tuple(q.tolist()), st.swivel)
            moved, singular = moved or moved_c, singular or sing
        self._reject_moved(moved, wf)
        psi = self._sew(q, wf)
        self._state = StreamState(t, phi, tuple(q.tolist()), two, zi)
        return StreamSample(t, phi, q, moved, np.array(wf), singular, wrist_moved, psi)


#: Largest joint-space step [rad] (sum over joints 1-4) accepted from the compiled
#: Criterion I as continuous with the last posture (else the Python path decides).
CONTINUITY = 0.5


def _continuous(q4, previous) -> bool:
    return (abs(math.remainder(q4[0] - previous[0], TWO_PI))
            + abs(math.remainder(q4[1] - previous[1], TWO_PI))
            + abs(math.remainder(q4[2] - previous[2], TWO_PI))
            + abs(math.remainder(q4[3] - previous[3], TWO_PI))) < CONTINUITY


def _second_reference_arm(arm: Arm) -> Arm:
    """The same arm with a swivel reference orthogonal to its own (for singular wrists)."""
    a = np.asarray(arm.geometry.reference, float)
    trial = np.eye(3)[int(np.argmin(np.abs(a)))]
    b = trial - np.dot(trial, a) * a
    b = b / np.linalg.norm(b)
    names: dict[str, Any] = dict(arm.geometry.frame_names)  # the three set; hand may be None
    return Arm(arm.model, shoulder_frame=names["shoulder"], elbow_frame=names["elbow"],
               wrist_frame=names["wrist"], hand_frame=names.get("hand"), reference=b,
               side=arm.side)

