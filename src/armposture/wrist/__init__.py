"""Wrist pointing: rotation vectors, Donders surfaces, gimbals and the InMotion3 robot."""

from .donders import DondersFit, fit_donders
from .gimbals import fick_matrix, fick_rotvec, helmholtz_matrix, helmholtz_rotvec, robot_matrix
from .rotations import (
    matrix_from_quat_wxyz,
    matrix_from_rotvec,
    quat_wxyz_from_matrix,
    quat_wxyz_from_rotvec,
    rotvec_from_matrix,
    rotvec_from_quat_wxyz,
)

__all__ = [
    "DondersFit",
    "fit_donders",
    "fick_matrix",
    "fick_rotvec",
    "helmholtz_matrix",
    "helmholtz_rotvec",
    "robot_matrix",
    "matrix_from_quat_wxyz",
    "matrix_from_rotvec",
    "quat_wxyz_from_matrix",
    "quat_wxyz_from_rotvec",
    "rotvec_from_matrix",
    "rotvec_from_quat_wxyz",
]
