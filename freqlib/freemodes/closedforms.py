"""The seed's closed-form (leading Puiseux) eigenvalues of the free librations.

Seed Section free2 (summary in Section eigsum):

* eq lambda32  λ_ℓo = iω sqrt((I∘/I∘m)(ξ2-ξ1)(γ̄ - C(0)(ξ2-ξ1)))
                      - (η_c/2)(I∘c/I∘) - τ ω² C(0)(I∘/I∘m)(ξ2-ξ1)²/2
* eq lambdaw2  λ_w  = iω (I∘/I∘m) sqrt(ξ1 ξ2 (ᾱ - ξ1 C(0))(β̄ - ξ2 C(0)))
                      - (η_c/2)(I∘c/I∘m)(ᾱ ξ1 + β̄ ξ2 - C(0)(ξ1² + ξ2²))
                      - τ ω² C(0)(I∘/I∘m)² (ξ1 ξ2/2)(β̄ ξ1 + ᾱ ξ2 - 2 C(0) ξ1 ξ2)
* eq charpf    x² - x (f∘+1)(y+z) + (f∘+1) z y = 0,  λ = iω(1 + x),
               z = c1 ᾱe + (c2/2) γ̄ - C(iω)(c1² + c2²),  y = f_c + i (η_c/ω)(I∘m/I∘);
               roots classified into NDFW / FLL by Appendix class (eqs V, xx1, xx2)
* liblongsec   core spin-down λ ≈ -η_c I∘m/I∘ -- with a restoring torque in longitude
               ((ξ2-ξ1) γ̄ > 0).  Without one (no spin-orbit resonance or γ̄ = 0: the
               mantle spins freely about e3) the two free rotors coupled by k_c give
               λ = -k_c (1/Ī_m3 + 1/Ī_c3) ≈ -η_c (freqlib's limit; docs/seed-errata.md);
               the libration in longitude then degenerates into trivial zero modes.
* eqs ellomode, figwobble, eigdwc, eiglac: eigenvector ratios

The square root of a negative argument (an unstable guiding motion,
ᾱ < ξ1 C(0) for instance) is taken as a real growth rate (principal branch).
τ is the rheology's characteristic time (eq tau); C(0) = ω²/(γ + μ0).
"""

from __future__ import annotations

import cmath
from dataclasses import dataclass
from typing import TypedDict

from freqlib.bodies import derived
from freqlib.bodies.records import Body
from freqlib.foundation.errors import ParameterError, check_type
from freqlib.foundation.results import Result
from freqlib.linear.model import LibrationModel
from freqlib.rheology.base import require_rheology
from freqlib.rheology.love import compliance, compliance_at_zero
from freqlib.tides.derived import DerivedQuantities, require_derived


class ClosedFormsDict(TypedDict):
    libration_in_longitude: complex | None
    wobble: complex
    free_libration_in_latitude: complex | None
    nearly_diurnal_free_wobble: complex | None
    core_spin_down: float | None
    x_fll: complex | None
    x_ndfw: complex | None
    z: complex
    y: complex | None
    wobble_axis_ratio: float
    longitude_beta_ratio: float | None
    fll_core_mantle_ratio: float | None
    ndfw_core_mantle_ratio: float | None


@dataclass(frozen=True)
class ClosedForms(Result):
    """Closed-form eigenvalues (rad/s) and eigenvector ratios."""

    json_type = ClosedFormsDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)

    libration_in_longitude: complex | None
    wobble: complex
    free_libration_in_latitude: complex | None
    nearly_diurnal_free_wobble: complex | None
    core_spin_down: float | None
    x_fll: complex | None  #: x of eq charpf for the FLL
    x_ndfw: complex | None
    z: complex  #: eq zpole
    y: complex | None
    wobble_axis_ratio: float  #: caption of Figure figwobble
    longitude_beta_ratio: float | None  #: |β3/α_m3| (Section eigfluidsec)
    fll_core_mantle_ratio: float | None  #: |α_c|/|α_m| (eq eiglac)
    ndfw_core_mantle_ratio: float | None  #: |α_c|/|α_m| (eq eigdwc)


def classify_charpf_roots(y: complex, z: complex, f0: float) -> tuple[complex, complex]:
    """(x_dw, x_la): the roots of eq charpf classified by the algorithm of Appendix class.

    p = (y+z)/2, q = (y-z)/2, Δ = 4(f∘+1)(f∘ p² + q²); the inequalities V of eq V
    select eq xx1 or eq xx2.  (Assumes, as the appendix, p_i/p_r < 1 and |y| != |z|.)
    """
    p, q = (y + z) / 2, (y - z) / 2
    p2, q2 = p * p, q * q
    delta = 4 * (f0 + 1) * (f0 * p2 + q2)
    sq = cmath.sqrt(delta)
    v = (
        q2.real < 0
        and q2.imag < 0
        and p2.real != 0
        and q2.real != 0
        and q2.imag / q2.real < p2.imag / p2.real
        and f0 > -q2.real / p2.real
    )
    first = (1 + f0) * p + sq / 2, (1 + f0) * p - sq / 2  # eq xx1: (x_dw, x_la)
    second = (1 + f0) * p - sq / 2, (1 + f0) * p + sq / 2  # eq xx2
    if y.real > z.real:
        return second if v else first
    return first if v else second


