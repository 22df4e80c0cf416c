"""Joint angles of many swivel angles of one wrist position, from one IK solution.

For a fixed wrist centre ``W`` every arm posture is one posture turned about the
shoulder-wrist axis ``n``: changing the swivel angle turns the upper arm (and the
forearm with it) about ``n`` while the elbow angle stays. :class:`armposture.fan.Fan`
evaluates the library's inverse-kinematics kernel along that circle in one
vectorised pass; :class:`SwivelFan` adapts it to the criteria (shoulder and elbow
angles continuous with the previous step). Criterion II searches the whole swivel
circle with it at every time step, and Criterion I's brute force every grid.

Tested against :meth:`Arm.inverse` (same joint angles to 1e-9 rad, same swivel).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ..exceptions import ModelError
from ..kinematics.fan import Fan
from ..kinematics.geometry import check_arm

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = ["SwivelFan"]


class SwivelFan:
    """Joints 1-4 of many swivel angles of one wrist, continuous with a reference.

    A thin adapter over :class:`armposture.fan.Fan` (the library's one inverse
    kinematics kernel, evaluated along the elbow circle) that returns the shoulder
    and elbow angles unwrapped to lie within pi of the reference, as finite
    differences along a trajectory need.

    Args:
        arm: an :class:`armposture.Arm` whose joints 1-3 are the shoulder and joint 4
            the elbow.
    """

    def __init__(self, arm: Arm) -> None:
        check_arm(arm)
        if arm.nq < 4:
            raise ModelError("the arm model needs at least 4 joints (3 shoulder, 1 elbow).")
        self.arm = arm
        self.lo = np.asarray(arm.lower_limits, dtype=float)[:4]
        self.hi = np.asarray(arm.upper_limits, dtype=float)[:4]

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
        return q_ref[:4], Fan(self.arm, wrist, q_ref[: self.arm.nq], phi_ref)

    def angles(self, context, swivels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`joint_angles` for a context of :meth:`prepare`."""
        q_ref, fan = context
        q, within = fan.angles(swivels)
        q = q[:, :4]
        # [-pi, pi) idiom kept (not wrap_angle's (-pi, pi]): Criterion II's bits
        q = q_ref + np.remainder(q - q_ref + math.pi, 2.0 * math.pi) - math.pi
        return q, within

    def within(self, q: np.ndarray) -> np.ndarray:
        """Joints 1-4 inside the limits, allowing a shift by 2 pi, ``(N,)``."""
        shifted = self.lo + np.mod(q - self.lo + 1e-9, 2.0 * math.pi) - 1e-9
        return np.all(shifted <= self.hi + 1e-9, axis=1)

    def wrap_into_limits(self, q: np.ndarray) -> np.ndarray:
        """Joints 1-4 shifted by multiples of 2 pi into the limits where possible."""
        shifted = self.lo + np.mod(q - self.lo + 1e-9, 2.0 * math.pi) - 1e-9
        return np.where(shifted <= self.hi + 1e-9, shifted, q)


def postures(
    arm: Arm, wrist: np.ndarray, swivel: np.ndarray, *, on_infeasible: str = "raise",
    resolution: float | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint angles of swivel angles, optionally moved to the nearest feasible angle.

    Args:
        arm: the arm.
        wrist: wrist centres ``(n, 3)`` [m].
        swivel: swivel angles ``(n,)`` [rad].
        on_infeasible: ``"raise"`` (a sample with no posture inside the joint
            limits raises :class:`~armposture.exceptions.JointLimitError`) or
            ``"nearest"`` (the exactly nearest feasible angle over every IK branch,
            :meth:`~armposture.kinematics.arm.Arm.nearest_feasible`; flagged).
        resolution: ignored (the search is exact); kept for old callers.

    Returns:
        ``(q (n, nq), swivel (n,), clamped (n,))``: the joint angles (wrist joints
        0), the swivel angles used, and which samples were moved.

    Raises:
        JointLimitError: see ``on_infeasible``; ``index`` is the sample.
    """
    from ..exceptions import InputError, JointLimitError

    if on_infeasible not in ("raise", "nearest"):
        raise InputError(f"on_infeasible must be 'raise' or 'nearest', got {on_infeasible!r}.",
                         argument="on_infeasible")
    wrist = np.asarray(wrist, dtype=float)
    swivel = np.array(swivel, dtype=float)
    q = np.zeros((wrist.shape[0], arm.nq))
    clamped = np.zeros(wrist.shape[0], dtype=bool)
    for i, (w, phi) in enumerate(zip(wrist, swivel, strict=True)):
        try:
            if on_infeasible == "raise":
                q[i] = arm.inverse(w, float(phi))
                continue
            out = arm.nearest_feasible(w, float(phi))
        except JointLimitError as exc:
            raise JointLimitError(f"sample {i}: {exc}", index=i, argument=exc.argument,
                                  joint=exc.joint, value=exc.value, lower=exc.lower,
                                  upper=exc.upper) from None
        q[i], swivel[i], clamped[i] = out.q, out.swivel, out.moved
    return q, swivel, clamped
