"""The exact set of swivel angles that the joint limits allow, as intervals.

After Shimizu, Kakuya, Yoon, Kitagaki and Kosuge (2008, "Analytical inverse
kinematic computation for 7-DOF redundant manipulators with joint limits and its
application to redundancy resolution", IEEE T-RO 24(5)): for a fixed wrist position
the elbow angle does not depend on the swivel angle, and the shoulder rotation is
``R(phi) = Rot(n, phi) R(0)``, so every joint reaches a limit where a trigonometric
equation ``A cos(phi) + B sin(phi) + C = 0`` holds:

* the middle shoulder (wrist) joint, ``t2 = lambda``:
  ``a . R c = (a.c) cos(lambda) + a.(b x c) sin(lambda) + (a.b)(b.c)(1 - cos(lambda))``;
* the first one, ``t1 = lambda``: ``(-b . R c) cos(lambda) - ((a x b) . R c) sin(lambda) = 0``;
* the last one, by the reversed chain: ``(-b . R^T a) cos(lambda) + ((c x b) . R^T a)
  sin(lambda) = 0``;

with ``a, b, c`` the three axes (consecutive axes orthogonal, as in the EXO-UL7 and
the human arm). Each has at most two roots in closed form. The roots of every joint
and limit, and the gimbal-lock points where the branches meet, cut the circle into
arcs on which feasibility cannot change; one evaluation of the inverse kinematics
inside each arc decides it. The interval ends are therefore exact roots (to
rounding), not samples. A feasible set that touches a limit at a single point
(tangency) is returned without that point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from .._validation import as_float, as_vectors
from ..exceptions import (
    JointLimitError,
    ModelError,
    ShapeError,
    SingularConfigurationError,
    UnreachableError,
)
from . import _ik_kernel as K
from .angles import wrap_angle
from .geometry import ArmKinematics, as_hand_rotation, check_arm
from .swivel import SCALAR

__all__ = [
    "FeasiblePosture",
    "SwivelSet",
    "feasible_swivel",
    "feasible_swivels",
    "nearest_feasible",
]


@dataclass(frozen=True)
class SwivelSet:
    """A union of closed swivel-angle intervals inside ``[-pi, pi]``.

    An interval that wraps through ``pi`` is stored as two pieces, ``[a, pi]`` and
    ``[-pi, b]``.

    Attributes:
        intervals: shape ``(k, 2)`` [rad], sorted, disjoint; ``k = 0`` when no swivel
            angle respects the limits.
    """

    intervals: np.ndarray

    @property
    def empty(self) -> bool:
        """Whether no swivel angle is feasible."""
        return len(self.intervals) == 0

    @property
    def measure(self) -> float:
        """Total length of the set [rad]."""
        return float(np.sum(self.intervals[:, 1] - self.intervals[:, 0])) if len(
            self.intervals) else 0.0

    def contains(self, swivel: Any, tolerance: float = 1e-12) -> np.ndarray:
        """Whether each angle (shape ``(...)``, [rad], any range) is in the set."""
        phi = wrap_angle(np.asarray(swivel, float))
        inside = np.zeros(phi.shape, bool)
        for lo, hi in self.intervals:
            inside |= (phi >= lo - tolerance) & (phi <= hi + tolerance)
        return inside

    def nearest(self, swivel: float) -> float:
        """The feasible angle closest (on the circle) to ``swivel`` [rad].

        Raises:
            UnreachableError: the set is empty.
        """
        if self.empty:
            raise UnreachableError(
                "no swivel angle respects the joint limits at this wrist position.")
        phi = wrap_angle(float(swivel))
        if bool(self.contains(phi)):
            return phi
        ends = self.intervals.reshape(-1)
        dist = np.abs(wrap_angle(ends - phi))
        return float(ends[int(np.argmin(dist))])

    def interval_of(self, swivel: float, tolerance: float = 1e-12) -> tuple[float, float]:
        """The interval ``(lo, hi)`` [rad] that holds ``swivel`` (wrapped).

        Raises:
            InputError: ``swivel`` is not in the set.
        """
        phi = wrap_angle(float(swivel))
        for lo, hi in self.intervals:
            if lo - tolerance <= phi <= hi + tolerance:
                return float(lo), float(hi)
        from ..exceptions import InputError

        raise InputError(f"swivel {phi!r} rad is not in {self!r}.", argument="swivel")

    def __repr__(self) -> str:
        parts = ", ".join(f"[{math.degrees(a):.2f}, {math.degrees(b):.2f}]"
                          for a, b in self.intervals)
        return f"SwivelSet(deg: {parts or 'empty'})"


def _roots(a: float, b: float, c: float) -> list[float]:
    """Roots in ``(-pi, pi]`` of ``a cos(phi) + b sin(phi) + c = 0``."""
    rho = math.hypot(a, b)
    if rho <= 1e-15 or abs(c) > rho:
        return []
    base = math.atan2(b, a)
    half = math.acos(max(-1.0, min(1.0, -c / rho)))  # |c| <= rho checked above
    return [math.remainder(base + half, 2 * math.pi), math.remainder(base - half, 2 * math.pi)]


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product of two 3-vectors (``np.cross`` costs ~10 us on tiny arrays)."""
    return np.array(K.cross((float(a[0]), float(a[1]), float(a[2])),
                            (float(b[0]), float(b[1]), float(b[2]))))


