"""The inverse, beyond the paper: from a requested figure to EXO-UL7 joint trajectories.

Given a requested plane (azimuth ``chi``, elevation ``Psi``), slant ``sigma``, size
(the common amplitude of the lateral ``y'`` and vertical ``z'`` fundamentals in the
plane) and centre, the sinusoid parameters of the second eq 15 are chosen **by the
paper's rules** (:func:`rule_parameters`):

1. ``beta`` and ``theta`` 180 degrees out of phase: ``delta2 = pi`` (kept exactly);
2. and 3. slant from the phase of forearm yaw and azimuth from the yaw phases,
   solved together: ``delta1`` and ``delta3`` such that eq A2 gives the azimuth and
   the first-order wrist motion (eq 14 linearised at the mean posture) has the slant
   in the requested plane, nearest to the pure rules ``delta3 = sigma + pi`` (the
   frontal-plane linearisation without arm yaw gives ``sigma = delta3 - pi``) and
   yaws in phase. Eq A2 is linear in ``eta1 sin(theta0) sin(delta1)``; where it needs
   more arm yaw than the first guess gives, ``eta1`` is raised;
4. planar elevation through ``theta0, theta1, beta0, beta1``: the ratio
   ``beta1 / theta1`` solved from eq A3 (with the exact ``b_z`` of eq A1);
5. the means from the centre: the posture of the centre with a mean swivel angle
   (the remaining redundancy), the amplitudes scaled to the requested size.

The rules are approximations (A1-A3 drop the higher-order terms of eq 14). The
result of the rules alone is measured on the exact forward model (eq 14, analysed
like a recording), and then refined (:func:`solve_figure`): a Gauss-Newton
least-squares correction of the ten free parameters (``delta2 = pi`` stays fixed),
kept close to the rules' values by a weak regularisation, so that the analysed
plane, slant, size and centre match the request. Both errors are reported: the
rules "fail" where their own error exceeds the tolerance, or where no refined
solution exists.

The postures are mapped to the EXO-UL7 (:func:`joint_trajectory`): the elbow and
wrist of eq 14 (shoulder at the base-frame origin, segment lengths of the arm),
their swivel angle (:func:`armposture.swivel_angle`) and the closed-form inverse
kinematics ``arm.inverse(wrist, swivel)``; samples that the joint limits reject
are reported.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from .._validation import (
    CheckedFields,
    Real,
    as_choice,
    as_float,
    as_vectors,
    check_instance,
    check_tolerance,
    side_sign,
)
from ..exceptions import DegenerateFitError, InputError
from ..kinematics.angles import wrap_angle_closed_below
from .angles import Side, angles_from_positions, base_from_st, elbow_from_angles, st_from_base
from .plane import plane_from_normal, primed_from_st, slant_from_fundamentals
from .sinusoids import SinusoidParameters, orientation_angles

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = [
    "FigureRequest",
    "FigureSolution",
    "JointTrajectory",
    "rule_parameters",
    "solve_figure",
    "joint_trajectory",
]

_FREE = (
    "theta0",
    "theta1",
    "eta0",
    "eta1",
    "beta0",
    "beta1",
    "alpha0",
    "alpha1",
    "delta1",
    "delta3",
)
_SAMPLES = 48
_PT = 2.0 * np.pi * np.arange(_SAMPLES) / _SAMPLES
_COS = np.cos(_PT)
_K = np.fft.rfftfreq(_SAMPLES, d=1.0 / _SAMPLES)[:, None]


@dataclass(frozen=True)
class FigureRequest(CheckedFields):
    """A figure to draw.

    Attributes:
        azimuth: requested chi [rad], ``|chi| < pi/2``.
        elevation: requested planar elevation Psi [rad], ``|Psi| < pi/2``.
        slant: requested sigma [rad] (-pi/2: a circle drawn clockwise in the plane).
        size: amplitude of the lateral and vertical fundamentals in the plane [m].
        centre: centre of the figure, base frame (x right, y anterior, z up),
            shoulder at the origin, shape ``(3,)`` [m].
        side: the drawing arm.
    """

    azimuth: Real
    elevation: Real
    slant: Real
    size: Real
    centre: Any
    side: Side = "right"

    def __post_init__(self) -> None:
        c = as_vectors(self.centre, "centre")
        if c.shape != (3,):
            raise InputError(f"centre must have shape (3,), got {c.shape}.")
        object.__setattr__(self, "centre", c)
        super().__post_init__()  # the typed fields
        as_choice(self.side, "FigureRequest.side", ("right", "left"))
        if not abs(self.azimuth) < np.pi / 2 or not abs(self.elevation) < np.pi / 2:
            raise InputError("azimuth and elevation must lie in (-pi/2, pi/2) [rad] (b_x > 0).")
        if not self.size > 0.0:
            raise InputError(f"size must be > 0 [m], got {self.size!r}.")


@dataclass(frozen=True)
class FigureSolution:
    """Sinusoid parameters for a requested figure.

    Attributes:
        request: the request.
        rules: the parameters of the paper's rules alone.
        parameters: the refined parameters (``delta2 = pi``).
        rules_achieved: ``(chi, Psi, sigma)`` of the rules' motion [rad].
        achieved: ``(chi, Psi, sigma)`` of the refined motion [rad].
        rules_plane_error: angle between the requested and the rules' plane [rad].
        plane_error: angle between the requested and the achieved plane [rad].
        slant_error: circular difference of the slant [rad].
        size_error: largest relative error of the two in-plane amplitudes.
        centre_error: distance between requested and achieved centre [m].
        converged: whether the refinement reached the request.
    """

    request: FigureRequest
    rules: SinusoidParameters
    parameters: SinusoidParameters
    rules_achieved: tuple[float, float, float]
    achieved: tuple[float, float, float]
    rules_plane_error: float
    plane_error: float
    slant_error: float
    size_error: float
    centre_error: float
    converged: bool


def _vector(p: SinusoidParameters) -> np.ndarray:
    return np.array([float(getattr(p, n)) for n in _FREE])


def _params(x: np.ndarray) -> SinusoidParameters:
    d = dict(zip(_FREE, x, strict=True))
    return SinusoidParameters(**d, delta2=np.pi)


def _analyse(x: np.ndarray, l1: float, l2: float) -> dict[str, Any]:
    """Exact forward model and analysis (as plane_of_motion, without validation)."""
    th = x[0] + x[1] * _COS
    et = x[2] + x[3] * np.cos(_PT - x[8])
    be = x[4] - x[5] * _COS  # delta2 = pi
    al = x[6] + x[7] * np.cos(_PT - x[9])
    st, sb = np.sin(th), np.sin(be)
    w = np.stack(
        [
            l1 * st * np.cos(et) + l2 * sb * np.cos(al),
            l1 * st * np.sin(et) + l2 * sb * np.sin(al),
            l1 * np.cos(th) - l2 * np.cos(be),
        ],
        axis=-1,
    )
    spec = np.fft.rfft(w, axis=0)
    iw = 2j * np.pi * _K
    first = iw * spec
    first[-1] = 0.0
    vel = np.fft.irfft(first, n=_SAMPLES, axis=0)
    acc = np.fft.irfft(iw * iw * spec, n=_SAMPLES, axis=0)
    m = np.array(
        [
            np.mean(vel[:, 1] * acc[:, 2] - vel[:, 2] * acc[:, 1]),
            np.mean(vel[:, 2] * acc[:, 0] - vel[:, 0] * acc[:, 2]),
            np.mean(vel[:, 0] * acc[:, 1] - vel[:, 1] * acc[:, 0]),
        ]
    )
    scale = np.mean(np.linalg.norm(vel, axis=1) * np.linalg.norm(acc, axis=1))
    coef = (2.0 / _SAMPLES) * spec[1]
    if not np.linalg.norm(m) > 1e-9 * scale:
        return {"degenerate": True, "centre": w.mean(axis=0), "normal": m}
    b, chi, psi = plane_from_normal(m)
    rot = primed_from_st(chi, psi)
    primed = rot @ coef
    return {
        "degenerate": False,
        "chi": float(chi),
        "psi": float(psi),
        "sigma": float(slant_from_fundamentals(coef, rot)),
        "normal": b,
        "amp_y": float(abs(primed[1])),
        "amp_z": float(abs(primed[2])),
        "centre": w.mean(axis=0),
        "wrist": w,
    }


def _plane_angle(b1: np.ndarray, b2: np.ndarray) -> float:
    """Angle between two planes (normals up to sign) [rad]."""
    c = abs(float(np.dot(b1, b2)) / (np.linalg.norm(b1) * np.linalg.norm(b2)))
    return float(np.arccos(1.0 if c > 1.0 else c))


def _a3_psi(x: dict[str, Any]) -> Any:
    """Psi [rad] of eqs A1 and A3 (delta2 = pi), with the exact b of A1.

    ``Psi = atan(tan Psi)`` computed as ``atan2`` of the numerator and the (non-negative)
    denominator of eq A3, so that a horizontal ``b`` (denominator 0: Psi = +-pi/2) needs no
    division. Where ``b`` vanishes altogether (both yaw modulations in phase with
    theta, ``sin(delta1) = sin(delta3) = 0``) the plane is undefined: NaN.
    """
    s, c = np.sin, np.cos
    th0, th1, et0, et1 = x["theta0"], x["theta1"], x["eta0"], x["eta1"]
    be0, be1, al0, al1 = x["beta0"], x["beta1"], x["alpha0"], x["alpha1"]
    d1, d3 = x["delta1"], x["delta3"]
    g0 = et0 - al0
    vert = th1 * s(th0) + be1 * s(be0)
    bx = vert * (et1 * s(th0) * c(et0) * s(d1) + al1 * s(be0) * c(al0) * s(d3))
    by = vert * (et1 * s(th0) * s(et0) * s(d1) + al1 * s(be0) * s(al0) * s(d3))
    bz = (
        et1 * s(th0) * s(d1) * (th1 * c(th0) - be1 * c(be0) * c(g0))
        + al1 * s(be0) * s(d3) * (th1 * c(th0) * c(g0) - be1 * c(be0))
        + et1 * al1 * s(th0) * s(be0) * s(g0) * s(d1 - d3)
    )
    num, den = -np.sign(bx) * bz, np.hypot(bx, by)
    return np.where((den == 0) & (num == 0), np.nan, np.arctan2(num, den))


def _rules_at_swivel(
    request: FigureRequest, l1: float, l2: float, mean_swivel: float
) -> tuple[dict[str, float], float]:
    """Rules 1-4 for one mean swivel angle; returns the parameters and the A3 miss."""
    import armposture

    elbow_b = armposture.elbow_position(np.zeros(3), request.centre, mean_swivel, l1, l2)
    th0, et0, be0, al0 = (
        float(v)
        for v in angles_from_positions(
            st_from_base(elbow_b, request.side), st_from_base(request.centre, request.side)
        )
    )
    amp = request.size / l1  # a first guess of the modulation [rad]
    x = {
        "theta0": th0,
        "eta0": et0,
        "beta0": be0,
        "alpha0": al0,
        "theta1": amp,
        "eta1": amp,
        "beta1": amp,
        "alpha1": amp,
        "delta3": (request.slant + np.pi) % (2 * np.pi),
    }
    x["delta1"] = x["delta3"]  # yaws in phase: the frontal plane
    ratios = np.geomspace(0.05, 20.0, 120)
    miss = np.inf
    _a2_apply(x, request.azimuth)  # may raise eta1 where A2 needs more arm yaw
    for _ in range(3):  # the rules depend on each other weakly: a few sweeps
        x["delta1"], x["delta3"] = _yaw_phases(x, request, l1, l2)
        psi = _a3_psi(dict(x, theta1=amp / np.sqrt(ratios), beta1=amp * np.sqrt(ratios)))
        # an undefined plane never matches (argmin would pick a NaN as the minimum)
        err = np.where(np.isnan(psi), np.inf, np.abs(psi - request.elevation))
        k = int(np.argmin(err))
        miss = float(err[k])
        x["theta1"], x["beta1"] = amp / np.sqrt(ratios[k]), amp * np.sqrt(ratios[k])
    return x, miss


_GRID = np.deg2rad(np.arange(0.0, 360.0, 5.0))


def _yaw_phases(
    x: dict[str, float], request: FigureRequest, l1: float, l2: float
) -> tuple[float, float]:
    """Rules 2 and 3 together: the yaw lags that give the azimuth (eq A2) and slant.

    Over a 5-degree grid of ``(delta1, delta3)``, refined to 0.5 degree: the azimuth
    of eq A2 (the leading order of eq A1 with ``delta2 = pi``) and the slant of the first-order
    wrist motion (eq 14 linearised at the mean posture, all four modulations, in the
    requested plane by eq 13a); the pair that matches both, nearest to the pure
    rules (``delta3 = sigma + pi``, yaws in phase), is kept.
    """
    s, c = np.sin, np.cos
    th, et, be, al = x["theta0"], x["eta0"], x["beta0"], x["alpha0"]
    jac = np.array(
        [
            [l1 * c(th) * c(et), -l1 * s(th) * s(et), l2 * c(be) * c(al), -l2 * s(be) * s(al)],
            [l1 * c(th) * s(et), l1 * s(th) * c(et), l2 * c(be) * s(al), l2 * s(be) * c(al)],
            [-l1 * s(th), 0.0, l2 * s(be), 0.0],
        ]
    )
    rot = primed_from_st(request.azimuth, request.elevation)

    def score(d1: np.ndarray, d3: np.ndarray) -> np.ndarray:
        # eq A2: the horizontal components of b (common positive factors dropped)
        e = x["eta1"] * s(th) * s(d1)
        f = x["alpha1"] * s(be) * s(d3)
        chi = np.arctan2(e * s(et) + f * s(al), e * c(et) + f * c(al))
        # the complex-exponential wraps of this score are kept: with kinematics.wrap_angle
        # (angle_distance) the score's last bits move, and solve_figure's output is then
        # not bit-identical for 3 of 40 seeded requests
        chi_miss = np.abs(np.angle(np.exp(2j * (chi - request.azimuth)))) / 2.0
        wrist = (
            jac[:, 0] * x["theta1"]
            - jac[:, 2] * x["beta1"]
            + jac[:, 1] * (x["eta1"] * np.exp(-1j * d1))[..., None]
            + jac[:, 3] * (x["alpha1"] * np.exp(-1j * d3))[..., None]
        )
        sigma = slant_from_fundamentals(wrist, rot)
        sigma_miss = np.abs(np.angle(np.exp(1j * (sigma - request.slant))))
        pure3 = np.abs(np.angle(np.exp(1j * (d3 - request.slant - np.pi))))
        pure1 = np.abs(np.angle(np.exp(1j * (d1 - d3))))
        return chi_miss + sigma_miss + 1e-3 * (pure3 + pure1)

    coarse = score(_GRID[:, None], _GRID[None, :])
    i, j = np.unravel_index(int(np.argmin(coarse)), coarse.shape)
    fine = np.deg2rad(np.arange(-5.0, 5.01, 0.5))
    f1 = _GRID[i] + fine[:, None]
    f3 = _GRID[j] + fine[None, :]
    local = score(f1, f3)
    k, m = np.unravel_index(int(np.argmin(local)), local.shape)
    return float(f1[k, 0] % (2 * np.pi)), float(f3[0, m] % (2 * np.pi))


def _a2_apply(x: dict[str, float], chi: float) -> None:
    """Rule 3: delta1 (and, where A2 needs it, eta1) from eq A2, in place."""
    v = x["alpha1"] * np.sin(x["beta0"]) * np.sin(x["delta3"])
    den = np.sin(x["eta0"] - chi)
    if abs(den) < 1e-9 or abs(v) < 1e-12:
        return
    u = v * np.sin(chi - x["alpha0"]) / den  # = eta1 sin(theta0) sin(delta1)
    sd1 = u / (x["eta1"] * np.sin(x["theta0"]))
    if abs(sd1) > 1.0:  # A2 asks for more arm yaw than eta1 gives: raise eta1
        x["eta1"] = abs(u) / np.sin(x["theta0"])
        sd1 = float(np.sign(sd1))
    cands = [np.arcsin(sd1), np.pi - np.arcsin(sd1)]
    x["delta1"] = float(min(
        cands, key=lambda d: abs(float(wrap_angle_closed_below(d - x["delta3"])))
    )) % (2 * np.pi)


def _lengths(upper_arm_length: Any, forearm_length: Any) -> tuple[float, float]:
    """The segment lengths l1, l2 [m], validated (finite, > 0)."""
    return (
        as_float(upper_arm_length, "upper_arm_length", low=0.0, low_open=True, unit="m"),
        as_float(forearm_length, "forearm_length", low=0.0, low_open=True, unit="m"),
    )


def _check_request(request: Any) -> None:
    if not isinstance(request, FigureRequest):
        raise InputError(
            f"request must be an armposture.drawing.FigureRequest, got {type(request).__name__}"
        )


def rule_parameters(
    request: FigureRequest,
    upper_arm_length: float,
    forearm_length: float,
    *,
    mean_swivel: float | None = None,
) -> SinusoidParameters:
    """Sinusoid parameters for a requested figure by the paper's rules alone.

    Args:
        request: the figure.
        upper_arm_length: l1 [m].
        forearm_length: l2 [m].
        mean_swivel: swivel angle of the mean posture [rad]. None lets rule 4 choose
            it: the Appendix regulates the planar elevation through ``theta0`` and
            ``beta0`` as well as the amplitudes, and at a fixed centre ``theta0`` and
            ``beta0`` move together with the swivel angle; the mean swivel whose eq A3
            comes closest to the request is kept (ties to -0.5 rad, right arm).

    Returns:
        The parameters, ``delta2 = pi``.

    Raises:
        UnreachableError: the centre is out of reach.
    """
    l1, l2 = _lengths(upper_arm_length, forearm_length)
    _check_request(request)
    if mean_swivel is not None:
        mean_swivel = as_float(mean_swivel, "mean_swivel", unit="rad")
    sign = -1.0 if request.side == "right" else 1.0
    if mean_swivel is None:
        grid = sign * np.linspace(-0.4, 1.6, 11)
        grid = grid[np.argsort(np.abs(grid - sign * 0.5))]  # the default first
        cands = [_rules_at_swivel(request, l1, l2, float(phi)) for phi in grid]
        close = [c for c in cands if c[1] < np.deg2rad(0.5)]
        x = close[0][0] if close else min(cands, key=lambda c: c[1])[0]
    else:
        x, _ = _rules_at_swivel(request, l1, l2, float(mean_swivel))
    # rule 5, size: scale the amplitudes so that the in-plane fundamentals have the size
    vec = np.array([x[n] for n in _FREE])
    for _ in range(3):
        res = _analyse(vec, l1, l2)
        if res["degenerate"]:
            break
        got = np.sqrt(0.5 * (res["amp_y"] ** 2 + res["amp_z"] ** 2))
        vec[[1, 3, 5, 7]] *= request.size / got
    return _params(vec)


def solve_figure(
    request: FigureRequest,
    upper_arm_length: float,
    forearm_length: float,
    *,
    mean_swivel: float | None = None,
    regularisation: float = 1e-3,
    tolerance: float = np.deg2rad(0.5),
) -> FigureSolution:
    """Sinusoid parameters that draw the requested figure (rules, then refinement).

    When ``mean_swivel`` is None the default mean posture is tried first; if the
    refinement from it does not reach the request (a local minimum), the rules are
    restarted from other mean swivel angles (the redundancy they leave open) and the
    best solution is returned.

    Args:
        request: the figure.
        upper_arm_length: l1 [m].
        forearm_length: l2 [m].
        mean_swivel: see :func:`rule_parameters`.
        regularisation: weight of the pull towards the rules' parameters [1/rad].
        tolerance: plane and slant errors below which the refinement has converged [rad].

    Returns:
        The solution with the errors of the rules and of the refinement.
    """
    upper_arm_length, forearm_length = _lengths(upper_arm_length, forearm_length)
    _check_request(request)
    regularisation = check_tolerance(regularisation, "regularisation", unit="1/rad")
    tolerance = check_tolerance(tolerance, "tolerance", unit="rad")
    if mean_swivel is not None:
        mean_swivel = as_float(mean_swivel, "mean_swivel", unit="rad")
    sign = -1.0 if request.side == "right" else 1.0
    tries = (
        [mean_swivel]
        if mean_swivel is not None
        else [None, *(sign * v for v in (0.5, 1.0, 0.0, 1.5))]
    )
    best: FigureSolution | None = None
    for phi in tries:
        try:
            sol = _solve_from(
                request, upper_arm_length, forearm_length, phi, regularisation, tolerance
            )
        except DegenerateFitError:
            continue
        if best is None or (sol.converged, -sol.plane_error) > (best.converged, -best.plane_error):
            best = sol
        if best.converged:
            break
    if best is None:
        raise DegenerateFitError("no mean posture gives a motion with a plane.")
    return best


def _solve_from(
    request: FigureRequest,
    upper_arm_length: float,
    forearm_length: float,
    mean_swivel: float | None,
    regularisation: float,
    tolerance: float,
) -> FigureSolution:
    from scipy.optimize import least_squares

    l1, l2 = float(upper_arm_length), float(forearm_length)
    rules = rule_parameters(request, l1, l2, mean_swivel=mean_swivel)
    x0 = _vector(rules)
    b_req = np.array(
        [
            np.cos(request.elevation) * np.cos(request.azimuth),
            np.cos(request.elevation) * np.sin(request.azimuth),
            -np.sin(request.elevation),
        ]
    )
    centre = st_from_base(request.centre, request.side)
    size = request.size

    def residual(x: np.ndarray) -> np.ndarray:
        r = _analyse(x, l1, l2)
        reg = regularisation * (x - x0)
        if r["degenerate"]:
            return np.concatenate([np.full(8, 10.0), reg])
        b = r["normal"]
        # plane: the components of b orthogonal to b_req (zero when the planes agree)
        e1 = np.cross(b_req, [0.0, 0.0, 1.0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(b_req, e1)
        return np.concatenate(
            [
                [
                    b @ e1,
                    b @ e2,
                    float(wrap_angle_closed_below(r["sigma"] - request.slant)),
                    (r["amp_y"] - size) / size,
                    (r["amp_z"] - size) / size,
                ],
                (r["centre"] - centre) / size,
                reg,
            ]
        )

    lo = np.array([0.0, 0.0, -np.pi, 0.0, 0.0, 0.0, -np.pi, 0.0, -4 * np.pi, -4 * np.pi])
    hi = np.array([np.pi, 1.5, np.pi, 1.5, np.pi, 1.5, np.pi, 1.5, 4 * np.pi, 4 * np.pi])
    fit = least_squares(
        residual,
        np.clip(x0, lo + 1e-9, hi - 1e-9),
        bounds=(lo, hi),
        x_scale=0.1,
        xtol=1e-8,
        ftol=1e-8,
        gtol=1e-8,
        max_nfev=60,
    )
    sol = _params(fit.x)
    r_rules = _analyse(x0, l1, l2)
    r_fit = _analyse(fit.x, l1, l2)

    def achieved(r: dict[str, Any]) -> tuple[float, float, float]:
        if r["degenerate"]:
            return (float("nan"),) * 3
        return r["chi"], r["psi"], r["sigma"]

    def plane_err(r: dict[str, Any]) -> float:
        return float("inf") if r["degenerate"] else _plane_angle(r["normal"], b_req)

    if r_fit["degenerate"]:
        raise DegenerateFitError("the refined motion has no plane; the request cannot be met.")
    pe = plane_err(r_fit)
    se = abs(float(wrap_angle_closed_below(r_fit["sigma"] - request.slant)))
    size_err = max(abs(r_fit["amp_y"] - size), abs(r_fit["amp_z"] - size)) / size
    ce = float(np.linalg.norm(r_fit["centre"] - centre))
    return FigureSolution(
        request=request,
        rules=rules,
        parameters=sol,
        rules_achieved=achieved(r_rules),
        achieved=achieved(r_fit),
        rules_plane_error=plane_err(r_rules),
        plane_error=pe,
        slant_error=se,
        size_error=size_err,
        centre_error=ce,
        converged=bool(pe < tolerance and se < tolerance and size_err < 0.02 and ce < 0.02 * size),
    )


@dataclass(frozen=True)
class JointTrajectory:
    """A drawing motion mapped to the EXO-UL7.

    Attributes:
        time: shape ``(frames,)`` [s].
        q: joint angles, shape ``(frames, nq)`` [rad] (wrist joints 0); rows where
            the joint limits reject the posture hold the closest branch regardless
            of the limits.
        swivel: swivel angle of each posture, shape ``(frames,)`` [rad].
        wrist: wrist centre, base frame, shape ``(frames, 3)`` [m].
        elbow: elbow centre, base frame, shape ``(frames, 3)`` [m].
        within_limits: whether some branch of the IK lies inside the joint limits,
            shape ``(frames,)``.
    """

    time: np.ndarray
    q: np.ndarray
    swivel: np.ndarray
    wrist: np.ndarray
    elbow: np.ndarray
    within_limits: np.ndarray

    @property
    def rejected_fraction(self) -> float:
        """Fraction of the samples that the joint limits reject."""
        return float(1.0 - np.mean(self.within_limits))


def joint_trajectory(
    arm: Arm, params: SinusoidParameters, time: Any, period: float, side: Side | None = None
) -> JointTrajectory:
    """EXO-UL7 joint trajectory of a sinusoidal drawing motion.

    The elbow and wrist of eq 14 use the arm's segment lengths with the shoulder at
    the base-frame origin; each posture's swivel angle (``armposture.swivel_angle``)
    and wrist go through ``arm.inverse``.

    Args:
        arm: an :class:`armposture.Arm` (``armposture.load_exo_ul7(side)``).
        params: scalar sinusoid parameters.
        time: shape ``(frames,)`` [s].
        period: period of the figure [s].
        side: the drawing arm (default ``arm.side``).

    Returns:
        The joint trajectory.
    """
    import armposture

    from ..kinematics.arm import Arm

    check_instance(arm, "arm", Arm)
    check_instance(params, "params", SinusoidParameters)
    chosen = (arm.side or "right") if side is None or (isinstance(side, str) and not side) else side
    side = "right" if side_sign(chosen) > 0 else "left"
    if params.shape != ():
        raise InputError(f"params must be scalar (one figure), got batch shape {params.shape}.")
    th, et, be, al = orientation_angles(params, time, period)
    l1, l2 = arm.upper_arm_length, arm.forearm_length
    elbow_st = elbow_from_angles(th, et, l1)
    wrist_st = elbow_st + l2 * np.stack(
        [np.sin(be) * np.cos(al), np.sin(be) * np.sin(al), -np.cos(be)], axis=-1
    )
    shoulder = np.asarray(arm.shoulder, dtype=float)
    elbow = base_from_st(elbow_st, side) + shoulder
    wrist = base_from_st(wrist_st, side) + shoulder
    swivel = np.asarray(armposture.swivel_angle(shoulder, elbow, wrist))
    sols = arm.inverse_all(wrist, swivel)
    ok = np.asarray(np.asarray(sols.within_limits).any(axis=-1))
    # one branch along the whole figure: each sample takes the branch closest to the
    # previous one (the first: the default branch), inside the limits where one is
    q = np.empty((wrist.shape[0], arm.nq))
    previous = None
    for i in range(wrist.shape[0]):
        q[i] = arm.inverse(
            wrist[i], float(swivel[i]), q_reference=previous, limits="raise" if ok[i] else "ignore"
        )
        previous = q[i]
    return JointTrajectory(np.asarray(time, float), q, swivel, wrist, elbow, ok)
