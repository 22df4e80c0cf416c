"""From a marker recording to swivel angles, criterion predictions, errors and consistency.

:func:`analyse_recording` runs, in order, and reports every step:

1. **Gaps**: every NaN gap of the markers the map reads is reported; interior gaps
   up to ``max_gap_s`` (0.25 s by default) are filled by cubic spline
   (:func:`armposture.mocap.gaps.fill_gaps`), longer gaps stay NaN and the frames
   they touch are counted and excluded from the statistics.
2. **Joint centres** from the marker map, expressed in the arm's base frame (thorax
   frame from markers when the map has one; else the trunk from clusters calibrated
   on a static trial when the map and a static trial allow it; else the declared lab
   axes).
3. **Segment lengths** (upper arm, forearm) and their constancy.
4. **Measured swivel angle** per frame (:func:`armposture.swivel_angle`, reference
   ``(0, 0, -1)`` in the base frame).
5. **Criterion I** per frame (closed form), virtual target at the centroid of the
   head markers when the map has them, else the mouth on the body's midline: the
   midline from the thorax markers when the map has them (their mean x in the
   base frame, :func:`armposture.criteria.mouth_on_midline`), else half the
   anthropometric shoulder breadth medial of the shoulder; forward and up from a
   stature of ``height`` (1.75 m by default).
6. **Criterion II** on every run of finite frames of at least ``min_run`` samples,
   started from the measured swivel at the run's first frame (and restarted from
   the measured swivel where its greedy search finds no feasible angle; the
   restarts are counted in the notes), on an EXO-UL7 arm with
   the recording's mean upper-arm length and a forearm long enough to reach every
   measured wrist (the skin-marker "forearm" stretches; ``L2 = max(mean, max|W - S| -
   L1 + 10 mm)``, the margin for the smoothing filter's overshoot). Gravity is taken
   along the lab vertical expressed in the base frame (the arm model's gravity is set
   per run to its mean over the run, so a leaning trunk is accounted for).
7. **Errors**: RMS and mean of ``estimate - measured`` (wrapped), p_TJ (slope of
   measured on estimated) over the recording and per movement cycle.
8. **Consistency at repeated hand positions** for cyclic recordings (the push
   strokes of wheelchair propulsion): cycles are cut at the minima of the wrist's
   first principal coordinate; four reference hand positions are taken on the mean
   cycle (phases 1/8, 3/8, 5/8, 7/8); in each cycle the frame whose wrist is
   nearest to a reference position (within ``position_tolerance``, 3 cm) gives one
   posture; the spread (SD, range) of those postures across cycles is the
   consistency, for the measured swivel angle and each criterion.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..exceptions import ArmPostureError, InputError
from ..kinematics import wrap_angle
from ..model.anthropometry import DEFAULT_BODY_MASS, DEFAULT_HEIGHT
from .gaps import GapReport, fill_gaps
from .joint_centres import PRESETS, ArmMarkerMap, JointCentres, joint_centres
from .recording import Recording
from .segments import SegmentLengthStats, segment_length_stats

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = [
    "RecordingAnalysis",
    "analyse_recording",
    "guess_preset",
    "finite_runs",
    "cycles_from_wrist",
    "repeated_position_consistency",
]


@dataclass
class RecordingAnalysis:
    """Everything :func:`analyse_recording` computed (angles [rad], lengths [m]).

    Attributes:
        source: the recording's file.
        preset: marker map used.
        rate: sampling rate [Hz].
        time: shape ``(frames,)`` [s].
        centres: joint centres (lab frame) and the base-frame rotation.
        base: ``{"elbow", "wrist", ("head")}`` in the base frame, ``(frames, 3)``.
        gaps: the gap report (after filling).
        segments: upper-arm and forearm length statistics.
        swivel: source -> ``(frames,)`` [rad]: ``"measured"``, ``"criterion_one"``,
            ``"criterion_two"`` (NaN outside the runs it covered).
        errors: estimator -> {"rms_deg", "mean_deg", "p_TJ", "frames"}.
        cycles: list of ``(start, stop)`` frame ranges of the movement cycles.
        cycle_slopes: estimator -> p_TJ per cycle.
        consistency: rows of the repeated-position consistency table.
        notes: what the reader must know.
    """

    source: str
    preset: str
    rate: float
    time: np.ndarray
    centres: JointCentres
    base: dict[str, np.ndarray]
    gaps: GapReport
    segments: dict[str, SegmentLengthStats]
    swivel: dict[str, np.ndarray]
    errors: dict[str, dict[str, float]] = field(default_factory=dict)
    cycles: list[tuple[int, int]] = field(default_factory=list)
    cycle_slopes: dict[str, list[float]] = field(default_factory=dict)
    consistency: list[dict[str, object]] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def summary(self) -> dict[str, Any]:
        """Headline numbers as a JSON-ready dict (degrees, millimetres)."""
        meas = self.swivel["measured"]
        ok = np.isfinite(meas)
        out: dict[str, Any] = {
            "source": self.source,
            "preset": self.preset,
            "frames": int(meas.size),
            "frames_with_swivel": int(ok.sum()),
            "rate_hz": self.rate,
            "base_frame": self.centres.info.get("base_frame", ""),
            "shoulder": self.centres.info.get("shoulder", ""),
            "measured_swivel_deg": _circular_stats(meas[ok]) if ok.any() else {},
            "segments_mm": {
                k: {"mean": _r(1e3 * s.mean), "sd": _r(1e3 * s.sd), "min": _r(1e3 * s.minimum),
                    "max": _r(1e3 * s.maximum), "cv_percent": _r(s.cv_percent)}
                for k, s in self.segments.items()
            },
            "errors": self.errors,
            "cycles": len(self.cycles),
            "cycle_p_TJ_median": {
                k: _r(float(np.nanmedian(v))) if np.isfinite(v).any() else None
                for k, v in self.cycle_slopes.items()
            },
            "consistency": self.consistency,
            "gaps": [r for r in self.gaps.summary_rows() if r["missing"]],
            "notes": self.notes,
        }
        return out

    def text(self) -> str:
        """A short human-readable report."""
        s = self.summary()
        lines = [f"{Path(self.source).name} ({self.preset}), {s['frames']} frames at "
                 f"{self.rate:.4g} Hz; base frame: {s['base_frame']}"]
        for k, seg in s["segments_mm"].items():
            lines.append(f"  {k}: {seg['mean']:.1f} +- {seg['sd']:.1f} mm "
                         f"({seg['min']:.0f}-{seg['max']:.0f}, CV {seg['cv_percent']:.1f} %)")
        if s["measured_swivel_deg"]:
            m = s["measured_swivel_deg"]
            lines.append(f"  measured swivel: circular mean {m['mean']:.1f}, SD {m['sd']:.1f}, "
                         f"range {m['min']:.1f} to {m['max']:.1f} deg (unwrapped about the "
                         f"mean) over {s['frames_with_swivel']} frames")
        for k, e in self.errors.items():
            lines.append(f"  {k}: RMS error {e['rms_deg']:.1f} deg, mean error "
                         f"{e['mean_deg']:+.1f} deg, p_TJ {e['p_TJ']:.2f} ({e['frames']} frames)")
            if "frames_axis_30deg_from_vertical" in e:
                lines.append(
                    f"    without the hanging-arm frames (shoulder-wrist axis within 30 deg of "
                    f"the vertical): RMS {e['rms_deg_axis_30deg_from_vertical']:.1f}, mean "
                    f"{e['mean_deg_axis_30deg_from_vertical']:+.1f} deg "
                    f"({e['frames_axis_30deg_from_vertical']} frames)")
        if self.cycles:
            lines.append(f"  {len(self.cycles)} cycles; median p_TJ per cycle: "
                         + ", ".join(f"{k} {v}" for k, v in s["cycle_p_TJ_median"].items()))
            for row in self.consistency:
                lines.append(
                    f"  hand position {row['position']} ({row['cycles_matched']} cycles, wrist "
                    f"within {row['median_distance_mm']:.0f} mm): SD measured "
                    f"{row.get('measured_sd_deg', float('nan')):.1f} deg"
                    + "".join(f", {k} {row.get(f'{k}_sd_deg', float('nan')):.1f}"
                              for k in ("criterion_one", "criterion_two")
                              if f"{k}_sd_deg" in row))
        for n in self.notes:
            lines.append(f"  note: {n}")
        return "\n".join(lines)


def _circular_stats(phi: np.ndarray) -> dict[str, float]:
    """Circular mean, SD of the deviations and the deviation range [deg].

    Swivel angles near +-180 deg (an elbow above the shoulder-wrist axis) make the
    linear mean meaningless; deviations are taken about the circular mean.
    """
    mean = float(np.arctan2(np.sin(phi).mean(), np.cos(phi).mean()))
    dev = wrap_angle(phi - mean)
    return {"mean": _r(math.degrees(mean)), "sd": _r(math.degrees(float(np.std(dev)))),
            "min": _r(math.degrees(mean + float(dev.min()))),
            "max": _r(math.degrees(mean + float(dev.max())))}


def _r(x: float, nd: int = 3) -> float:
    return round(float(x), nd) if math.isfinite(float(x)) else float("nan")


def guess_preset(recording: Recording) -> str:
    """The preset of :data:`PRESETS` whose markers are all in the recording.

    Raises:
        InputError: none or several match.
    """
    names = set(recording.markers)
    hits = [k for k, m in PRESETS.items() if set(m.required_markers()) <= names]
    if len(hits) != 1:
        raise InputError(
            f"cannot guess the marker map of {recording.source}: "
            f"{'several match: ' + ', '.join(hits) if hits else 'no preset matches'}; "
            f"pass one of {', '.join(PRESETS)}"
        )
    return hits[0]


def finite_runs(mask: np.ndarray, min_length: int) -> list[tuple[int, int]]:
    """``(start, stop)`` of the runs of True of at least ``min_length`` samples."""
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    starts, stops = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    return [(int(a), int(b)) for a, b in zip(starts, stops, strict=True) if b - a >= min_length]


def cycles_from_wrist(wrist: np.ndarray, rate: float, *, min_period_s: float = 0.4
                      ) -> list[tuple[int, int]]:
    """Movement cycles: between successive minima of the wrist's first principal coordinate.

    Args:
        wrist: shape ``(frames, 3)`` [m] (NaN allowed; ignored for the axis).
        rate: sampling rate [Hz].
        min_period_s: minima closer than this are merged [s].

    Returns:
        Frame ranges ``(start, stop)`` of complete cycles (possibly empty).
    """
    from scipy.signal import find_peaks

    ok = np.all(np.isfinite(wrist), axis=1)
    if ok.sum() < 10:
        return []
    centred = wrist[ok] - wrist[ok].mean(axis=0)
    _, _, vt = np.linalg.svd(centred, full_matrices=False)
    pc = np.full(len(wrist), np.nan)
    pc[ok] = centred @ vt[0]
    filled = np.interp(np.arange(len(pc)), np.flatnonzero(ok), pc[ok])
    prominence = 0.3 * float(np.nanstd(filled))
    minima, _ = find_peaks(-filled, distance=max(1, int(min_period_s * rate)),
                           prominence=prominence)
    return [(int(a), int(b)) for a, b in zip(minima[:-1], minima[1:], strict=True)]


def repeated_position_consistency(
    wrist: np.ndarray,
    swivels: dict[str, np.ndarray],
    cycles: list[tuple[int, int]],
    *,
    phases: tuple[float, ...] = (0.125, 0.375, 0.625, 0.875),
    position_tolerance: float = 0.03,
) -> list[dict[str, object]]:
    """Spread of the swivel angle at repeated hand positions across cycles.

    Args:
        wrist: shape ``(frames, 3)`` [m].
        swivels: source -> ``(frames,)`` [rad].
        cycles: from :func:`cycles_from_wrist`.
        phases: where on the mean cycle the reference positions are taken.
        position_tolerance: a cycle counts only if its wrist passes within this
            distance of the reference position [m].

    Returns:
        One row per reference position: matched cycles, median wrist distance [mm],
        mean, SD and range of each source's swivel angle [deg] at those frames.
    """
    if len(cycles) < 3:
        return []
    # Mean cycle by phase resampling.
    grid = np.linspace(0.0, 1.0, 101)
    paths = []
    for a, b in cycles:
        seg = wrist[a:b + 1]
        ok = np.all(np.isfinite(seg), axis=1)
        if ok.sum() < 5:
            continue
        ph = np.linspace(0.0, 1.0, len(seg))[ok]
        paths.append(np.stack([np.interp(grid, ph, seg[ok, k]) for k in range(3)], axis=1))
    if len(paths) < 3:
        return []
    mean_path = np.mean(paths, axis=0)
    rows = []
    for phase in phases:
        ref = mean_path[int(round(phase * 100))]
        idx, dist = [], []
        for a, b in cycles:
            d = np.linalg.norm(wrist[a:b] - ref, axis=1)
            if not np.isfinite(d).any():
                continue
            j = int(np.nanargmin(d))
            if d[j] <= position_tolerance and np.isfinite(swivels["measured"][a + j]):
                idx.append(a + j)
                dist.append(d[j])
        row: dict[str, object] = {
            "position": f"phase {phase:.3f}",
            "wrist_x": _r(ref[0]), "wrist_y": _r(ref[1]), "wrist_z": _r(ref[2]),
            "cycles_matched": len(idx),
            "median_distance_mm": _r(1e3 * float(np.median(dist))) if dist else float("nan"),
        }
        for k, sw in swivels.items():
            vals = sw[idx] if idx else np.array([])
            vals = vals[np.isfinite(vals)]
            if vals.size >= 2:
                ref_angle = np.arctan2(np.sin(vals).mean(), np.cos(vals).mean())
                dev = wrap_angle(vals - ref_angle)
                row[f"{k}_mean_deg"] = _r(math.degrees(ref_angle))
                row[f"{k}_sd_deg"] = _r(math.degrees(float(np.std(dev, ddof=1))))
                row[f"{k}_range_deg"] = _r(math.degrees(float(np.ptp(dev))))
        rows.append(row)
    return rows


def _slope(m: np.ndarray, e: np.ndarray) -> float:
    from ..reaching.statistics import trajectory_slope

    try:
        return trajectory_slope(m, e)
    except ArmPostureError:
        return math.nan


def analyse_recording(
    recording: Recording,
    preset: str | ArmMarkerMap | None = None,
    *,
    max_gap_s: float = 0.25,
    height: float = DEFAULT_HEIGHT,
    body_mass: float = DEFAULT_BODY_MASS,
    criterion_two: bool = True,
    min_run: int = 20,
    max_frames: int | None = None,
    static: Recording | None = None,
) -> RecordingAnalysis:
    """Swivel angles, criteria, errors and consistency of one recording.

    Args:
        recording: the recording (any units; markers are in metres).
        preset: marker map (name in :data:`PRESETS`, a map, or None to guess).
        max_gap_s: longest gap filled by spline [s].
        height: stature for the mouth target when the map has no head markers [m].
        body_mass: body mass of the Criterion II arm model [kg].
        criterion_two: run Criterion II (about a millisecond per frame).
        min_run: shortest run of finite frames given to Criterion II.
        max_frames: analyse only the first frames (quick runs).
        static: static trial for maps that calibrate the trunk on it
            (:class:`~armposture.mocap.joint_centres.StaticClusterTrunk`).

    Returns:
        The analysis (see :class:`RecordingAnalysis`).
    """
    from ..criteria import criterion_one, mouth_target
    from ..swivel import swivel_angle

    if max_frames is not None:
        recording = recording.with_markers(
            {k: v[:max_frames] for k, v in recording.markers.items()},
            note=f"first {max_frames} frames only")
    if isinstance(preset, str):
        name, mapping = preset, PRESETS[preset]
    elif preset is not None:
        name, mapping = preset.name, preset
    else:
        name = guess_preset(recording)
        mapping = PRESETS[name]
    notes: list[str] = []
    used = recording.select(list(mapping.required_markers()))
    filled, report = fill_gaps(used, max_gap_frames=int(round(max_gap_s * recording.rate)))
    if static is not None and mapping.trunk is not None:
        static, _ = fill_gaps(static.select([n for n in mapping.trunk.markers()]),
                              max_gap_frames=int(round(max_gap_s * static.rate)))
    centres = joint_centres(filled, mapping, static=static)
    base = centres.in_base_frame()
    n = recording.n_frames
    segs = {
        "upper_arm": segment_length_stats("upper_arm", centres.shoulder, centres.elbow),
        "forearm": segment_length_stats("forearm", centres.elbow, centres.wrist),
    }
    e, w = base["elbow"], base["wrist"]
    ok = np.all(np.isfinite(e), axis=1) & np.all(np.isfinite(w), axis=1)
    if "head" in base:
        target = base["head"]
        ok &= np.all(np.isfinite(target), axis=1)
        tsource = "centroid of the head markers"
    elif mapping.thorax is not None:
        target, tsource = _mouth_from_thorax(filled, centres, mapping.thorax.markers(),
                                             mapping.side, height)
        ok &= np.all(np.isfinite(target), axis=1)
    else:
        target = np.broadcast_to(mouth_target(height, mapping.side), (n, 3))
        tsource = f"mouth relative to the shoulder for a stature of {height} m"
    if (~ok).any():
        notes.append(f"{int((~ok).sum())} of {n} frames have a joint centre or the target "
                     "missing after gap filling: swivel angles there are NaN")
    origin = np.zeros(3)
    meas = np.full(n, np.nan)
    one = np.full(n, np.nan)
    if ok.any():
        phi, degenerate = swivel_angle(origin, e[ok], w[ok], return_degenerate=True)
        phi = np.where(degenerate, np.nan, phi)
        meas[ok] = phi
        if degenerate.any():
            notes.append(f"{int(degenerate.sum())} frames with a straight arm (swivel undefined)")
        one[ok] = criterion_one(origin, w[ok], target[ok])
    swivel = {"measured": meas, "criterion_one": one}
    notes.append(f"Criterion I virtual target: {tsource}")

    if criterion_two:
        from .axes import base_from_lab_matrix

        up_lab = base_from_lab_matrix(mapping.lab_axes)[2]  # lab "up" in lab coordinates
        gravity = -9.81 * np.einsum("fij,j->fi", centres.base_from_lab, up_lab)
        two, msg = _criterion_two(w, meas, recording.rate, segs, body_mass, height, min_run,
                                  gravity)
        swivel["criterion_two"] = two
        notes.extend(msg)

    # Frames where the shoulder-wrist axis is within 30 deg of the swivel reference
    # (arm hanging down): u of eq 68 is ill-conditioned there, for the measured angle
    # and the criteria alike; errors are also given without them.
    with np.errstate(invalid="ignore", divide="ignore"):
        cos_ref = -w[:, 2] / np.linalg.norm(w, axis=1)
    conditioned = cos_ref < math.cos(math.radians(30.0))
    errors: dict[str, dict[str, float]] = {}
    for k in ("criterion_one", "criterion_two"):
        if k not in swivel:
            continue
        both = np.isfinite(meas) & np.isfinite(swivel[k])
        if both.sum() < 3:
            continue
        d = wrap_angle(swivel[k][both] - meas[both])
        errors[k] = {"rms_deg": _r(math.degrees(float(np.sqrt(np.mean(d * d))))),
                     "mean_deg": _r(math.degrees(float(np.mean(d)))),
                     "p_TJ": _r(_slope(meas[both], swivel[k][both])),
                     "frames": int(both.sum())}
        good = both & conditioned
        if good.sum() >= 3:
            d = wrap_angle(swivel[k][good] - meas[good])
            errors[k].update({
                "rms_deg_axis_30deg_from_vertical": _r(
                    math.degrees(float(np.sqrt(np.mean(d * d))))),
                "mean_deg_axis_30deg_from_vertical": _r(math.degrees(float(np.mean(d)))),
                "frames_axis_30deg_from_vertical": int(good.sum()),
            })
    cycles = cycles_from_wrist(w, recording.rate)
    cycle_slopes = {
        k: [_slope(meas[a:b], swivel[k][a:b]) for a, b in cycles]
        for k in swivel if k != "measured"
    }
    consistency = repeated_position_consistency(w, swivel, cycles)
    return RecordingAnalysis(
        recording.source, name, recording.rate, recording.time, centres, base, report, segs,
        swivel, errors, cycles, cycle_slopes, consistency, notes + [mapping.notes],
    )


def _mouth_from_thorax(
    filled: Recording, centres: JointCentres, names: tuple[str, ...], side: str, height: float
) -> tuple[np.ndarray, str]:
    """The mouth on the midline of the thorax markers, base frame, per frame.

    Forward and upward offsets from the stature (:func:`~armposture.criteria.mouth_target`),
    the medial offset from the shoulder to the mean x of the thorax markers ``names``
    (:func:`~armposture.criteria.mouth_on_midline`). Frames where a thorax marker or
    the shoulder is missing are NaN (left out of the statistics like other gaps).

    Returns:
        ``(target (frames, 3) [m], description)``.
    """
    from ..criteria.target import mouth_on_midline, mouth_target
    from .axes import to_base_frame

    pts = np.stack([to_base_frame(np.asarray(filled.markers[m]), centres.shoulder,
                                  centres.base_from_lab) for m in names], axis=1)
    target = np.full((filled.n_frames, 3), np.nan)
    good = np.all(np.isfinite(pts), axis=(1, 2))
    medial = math.nan
    if good.any():
        target[good] = mouth_on_midline(height, np.zeros((int(good.sum()), 3)),
                                        midline_points=pts[good], side=side)
        medial = float(np.median(np.abs(target[good, 0])))
    default = abs(float(mouth_target(height, side)[0]))
    return target, (
        f"mouth on the midline of the thorax markers {', '.join(names)} (shoulder to "
        f"midline {1e3 * medial:.0f} mm median; anthropometric {1e3 * default:.0f} mm), "
        f"forward and up from a stature of {height} m")


def _criterion_two(w, meas, rate, segs, body_mass, height, min_run, gravity):
    """Criterion II over the finite runs; returns (swivel, notes).

    ``gravity`` is the lab gravity in the base frame per frame ``(n, 3)``: a trunk
    that leans tilts it. The arm model's gravity is set, per run, to its mean over the
    run (Pinocchio's ``model.gravity``; the run's spread is reported) and restored
    afterwards.
    """
    from ..arm import load_exo_ul7
    from ..criteria.criterion_two import criterion_two
    from ..reaching.estimators import feasible_start

    n = len(meas)
    out = np.full(n, np.nan)
    notes: list[str] = []
    l1 = segs["upper_arm"].mean
    reach = float(np.nanmax(np.linalg.norm(w, axis=1)))
    l2 = max(segs["forearm"].mean, reach - l1 + 0.01)
    try:
        arm = load_exo_ul7("right", body_mass=body_mass, height=height,
                           upper_arm_length=l1, forearm_length=l2)
    except ArmPostureError as exc:  # no valid arm model for these segment lengths
        return out, [f"Criterion II not available ({type(exc).__name__}: {exc})"]
    ok = np.all(np.isfinite(w), axis=1) & np.isfinite(meas)
    # Criterion II searches a grid of swivel angles (criteria/criterion_two.toml); a
    # wrist whose feasible set is narrower than two grid steps can fall between them.
    from ..criteria import load_criterion_two

    narrow = 2.0 * float(load_criterion_two().resolution)
    feasible = np.zeros(n, bool)
    for i in np.flatnonzero(ok):
        fs = arm.feasible_swivel(w[i])
        feasible[i] = float(getattr(fs, "measure", 2 * math.pi)) >= narrow
    if (ok & ~feasible).any():
        notes.append(f"Criterion II: {int((ok & ~feasible).sum())} of {int(ok.sum())} frames have "
                     f"a wrist whose swivel angles inside the EXO-UL7 joint limits span less than "
                     f"{math.degrees(narrow):.0f} deg (two steps of Criterion II's search grid) or "
                     "nothing; Criterion II is NaN there")
    runs = finite_runs(ok & feasible, min_run)
    t = np.arange(n) / rate
    failed = 0
    import pinocchio as pin

    tilts, spreads = [], []
    total_restarts = 0
    # The model is the arm made above for this call; its gravity is set per run and
    # put back afterwards, also when a run raises, so the object is left as it was.
    original_gravity = pin.Motion(arm.model.gravity)
    try:
        for a, b in runs:
            g = gravity[a:b]
            g_mean = np.nanmean(g, axis=0)
            g_mean = 9.81 * g_mean / np.linalg.norm(g_mean)
            arm.model.gravity = pin.Motion(g_mean, np.zeros(3))
            tilts.append(math.degrees(math.acos(np.clip(-g_mean[2] / 9.81, -1, 1))))
            cosang = np.clip(g @ g_mean / (np.linalg.norm(g, axis=1) * 9.81), -1, 1)
            spreads.append(float(np.degrees(np.nanmax(np.arccos(cosang)))))
            restarts, stuck = _run_with_restarts(
                arm, t, w, meas, a, b, out, min_run, criterion_two, feasible_start
            )
            total_restarts += restarts
            failed += stuck
            if stuck:
                notes.append(
                    f"Criterion II: frames {a}-{b} left partly NaN ({stuck} failure(s) "
                    "on pieces shorter than the minimum run)"
                )
    finally:
        arm.model.gravity = original_gravity
    covered = int(np.isfinite(out).sum())
    notes.append(
        f"Criterion II: arm L1 = {1e3 * l1:.0f} mm, L2 = {1e3 * l2:.0f} mm; "
        f"{covered} of {n} frames estimated over {len(runs)} run(s) of usable frames, "
        f"each started from the measured swivel; {total_restarts} restart(s) from the "
        "measured swivel where the greedy search found no feasible swivel angle "
        "(each restart resets the error to zero: compare errors with that in mind)"
    )
    if tilts:
        notes.append(
            f"Criterion II gravity: the lab vertical in the base frame, mean over each "
            f"run; tilt from -z {np.median(tilts):.1f} deg (median over runs), largest "
            f"departure within a run from its mean {max(spreads):.1f} deg"
        )
    return out, notes


def _sample_index(exc: ArmPostureError) -> int:
    """The failing sample of a Criterion II error (its ``index``; 0 when it has none)."""
    index = exc.index
    if isinstance(index, tuple):
        index = index[0] if index else 0
    return int(index) if isinstance(index, int | np.integer) else 0


def _run_with_restarts(arm: Arm, t: np.ndarray, w: np.ndarray, meas: np.ndarray, a: int, b: int,
                       out: np.ndarray, min_run: int, criterion_two: Callable[..., Any],
                       feasible_start: Callable[..., float]) -> tuple[int, int]:
    """Criterion II on frames ``a:b``; after a failure at sample k, keep ``a:a+k`` and restart.

    Criterion II raises when its search finds no feasible swivel angle at some sample
    (the message names the sample). The frames before it are recomputed on their own
    and kept; the estimate restarts from the measured swivel angle at the failing
    sample (or, when the first sample itself has no feasible start, at the next
    frame). Pieces shorter than ``min_run`` stay NaN.

    Returns:
        ``(restarts, pieces that failed again when recomputed)``.
    """
    restarts = stuck = 0
    start = a
    while b - start >= min_run:
        try:
            phi0 = feasible_start(arm, t[start:b], w[start:b], float(meas[start]))
            out[start:b] = criterion_two(arm, t[start:b], w[start:b], phi0).swivel
            return restarts, stuck
        except ArmPostureError as exc:
            k = _sample_index(exc)
            if k >= min_run:
                try:
                    phi0 = feasible_start(arm, t[start:start + k], w[start:start + k],
                                          float(meas[start]))
                    out[start:start + k] = criterion_two(arm, t[start:start + k],
                                                         w[start:start + k], phi0).swivel
                except ArmPostureError:
                    stuck += 1
            # k == 0: no feasible start at the first sample; move on by one frame
            start += max(k, 1)
            restarts += 1
    return restarts, stuck
