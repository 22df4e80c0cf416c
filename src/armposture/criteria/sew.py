"""The stereographic shoulder-elbow-wrist (SEW) angle and its exact swivel conversion.

Elias and Wen (2024, "Redundancy parameterization and inverse kinematics of 7-DOF
revolute manipulators", arXiv 2307.13122, section 3; reference implementation
``sew_stereo`` of their ik-geo repository) parameterise the elbow's rotation about the
shoulder-wrist line from a reference direction that depends on the wrist direction
``w = (W - S)/|W - S|``::

    n_ref = ((w - R) x V) / |(w - R) x V|,      n_sew = (W - S) x (E - S) / |...|,
    psi   = atan2(n_sew . (w x n_ref), n_sew . n_ref),

with ``R`` (unit) the direction of the singularity and ``V`` (unit, orthogonal to
``R``) a second reference. ``n_ref`` is undefined only where ``w = R``: a half-line
from the shoulder, which can be placed where the wrist does not go, whereas the
library's swivel angle (reference ``a``, :mod:`armposture.kinematics.swivel`) is
undefined on the whole line ``w = +-a`` (the arm hanging straight down is on it).
For the EXO-UL7 :func:`exo_ul7_sew` points ``R`` medially at shoulder height: through
the neck and the other shoulder, out of the wearer's reach. (The exoskeleton's joint
limits alone exclude no direction: every ray from the shoulder has wrists with a
posture inside the limits; the body does, and the model has no body.)

Conversion, exact: both angles measure the same elbow direction ``p`` about ``w`` in
right-handed frames of the plane orthogonal to ``w``: ``p = cos(phi) u + sin(phi) v``
(the swivel frame) and ``p = cos(psi) x_c + sin(psi) y_c`` with
``x_c = n_ref x w / |n_ref x w|``, ``y_c = w x x_c`` (the paper's ``inv_kin``). So
``phi = psi + beta`` with ``beta = atan2(x_c . v, x_c . u)``, the angle of ``x_c`` in
the swivel frame.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._validation import as_array, as_broadcast_vectors, as_vectors
from ..exceptions import InputError, SingularConfigurationError
from ..kinematics import DEFAULT_REFERENCE, swivel_frame, wrap_angle

__all__ = ["StereographicSEW", "exo_ul7_sew"]

#: Tolerance of the singular half-line and of degenerate cross products [-].
SEW_TOLERANCE = 1e-9


def _unit(v: np.ndarray, what: str) -> np.ndarray:
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    if np.any(n <= SEW_TOLERANCE):
        raise SingularConfigurationError(f"the stereographic SEW angle is undefined: {what}.")
    return v / n


class StereographicSEW:
    """The stereographic SEW angle for a singular direction ``R`` and a reference ``V``.

    Args:
        singular_direction: ``R``, shape ``(3,)`` (normalised here), base frame.
        reference: ``V``, shape ``(3,)``, orthogonal to ``R`` (normalised here).

    Raises:
        InputError: zero vectors, or ``V`` not orthogonal to ``R`` (|cos| > 1e-9).
    """

    def __init__(self, singular_direction: Any, reference: Any) -> None:
        r = as_vectors(singular_direction, "singular_direction")
        v = as_vectors(reference, "reference")
        if r.shape != (3,) or v.shape != (3,):
            raise InputError("singular_direction and reference must have shape (3,).",
                             argument="singular_direction")
        if np.linalg.norm(r) == 0.0 or np.linalg.norm(v) == 0.0:
            raise InputError("singular_direction and reference must be non-zero.",
                             argument="reference")
        self.R = r / np.linalg.norm(r)
        self.V = v / np.linalg.norm(v)
        if abs(float(self.R @ self.V)) > 1e-9:
            raise InputError("reference V must be orthogonal to singular_direction R "
                             f"(cos = {float(self.R @ self.V):.3g}).", argument="reference")

    def _frame(self, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(x_c, y_c)`` of the paper's ``inv_kin`` for unit wrist directions ``(..., 3)``."""
        n_ref = _unit(np.cross(w - self.R, self.V),
                      "the shoulder-wrist direction is its singular direction R")
        x_c = _unit(np.cross(n_ref, w), "n_ref is along the shoulder-wrist direction")
        return x_c, np.cross(w, x_c)

    def angle(self, shoulder: Any, elbow: Any, wrist: Any) -> np.ndarray:
        """The SEW angle ``psi`` [rad] of points ``(..., 3)`` [m] (the paper's ``fwd_kin``).

        Raises:
            SingularConfigurationError: the wrist direction along ``R``, or the elbow
                on the shoulder-wrist line.
        """
        s, e, w = as_broadcast_vectors(shoulder=shoulder, elbow=elbow, wrist=wrist)
        pe, pw = e - s, w - s
        w_hat = _unit(pw, "the wrist is at the shoulder")
        n_sew = _unit(np.cross(pw, pe), "the elbow is on the shoulder-wrist line")
        n_ref = _unit(np.cross(w_hat - self.R, self.V),
                      "the shoulder-wrist direction is its singular direction R")
        return np.arctan2(np.sum(n_sew * np.cross(w_hat, n_ref), axis=-1),
                          np.sum(n_sew * n_ref, axis=-1))

    def elbow_direction(self, shoulder: Any, wrist: Any, psi: Any) -> np.ndarray:
        """The unit elbow direction orthogonal to the shoulder-wrist line for ``psi``.

        The paper's ``inv_kin``: ``k = x_c cos(psi) + y_c sin(psi)``, shape ``(..., 3)``.
        """
        s, w = as_broadcast_vectors(shoulder=shoulder, wrist=wrist)
        x_c, y_c = self._frame(_unit(w - s, "the wrist is at the shoulder"))
        p = as_array(psi, "psi", finite=False)[..., None]
        return x_c * np.cos(p) + y_c * np.sin(p)

    def offset(self, shoulder: Any, wrist: Any,
               reference: Any = DEFAULT_REFERENCE) -> np.ndarray:
        """``beta = phi - psi`` [rad] at these wrists: the angle of ``x_c`` in the swivel frame."""
        n, u, v = swivel_frame(shoulder, wrist, reference)
        x_c, _ = self._frame(n)
        return np.arctan2(np.sum(x_c * v, axis=-1), np.sum(x_c * u, axis=-1))

    def from_swivel(self, swivel: Any, shoulder: Any, wrist: Any,
                    reference: Any = DEFAULT_REFERENCE) -> np.ndarray:
        """The SEW angle ``psi = wrap(phi - beta)`` [rad] of swivel angles ``phi`` [rad]."""
        phi = as_array(swivel, "swivel", finite=False)
        return wrap_angle(phi - self.offset(shoulder, wrist, reference))

    def to_swivel(self, psi: Any, shoulder: Any, wrist: Any,
                  reference: Any = DEFAULT_REFERENCE) -> np.ndarray:
        """The swivel angle ``phi = wrap(psi + beta)`` [rad] of SEW angles ``psi`` [rad].

        Raises:
            SingularConfigurationError: where the swivel angle itself is undefined (the
                shoulder-wrist line along ``reference``).
        """
        psi = as_array(psi, "psi", finite=False)
        return wrap_angle(psi + self.offset(shoulder, wrist, reference))


def exo_ul7_sew(side: str = "right") -> StereographicSEW:
    """The stereographic SEW angle for the EXO-UL7: singular half-line into the chest.

    ``R`` points medially at shoulder height (``-x`` for the right arm, ``+x`` for the
    left one): through the neck and the other shoulder, where the wearer's wrist does
    not go (the joint limits alone would allow it); ``V = (0, 0, -1)`` (down), so that
    for the arm reaching forward ``psi`` and the swivel angle have the same zero.
    """
    if not isinstance(side, str) or side not in ("right", "left"):
        raise InputError(f"side must be 'right' or 'left', got {side!r}.", argument="side")
    return StereographicSEW([-1.0 if side == "right" else 1.0, 0.0, 0.0], [0.0, 0.0, -1.0])
