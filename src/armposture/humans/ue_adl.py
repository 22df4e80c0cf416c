"""The UE-ADL database: its layout, its subjects, and its joint-centre model.

UE-ADL (MiaH-kin/UE_ADLdatabase, MIT licence; see ``../shared/data/README.md``):
per subject a folder ``ADLxxx/`` with one static trial ``ADLxxx_static.csv`` and task
trials ``ADLxxx{T}{S}{n}.csv`` (Vicon Nexus CSV, 100 Hz, mm): T = ``F`` forward
reach, ``A`` reach across, ``D`` drinking, ``C`` combing the hair; S = ``R``/``L`` arm;
n = repeat 1-5. ``subjects.csv`` (or the upstream ``ADLinfo.xlsx``) gives height,
mass, sex and tape-measured segment lengths.

**Joint centres** (:func:`calibrate_subject`, :func:`arm_centres`). Every landmark
is marked in the static trial only and carried into the task trials by the rigid
cluster of its segment (:mod:`armposture.mocap.clusters`):

* elbow = midpoint of the epicondyles ``LEP``/``MEP``, carried by the upper-arm
  cluster ``UAR1-4`` (the epicondyles belong to the humerus);
* wrist = midpoint of the styloids ``SPR``/``SPU``, carried by the forearm cluster
  ``LAR1-4`` (radius and ulna);
* glenohumeral centre: Rab, Petuskey and Bagley (2002, *Gait Posture* 15:113-119),
  17 % of the acromion-elbow distance below the acromion, computed in the static
  trial with the acromion at the centroid of the acromion cluster ``SHO1-4`` and
  "below" along the lab vertical (the subject sits upright), then carried by that
  cluster (the glenoid moves with the scapula). The cluster sits on a plate above
  the bone, so the acromion point is high by the plate's stand-off (about 1 cm);
  the greater-tubercle landmark ``GTH`` is kept as a check (it lies lateral to the
  humeral head, 2-5 cm from the centre).

**Base frame** (:func:`base_rotation`): there are no C7, T8, xiphoid or jugular-notch
markers (only ``STRN`` on the sternum), so the ISB thorax frame (Wu et al. 2005) cannot
be built. The base frame is fixed per subject from the static trial: z = the lab
vertical, x = the horizontal direction from the left to the right acromion cluster,
y = z x x (forward); its origin follows the glenohumeral centre of the arm frame by
frame. What it costs against a full ISB thorax: trunk flexion, lateral bending and
axial rotation during a trial are not followed (the subjects were told not to move the
trunk; the sternum marker's excursion per trial is reported as the check), and the
static trial's shoulder line stands for the thorax's medio-lateral axis (a protracted
or elevated shoulder girdle in the static pose turns it).

**Left arms** are mirrored into the right-arm convention: in the base frame
``x -> -x`` (docs/conventions.md: the left arm is the mirror image of the right one
about x = 0), so a left trial is analysed as a right arm and its swivel angle is the
right-arm swivel of the mirrored posture (``phi_right_convention = -phi_left``).
"""

from __future__ import annotations

import csv
import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .._validation import as_path, as_text, check_instance
from ..exceptions import DataFileError, InputError, MarkerError, OptionalDependencyError
from ..mocap.clusters import (
    RESIDUAL_FLAG_M,
    ClusterCalibration,
    ClusterPose,
    calibrate_cluster,
    fit_cluster,
)
from ..mocap.recording import Recording
from ..mocap.vicon import read_vicon_csv

__all__ = [
    "TASKS",
    "RAB_FRACTION",
    "TrialName",
    "SubjectInfo",
    "SubjectCalibration",
    "ArmCentres",
    "parse_trial_name",
    "read_subjects",
    "list_subjects",
    "list_trials",
    "static_path",
    "base_rotation",
    "calibrate_subject",
    "arm_centres",
    "FunctionalShoulder",
    "functional_shoulder",
]

