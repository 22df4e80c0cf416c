"""The statistics of the simulation study of Figs 8-11 (numbers only; figures in studies).

Statistics over the random draws, for each phase combination:

* elevation (Fig 8): mean and SD of ``|Psi|`` over every ``delta1, delta3`` and draw,
  as a function of the lag ``delta2`` of ``beta`` behind ``theta``;
* azimuth (Figs 9-10): ``chi`` is an *axial* quantity (the normal is a line; with the
  ``b_x > 0`` convention ``chi = +90`` and ``-90`` degrees are the same sagittal
  plane), so its mean is the axial mean ``arg(mean(exp(2 i chi))) / 2`` and its SD the
  circular SD of ``2 chi`` halved. The contour maps show the mean of ``|chi|``
  (0: frontal plane, 90 degrees: sagittal plane);
* slant (Fig 11): circular mean of ``sigma``. The slant jumps where the figure
  degenerates to a line or its plane passes through the sagittal plane (the normal
  flips with the ``b_x > 0`` convention, the ambiguity the paper itself notes), so
  it is shown on the branch nearest to the rule line ``sigma = delta3 - 180 deg``
  (the frontal-plane linearisation of eq 14 with ``delta2 = 180``); its relation to
  the lag ``delta3`` of ``alpha`` is the Pearson r of ``delta3`` with that ``sigma``,
  and the RMS circular residual from the rule line.

The 8 phase combinations with every lag 0 or 180 degrees move the wrist back and
forth along one arc: they enclose no area, have no plane, and are excluded (and
counted) from every statistic.
"""

from __future__ import annotations

import functools
import warnings
from collections.abc import Sequence
from typing import Any

import numpy as np

from .._validation import as_float, as_number_list, check_instance
from ..exceptions import InputError
from ..kinematics.angles import wrap_angle_closed_below
from .simulation import SimulationResult

__all__ = [
    "PAPER_FIG8_DEG",
    "fig8_statistics",
    "fig9_maps",
    "fig10_curves",
    "fig11_curves",
    "correlations",
    "phase_index",
]


#: The paper's Fig 8 statistic: mean |Psi| with beta and theta 180 degrees out of
#: phase, and in phase [deg].
PAPER_FIG8_DEG = {"out_of_phase": 17.0, "in_phase": 49.0}


def _quiet(func: Any) -> Any:
    """Run a NumPy nan-reduction without the 'Mean of empty slice' warning.

    The empty slices are the degenerate phase combinations (no plane), which stay NaN.
    """
    @functools.wraps(func)
    def wrapped(*args: Any, **kwargs: Any) -> Any:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            return func(*args, **kwargs)

    return wrapped


def phase_index(result: SimulationResult, lag_deg: float) -> int:
    """Index of the lag ``lag_deg`` [deg] on the phase grid of ``result``.

    Raises:
        InputError: ``result`` is not a :class:`SimulationResult`, or the lag is not a
            finite number on the grid (the message names ``lag_deg`` and the grid).
    """
    return _phase_index(_result(result), lag_deg, "lag_deg")


def _result(result: Any) -> SimulationResult:
    return check_instance(result, "result", SimulationResult)


def _phase_index(result: SimulationResult, lag_deg: Any, name: str) -> int:
    """:func:`phase_index` of a checked ``result``, the lag named ``name`` in messages."""
    lag_deg = as_float(lag_deg, name, unit="deg")
    deg = np.rad2deg(result.phases)
    i = int(np.argmin(np.abs(((deg - lag_deg + 180.0) % 360.0) - 180.0)))
    if abs(((deg[i] - lag_deg + 180.0) % 360.0) - 180.0) > 1e-9:
        raise InputError(f"{name} = {lag_deg:g} deg is not on the phase grid of the "
                         f"simulation {deg.tolist()} deg; pass one of those lags.")
    return i


@_quiet
def _axial_mean_sd(chi: np.ndarray, axis: Any) -> tuple[np.ndarray, np.ndarray]:
    z = np.exp(2j * chi)
    with np.errstate(invalid="ignore"):
        m = np.nanmean(z, axis=axis)
    r = np.clip(np.abs(m), 1e-300, 1.0)
    return np.angle(m) / 2.0, np.sqrt(-2.0 * np.log(r)) / 2.0


@_quiet
def _circular_mean(x: np.ndarray, axis: Any) -> np.ndarray:
    with np.errstate(invalid="ignore"):
        return np.angle(np.nanmean(np.exp(1j * x), axis=axis))