def closed_forms(
    body: Body | LibrationModel,
    rheology=None,
    *,
    rigid: bool | None = None,
    core: bool | None = None,
    derived_quantities: DerivedQuantities | None = None,
) -> ClosedForms:
    """The seed's closed forms (see module docstring) of a model or of a body.

    ``closed_forms(model)``: the model's body, rheology (the exact one a rational approximation
    stands for), rigid and core flags, and its derived quantities (computed once,
    ``model.derived``); ``rheology``, ``rigid`` and ``core`` are then not given.
    ``closed_forms(body, rheology=None, rigid=False, core=True)``: the same for a body (its own
    rheology by default); ``derived_quantities``: the body's, if the caller has them.
    """
    body_, rh, rigid_, core_flag, dq = _closed_forms_inputs(body, rheology, rigid, core, derived_quantities)
    return _closed_forms(body_, rh, rigid_, core_flag, dq)


def _closed_forms(body: Body, rh, rigid: bool, core: bool, dq: DerivedQuantities) -> ClosedForms:
    w = body.omega
    has_core = core and body.core is not None
    t = dq.tides
    e = dq.ellipticities
    xi1, xi2, dxi = t.xi1, t.xi2, t.xi2 - t.xi1
    c0 = 0.0 if rigid else compliance_at_zero(body, rh)
    tau = 0.0 if rigid else rh.tau(derived.gravitational_modulus(body))
    ciw = 0j if rigid else complex(compliance(body, rh, 1j * w))
    fm = derived.mantle_fraction(body) if has_core else 1.0  # I∘m/I∘
    fc_ = 1.0 - fm  # I∘c/I∘
    core_ = body.core if has_core else None
    eta_c = core_.eta_c if core_ is not None else 0.0
    io_m = 1.0 / fm
    restoring = dxi * e.gamma > 0
    # eq lambda32 (no libration in longitude without a restoring torque)
    lam_lo = (
        (
            1j * w * cmath.sqrt(io_m * dxi * (e.gamma - c0 * dxi))
            - 0.5 * eta_c * fc_
            - tau * w * w * c0 * io_m * dxi**2 / 2
        )
        if restoring
        else None
    )
    # eq lambdaw2
    lam_w = (
        1j * w * io_m * cmath.sqrt(xi1 * xi2 * (e.alpha - xi1 * c0) * (e.beta - xi2 * c0))
        - 0.5 * eta_c * (fc_ / fm) * (e.alpha * xi1 + e.beta * xi2 - c0 * (xi1**2 + xi2**2))
        - tau * w * w * c0 * io_m**2 * xi1 * xi2 / 2 * (e.beta * xi1 + e.alpha * xi2 - 2 * c0 * xi1 * xi2)
    )
    z = t.c1 * e.alpha_e + 0.5 * t.c2 * e.gamma - ciw * (t.c1**2 + t.c2**2)
    ratio_w = cmath.sqrt(xi1 * (e.alpha - c0 * xi1) / (xi2 * (e.beta - c0 * xi2))).real
    ratio_w = min(ratio_w, 1.0 / ratio_w) if ratio_w > 0 else float("nan")
    beta3 = c0 * dxi / e.gamma if e.gamma > 0 else None
    y: complex | None
    x_dw: complex | None
    lam_dw: complex | None
    spin: float | None
    ndfw_ratio: float | None
    fll_ratio: float | None
    if core_ is not None:
        f0 = derived.core_significance(body)
        y = core_.flattening + 1j * eta_c / w * fm
        x_dw, x_la = classify_charpf_roots(y, z, f0)
        lam_dw, lam_la = 1j * w * (1 + x_dw), 1j * w * (1 + x_la)
        if restoring:
            spin = -eta_c * fm
        else:  # two free rotors: -k_c (1/Ī_m3 + 1/Ī_c3), with k_c/I∘ = η_c fc_ fm
            kc = derived.core_inertia(body)[2, 2]
            spin = -eta_c * fc_ * fm * (1.0 / (derived.nominal_inertia(body)[2] - kc) + 1.0 / kc)
        ndfw_ratio = abs((-1 + x_la / y) / f0)  # eq eigdwc
        fll_ratio = abs((-1 + x_dw / y) / f0)  # eq eiglac
    else:
        y = x_dw = lam_dw = spin = ndfw_ratio = fll_ratio = None
        x_la = z
        lam_la = 1j * w * (1 + z)
    return ClosedForms(lam_lo, lam_w, lam_la, lam_dw, spin, x_la, x_dw, z, y, ratio_w, beta3, fll_ratio, ndfw_ratio)


def _closed_forms_inputs(what, rheology, rigid, core, dq) -> tuple[Body, object, bool, bool, DerivedQuantities]:
    """(body, rheology, rigid, core, derived quantities) of :func:`closed_forms`' arguments."""
    if isinstance(what, LibrationModel):
        given = [n for n, v in (("rheology", rheology), ("rigid", rigid), ("core", core)) if v is not None]
        if given or dq is not None:
            raise ParameterError(
                f"closed_forms(model): {', '.join(given or ['derived_quantities'])} come from the model; "
                "give a body to choose them (closed_forms(body, rheology, rigid=..., core=...))"
            )
        rh = what.exact_rheology if what.exact_rheology is not None else what.rheology
        return what.body, rh, what.rigid, what.core, what.derived
    check_type("body", what, Body, "a Body (freqlib.load_body) or a LibrationModel (freqlib.libration_model)")
    if rheology is not None:
        require_rheology(rheology)
    rh = what.rheology if rheology is None else rheology
    return what, rh, bool(rigid), True if core is None else bool(core), require_derived(what, dq)