#: Task letter -> task name.
TASKS: dict[str, str] = {"F": "forward", "A": "across", "D": "drink", "C": "comb"}
#: Glenohumeral centre below the acromion, fraction of the acromion-elbow distance
#: (Rab, Petuskey and Bagley 2002).
RAB_FRACTION = 0.17
_TRIAL = re.compile(r"^(?P<subject>ADL\d{3})(?P<task>[FADC])(?P<side>[RL])(?P<repeat>\d+)$")
_SIDES = {"R": "right", "L": "left"}


@dataclass(frozen=True)
class TrialName:
    """The parts of a trial name such as ``ADL003DR2``.

    Attributes:
        name: the full name.
        subject: ``"ADL003"``.
        task: ``"forward"``, ``"across"``, ``"drink"`` or ``"comb"``.
        side: ``"right"`` or ``"left"``.
        repeat: 1-5.
    """

    name: str
    subject: str
    task: str
    side: str
    repeat: int

    @property
    def prefix(self) -> str:
        """Marker prefix of the arm: ``"R"`` or ``"L"``."""
        return self.side[0].upper()


def parse_trial_name(name: str) -> TrialName:
    """Parse ``ADLxxx{F,A,D,C}{R,L}n`` (a file name with ``.csv`` is accepted).

    Raises:
        InputError: the name does not follow the UE-ADL convention.
    """
    stem = Path(as_text(name, "name")).name
    stem = stem[:-4] if stem.lower().endswith(".csv") else stem
    m = _TRIAL.match(stem)
    if not m:
        raise InputError(
            f"{name!r} is not a UE-ADL task trial name (ADLxxx + F/A/D/C + R/L + repeat, "
            "for example ADL003DR2)", argument="name")
    return TrialName(stem, m["subject"], TASKS[m["task"]], _SIDES[m["side"]], int(m["repeat"]))


@dataclass(frozen=True)
class SubjectInfo:
    """One row of ``subjects.csv``.

    Attributes:
        participant: ``"ADL001"``.
        height: stature [m].
        mass: body mass [kg].
        sex: ``"male"`` or ``"female"``.
        upper_arm: tape-measured upper-arm length per side [m] (``{"right": ..}``).
        lower_arm: tape-measured forearm length per side [m].
    """

    participant: str
    height: float
    mass: float
    sex: str
    upper_arm: dict[str, float] = field(default_factory=dict)
    lower_arm: dict[str, float] = field(default_factory=dict)


def _float(row: dict, key: str, source: str) -> float:
    try:
        value = float(row[key])
    except (KeyError, TypeError, ValueError):
        raise DataFileError(f"{source}: participant {row.get('participant')!r} has no number "
                            f"in column {key!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise DataFileError(f"{source}: participant {row.get('participant')!r}: {key} = "
                            f"{value} is not a positive number")
    return value


def _empty(value: object) -> bool:
    """A spreadsheet cell with nothing in it (None, NaN or blank text)."""
    if value is None:
        return True
    if isinstance(value, float):
        return math.isnan(value)
    return not str(value).strip()


def _rows_from_xlsx(path: Path) -> list[dict]:
    try:
        import pandas as pd

        frame = pd.read_excel(path)
    except ImportError as exc:
        raise OptionalDependencyError(
            f"reading {path.name} needs openpyxl (pip install openpyxl); or give the "
            "subjects as subjects.csv") from exc
    cols = {c: re.sub(r"[^a-z0-9]+", "_", str(c).lower()).strip("_") for c in frame.columns}
    frame = frame.rename(columns=cols)
    aliases = {"participant": ("participant", "subject", "id"),
               "height_m": ("height_m", "height"), "mass_kg": ("mass_kg", "weight_kg", "mass",
                                                              "weight"),
               "sex": ("sex", "gender"),
               # the upstream sheet's segment columns [mm]: left/right upper/lower arm
               "left_upper_arm_mm": ("left_upper_arm_mm", "lua"),
               "left_lower_arm_mm": ("left_lower_arm_mm", "lla"),
               "right_upper_arm_mm": ("right_upper_arm_mm", "rua"),
               "right_lower_arm_mm": ("right_lower_arm_mm", "rla")}
    rows = []
    for rec in frame.to_dict("records"):
        row = {}
        for key, names in aliases.items():
            for n in names:
                if n in rec:
                    row[key] = rec[n]
                    break
        if not str(row.get("participant", "")).startswith("ADL"):
            continue
        # The sheet lists participants planned but not recorded (ADL017-ADL158 upstream)
        # with every measurement empty: they hold no data, as subjects.csv leaves them out.
        if all(_empty(row.get(k)) for k in ("height_m", "mass_kg")):
            continue
        rows.append(row)
    return rows


