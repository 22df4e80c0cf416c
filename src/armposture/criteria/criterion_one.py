"""Criterion I: the swivel angle that points the manipulability ellipsoid at the mouth.

Paper 004, section 3.1 (after Kim, Miller and Rosen 2011). For a wrist position
``W`` the elbow may sit anywhere on its circle about ``n = (W - S)/||W - S||``. The
criterion picks the swivel angle that maximises the projection of the major axis
``u1`` of the wrist's manipulability ellipsoid on the direction ``P_m - W`` toward a
virtual target ``P_m`` at the mouth (eq 98). For an arm whose shoulder turns freely
about three orthonormal axes (Lemma 1, eqs 74-97) the triangle shoulder-elbow-wrist
has the same shape for every swivel angle, ``u1`` lies in that triangle's plane, and
the maximum is reached when the plane contains ``P_m``: a closed form (eq 99).

Closed form, as written here (two departures from the printed eq 99):

* ``f = W - P_m`` and ``f'`` its part orthogonal to ``n``. The elbow direction
  ``E - C`` is parallel to ``f'``, so ``phi = atan2(f' . v, f' . u)`` with
  ``v = n x u`` (section 2.3). The printed ``atan2(n . (f' x u), f' . u)`` equals
  ``atan2(-f' . v, f' . u)``: the same angle mirrored about ``u`` (wrong sign for
  ``v = n x u``). Tested against the brute force and against the geometry.
* The plane through ``S``, ``W`` and ``P_m`` holds **two** elbow positions: along
  ``f'`` (on the far side of the shoulder-wrist axis from the target,
  ``"away_from_target"``) and its mirror (``"toward_target"``, ``phi + pi``). Eqs
  95-97 fix the slope of ``u1`` in the triangle's plane but not its sign (``x1``
  is free in eq 95). Here ``u1`` is oriented so that its component orthogonal to
  ``n`` points away from the elbow (``x2 > 0`` in the frame of Fig 5a, whose y
  axis points away from the elbow when the paper's angle is in (0, 90 deg)).
  Wherever the angle at the wrist between ``S - W`` and ``E - W`` is acute
  (``||W - S||^2 > L1^2 - L2^2``, every posture inside the EXO-UL7 elbow limit)
  this is also ``u1 . n < 0``: the hand retracting toward the body, the
  hypothesis of the section. With it the signed projection of eq 98 is largest
  exactly at the elbow along ``f'``, which is what eq 99 returns; this is the
  default. With the absolute value ``|u1 . (P_m - W)|`` (``"max_abs_projection"``)
  the mirror elbow wins exactly when ``(P_m - W) . n > 0`` (in the acute case): the
  wrist inside the sphere whose diameter is the shoulder-mouth segment, about 2 %
  of the reachable positions (measured by
  ``experiments/criteria_mirror_fraction.py`` and a test). The choice is the
  ``elbow`` argument; the parameter file's default is ``"away_from_target"``.

The brute force :func:`criterion_one_brute_force` evaluates eq 98 on a grid of
swivel angles with the ellipsoid from the Jacobian that Pinocchio computes on the
arm model, so the closed form is checked against the real kinematic chain.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from .._validation import as_broadcast_vectors, as_float, as_vectors
from ..exceptions import InputError, ShapeError, SingularConfigurationError, UnreachableError
from ..kinematics.geometry import check_arm
from ..kinematics.manipulability import (
    frame_jacobian_and_position,
    manipulability,
    position_jacobian_kernel,
)
from ..kinematics.reach import check_reach_kernel, first_index
from ..kinematics.swivel import (
    BATCH,
    DEFAULT_REFERENCE,
    SCALAR,
    SwivelFrame,
    check_frame,
    frame_kernel,
    swivel_frame,
    unit_reference,
)
from .config import ELBOW_CHOICES, JACOBIAN_CHOICES, load_criterion_one

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = [
    "criterion_one",
    "criterion_one_scalar",
    "criterion_one_brute_force",
    "manipulability_projection",
    "BruteForceResult",
    "ClosedForm",
    "closed_form_kernel",
]

#: Relative tolerance below which the target is taken to lie on the shoulder-wrist axis.
TARGET_TOLERANCE = 1e-9


def _check_elbow(elbow: str) -> str:
    if not isinstance(elbow, str) or elbow not in ELBOW_CHOICES:
        raise InputError(f"elbow must be one of {', '.join(ELBOW_CHOICES)}, got {elbow!r}.")
    return elbow


def criterion_one(
    shoulder: Any,
    wrist: Any,
    target: Any,
    reference: Any = DEFAULT_REFERENCE,
    *,
    elbow: str = "away_from_target",
    upper_arm_length: float | None = None,
    forearm_length: float | None = None,
) -> np.ndarray:
    """Criterion I swivel angle in closed form (eq 99 written with ``v = n x u``).

    Args:
        shoulder: shoulder centre ``S``, shape ``(..., 3)`` [m].
        wrist: wrist centre ``W``, shape ``(..., 3)`` [m].
        target: virtual target ``P_m`` (the mouth), shape ``(..., 3)`` [m], in the
            same frame; the three broadcast together.
        reference: swivel reference vector ``a``, shape ``(3,)``.
        elbow: which elbow in the plane through the target (module docstring):
            ``"away_from_target"`` (eq 99), ``"toward_target"`` or
            ``"max_abs_projection"``.
        upper_arm_length: ``L1`` [m]; with ``forearm_length``, wrists outside the
            reachable shell ``[|L1 - L2|, L1 + L2]`` raise. Without them no reach
            check is made (the formula needs no segment lengths), and
            ``"max_abs_projection"`` assumes an acute angle at the wrist
            (``||W - S||^2 > L1^2 - L2^2``).
        forearm_length: ``L2`` [m].

    Returns:
        Swivel angle [rad] in ``(-pi, pi]``, shape ``(...)``.

    Raises:
        SingularConfigurationError: the target at the wrist or on the line through
            shoulder and wrist (every plane through that line contains it), the
            wrist at the shoulder, or ``n`` parallel to the reference.
        UnreachableError: a wrist out of reach (only when lengths are given).
        ShapeError, NonFiniteError, InputError: malformed input.

    Example:
        >>> import numpy as np
        >>> from armposture.criteria import criterion_one
        >>> # right arm reaching forward, mouth up and to the left: the elbow drops
        >>> # and swings out to the right, a negative swivel angle
        >>> round(float(criterion_one([0, 0, 0], [0, 0.4, -0.1], [-0.23, 0.08, 0.13])), 4)
        -1.0067
    """
    elbow = _check_elbow(elbow)
    s, w, m = as_broadcast_vectors(shoulder=shoulder, wrist=wrist, target=target)
    ax, ay, az = unit_reference(reference)
    with np.errstate(invalid="ignore", divide="ignore"):  # degenerate frames raise below
        f = frame_kernel(BATCH, s[..., 0], s[..., 1], s[..., 2], w[..., 0], w[..., 1],
                         w[..., 2], ax, ay, az)
    scale = max(float(np.max(np.abs(w - s))) if w.size else 1.0, 1e-3)
    check_frame(f, scale, 1e-9)
    if upper_arm_length is not None or forearm_length is not None:
        _check_reach(f.d, upper_arm_length, forearm_length)
    wm = (w[..., 0], w[..., 1], w[..., 2], m[..., 0], m[..., 1], m[..., 2])
    sign = -1.0 if elbow == "toward_target" else 1.0
    cf = closed_form_kernel(BATCH, f, *wm, sign=sign)
    _check_target(cf.fu, cf.fv, cf.gx, cf.gy, cf.gz, scale)
    if elbow != "max_abs_projection":
        return cf.phi
    mirror = _mirror(f, cf.gx, cf.gy, cf.gz, upper_arm_length, forearm_length)
    return closed_form_kernel(BATCH, f, *wm, sign=np.where(mirror, -1.0, 1.0)).phi


class ClosedForm(NamedTuple):
    """Criterion I's closed form at one or many wrists (:func:`closed_form_kernel`).

    Attributes:
        phi: the swivel angle [rad] in ``(-pi, pi]``, shape ``(...)``.
        fu: ``f' . u`` [m] (``f = W - P_m``, ``f'`` its part orthogonal to ``n``).
        fv: ``f' . v`` [m].
        gx: ``f`` along x [m].
        gy: ``f`` along y [m].
        gz: ``f`` along z [m].
    """

    phi: Any
    fu: Any
    fv: Any
    gx: Any
    gy: Any
    gz: Any


def closed_form_kernel(xp: Any, f: SwivelFrame, wx: Any, wy: Any, wz: Any, mx: Any, my: Any,
                       mz: Any, sign: Any = 1.0) -> ClosedForm:
    """Eq 99 written with ``v = n x u``: ``phi = atan2(sign f' . v, sign f' . u)``.

    The one closed form of Criterion I, written over a math backend like the
    kinematics kernels (:mod:`armposture.kinematics.ik_kernel`): NumPy arrays
    (``BATCH``), Python floats (``SCALAR``, or any namespace with ``atan2``) and
    casadi ``SX`` expressions (the C export) alike; only ``xp.atan2`` is called, the
    rest is element-wise arithmetic. No check is made: a degenerate frame or a
    target on the shoulder-wrist axis gives whatever the arithmetic gives (the
    callers check ``hypot(fu, fv)``).

    Args:
        xp: the backend namespace (``atan2``).
        f: the swivel frame at the wrist
            (:func:`~armposture.kinematics.swivel.frame_kernel`), components shape ``(...)``.
        wx: wrist ``W`` x [m], shape ``(...)`` (``wy``, ``wz`` alike).
        wy: wrist y [m].
        wz: wrist z [m].
        mx: target ``P_m`` x [m] (``my``, ``mz`` alike).
        my: target y [m].
        mz: target z [m].
        sign: ``1.0`` for the elbow along ``f'`` (``"away_from_target"``), ``-1.0``
            for its mirror (``"toward_target"``); an array of signs per sample for
            ``"max_abs_projection"``.

    Returns:
        The angle and its ingredients, a :class:`ClosedForm`.
    """
    gx = wx - mx
    gy = wy - my
    gz = wz - mz
    fu = gx * f.ux + gy * f.uy + gz * f.uz  # f' . u = f . u since u is orthogonal to n
    fv = gx * f.vx + gy * f.vy + gz * f.vz
    return ClosedForm(xp.atan2(sign * fv, sign * fu), fu, fv, gx, gy, gz)


def _mirror(f: SwivelFrame, gx, gy, gz, l1, l2):
    """Whether ``"max_abs_projection"`` picks the mirror elbow (module docstring)."""
    fn = gx * f.nx + gy * f.ny + gz * f.nz  # (W - P_m) . n < 0  <=>  (P_m - W) . n > 0
    mirror = fn < 0.0
    if l1 is not None:  # obtuse angle at the wrist: the rule flips
        mirror = mirror ^ (f.d * f.d < l1**2 - l2**2)
    return mirror


def criterion_one_scalar(
    shoulder: tuple[float, float, float],
    wrist: tuple[float, float, float],
    target: tuple[float, float, float],
    reference: tuple[float, float, float] = DEFAULT_REFERENCE,
    *,
    elbow: str = "away_from_target",
    upper_arm_length: float | None = None,
    forearm_length: float | None = None,
) -> float:
    """:func:`criterion_one` for one sample in Python floats (a controller's hot path).

    The same closed form and the same bits as :func:`criterion_one`; the arguments
    are not validated beyond what the arithmetic needs: pass 3-tuples of finite
    floats and a unit ``reference`` (:func:`~armposture.kinematics.swivel.unit_reference`).

    Args:
        shoulder: ``S`` [m], a 3-tuple of floats.
        wrist: ``W`` [m], a 3-tuple of floats.
        target: ``P_m`` [m], a 3-tuple of floats.
        reference: the unit swivel reference vector, a 3-tuple.
        elbow: as for :func:`criterion_one`.
        upper_arm_length: ``L1`` [m] for the reach check, as for :func:`criterion_one`.
        forearm_length: ``L2`` [m].

    Returns:
        The swivel angle [rad] in ``(-pi, pi]``.

    Raises:
        SingularConfigurationError, UnreachableError, InputError: as
            :func:`criterion_one`.
    """
    try:  # the hot path: three 3-sequences of finite floats, checked by one sum
        sx, sy, sz = shoulder
        wx, wy, wz = wrist
        tx, ty, tz = target
        total = sx + sy + sz + wx + wy + wz + tx + ty + tz
        plain = isinstance(total, float) and math.isfinite(total)  # not complex, not text
    except (TypeError, ValueError):
        plain = False
    if not plain:  # the specific error, or (a sum that overflowed) the checked floats
        sx, sy, sz, wx, wy, wz, tx, ty, tz = _scalar_points(shoulder, wrist, target)
    scale = max(abs(wx - sx), abs(wy - sy), abs(wz - sz), 1e-3)
    try:
        f = frame_kernel(SCALAR, sx, sy, sz, wx, wy, wz, reference[0], reference[1],
                         reference[2])
        ok = f.d > 1e-9 * scale and f.u_norm > 1e-9
    except ZeroDivisionError:
        ok = False
    except (IndexError, TypeError, ValueError):  # reference is not three numbers
        criterion_one(shoulder, wrist, target, reference, elbow=elbow)
        raise ShapeError(f"reference must be a unit 3-tuple of floats, got {reference!r}.",
                         argument="reference") from None
    if not ok:  # the batch check raises the specific error
        criterion_one(shoulder, wrist, target, reference, elbow=elbow)
    if upper_arm_length is not None or forearm_length is not None:
        _check_reach(f.d, upper_arm_length, forearm_length)
    if not isinstance(elbow, str):
        _check_elbow(elbow)
    wm = (wx, wy, wz, tx, ty, tz)
    cf = closed_form_kernel(SCALAR, f, *wm, sign=-1.0 if elbow == "toward_target" else 1.0)
    if not math.hypot(cf.fu, cf.fv) > TARGET_TOLERANCE * scale:
        _check_target(np.asarray(cf.fu), np.asarray(cf.fv), np.asarray(cf.gx),
                      np.asarray(cf.gy), np.asarray(cf.gz), scale)
    if elbow in ("away_from_target", "toward_target"):  # a str: checked above
        return float(cf.phi)
    _check_elbow(elbow)
    if _mirror(f, cf.gx, cf.gy, cf.gz, upper_arm_length, forearm_length):
        return float(closed_form_kernel(SCALAR, f, *wm, sign=-1.0).phi)
    return float(cf.phi)


def _scalar_points(shoulder: Any, wrist: Any, target: Any) -> tuple[float, ...]:
    """The nine coordinates of :func:`criterion_one_scalar`'s points, checked."""
    out: list[float] = []
    for value, name in ((shoulder, "shoulder"), (wrist, "wrist"), (target, "target")):
        p = as_vectors(value, name)
        if p.shape != (3,):
            raise ShapeError(f"{name} must be one point of shape (3,) [m] (a 3-tuple of "
                             f"floats), got shape {p.shape}; for batches call criterion_one.",
                             argument=name)
        out += (float(v) for v in p)
    return tuple(out)


def _check_reach(d, l1, l2) -> None:
    if l1 is not None:
        l1 = as_float(l1, "upper_arm_length", unit="m")
    if l2 is not None:
        l2 = as_float(l2, "forearm_length", unit="m")
    if l1 is None or l2 is None or not (l1 > 0 and l2 > 0):
        raise InputError(
            "give both upper_arm_length and forearm_length (positive, in metres) for the "
            f"reach check, got {l1!r} and {l2!r}."
        )
    check_reach_kernel(d, l1, l2)  # l1, l2 checked above


def _check_target(fu, fv, gx, gy, gz, scale) -> None:
    perp = np.hypot(fu, fv)
    bad = perp <= TARGET_TOLERANCE * scale
    if not np.any(bad):
        return
    idx = first_index(bad)
    dist = float(np.sqrt(gx * gx + gy * gy + gz * gz)[idx])
    if dist <= TARGET_TOLERANCE * scale:
        raise SingularConfigurationError(
            f"the target is at the wrist (distance {dist:.3g} m, index {idx}): the direction "
            "toward it, and so Criterion I, is undefined; move the target (the mouth) away "
            "from the hand.", index=idx, argument="target"
        )
    raise SingularConfigurationError(
        f"the target lies on the line through shoulder and wrist (index {idx}, "
        f"{float(perp[idx]):.3g} m from it): every elbow plane contains it and Criterion I "
        "does not choose a swivel angle there.", index=idx, argument="target"
    )


# --------------------------------------------------------------------------- brute force


def manipulability_projection(
    arm: Arm, q: Any, target: Any, *, jacobian: str = "shoulder_angular_velocity"
) -> tuple[float, np.ndarray]:
    """Signed projection ``u1 . (P_m - W)`` of eq 98 for one configuration.

    The position Jacobian of the wrist centre is Pinocchio's frame Jacobian
    (``LOCAL_WORLD_ALIGNED``) of the arm's ``wrist`` frame, columns of joints 1-4
    (the wrist joints do not move the wrist centre). With
    ``jacobian="shoulder_angular_velocity"`` the three shoulder columns are mapped
    to the upper arm's angular velocity: ``J_v,shoulder J_w,shoulder^-1``, which
    equals ``-[W - S]x`` when the three shoulder axes meet at ``S`` (the model of
    Lemma 1, orthonormal axes); with ``"joint_rates"`` the raw joint-rate columns
    are used (the ellipsoid of ``sum(qdot_i^2) = 1`` for the EXO-UL7 gimbal, which
    is not isotropic). ``u1`` is the left singular vector of the largest singular
    value, oriented so that its component orthogonal to ``n`` points away from the
    elbow (module docstring; ``u1 . n < 0`` wherever the angle at the wrist is acute).

    Args:
        arm: an :class:`armposture.Arm`.
        q: joint angles, shape ``(nq,)`` [rad].
        target: ``P_m``, shape ``(3,)`` [m], base frame.
        jacobian: ``"shoulder_angular_velocity"`` or ``"joint_rates"``.

    Returns:
        ``(projection, u1)``: the projection [m] and ``u1``, shape ``(3,)``.
    """
    from .._validation import as_choice

    check_arm(arm)
    target = as_vectors(target, "target")
    as_choice(jacobian, "jacobian", ("shoulder_angular_velocity", "joint_rates"))
    # checks q (as_vectors(q, "q", nq), then one configuration)
    jac, w = frame_jacobian_and_position(arm.model, arm.data, q, arm.geometry.frame_ids["wrist"])
    s = np.asarray(arm.shoulder, dtype=float)
    jv = jac[:, :4]
    if jacobian == "shoulder_angular_velocity":
        jv = np.column_stack([_skew(s - w), jv[:, 3]])
    u1 = manipulability(jv)[0][:, 0]
    e = np.asarray(arm.joint_centres(np.asarray(q, dtype=float))[1]) - s
    n = (w - s) / np.linalg.norm(w - s)
    if u1 @ (e - (e @ n) * n) > 0.0:
        u1 = -u1
    return float(u1 @ (np.asarray(target, dtype=float) - w)), u1


def _skew(r: np.ndarray) -> np.ndarray:
    """``[r]x`` such that ``[r]x b = r x b``."""
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


@dataclass(frozen=True, repr=False)
class BruteForceResult:
    """What :func:`criterion_one_brute_force` found.

    Attributes:
        swivel: best swivel angle per wrist [rad], shape ``(...)``.
        value: the maximised objective at ``swivel`` [m], shape ``(...)``.
        grid: the swivel grid searched [rad], shape ``(N,)``.
        values: signed projection ``u1 . (P_m - W)`` on the grid, shape ``(..., N)``
            [m] (NaN where a grid point was outside the joint limits with
            ``feasible_only``).
    """

    swivel: np.ndarray
    value: np.ndarray
    grid: np.ndarray
    values: np.ndarray

    def __repr__(self) -> str:
        return f"BruteForceResult(swivel shape {np.shape(self.swivel)}, {len(self.grid)} grid)"


def criterion_one_brute_force(
    arm: Arm,
    wrist: Any,
    target: Any,
    *,
    resolution: float | None = None,
    absolute: bool = False,
    jacobian: str | None = None,
    feasible_only: bool = False,
) -> BruteForceResult:
    """Criterion I by brute force: eq 98 maximised over a grid of swivel angles.

    For each wrist position the grid ``-pi + k * 2 pi / N`` (``N`` the smallest
    count with a step not above ``resolution``) covers the whole elbow circle. The
    postures of the grid come from one ``arm.inverse`` call turned about the
    shoulder-wrist axis (:class:`~armposture.criteria.swivel_fan.SwivelFan`), the
    Jacobian of each from Pinocchio (``computeFrameJacobian`` of the ``wrist``
    frame, ``LOCAL_WORLD_ALIGNED``), the major axis from a batched SVD, oriented
    away from the elbow (see :func:`manipulability_projection`).

    Args:
        arm: an :class:`armposture.Arm` (its ``reference`` defines the swivel angle).
        wrist: wrist centres, shape ``(..., 3)`` [m], base frame.
        target: ``P_m``, shape ``(3,)`` or broadcastable to ``wrist`` [m].
        resolution: grid step [rad]; default from ``criterion_one.toml``.
        absolute: maximise ``|u1 . (P_m - W)|`` (the unrestricted reading of eq 98)
            instead of the signed projection.
        jacobian: ``"shoulder_angular_velocity"`` or ``"joint_rates"``; default from
            ``criterion_one.toml``.
        feasible_only: search only the grid angles whose posture is inside the
            joint limits; wrists with none raise ``JointLimitError``.

    Returns:
        A :class:`BruteForceResult`.

    Raises:
        InputError: ``arm`` is not an :class:`armposture.Arm`.
        UnreachableError: a wrist out of reach.
        SingularConfigurationError: the shoulder-wrist axis along the reference, the
            target at the wrist or on the shoulder-wrist line (as :func:`criterion_one`).
        JointLimitError: ``feasible_only`` and no feasible grid angle.
    """
    from .._validation import as_flag
    from ..exceptions import JointLimitError
    from .swivel_fan import SwivelFan

    check_arm(arm)
    if resolution is None or jacobian is None:
        cfg = load_criterion_one()
        resolution = cfg.resolution if resolution is None else resolution
        jacobian = cfg.jacobian if jacobian is None else jacobian
    resolution = as_float(resolution, "resolution", unit="rad")
    if not isinstance(jacobian, str) or jacobian not in JACOBIAN_CHOICES:
        raise InputError(f"jacobian must be one of {', '.join(JACOBIAN_CHOICES)}, "
                         f"got {jacobian!r}.", argument="jacobian")
    absolute = as_flag(absolute, "absolute")
    feasible_only = as_flag(feasible_only, "feasible_only")
    if not (0.0 < resolution <= math.pi / 4):
        raise InputError(f"resolution must be in (0, pi/4] rad, got {resolution!r}.")
    w, m = as_broadcast_vectors(wrist=wrist, target=target)
    # The closed form's checks (frame, target at the wrist or on the shoulder-wrist
    # line, where every grid angle ties): the same SingularConfigurationError.
    criterion_one(arm.shoulder, w, m, arm.reference)
    n_grid = int(math.ceil(2.0 * math.pi / resolution - 1e-9))
    grid = -math.pi + np.arange(n_grid) * (2.0 * math.pi / n_grid)
    flat_w = w.reshape(-1, 3)
    flat_m = m.reshape(-1, 3)
    values = np.full((flat_w.shape[0], n_grid), np.nan)
    fan = SwivelFan(arm)
    model, data = arm.model, arm.model.createData()
    fid = arm.geometry.frame_ids["wrist"]
    s = np.asarray(arm.shoulder, dtype=float)
    q7 = np.zeros((n_grid, model.nq))
    cos_grid, sin_grid = np.cos(grid), np.sin(grid)
    jac = np.empty((n_grid, 3, 4))
    for i, (wi, mi) in enumerate(zip(flat_w, flat_m, strict=True)):
        try:
            q_ref = np.asarray(arm.inverse(wi, 0.0, limits="ignore"), dtype=float)
        except UnreachableError as exc:
            raise UnreachableError(f"wrist {i}: {exc}") from None
        q4, ok = fan.joint_angles(wi, q_ref, grid, float(arm.swivel(q_ref)))
        if feasible_only and not ok.any():
            raise JointLimitError(
                f"no swivel angle inside the joint limits for wrist {wi.tolist()} (index {i})."
            )
        q7[:, :4] = q4
        for k in range(n_grid):
            jac[k] = position_jacobian_kernel(model, data, q7[k], fid)[:, :4]
        r = wi - s
        if jacobian == "shoulder_angular_velocity":
            jac[:, :, :3] = _skew(-r)
        u = manipulability(jac)[0][:, :, 0]
        # elbow direction orthogonal to n: cos(phi) u + sin(phi) v (eq 73)
        _, fu, fv = swivel_frame(s, wi, arm.reference)
        away = np.sum(u * (cos_grid[:, None] * fu + sin_grid[:, None] * fv), axis=1)
        u = np.where((away > 0.0)[:, None], -u, u)
        val = u @ (mi - wi)
        if feasible_only:
            val = np.where(ok, val, np.nan)
        values[i] = val
    objective = np.abs(values) if absolute else values
    best = np.nanargmax(objective, axis=1)
    swivel = grid[best].reshape(w.shape[:-1])
    value = objective[np.arange(len(best)), best].reshape(w.shape[:-1])
    return BruteForceResult(swivel, value, grid, values.reshape(w.shape[:-1] + (n_grid,)))
