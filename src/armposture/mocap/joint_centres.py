"""Shoulder, elbow and wrist centres from markers, by a small declarative mapping.

A :class:`ArmMarkerMap` says, for one marker set, how each centre is obtained:

* :class:`Marker` - one marker as the centre;
* :class:`EpicondyleOffset` - the elbow centre from a lateral epicondyle marker
  moved medially by half the elbow width along the flexion axis (when the medial
  epicondyle is not marked: the lateral marker alone biases the swivel angle by
  about -22 deg on the box-lifting trial);
* :class:`Midpoint` - the mean of several markers (the epicondyles for the elbow,
  the styloids for the wrist, a cluster centroid);
* :class:`AcromionOffset` - the shoulder centre below an acromion marker by a
  fraction of the acromion-elbow distance, along the thorax's downward axis
  (Rab, Petuskey and Bagley 2002: 17 %, the default);
* :class:`FunctionalSphere` - the shoulder centre as the common centre of the
  spheres traced by humerus markers in a reference cluster's frame (linear least
  squares; for the wheelchair trial, the arm cluster and the lateral epicondyle in
  the frame of the acromion cluster ``ScapulaR1-3``).

Presets for the three recordings in ``../shared/data`` are in :data:`PRESETS`.
The computed centres stay in the laboratory frame; :meth:`JointCentres.in_base_frame`
expresses them in the arm's base frame (x right, y forward, z up, origin at the
shoulder), by the thorax frame when the map names thorax markers and by the
declared lab axes otherwise.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field, fields
from typing import Any, get_args

import numpy as np

from .._validation import (
    CheckedFields,
    Positive,
    as_choice,
    as_instances,
    as_text,
    as_vectors,
    check_instance,
)
from ..exceptions import DegenerateFitError, InputError, ShapeError
from .axes import base_from_lab_matrix, thorax_rotation, to_base_frame
from .recording import Recording

__all__ = [
    "Marker",
    "Midpoint",
    "AcromionOffset",
    "EpicondyleOffset",
    "FunctionalSphere",
    "ThoraxMarkers",
    "StaticClusterTrunk",
    "ArmMarkerMap",
    "JointCentres",
    "PRESETS",
    "joint_centres",
    "fit_sphere_centre",
    "cluster_frames",
    "static_trunk_rotation",
]


def _marker_names(value: str | Iterable[Any]) -> Iterator[str]:
    """The marker names in a field: a name, or a sequence of names or of sequences."""
    if isinstance(value, str):
        yield value
    else:
        for item in value:
            yield from _marker_names(item)


def _marker_fields(cls: type) -> tuple[tuple[str, bool], ...]:
    """``(name, is_tuple)`` of the fields of a rule that name markers, in field order.

    A field names markers when it is typed ``str`` (one marker) or as a tuple of
    names (``tuple[str, ...]``, ``tuple[tuple[str, str, str], ...]``).
    """
    out = []
    for f in fields(cls):
        kind = "str" if f.type is str else str(f.type)  # a string under postponed annotations
        if kind == "str" or kind.startswith(("tuple[str", "tuple[tuple[str")):
            out.append((f.name, kind != "str"))
    return tuple(out)


class _MarkerRule(CheckedFields):
    """Base of the rules: the fields typed as names (``str``, tuples of ``str``) name markers.

    :meth:`markers` reads those fields in their order; the number fields are typed
    (:data:`~armposture._validation.Positive`) and checked on construction.
    """

    def __post_init__(self) -> None:
        """Check the fields: a marker field is text, or a non-empty tuple of names."""
        for name, is_tuple in _marker_fields(type(self)):
            label = f"{type(self).__name__}.{name}"
            value = getattr(self, name)
            if not is_tuple:
                as_text(value, label)
                continue
            for item in as_instances(value, label, (str, tuple, list), empty=False):
                if not isinstance(item, str):
                    as_instances(item, label, str, empty=False)
        super().__post_init__()

    def markers(self) -> tuple[str, ...]:
        """Names of the markers this rule reads, in the order of its fields."""
        names = (getattr(self, f) for f, _ in _marker_fields(type(self)))
        return tuple(n for value in names for n in _marker_names(value))


@dataclass(frozen=True)
class Marker(_MarkerRule):
    """The centre is one marker."""

    name: str


@dataclass(frozen=True)
class Midpoint(_MarkerRule):
    """The centre is the mean of the markers ``names`` (NaN if one is missing)."""

    names: tuple[str, ...]


@dataclass(frozen=True)
class EpicondyleOffset(_MarkerRule):
    """Elbow centre from a lateral epicondyle marker moved medially along the flexion axis.

    With no medial epicondyle marker, the elbow centre is taken ``half_width`` from
    the lateral epicondyle along the elbow flexion axis, estimated as the normal of
    the plane shoulder-elbow-wrist (a fixed point: the corrected elbow and the
    plane it defines are iterated until the offset is normal to that plane). The
    normal is oriented laterally with the arm's side (for the right arm
    ``(E - S) x (W - E)`` points laterally when the elbow is flexed).

    Attributes:
        lateral: the lateral epicondyle marker.
        half_width: half the epicondylar width [m] (0.035 m by default: the two
            epicondyle markers of the box-lifting trial are 69 +- 3 mm apart). On that
            trial this rule moves the swivel angle by +3.9 deg (SD 5.5) against the
            epicondyle midpoint, the lateral marker alone by -21.8 deg (SD 11.5)
            (``experiments/mocap_marker_choices.py``).
    """

    lateral: str
    half_width: Positive = 0.035


@dataclass(frozen=True)
class AcromionOffset(_MarkerRule):
    """Shoulder centre: ``acromion - fraction * |acromion - elbow| * up_thorax``.

    Attributes:
        acromion: marker on the acromion (``ACRO_tip``, ``RSHO``).
        fraction: offset as a fraction of the acromion-elbow centre distance
            (0.17 after Rab et al. 2002).
    """

    acromion: str
    fraction: Positive = 0.17


@dataclass(frozen=True)
class FunctionalSphere(_MarkerRule):
    """Shoulder centre as the centre of rotation of humerus markers in a cluster frame.

    Attributes:
        moving: markers fixed to the humerus (each traces a sphere of its own radius
            about the centre).
        reference: three markers of the proximal cluster (scapula/acromion or thorax)
            defining the frame in which the centre is fixed.
    """

    moving: tuple[str, ...]
    reference: tuple[str, str, str]


@dataclass(frozen=True)
class ThoraxMarkers(_MarkerRule):
    """Markers of the ISB thorax frame (see :func:`armposture.mocap.axes.thorax_rotation`)."""

    ij: str
    c7: str
    px: str
    t8: str


@dataclass(frozen=True)
class StaticClusterTrunk(_MarkerRule):
    """Trunk orientation from clusters calibrated on a static trial.

    For recordings with no usable thorax markers: in the static trial the subject
    sits upright with the base frame aligned with the declared lab axes; each
    cluster's orientation is recorded there, and in the movement the trunk is
    assumed to turn as the clusters do (the chordal mean of the clusters' rotations
    from their static orientation, projected on SO(3)). The acromion clusters move
    with the shoulder girdle, not only the thorax, so this is an approximation of
    the thorax (errors of the order of the scapula's rotation on the thorax); it is
    far closer to the trunk than the lab axes for a wheelchair racer whose trunk is
    flexed far forward.

    Attributes:
        clusters: three marker names per cluster.
    """

    clusters: tuple[tuple[str, str, str], ...]


PointRule = Marker | Midpoint | EpicondyleOffset | AcromionOffset | FunctionalSphere


@dataclass(frozen=True)
class ArmMarkerMap:
    """How to obtain the arm's joint centres from one marker set.

    Attributes:
        name: preset name.
        side: ``"right"`` or ``"left"``.
        shoulder, elbow, wrist: rules for each centre.
        thorax: thorax markers (per-frame base frame), or None to use ``lab_axes``.
        lab_axes: declared axis convention of the laboratory (used without thorax,
            and for the "up" of :class:`AcromionOffset`).
        head: rule for the head centre (Criterion I's virtual target), or None.
        notes: where this mapping departs from anatomy, in words.
    """

    name: str
    side: str
    shoulder: PointRule
    elbow: Marker | Midpoint | EpicondyleOffset
    wrist: PointRule
    thorax: ThoraxMarkers | None = None
    lab_axes: str = "x right, y forward, z up"
    head: PointRule | None = None
    notes: str = ""
    trunk: StaticClusterTrunk | None = None

    def __post_init__(self) -> None:
        as_text(self.name, "ArmMarkerMap.name")
        as_choice(self.side, "ArmMarkerMap.side", ("right", "left"))
        as_text(self.lab_axes, "ArmMarkerMap.lab_axes")
        for name in ("shoulder", "elbow", "wrist"):
            check_instance(getattr(self, name), f"ArmMarkerMap.{name}", get_args(PointRule))

    def required_markers(self) -> tuple[str, ...]:
        """Every marker the mapping reads."""
        names: list[str] = []
        for rule in (self.shoulder, self.elbow, self.wrist, self.thorax, self.head, self.trunk):
            if rule is not None:
                names.extend(n for n in rule.markers() if n not in names)
        return tuple(names)


#: Mappings for the recordings of ``../shared/data`` (see docs/mocap.md).
PRESETS: dict[str, ArmMarkerMap] = {
    "pyomeca_box_lifting": ArmMarkerMap(
        name="pyomeca_box_lifting",
        side="right",
        shoulder=AcromionOffset("ACRO_tip", 0.17),
        elbow=Midpoint(("EPICl", "EPICm")),
        wrist=Midpoint(("STYLr", "STYLu")),
        thorax=ThoraxMarkers(ij="STER", c7="T1", px="XIPH", t8="T10"),
        lab_axes="x backward, y right, z up",
        head=None,
        notes="T1 stands for C7 and T10 for T8 in the ISB thorax frame; no head markers.",
    ),
    "kineticstoolkit_wheelchair": ArmMarkerMap(
        name="kineticstoolkit_wheelchair",
        side="right",
        shoulder=FunctionalSphere(
            ("ArmR1", "ArmR2", "ArmR3", "LateralEpicondyleR"),
            ("ScapulaR1", "ScapulaR2", "ScapulaR3"),
        ),
        elbow=EpicondyleOffset("LateralEpicondyleR", 0.035),
        wrist=Midpoint(("GloveR1", "GloveR2", "GloveR3")),
        thorax=None,
        lab_axes="x forward, y up, z right",
        head=Midpoint(("Head1", "Head2", "Head3")),
        trunk=StaticClusterTrunk(
            (("ScapulaL1", "ScapulaL2", "ScapulaL3"), ("ScapulaR1", "ScapulaR2", "ScapulaR3"))
        ),
        notes=(
            "No medial epicondyle or styloid markers: the elbow is the lateral epicondyle "
            "moved 35 mm medially along the flexion axis (EpicondyleOffset) and the wrist "
            "is the centroid of the glove cluster on the back of the hand. The sternum marker is "
            "missing in 97% of frames: the trunk orientation comes from the two acromion "
            "clusters calibrated on the static trial (StaticClusterTrunk), or the lab axes "
            "when no static trial is given."
        ),
    ),
    "kineticstoolkit_tennis_serve": ArmMarkerMap(
        name="kineticstoolkit_tennis_serve",
        side="right",
        shoulder=AcromionOffset("RSHO", 0.17),
        elbow=EpicondyleOffset("RELB", 0.035),
        wrist=Midpoint(("RWRA", "RWRB")),
        thorax=ThoraxMarkers(ij="CLAV", c7="C7", px="STRN", t8="T10"),
        lab_axes="x right, y forward, z up",
        head=Midpoint(("LFHD", "RFHD", "LBHD", "RBHD")),
        notes="Plug-in-Gait: RELB is on the lateral epicondyle, moved 35 mm medially.",
    ),
}


@dataclass
class JointCentres:
    """Joint centres per frame, laboratory frame.

    Attributes:
        shoulder, elbow, wrist: shape ``(frames, 3)`` [m], NaN where not computable.
        base_from_lab: rotation ``(frames, 3, 3)`` with ``p_base = R @ (p - shoulder)``.
        head: shape ``(frames, 3)`` [m] or None.
        info: how each centre was obtained (for reports).
    """

    shoulder: np.ndarray
    elbow: np.ndarray
    wrist: np.ndarray
    base_from_lab: np.ndarray
    head: np.ndarray | None = None
    info: dict[str, object] = field(default_factory=dict)

    def in_base_frame(self) -> dict[str, np.ndarray]:
        """Elbow, wrist (and head) in the base frame (shoulder at the origin).

        Returns:
            ``{"elbow": (frames, 3), "wrist": (frames, 3), "head": (frames, 3) or
            absent}`` [m].
        """
        out = {
            "elbow": to_base_frame(self.elbow, self.shoulder, self.base_from_lab),
            "wrist": to_base_frame(self.wrist, self.shoulder, self.base_from_lab),
        }
        if self.head is not None:
            out["head"] = to_base_frame(self.head, self.shoulder, self.base_from_lab)
        return out


def cluster_frames(m1: np.ndarray, m2: np.ndarray, m3: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Orthonormal frames of a three-marker cluster.

    Origin at ``m1``; x along ``m2 - m1``; z normal to the cluster plane; y = z x x.

    Args:
        m1: first marker, shape ``(frames, 3)`` [m], lab frame.
        m2: second marker, shape ``(frames, 3)`` [m].
        m3: third marker, shape ``(frames, 3)`` [m].

    Returns:
        ``(origin (frames, 3), rotation (frames, 3, 3))`` with columns the cluster axes
        in lab coordinates, so ``p_lab = origin + R @ p_cluster``.
    """
    x = m2 - m1
    z = np.cross(x, m3 - m1)
    with np.errstate(invalid="ignore", divide="ignore"):
        x = x / np.linalg.norm(x, axis=-1, keepdims=True)
        z = z / np.linalg.norm(z, axis=-1, keepdims=True)
    y = np.cross(z, x)
    return m1, np.stack([x, y, z], axis=-1)


def fit_sphere_centre(points: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray, float]:
    """Common centre of spheres traced by several points (linear least squares).

    For point k at sample i: ``|p_ki|^2 = 2 c . p_ki + d_k`` with ``d_k = r_k^2 - |c|^2``.

    Args:
        points: one array ``(samples, 3)`` per moving point (NaN rows ignored).

    Returns:
        ``(centre (3,), radii (K,), rms residual [m])``.

    Raises:
        DegenerateFitError: fewer than 10 samples, or samples with too little spread
            (the rotation explored is too small to locate a centre).
    """
    points = [as_vectors(p, f"points[{k}]", finite=False)
              for k, p in enumerate(as_instances(points, "points", (np.ndarray, list, tuple),
                                                 empty=False))]
    rows, rhs = [], []
    k_count = len(points)
    for k, p in enumerate(points):
        if p.ndim != 2:
            raise ShapeError(f"points[{k}] must have shape (samples, 3), got {p.shape}; "
                             "points is a list of such arrays (one per session).",
                             argument="points")
        p = p[np.all(np.isfinite(p), axis=1)]
        a = np.zeros((len(p), 3 + k_count))
        a[:, :3] = 2.0 * p
        a[:, 3 + k] = 1.0
        rows.append(a)
        rhs.append(np.sum(p * p, axis=1))
    a = np.concatenate(rows)
    b = np.concatenate(rhs)
    if len(a) < 10:
        raise DegenerateFitError(f"sphere fit needs >= 10 samples, got {len(a)}")
    sol, *_ = np.linalg.lstsq(a, b, rcond=None)
    cond = np.linalg.cond(a)
    if not np.isfinite(cond) or cond > 1e8:
        raise DegenerateFitError(f"sphere fit is ill-conditioned (condition {cond:.3g})")
    centre = sol[:3]
    radii2 = sol[3:] + centre @ centre
    if np.any(radii2 <= 0):
        raise DegenerateFitError("sphere fit gave a negative squared radius")
    radii = np.sqrt(radii2)
    res = []
    for k, p in enumerate(points):
        p = p[np.all(np.isfinite(p), axis=1)]
        res.append(np.linalg.norm(p - centre, axis=1) - radii[k])
    rms = float(np.sqrt(np.mean(np.concatenate(res) ** 2)))
    return centre, radii, rms


def _point(rec: Recording, rule: Marker | Midpoint) -> np.ndarray:
    if isinstance(rule, Marker):
        return np.array(rec.markers[rule.name])
    return np.mean([rec.markers[n] for n in rule.names], axis=0)


def _mean_rotation(rotations: list[np.ndarray]) -> np.ndarray:
    """Chordal mean of rotations ``(frames, 3, 3)``, projected on SO(3) (NaN propagates)."""
    m = np.sum(rotations, axis=0)
    out = np.full_like(m, np.nan)
    ok = np.all(np.isfinite(m), axis=(1, 2))
    u, _, vt = np.linalg.svd(m[ok])
    d = np.sign(np.linalg.det(u @ vt))
    u[:, :, 2] *= d[:, None]
    out[ok] = u @ vt
    return out


def static_trunk_rotation(
    recording: Recording, static: Recording, trunk: StaticClusterTrunk, lab_axes: str
) -> np.ndarray:
    """Per-frame ``base_from_lab`` rotation from clusters calibrated on a static trial.

    Args:
        recording: the movement.
        static: the static trial (subject upright, base axes = declared lab axes).
        trunk: the clusters.
        lab_axes: the declared lab convention of the static trial.

    Returns:
        Shape ``(frames, 3, 3)``, NaN where a cluster is missing.

    Raises:
        DegenerateFitError: a cluster is never fully visible in the static trial.
    """
    b_static = base_from_lab_matrix(lab_axes).T  # columns: base axes in lab coordinates
    estimates = []
    for names in trunk.clusters:
        _, c_static = cluster_frames(*(np.array(static.markers[n]) for n in names))
        ok = np.all(np.isfinite(c_static), axis=(1, 2))
        if not ok.any():
            raise DegenerateFitError(f"cluster {names} is never complete in the static trial")
        c0 = (
            _mean_rotation([c_static[ok]])[0]
            if ok.sum() == 1
            else _mean_rotation([np.mean(c_static[ok], axis=0, keepdims=True)])[0]
        )
        _, c = cluster_frames(*(np.array(recording.markers[n]) for n in names))
        estimates.append(c @ c0.T @ b_static)  # base axes (columns) in lab, per frame
    b = _mean_rotation(estimates)
    return np.swapaxes(b, 1, 2)


def joint_centres(
    recording: Recording, mapping: ArmMarkerMap | str, *, static: Recording | None = None
) -> JointCentres:
    """Compute the shoulder, elbow, wrist (and head) centres of a recording.

    Args:
        recording: the recording (fill gaps first if wanted; NaN propagates).
        mapping: an :class:`ArmMarkerMap` or the name of a preset in :data:`PRESETS`.
        static: the static trial, used when the map has a :class:`StaticClusterTrunk`
            (without it the declared lab axes are used and ``info`` says so).

    Returns:
        The centres in the lab frame and the per-frame rotation to the base frame.

    Raises:
        MarkerError: a marker named by the mapping is missing (lists the available).
        InputError: unknown preset name.
        DegenerateFitError: the functional shoulder fit is undetermined.
    """
    check_instance(recording, "recording", Recording)
    if static is not None:
        check_instance(static, "static", Recording)
    check_instance(mapping, "mapping", (ArmMarkerMap, str))
    if isinstance(mapping, str):
        if mapping not in PRESETS:
            raise InputError(f"unknown marker map {mapping!r}; presets: {', '.join(PRESETS)}")
        mapping = PRESETS[mapping]
    for n in mapping.required_markers():
        recording.markers[n]  # raises MarkerError listing the available markers
    n_frames = recording.n_frames
    info: dict[str, object] = {"map": mapping.name, "notes": mapping.notes}

    if mapping.thorax is not None:
        t = mapping.thorax
        rot = thorax_rotation(
            recording.markers[t.ij],
            recording.markers[t.c7],
            recording.markers[t.px],
            recording.markers[t.t8],
        )
        info["base_frame"] = "thorax (ISB) from markers"
    elif mapping.trunk is not None and static is not None:
        rot = static_trunk_rotation(recording, static, mapping.trunk, mapping.lab_axes)
        info["base_frame"] = (
            "trunk from the clusters "
            + ", ".join("/".join(c) for c in mapping.trunk.clusters)
            + f" calibrated on the static trial {static.name}"
        )
    else:
        rot = np.broadcast_to(base_from_lab_matrix(mapping.lab_axes), (n_frames, 3, 3)).copy()
        base_frame = f"declared lab axes {mapping.lab_axes!r}"
        if mapping.trunk is not None:
            base_frame += " (no static trial given for the trunk clusters)"
        info["base_frame"] = base_frame

    if not isinstance(mapping.wrist, Marker | Midpoint):
        raise InputError("the wrist rule must be Marker or Midpoint")
    wrist = _point(recording, mapping.wrist)
    if isinstance(mapping.elbow, EpicondyleOffset):
        lateral = np.array(recording.markers[mapping.elbow.lateral])
        elbow = lateral  # provisional, for the shoulder rule
    elif isinstance(mapping.elbow, Marker | Midpoint):
        elbow = _point(recording, mapping.elbow)
    else:
        raise InputError("the elbow rule must be Marker, Midpoint or EpicondyleOffset")

    rule = mapping.shoulder
    if isinstance(rule, Marker | Midpoint):
        shoulder = _point(recording, rule)
    elif isinstance(rule, AcromionOffset):
        acr = np.array(recording.markers[rule.acromion])
        up = rot[:, 2, :]  # third row: the base z axis (up) in lab coordinates
        dist = np.linalg.norm(acr - elbow, axis=-1, keepdims=True)
        shoulder = acr - rule.fraction * dist * up
        info["shoulder"] = (
            f"{rule.acromion} - {rule.fraction:g} x |acromion - elbow| along the thorax down axis"
        )
    elif isinstance(rule, FunctionalSphere):
        origin, frame = cluster_frames(*(np.array(recording.markers[n]) for n in rule.reference))
        local = [
            np.einsum("fji,fj->fi", frame, np.array(recording.markers[m]) - origin)
            for m in rule.moving
        ]
        centre, radii, rms = fit_sphere_centre(local)
        shoulder = origin + np.einsum("fij,j->fi", frame, centre)
        info["shoulder"] = (
            f"functional sphere fit of {', '.join(rule.moving)} in the frame of "
            f"{', '.join(rule.reference)}: rms residual {1e3 * rms:.1f} mm, radii "
            f"{', '.join(f'{1e3 * r:.0f}' for r in radii)} mm"
        )
        info["sphere_fit_rms_m"] = rms
    else:  # pragma: no cover - exhaustive
        raise InputError(f"unknown shoulder rule {rule!r}")

    if isinstance(mapping.elbow, EpicondyleOffset):
        sign = 1.0 if mapping.side == "right" else -1.0
        elbow = lateral.copy()
        for _ in range(20):
            normal = sign * np.cross(elbow - shoulder, wrist - elbow)
            with np.errstate(invalid="ignore", divide="ignore"):
                normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
            new = lateral - mapping.elbow.half_width * normal
            done = np.nanmax(np.abs(new - elbow)) < 1e-9 if np.isfinite(new).any() else True
            elbow = new
            if done:
                break
        info["elbow"] = (
            f"{mapping.elbow.lateral} moved {1e3 * mapping.elbow.half_width:.0f} mm "
            "medially along the normal of the shoulder-elbow-wrist plane"
        )
    if mapping.head is not None and not isinstance(mapping.head, Marker | Midpoint):
        raise InputError("the head rule must be Marker or Midpoint")
    head = _point(recording, mapping.head) if mapping.head is not None else None
    return JointCentres(shoulder, elbow, wrist, rot, head, info)