def read_subjects(data_dir: str | os.PathLike[str]) -> dict[str, SubjectInfo]:
    """The subjects of a UE-ADL folder, from ``subjects.csv`` (or ``ADLinfo.xlsx``).

    Args:
        data_dir: the folder holding ``ADLxxx/`` and ``subjects.csv``.

    Returns:
        participant -> :class:`SubjectInfo`.

    Raises:
        DataFileError: neither file exists, or a row lacks height or mass.
        OptionalDependencyError: only the xlsx exists and openpyxl (a dependency) is missing.
    """
    data_dir = as_path(data_dir, "data_dir")
    path = data_dir / "subjects.csv"
    if path.is_file():
        with open(path, encoding="utf-8-sig", newline="") as fh:
            rows = list(csv.DictReader(fh))
    elif (data_dir / "ADLinfo.xlsx").is_file():
        path = data_dir / "ADLinfo.xlsx"
        rows = _rows_from_xlsx(path)
    else:
        raise DataFileError(f"{data_dir}: neither subjects.csv nor ADLinfo.xlsx found (the "
                            "UE-ADL layout has one of them beside the ADLxxx folders)")
    out: dict[str, SubjectInfo] = {}
    for row in rows:
        pid = str(row.get("participant", "")).strip()
        if not pid:
            continue
        sex = "female" if str(row.get("sex", "")).strip().upper().startswith("F") else "male"
        lengths: dict[str, dict[str, float]] = {"upper": {}, "lower": {}}
        for seg in ("upper", "lower"):
            for side in ("left", "right"):
                key = f"{side}_{seg}_arm_mm"
                try:
                    lengths[seg][side] = 1e-3 * float(row[key])
                except (KeyError, TypeError, ValueError):
                    pass
        out[pid] = SubjectInfo(pid, _float(row, "height_m", str(path)),
                               _float(row, "mass_kg", str(path)), sex,
                               lengths["upper"], lengths["lower"])
    return out


def list_subjects(data_dir: str | os.PathLike[str]) -> list[str]:
    """The ``ADLxxx`` folders of ``data_dir``, sorted."""
    data_dir = as_path(data_dir, "data_dir")
    if data_dir.exists() and not data_dir.is_dir():
        raise DataFileError(f"{data_dir} is a file, not the UE-ADL folder (DATA_DIR: the folder "
                            "holding ADLxxx/ and subjects.csv)")
    if not data_dir.is_dir():
        raise DataFileError(f"UE-ADL folder not found: {data_dir}")
    return sorted(p.name for p in data_dir.iterdir() if p.is_dir() and re.fullmatch(
        r"ADL\d{3}", p.name))


def list_trials(subject_dir: str | os.PathLike[str]) -> list[Path]:
    """The task-trial files of one subject folder, sorted (angles files excluded).

    Returns:
        The paths (possibly empty: a folder with no trials is the caller's to report).
    """
    subject_dir = as_path(subject_dir, "subject_dir")
    if not subject_dir.is_dir():
        raise DataFileError(f"subject folder not found: {subject_dir}")
    return sorted(p for p in subject_dir.glob("*.csv") if _TRIAL.match(p.stem))


