"""Behaviour shared by every rheology model (the seed's complex rigidity J⁻¹).

Conventions (fixed project-wide): forcing ∝ e^{iσt} with σ real in rad/s,
perturbations ∝ e^{λt} with λ = iσ; elastic moduli in s^-2 and viscosities
in s^-1 (the seed's scaled units).  The rigidity R(σ) := J⁻¹(σ) includes the
prestress spring μ0 and any parallel dashpot η; the compliance is J = 1/R.
A model implements one quantity, ``_rigidity_laplace(λ)`` = R(−iλ); the
rigidity, compliance and numerical characteristic time are derived from it
here, so that no quantity has two implementations.
"""

from __future__ import annotations

from dataclasses import MISSING, Field, fields
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from freqlib.foundation.errors import RheologyError, check_type, show
from freqlib.rheology.characteristic_time import characteristic_time_numeric
from freqlib.rheology.validation import finite, gravitational_modulus, rotation_rate


def _as_output(values: np.ndarray):
    """A complex array, or a numpy complex scalar for a scalar input."""
    return values[()] if values.ndim == 0 else values


class RheologyModel:
    """Mixin of the rheology dataclasses.

    Subclasses define ``name``, ``is_rational``, ``_SCALING`` (rows
    ``(field, key, power)``: the nondimensional value is ``field / ω**power``),
    ``_rigidity_laplace``, ``tau`` and ``_tau_expansion``.
    """

    if TYPE_CHECKING:  # every subclass is a dataclass: for the type checker, this is one too
        __dataclass_fields__: ClassVar[dict[str, Field[Any]]]

    name: ClassVar[str]
    is_rational: ClassVar[bool]
    _SCALING: ClassVar[tuple[tuple[str, str, int], ...]]

    # -- the one implemented quantity -------------------------------------
    def _rigidity_laplace(self, lam: np.ndarray) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError

    def _tau_expansion(self) -> dict:  # pragma: no cover
        """Keyword arguments of :func:`characteristic_time_numeric`."""
        raise NotImplementedError

    # -- derived quantities -----------------------------------------------
    def rigidity_laplace(self, lam):
        """Rigidity R(−iλ) at the Laplace variable λ (s^-1), in s^-2.

        Parameters
        ----------
        lam : complex or array_like
            λ in s^-1, any shape.

        Returns
        -------
        complex or numpy.ndarray
            R(−iλ), complex, same shape as ``lam``; R = μ0 at λ = 0.
        """
        return _as_output(self._rigidity_laplace(np.asarray(lam, dtype=complex)))

    def rigidity(self, sigma):
        """Complex rigidity R(σ) = J⁻¹(σ) (s^-2) at forcing frequency σ (rad/s).

        Parameters
        ----------
        sigma : float, complex or array_like
            σ in rad/s, any shape (complex σ allowed).

        Returns
        -------
        complex or numpy.ndarray
            R(σ) = R_laplace(iσ); Im R > 0 for σ > 0 when the model dissipates.
        """
        return _as_output(self._rigidity_laplace(1j * np.asarray(sigma, dtype=complex)))

    def compliance(self, sigma):
        """Complex compliance J(σ) = 1/R(σ) (s^2); same arguments as :meth:`rigidity`."""
        return _as_output(1.0 / np.asarray(self.rigidity(sigma)))

    def tau(self, gamma: float) -> float:  # pragma: no cover
        """Characteristic time (s) by the seed's closed form."""
        raise NotImplementedError

    def tau_numeric(self, gamma: float) -> float:
        """Characteristic time τ = −C'(0)/C(0) (eq ``tau``), in s, computed numerically.

        Uses only :meth:`rigidity_laplace`: τ = R'(0)/(γ + μ0) with R'(0) the
        Richardson-extrapolated limit of the complex-step quotients
        Im R(ih)/h, h → 0+ (see :mod:`freqlib.rheology.characteristic_time`
        for the steps and the error bounds: ~1e-15 relative for rational
        models, ≲ 1e-9 for Andrade with α <= 0.9).

        Parameters
        ----------
        gamma : float
            Gravitational modulus of the body, s^-2 (>= 0, γ + μ0 > 0).

        Raises
        ------
        RheologyError
            If γ < 0 or γ + μ0 = 0.
        ConvergenceError
            Andrade with α too close to 1 (the needed steps underflow).
        """
        g = gravitational_modulus(type(self).__name__, gamma, getattr(self, "mu0", 0.0))
        return characteristic_time_numeric(self._rigidity_laplace, g, **self._tau_expansion())

    # -- nondimensional parameters ----------------------------------------
    def nondimensional(self, omega: float) -> dict:
        """Parameters made nondimensional by the rate ω (rad/s).

        Moduli are divided by ω² (keys ``*_over_omega2``), viscosities by ω
        (``*_over_omega``), τ_A multiplied by ω (``tauA_omega``); α is kept.
        Element lists are returned as lists.
        """
        w = rotation_rate(type(self).__name__, omega)
        out = {}
        for field, key, power in self._SCALING:
            value = getattr(self, field)
            if isinstance(value, tuple):
                out[key] = [v / w**power for v in value]
            else:
                out[key] = value / w**power
        return out

    @classmethod
    def from_nondimensional(cls, omega: float, **values):
        """Inverse of :meth:`nondimensional`: build the model from ω and those keys.

        Missing keys of optional fields take the field's default; a missing
        required key or an unknown key raises :class:`RheologyError`.
        """
        owner = cls.__name__
        w = rotation_rate(owner, omega)
        known = {key for _, key, _ in cls._SCALING}
        unknown = sorted(set(values) - known)
        if unknown:
            raise RheologyError(f"{owner}: unknown nondimensional key {unknown[0]!r}")
        required = {f.name for f in fields(cls) if f.default is MISSING and f.default_factory is MISSING}
        kwargs: dict[str, float | tuple[float, ...]] = {}
        for field, key, power in cls._SCALING:
            if key not in values:
                if field in required:
                    raise RheologyError(f"{owner}: missing nondimensional key {show(key)}")
                continue
            value = values[key]
            if isinstance(value, (list, tuple, np.ndarray)):
                kwargs[field] = tuple(finite(owner, f"{key}[{i}]", v) * w**power for i, v in enumerate(value))
            else:
                kwargs[field] = finite(owner, key, value) * w**power
        return cls(**kwargs)


def require_rheology(value, name: str = "rheology"):
    """``value`` if it is a rheology model of :mod:`freqlib.rheology`; else a :class:`RheologyError`
    naming the argument (a name such as ``"maxwell"`` is resolved by :func:`freqlib.resolve_rheology`)."""
    return check_type(
        name,
        value,
        RheologyModel,
        "a rheology model (freqlib.KelvinVoigt(...), body.rheology, or freqlib.resolve_rheology(body, name))",
        error=RheologyError,
    )
