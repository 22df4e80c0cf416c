"""The :class:`Arm`: a shoulder-elbow-wrist arm with exact swivel-angle kinematics.

The arm is a Pinocchio model with closed-form inverse kinematics parametrised by the
swivel angle.

An arm is any serial chain whose shoulder has three revolute axes meeting at one
point (the shoulder centre), followed by one elbow joint and, optionally, three
wrist axes meeting at the wrist centre. The EXO-UL7 (:func:`load_exo_ul7`) is one;
:func:`load_arm` builds the same object from any URDF by naming its shoulder,
elbow and wrist frames (joints of the rest of the body are locked at zero).

Frames: every position and rotation is expressed in the model's world frame, the
arm's *base frame*. For the EXO-UL7 its origin is the shoulder centre, x points to
the subject's right, y forward and z up (see ``docs/conventions.md``).

Branches: for a wrist position and a swivel angle the four shoulder and elbow
joints have up to four solutions (two elbow roots x two shoulder roots), and with a
hand rotation up to eight (x two wrist roots). :meth:`Arm.inverse_all` returns all
of them; :meth:`Arm.inverse` returns the default one: among the branches inside the
joint limits, the one closest to ``q_reference`` if given, else the one closest to
the middle of the joint ranges (sum of squared distances normalised by the
half-ranges).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .._validation import as_array, as_choice, as_path, as_text, as_vectors
from ..exceptions import (
    InputError,
    JointLimitError,
    ModelError,
    ShapeError,
    SingularConfigurationError,
)
from ..model.anthropometry import DEFAULT_BODY_MASS, DEFAULT_HEIGHT, DEFAULT_SEX
from . import _ik_kernel as K
from .angles import TWO_PI, wrap_angle
from .feasible import (
    FeasiblePosture,
    SwivelSet,
    feasible_swivel,
    feasible_swivels,
    nearest_feasible,
)
from .geometry import (
    LIMIT_TOLERANCE,
    ROTATION_TOLERANCE,
    ArmGeometry,
    IKSolutions,
    as_hand_rotation,
    build_geometry,
)
from .reach import first_index, in_reach_kernel, unreachable
from .swivel import (
    BATCH,
    DEFAULT_REFERENCE,
    GEOMETRY_TOLERANCE,
    SCALAR,
    elbow_kernel,
    swivel_angle,
    unit_reference,
)

__all__ = ["Arm", "IKSolutions", "load_arm", "load_exo_ul7", "LIMIT_TOLERANCE",
           "ROTATION_TOLERANCE"]

#: Batches smaller than this evaluate all branches in one broadcast pass.
_BROADCAST_BELOW = 512


def _branch_sign_arrays(branches) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Branch signs as arrays of shape ``(B,)`` for the batched kernel."""
    e, s, w = (np.array([b[k] for b in branches], float) for k in range(3))
    return e, s, w