def _rot_coefficients(n: np.ndarray, y: np.ndarray, sign: float) -> np.ndarray:
    """Coefficients ``(cos, sin, 1)`` of ``Rot(n, sign*phi) y``, shape (3, 3)."""
    ny = float(np.dot(n, y))
    return np.stack([y - n * ny, sign * _cross(n, y), n * ny])


def _chain_equations(axes, lims, ell_c: np.ndarray, ell_a: np.ndarray):
    """Boundary equations of one three-axis chain.

    ``ell_c`` (3, 3): coefficient vectors of ``R c`` in ``(cos phi, sin phi, 1)``;
    ``ell_a``: those of ``R^T a``. Returns a list of ``(A, B, C)``.
    """
    a, b, c = (np.asarray(v) for v in axes)
    out = []
    axb = _cross(a, b)
    cxb = _cross(c, b)
    bxc = _cross(b, c)
    rc_a = ell_c @ a  # a . R c
    rc_b = ell_c @ b
    rc_axb = ell_c @ axb
    ra_b = ell_a @ b
    ra_cxb = ell_a @ cxb
    for j, (lo, hi) in enumerate(lims):
        if hi - lo >= 2 * math.pi:
            continue
        for lam in (lo, hi):
            cl, sl = math.cos(lam), math.sin(lam)
            if j == 0:
                out.append(-rc_b * cl - rc_axb * sl)
            elif j == 1:
                k = (np.dot(a, c) * cl + np.dot(a, bxc) * sl
                     + np.dot(a, b) * np.dot(b, c) * (1 - cl))
                out.append(rc_a - np.array([0.0, 0.0, k]))
            else:
                out.append(-ra_b * cl + ra_cxb * sl)
    # gimbal locks, where the two branches meet: a . R c = +-1
    out.append(rc_a - np.array([0.0, 0.0, 1.0]))
    out.append(rc_a + np.array([0.0, 0.0, 1.0]))
    return out


def _check_structure(arm: ArmKinematics) -> None:
    ax = arm.geometry.chain.axes
    pairs = [(0, 1), (1, 2)] + ([(4, 5), (5, 6)] if len(ax) == 7 else [])
    for i, j in pairs:
        if abs(float(np.dot(ax[i], ax[j]))) > 1e-9:
            raise ModelError(
                f"the exact feasible swivel set needs consecutive orthogonal joint axes; "
                f"axes {i + 1} and {j + 1} have cos = {float(np.dot(ax[i], ax[j])):.3g}."
            )