def static_path(subject_dir: str | os.PathLike[str]) -> Path:
    """The static trial of a subject folder.

    Raises:
        DataFileError: it is missing (every task trial of the subject needs it: the
            landmarks are marked there only).
    """
    subject_dir = as_path(subject_dir, "subject_dir")
    path = subject_dir / f"{subject_dir.name}_static.csv"
    if not path.is_file():
        raise DataFileError(
            f"static trial {path} not found: the UE-ADL landmarks (epicondyles, styloids, "
            "greater tubercle) are marked only there, so no task trial of "
            f"{subject_dir.name} can be processed without it", argument="static")
    return path


def _centroid(rec: Recording, names: list[str]) -> np.ndarray:
    with np.errstate(invalid="ignore"):
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            return np.nanmean([np.asarray(rec.markers[n]) for n in names], axis=0)


def base_rotation(static: Recording) -> np.ndarray:
    """Rotation lab -> base frame of a subject, from the static trial, shape ``(3, 3)``.

    Rows: x = horizontal unit vector from the left to the right acromion cluster
    centroid, y = z x x (forward), z = the lab vertical (0, 0, 1).

    Raises:
        MarkerError: an acromion cluster marker is missing.
    """
    right = np.nanmean(_centroid(static, [f"RSHO{i}" for i in range(1, 5)]), axis=0)
    left = np.nanmean(_centroid(static, [f"LSHO{i}" for i in range(1, 5)]), axis=0)
    z = np.array([0.0, 0.0, 1.0])
    x = right - left
    x = x - (x @ z) * z
    norm = float(np.linalg.norm(x))
    if not np.isfinite(norm) or norm < 0.05:
        raise MarkerError(f"{static.name}: the acromion clusters are not seen apart in the "
                          "static trial; no base frame", argument="static")
    x /= norm
    return np.stack([x, np.cross(z, x), z])


@dataclass(frozen=True)
class SubjectCalibration:
    """Clusters of one arm calibrated on the static trial.

    Attributes:
        side: ``"right"`` or ``"left"``.
        clusters: ``"SHO"``, ``"UAR"``, ``"LAR"``, ``"HAN"`` -> calibration (the
            shoulder cluster carries the landmark ``"GH"``).
        base_from_lab: ``(3, 3)`` from :func:`base_rotation`.
        static_centres: ``"shoulder"``, ``"elbow"``, ``"wrist"``, ``"tubercle"`` in the
            static trial (lab frame, mean over its frames) [m].
        source: the static trial.
    """

    side: str
    clusters: dict[str, ClusterCalibration]
    base_from_lab: np.ndarray
    static_centres: dict[str, np.ndarray]
    source: str