class Arm:
    """A shoulder-elbow-wrist arm: Pinocchio model and analytic kinematics.

    Build it with :func:`load_exo_ul7` or :func:`load_arm`.

    Attributes:
        model: the ``pinocchio.Model`` of the arm (its joints only, fixed base).
        data: a ``pinocchio.Data`` for it.
        side: ``"right"``, ``"left"`` or ``None`` for a generic arm.
        reference: the swivel reference vector ``a`` in the base frame, shape (3,).
        joint_names: names of the model's joints, in the order of ``q``.
        geometry: the read-only :class:`~armposture.kinematics.geometry.ArmGeometry`
            (chain, limits, reference, reach, branches, frame ids) that the fan,
            the feasible set and the criteria read.
    """

    def __init__(
        self,
        model: Any,
        *,
        shoulder_frame: str,
        elbow_frame: str,
        wrist_frame: str,
        hand_frame: str | None = None,
        reference: Sequence[float] = DEFAULT_REFERENCE,
        side: str | None = None,
        locked_configuration: np.ndarray | None = None,
    ) -> None:
        import pinocchio as pin

        if not isinstance(model, pin.Model):
            what = "None" if model is None else f"{type(model).__name__} {model!r:.40}"
            raise InputError(f"model must be a pinocchio.Model (for example "
                             f"pinocchio.buildModelFromUrdf(path)), got {what}.",
                             argument="model")
        for label, frame in (("shoulder_frame", shoulder_frame), ("elbow_frame", elbow_frame),
                             ("wrist_frame", wrist_frame)):
            as_text(frame, label)
        if hand_frame is not None:
            as_text(hand_frame, "hand_frame")
        if side is not None:
            as_choice(side, "side", ("right", "left"))
        self.side = side
        ref = unit_reference(reference)
        self.reference = np.array(ref)
        self.model, g = build_geometry(
            model, shoulder_frame=shoulder_frame, elbow_frame=elbow_frame,
            wrist_frame=wrist_frame, hand_frame=hand_frame, reference=ref,
            locked_configuration=locked_configuration)
        self._geometry = g
        self.data = self.model.createData()
        self.joint_names = list(g.joint_names)
        self.frame_names = dict(g.frame_names)
        self._fid = dict(g.frame_ids)
        # private copies of the geometry for the hot paths (arrays and tuples)
        self._chain = g.chain
        self._lo = np.array(g.lower)
        self._hi = np.array(g.upper)
        self._lo_t, self._hi_t = g.lower, g.upper
        self._mid = np.array(g.middle)
        self._half = np.array(g.half_range)
        self._mid_t, self._half_t = g.middle, g.half_range
        self._tail = [0.0] * (g.nq - 4)  # wrist joints without hand rotation
        self._tail_within = g.zero_wrist_within
        self._ref_t = g.reference
        self._reach_lo, self._reach_hi = g.reach_lower, g.reach_upper
        self._branches_pos = g.branches
        self._branches_full = g.branches_with_hand

    @property
    def geometry(self) -> ArmGeometry:
        """The arm's read-only geometry (chain, limits, reference, reach, branches)."""
        return self._geometry

    # ------------------------------------------------------------------ properties
    @property
    def nq(self) -> int:
        """Number of joints of the arm (4 or 7)."""
        return int(self.model.nq)

    @property
    def upper_arm_length(self) -> float:
        """``L1``, shoulder centre to elbow centre [m]."""
        return self._chain.upper_arm_length

    @property
    def forearm_length(self) -> float:
        """``L2``, elbow centre to wrist centre [m]."""
        return self._chain.forearm_length

    @property
    def shoulder(self) -> np.ndarray:
        """Shoulder centre in the base frame, shape (3,) [m]."""
        return np.array(self._chain.shoulder)

    @property
    def lower_limits(self) -> np.ndarray:
        """Lower joint limits, shape (nq,) [rad]."""
        return self._lo.copy()

    @property
    def upper_limits(self) -> np.ndarray:
        """Upper joint limits, shape (nq,) [rad]."""
        return self._hi.copy()

    @property
    def has_hand(self) -> bool:
        """Whether the arm has three wrist joints and a hand frame."""
        return self._chain.has_wrist

    def __repr__(self) -> str:
        return (
            f"Arm(side={self.side!r}, nq={self.nq}, L1={self.upper_arm_length:.4f} m, "
            f"L2={self.forearm_length:.4f} m, joints={self.joint_names})"
        )

    # ------------------------------------------------------------ forward kinematics
    def _check_q(self, q: Any) -> np.ndarray:
        arr = as_array(q, "q")
        if arr.ndim == 0 or arr.shape[-1] != self.nq:
            raise ShapeError(f"q must have shape (..., {self.nq}), got shape {arr.shape}.",
                             argument="q")
        return arr

    def _centres_one(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        import pinocchio as pin

        pin.forwardKinematics(self.model, self.data, q)
        out = []
        for key in ("shoulder", "elbow", "wrist"):
            out.append(pin.updateFramePlacement(self.model, self.data, self._fid[key])
                       .translation.copy())
        if "hand" in self._fid:
            pin.updateFramePlacement(self.model, self.data, self._fid["hand"])
        return out[0], out[1], out[2]

    def joint_centres(self, q: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Shoulder, elbow and wrist centres by Pinocchio's forward kinematics.

        Args:
            q: joint angles, shape ``(..., nq)`` [rad].

        Returns:
            ``(shoulder, elbow, wrist)``, each of shape ``(..., 3)`` [m], base frame.
        """
        arr = self._check_q(q)
        flat = arr.reshape(-1, self.nq)
        out = np.empty((3, flat.shape[0], 3))
        for i, qi in enumerate(flat):
            s, e, w = self._centres_one(qi)
            out[0, i], out[1, i], out[2, i] = s, e, w
        shape = arr.shape[:-1] + (3,)
        return out[0].reshape(shape), out[1].reshape(shape), out[2].reshape(shape)

    def hand_rotation(self, q: Any) -> np.ndarray:
        """Rotation of the hand frame in the base frame, shape ``(..., 3, 3)``."""
        if not self.has_hand:
            raise ModelError("this arm has no hand frame (load it with hand_frame=...).")
        import pinocchio as pin

        arr = self._check_q(q)
        flat = arr.reshape(-1, self.nq)
        out = np.empty((flat.shape[0], 3, 3))
        for i, qi in enumerate(flat):
            pin.forwardKinematics(self.model, self.data, qi)
            out[i] = pin.updateFramePlacement(self.model, self.data, self._fid["hand"]).rotation
        return out.reshape(arr.shape[:-1] + (3, 3))

    def swivel(self, q: Any) -> np.ndarray:
        """Swivel angle of configurations, shape ``(...)`` [rad], in ``(-pi, pi]``."""
        s, e, w = self.joint_centres(q)
        return swivel_angle(s, e, w, self.reference)

    def position_jacobian(self, q: Any) -> np.ndarray:
        """Jacobian of the wrist centre position, base-frame axes, ``(..., 3, nq)`` [m/rad]."""
        import pinocchio as pin

        arr = self._check_q(q)
        flat = arr.reshape(-1, self.nq)
        out = np.empty((flat.shape[0], 3, self.nq))
        fid = self._fid["wrist"]
        for i, qi in enumerate(flat):
            out[i] = pin.computeFrameJacobian(
                self.model, self.data, qi, fid, pin.LOCAL_WORLD_ALIGNED)[:3]
        return out.reshape(arr.shape[:-1] + (3, self.nq))

    def within_limits(self, q: Any, tolerance: float = LIMIT_TOLERANCE) -> np.ndarray:
        """Whether every joint of ``q`` (shape ``(..., nq)``) is inside its limits."""
        arr = self._check_q(q)
        return np.all((arr >= self._lo - tolerance) & (arr <= self._hi + tolerance), axis=-1)

    def random_configurations(self, count: int, rng: np.random.Generator,
                              margin: float = 0.0) -> np.ndarray:
        """Uniform random joint angles inside the limits (shrunk by ``margin`` [rad]).

        Args:
            count: number of configurations.
            rng: the random generator (the caller fixes its seed).
            margin: distance kept from each limit [rad].

        Returns:
            Shape ``(count, nq)`` [rad].
        """
        return rng.uniform(self._lo + margin, self._hi - margin, size=(count, self.nq))

    # ------------------------------------------------------------- inverse kinematics
    def _solve(self, xp, wx, wy, wz, cphi, sphi, hand, branches):
        """Every branch in the backend ``xp`` (floats or arrays of samples).

        Branches share the work that does not depend on them (the elbow circle per
        sample, the shoulder frames per elbow root). The batch passes one "branch"
        whose signs are arrays of shape ``(B,)`` against samples of shape ``(n, 1)``:
        the element-wise arithmetic is the same, so a batch gives the bits of single
        calls.

        Returns:
            ``(qs, diag)``: ``qs[b]`` the list of joint angles of branch ``b``
            (wrapped into the limits where possible), and the diagnostics
            ``[reach_x, u_norm, d, stretch, lock_s, gamma2_s, lock_w, gamma2_w]``,
            the last four per branch.
        """
        ch = self._chain
        ws = K.wrist_setup(xp, ch, self._ref_t, wx, wy, wz)
        f, x, half = ws.frame, ws.x, ws.half
        d = f.d
        elbow = K.elbow_point(xp, ch, ws, cphi, sphi)
        lo, hi = self._lo_t, self._hi_t
        per_elbow: dict[Any, Any] = {}
        qs, stretch, lks, g2s, lkw, g2w = [], [], [], [], [], []
        for se, ss, sw in branches:
            ke = se if type(se) is float else "all"  # batch: arrays of signs
            ks = ss if type(ss) is float else "all"
            if ke not in per_elbow:
                q4 = K.elbow_angle(ch, half, se)
                e, fr, st, rc, rt = K.shoulder_setup(xp, ch, q4, wx, wy, wz, elbow)
                wv = K.wrist_vectors(xp, ch, e, fr, q4, hand) if hand is not None else None
                per_elbow[ke] = (q4, st, rc, rt, wv, {})
            q4, st, rc, rt, wv, per_shoulder = per_elbow[ke]
            if ks not in per_shoulder:
                per_shoulder[ks] = K.euler3(xp, ch.shoulder_euler, rc, rt, ss)
            q1, q2, q3, g2, lk = per_shoulder[ks]
            qb = [q1, q2, q3, q4]
            g2b = lkb = 1.0
            if wv is not None:
                q5, q6, q7, g2b, lkb = K.euler3(xp, ch.wrist_euler, wv[0], wv[1], sw)
                qb += [q5, q6, q7]
            qs.append([K.wrap_into(xp, qj, lo[j], hi[j]) for j, qj in enumerate(qb)])
            stretch.append(st)
            lks.append(lk)
            g2s.append(g2)
            lkw.append(lkb)
            g2w.append(g2b)
        return qs, [x, f.u_norm, d, stretch, lks, g2s, lkw, g2w]

    def _inverse_scalar_default(self, wrist, swivel, q_reference, limits, hand=None):
        """:meth:`inverse` for one sample, in Python floats.

        The hot path of a controller: straight-line, the same arithmetic as
        :meth:`_solve` (so the bits equal the batch), elbow roots outside the limits
        skipped early. ``hand`` is the hand rotation as nested lists (or None).
        Returns None when the sample is degenerate or has no valid branch, so that
        the batch path raises the specific error.
        """
        if hand is not None and not _is_rotation_lists(hand):
            return None
        try:
            vals = wrist.tolist() if isinstance(wrist, np.ndarray) else wrist
            wx, wy, wz = float(vals[0]), float(vals[1]), float(vals[2])
            phi = float(swivel)
        except (TypeError, ValueError, IndexError):
            return None
        if not (math.isfinite(wx) and math.isfinite(wy) and math.isfinite(wz)
                and math.isfinite(phi)):
            return None
        ch = self._chain
        try:
            f, x, ca, acos_x = K.wrist_setup_tuple(SCALAR, ch, self._ref_t, wx, wy, wz)
        except ZeroDivisionError:
            return None
        if not (in_reach_kernel(f.d, self._reach_lo, self._reach_hi)
                and f.u_norm > GEOMETRY_TOLERANCE):
            return None
        if not abs(x) <= 1.0 + 1e-9:
            return None
        s = ch.shoulder
        elbow = elbow_kernel(SCALAR, f, s[0], s[1], s[2], ch.upper_arm_length, ca,
                             math.cos(phi), math.sin(phi))
        lo, hi = self._lo_t, self._hi_t
        tol = LIMIT_TOLERANCE
        check = limits == "raise"
        mid, half = self._mid_t, self._half_t
        if check and hand is None and not self._tail_within:
            return None
        best, best_cost = None, math.inf
        for se in (1.0, -1.0):
            q4_raw = K.elbow_angle(ch, acos_x, se)
            q4 = K.wrap_into(SCALAR, q4_raw, lo[3], hi[3])
            if check and not lo[3] - tol <= q4 <= hi[3] + tol:
                continue
            try:
                e, fr, st, rc, rt = K.shoulder_setup(SCALAR, ch, q4_raw, wx, wy, wz, elbow)
            except ZeroDivisionError:
                return None
            if not st > 1e-7:
                return None
            wrist_roots = None
            if hand is not None:
                # the shoulder rotation is the same for both shoulder roots, so are
                # the wrist vectors and the two wrist roots
                wv = K.wrist_vectors(SCALAR, ch, e, fr, q4_raw, hand)
                wrist_roots = []
                for t5, t6, t7, g2w, _ in K.euler3_pair(SCALAR, ch.wrist_euler, wv[0], wv[1]):
                    if g2w < -1e-9:
                        return None
                    qw = [K.wrap_into(SCALAR, t5, lo[4], hi[4]),
                          K.wrap_into(SCALAR, t6, lo[5], hi[5]),
                          K.wrap_into(SCALAR, t7, lo[6], hi[6])]
                    if check and not all(lo[j] - tol <= qw[j - 4] <= hi[j] + tol
                                         for j in (4, 5, 6)):
                        continue
                    wrist_roots.append(qw)
                if not wrist_roots:
                    continue
            for t1, t2, t3, g2, _ in K.euler3_pair(SCALAR, ch.shoulder_euler, rc, rt):
                if g2 < -1e-9:
                    return None
                # inline form of _wrap_into's identity case (same bits)
                if not (lo[0] <= t1 <= hi[0] and t1 < lo[0] + TWO_PI):
                    t1 = K.wrap_into(SCALAR, t1, lo[0], hi[0])
                if not (lo[1] <= t2 <= hi[1] and t2 < lo[1] + TWO_PI):
                    t2 = K.wrap_into(SCALAR, t2, lo[1], hi[1])
                if not (lo[2] <= t3 <= hi[2] and t3 < lo[2] + TWO_PI):
                    t3 = K.wrap_into(SCALAR, t3, lo[2], hi[2])
                q = [t1, t2, t3, q4]
                if check and not (lo[0] - tol <= q[0] <= hi[0] + tol
                                  and lo[1] - tol <= q[1] <= hi[1] + tol
                                  and lo[2] - tol <= q[2] <= hi[2] + tol):
                    continue
                if q_reference is None:
                    z0 = (q[0] - mid[0]) / half[0]
                    z1 = (q[1] - mid[1]) / half[1]
                    z2 = (q[2] - mid[2]) / half[2]
                    z3 = (q4 - mid[3]) / half[3]
                    cost = z0 * z0 + z1 * z1 + z2 * z2 + z3 * z3  # the zero tail is common
                else:
                    cost = 0.0
                    for j in range(4):
                        # inline wrap_angle (same formula and bits, hot path)
                        dv = -((q_reference[j] - q[j] + math.pi) % TWO_PI - math.pi)
                        cost += dv * dv
                if wrist_roots is None:
                    if cost < best_cost:
                        best, best_cost = q + self._tail, cost
                    continue
                for qw in wrist_roots:
                    cw = cost
                    for j in (4, 5, 6):
                        if q_reference is None:
                            z = (qw[j - 4] - mid[j]) / half[j]
                        else:  # inline wrap_angle, as above
                            z = -((q_reference[j] - qw[j - 4] + math.pi) % TWO_PI - math.pi)
                        cw += z * z
                    if cw < best_cost:
                        best, best_cost = q + qw, cw
        if best is None:
            return None
        return np.array(best)

    def _scalar_ok(self, diag) -> bool:
        """Fast check of the scalar diagnostics.

        False sends the call to the batch path, which raises the specific error.
        """
        x, un, d, stretch, lks, g2s, lkw, g2w = diag
        l1, l2 = self.upper_arm_length, self.forearm_length
        tol = GEOMETRY_TOLERANCE
        if not in_reach_kernel(d, self._reach_lo, self._reach_hi):
            return False
        if not (abs(x) <= 1.0 + 1e-9 and d > tol * (l1 + l2) and un > tol):
            return False
        return all(v > 1e-7 for v in stretch) and all(
            v >= -1e-9 for v in g2s) and all(v >= -1e-9 for v in g2w)

    def _check_diagnostics(self, diag, idx_of) -> None:
        """Raise for out-of-reach and degenerate samples (batched diagnostics).

        Comparisons are written so that NaN (from 0/0 at a degenerate sample) fails
        them and raises too.
        """
        x, un, d = (np.asarray(v, float) for v in diag[:3])
        stretch, lks, g2s, lkw, g2w = (np.asarray(v, float) for v in diag[3:])
        l1, l2 = self.upper_arm_length, self.forearm_length
        tol = GEOMETRY_TOLERANCE
        inside = in_reach_kernel(d, self._reach_lo, self._reach_hi) & (np.abs(x) <= 1.0 + 1e-9)
        if not np.all(inside):
            i = idx_of(~inside)
            d_i = float(d.reshape(-1)[int(np.argmax(~inside.reshape(-1)))])
            raise unreachable(d_i, l1, l2, i)
        ok = d > tol * (l1 + l2)
        if not np.all(ok):
            i = idx_of(~ok)
            raise SingularConfigurationError(f"the wrist is at the shoulder{_at(i)}.", index=i,
                                             argument="wrist")
        ok = un > tol
        if not np.all(ok):
            i = idx_of(~ok)
            raise SingularConfigurationError(
                f"the shoulder-wrist axis is parallel to the swivel reference vector"
                f"{_at(i)}: the swivel angle is undefined there.", index=i, argument="wrist"
            )
        ok = np.all(stretch > 1e-7, axis=1)
        if not np.all(ok):
            i = idx_of(~ok)
            d_i = float(np.broadcast_to(d, ok.shape).reshape(-1)[int(np.argmax(~ok.reshape(-1)))])
            if abs(d_i - abs(l1 - l2)) < abs(d_i - (l1 + l2)):  # elbow folded onto the line
                raise SingularConfigurationError(
                    f"the elbow is fully folded{_at(i)} (wrist {d_i:.9g} m from the shoulder, "
                    f"|L1 - L2| = {abs(l1 - l2):.9g} m): the rotation about the arm is "
                    "undetermined; bring the wrist at least 1e-6 m farther from the shoulder.",
                    index=i, argument="wrist"
                )
            raise SingularConfigurationError(
                f"the elbow is fully stretched{_at(i)} (L1 + L2 = {l1 + l2:.9g} m): the "
                "rotation about the arm is undetermined; bring the wrist at least 1e-6 m "
                "inside the reach.", index=i, argument="wrist"
            )
        for g2, what in ((g2s, "shoulder"), (g2w, "wrist")):
            ok = np.all(g2 >= -1e-9, axis=1)
            if not np.all(ok):
                i = idx_of(~ok)
                raise SingularConfigurationError(
                    f"no {what} joint angles produce the requested rotation{_at(i)} "
                    "(non-orthogonal axes whose reachable set excludes it).", index=i
                )

    def _hand_tuple(self, hand_rotation: Any, shape: tuple[int, ...]) -> np.ndarray | None:
        return as_hand_rotation(hand_rotation, self.has_hand)

    def inverse_all(
        self, wrist: Any, swivel: Any, hand_rotation: Any = None
    ) -> IKSolutions:
        """Every branch of the inverse kinematics.

        Args:
            wrist: wrist centre, shape ``(..., 3)`` [m], base frame.
            swivel: swivel angle, shape ``(...)`` broadcast with ``wrist`` [rad].
            hand_rotation: optional hand rotation in the base frame, ``(..., 3, 3)``;
                without it the wrist joints (if any) are returned as 0.

        Returns:
            :class:`IKSolutions` with ``B = 4`` branches (``8`` with a hand rotation).

        Raises:
            UnreachableError: the wrist outside ``[|L1 - L2|, L1 + L2]`` from the shoulder.
            SingularConfigurationError: wrist at the shoulder, shoulder-wrist axis
                parallel to the reference, fully stretched elbow.
            RotationError: ``hand_rotation`` not a rotation matrix.
        """
        w = as_vectors(wrist, "wrist")
        phi = as_array(swivel, "swivel")
        try:
            shape = np.broadcast_shapes(w.shape[:-1], phi.shape)
        except ValueError:
            raise InputError(
                f"swivel shape {phi.shape} does not broadcast with wrist {w.shape}.",
                argument="swivel") from None
        h = self._hand_tuple(hand_rotation, shape)
        if h is not None:
            try:
                shape = np.broadcast_shapes(shape, h.shape[:-2])
            except ValueError:
                raise InputError(
                    f"hand_rotation {h.shape} does not broadcast with wrist {w.shape}.",
                    argument="hand_rotation") from None
        if shape == () and w.shape == (3,):
            sol = self._inverse_all_scalar(w, float(phi), h)
            if sol is not None:
                return sol
        return self._inverse_all_batch(w, phi, h, shape)

    def _inverse_all_batch(self, w, phi, h, shape) -> IKSolutions:
        w = np.broadcast_to(w, shape + (3,)).reshape(-1, 3)
        phi = np.broadcast_to(phi, shape).reshape(-1)
        branches = self._branches_full if h is not None else self._branches_pos
        hand = None
        if h is not None:
            hb = np.broadcast_to(h, shape + (3, 3)).reshape(-1, 3, 3)
            hand = tuple(tuple(hb[:, i, j] for j in range(3)) for i in range(3))
        n, nb = w.shape[0], len(branches)
        if n < _BROADCAST_BELOW:
            # small batches: every branch in one broadcast pass (fewer NumPy calls)
            col = (slice(None), None)
            if hand is not None:
                hand = tuple(tuple(v[col] for v in row) for row in hand)
            with np.errstate(all="ignore"):  # degenerate samples are diagnosed below
                qs, diag = self._solve(BATCH, w[:, 0][col], w[:, 1][col], w[:, 2][col],
                                       np.cos(phi)[col], np.sin(phi)[col], hand,
                                       [_branch_sign_arrays(branches)])
            per_branch = [np.broadcast_to(np.asarray(v[0], float), (n, nb)) for v in diag[3:]]
            q_cols = [[qs[0][j][:, b] for j in range(len(qs[0]))] for b in range(nb)]
        else:
            # large batches: one pass per branch, sharing the shoulder frames
            with np.errstate(all="ignore"):
                qs, diag = self._solve(BATCH, w[:, 0], w[:, 1], w[:, 2], np.cos(phi),
                                       np.sin(phi), hand,
                                       [tuple(float(v) for v in b) for b in branches])
            per_branch = [np.stack([np.broadcast_to(np.asarray(x, float), (n,)) for x in v],
                                   axis=1) for v in diag[3:]]
            q_cols = qs
        diag = [np.asarray(v, float).reshape(-1) for v in diag[:3]] + per_branch
        self._check_diagnostics(diag, lambda m: _first(m, shape))
        q = np.zeros((n, nb, self.nq))
        for b, qb in enumerate(q_cols):
            for j, qj in enumerate(qb):
                q[:, b, j] = qj
        return self._package(q, diag[4], diag[6], shape, branches)

    def _inverse_all_scalar(self, w: np.ndarray, phi: float, h) -> IKSolutions | None:
        """All branches for one sample with Python floats; None if degenerate."""
        hand = None
        branches = self._branches_pos
        if h is not None:
            hand = tuple(tuple(float(h[i, j]) for j in range(3)) for i in range(3))
            branches = self._branches_full
        try:
            qs, diag = self._solve(SCALAR, float(w[0]), float(w[1]), float(w[2]), math.cos(phi),
                                   math.sin(phi), hand,
                                   [tuple(float(v) for v in b) for b in branches])
        except (ZeroDivisionError, ValueError):
            return None
        if not self._scalar_ok(diag):
            return None
        q = np.zeros((1, len(branches), self.nq))
        for b, qb in enumerate(qs):
            q[0, b, : len(qb)] = qb
        return self._package(q, np.array([diag[4]]), np.array([diag[6]]), (), branches)

    def _package(self, q, lock, lockw, shape, branches) -> IKSolutions:
        singular = (lock <= 1e-9) | (lockw <= 1e-9)
        within = np.all((q >= self._lo - LIMIT_TOLERANCE) & (q <= self._hi + LIMIT_TOLERANCE),
                        axis=-1)
        nb = len(branches)
        return IKSolutions(
            q=q.reshape(shape + (nb, self.nq)),
            within_limits=within.reshape(shape + (nb,)),
            singular=singular.reshape(shape + (nb,)),
            branches=tuple(branches),
        )

    def inverse(self, wrist: Any, swivel: Any, hand_rotation: Any = None, *,
                q_reference: Any = None, limits: str = "raise") -> np.ndarray:
        """Joint angles that put the wrist at ``wrist`` with the swivel angle ``swivel``.

        The default branch: among the branches inside the joint limits, the one
        closest to ``q_reference`` (wrapped angle differences) if given, else the one
        closest to the middle of the joint ranges.

        Args:
            wrist: wrist centre, shape ``(..., 3)`` [m], base frame.
            swivel: swivel angle [rad], shape ``(...)``.
            hand_rotation: optional hand rotation, shape ``(..., 3, 3)``.
            q_reference: optional joint angles ``(..., nq)`` to stay close to (for
                continuity along a trajectory).
            limits: ``"raise"`` (no branch inside the limits raises
                :class:`JointLimitError`) or ``"ignore"`` (the closest branch of all,
                limits disregarded).

        Returns:
            Joint angles, shape ``(..., nq)`` [rad].

        Raises:
            JointLimitError: with ``limits="raise"``, no branch inside the limits.
            UnreachableError, SingularConfigurationError, RotationError: see
                :meth:`inverse_all`.

        Example:
            >>> import armposture
            >>> arm = armposture.load_exo_ul7("right")
            >>> q = arm.inverse([0.2, 0.3, -0.2], -0.5)
            >>> round(float(arm.swivel(q)), 12)
            -0.5
        """
        if not isinstance(limits, str) or limits not in ("raise", "ignore"):
            raise InputError(f"limits must be 'raise' or 'ignore', got {limits!r}.",
                             argument="limits")
        hand_single = hand_rotation is None or (
            isinstance(hand_rotation, np.ndarray) and hand_rotation.shape == (3, 3)
            and self.has_hand)
        if hand_single and _is_single(wrist, swivel):
            ref: list[float] | None = None
            if q_reference is not None:
                arr = self._check_q(q_reference)
                ref = [float(v) for v in arr] if arr.shape == (self.nq,) else None
            if q_reference is None or ref is not None:
                hand = None if hand_rotation is None else hand_rotation.tolist()
                q = self._inverse_scalar_default(wrist, swivel, ref, limits, hand)
                if q is not None:
                    return q
        sol = self.inverse_all(wrist, swivel, hand_rotation)
        q = sol.q
        if q_reference is not None:
            q_ref = self._check_q(q_reference)
            diff = wrap_angle(q - q_ref[..., None, :])
            cost = np.sum(diff * diff, axis=-1)
        else:
            z = (q - self._mid) / self._half
            cost = np.sum(z * z, axis=-1)
        if limits == "raise":
            if not np.all(np.any(sol.within_limits, axis=-1)):
                bad = ~np.any(sol.within_limits, axis=-1)
                i = _first(bad, bad.shape)
                qi = q[i] if q.ndim > 2 else q
                raise self._limit_error(qi, i)
            cost = np.where(sol.within_limits, cost, np.inf)
        best = np.argmin(cost, axis=-1)
        return np.take_along_axis(q, best[..., None, None], axis=-2)[..., 0, :]

    def _limit_error(self, q_branches: np.ndarray, index: tuple) -> JointLimitError:
        """The error naming the joints that keep each branch outside the limits.

        Its data: the branch closest to the limits (smallest total excess) and, in
        it, the joint farthest outside.
        """
        parts = []
        qb_all = q_branches.reshape(-1, self.nq)
        excess = np.maximum(np.maximum(self._lo - qb_all, qb_all - self._hi), 0.0)
        for b, qb in enumerate(qb_all):
            out = [
                f"{self.joint_names[j]}={math.degrees(qb[j]):.1f} deg "
                f"[{math.degrees(self._lo[j]):.1f}, {math.degrees(self._hi[j]):.1f}]"
                for j in range(self.nq)
                if not (self._lo[j] - LIMIT_TOLERANCE <= qb[j] <= self._hi[j] + LIMIT_TOLERANCE)
            ]
            parts.append(f"branch {b}: " + ", ".join(out))
        b = int(np.argmin(excess.sum(axis=1)))
        j = int(np.argmax(excess[b]))
        return JointLimitError(
            f"no inverse-kinematics branch is inside the joint limits{_at(index)} ("
            + "; ".join(parts)
            + "); choose another swivel angle (see Arm.feasible_swivel, "
            "Arm.nearest_feasible) or pass limits='ignore'.",
            index=index, joint=self.joint_names[j], value=float(qb_all[b, j]),
            lower=float(self._lo[j]), upper=float(self._hi[j]))

    def feasible_swivel(self, wrist: Any, hand_rotation: Any = None) -> SwivelSet:
        """The exact set of swivel angles whose inverse kinematics respect the limits.

        One wrist ``(3,)``; see :func:`armposture.kinematics.feasible.feasible_swivel`.
        """
        return feasible_swivel(self, wrist, hand_rotation)

    def feasible_swivels(self, wrists: Any, hand_rotation: Any = None) -> list[SwivelSet]:
        """:meth:`feasible_swivel` of each wrist of a batch ``(..., 3)``, as a list."""
        return feasible_swivels(self, wrists, hand_rotation)

    def nearest_feasible(self, wrist: Any, swivel: float, previous: Any = None,
                         hand_rotation: Any = None) -> FeasiblePosture:
        """The posture inside the limits at the feasible swivel angle nearest ``swivel``.

        Exact, over every IK branch: see
        :func:`armposture.kinematics.feasible.nearest_feasible`.

        Example:
            >>> import armposture
            >>> arm = armposture.load_exo_ul7("right")
            >>> out = arm.nearest_feasible([0.275, -0.087, -0.175], 2.5)
            >>> out.moved, round(out.swivel, 3), bool(arm.within_limits(out.q))
            (True, 1.989, True)
        """
        return nearest_feasible(self, wrist, swivel, previous, hand_rotation)


def _is_rotation_lists(h: list) -> bool:
    """Finite, orthonormal within ``ROTATION_TOLERANCE``, determinant +1 (3x3 lists)."""
    for i in range(3):
        for j in range(i, 3):
            dot = h[0][i] * h[0][j] + h[1][i] * h[1][j] + h[2][i] * h[2][j]
            if not abs(dot - (1.0 if i == j else 0.0)) <= ROTATION_TOLERANCE:
                return False
    det = (h[0][0] * (h[1][1] * h[2][2] - h[1][2] * h[2][1])
           - h[0][1] * (h[1][0] * h[2][2] - h[1][2] * h[2][0])
           + h[0][2] * (h[1][0] * h[2][1] - h[1][1] * h[2][0]))
    return det > 0.0


def _is_single(wrist: Any, swivel: Any) -> bool:
    """Cheap test for one wrist point (a flat sequence of 3) and a scalar swivel."""
    if isinstance(wrist, np.ndarray):
        if wrist.shape != (3,):
            return False
    elif not (isinstance(wrist, list | tuple) and len(wrist) == 3
              and all(isinstance(v, float | int) for v in wrist)):
        return False
    return (isinstance(swivel, float | int) and not isinstance(swivel, bool)) or (
        isinstance(swivel, np.ndarray | np.floating | np.integer) and np.ndim(swivel) == 0
        and np.asarray(swivel).dtype.kind in "fiu")


def _first(mask: np.ndarray, shape: tuple[int, ...]) -> tuple[int, ...]:
    """Index (in ``shape``) of the first sample where the flat ``mask`` holds."""
    return first_index(np.asarray(mask).reshape(shape))


def _at(index: tuple) -> str:
    return f" at index {index}" if index else ""


def load_arm(
    urdf_path: str | Path,
    *,
    shoulder_frame: str,
    elbow_frame: str,
    wrist_frame: str,
    hand_frame: str | None = None,
    reference: Sequence[float] = DEFAULT_REFERENCE,
    locked_configuration: Any = None,
) -> Arm:
    """Load any shoulder-elbow-wrist arm from a URDF by naming its frames.

    The joints between the root and the three shoulder joints (a torso, a clavicle)
    and every joint off the arm's chain are locked at ``locked_configuration``
    (default: Pinocchio's neutral configuration).

    Args:
        urdf_path: the URDF file.
        shoulder_frame: a frame whose origin is the shoulder centre.
        elbow_frame: a frame whose origin is on the elbow axis.
        wrist_frame: a frame whose origin is the wrist centre.
        hand_frame: the frame whose rotation ``hand_rotation`` prescribes (arms with
            three wrist joints).
        reference: the swivel reference vector, in the URDF's world frame.
        locked_configuration: full-model configuration for the locked joints.

    Returns:
        The :class:`Arm`.

    Raises:
        DataFileError: the file cannot be read.
        ModelError: the chain does not have the required structure.
    """
    import pinocchio as pin

    from ..exceptions import DataFileError
    from ..model.urdf import check_urdf_physics

    if urdf_path is None:
        raise InputError("urdf_path is None; pass the path of a URDF file.")
    path = as_path(urdf_path, "urdf_path")
    if not path.is_file():
        raise DataFileError(f"URDF file not found: {path}")
    check_urdf_physics(path.read_text(encoding="utf-8", errors="replace"), str(path))
    try:
        model = pin.buildModelFromUrdf(str(path))
    except (RuntimeError, ValueError) as exc:
        raise DataFileError(f"cannot parse URDF {path}: {exc}") from None
    return Arm(model, shoulder_frame=shoulder_frame, elbow_frame=elbow_frame,
               wrist_frame=wrist_frame, hand_frame=hand_frame, reference=reference,
               locked_configuration=locked_configuration)


def _is_number(value: Any, number: float) -> bool:
    """``value == number`` for a real number; False for arrays, text and None."""
    return isinstance(value, int | float | np.floating | np.integer) and not isinstance(
        value, bool) and value == number


def load_exo_ul7(
    side: str = "right",
    *,
    body_mass: float = DEFAULT_BODY_MASS,
    height: float = DEFAULT_HEIGHT,
    upper_arm_length: float | None = None,
    forearm_length: float | None = None,
    sex: str = DEFAULT_SEX,
) -> Arm:
    """The EXO-UL7 arm with the anthropometric segment inertias of a subject.

    With the default subject (75 kg, 1.75 m, male) the committed URDF of ``urdf/`` is
    loaded; otherwise the model is generated (:mod:`armposture.model`).

    Args:
        side: ``"right"`` or ``"left"``.
        body_mass: body mass [kg].
        height: stature [m].
        upper_arm_length: ``L1`` [m]; default from the stature.
        forearm_length: ``L2`` [m]; default from the stature.
        sex: ``"male"`` or ``"female"`` (selects the anthropometric table).

    Returns:
        The :class:`Arm` (7 joints, hand frame included).
    """
    import pinocchio as pin

    from .. import model as exo

    if not isinstance(side, str) or side not in ("right", "left"):
        raise InputError(f"side must be 'right' or 'left', got {side!r}.", argument="side")
    default = (_is_number(body_mass, DEFAULT_BODY_MASS) and _is_number(height, DEFAULT_HEIGHT)
               and upper_arm_length is None and forearm_length is None
               and isinstance(sex, str) and sex == DEFAULT_SEX)
    if default:
        model = pin.buildModelFromUrdf(str(exo.default_urdf_path(side)))
    else:
        xml = exo.exo_ul7_urdf(side, body_mass=body_mass, height=height,
                               upper_arm_length=upper_arm_length,
                               forearm_length=forearm_length, sex=sex)
        model = pin.buildModelFromXML(xml)
    return Arm(model, shoulder_frame="shoulder", elbow_frame="elbow", wrist_frame="wrist",
               hand_frame="hand", side=side)
