"""Segment lengths, masses, centres of mass and inertias of the arm from mass and height.

Source: P. de Leva (1996), "Adjustments to Zatsiorsky-Seluyanov's segment inertia
parameters", Journal of Biomechanics 29(9):1223-1230, **Table 4** (adjusted
Zatsiorsky-Seluyanov parameters, gamma-ray scanning of 100 young adults):

* segment endpoints: upper arm from the shoulder joint centre (SJC) to the elbow
  joint centre (EJC); forearm from EJC to the wrist joint centre (WJC); hand from
  WJC to the third metacarpale (MET3);
* mass as a fraction of body mass;
* centre of mass as a fraction of the segment length from the proximal endpoint;
* radii of gyration about the centre of mass as fractions of the segment length,
  about the sagittal, transverse and longitudinal axes;
* mean segment lengths of the sample, at the mean statures 1741 mm (males) and
  1735 mm (females); armposture scales them by ``height / stature``.

Axes of the radii. de Leva names them after the axes, not the planes: the
*sagittal* axis is the anteroposterior axis, the *transverse* axis the mediolateral
axis and the *longitudinal* axis runs along the segment, all in the anatomical
position. (The paper does not draw them; for the arm the two transverse radii
differ by a few percent, so the choice barely matters.)

Paper 004 (section 2.4) says the arm is on average 4.8 % of body weight; Table 4
gives 4.94 % (male) and 4.49 % (female): ``tests/model`` compares them.

The male values were checked against three independent public transcriptions of
Table 4; the female segment lengths (275.1, 264.3, 78.0 mm) could not be checked
against a second copy of the table.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .._validation import as_float
from ..exceptions import InputError, NonFiniteError, ShapeError

__all__ = [
    "SEXES",
    "DEFAULT_BODY_MASS",
    "DEFAULT_HEIGHT",
    "DEFAULT_SEX",
    "SEGMENTS",
    "DeLevaRow",
    "DE_LEVA_1996_TABLE4",
    "REFERENCE_STATURE",
    "SegmentInertia",
    "segment_lengths",
    "segment_inertias",
    "check_body_mass",
    "check_height",
    "check_segment_length",
    "SEGMENT_RANGE",
]

SEXES: tuple[str, str] = ("male", "female")

#: The default subject: the committed files ``urdf/exo_ul7_{right,left}.urdf`` and
#: the default of every function that takes a body.
DEFAULT_BODY_MASS = 75.0  # [kg]
DEFAULT_HEIGHT = 1.75  # [m]
DEFAULT_SEX = "male"
SEGMENTS: tuple[str, str, str] = ("upper_arm", "forearm", "hand")


class DeLevaRow(NamedTuple):
    """One row of de Leva (1996) Table 4.

    Attributes:
        mass_fraction: segment mass / body mass [-].
        com_fraction: CoM distance from the proximal endpoint / segment length [-].
        r_sagittal: radius of gyration about the anteroposterior axis / length [-].
        r_transverse: radius of gyration about the mediolateral axis / length [-].
        r_longitudinal: radius of gyration about the segment axis / length [-].
        length: mean segment length of the sample [m].
    """

    mass_fraction: float
    com_fraction: float
    r_sagittal: float
    r_transverse: float
    r_longitudinal: float
    length: float


#: de Leva (1996) Table 4, arm segments (percentages written as fractions, mm as m).
DE_LEVA_1996_TABLE4: dict[str, dict[str, DeLevaRow]] = {
    "male": {
        "upper_arm": DeLevaRow(0.0271, 0.5772, 0.285, 0.269, 0.158, 0.2817),
        "forearm": DeLevaRow(0.0162, 0.4574, 0.276, 0.265, 0.121, 0.2689),
        "hand": DeLevaRow(0.0061, 0.7900, 0.628, 0.513, 0.401, 0.0862),
    },
    "female": {
        "upper_arm": DeLevaRow(0.0255, 0.5754, 0.278, 0.260, 0.148, 0.2751),
        "forearm": DeLevaRow(0.0138, 0.4559, 0.261, 0.257, 0.094, 0.2643),
        "hand": DeLevaRow(0.0056, 0.7474, 0.531, 0.454, 0.335, 0.0780),
    },
}

#: Mean stature of de Leva's samples [m], to which the Table 4 lengths belong.
REFERENCE_STATURE: dict[str, float] = {"male": 1.741, "female": 1.735}

# Plausible adult ranges checked at the public boundary (wide on purpose: they
# catch unit mistakes such as a height in cm or a mass in g, not unusual people).
_MASS_RANGE = (20.0, 300.0)  # [kg]
_HEIGHT_RANGE = (1.0, 2.5)  # [m]
#: Plausible upper-arm and forearm length [m] (shoulder to elbow, elbow to wrist
#: centre): the range :func:`check_segment_length` accepts.
SEGMENT_RANGE: tuple[float, float] = (0.1, 0.6)


@dataclass(frozen=True)
class SegmentInertia:
    """Inertial parameters of one segment.

    The segment axis runs from the proximal joint centre to the distal endpoint; the
    centre of mass lies on it. The principal axes are the anatomical ones of the
    segment in the anatomical position (see the module docstring).

    Attributes:
        name: ``"upper_arm"``, ``"forearm"`` or ``"hand"``.
        mass: [kg].
        length: proximal to distal endpoint [m].
        com_distance: CoM distance from the proximal endpoint along the axis [m].
        inertia_sagittal: about the anteroposterior axis through the CoM [kg m^2].
        inertia_transverse: about the mediolateral axis through the CoM [kg m^2].
        inertia_longitudinal: about the segment axis through the CoM [kg m^2].
    """

    name: str
    mass: float
    length: float
    com_distance: float
    inertia_sagittal: float
    inertia_transverse: float
    inertia_longitudinal: float

    @property
    def principal_inertia(self) -> np.ndarray:
        """``(sagittal, transverse, longitudinal)`` moments about the CoM [kg m^2], (3,)."""
        return np.array([self.inertia_sagittal, self.inertia_transverse, self.inertia_longitudinal])


def _check_scalar(value: object, name: str, unit: str, bounds: tuple[float, float]) -> float:
    if value is None:
        raise InputError(f"{name} is None; pass a number [{unit}].")
    try:
        x = as_float(value, name, unit=unit)  # text, complex, bool, arrays, NaN, inf refused
    except NonFiniteError:
        raise
    except InputError as exc:  # not one real number
        raise ShapeError(str(exc)) from None
    lo, hi = bounds
    if not lo <= x <= hi:
        raise InputError(
            f"{name} = {x!r} {unit} is outside the plausible range [{lo}, {hi}] {unit}; "
            f"check the unit."
        )
    return x


def check_body_mass(body_mass: object) -> float:
    """Validate a body mass [kg] (finite, 20-300 kg) and return it as a float."""
    return _check_scalar(body_mass, "body_mass", "kg", _MASS_RANGE)


def check_height(height: object) -> float:
    """Validate a body height [m] (finite, 1.0-2.5 m) and return it as a float."""
    return _check_scalar(height, "height", "m", _HEIGHT_RANGE)


def check_segment_length(length: object, name: str) -> float:
    """Validate an upper-arm or forearm length [m] (finite, 0.1-0.6 m)."""
    return _check_scalar(length, name, "m", SEGMENT_RANGE)


def _check_sex(sex: object) -> str:
    if not isinstance(sex, str) or sex not in SEXES:
        raise InputError(f"sex must be 'male' or 'female' (de Leva 1996 Table 4), got {sex!r}.")
    return str(sex)


def segment_lengths(height: float, sex: str = DEFAULT_SEX) -> dict[str, float]:
    """Segment lengths [m] scaled from de Leva's Table 4 by ``height / stature``.

    Args:
        height: body height [m].
        sex: ``"male"`` or ``"female"``.

    Returns:
        ``{"upper_arm": L1, "forearm": L2, "hand": L_hand}`` [m]; the hand length
        is wrist centre to third metacarpale.

    Example:
        >>> round(segment_lengths(1.741)["upper_arm"], 4)
        0.2817
    """
    height = check_height(height)
    sex = _check_sex(sex)
    scale = height / REFERENCE_STATURE[sex]
    return {name: row.length * scale for name, row in DE_LEVA_1996_TABLE4[sex].items()}


def segment_inertias(
    body_mass: float,
    height: float,
    sex: str = DEFAULT_SEX,
    *,
    upper_arm_length: float | None = None,
    forearm_length: float | None = None,
) -> dict[str, SegmentInertia]:
    """Mass, CoM and principal inertia of the upper arm, forearm and hand.

    Masses are de Leva's fractions of ``body_mass``; lengths are scaled by height
    unless given; CoM distances and radii of gyration are fractions of the length
    actually used, so a measured L1 or L2 moves the CoM and the inertia with it.
    The moments are ``I = m (r L)^2`` about the centre of mass.

    Args:
        body_mass: [kg].
        height: [m].
        sex: ``"male"`` or ``"female"``.
        upper_arm_length: L1 [m]; None to scale it from height.
        forearm_length: L2 [m]; None to scale it from height.

    Returns:
        ``{"upper_arm": ..., "forearm": ..., "hand": ...}``.

    Raises:
        InputError: a value outside its plausible range, or an unknown sex.
        NonFiniteError: NaN or inf.
        ShapeError: not a scalar number; InputError: None, text, complex or bool.

    Example:
        >>> seg = segment_inertias(75.0, 1.75)
        >>> round(seg["upper_arm"].mass, 4)
        2.0325
    """
    body_mass = check_body_mass(body_mass)
    lengths = segment_lengths(height, sex)
    sex = _check_sex(sex)
    if upper_arm_length is not None:
        lengths["upper_arm"] = check_segment_length(upper_arm_length, "upper_arm_length")
    if forearm_length is not None:
        lengths["forearm"] = check_segment_length(forearm_length, "forearm_length")
    out: dict[str, SegmentInertia] = {}
    for name in SEGMENTS:
        row = DE_LEVA_1996_TABLE4[sex][name]
        m = row.mass_fraction * body_mass
        length = lengths[name]
        out[name] = SegmentInertia(
            name=name,
            mass=m,
            length=length,
            com_distance=row.com_fraction * length,
            inertia_sagittal=m * (row.r_sagittal * length) ** 2,
            inertia_transverse=m * (row.r_transverse * length) ** 2,
            inertia_longitudinal=m * (row.r_longitudinal * length) ** 2,
        )
    return out
