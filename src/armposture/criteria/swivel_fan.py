"""Joint angles of many swivel angles of one wrist position, from one IK solution.

For a fixed wrist centre ``W`` every arm posture is one posture turned about the
shoulder-wrist axis ``n``: changing the swivel angle by ``delta`` turns the upper
arm (and the forearm with it) by ``delta`` about ``n`` while the elbow angle stays.
So from one inverse-kinematics solution ``q_ref`` (:meth:`armposture.Arm.inverse`,
one call) the shoulder orientation of any swivel angle is
``R(phi) = Rot(n, phi - phi_ref) R(q_ref)``, and its three shoulder angles follow
from an Euler decomposition over the model's own joint placements and axes
(Paden-Kahan subproblems 1 and 2). The branch of the shoulder decomposition is
the one of ``q_ref`` (continuity along a trajectory). All of it is NumPy over the
candidates, a few tens of microseconds for a hundred of them, where a batched
:meth:`Arm.inverse` costs close to a millisecond: Criterion II searches the whole
swivel circle with it at every time step.

Tested against :meth:`Arm.inverse` (same joint angles to 1e-9 rad, same swivel).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..exceptions import ModelError
from .symbolic_dynamics import _axis_of

__all__ = ["SwivelFan"]


def _turn_const(axis: np.ndarray, vec: np.ndarray, cos: np.ndarray, sin: np.ndarray):
    """A constant ``vec`` turned about a constant unit ``axis`` by many angles.

    Components of ``vec cos + (axis x vec) sin + axis (axis . vec)(1 - cos)``.
    """
    ax, ay, az = (float(v) for v in axis)
    vx, vy, vz = (float(v) for v in vec)
    kv = ax * vx + ay * vy + az * vz
    kxv = (ay * vz - az * vy, az * vx - ax * vz, ax * vy - ay * vx)
    par = (ax * kv, ay * kv, az * kv)
    perp = (vx - par[0], vy - par[1], vz - par[2])
    return tuple(perp[i] * cos + kxv[i] * sin + par[i] for i in range(3))


def _turn_c(axis: np.ndarray, vx, vy, vz, cos, sin):
    """Vectors ``(vx, vy, vz)`` (arrays) turned about a constant unit axis, components."""
    kx, ky, kz = float(axis[0]), float(axis[1]), float(axis[2])
    kv = (kx * vx + ky * vy + kz * vz) * (1.0 - cos)
    return (vx * cos + (ky * vz - kz * vy) * sin + kx * kv,
            vy * cos + (kz * vx - kx * vz) * sin + ky * kv,
            vz * cos + (kx * vy - ky * vx) * sin + kz * kv)


class SwivelFan:
    """Precomputed shoulder geometry of an arm for :meth:`joint_angles`.

    Args:
        arm: an :class:`armposture.Arm` whose joints 1-3 are the shoulder (axes
            meeting at the shoulder centre) and joint 4 the elbow.
    """

    def __init__(self, arm: Any) -> None:
        model = arm.model
        if model.njoints < 5:
            raise ModelError("the arm model needs at least 4 joints (3 shoulder, 1 elbow).")
        self.arm = arm
        self.P = [np.asarray(model.jointPlacements[i].rotation) for i in (1, 2, 3)]
        self.a = [_axis_of(model.joints[i]) for i in (1, 2, 3)]
        self.lo = np.asarray(arm.lower_limits, dtype=float)[:4]
        self.hi = np.asarray(arm.upper_limits, dtype=float)[:4]
        self.shoulder = np.asarray(arm.shoulder, dtype=float)
        a1, a2, a3 = self.a
        p2, p3 = self.P[1], self.P[2]
        self._b = p3 @ a3  # third axis seen in frame 2 (before joint 2 turns)
        self._d = p2.T @ a1  # first axis seen in frame 2
        b, d = self._b, self._d
        self._A = float(d @ b - (a2 @ d) * (a2 @ b))
        self._B = float(d @ np.cross(a2, b))
        self._C0 = float((a2 @ d) * (a2 @ b))
        # a vector orthogonal to a3 for subproblem 1 of q3
        trial = np.array([1.0, 0.0, 0.0]) if abs(a3[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        self._p3 = trial - (trial @ a3) * a3
        self._p3 /= np.linalg.norm(self._p3)
        self._prepare()
        self._eye = np.eye(3)
        self._k = []
        for a in self.a:
            k = np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
            self._k.append((k, k @ k))

    def _shoulder_rotation(self, q3: np.ndarray) -> np.ndarray:
        """World orientation of frame 3 for shoulder angles ``(3,)`` -> ``(3, 3)``."""
        r = np.eye(3)
        for i in range(3):
            k, k2 = self._k[i]
            t = float(q3[i])
            r = r @ self.P[i] @ (self._eye + math.sin(t) * k + (1.0 - math.cos(t)) * k2)
        return r

    def _q2_roots(self, rhs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        base = math.atan2(self._B, self._A)
        amp = math.hypot(self._A, self._B)
        c = np.clip((rhs - self._C0) / amp, -1.0, 1.0)  # rounding at the gimbal lock only
        half = np.arccos(c)
        return base + half, base - half

    def _prepare(self) -> None:
        """Constant vectors of the component-wise decomposition."""
        a1, a2, _ = self.a
        p2, p3 = self.P[1], self.P[2]
        b = self._b
        self._ec = p2 @ (b - a2 * (a2 @ b))  # e = P2 Rot(a2, q2) b = ec c2 + es s2 + e0
        self._es = p2 @ np.cross(a2, b)
        self._e0 = p2 @ (a2 * (a2 @ b))
        self._ea = (float(self._ec @ a1), float(self._es @ a1), float(self._e0 @ a1))
        self._y_dot = p3 @ self._p3  # y . p3 with y = P3^T z  ->  z . (P3 p3)
        self._y_cross = p3 @ np.cross(self.a[2], self._p3)  # (p3 x y) . a3 = z . P3 (a3 x p3)

    def _decompose(self, cx, cy, cz, xx, xy, xz, root: int):
        """Shoulder angles from ``c = X a3`` and ``x = X p3`` in components (arrays).

        ``X = P1^T R`` with ``R`` the world orientation of frame 3.
        """
        a1, a2, _ = self.a
        ca1 = cx * a1[0] + cy * a1[1] + cz * a1[2]
        q2 = self._q2_roots(ca1)[root]
        c2, s2 = np.cos(q2), np.sin(q2)
        ec, es, e0 = self._ec, self._es, self._e0
        ex = ec[0] * c2 + es[0] * s2 + e0[0]
        ey = ec[1] * c2 + es[1] * s2 + e0[1]
        ez = ec[2] * c2 + es[2] * s2 + e0[2]
        ea1 = self._ea[0] * c2 + self._ea[1] * s2 + self._ea[2]
        # subproblem 1: Rot(a1, q1) e = c
        det = (a1[0] * (ey * cz - ez * cy) + a1[1] * (ez * cx - ex * cz)
               + a1[2] * (ex * cy - ey * cx))
        q1 = np.arctan2(det, ex * cx + ey * cy + ez * cz - ea1 * ca1)
        # z = Rot(a2, -q2) P2^T Rot(a1, -q1) x;  Rot(a3, q3) p3 = P3^T z
        c1, s1 = np.cos(q1), np.sin(q1)
        zx, zy, zz = _turn_c(a1, xx, xy, xz, c1, -s1)
        p2 = self.P[1]
        wx = p2[0, 0] * zx + p2[1, 0] * zy + p2[2, 0] * zz
        wy = p2[0, 1] * zx + p2[1, 1] * zy + p2[2, 1] * zz
        wz = p2[0, 2] * zx + p2[1, 2] * zy + p2[2, 2] * zz
        zx, zy, zz = _turn_c(a2, wx, wy, wz, c2, -s2)
        yd, yc = self._y_dot, self._y_cross
        q3 = np.arctan2(zx * yc[0] + zy * yc[1] + zz * yc[2], zx * yd[0] + zy * yd[1] + zz * yd[2])
        return q1, q2, q3

    def _root_of(self, q_ref: np.ndarray, c_ref: np.ndarray) -> int:
        """Which root of subproblem 2 is the second shoulder angle of ``q_ref``."""
        r0, r1 = self._q2_roots(np.array([c_ref @ self.a[0]]))
        d0 = abs(math.remainder(float(r0[0]) - q_ref[1], 2.0 * math.pi))
        d1 = abs(math.remainder(float(r1[0]) - q_ref[1], 2.0 * math.pi))
        return 0 if d0 <= d1 else 1

    def joint_angles(
        self, wrist: np.ndarray, q_ref: np.ndarray, swivels: np.ndarray,
        phi_ref: float | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Joints 1-4 for swivel angles of one wrist, from a solution ``q_ref``.

        Args:
            wrist: the wrist centre ``(3,)`` [m] of ``q_ref``.
            q_ref: a joint solution for that wrist, ``(>= 4,)`` [rad].
            swivels: candidate swivel angles ``(N,)`` [rad].
            phi_ref: the swivel angle of ``q_ref`` if known (else computed).

        Returns:
            ``(q (N, 4), within_limits (N,))``; angles unwrapped to lie within pi of
            ``q_ref`` and flagged against the joint limits (modulo 2 pi).
        """
        return self.angles(self.prepare(wrist, q_ref, phi_ref), swivels)

    def prepare(self, wrist: np.ndarray, q_ref: np.ndarray, phi_ref: float | None = None):
        """The per-wrist part of :meth:`joint_angles`, to reuse for several candidate sets.

        Returns:
            An opaque context for :meth:`angles`.
        """
        q_ref = np.asarray(q_ref, dtype=float)
        if phi_ref is None:
            phi_ref = float(self.arm.swivel(q_ref))
        n = np.asarray(wrist, dtype=float) - self.shoulder
        n = n / np.linalg.norm(n)
        r_ref = self._shoulder_rotation(q_ref[:3])
        p1t = self.P[0].T
        ca = p1t @ (r_ref @ self.a[2])
        cp = p1t @ (r_ref @ self._p3)
        return (q_ref, float(phi_ref), p1t @ n, ca, cp, self._root_of(q_ref, ca))

    def angles(self, context, swivels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`joint_angles` for a context of :meth:`prepare`."""
        q_ref, phi_ref, n1, ca, cp, root = context
        swivels = np.atleast_1d(np.asarray(swivels, dtype=float))
        delta = swivels - phi_ref
        cd, sd = np.cos(delta), np.sin(delta)
        c = _turn_const(n1, ca, cd, sd)
        x = _turn_const(n1, cp, cd, sd)
        q1, q2, q3 = self._decompose(*c, *x, root)
        q = np.empty((swivels.size, 4))
        q[:, 0], q[:, 1], q[:, 2], q[:, 3] = q1, q2, q3, q_ref[3]
        q[:, :3] = q_ref[:3] + np.remainder(q[:, :3] - q_ref[:3] + math.pi, 2.0 * math.pi) - math.pi
        return q, self.within(q)

    def within(self, q: np.ndarray) -> np.ndarray:
        """Joints 1-4 inside the limits, allowing a shift by 2 pi, ``(N,)``."""
        shifted = self.lo + np.mod(q - self.lo + 1e-9, 2.0 * math.pi) - 1e-9
        return np.all(shifted <= self.hi + 1e-9, axis=1)

    def wrap_into_limits(self, q: np.ndarray) -> np.ndarray:
        """Joints 1-4 shifted by multiples of 2 pi into the limits where possible."""
        shifted = self.lo + np.mod(q - self.lo + 1e-9, 2.0 * math.pi) - 1e-9
        return np.where(shifted <= self.hi + 1e-9, shifted, q)


def postures(
    arm: Any, wrist: np.ndarray, swivel: np.ndarray, *, on_infeasible: str = "raise",
    resolution: float = math.pi / 360,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint angles of swivel angles, optionally moved to the nearest feasible angle.

    Args:
        arm: an :class:`armposture.Arm`.
        wrist: wrist centres ``(n, 3)`` [m].
        swivel: swivel angles ``(n,)`` [rad].
        on_infeasible: ``"raise"`` (a sample with no posture inside the joint
            limits raises :class:`~armposture.exceptions.JointLimitError`) or
            ``"nearest"`` (the nearest grid angle, step ``resolution``, whose
            posture is inside the limits; flagged).
        resolution: grid step of the ``"nearest"`` search [rad].

    Returns:
        ``(q (n, nq), swivel (n,), clamped (n,))``: the joint angles (wrist joints
        0), the swivel angles used, and which samples were moved.

    Raises:
        JointLimitError: see ``on_infeasible``.
    """
    from ..exceptions import JointLimitError

    wrist = np.asarray(wrist, dtype=float)
    swivel = np.array(swivel, dtype=float)
    q = np.zeros((wrist.shape[0], arm.nq))
    clamped = np.zeros(wrist.shape[0], dtype=bool)
    fan = None
    for i, (w, phi) in enumerate(zip(wrist, swivel, strict=True)):
        try:
            q[i] = arm.inverse(w, float(phi))
            continue
        except JointLimitError as exc:
            if on_infeasible == "raise":
                raise JointLimitError(f"sample {i}: {exc}") from None
        if fan is None:
            fan = SwivelFan(arm)
            n = int(math.ceil(2 * math.pi / resolution))
            grid = -math.pi + np.arange(n) * (2 * math.pi / n)
        q0 = np.asarray(arm.inverse(w, float(phi), limits="ignore"))
        q4, ok = fan.joint_angles(w, q0, grid, float(phi))
        if not ok.any():
            raise JointLimitError(f"sample {i}: no swivel angle inside the joint limits for "
                                  f"wrist {w.tolist()}.")
        dist = np.abs(np.remainder(grid - phi + math.pi, 2 * math.pi) - math.pi)
        k = int(np.argmin(np.where(ok, dist, np.inf)))
        q[i, :4] = fan.wrap_into_limits(q4[k:k + 1])[0]
        swivel[i] = grid[k]
        clamped[i] = True
    return q, swivel, clamped
