"""The prestress frame: mean shear, prestress and fossil deformation.

Seed Section prestress:

* eq ovF      F̄ = (ω²/3) diag(1 + c1 + 3 c2, 1 + c1 - 3 c2, -2 - 2 c1)   (centrifugal + tidal)
* eq ovLambda Λ̄ = F̄ - γ B̄                                               (prestress, s^-2)
* eq BKov2    B_{0,m} = ((γ + μ0)/μ0) B̄ - F̄/μ0                           (fossil deformation)
* eq BKov1    μ0 (B̄ - B_{0,m}) = Λ̄;   Table 2 lists ‖B̄ - B_{0,m}‖ = ‖Λ̄‖/μ0 (Frobenius norm)

All matrices are diagonal in K_g and returned as their diagonals, shape (3,).
"""

from __future__ import annotations

import numpy as np

from freqlib.bodies.derived import gravitational_modulus, nominal_deformation
from freqlib.bodies.records import Body, require_body
from freqlib.foundation.errors import ParameterError, show
from freqlib.tides.coefficients import TidalCoefficients, tidal_coefficients


def mean_shear(body: Body, tides: TidalCoefficients | None = None) -> np.ndarray:
    """Diagonal of F̄ (s^-2), eq ovF."""
    require_body(body)
    t = tidal_coefficients(body) if tides is None else tides
    return body.omega**2 / 3.0 * np.array([1.0 + t.c1 + 3.0 * t.c2, 1.0 + t.c1 - 3.0 * t.c2, -2.0 - 2.0 * t.c1])


def mean_prestress(body: Body, tides: TidalCoefficients | None = None) -> np.ndarray:
    """Diagonal of Λ̄ = F̄ - γ B̄ (s^-2), eq ovLambda."""
    require_body(body)
    return mean_shear(body, tides) - gravitational_modulus(body) * nominal_deformation(body)


def fossil_deformation(body: Body, mu0: float, tides: TidalCoefficients | None = None) -> np.ndarray:
    """Diagonal of B_{0,m} = B̄ - Λ̄/μ0 (eq BKov2); needs μ0 > 0."""
    require_body(body)
    if not mu0 > 0:
        raise ParameterError(f"the fossil deformation needs mu0 > 0, got {show(mu0)}")
    return nominal_deformation(body) - mean_prestress(body, tides) / mu0


def prestress_deformation_norm(body: Body, mu0: float, tides: TidalCoefficients | None = None) -> float:
    """‖B̄ - B_{0,m}‖ = ‖Λ̄‖_F / μ0 (Table 2; eq Bcrit)."""
    require_body(body)
    if not mu0 > 0:
        raise ParameterError(f"the prestress deformation needs mu0 > 0, got {show(mu0)}")
    return float(np.linalg.norm(mean_prestress(body, tides)) / mu0)
