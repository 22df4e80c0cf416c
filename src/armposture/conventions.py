"""Every convention of armposture, written down once.

Each constant is used by the code that it describes and checked by a test
(``tests/kinematics``, ``tests/model``, ``tests/wrist``).
"""

from __future__ import annotations

__all__ = [
    "BASE_FRAME",
    "GRAVITY",
    "SWIVEL_REFERENCE",
    "SWIVEL_SIGN",
    "DH_CONVENTION",
    "ROTATION_VECTOR",
    "QUATERNION_ORDER",
    "UNITS",
]

#: The EXO-UL7 base frame (every position of ``Arm`` for the EXO-UL7).
BASE_FRAME = (
    "origin at the shoulder centre (the three shoulder axes meet there); x to the "
    "subject's right, y forward (anterior), z up (superior); the same for both arms"
)

#: Gravity in the base frame [m/s^2].
GRAVITY: tuple[float, float, float] = (0.0, 0.0, -9.81)

#: The swivel reference vector ``a`` (Badler and Tolani), in the base frame.
SWIVEL_REFERENCE: tuple[float, float, float] = (0.0, 0.0, -1.0)

#: Sign of the swivel angle.
SWIVEL_SIGN = (
    "phi = atan2((E - S).v, (E - S).u) with n = (W - S)/|W - S|, u = a projected "
    "orthogonally to n, v = n x u: phi = 0 is the lowest elbow, positive phi turns "
    "the elbow about n by the right-hand rule. Right arm reaching forward: a laterally "
    "raised elbow is negative; left arm: positive (phi_left = -phi_right)"
)

#: Denavit-Hartenberg variant of the EXO-UL7 model.
DH_CONVENTION = (
    "modified DH (Craig): T = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i + offset_i) "
    "Tz(d_i); Table 2 of paper 004 with d3 = +-L1 and d5 = +-L2 (printed one row off)"
)

#: Rotation vectors (paper 000, eq 1).
ROTATION_VECTOR = "r = tan(theta / 2) * axis (Rodrigues/Gibbs vector), not scipy's theta * axis"

#: Quaternion component order.
QUATERNION_ORDER = "(w, x, y, z), scalar first; names say quat_wxyz"

#: Units inside the library.
UNITS = "SI and radians inside; degrees only in CLI options, reports and plots (names end _deg)"
