"""The bad-input cases of the robustness suite, as data (issue 14).

Each :class:`Spec` names one public function (or method, or CLI command), a call
with good arguments, and the kind of each argument. Every kind has a list of bad
variants (:data:`BAD_VARIANTS`); each (function, argument, variant) is one case of
``test_bad_arguments.py``, where hypothesis draws the concrete bad values. The
table of ``docs/robustness.md`` is generated from these lists
(``python -m tests.robustness.table --write``) and checked by a test.

A variant's expected answer is a specific :class:`~armposture.ArmPostureError`
subclass whose message names the argument (``Spec.names`` maps an argument to the
words its message may use instead).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

#: Bad variants per argument kind.
BAD_VARIANTS: dict[str, tuple[str, ...]] = {
    "points": ("None", "text", "complex", "nan", "inf", "wrong shape", "ragged"),
    "vector7": ("None", "text", "complex", "nan", "inf", "wrong shape"),
    "vector6": ("None", "text", "nan", "inf", "wrong shape"),
    "angles": ("None", "text", "complex", "nan", "inf"),
    "angle": ("None", "text", "complex", "nan", "inf", "array"),
    "positive": ("None", "text", "complex", "nan", "inf", "zero or negative", "bool"),
    "tolerance": ("None", "text", "nan", "inf", "negative"),
    "count": ("None", "text", "nan", "fraction", "negative", "bool"),
    # arguments whose None is documented (a default from a file, "keep all")
    "optional tolerance": ("text", "nan", "inf", "negative"),
    "optional count": ("text", "nan", "fraction", "negative", "bool"),
    "optional angle": ("text", "complex", "nan", "inf", "array"),
    "optional positive": ("text", "complex", "nan", "inf", "zero or negative", "bool"),
    "optional text": ("number",),
    "rotation": ("None", "text", "nan", "wrong shape", "not orthonormal", "reflection"),
    "quaternion": ("None", "text", "nan", "wrong shape", "not unit"),
    "side": ("None", "unknown text", "number"),
    "text": ("None", "number"),
    "path": ("None", "missing", "directory", "empty", "garbage"),
    "times": ("None", "text", "nan", "decreasing", "wrong length"),
    # second round (_cases_more.py)
    "config path": ("missing", "directory", "empty", "garbage"),  # None: the default file
    "hash path": ("None", "missing", "directory"),  # any bytes have a hash
    "output path": ("None", "directory"),  # a missing file is written
    "object": ("None", "text", "number"),
    "optional object": ("text", "number"),  # None: a documented default
    "generator": ("None", "text", "number"),
    "folder": ("None", "missing", "a file"),  # a numpy Generator (seeded by the caller)
    "non-negative": ("None", "text", "complex", "nan", "inf", "negative", "bool"),
    "dataset name": ("None", "number", "unknown text"),
    "trial name": ("None", "number", "unknown text"),
    # third round (_cases_cover.py)
    "flag": ("None", "text", "number"),  # a bool: 'no' or 0 would pass as a truth value
    "sequence": ("None", "text", "number", "wrong items"),
    "non-empty sequence": ("None", "text", "number", "wrong items", "empty list"),
    "choices": ("text", "unknown items"),  # a list of names (None: all of them)
    "numbers": ("None", "text", "nan", "inf", "empty list"),
    "lag": ("None", "text", "complex", "nan", "inf", "array", "off grid"),  # [deg]
    "optional points": ("text", "complex", "nan", "inf", "wrong shape"),
    "output folder": ("None",),  # a missing folder is created
    "names": ("None", "text", "number", "empty list"),  # a tuple of marker names
}


@dataclass(frozen=True)
class Spec:
    """One public callable and the kinds of its arguments."""

    name: str
    owner: str
    call: Callable[..., Any]
    good: Callable[[], dict[str, Any]]
    kinds: dict[str, str]
    names: dict[str, tuple[str, ...]] = field(default_factory=dict)
    #: (argument, variant) pairs known to fail today, with the reason (xfail).
    known: dict[tuple[str, str], str] = field(default_factory=dict)
    #: (argument, variant) pairs with a documented result instead of an error: a
    #: description and a check of (bad value, result).
    documented: dict[tuple[str, str], tuple[str, Callable[[Any, Any], bool]]] = field(
        default_factory=dict
    )


@cache
def arm():
    import armposture

    return armposture.load_exo_ul7("right")


def _points(n: int = 4) -> np.ndarray:
    rng = np.random.default_rng(7)
    return rng.normal(size=(n, 3)) * 0.1


def _wrist() -> np.ndarray:
    return np.array([0.15, 0.35, -0.2])


def _circle(n: int = 64) -> tuple[np.ndarray, np.ndarray]:
    t = np.linspace(0.0, 2.0, n, endpoint=False)
    p = np.stack([0.1 * np.cos(np.pi * t), 0.4 + 0.05 * np.sin(np.pi * t), -0.1 + 0 * t], 1)
    return t, p


def _ellipse(n: int = 128) -> tuple[np.ndarray, np.ndarray]:
    t = np.linspace(0.0, 2.0, n, endpoint=False)
    p = np.stack([0.1 * np.cos(np.pi * t), 0.4 + 0.04 * np.sin(np.pi * t), 0 * t], 1)
    return t, p


def _rot() -> np.ndarray:
    c, s = np.cos(0.3), np.sin(0.3)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _rotvecs(n: int = 20) -> np.ndarray:
    v, h = np.meshgrid(np.linspace(-0.4, 0.4, 5), np.linspace(-0.4, 0.4, 4))
    from armposture.wrist import fick_rotvec

    return fick_rotvec(v.ravel(), h.ravel())


def _recording():
    from armposture.mocap import Recording

    m = _points(50) + 0.3
    m[10:12] = np.nan
    return Recording({"A": m, "B": m + 0.05}, 100.0)


@cache
def _csv_file() -> str:
    import atexit
    import shutil
    import tempfile

    path = Path(tempfile.mkdtemp(prefix="armposture-robustness-")) / "one.csv"  # removed at exit
    atexit.register(shutil.rmtree, path.parent, True)
    rows = "".join(f"{i / 100},{0.3 + i * 1e-3},0.4,-0.2\n" for i in range(20))
    path.write_text("# units: m\ntime,W_x,W_y,W_z\n" + rows)
    return str(path)


@cache
def _trc_file() -> str:
    from armposture.mocap import write_trc

    path = str(Path(_csv_file()).with_name("small.trc"))
    write_trc(path, _recording(), units="mm")
    return path


@cache
def _c3d_file() -> str:
    import ezc3d

    c3d = ezc3d.c3d()
    c3d["parameters"]["POINT"]["RATE"]["value"] = [100.0]
    c3d["parameters"]["POINT"]["LABELS"]["value"] = ("A", "B")
    c3d.add_parameter("POINT", "UNITS", ["mm"])
    pts = np.ones((4, 2, 20))
    pts[:3] = 300.0 + np.arange(20.0)
    pts[:3, 1] += 250.0  # B 250 mm from A: a human-sized marker cloud
    c3d["data"]["points"] = pts
    path = str(Path(_csv_file()).with_name("small.c3d"))
    c3d.write(path)
    return path


def _request():
    from armposture.drawing import FigureRequest

    return FigureRequest(0.0, 0.3, 0.0, 0.08, [0.1, 0.35, -0.15])


def _nan_passes_through(bad: Any, out: Any) -> bool:
    """A missing sample (NaN) gives NaN in the frames it touches and finite elsewhere."""
    bad_rows = np.isnan(np.asarray(bad, dtype=float)).any(axis=-1)
    out = np.asarray(out, dtype=float)
    rows = np.isnan(out) if out.ndim == bad_rows.ndim else np.isnan(out).any(axis=-1)
    return bool(np.array_equal(np.broadcast_to(bad_rows, rows.shape), rows))


NAN_DOCUMENTED = (
    "NaN marks a missing sample and passes through to the same frames",
    _nan_passes_through,
)


UNDEFINED = (
    "a non-finite statistic is the category 'undefined'",
    lambda bad, out: out == "undefined",
)


def _specs() -> list[Spec]:
    import armposture
    from armposture import criteria, drawing, mocap, model, wrist

    A = arm
    s = []
    add = s.append
    # ---- kinematics (H1) --------------------------------------------------------
    add(
        Spec(
            "swivel_angle",
            "H1",
            armposture.swivel_angle,
            lambda: dict(shoulder=[0, 0, 0], elbow=[0.05, 0.1, -0.25], wrist=[0, 0.5, 0]),
            {"shoulder": "points", "elbow": "points", "wrist": "points", "reference": "points"},
        )
    )
    add(
        Spec(
            "elbow_position",
            "H1",
            armposture.elbow_position,
            lambda: dict(
                shoulder=[0, 0, 0],
                wrist=_wrist(),
                swivel=0.3,
                upper_arm_length=0.3,
                forearm_length=0.27,
            ),
            {
                "shoulder": "points",
                "wrist": "points",
                "swivel": "angles",
                "upper_arm_length": "positive",
                "forearm_length": "positive",
            },
        )
    )
    add(
        Spec(
            "elbow_circle",
            "H1",
            armposture.elbow_circle,
            lambda: dict(
                shoulder=[0, 0, 0], wrist=_wrist(), upper_arm_length=0.3, forearm_length=0.27
            ),
            {
                "shoulder": "points",
                "wrist": "points",
                "upper_arm_length": "positive",
                "forearm_length": "positive",
            },
        )
    )
    add(
        Spec(
            "swivel_frame",
            "H1",
            armposture.swivel_frame,
            lambda: dict(shoulder=[0, 0, 0], wrist=_wrist()),
            {"shoulder": "points", "wrist": "points", "reference": "points"},
        )
    )
    add(
        Spec(
            "Arm.inverse",
            "H1",
            lambda **k: A().inverse(**k),
            lambda: dict(wrist=_wrist(), swivel=0.2),
            {"wrist": "points", "swivel": "angles"},
        )
    )
    add(
        Spec(
            "Arm.joint_centres",
            "H1",
            lambda **k: A().joint_centres(**k),
            lambda: dict(q=np.zeros(7)),
            {"q": "vector7"},
        )
    )
    add(
        Spec(
            "Arm.swivel",
            "H1",
            lambda **k: A().swivel(**k),
            lambda: dict(q=np.full(7, 0.2)),
            {"q": "vector7"},
        )
    )
    add(
        Spec(
            "Arm.feasible_swivel",
            "H1",
            lambda **k: A().feasible_swivel(**k),
            lambda: dict(wrist=_wrist()),
            {"wrist": "points"},
        )
    )
    add(
        Spec(
            "load_exo_ul7",
            "H1",
            armposture.load_exo_ul7,
            lambda: dict(side="right", body_mass=70.0, height=1.7),
            {"side": "side", "body_mass": "positive", "height": "positive"},
        )
    )
    add(
        Spec(
            "load_arm",
            "H1",
            armposture.load_arm,
            lambda: dict(
                urdf_path=str(model.default_urdf_path("right")),
                shoulder_frame="shoulder",
                elbow_frame="elbow",
                wrist_frame="wrist",
            ),
            {"urdf_path": "path"},
            names={"urdf_path": ("urdf", "URDF")},
        )
    )
    # ---- criteria (H1, H5) ------------------------------------------------------
    add(
        Spec(
            "criterion_one",
            "H1",
            criteria.criterion_one,
            lambda: dict(
                shoulder=[0, 0, 0],
                wrist=_wrist(),
                target=[0.05, 0.2, 0.35],
                upper_arm_length=0.3,
                forearm_length=0.27,
            ),
            {
                "shoulder": "points",
                "wrist": "points",
                "target": "points",
                "upper_arm_length": "positive",
                "forearm_length": "positive",
                "elbow": "text",
            },
        )
    )
    add(
        Spec(
            "criterion_one_brute_force",
            "H1",
            criteria.criterion_one_brute_force,
            lambda: dict(arm=A(), wrist=_wrist(), target=[0.05, 0.2, 0.35], resolution=0.05),
            {"wrist": "points", "target": "points", "resolution": "optional tolerance"},
        )
    )
    add(
        Spec(
            "combine",
            "H1",
            criteria.combine,
            lambda: dict(swivel_one=np.zeros(4), swivel_two=np.ones(4), weight=0.5),
            {"swivel_one": "angles", "swivel_two": "angles", "weight": "optional angle"},
        )
    )
    add(
        Spec(
            "SwivelStream",
            "H5",
            criteria.SwivelStream,
            lambda: dict(arm=A(), rate=100.0, height=1.75),
            {"rate": "positive", "height": "positive", "criterion": "text"},
        )
    )
    add(
        Spec(
            "SwivelStream.update",
            "H5",
            lambda **k: criteria.SwivelStream(A()).update(**k),
            lambda: dict(time=0.0, wrist=_wrist()),
            {"time": "angle", "wrist": "points"},
        )
    )
    # ---- mocap (H3) --------------------------------------------------------------
    add(
        Spec(
            "read_c3d(options)",
            "H3",
            mocap.read_c3d,
            lambda: dict(path=_c3d_file()),
            {"units": "optional text", "axes": "text", "prefix": "optional text"},
            names={"units": ("unit",)},
        )
    )
    add(
        Spec(
            "read_trc(options)",
            "H3",
            mocap.read_trc,
            lambda: dict(path=_trc_file()),
            {"units": "optional text", "axes": "text"},
            names={"units": ("unit",)},
        )
    )
    add(
        Spec(
            "write_trc",
            "H3",
            mocap.write_trc,
            lambda: dict(path=_csv_file() + ".out.trc", recording=_recording()),
            {"units": "text"},
            names={"units": ("unit",)},
        )
    )
    add(
        Spec(
            "read_c3d",
            "H3",
            mocap.read_c3d,
            lambda: dict(path="x.c3d"),
            {"path": "path"},
            names={"path": ("C3D", "path")},
        )
    )
    add(
        Spec(
            "read_trc",
            "H3",
            mocap.read_trc,
            lambda: dict(path="x.trc"),
            {"path": "path"},
            names={"path": ("TRC", "path")},
        )
    )
    add(
        Spec(
            "read_marker_csv",
            "H3",
            mocap.read_marker_csv,
            lambda: dict(path="x.csv"),
            {"path": "path"},
            names={"path": ("CSV", "path")},
        )
    )
    add(
        Spec(
            "read_marker_csv(options)",
            "H3",
            mocap.read_marker_csv,
            lambda: dict(path=_csv_file()),
            {"rate": "optional positive", "units": "optional text", "axes": "text"},
            names={"path": ("CSV", "path"), "units": ("unit",)},
        )
    )
    add(
        Spec(
            "segment_lengths",
            "H3",
            mocap.segment_lengths,
            lambda: dict(proximal=_points(), distal=_points() + 0.3),
            {"proximal": "points", "distal": "points"},
            documented={("proximal", "nan"): NAN_DOCUMENTED, ("distal", "nan"): NAN_DOCUMENTED},
        )
    )
    add(
        Spec(
            "to_base_frame",
            "H3",
            mocap.to_base_frame,
            lambda: dict(points=_points(), origin=np.zeros(3), rotation=np.eye(3)),
            {"points": "points", "origin": "points", "rotation": "rotation"},
            documented={
                ("points", "nan"): NAN_DOCUMENTED,
                ("origin", "nan"): NAN_DOCUMENTED,
            },
        )
    )
    add(
        Spec(
            "fill_gaps",
            "H3",
            mocap.fill_gaps,
            lambda: dict(recording=_recording(), max_gap_frames=5),
            {"max_gap_frames": "count"},
        )
    )
    add(
        Spec(
            "Recording",
            "H3",
            mocap.Recording,
            lambda: dict(markers={"A": _points()}, rate=100.0),
            {"rate": "positive"},
        )
    )
    # ---- wrist (H3) --------------------------------------------------------------
    for fname, arg, kind in [
        ("rotvec_from_matrix", "R", "rotation"),
        ("quat_wxyz_from_matrix", "R", "rotation"),
        ("pointing_vector", "R", "rotation"),
        ("matrix_from_rotvec", "rotvec", "points"),
        ("quat_wxyz_from_rotvec", "rotvec", "points"),
        ("angle_axis_from_rotvec", "rotvec", "points"),
        ("rotvec_from_quat_wxyz", "quat_wxyz", "quaternion"),
        ("matrix_from_quat_wxyz", "quat_wxyz", "quaternion"),
        ("listing_rotvec", "n", "points"),
        ("rot_x", "theta", "angles"),
        ("rot_y", "theta", "angles"),
        ("rot_z", "theta", "angles"),
    ]:
        good = {
            "R": _rot,
            "rotvec": lambda: np.array([0.1, 0.2, 0.0]),
            "quat_wxyz": lambda: np.array([1.0, 0.0, 0.0, 0.0]),
            "n": lambda: np.array([0.8, 0.6, 0.0]),
            "theta": lambda: 0.3,
        }[arg]
        add(Spec(fname, "H3", getattr(wrist, fname), (lambda g=good, a=arg: {a: g()}), {arg: kind}))
    add(
        Spec(
            "rotvec_from_matrix(atol)",
            "H3",
            wrist.rotvec_from_matrix,
            lambda: dict(R=_rot(), atol=1e-6),
            {"atol": "tolerance"},
        )
    )
    add(
        Spec(
            "rotvec_from_quat_wxyz(atol)",
            "H3",
            wrist.rotvec_from_quat_wxyz,
            lambda: dict(quat_wxyz=[1.0, 0, 0, 0], atol=1e-6),
            {"atol": "tolerance"},
        )
    )
    add(
        Spec(
            "compose_rotvec",
            "H3",
            wrist.compose_rotvec,
            lambda: dict(rotvec_a=[0.1, 0, 0], rotvec_b=[0, 0.1, 0]),
            {"rotvec_a": "points", "rotvec_b": "points"},
        )
    )
    for fname in ("fick_matrix", "fick_rotvec", "helmholtz_matrix", "helmholtz_rotvec"):
        add(
            Spec(
                fname,
                "H3",
                getattr(wrist, fname),
                lambda: dict(theta_v=0.1, theta_h=0.2),
                {"theta_v": "angles", "theta_h": "angles"},
            )
        )
    add(
        Spec(
            "robot_matrix",
            "H3",
            wrist.robot_matrix,
            lambda: dict(q_ps=0.1, q_aa=0.2, q_fe=0.3),
            {"q_ps": "angles", "q_aa": "angles", "q_fe": "angles"},
        )
    )
    add(
        Spec(
            "robot_angles_from_matrix",
            "H3",
            wrist.robot_angles_from_matrix,
            lambda: dict(R=_rot(), singular_atol=1e-9),
            {"R": "rotation", "singular_atol": "tolerance"},
        )
    )
    add(
        Spec(
            "matrix_relative_to_primary",
            "H3",
            wrist.matrix_relative_to_primary,
            lambda: dict(R=_rot(), R_primary=np.eye(3)),
            {"R": "rotation", "R_primary": "rotation"},
        )
    )
    add(
        Spec(
            "rotvec_with_torsion",
            "H3",
            wrist.rotvec_with_torsion,
            lambda: dict(n=[1.0, 0, 0], torsion_tan=0.1),
            {"n": "points", "torsion_tan": "angles"},
        )
    )
    add(
        Spec(
            "fit_donders",
            "H3",
            wrist.fit_donders,
            lambda: dict(rotvecs=_rotvecs()),
            {"rotvecs": "points"},
        )
    )
    add(
        Spec(
            "donders_surface",
            "H3",
            wrist.donders_surface,
            lambda: dict(coefficients=np.zeros(6), r_y=0.1, r_z=0.2),
            {"coefficients": "vector6", "r_y": "angles", "r_z": "angles"},
        )
    )
    # ---- drawing (H6; inverse.py H3) --------------------------------------------
    add(
        Spec(
            "plane_of_motion",
            "H6",
            drawing.plane_of_motion,
            lambda: dict(time=_circle()[0], positions=_circle()[1]),
            {
                "time": "times",
                "positions": "points",
                "closure_tolerance": "tolerance",
                "max_harmonic": "optional count",
            },
        )
    )
    add(
        Spec(
            "fundamental",
            "H6",
            drawing.fundamental,
            lambda: dict(time=_circle()[0], signal=_circle()[1][:, 0]),
            {"time": "times", "closure_tolerance": "tolerance"},
        )
    )
    add(
        Spec(
            "curvature",
            "H6",
            drawing.curvature,
            lambda: dict(time=_circle()[0], positions=_circle()[1]),
            {"time": "times", "positions": "points"},
        )
    )
    add(
        Spec(
            "angles_from_positions",
            "H6",
            drawing.angles_from_positions,
            lambda: dict(elbow=[0.0, 0.1, -0.28], wrist=_wrist()),
            {"elbow": "points", "wrist": "points", "shoulder": "points"},
        )
    )
    add(
        Spec(
            "elbow_from_angles",
            "H6",
            drawing.elbow_from_angles,
            lambda: dict(theta=0.3, eta=0.2, upper_arm_length=0.3),
            {"theta": "angles", "eta": "angles", "upper_arm_length": "positive"},
        )
    )
    add(
        Spec(
            "plane_from_normal",
            "H6",
            drawing.plane_from_normal,
            lambda: dict(normal=[0.0, 1.0, 0.0]),
            {"normal": "points"},
        )
    )
    add(
        Spec(
            "normal_from_plane",
            "H6",
            drawing.normal_from_plane,
            lambda: dict(azimuth=0.1, elevation=0.2),
            {"azimuth": "angles", "elevation": "angles"},
        )
    )
    add(
        Spec(
            "st_from_base",
            "H6",
            drawing.st_from_base,
            lambda: dict(points_in_base=_points()),
            {"points_in_base": "points", "side": "side"},
        )
    )
    add(
        Spec(
            "solve_figure",
            "H3",
            drawing.solve_figure,
            lambda: dict(request=_request(), upper_arm_length=0.3, forearm_length=0.27),
            {
                "upper_arm_length": "positive",
                "forearm_length": "positive",
                "regularisation": "tolerance",
                "tolerance": "tolerance",
            },
        )
    )
    add(
        Spec(
            "rule_parameters",
            "H3",
            drawing.rule_parameters,
            lambda: dict(request=_request(), upper_arm_length=0.3, forearm_length=0.27),
            {"upper_arm_length": "positive", "forearm_length": "positive"},
        )
    )
    # ---- model --------------------------------------------------------------------
    add(
        Spec(
            "exo_ul7_urdf",
            "H3",
            model.exo_ul7_urdf,
            lambda: dict(side="left", body_mass=60.0, height=1.6),
            {"side": "side", "body_mass": "positive", "height": "positive"},
        )
    )
    add(
        Spec(
            "segment_inertias",
            "H3",
            model.segment_inertias,
            lambda: dict(body_mass=60.0, height=1.6),
            {"body_mass": "positive", "height": "positive", "sex": "text"},
        )
    )
    add(
        Spec(
            "dh_parameters",
            "H3",
            model.dh_parameters,
            lambda: dict(side="right", upper_arm_length=0.3, forearm_length=0.27),
            {"side": "side", "upper_arm_length": "positive", "forearm_length": "positive"},
        )
    )
    add(
        Spec("joint_limits", "H3", model.joint_limits, lambda: dict(side="right"), {"side": "side"})
    )
    # ---- more public functions --------------------------------------------------------
    from armposture import reaching
    from armposture.wrist import gimbals, pointing, rotations

    add(
        Spec(
            "thorax_rotation",
            "H3",
            mocap.thorax_rotation,
            lambda: dict(
                ij=[0.0, 0.05, 1.4], c7=[0.0, -0.1, 1.5], px=[0.0, 0.08, 1.2], t8=[0.0, -0.12, 1.25]
            ),
            {"ij": "points", "c7": "points", "px": "points", "t8": "points"},
            documented={(a, "nan"): NAN_DOCUMENTED for a in ("ij", "c7", "px", "t8")},
        )
    )
    add(
        Spec(
            "base_from_lab_matrix",
            "H3",
            mocap.base_from_lab_matrix,
            lambda: dict(text="x right, y forward, z up"),
            {"text": "text"},
        )
    )
    add(
        Spec(
            "Recording.select",
            "H3",
            lambda **k: _recording().select(**k),
            lambda: dict(names=["A"]),
            {},
        )
    )
    add(
        Spec(
            "find_gaps",
            "H3",
            mocap.find_gaps,
            lambda: dict(values=_points(10)),
            {"values": "points"},
            documented={
                ("values", "nan"): ("NaN is the gap being found", lambda bad, out: len(out) >= 1)
            },
        )
    )
    add(
        Spec(
            "write_marker_csv",
            "H3",
            mocap.write_marker_csv,
            lambda: dict(path=_csv_file() + ".out.csv", recording=_recording()),
            {"units": "text"},
            names={"units": ("unit",)},
        )
    )
    add(
        Spec(
            "inverse_rotvec",
            "H3",
            rotations.inverse_rotvec,
            lambda: dict(rotvec=[0.1, 0, 0]),
            {"rotvec": "points"},
        )
    )
    add(
        Spec(
            "angle_vector_from_rotvec",
            "H3",
            wrist.angle_vector_from_rotvec,
            lambda: dict(rotvec=[0.1, 0.2, 0.0]),
            {"rotvec": "points"},
        )
    )
    add(
        Spec(
            "mean_quat_wxyz",
            "H3",
            rotations.mean_quat_wxyz,
            lambda: dict(quat_wxyz=np.array([[1.0, 0, 0, 0], [0.99, 0.141067, 0, 0]])),
            {"quat_wxyz": "quaternion", "atol": "tolerance"},
        )
    )
    add(
        Spec(
            "primary_from_samples",
            "H3",
            wrist.primary_from_samples,
            lambda: dict(R=np.stack([_rot(), np.eye(3)])),
            {"R": "rotation"},
        )
    )
    add(
        Spec(
            "torsion_on_surface",
            "H3",
            wrist.torsion_on_surface,
            lambda: dict(coefficients=np.zeros(6), n=[0.8, 0.6, 0.0]),
            {"coefficients": "vector6", "n": "points"},
        )
    )
    add(
        Spec(
            "fick_angles_from_matrix",
            "H3",
            gimbals.fick_angles_from_matrix,
            lambda: dict(R=_rot()),
            {"R": "rotation"},
        )
    )
    add(
        Spec(
            "helmholtz_angles_from_matrix",
            "H3",
            gimbals.helmholtz_angles_from_matrix,
            lambda: dict(R=_rot()),
            {"R": "rotation"},
        )
    )
    add(
        Spec(
            "cursor_from_pointing",
            "H3",
            pointing.cursor_from_pointing,
            lambda: dict(n=[0.8, 0.6, 0.0]),
            {"n": "points"},
        )
    )
    add(
        Spec(
            "wrist_from_angles",
            "H6",
            drawing.wrist_from_angles,
            lambda: dict(
                theta=0.3, eta=0.2, beta=0.5, alpha=0.1, upper_arm_length=0.3, forearm_length=0.27
            ),
            {
                "theta": "angles",
                "beta": "angles",
                "upper_arm_length": "positive",
                "forearm_length": "positive",
            },
        )
    )
    add(
        Spec(
            "base_from_st",
            "H6",
            drawing.base_from_st,
            lambda: dict(points_in_st=_points()),
            {"points_in_st": "points"},
        )
    )
    add(
        Spec(
            "fit_power_law",
            "H6",
            drawing.fit_power_law,
            lambda: dict(time=_ellipse()[0], positions=_ellipse()[1]),
            {"time": "times", "positions": "points", "max_harmonic": "optional count"},
        )
    )
    add(
        Spec(
            "segment_lengths(model)",
            "H3",
            model.segment_lengths,
            lambda: dict(height=1.7),
            {"height": "positive", "sex": "text"},
        )
    )
    add(
        Spec(
            "humerus_rotation",
            "H3",
            model.humerus_rotation,
            lambda: dict(plane_of_elevation=0.2, elevation=0.5, axial_rotation=0.1),
            {"plane_of_elevation": "angle", "elevation": "angle", "axial_rotation": "angle"},
        )
    )
    add(
        Spec(
            "minimum_jerk",
            "reaching",
            reaching.minimum_jerk,
            lambda: dict(tau=np.linspace(0, 1, 11)),
            {"tau": "angles"},
        )
    )
    add(
        Spec(
            "trajectory_slope",
            "reaching",
            reaching.trajectory_slope,
            lambda: dict(measured=np.linspace(0, 1, 20), estimated=np.linspace(0, 0.8, 20)),
            {"measured": "angles", "estimated": "angles"},
            documented={
                (a, v): (
                    "non-finite samples are skipped (documented)",
                    lambda bad, out: bool(np.isfinite(out)),
                )
                for a in ("measured", "estimated")
                for v in ("nan", "inf")
            },
        )
    )
    add(
        Spec(
            "mean_target_category",
            "reaching",
            reaching.mean_target_category,
            lambda: dict(error_rad=0.1),
            {"error_rad": "angle"},
            documented={("error_rad", v): UNDEFINED for v in ("nan", "inf")},
        )
    )
    add(
        Spec(
            "slope_category",
            "reaching",
            reaching.slope_category,
            lambda: dict(p=0.01),
            {"p": "angle"},
            documented={("p", v): UNDEFINED for v in ("nan", "inf")},
        )
    )
    return s


@cache
def specs() -> tuple[Spec, ...]:
    """Every spec (built once)."""
    from ._cases_cover import _cover_specs
    from ._cases_more import _more_specs

    return tuple(_specs() + _more_specs() + _cover_specs())


def argument_cases() -> list[tuple[str, str, str]]:
    """(spec name, argument, variant) of every argument case."""
    return [
        (sp.name, arg, variant)
        for sp in specs()
        for arg, kind in sp.kinds.items()
        for variant in BAD_VARIANTS[kind]
    ]
