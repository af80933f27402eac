"""Generalised Maxwell (Prony-series) approximation of the Andrade rheology.

The Andrade branch rigidity J_A⁻¹(σ) (seed eq ``LoveAndrade``) is
approximated over a band [σ_min, σ_max] (rad/s) by n Maxwell elements in
parallel with the same prestress spring μ0 (and no parallel dashpot: the
branch has zero relaxed modulus and the fit must stay finite at high σ),

    J_A⁻¹(σ) ≈ Σ_k G_k iστ_k/(1 + iστ_k),   G_k = μ_k > 0, τ_k = η_k/μ_k > 0.

Method (deterministic: fixed grids, fixed start, no random numbers):

1. fit grid of 30 points per decade over the band; weights 1/|J_A⁻¹(σ)|, so
   the residual is the relative error of the branch rigidity (equivalently
   of the branch compliance J_A, to first order);
2. τ_k log-spaced from 1/(3σ_max) to 3/σ_min; G_k by non-negative least
   squares (bounded-variable LSQ) on the real and imaginary parts; zero G_k are reset to 1e-3 max G
   so that every element can take part in step 3;
3. refinement of (log τ_k, log G_k) by ``scipy.optimize.least_squares``
   (trust-region reflective, analytic Jacobian, τ bounded to three decades
   beyond the band and beyond τ_M = η1/μ1), then ``LAWSON_ITERATIONS`` Lawson reweightings
   (w ← w·sqrt(|e|/max|e|)) that push the L2 solution towards the minimax one;
   the best iterate on the check grid is kept;
4. elements with G_k < 1e-12 max G are dropped; errors are measured on a
   check grid of 200 points per decade.

Errors reported: ``max_rel_err`` = max |J_fit − J|/|J| with J = 1/R the total
compliance (μ0 included), and ``max_rel_err_branch`` = max |J_A,fit − J_A|/|J_A|.
Since Re J_A⁻¹ >= 0, |μ0 + J_A⁻¹| >= |J_A⁻¹|, so the total error is at most
about the branch error.

Measured (seed Earth Andrade, μ0/ω² = 495, μ1/ω² = 728, η1/ω = 2250,
τ_A ω = 0.0151, α = 0.2; band 1e-3 ω .. 1e2 ω): the error halves with each
element; n = 8 is the smallest n with max_rel_err < 1e-3 (7.8e-4, branch
1.9e-3); n = 12 gives 5.1e-5 (branch 1.2e-4) in about 0.2 s.  Band
1e-2/τ_M .. 1e3/τ_M: n = 9 needed (5.6e-4); n = 12 gives 7.0e-5.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, replace

import numpy as np

from freqlib.foundation.errors import ConvergenceError, RheologyError, show
from freqlib.foundation.threads import blas_threads
from freqlib.rheology.maxwell import GeneralizedMaxwell

FIT_POINTS_PER_DECADE = 30
CHECK_POINTS_PER_DECADE = 200
LAWSON_ITERATIONS = 6
_START_MARGIN = 3.0  # initial τ range extends this factor beyond 1/σ_max, 1/σ_min
_BOUND_MARGIN = 1e3  # log τ bounds: this factor beyond the band


@dataclass(frozen=True)
class AndradeApproximation:
    """Result of :meth:`Andrade.rational_approximation`; unpacks as ``(model, max_rel_err)``.

    Attributes
    ----------
    model : GeneralizedMaxwell
        The approximating model (same μ0, η = 0, Maxwell elements sorted by τ).
    max_rel_err : float
        max over the check grid of |J_fit − J|/|J|, J the total compliance.
    max_rel_err_branch : float
        max over the check grid of |J_A,fit − J_A|/|J_A| (branch compliance).
    band : tuple of float
        (σ_min, σ_max), rad/s.
    n_requested : int
        The ``n`` asked for (the model may hold fewer elements).
    """

    model: GeneralizedMaxwell
    max_rel_err: float
    max_rel_err_branch: float
    band: tuple[float, float]
    n_requested: int

    def __iter__(self):
        return iter((self.model, self.max_rel_err))


def _check_band(band) -> tuple[float, float]:
    try:
        lo, hi = (float(v) for v in band)
    except (TypeError, ValueError):
        raise RheologyError(f"Andrade: band must be (sigma_min, sigma_max), got {show(band)}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo <= 0 or lo >= hi:
        raise RheologyError(f"Andrade: band must satisfy 0 < sigma_min < sigma_max, got {show(band)}")
    return lo, hi


def _log_grid(lo: float, hi: float, per_decade: int) -> np.ndarray:
    decades = math.log10(hi / lo)
    return np.logspace(math.log10(lo), math.log10(hi), max(int(math.ceil(per_decade * decades)) + 1, 21))


def _elements(x: np.ndarray, sigma: np.ndarray, sigma_ref: float) -> tuple[np.ndarray, np.ndarray]:
    """φ_k(σ) = z/(1+z) and dφ_k/dx_k = z/(1+z)², z = iσ τ_k, τ_k = e^{x_k}/σ_ref."""
    z = 1j * (sigma[:, None] / sigma_ref) * np.exp(x)
    phi = z / (1.0 + z)
    return phi, phi / (1.0 + z)


def _relative_errors(model, fit_mu0: GeneralizedMaxwell, sigma) -> tuple[float, float]:
    r_true = model.rigidity(sigma)
    r_fit = fit_mu0.rigidity(sigma)
    branch_true = replace(model, mu0=0.0).rigidity(sigma)
    branch_fit = replace(fit_mu0, mu0=0.0).rigidity(sigma)
    total = np.abs(1.0 / r_fit - 1.0 / r_true) * np.abs(r_true)
    branch = np.abs(1.0 / branch_fit - 1.0 / branch_true) * np.abs(branch_true)
    return float(total.max()), float(branch.max())


def fit_andrade(model, band, *, n: int = 12, rtol: float | None = None) -> AndradeApproximation:
    """Fit ``n`` Maxwell elements to the branch of an :class:`Andrade` model over ``band``.

    Parameters
    ----------
    model : Andrade
        The model to approximate.
    band : (float, float)
        (σ_min, σ_max) in rad/s, 0 < σ_min < σ_max.
    n : int
        Maximum number of Maxwell elements (>= 1).
    rtol : float, optional
        If given, raise :class:`ConvergenceError` when ``max_rel_err > rtol``.

    Returns
    -------
    AndradeApproximation
        Unpackable as ``(GeneralizedMaxwell, max_rel_err)``.
    """
    lo, hi = _check_band(band)
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise RheologyError(f"Andrade: n must be an integer >= 1, got {show(n)}")
    approx = _fit_cached(model, lo, hi, int(n))
    if rtol is not None and not approx.max_rel_err <= rtol:
        raise ConvergenceError(
            f"Andrade: rational_approximation with n={n} reached "
            f"max_rel_err={approx.max_rel_err:.3g} > rtol={show(rtol)}"
        )
    return approx


def fit_cache_info():
    """``functools`` cache statistics of the Andrade fits (``misses`` = fits made)."""
    return _fit_cached.cache_info()


@functools.lru_cache(maxsize=64)
def _fit_cached(model, lo: float, hi: float, n: int) -> AndradeApproximation:
    """:func:`_fit`, once per (frozen, hashable) Andrade model, band and n, with few BLAS threads."""
    import scipy.optimize  # noqa: F401 -- loaded first: the BLAS limit acts on the libraries loaded

    with blas_threads(2 * n):  # Jacobians ~10^3 x 2n: small
        return _fit(model, lo, hi, n)


def _fit(model, lo: float, hi: float, n: int) -> AndradeApproximation:
    """One fit per (frozen, hashable) Andrade model, band and n: the fit is deterministic and costs
    ~600 SVDs, and ``libration_model`` asks for it on every call (``eig`` of an Andrade rheology,
    every point of a sweep, every calibration step).  One BLAS thread: the refinement factorises
    small Jacobians (~10^3 x 2n) hundreds of times; multithreaded BLAS only adds synchronisation,
    and on a loaded 2-core machine it made `freqlib eig earth --rheology andrade.toml` take 60-100 s
    instead of 5 s (measured); one thread gives the same fit."""
    problem = _Problem(model, lo, hi, n)
    v = problem.initial_guess()
    check = _log_grid(lo, hi, CHECK_POINTS_PER_DECADE)
    best = None
    for _ in range(LAWSON_ITERATIONS + 1):
        from scipy.optimize import least_squares  # lazy: scipy.optimize costs ~0.15 s to import

        result = least_squares(
            problem.residual,
            v,
            jac=problem.jacobian,
            bounds=problem.bounds,
            method="trf",
            xtol=1e-12,
            ftol=1e-12,
            gtol=1e-12,
            max_nfev=100,
        )
        if not np.all(np.isfinite(result.x)):
            raise ConvergenceError("Andrade: rational_approximation refinement diverged")
        v = result.x
        candidate = problem.to_model(v)
        errors = _relative_errors(model, candidate, check)
        if best is None or errors[1] < best[1][1]:
            best = (candidate, errors)
        problem.reweight(v)
    assert best is not None  # the loop runs at least once
    fit, (total, branch) = best
    return AndradeApproximation(fit, total, branch, (lo, hi), n)


class _Problem:
    """Weighted least-squares problem in v = (log(τ_k σ_ref), log(G_k/μ1))."""

    def __init__(self, model, lo: float, hi: float, n: int):
        self.model, self.lo, self.hi, self.n = model, lo, hi, n
        self.sigma_ref = math.sqrt(lo * hi)
        self.sigma = _log_grid(lo, hi, FIT_POINTS_PER_DECADE)
        self.target = replace(model, mu0=0.0).rigidity(self.sigma)
        self.weight = 1.0 / np.abs(self.target)
        self.lawson = np.ones(self.sigma.size)
        self.scale = model.mu1
        # τ may leave the band by _BOUND_MARGIN, and reach the model's own time
        # τ_M (needed for the viscous behaviour of bands far below 1/τ_M).
        x_lo = math.log(self.sigma_ref * min(1.0 / hi, model.maxwell_time) / _BOUND_MARGIN)
        x_hi = math.log(self.sigma_ref * max(1.0 / lo, model.maxwell_time) * _BOUND_MARGIN)
        self.bounds = (np.r_[np.full(n, x_lo), np.full(n, -60.0)], np.r_[np.full(n, x_hi), np.full(n, 60.0)])

    def initial_guess(self) -> np.ndarray:
        """Log-spaced τ_k and non-negative least-squares moduli (zeros reset to 1e-3 max)."""
        lo, hi, ref = self.lo, self.hi, self.sigma_ref
        x = np.linspace(math.log(ref / (_START_MARGIN * hi)), math.log(_START_MARGIN * ref / lo), self.n)
        a = _elements(x, self.sigma, ref)[0] * self.weight[:, None]
        rhs = self.target * self.weight
        from scipy.optimize import lsq_linear

        g = lsq_linear(
            np.vstack([a.real, a.imag]), np.concatenate([rhs.real, rhs.imag]), bounds=(0.0, np.inf), method="bvls"
        ).x
        if not np.any(g > 0):
            raise ConvergenceError("Andrade: rational_approximation found no positive Maxwell modulus")
        g = np.where(g > 0, g, 1e-3 * g.max()) / self.scale
        # tiny bvls moduli can fall below the bound on log g: clip both halves into the bounds
        return np.clip(np.concatenate([x, np.log(g)]), self.bounds[0], self.bounds[1])

    def _errors(self, v) -> np.ndarray:
        phi = _elements(v[: self.n], self.sigma, self.sigma_ref)[0]
        return ((phi @ np.exp(v[self.n :])) * self.scale - self.target) * self.weight

    def residual(self, v) -> np.ndarray:
        e = self._errors(v) * self.lawson
        return np.concatenate([e.real, e.imag])

    def jacobian(self, v) -> np.ndarray:
        g = np.exp(v[self.n :])
        phi, dphi = _elements(v[: self.n], self.sigma, self.sigma_ref)
        w = (self.scale * self.weight * self.lawson)[:, None]
        jac = np.hstack([dphi * g * w, phi * g * w])
        return np.vstack([jac.real, jac.imag])

    def reweight(self, v) -> None:
        """Lawson step towards the minimax fit: w ← w·sqrt(max(|e|/max|e|, 1e-6)), renormalised."""
        e = np.abs(self._errors(v))
        self.lawson = self.lawson * np.sqrt(np.maximum(e / e.max(), 1e-6))
        self.lawson /= np.sqrt(np.mean(self.lawson**2))

    def to_model(self, v) -> GeneralizedMaxwell:
        """Elements sorted by τ; moduli below 1e-12 of the largest are dropped."""
        tau = np.exp(v[: self.n]) / self.sigma_ref
        mu = np.exp(v[self.n :]) * self.scale
        order = np.argsort(tau)
        tau, mu = tau[order], mu[order]
        keep = mu >= 1e-12 * mu.max()
        return GeneralizedMaxwell(self.model.mu0, 0.0, tuple(mu[keep]), tuple(mu[keep] * tau[keep]))
