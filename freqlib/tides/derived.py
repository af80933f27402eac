"""A body's derived quantities that depend on its orbit, computed once and carried.

:func:`derived_quantities` evaluates, once per body, what every later layer needs of the body's
figure and orbit: the ellipticities (Table frames2), the prefactors of the resonant tidal
formulas (3 G m_p/(2 a³), X^{-3,0}_0(e), X^{-3,2}_s(e); :func:`~freqlib.tides.coefficients.tidal_prefactors`),
Peale's Cassini state (eq peale, when the table has no obliquity), the tidal coefficients
(Appendix hansen: c1, c2, c3, ξ1, ξ2) and ψ̇_g (the table's, or eq dotpsi).
:func:`freqlib.libration_model` stores the record on the model (``model.derived``), so that
``modes`` → ``closed_forms`` → ... and the Cassini state read it instead of computing the Hansen
coefficients again (docs/architecture.md, "Computed once").
"""

from __future__ import annotations

from dataclasses import dataclass

from freqlib.bodies.derived import Ellipticities, ellipticities
from freqlib.bodies.records import Body, require_body
from freqlib.tides.coefficients import (
    CassiniState,
    TidalCoefficients,
    TidalPrefactors,
    precession_rate,
    resonant_prefactors,
    solve_peale,
    tidal_coefficients,
)


@dataclass(frozen=True)
class DerivedQuantities:
    """The orbit-dependent derived quantities of one body (module docstring); SI units."""

    ellipticities: Ellipticities  #: ᾱ, β̄, γ̄, ᾱe (Table frames2)
    tides: TidalCoefficients  #: c1, c2, c3, ξ1, ξ2, θ_g, χ_p (Appendix hansen)
    precession_rate: float | None  #: ψ̇_g (rad/s): the table's, else eq dotpsi; None without one
    prefactors: TidalPrefactors | None  #: the resonant point mass's prefactors (None without resonance)
    cassini: CassiniState | None  #: Peale's solution when θ_g comes from it (the table gives no obliquity)


def derived_quantities(body: Body) -> DerivedQuantities:
    """The :class:`DerivedQuantities` of ``body``, each computed once (module docstring)."""
    require_body(body)
    orbit = body.orbit
    prefactors = resonant_prefactors(body)
    cassini = None
    if orbit is not None and orbit.resonance is not None and orbit.obliquity is None:
        cassini = solve_peale(body, prefactors)
    tides = tidal_coefficients(body, prefactors=prefactors, cassini=cassini)
    return DerivedQuantities(
        ellipticities=ellipticities(body),
        tides=tides,
        precession_rate=precession_rate(body, tides.theta_g),
        prefactors=prefactors,
        cassini=cassini,
    )


def require_derived(body: Body, derived: DerivedQuantities | None) -> DerivedQuantities:
    """``derived`` if given (the caller's record of ``body``), else :func:`derived_quantities`."""
    return derived_quantities(body) if derived is None else derived