def _one(arm: ArmKinematics, wrist: np.ndarray, hand: np.ndarray | None) -> SwivelSet:
    g = arm.geometry
    ch = g.chain
    # validates reach and degeneracy with the library's errors (phi = 0 is generic)
    arm.inverse_all(wrist, 0.0, hand)
    wx, wy, wz = (float(v) for v in wrist)
    ws = K.wrist_setup(SCALAR, ch, g.reference, wx, wy, wz)
    f = ws.frame
    n = np.array([f.nx, f.ny, f.nz], float)
    elbow0 = K.elbow_point(SCALAR, ch, ws, 1.0, 0.0)
    lims = list(zip(g.lower, g.upper, strict=True))
    cuts: list[float] = [-math.pi, math.pi]
    for se in (1.0, -1.0):
        q4 = K.elbow_angle(ch, ws.half, se)
        e, fr, _ = K.shoulder_frames(SCALAR, ch, q4, wx, wy, wz, *elbow0)
        e_m = np.array(e, float)  # rows e1, e2, e3
        f_m = np.array(fr, float)
        r0 = f_m.T @ e_m  # R(0) = sum f_i e_i^T
        w = [np.array(v) for v in ch.axes]
        ell_c = _rot_coefficients(n, r0 @ w[2], 1.0)
        # R^T a = R0^T Rot(n, -phi) a: coefficient rows mapped by R0^T
        ell_a = _rot_coefficients(n, w[0], -1.0) @ r0
        eqs = _chain_equations(w[:3], lims[:3], ell_c, ell_a)
        if hand is not None:
            h = np.asarray(hand, float) @ np.asarray(g.hand_rotation0, float).T
            e4 = _rodrigues(w[3], q4)
            m = r0 @ e4
            # Rw = E4^T R(phi)^T H ;  Rw w7 = E4^T R0^T Rot(n,-phi) H w7
            ell_c_w = _rot_coefficients(n, h @ w[6], -1.0) @ m
            # Rw^T w5 = H^T Rot(n, phi) R0 E4 w5
            ell_a_w = _rot_coefficients(n, m @ w[4], 1.0) @ h
            eqs += _chain_equations(w[4:7], lims[4:7], ell_c_w, ell_a_w)
        for A, B, C in eqs:
            cuts += _roots(float(A), float(B), float(C))
    cuts_arr = np.unique(np.array(cuts))
    mids = 0.5 * (cuts_arr[:-1] + cuts_arr[1:])
    keep = (cuts_arr[1:] - cuts_arr[:-1]) > 1e-12
    cuts_lo, cuts_hi, mids = cuts_arr[:-1][keep], cuts_arr[1:][keep], mids[keep]
    sol = arm.inverse_all(np.broadcast_to(wrist, mids.shape + (3,)), mids,
                          None if hand is None else np.broadcast_to(hand, mids.shape + (3, 3)))
    ok = np.any(sol.within_limits, axis=-1)
    intervals: list[list[float]] = []
    for lo, hi, good in zip(cuts_lo, cuts_hi, ok, strict=True):
        if not good:
            continue
        if intervals and abs(intervals[-1][1] - lo) <= 1e-12:
            intervals[-1][1] = float(hi)
        else:
            intervals.append([float(lo), float(hi)])
    return SwivelSet(np.array(intervals, float).reshape(-1, 2))


def _rodrigues(w: np.ndarray, angle: float) -> np.ndarray:
    k = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


def feasible_swivel(arm: ArmKinematics, wrist: Any, hand_rotation: Any = None) -> SwivelSet:
    """The swivel angles at which some inverse-kinematics branch respects the limits.

    Args:
        arm: the arm.
        wrist: one wrist centre, shape ``(3,)`` [m], base frame (several: see
            :func:`feasible_swivels`).
        hand_rotation: optional hand rotation, shape ``(3, 3)``; without it only the
            shoulder and elbow joints are constrained.

    Returns:
        The :class:`SwivelSet`.

    Raises:
        ShapeError: ``wrist`` is not one point (use :func:`feasible_swivels`).
        UnreachableError, SingularConfigurationError: see :meth:`Arm.inverse_all`.
        ModelError: the arm's consecutive axes are not orthogonal.

    Example:
        >>> import armposture
        >>> arm = armposture.load_exo_ul7("right")
        >>> feasible = arm.feasible_swivel([0.2, 0.3, -0.2])
        >>> bool(feasible.contains(-0.5))
        True
    """
    check_arm(arm)
    _check_structure(arm)
    w = as_vectors(wrist, "wrist")
    if w.shape != (3,):
        raise ShapeError(
            f"wrist must be one point of shape (3,), got shape {w.shape}; for several "
            "wrists call feasible_swivels (Arm.feasible_swivels), which returns a list.",
            argument="wrist")
    h = as_hand_rotation(hand_rotation, arm.geometry.has_hand)
    if h is not None and h.shape != (3, 3):
        raise ShapeError(f"hand_rotation must have shape (3, 3) for one wrist, got {h.shape}.",
                         argument="hand_rotation")
    return _one(arm, w, h)


def feasible_swivels(arm: ArmKinematics, wrists: Any,
                     hand_rotation: Any = None) -> list[SwivelSet]:
    """:func:`feasible_swivel` of each wrist of a batch.

    Args:
        arm: the arm.
        wrists: wrist centres, shape ``(..., 3)`` [m], base frame.
        hand_rotation: optional hand rotations, broadcast to ``(..., 3, 3)``.

    Returns:
        One :class:`SwivelSet` per wrist, in the order of the flattened batch.

    Raises:
        UnreachableError, SingularConfigurationError: the first bad wrist (``index``
            is its position in the flattened batch).
    """
    check_arm(arm)
    _check_structure(arm)
    w = as_vectors(wrists, "wrists")
    h = as_hand_rotation(hand_rotation, arm.geometry.has_hand)
    flat = w.reshape(-1, 3)
    hs = None if h is None else np.broadcast_to(h, w.shape[:-1] + (3, 3)).reshape(-1, 3, 3)
    out = []
    for i in range(len(flat)):
        try:
            out.append(_one(arm, flat[i], None if hs is None else hs[i]))
        except (UnreachableError, SingularConfigurationError) as exc:
            exc.index = i
            raise
    return out


