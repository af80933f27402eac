"""Love numbers, the body's complex compliance, Q and the phase lag.

Seed Section parametersef and Section free2:

* eq kcomplex2  k(σ) = (3 I∘ G / R^5) / (γ + J^{-1}(σ))        (forcing e^{iσt}: Im k < 0 when lagging)
* eq Ck         C(λ) = ω² / (γ + J^{-1}(-iλ)) = (3 I∘ G/(ω² R^5))^{-1} k(-iλ)   (nondimensional)
* eq alphaid    C(0) = ω² / (γ + μ0) = α_id
* eq Qeq        k = |k| (cos δ - i sin δ),  Q^{-1} = sin δ
* eq k2dt       3 I∘ G / (R^5 k(ω)) - γ = μ0 + i ω η        (Kelvin-Voigt calibration)

σ in rad/s (real, any array shape); λ complex (s^-1).  The rheology is any
model of :mod:`freqlib.rheology`; the rigid mantle has k = C = 0.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TypedDict

import numpy as np

from freqlib.bodies.derived import gravitational_modulus, love_scale
from freqlib.bodies.records import Body, require_body
from freqlib.foundation.errors import ParameterError, check_finite, check_frequencies, show
from freqlib.foundation.results import Result
from freqlib.rheology import KelvinVoigt, Rigid
from freqlib.rheology.base import require_rheology


def _is_rigid(rheology) -> bool:
    return isinstance(rheology, Rigid)


def _arguments(body, rheology) -> None:
    require_body(body)
    require_rheology(rheology)


def love_number(body: Body, rheology, sigma) -> np.ndarray:
    """Complex Love number k(σ) (eq kcomplex2); σ in rad/s (finite reals, else ParameterError)."""
    _arguments(body, rheology)
    sigma = check_frequencies("sigma", sigma)
    if _is_rigid(rheology):
        return np.zeros(sigma.shape, dtype=complex)
    return love_scale(body) / (gravitational_modulus(body) + rheology.rigidity(sigma))


def compliance(body: Body, rheology, lam) -> np.ndarray:
    """Nondimensional complex compliance of the whole body C(λ) (eq Ck); λ finite (s^-1)."""
    _arguments(body, rheology)
    lam = check_frequencies("lam", lam, complex_ok=True)
    if _is_rigid(rheology):
        return np.zeros(lam.shape, dtype=complex)
    return body.omega**2 / (gravitational_modulus(body) + rheology.rigidity_laplace(lam))


def compliance_at_zero(body: Body, rheology) -> float:
    """C(0) = ω²/(γ + μ0) = α_id, the ideal flattening (eq alphaid)."""
    _arguments(body, rheology)
    return float(compliance(body, rheology, 0.0).real)


def phase_lag(body: Body, rheology, sigma) -> np.ndarray:
    """Phase lag δ(σ) = -arg k(σ) (rad; Table rheo, eq Qeq)."""
    return -np.angle(love_number(body, rheology, sigma))


def quality_factor(body: Body, rheology, sigma) -> np.ndarray:
    """Q(σ) = 1/sin δ(σ) (eq Qeq); ``inf`` where there is no lag (σ = 0, elastic)."""
    s = np.sin(phase_lag(body, rheology, sigma))
    with np.errstate(divide="ignore"):
        return np.where(s == 0.0, np.inf, 1.0 / np.where(s == 0.0, 1.0, s))


def love_from_modulus_and_q(k2: float, q: float) -> complex:
    """k = k2 (cos δ - i sin δ) with sin δ = 1/Q (eq Qeq; Table 1 gives k2 = |k| and Q)."""
    k2 = check_finite("k2", k2)
    q = check_finite("Q", q)
    if k2 <= 0:
        raise ParameterError(f"k2 must be > 0, got {show(k2)}")
    if q < 1:
        raise ParameterError(f"Q must be >= 1 (Q = 1/sin δ), got {show(q)}")
    s = 1.0 / q
    return complex(k2 * np.sqrt(1.0 - s * s), -k2 * s)


def kelvin_voigt_from_love(body: Body, k: complex, sigma: float) -> KelvinVoigt:
    """Kelvin-Voigt (μ0, η) reproducing the complex Love number ``k`` at ``sigma`` (eq k2dt)."""
    require_body(body)
    sigma = check_finite("sigma", sigma)
    if sigma <= 0:
        raise ParameterError(f"sigma must be > 0 to calibrate a Kelvin-Voigt rheology, got {show(sigma)}")
    try:
        k = complex(k)
    except (TypeError, ValueError):
        raise ParameterError(f"k must be a complex Love number, got {show(k)}") from None
    if not (np.isfinite(k.real) and np.isfinite(k.imag)) or k.real <= 0:
        raise ParameterError(f"the Love number must have Re k > 0, got {show(k)}")
    if k.imag > 0:
        raise ParameterError(f"the Love number must lag (Im k <= 0 with forcing e^(i sigma t)), got {show(k)}")
    rig = love_scale(body) / k - gravitational_modulus(body)
    if rig.real < 0:
        raise ParameterError(
            f"Love number {show(k)} implies a negative prestress modulus mu0 = {rig.real:.6g} s^-2 "
            f"(|k| exceeds the fluid Love number {love_scale(body) / gravitational_modulus(body):.4g})"
        )
    return KelvinVoigt(mu0=float(rig.real), eta=float(rig.imag / sigma))


class LoveCurveDict(TypedDict):
    body: str
    rheology: str
    omega_rad_per_s: float
    k0: float
    sigma_over_omega: list[float]
    sigma_rad_per_s: list[float]
    k_re: list[float]
    k_im: list[float]
    k_abs: list[float]
    q: list[float]
    phase_lag_rad: list[float]


@dataclass(frozen=True, eq=False)
class LoveCurve(Result):
    """k(σ), Q(σ), δ(σ) over a frequency grid (returned by :func:`love_curve`).

    Attributes: ``sigma`` (rad/s), ``omega``, ``k`` (complex), ``k0`` = k(0),
    ``q``, ``delta`` (rad), ``rheology`` (name), ``body`` (name).
    """

    body: str
    rheology: str
    omega: float
    sigma: np.ndarray
    k: np.ndarray
    k0: complex
    q: np.ndarray
    delta: np.ndarray

    json_type = LoveCurveDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)

    def to_dict(self) -> dict:
        return {
            "body": self.body,
            "rheology": self.rheology,
            "omega_rad_per_s": self.omega,
            "k0": self.k0.real,
            "sigma_over_omega": self.sigma / self.omega,
            "sigma_rad_per_s": self.sigma,
            "k_re": self.k.real,
            "k_im": self.k.imag,
            "k_abs": np.abs(self.k),
            "q": self.q,
            "phase_lag_rad": self.delta,
        }


def model_body_and_rheology(value) -> tuple[Body, object] | None:
    """(body, rheology) of a :class:`~freqlib.linear.model.LibrationModel` -- its exact rheology,
    :class:`~freqlib.rheology.Rigid` for a rigid-mantle model -- or ``None`` if ``value`` is not one.

    Recognised by its attributes (``body``, ``rheology``, ``exact_rheology``, ``rigid``): this layer
    lies below the linear model and does not import it (docs/architecture.md)."""
    body = getattr(value, "body", None)
    if not isinstance(body, Body) or not all(hasattr(value, a) for a in ("rheology", "exact_rheology", "rigid")):
        return None
    if value.rigid:
        return body, Rigid()
    return body, value.exact_rheology if value.exact_rheology is not None else value.rheology


def love_curve(body, rheology=None, sigma=None) -> LoveCurve:
    """k(σ), Q(σ) and δ(σ) on the grid ``sigma`` (rad/s) of a model or of a body.

    ``love_curve(model, sigma)``: the model's body and rheology (the exact one a rational
    approximation stands for; zero for a rigid mantle).  ``love_curve(body, rheology, sigma)``: the
    body with ``rheology`` (``None``: the body's own).
    """
    parts = model_body_and_rheology(body)
    if parts is not None:
        if sigma is None:  # love_curve(model, sigma)
            sigma, rheology = rheology, None
        if rheology is not None:
            raise ParameterError(
                "love_curve(model, sigma): the rheology is the model's; give a body to choose one "
                "(love_curve(body, rheology, sigma))"
            )
        body, rheology = parts
    else:
        require_body(body)
        if rheology is None:
            rheology = body.rheology
    if sigma is None:
        raise ParameterError("sigma (the frequencies, rad/s) is required")
    _arguments(body, rheology)
    sigma = check_frequencies("sigma", sigma)
    if sigma.ndim != 1 or np.any(sigma < 0):
        raise ParameterError("sigma must be a 1-D array of finite frequencies >= 0 (rad/s)")
    return LoveCurve(
        body.name,
        rheology.name,
        body.omega,
        sigma,
        love_number(body, rheology, sigma),
        complex(love_number(body, rheology, 0.0)),
        quality_factor(body, rheology, sigma),
        phase_lag(body, rheology, sigma),
    )
