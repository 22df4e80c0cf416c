"""Donders surfaces: the quadratic fit of eq 9 (paper 000) and its thickness.

Eq 9 models the torsional component of the rotation vectors as a quadratic
function of the other two::

    r_x = C1 + C2 r_y + C3 r_z + C4 r_y^2 + 2 C5 r_y r_z + C6 r_z^2

``C1..C3`` give the plane (Listing's plane: ``r_x = 0`` when the primary position
is Listing's), ``C4`` and ``C6`` the curvature and ``C5`` the twist. A Fick gimbal
lies exactly on ``C5 = -1/2`` (all others zero), a Helmholtz gimbal on
``C5 = +1/2`` (eq 7).

The **thickness** is the standard deviation of the residuals ``r_x - eq9``,
computed as ``sqrt(SSR / (n - 6))`` (the residual standard error, which is what
MATLAB's ``nlinfit`` reports as RMSE; the paper used ``nlinfit``). Eq 9 is linear
in ``C``, so ordinary least squares gives the same minimiser as the paper's
nonlinear solver, in closed form.

Units: with ``degrees=False`` the inputs are rotation vectors ``tan(theta/2)*axis``
(dimensionless; the paper quotes these in "rad", e.g. 0.029 for 1.67 deg in
Fig 3, which treats ``|r|`` as an angle: it is about half the rotation angle).
With ``degrees=True`` they are first mapped to vectors of length ``theta`` in
degrees (footnote 1, the form of Figs 5-6); then ``C1`` and the thickness are in
degrees, ``C2, C3`` dimensionless and ``C4..C6`` in 1/deg.

Numerics: the fit is vectorised over leading batch axes. The samples are
centred, the normal equations are equilibrated (Jacobi scaling) and solved, and
one step of iterative refinement on the residual brings the solution to the
accuracy of a QR/SVD least-squares solver; 10^6 samples take about 0.1 s
(``benchmarks/bench_wrist.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import as_broadcast_arrays, as_vectors
from ..exceptions import DegenerateFitError, InputError, ShapeError
from .rotations import angle_vector_from_rotvec

__all__ = [
    "N_COEFFICIENTS",
    "DondersFit",
    "fit_donders",
    "donders_design",
    "donders_surface",
    "torsion_on_surface",
]

#: Number of coefficients of eq 9.
N_COEFFICIENTS = 6
#: Fits whose equilibrated normal matrix has a condition number above this raise.
MAX_CONDITION = 1e12


def donders_design(r_y, r_z) -> np.ndarray:
    """Design matrix of eq 9: columns ``1, r_y, r_z, r_y^2, 2 r_y r_z, r_z^2``.

    Args:
        r_y: shape ``(...)``.
        r_z: shape ``(...)``.

    Returns:
        Shape ``(..., 6)``.
    """
    y, z = _broadcast_pair(r_y, r_z)
    return np.stack([np.ones_like(y), y, z, y * y, 2.0 * y * z, z * z], axis=-1)


def _broadcast_pair(r_y, r_z) -> tuple[np.ndarray, np.ndarray]:
    y_b, z_b = np.broadcast_arrays(*as_broadcast_arrays(r_y=r_y, r_z=r_z))
    return y_b, z_b


def donders_surface(coefficients, r_y, r_z) -> np.ndarray:
    """Evaluate eq 9: ``r_x`` on the surface for given ``r_y, r_z``.

    Args:
        coefficients: ``C1..C6``, shape ``(..., 6)``.
        r_y: shape broadcastable with the batch of ``coefficients``.
        r_z: same shape as ``r_y``.

    Returns:
        ``r_x``, broadcast shape.
    """
    C = as_vectors(coefficients, "coefficients", N_COEFFICIENTS)
    y, z = _broadcast_pair(r_y, r_z)
    try:
        np.broadcast_shapes(C.shape[:-1], y.shape)
    except ValueError:
        raise ShapeError(f"the batch of coefficients {C.shape[:-1]} does not broadcast with "
                         f"r_y, r_z {y.shape}.", argument="coefficients") from None
    return (
        C[..., 0]
        + C[..., 1] * y
        + C[..., 2] * z
        + C[..., 3] * y * y
        + 2.0 * C[..., 4] * y * z
        + C[..., 5] * z * z
    )


@dataclass(frozen=True)
class DondersFit:
    """Result of :func:`fit_donders`.

    Attributes:
        coefficients: ``C1..C6`` in the order of eq 9, shape ``(..., 6)``.
        thickness: standard deviation of the residuals, ``sqrt(SSR/(n-6))``,
            shape ``(...)``, in the units of the input vectors.
        n_samples: number of samples per fit.
        units: ``"tan(theta/2)"`` (rotation vectors) or ``"deg"`` (footnote 1).
    """

    coefficients: np.ndarray
    thickness: np.ndarray
    n_samples: int
    units: str = "tan(theta/2)"

    @property
    def twist(self) -> np.ndarray:
        """``C5``, the twist of the surface (-1/2 Fick, +1/2 Helmholtz), shape ``(...)``."""
        return self.coefficients[..., 4]

    def surface(self, r_y, r_z) -> np.ndarray:
        """``r_x`` on the fitted surface (eq 9) at ``(r_y, r_z)``."""
        return donders_surface(self.coefficients, r_y, r_z)

    def residuals(self, vectors) -> np.ndarray:
        """``r_x - eq9(r_y, r_z)`` for vectors in the fit's units, shape ``(..., n)``."""
        v = as_vectors(vectors, "vectors")
        return v[..., 0] - donders_surface(self.coefficients[..., None, :], v[..., 1], v[..., 2])

    def as_dict(self) -> dict[str, float]:
        """Coefficients and thickness of a single (unbatched) fit, for tables."""
        if self.coefficients.ndim != 1:
            raise ShapeError("as_dict needs a single fit; index the batch first.")
        out = {f"C{i + 1}": float(c) for i, c in enumerate(self.coefficients)}
        out["thickness"] = float(self.thickness)
        return out