class FeasiblePosture(NamedTuple):
    """What :func:`nearest_feasible` returns.

    Attributes:
        swivel: the swivel angle used [rad]: the requested one (as given) when a
            branch is inside the limits there, else the nearest feasible angle, in
            ``[-pi, pi]``.
        q: the joint angles at that angle, inside the limits, shape ``(nq,)`` [rad]
            (the wrist joints 0 without a hand rotation).
        moved: whether the angle was moved from the requested one.
    """

    swivel: float
    q: np.ndarray
    moved: bool


#: Steps [rad] by which a boundary angle is moved into its interval when rounding
#: at the exact root leaves every branch a hair outside a limit.
_INWARD_STEPS = (0.0, 1e-12, 1e-10, 1e-9, 1e-8)


def nearest_feasible(arm: ArmKinematics, wrist: Any, swivel: float, previous: Any = None,
                     hand_rotation: Any = None) -> FeasiblePosture:
    """The posture inside the joint limits at the feasible swivel angle nearest ``swivel``.

    Exact and over every IK branch: when no branch is inside the limits at
    ``swivel``, the answer is the end of the exact feasible set
    (:func:`feasible_swivel`) nearest on the circle, and the posture there is the
    branch inside the limits closest to ``previous`` (the default branch of
    :meth:`~armposture.kinematics.arm.Arm.inverse` without it).

    Args:
        arm: the arm.
        wrist: wrist centre, shape ``(3,)`` [m], base frame.
        swivel: the requested swivel angle [rad].
        previous: optional joint angles ``(nq,)`` [rad] to stay close to (the last
            posture of a stream): picks the branch.
        hand_rotation: optional hand rotation ``(3, 3)`` (7-joint arms).

    Returns:
        A :class:`FeasiblePosture` ``(swivel, q, moved)``.

    Raises:
        JointLimitError: no swivel angle has a posture inside the limits
            (``index=()``, ``argument="wrist"``).
        UnreachableError, SingularConfigurationError: see
            :meth:`~armposture.kinematics.arm.Arm.inverse_all`.
        InputError: ``arm`` is not an arm, ``swivel`` not one real number.
    """
    check_arm(arm)
    phi = swivel if type(swivel) is float else as_float(swivel, "swivel", unit="rad")
    try:
        q = arm.inverse(wrist, phi, hand_rotation, q_reference=previous)
        return FeasiblePosture(phi, q, False)
    except JointLimitError:
        pass
    w = as_vectors(wrist, "wrist")
    if w.shape != (3,):
        raise ShapeError(f"wrist must have shape (3,), got {w.shape}.", argument="wrist")
    feasible = feasible_swivel(arm, w, hand_rotation)
    if feasible.empty:
        raise JointLimitError(
            f"no swivel angle has a posture inside the joint limits at wrist {w.tolist()}: "
            "the exact feasible set is empty; move the wrist.", index=(), argument="wrist")
    edge = feasible.nearest(phi)
    lo, hi = feasible.interval_of(edge)
    # Step inward from the interval's end until the limit check (with its rounding
    # tolerance) accepts the posture; the last step's error is the answer otherwise.
    *first_steps, last_step = _INWARD_STEPS
    for step in first_steps:
        try:
            return _inward_posture(arm, w, edge, lo, hi, step, hand_rotation, previous)
        except JointLimitError:
            continue
    return _inward_posture(arm, w, edge, lo, hi, last_step, hand_rotation, previous)


def _inward_posture(arm: ArmKinematics, w: np.ndarray, edge: float, lo: float, hi: float,
                    step: float, hand_rotation: Any, previous: Any) -> FeasiblePosture:
    """The posture ``step`` [rad] inside the feasible interval ``[lo, hi]`` from ``edge``."""
    target = min(max(edge, lo + step), hi - step) if hi - lo > 2 * step else 0.5 * (lo + hi)
    q = arm.inverse(w, target, hand_rotation, q_reference=previous)
    return FeasiblePosture(float(target), q, True)