@_quiet
def fig8_statistics(result: SimulationResult) -> dict[str, np.ndarray]:
    """Mean and SD of ``|Psi|`` against the lag of ``beta`` behind ``theta`` (Fig 8).

    Returns:
        ``delta2_deg``, ``mean_abs_elevation_deg``, ``sd_abs_elevation_deg``, each
        ``(P,)``, and ``motions`` (analysed motions per lag, degenerate excluded).
    """
    a = np.abs(np.rad2deg(_result(result).elevation))
    with np.errstate(invalid="ignore"):
        return {
            "delta2_deg": np.rad2deg(result.phases),
            "mean_abs_elevation_deg": np.nanmean(a, axis=(0, 2, 3)),
            "sd_abs_elevation_deg": np.nanstd(a, axis=(0, 2, 3)),
            "motions": np.sum(np.isfinite(a), axis=(0, 2, 3)),
        }


@_quiet
def fig9_maps(result: SimulationResult, delta2_deg: float) -> dict[str, np.ndarray]:
    """Azimuth over the yaw lags ``(delta1, delta3)`` for one lag of ``beta`` (Fig 9).

    Returns:
        ``mean_abs_azimuth_deg`` and ``axial_mean_azimuth_deg``, each ``(P, P)``
        indexed ``[i1, i3]``, and ``phases_deg`` ``(P,)``.
    """
    result = _result(result)
    chi = result.azimuth[:, _phase_index(result, delta2_deg, "delta2_deg")]
    with np.errstate(invalid="ignore"):
        mean_abs = np.rad2deg(np.nanmean(np.abs(chi), axis=-1))
    axial, _ = _axial_mean_sd(chi, axis=-1)
    return {"phases_deg": np.rad2deg(result.phases), "mean_abs_azimuth_deg": mean_abs,
            "axial_mean_azimuth_deg": np.rad2deg(axial)}


@_quiet
def fig10_curves(result: SimulationResult, delta3_deg: float,
                 delta2_deg: float = 180.0) -> dict[str, np.ndarray]:
    """Azimuth against the lag of ``eta`` for one lag of ``alpha`` (Fig 10).

    Returns:
        ``delta1_deg``, ``axial_mean_azimuth_deg``, ``axial_sd_azimuth_deg``,
        ``mean_abs_azimuth_deg``, each ``(P,)``.
    """
    result = _result(result)
    chi = result.azimuth[:, _phase_index(result, delta2_deg, "delta2_deg"),
                         _phase_index(result, delta3_deg, "delta3_deg")]
    mean, sd = _axial_mean_sd(chi, axis=-1)
    with np.errstate(invalid="ignore"):
        mabs = np.rad2deg(np.nanmean(np.abs(chi), axis=-1))
    return {"delta1_deg": np.rad2deg(result.phases), "axial_mean_azimuth_deg": np.rad2deg(mean),
            "axial_sd_azimuth_deg": np.rad2deg(sd), "mean_abs_azimuth_deg": mabs}


@_quiet
def fig11_curves(result: SimulationResult, delta1_deg: Sequence[float] = (0, 60, 120, 180),
                 delta2_deg: float = 180.0) -> dict[str, np.ndarray]:
    """Circular mean slant against the lag of ``alpha``, one curve per lag of ``eta``.

    Returns:
        ``delta3_deg`` ``(P,)``, ``delta1_deg`` ``(C,)``, ``mean_slant_deg`` ``(C, P)``
        (circular mean, on the branch nearest to ``delta3 - 180``) and
        ``residual_deg`` ``(C, P)`` (circular difference from that line).
    """
    result = _result(result)
    delta1_deg = as_number_list(delta1_deg, "delta1_deg")
    i2 = _phase_index(result, delta2_deg, "delta2_deg")
    rule = result.phases - np.pi
    rows, res = [], []
    for d1 in delta1_deg:
        m = _circular_mean(result.slant[_phase_index(result, d1, "delta1_deg"), i2], axis=-1)
        r = wrap_angle_closed_below(m - rule)
        res.append(np.rad2deg(r))
        rows.append(np.rad2deg(rule + r))
    return {"delta3_deg": np.rad2deg(result.phases), "delta1_deg": np.asarray(delta1_deg, float),
            "mean_slant_deg": np.array(rows), "residual_deg": np.array(res)}


def _pearson(x: np.ndarray, y: np.ndarray) -> float:
    ok = np.isfinite(x) & np.isfinite(y)
    return float(np.corrcoef(x[ok], y[ok])[0, 1])