#: Largest rotation-vector component :func:`fit_donders` accepts (its fourth powers,
#: summed over a million samples, stay finite).
MAX_ROTVEC = 1e70


def fit_donders(rotvecs, *, degrees: bool = False) -> DondersFit:
    """Fit the quadratic Donders surface of eq 9 to rotation vectors.

    Args:
        rotvecs: rotation vectors ``tan(theta/2) * axis``, shape ``(..., n, 3)``
            with ``n >= 7``; leading axes are independent fits (for example one
            per trial). Components are ``(r_x, r_y, r_z)``, x being the torsion
            (pointing) axis of the primary position.
        degrees: fit the degree-scaled vectors of footnote 1 (length ``theta``
            in degrees) instead of the rotation vectors.

    Returns:
        A :class:`DondersFit` with ``coefficients`` shape ``(..., 6)`` and
        ``thickness`` shape ``(...)``.

    Raises:
        ShapeError: if the last axis is not 3 or there is no sample axis.
        NonFiniteError: if a sample holds NaN or inf (drop gaps explicitly first).
        InputError: values so large (near-180-degree rotations) that the fit overflows.
        DegenerateFitError: with fewer than 7 samples (6 coefficients and at
            least one residual degree of freedom for the thickness), or samples
            whose ``(r_y, r_z)`` do not span a quadratic (all identical, all on
            one line).

    Example:
        >>> import numpy as np
        >>> from armposture.wrist import fick_rotvec
        >>> v, h = np.meshgrid(np.linspace(-0.5, 0.5, 5), np.linspace(-0.5, 0.5, 5))
        >>> fit = fit_donders(fick_rotvec(v.ravel(), h.ravel()))
        >>> np.round(fit.coefficients, 9) + 0.0
        array([ 0. ,  0. ,  0. ,  0. , -0.5,  0. ])
    """
    r = as_vectors(rotvecs, "rotvecs")
    if not isinstance(degrees, bool):
        raise InputError(f"degrees must be True or False, got {degrees!r}.")
    if r.ndim < 2:
        raise ShapeError(f"rotvecs must have shape (..., n, 3), got {r.shape}.")
    n = r.shape[-2]
    if n <= N_COEFFICIENTS:
        raise DegenerateFitError(
            f"fit_donders needs at least {N_COEFFICIENTS + 1} samples per fit (6 coefficients of "
            f"eq 9 plus one degree of freedom for the thickness); got {n}."
        )
    if degrees:
        r = angle_vector_from_rotvec(r, degrees=True)
    if r.size and float(np.max(np.abs(r))) > MAX_ROTVEC:
        raise InputError(
            f"rotvecs holds values up to {float(np.max(np.abs(r))):.3g} (> {MAX_ROTVEC:g}): the "
            "fourth-power sums of the fit would overflow. Rotation vectors tan(theta/2) this "
            "large are rotations of almost 180 degrees; re-express the orientations relative "
            "to a primary position closer to the data "
            "(armposture.wrist.matrix_relative_to_primary)."
        )
    x, y, z = r[..., 0], r[..., 1], r[..., 2]
    my = y.mean(axis=-1, keepdims=True)
    mz = z.mean(axis=-1, keepdims=True)
    u, v = y - my, z - mz
    # Columns of the centred design: 1, u, v, u^2, 2uv, v^2, as (power of u, power of v,
    # factor). The normal matrix is built from the power sums sum(u^a v^b), a + b <= 4,
    # which avoids forming the (n, 6) design matrix (the fit is memory-bound).
    cols = ((0, 0, 1.0), (1, 0, 1.0), (0, 1, 1.0), (2, 0, 1.0), (1, 1, 2.0), (0, 2, 1.0))
    powers_u = [np.ones_like(u), u, u * u]
    powers_v = [np.ones_like(v), v, v * v]
    mono = [powers_u[a] * powers_v[b] if (a or b) else powers_u[0] for a, b, _ in cols]

    def dot(p, q):
        return np.einsum("...n,...n->...", p, q)

    moments: dict[tuple[int, int], np.ndarray] = {}
    for i, (ai, bi, _) in enumerate(cols):
        for j, (aj, bj, _) in enumerate(cols[i:], start=i):
            key = (ai + aj, bi + bj)
            if key not in moments:
                moments[key] = dot(mono[i], mono[j])
    factors = np.array([c[2] for c in cols])
    G = np.empty(x.shape[:-1] + (6, 6))
    for i, (ai, bi, fi) in enumerate(cols):
        for j, (aj, bj, fj) in enumerate(cols):
            G[..., i, j] = fi * fj * moments[(ai + aj, bi + bj)]
    if not np.all(np.isfinite(G)):  # pragma: no cover - caught by MAX_ROTVEC above
        raise InputError(
            f"rotvecs holds values up to {float(np.max(np.abs(r))):.3g}: the fourth-power sums "
            "of the fit overflow. Rotation vectors tan(theta/2) this large are rotations of "
            "almost 180 degrees; re-express the orientations relative to a primary position "
            "closer to the data (armposture.wrist.matrix_relative_to_primary)."
        )
    diag = np.diagonal(G, axis1=-2, axis2=-1)
    spread = np.maximum(np.ptp(y, axis=-1), np.ptp(z, axis=-1))
    scale = 1.0 + np.maximum(np.abs(y).max(axis=-1), np.abs(z).max(axis=-1))
    if np.any(spread <= 1e-12 * scale) or np.any(diag[..., 1:] <= 0.0):
        raise DegenerateFitError(
            "fit_donders: the samples have no spread in r_y or r_z (all orientations "
            "identical, or pointing along one axis only); eq 9 is undetermined."
        )
    d = 1.0 / np.sqrt(diag)
    Gs = G * d[..., :, None] * d[..., None, :]
    cond = np.linalg.cond(Gs)
    if np.any(~np.isfinite(cond) | (cond > MAX_CONDITION)):
        raise DegenerateFitError(
            f"fit_donders: the samples do not determine a quadratic surface (condition number "
            f"{float(np.nanmax(np.where(np.isfinite(cond), cond, np.inf))):.3g} > "
            f"{MAX_CONDITION:g}): the (r_y, r_z) of the samples are identical or lie on a line "
            "or a conic; use trials that point in several directions."
        )

    def project(target):
        return np.stack([f * dot(m, target) for m, f in zip(mono, factors, strict=True)], -1)

    def predict(coef):
        out = coef[..., 0:1] * mono[0]
        for k in range(1, 6):
            out = out + (factors[k] * coef[..., k : k + 1]) * mono[k]
        return out

    cs = np.linalg.solve(Gs, (project(x) * d)[..., None])[..., 0] * d
    # One step of iterative refinement on the residual (semi-normal equations).
    res = x - predict(cs)
    cs = cs + np.linalg.solve(Gs, (project(res) * d)[..., None])[..., 0] * d
    res = x - predict(cs)
    thickness = np.sqrt(np.sum(res * res, axis=-1) / (n - N_COEFFICIENTS))
    # Undo the centring: x = c1 + c2 u + c3 v + c4 u^2 + 2 c5 u v + c6 v^2.
    c1, c2, c3, c4, c5, c6 = np.moveaxis(cs, -1, 0)
    my, mz = my[..., 0], mz[..., 0]
    C = np.stack(
        [
            c1 - c2 * my - c3 * mz + c4 * my * my + 2 * c5 * my * mz + c6 * mz * mz,
            c2 - 2 * c4 * my - 2 * c5 * mz,
            c3 - 2 * c6 * mz - 2 * c5 * my,
            c4,
            c5,
            c6,
        ],
        axis=-1,
    )
    return DondersFit(
        coefficients=C,
        thickness=thickness,
        n_samples=n,
        units="deg" if degrees else "tan(theta/2)",
    )