def calibrate_subject(static: Recording, side: str) -> SubjectCalibration:
    """Calibrate the four clusters of one arm on the static trial.

    Args:
        static: the static trial.
        side: ``"right"`` or ``"left"``.

    Returns:
        The calibration.

    Raises:
        MarkerError: a landmark or cluster marker missing from the static trial.
        DegenerateFitError: a cluster with fewer than three markers seen.
    """
    check_instance(static, "static", Recording)
    if not isinstance(side, str) or side not in _SIDES.values():
        raise InputError(f"side must be 'right' or 'left', got {side!r}", argument="side")
    p = side[0].upper()
    cl = {k: [f"{p}{k}{i}" for i in range(1, 5)] for k in ("SHO", "UAR", "LAR", "HAN")}
    for n in (f"{p}LEP", f"{p}MEP", f"{p}SPR", f"{p}SPU", f"{p}GTH"):
        static.markers[n]
    lep, mep = (np.nanmean(np.asarray(static.markers[f"{p}{n}"]), axis=0) for n in ("LEP", "MEP"))
    spr, spu = (np.nanmean(np.asarray(static.markers[f"{p}{n}"]), axis=0) for n in ("SPR", "SPU"))
    elbow = 0.5 * (lep + mep)
    acromion = np.nanmean(_centroid(static, cl["SHO"]), axis=0)
    up = np.array([0.0, 0.0, 1.0])
    gh = acromion - RAB_FRACTION * float(np.linalg.norm(acromion - elbow)) * up
    frames = static.n_frames
    with_gh = static.with_markers(
        {**{k: np.asarray(v) for k, v in static.markers.items()},
         "GH": np.broadcast_to(gh, (frames, 3))},
        note="GH: Rab et al. 2002 regression from the acromion-cluster centroid")
    clusters = {
        "SHO": calibrate_cluster(with_gh, f"{p}SHO", cl["SHO"], ["GH"]),
        "UAR": calibrate_cluster(static, f"{p}UAR", cl["UAR"], [f"{p}GTH", f"{p}LEP", f"{p}MEP"]),
        "LAR": calibrate_cluster(static, f"{p}LAR", cl["LAR"], [f"{p}SPR", f"{p}SPU"]),
        "HAN": calibrate_cluster(static, f"{p}HAN", cl["HAN"], []),
    }
    centres = {"shoulder": gh, "elbow": elbow, "wrist": 0.5 * (spr + spu),
               "tubercle": np.nanmean(np.asarray(static.markers[f"{p}GTH"]), axis=0),
               "acromion": acromion}
    return SubjectCalibration(side, clusters, base_rotation(static), centres, static.source)


@dataclass
class ArmCentres:
    """Joint centres of one arm in one trial.

    Attributes:
        side: ``"right"`` or ``"left"``.
        lab: ``"shoulder"``, ``"elbow"``, ``"wrist"``, ``"fingertip"`` -> ``(frames, 3)``
            [m], lab frame.
        base: the same minus the shoulder, in the base frame, left arms mirrored
            (``x -> -x``) into the right-arm convention, ``(frames, 3)`` [m] (the
            shoulder itself is the origin and is omitted).
        poses: cluster -> pose (residuals per frame).
        usable: frames where every centre is defined and no carrying cluster is
            flagged, ``(frames,)``.
        notes: what was excluded and why.
        trunk_excursion_mm: largest distance of the sternum marker from its median
            position over the trial [mm] (the check on the fixed base frame).
    """

    side: str
    lab: dict[str, np.ndarray]
    base: dict[str, np.ndarray]
    poses: dict[str, ClusterPose]
    usable: np.ndarray
    notes: list[str] = field(default_factory=list)
    trunk_excursion_mm: float = float("nan")


def arm_centres(
    recording: Recording, calibration: SubjectCalibration, *,
    threshold: float = RESIDUAL_FLAG_M,
) -> ArmCentres:
    """Shoulder, elbow, wrist and fingertip of one arm in a task trial.

    Args:
        recording: the task trial (Vicon CSV, lab frame of the static trial).
        calibration: the arm's static calibration.
        threshold: cluster residual above which a frame is excluded [m].

    Returns:
        The centres, lab and base frame (left arms mirrored).

    Raises:
        MarkerError: a cluster has fewer than three usable markers, or the fingertip
            marker is missing.
    """
    check_instance(recording, "recording", Recording)
    check_instance(calibration, "calibration", SubjectCalibration)
    p = calibration.side[0].upper()
    poses = {k: fit_cluster(recording, c, threshold=threshold)
             for k, c in calibration.clusters.items()}
    shoulder = poses["SHO"].landmark("GH")
    elbow = 0.5 * (poses["UAR"].landmark(f"{p}LEP") + poses["UAR"].landmark(f"{p}MEP"))
    wrist = 0.5 * (poses["LAR"].landmark(f"{p}SPR") + poses["LAR"].landmark(f"{p}SPU"))
    fingertip = np.array(recording.markers[f"{p}FTP"])
    lab = {"shoulder": shoulder, "elbow": elbow, "wrist": wrist, "fingertip": fingertip}
    rot = calibration.base_from_lab
    mirror = np.array([-1.0, 1.0, 1.0]) if calibration.side == "left" else np.ones(3)
    base = {k: mirror * ((v - shoulder) @ rot.T) for k, v in lab.items() if k != "shoulder"}
    notes: list[str] = []
    defined = np.all(np.isfinite(np.concatenate([shoulder, elbow, wrist], axis=1)), axis=1)
    flagged = np.zeros(recording.n_frames, bool)
    for k in ("SHO", "UAR", "LAR"):
        f = poses[k].flagged
        if f.any():
            notes.append(f"{int(f.sum())} frames with the {p}{k} cluster residual above "
                         f"{1e3 * threshold:.0f} mm (soft tissue or a marker swap): excluded")
        flagged |= f
        und = ~poses[k].defined
        if und.any():
            notes.append(f"{int(und.sum())} frames with fewer than three {p}{k} markers seen: "
                         "no pose, excluded")
    usable = defined & ~flagged
    excursion = float("nan")
    if "STRN" in recording.markers:
        s = np.asarray(recording.markers["STRN"])
        ok = np.all(np.isfinite(s), axis=1)
        if ok.any():
            excursion = float(1e3 * np.max(np.linalg.norm(s[ok] - np.median(s[ok], axis=0),
                                                          axis=1)))
    return ArmCentres(calibration.side, lab, base, poses, usable, notes, excursion)