@_quiet
def correlations(result: SimulationResult) -> dict[str, float]:
    """The relations the paper states for Figs 8-11, as numbers.

    Returns:
        A flat mapping; angles in degrees (``_deg``), correlations without unit:

        * ``fig8_*``: mean ``|Psi|`` with ``beta`` 180 degrees out of phase / in phase;
        * ``fig9_r_*``: Pearson r over the ``(delta1, delta3)`` grid between the yaw
          phase difference ``|wrap(delta1 - delta3)|`` and the mean ``|chi|``, with
          ``beta`` lagging 180 and 120 degrees; ``fig9_same_sign_*`` and
          ``fig9_opposite_sign_*``: mean ``|chi|`` where ``sin(delta1)`` and
          ``sin(delta3)`` have the same / opposite signs (the Appendix's quadrants);
        * ``fig10_*``: mean ``|chi|`` with ``eta`` in phase and 180 degrees out of
          phase with ``alpha`` (``alpha`` lagging 60 and 240 degrees);
        * ``fig11_r_*``: r between ``delta3`` and the mean slant (branch nearest the
          rule line), pooled over the ``eta`` lags 0, 60, 120, 180; ``fig11_rms_*``: RMS
          circular residual from ``sigma = delta3 - 180``; ``fig11_slope``: slant
          degrees per degree of ``delta3``; ``fig11_eta_spread_*``: mean over
          ``delta3`` of the largest circular difference of the mean slant between
          those ``eta`` lags, with ``beta`` out of phase and in phase.
    """
    result = _result(result)
    out: dict[str, float] = {}
    f8 = fig8_statistics(result)
    out["fig8_mean_abs_elevation_out_of_phase_deg"] = float(
        f8["mean_abs_elevation_deg"][phase_index(result, 180.0)])
    out["fig8_sd_abs_elevation_out_of_phase_deg"] = float(
        f8["sd_abs_elevation_deg"][phase_index(result, 180.0)])
    out["fig8_mean_abs_elevation_in_phase_deg"] = float(
        f8["mean_abs_elevation_deg"][phase_index(result, 0.0)])
    out["fig8_sd_abs_elevation_in_phase_deg"] = float(
        f8["sd_abs_elevation_deg"][phase_index(result, 0.0)])
    ph = result.phases
    diff = np.rad2deg(np.abs(wrap_angle_closed_below(ph[:, None] - ph[None, :])))
    same = np.sign(np.round(np.sin(ph), 12))[:, None] * np.sign(np.round(np.sin(ph), 12))[None]
    for d2, tag in ((180.0, "out_of_phase"), (120.0, "lag120")):
        m = fig9_maps(result, d2)["mean_abs_azimuth_deg"]
        out[f"fig9_r_{tag}"] = _pearson(diff.ravel(), m.ravel())
        out[f"fig9_same_sign_mean_abs_azimuth_{tag}_deg"] = float(np.nanmean(m[same > 0]))
        out[f"fig9_opposite_sign_mean_abs_azimuth_{tag}_deg"] = float(np.nanmean(m[same < 0]))
    for d3 in (60.0, 240.0):
        c = fig10_curves(result, d3)
        i_in = phase_index(result, d3)
        i_out = phase_index(result, (d3 + 180.0) % 360.0)
        out[f"fig10_alpha{int(d3)}_in_phase_mean_abs_azimuth_deg"] = float(
            c["mean_abs_azimuth_deg"][i_in])
        out[f"fig10_alpha{int(d3)}_out_of_phase_mean_abs_azimuth_deg"] = float(
            c["mean_abs_azimuth_deg"][i_out])
    for d2, tag in ((180.0, "out_of_phase"), (0.0, "in_phase")):
        c = fig11_curves(result, delta2_deg=d2)
        x = np.broadcast_to(c["delta3_deg"], c["mean_slant_deg"].shape)
        out[f"fig11_r_{tag}"] = _pearson(x.ravel(), c["mean_slant_deg"].ravel())
        ok = np.isfinite(c["mean_slant_deg"])
        out[f"fig11_rms_residual_{tag}_deg"] = float(np.sqrt(np.nanmean(c["residual_deg"] ** 2)))
        if tag == "out_of_phase":
            out["fig11_slope"] = float(np.polyfit(x[ok], c["mean_slant_deg"][ok], 1)[0])
        raw = np.deg2rad(c["mean_slant_deg"])
        spread = np.nanmax(np.abs(wrap_angle_closed_below(raw[:, None] - raw[None, :])),
                           axis=(0, 1))
        out[f"fig11_eta_spread_{tag}_deg"] = float(np.rad2deg(np.nanmean(spread)))
    out["degenerate_motions"] = float(np.count_nonzero(result.degenerate))
    out["motions"] = float(result.degenerate.size)
    with np.errstate(invalid="ignore"):
        out["mean_planarity_out_of_phase"] = float(
            np.nanmean(result.planarity[:, phase_index(result, 180.0)]))
    return out
