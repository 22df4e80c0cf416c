"""URDF of the EXO-UL7 arm model (left or right), written by a deterministic generator.

Layout (one URDF per arm):

* links ``base_link`` (the armposture base frame: origin at the shoulder centre,
  x to the subject's right, y forward, z up) and ``link1`` .. ``link7``; the frame
  of ``link<i>`` *is* modified-DH frame i of :mod:`armposture.model.dh`;
* revolute joints ``joint1`` .. ``joint7``, joint i about the z axis of DH frame i.
  Joint i's origin is ``Rx(alpha_{i-1}) Rz(offset_i) Tz(d_i)`` in link i-1 (the
  translation along z commutes with the joint rotation), and ``T_base`` of Table 1
  is folded into the origin of ``joint1``. Because ``d3 = +-L1`` and ``d5 = +-L2``,
  Pinocchio places joint 3 at the elbow and joint 5 at the wrist, on their own axes
  (the humeral and the forearm axis): kinematically the same joints;
* massless frames on fixed joints: ``shoulder`` (on ``base_link``, at the shoulder
  centre), ``elbow`` (on ``link3``, the origin of DH frame 3, on the elbow axis),
  ``wrist`` (on ``link5``, the origin of DH frame 5, where the three wrist axes
  meet) and ``hand`` (on ``link7``, DH frame 7, origin at the wrist centre);
* inertias from de Leva (1996) Table 4 (:mod:`armposture.model.anthropometry`):
  upper arm on ``link3`` (CoM on the shoulder-elbow segment), forearm on ``link4``
  (CoM on the elbow-wrist segment; link 4 turns with the elbow but not with
  pronation), hand on ``link7`` (CoM on the hand's distal axis, which is ``+x`` of
  frame 7 on the left arm and ``-x`` on the right arm). Links 1, 2, 5, 6 and the
  four frames carry no mass. Principal axes follow the link axes: at q = 0 the link
  axis nearest to the base x axis gets the mediolateral (transverse) moment, the
  one nearest to y the anteroposterior (sagittal) moment, the segment axis the
  longitudinal moment; for the hand, whose neutral posture at q5 = 0 has the palm
  facing medially, the two transverse moments are swapped accordingly;
* simple visuals (spheres at the joint centres, cylinders for the segments, a box
  for the hand); no mesh files.

Numbers are written with ``repr`` (the shortest text that reads back to the same
float64, as exact as ``format(x, ".17g")``); the same arguments always give the same text.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any, TypedDict, Unpack

import numpy as np

from .._validation import as_float, as_path
from ..exceptions import InputError, ModelError
from ..io_utils import atomic_write_text
from .anthropometry import (
    DEFAULT_BODY_MASS,
    DEFAULT_HEIGHT,
    DEFAULT_SEX,
    SegmentInertia,
    segment_inertias,
)
from .dh import (
    ModifiedDH,
    base_transform,
    check_side,
    dh_frames,
    dh_parameters,
    modified_dh_transform,
)
from .limits import joint_limits

__all__ = [
    "FRAME_NAMES",
    "JOINT_NAMES",
    "LINK_NAMES",
    "DEFAULT_BODY_MASS",
    "DEFAULT_HEIGHT",
    "DEFAULT_SEX",
    "exo_ul7_urdf",
    "write_exo_ul7_urdf",
    "ArmBody",
    "check_arm_body",
    "default_urdf_path",
    "hand_distal_axis",
    "hand_palmar_axis",
    "rpy_from_matrix",
    "matrix_from_rpy",
    "check_urdf_physics",
    "TRIANGLE_RTOL",
]

#: Fixed-joint frames every generated URDF has.
FRAME_NAMES: tuple[str, ...] = ("shoulder", "elbow", "wrist", "hand")
JOINT_NAMES: tuple[str, ...] = tuple(f"joint{i}" for i in range(1, 8))
LINK_NAMES: tuple[str, ...] = ("base_link",) + tuple(f"link{i}" for i in range(1, 8))


# URDF requires effort and velocity limits on revolute joints; armposture does not
# use them. Nominal values, not from a source.
_EFFORT = 100.0  # [N m]
_VELOCITY = 10.0  # [rad/s]

_SEGMENT_RADIUS = {"upper_arm": 0.045, "forearm": 0.035}  # visuals only [m]
_JOINT_SPHERE_RADIUS = 0.05  # visuals only [m]
_WRIST_SPHERE_RADIUS = 0.04  # visuals only [m]
_HAND_BOX = (0.08, 0.025)  # visuals only: width, thickness [m]


def _f(x: float) -> str:
    """Exact, deterministic float text: the shortest string that reads back to ``x``.

    ``repr`` of a float64 round-trips exactly (like ``format(x, ".17g")``) and is
    shorter; ``-0.0`` is written as ``0``.
    """
    x = float(x)
    if x == 0.0:
        return "0"
    return repr(x)


def _snap(v, scale: float = 1.0) -> np.ndarray:
    """Set entries below ``1e-15 * scale`` to 0 (rounding noise of sin/cos in CoM and visuals)."""
    v = np.array(v, dtype=float)
    v[np.abs(v) < 1e-15 * scale] = 0.0
    return v


def _vec(v) -> str:
    return " ".join(_f(x) for x in v)


def matrix_from_rpy(rpy) -> np.ndarray:
    """URDF rotation ``Rz(yaw) Ry(pitch) Rx(roll)`` from ``(roll, pitch, yaw)`` [rad], (3, 3)."""
    r, p, y = (float(a) for a in rpy)
    cr, sr = math.cos(r), math.sin(r)
    cp, sp = math.cos(p), math.sin(p)
    cy, sy = math.cos(y), math.sin(y)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def rpy_from_matrix(rot: np.ndarray) -> np.ndarray:
    """URDF ``(roll, pitch, yaw)`` [rad] of a rotation matrix (inverse of :func:`matrix_from_rpy`).

    At gimbal lock (pitch = +-pi/2) roll is set to 0.

    Args:
        rot: rotation matrix, shape (3, 3).

    Returns:
        ``(roll, pitch, yaw)``, shape (3,).
    """
    rot = np.asarray(rot, dtype=float)
    pitch = math.atan2(-rot[2, 0], math.hypot(rot[0, 0], rot[1, 0]))
    if math.hypot(rot[2, 1], rot[2, 2]) < 1e-9:
        return np.array([0.0, pitch, math.atan2(-rot[0, 1], rot[1, 1])])
    roll = math.atan2(rot[2, 1], rot[2, 2])
    yaw = math.atan2(rot[1, 0], rot[0, 0])
    return np.array([roll, pitch, yaw])


def _joint_origins(params: ModifiedDH, side: str) -> list[np.ndarray]:
    """Origin (in the parent link) of joint i, i = 1..7, each (4, 4).

    ``Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(offset_i) Tz(d_i)``: the DH link transform at
    q_i = 0; joint 1 is preceded by ``T_base``.
    """
    out = []
    for i in range(7):
        origin = modified_dh_transform(params.alpha[i], params.a[i], params.offset[i], params.d[i])
        out.append(base_transform(side) @ origin if i == 0 else origin)
    return out


def hand_distal_axis(side: str) -> np.ndarray:
    """Unit vector of DH frame 7 pointing from the wrist toward the fingers, shape (3,).

    ``(+1, 0, 0)`` on the left arm, ``(-1, 0, 0)`` on the right arm: at q = 0 it
    points straight down, along the forearm.
    """
    return np.array([1.0, 0.0, 0.0]) if check_side(side) == "left" else np.array([-1.0, 0.0, 0.0])


def hand_palmar_axis(side: str) -> np.ndarray:
    """Unit vector of DH frame 7 normal to the palm, pointing out of the palm, shape (3,).

    A convention (the DH model has no palm): q5 = 0 is the neutral forearm, so at
    q = 0 the palm faces the thigh (medially). That is ``(0, 0, -1)`` of frame 7 on
    the right arm and ``(0, 0, +1)`` on the left arm (z7 points to the subject's
    right, +x, on both arms at q = 0).
    """
    return np.array([0.0, 0.0, 1.0]) if check_side(side) == "left" else np.array([0.0, 0.0, -1.0])


def _diagonal_inertia(
    link_rotation_at_zero: np.ndarray, seg: SegmentInertia, hand: bool = False
) -> tuple[float, float, float]:
    """Principal moments (ixx, iyy, izz) along the link axes.

    Each link axis is matched to the base axis it is nearest to at q = 0: base x
    (mediolateral) -> transverse moment, base y (anteroposterior) -> sagittal,
    base z (vertical, along the hanging segment) -> longitudinal. For the hand the
    palm faces medially at q5 = 0, so x and y exchange roles.
    """
    by_base_axis = {
        0: seg.inertia_sagittal if hand else seg.inertia_transverse,
        1: seg.inertia_transverse if hand else seg.inertia_sagittal,
        2: seg.inertia_longitudinal,
    }
    nearest = [int(np.argmax(np.abs(link_rotation_at_zero[:, k]))) for k in range(3)]
    if sorted(nearest) != [0, 1, 2]:  # pragma: no cover - only a wrong DH table lands here
        raise ModelError(
            f"the link axes are not aligned with the base axes at q = 0 (nearest {nearest}); "
            "the principal axes of the segment inertia cannot be assigned."
        )
    return by_base_axis[nearest[0]], by_base_axis[nearest[1]], by_base_axis[nearest[2]]


def _inertial_xml(mass: float, com, moments) -> list[str]:
    ixx, iyy, izz = moments
    return [
        "    <inertial>",
        f'      <origin xyz="{_vec(com)}" rpy="0 0 0"/>',
        f'      <mass value="{_f(mass)}"/>',
        f'      <inertia ixx="{_f(ixx)}" ixy="0" ixz="0" iyy="{_f(iyy)}" iyz="0" izz="{_f(izz)}"/>',
        "    </inertial>",
    ]


def _visual_xml(geometry: str, xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)) -> list[str]:
    return [
        "    <visual>",
        f'      <origin xyz="{_vec(xyz)}" rpy="{_vec(rpy)}"/>',
        f"      <geometry>{geometry}</geometry>",
        '      <material name="arm"/>',
        "    </visual>",
    ]


def _sphere(radius: float) -> str:
    return f'<sphere radius="{_f(radius)}"/>'


def _cylinder(radius: float, length: float) -> str:
    return f'<cylinder radius="{_f(radius)}" length="{_f(length)}"/>'


class ArmBody(TypedDict, total=False):
    """The subject's body keywords, for :func:`exo_ul7_urdf` and the functions that pass them on.

    Each is optional; the defaults are the subject of the committed URDF files.

    Attributes:
        body_mass: body mass [kg] (segment masses, de Leva 1996); default
            :data:`~armposture.model.anthropometry.DEFAULT_BODY_MASS` (75 kg).
        height: stature [m] (segment lengths, de Leva 1996); default
            :data:`~armposture.model.anthropometry.DEFAULT_HEIGHT` (1.75 m).
        upper_arm_length: L1, shoulder to elbow centre [m]; None (the default) to
            scale it from the height.
        forearm_length: L2, elbow to wrist centre [m]; None (the default) to scale
            it from the height.
        sex: ``"male"`` or ``"female"`` (de Leva's two tables); default
            :data:`~armposture.model.anthropometry.DEFAULT_SEX` (male).
    """

    body_mass: float
    height: float
    upper_arm_length: float | None
    forearm_length: float | None
    sex: str


def check_arm_body(body: Mapping[str, Any], function: str) -> None:
    """Refuse a keyword that is not one of :class:`ArmBody`'s.

    Args:
        body: the keywords a function received as ``**body``.
        function: its name, for the message.

    Raises:
        InputError: an unknown keyword (``argument`` names it).
    """
    known = ArmBody.__annotations__
    for key in body:
        if key not in known:
            raise InputError(
                f"{function}() got an unknown body keyword {key!r}; the subject's keywords "
                f"are {', '.join(known)}.", argument=key)


def exo_ul7_urdf(side: str = "right", **body: Unpack[ArmBody]) -> str:
    """URDF text of one EXO-UL7 arm.

    Args:
        side: ``"right"`` or ``"left"``.
        **body: the subject (:class:`ArmBody`): ``body_mass`` [kg], ``height`` [m],
            ``upper_arm_length`` and ``forearm_length`` [m] (None: scaled from the
            height), ``sex``; the default subject is 75 kg, 1.75 m, male.

    Returns:
        The URDF document; the same arguments always give the same text.

    Raises:
        InputError: unknown side, sex or keyword, or a value outside its plausible range.
        NonFiniteError: NaN or inf.

    Example:
        >>> text = exo_ul7_urdf("left", body_mass=60.0, height=1.65, sex="female")
        >>> '<joint name="joint7" type="revolute">' in text
        True
    """
    side = check_side(side)
    check_arm_body(body, "exo_ul7_urdf")
    body_mass = as_float(body.get("body_mass", DEFAULT_BODY_MASS), "body_mass", low=0.0,
                         low_open=True, unit="kg")
    height = as_float(body.get("height", DEFAULT_HEIGHT), "height", low=0.0, low_open=True,
                      unit="m")
    upper_arm_length = body.get("upper_arm_length")
    forearm_length = body.get("forearm_length")
    sex = body.get("sex", DEFAULT_SEX)
    if upper_arm_length is not None:
        upper_arm_length = as_float(
            upper_arm_length, "upper_arm_length", low=0.0, low_open=True, unit="m"
        )
    if forearm_length is not None:
        forearm_length = as_float(
            forearm_length, "forearm_length", low=0.0, low_open=True, unit="m"
        )
    segs = segment_inertias(
        body_mass,
        height,
        sex,
        upper_arm_length=upper_arm_length,
        forearm_length=forearm_length,
    )
    l1 = segs["upper_arm"].length
    l2 = segs["forearm"].length
    params = dh_parameters(side, l1, l2)
    origins = _joint_origins(params, side)
    lower, upper = joint_limits(side)
    zero = dh_frames(params, np.zeros(7), base_transform(side))  # DH frames at q = 0

    # Inertial data per link, in the link (= DH) frame.
    inertials: dict[int, list[str]] = {}
    ua = segs["upper_arm"]
    d3 = params.d[2]
    # Shoulder is at (0, 0, -d3) in frame 3 (the elbow is the origin).
    com3 = (0.0, 0.0, -d3 + math.copysign(ua.com_distance, d3))
    inertials[3] = _inertial_xml(ua.mass, com3, _diagonal_inertia(zero[3][:3, :3], ua))
    fa = segs["forearm"]
    wrist_in_4 = origins[4][:3, 3]  # origin of frame 5 in frame 4
    forearm_dir = wrist_in_4 / np.linalg.norm(wrist_in_4)
    inertials[4] = _inertial_xml(
        fa.mass, _snap(fa.com_distance * forearm_dir), _diagonal_inertia(zero[4][:3, :3], fa)
    )
    ha = segs["hand"]
    inertials[7] = _inertial_xml(
        ha.mass,
        ha.com_distance * hand_distal_axis(side),
        _diagonal_inertia(zero[7][:3, :3], ha, hand=True),
    )

    visuals: dict[int, list[str]] = {
        3: _visual_xml(_cylinder(_SEGMENT_RADIUS["upper_arm"], l1), (0.0, 0.0, -0.5 * d3))
        + _visual_xml(_sphere(_JOINT_SPHERE_RADIUS)),
        4: _visual_xml(
            _cylinder(_SEGMENT_RADIUS["forearm"], l2),
            _snap(0.5 * wrist_in_4),
            _snap(rpy_from_matrix(_rotation_z_to(_snap(forearm_dir)))),
        ),
        5: _visual_xml(_sphere(_WRIST_SPHERE_RADIUS)),
        7: _visual_xml(
            f'<box size="{_f(ha.length)} {_f(_HAND_BOX[0])} {_f(_HAND_BOX[1])}"/>',
            0.5 * ha.length * hand_distal_axis(side),
        ),
    }

    name = f"exo_ul7_{side}"
    lines = [
        '<?xml version="1.0"?>',
        f"<!-- {name}: EXO-UL7 {side} arm, generated by armposture.model.urdf.exo_ul7_urdf",
        f"     (body_mass={_f(float(body_mass))} kg,"
        f" height={_f(float(height))} m, sex={sex}, L1={_f(l1)} m, L2={_f(l2)} m).",
        "     Kinematics: paper 004 Tables 1-2 (modified DH, d3/d5 per armposture's",
        "     correction of the table); inertias: de Leva 1996 Table 4; limits: AAOS.",
        "     Do not edit: regenerate with `armposture urdf`. -->",
        f'<robot name="{name}">',
        '  <material name="arm"><color rgba="0.8 0.6 0.5 1"/></material>',
        '  <link name="base_link">',
        *_visual_xml(_sphere(_JOINT_SPHERE_RADIUS)),
        "  </link>",
    ]
    for i in range(1, 8):
        lines.append(f'  <link name="link{i}">')
        lines.extend(inertials.get(i, []))
        lines.extend(visuals.get(i, []))
        lines.append("  </link>")
    for i in range(1, 8):
        origin = origins[i - 1]
        parent = "base_link" if i == 1 else f"link{i - 1}"
        lines += [
            f'  <joint name="joint{i}" type="revolute">',
            f'    <parent link="{parent}"/>',
            f'    <child link="link{i}"/>',
            f'    <origin xyz="{_vec(origin[:3, 3])}"'
            f' rpy="{_vec(rpy_from_matrix(origin[:3, :3]))}"/>',
            '    <axis xyz="0 0 1"/>',
            f'    <limit lower="{_f(lower[i - 1])}" upper="{_f(upper[i - 1])}"'
            f' effort="{_f(_EFFORT)}" velocity="{_f(_VELOCITY)}"/>',
            "  </joint>",
        ]
    for frame, parent in zip(FRAME_NAMES, ("base_link", "link3", "link5", "link7"), strict=True):
        lines += [
            f'  <link name="{frame}"/>',
            f'  <joint name="{frame}_frame" type="fixed">',
            f'    <parent link="{parent}"/>',
            f'    <child link="{frame}"/>',
            '    <origin xyz="0 0 0" rpy="0 0 0"/>',
            "  </joint>",
        ]
    lines.append("</robot>")
    return "\n".join(lines) + "\n"


def _rotation_z_to(direction: np.ndarray) -> np.ndarray:
    """A rotation taking +z to the unit vector ``direction`` (for cylinder visuals), (3, 3)."""
    z = np.asarray(direction, dtype=float)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.column_stack([x, y, z])


def write_exo_ul7_urdf(
    path: str | os.PathLike[str], side: str = "right", **body: Unpack[ArmBody]
) -> Path:
    """Write :func:`exo_ul7_urdf` to ``path`` atomically and return the path.

    The text is generated before the file is opened, so a bad argument leaves
    ``path`` untouched.

    Args:
        path: output file (parent folders are created).
        side: ``"right"`` or ``"left"``.
        **body: the keywords of :func:`exo_ul7_urdf` (:class:`ArmBody`: ``body_mass``,
            ``height``, ``upper_arm_length``, ``forearm_length``, ``sex``), with its
            defaults.

    Returns:
        ``path`` as a :class:`~pathlib.Path`.
    """
    path = as_path(path, "path")
    text = exo_ul7_urdf(side, **body)
    atomic_write_text(path, text)
    return path


def default_urdf_path(side: str = "right") -> Path:
    """The committed URDF of one arm (75 kg, 1.75 m, male).

    Found in an editable checkout (``<repo>/urdf/``) or in an installed wheel
    (``armposture/_data/urdf/``).

    Args:
        side: ``"right"`` or ``"left"``.

    Returns:
        Path of ``exo_ul7_<side>.urdf``.

    Raises:
        FileNotFoundError: neither location holds the file.
    """
    name = f"exo_ul7_{check_side(side)}.urdf"
    candidates = _urdf_candidates(Path(__file__).resolve().parents[1], name)
    for candidate in candidates:
        if candidate.is_file():
            return candidate
    raise FileNotFoundError(
        f"{name} not found in {', '.join(str(c.parent) for c in candidates)}; "
        f"write it with `armposture urdf --side {side} -o {name}`."
    )


def _urdf_candidates(package_dir: Path, name: str) -> tuple[Path, Path]:
    """Where ``name`` may be, given the folder of the ``armposture`` package.

    First the wheel's data folder (``armposture/_data/urdf``, from the
    ``force-include`` of ``pyproject.toml``), then the checkout's ``urdf/`` folder
    (``<repo>/src/armposture`` -> ``<repo>/urdf``).
    """
    return (
        package_dir / "_data" / "urdf" / name,
        package_dir.parents[1] / "urdf" / name,
    )


#: Relative tolerance of the triangle inequality of principal moments of inertia
#: (a thin rod or a flat plate sits on it exactly; rounding may cross it slightly).
TRIANGLE_RTOL = 1e-6


def _numbers(text: str | None, count: int, what: str, where: str) -> np.ndarray:
    try:
        values = np.array([float(v) for v in (text or "").split()], dtype=np.float64)
    except ValueError:
        raise ModelError(f"{where}: {what} {text!r} is not a list of numbers") from None
    if values.size != count:
        raise ModelError(f"{where}: {what} must have {count} numbers, got {text!r}")
    if not np.all(np.isfinite(values)):
        raise ModelError(f"{where}: {what} {text!r} is not finite")
    return values


def check_urdf_physics(urdf_text: str, source: str = "URDF") -> None:
    """Refuse a URDF whose links or joints are physically impossible.

    Checked for every link with an ``<inertial>``: a finite mass >= 0; for a
    positive mass a positive-definite inertia whose principal moments satisfy the
    triangle inequality (``I1 + I2 >= I3``, within :data:`TRIANGLE_RTOL`); a zero
    mass only with a zero inertia (a massless frame). For every joint: finite
    origins and axes, a non-zero axis, finite limits with ``lower <= upper``, and
    non-negative effort and velocity limits.

    Args:
        urdf_text: the URDF document.
        source: name of the file for the messages.

    Raises:
        ModelError: the first impossible value, naming its link or joint.
    """
    import xml.etree.ElementTree as ET

    try:
        root = ET.fromstring(urdf_text)
    except ET.ParseError as exc:
        raise ModelError(f"{source} is not valid XML: {exc}") from None
    for link in root.iter("link"):
        name = link.get("name", "?")
        where = f"{source}: link {name!r}"
        for origin in link.iter("origin"):
            _numbers(origin.get("xyz", "0 0 0"), 3, "origin xyz", where)
            _numbers(origin.get("rpy", "0 0 0"), 3, "origin rpy", where)
        inertial = link.find("inertial")
        if inertial is None:
            continue
        mass_el = inertial.find("mass")
        mass = float(
            _numbers(mass_el.get("value") if mass_el is not None else "0", 1, "mass", where)[0]
        )
        if mass < 0:
            raise ModelError(f"{where} has a negative mass ({mass:g} kg); masses are >= 0.")
        inertia_el = inertial.find("inertia")
        keys = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
        values = {
            k: float(
                _numbers(
                    inertia_el.get(k, "0") if inertia_el is not None else "0",
                    1,
                    f"inertia {k}",
                    where,
                )[0]
            )
            for k in keys
        }
        inertia = np.array(
            [
                [values["ixx"], values["ixy"], values["ixz"]],
                [values["ixy"], values["iyy"], values["iyz"]],
                [values["ixz"], values["iyz"], values["izz"]],
            ]
        )
        if mass == 0:
            if np.any(inertia != 0):
                raise ModelError(
                    f"{where} has zero mass but a non-zero inertia; give it a mass or "
                    f"remove the inertia."
                )
            continue
        moments = np.linalg.eigvalsh(inertia)
        if moments[0] <= 0:
            raise ModelError(
                f"{where} (mass {mass:g} kg) has an inertia that is not positive definite "
                f"(principal moments {', '.join(f'{m:.4g}' for m in moments)} kg m^2); "
                f"every principal moment of a body with mass is > 0."
            )
        if moments[0] + moments[1] < moments[2] * (1 - TRIANGLE_RTOL):
            raise ModelError(
                f"{where} has principal moments {', '.join(f'{m:.4g}' for m in moments)} "
                f"kg m^2 that violate the triangle inequality I1 + I2 >= I3: no rigid body "
                f"has them."
            )
    for joint in root.iter("joint"):
        name = joint.get("name", "?")
        where = f"{source}: joint {name!r}"
        joint_origin = joint.find("origin")
        if joint_origin is not None:
            _numbers(joint_origin.get("xyz", "0 0 0"), 3, "origin xyz", where)
            _numbers(joint_origin.get("rpy", "0 0 0"), 3, "origin rpy", where)
        axis = joint.find("axis")
        if axis is not None:
            vec = _numbers(axis.get("xyz", "1 0 0"), 3, "axis", where)
            if not np.linalg.norm(vec) > 0:
                raise ModelError(f"{where} has a zero axis; give a direction such as '0 0 1'.")
        limit = joint.find("limit")
        if limit is None:
            continue
        kind = joint.get("type", "")
        if kind in ("revolute", "prismatic") or "lower" in limit.attrib:
            lower = float(_numbers(limit.get("lower", "0"), 1, "limit lower", where)[0])
            upper = float(_numbers(limit.get("upper", "0"), 1, "limit upper", where)[0])
            if lower > upper:
                raise ModelError(
                    f"{where} has lower limit {lower:g} > upper limit {upper:g}; swap them."
                )
        for key in ("effort", "velocity"):
            if key in limit.attrib:
                value = float(_numbers(limit.get(key), 1, f"limit {key}", where)[0])
                if value < 0:
                    raise ModelError(f"{where} has a negative {key} limit ({value:g}).")