@dataclass(frozen=True)
class FunctionalShoulder:
    """The glenohumeral centre as the centre of rotation of the upper-arm cluster.

    Attributes:
        centre_in_cluster: the centre in the acromion cluster's frame, ``(3,)`` [m].
        rms: RMS sphere-fit residual [m].
        offset_from_regression: functional minus Rab et al. centre in the base frame
            (static trial), ``(3,)`` [m].
        frames: samples used.
    """

    centre_in_cluster: np.ndarray
    rms: float
    offset_from_regression: np.ndarray
    frames: int


def functional_shoulder(recordings: list[Recording], calibration: SubjectCalibration,
                        static: Recording, *, step: int = 5) -> FunctionalShoulder:
    """A check on the regression: the functional glenohumeral centre (sphere fit).

    The four upper-arm cluster markers, expressed in the acromion cluster's frame,
    each move on a sphere about the glenohumeral centre; the common centre is found
    by linear least squares (:func:`armposture.mocap.joint_centres.fit_sphere_centre`)
    over the given trials (every ``step``-th frame).

    Args:
        recordings: task trials of the arm (combing and drinking explore the most).
        calibration: the arm's calibration.
        static: the static trial (to compare with the regression there).
        step: frame stride.

    Returns:
        The centre and its offset from the Rab et al. (2002) centre.
    """
    from ..mocap.joint_centres import fit_sphere_centre

    p = calibration.side[0].upper()
    sho = calibration.clusters["SHO"]
    local: list[list[np.ndarray]] = [[] for _ in range(4)]
    for rec in recordings:
        pose = fit_cluster(rec, sho)
        for i in range(4):
            m = np.asarray(rec.markers[f"{p}UAR{i + 1}"])
            local[i].append(np.einsum("fji,fj->fi", pose.rotation, m - pose.translation)[::step])
    centre, _, rms = fit_sphere_centre([np.concatenate(x) for x in local])
    pose = fit_cluster(static, sho)
    d = np.nanmean(pose.point(centre) - pose.landmark("GH"), axis=0) @ calibration.base_from_lab.T
    if calibration.side == "left":
        d = d * np.array([-1.0, 1.0, 1.0])
    return FunctionalShoulder(centre, rms, d, int(sum(len(x) for x in local[0])))


def read_trial(path: str | os.PathLike[str]) -> Recording:
    """Read a UE-ADL trial (Vicon CSV) with the lab axes declared."""
    return read_vicon_csv(path, axes="x right, y forward, z up")


__all__.append("read_trial")
