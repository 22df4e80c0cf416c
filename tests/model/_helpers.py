"""Independent kinematics for the model tests (written from the paper, not from the code)."""

from __future__ import annotations

import math

import numpy as np

PI = math.pi
DEG = math.pi / 180.0


def rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def tx(x: float) -> np.ndarray:
    t = np.eye(4)
    t[0, 3] = x
    return t


def tz(z: float) -> np.ndarray:
    t = np.eye(4)
    t[2, 3] = z
    return t


# Table 1 and Table 2 of paper 004, typed in again here.
BASE_DEG = {"left": (132.5, 45.0, 90.0), "right": (132.5, -45.0, 90.0)}
ALPHA = {
    "left": [PI / 2, PI / 2, PI / 2, PI / 2, -PI / 2, -PI / 2, PI / 2],
    "right": [PI / 2, PI / 2, -PI / 2, -PI / 2, PI / 2, -PI / 2, PI / 2],
}
OFFSET = {
    "left": [PI - 32.94 * DEG, PI / 2 - 28.54 * DEG, PI - 53.6 * DEG, 0, -PI / 2, PI / 2, PI],
    "right": [-32.94 * DEG, -PI / 2 - 28.54 * DEG, -PI - 53.6 * DEG, 0, PI / 2, PI / 2, PI],
}


def t_base(side: str) -> np.ndarray:
    ax, ay, az = (v * DEG for v in BASE_DEG[side])
    return rx(ax) @ ry(ay) @ rz(az)


def d_column(side: str, l1: float, l2: float, printed: bool = False) -> list[float]:
    sign = 1.0 if side == "left" else -1.0
    d = [0.0] * 7
    if printed:  # Table 2 as printed: L1 in row 4, L2 in row 6
        d[3], d[5] = sign * l1, sign * l2
    else:  # armposture: rows 3 and 5
        d[2], d[4] = sign * l1, sign * l2
    return d


def frames(side: str, q, l1: float, l2: float, *, printed: bool = False, base: bool = True):
    """DH frames 0..7 as a list of 4x4 (modified DH: Rx(alpha) Tx(a) Rz(theta) Tz(d))."""
    d = d_column(side, l1, l2, printed)
    out = [t_base(side) if base else np.eye(4)]
    for i in range(7):
        out.append(out[-1] @ rx(ALPHA[side][i]) @ tx(0.0) @ rz(q[i] + OFFSET[side][i]) @ tz(d[i]))
    return out