def torsion_on_surface(coefficients, n) -> np.ndarray:
    """Torsion ``t = tan(psi/2)`` that puts the rotation pointing along ``n`` on eq 9.

    Every rotation pointing along ``n`` is ``r(t) = (t, a_y + t a_z, a_z - t a_y)``
    with ``a`` the Listing rotation vector of ``n``
    (:func:`~armposture.wrist.pointing.rotvec_with_torsion`). Substituting in
    eq 9 gives ``d2 t^2 + (d1 - 1) t + d0 = 0``; the root of smallest ``|t|`` is
    returned (computed in the cancellation-free form ``2 d0 / (1 - d1 + sqrt(D))``).

    Args:
        coefficients: ``C1..C6``, shape ``(6,)`` or ``(..., 6)`` broadcastable
            with ``n``'s batch.
        n: pointing vectors, shape ``(..., 3)``.

    Returns:
        ``tan(psi/2)``, shape ``(...)``.

    Raises:
        SingularConfigurationError: where no rotation pointing along ``n`` lies
            on the surface (negative discriminant).
    """
    from ..exceptions import SingularConfigurationError
    from .pointing import listing_rotvec

    C = as_vectors(coefficients, "coefficients", N_COEFFICIENTS)
    a = listing_rotvec(n)
    ay, az = a[..., 1], a[..., 2]
    c1, c2, c3, c4, c5, c6 = np.moveaxis(C, -1, 0)
    d0 = c1 + c2 * ay + c3 * az + c4 * ay * ay + 2 * c5 * ay * az + c6 * az * az
    d1 = c2 * az - c3 * ay + 2 * c4 * ay * az + 2 * c5 * (az * az - ay * ay) - 2 * c6 * ay * az
    d2 = c4 * az * az - 2 * c5 * ay * az + c6 * ay * ay
    disc = (1.0 - d1) ** 2 - 4.0 * d2 * d0
    if np.any(disc < 0):
        raise SingularConfigurationError(
            f"{int(np.count_nonzero(disc < 0))} pointing direction(s) have no rotation on this "
            "Donders surface (the surface curves away from the torsion family there)."
        )
    return 2.0 * d0 / ((1.0 - d1) + np.sqrt(disc))
