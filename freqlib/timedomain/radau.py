"""An implicit Runge-Kutta integrator for the stiff libration equations: Radau IIA collocation.

Why this method (docs/timedomain.md, "The method"):

* the rheology relaxes within τω ≈ 0.02 of a rotation (Kelvin-Voigt of the Moon; an Andrade
  approximation has relaxation rates up to 10³ ω) while the modes live for centuries: an L-stable
  method removes the step-size limit of the relaxation; Radau IIA with s stages is L-stable,
  stiffly accurate and of order 2s - 1 (s = 5: order 9);
* all s stages are evaluated in one vectorised call of the right-hand side, and the simplified
  Newton iteration uses one Jacobian for many steps: the equations are written relative to the
  guiding frame, where the Jacobian is nearly constant (it is the linear model's at the guiding
  motion), so the iteration converges in 1-3 sweeps with steps of ~1/20 of a rotation;
* the local error is estimated by step doubling (one step of H against two of H/2, the latter
  kept), an estimate of the method's own order 2s - 1 -- the embedded formulas of Radau codes have
  order s and would force steps several times smaller at tolerances of 1e-10;
* output times are hit exactly (no interpolation: the internal stages are only of order s).

Reference: E. Hairer & G. Wanner, Solving Ordinary Differential Equations II (2nd ed., 1996),
Section IV.5 (collocation, Radau IIA), IV.8 (simplified Newton iterations, their stopping rule).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from functools import partial

import numpy as np

from freqlib.foundation.errors import ConvergenceError, ParameterError, show
from freqlib.foundation.threads import with_blas_threads

# ---------------------------------------------------------------- the constants and their reasons
#: Newton sweeps per stage solve: with the nearly constant Jacobian of the guiding frame 1-3 sweeps
#: converge; 8 without convergence means the step is too long (RADAU5 of Hairer & Wanner: 7).
NEWTON_MAX_SWEEPS = 8
#: Contraction rate θ = ‖Δz_k‖ / ‖Δz_{k-1}‖ at which the iteration is declared divergent: beyond 0.9
#: it would need many sweeps to gain one digit (Hairer & Wanner IV.8).
NEWTON_DIVERGENT_RATE = 0.9
#: Stopping rule θ/(1-θ)·‖Δz‖ ≤ κ (error-weighted norm, 1 = the tolerance): κ = 0.03, inside the
#: range 0.01-0.1 recommended by Hairer & Wanner IV.8 -- the iteration error stays well
#: below the local error it is compared with.
NEWTON_STOP = 0.03
#: First sweep (no rate known yet): stop when the correction is already 1e-3 of the tolerance.
NEWTON_FIRST_SWEEP_STOP = 1e-3
#: A contraction rate above this in an accepted step asks for a fresh Jacobian before the next one.
JACOBIAN_REFRESH_RATE = 0.3
#: Relative increment of the forward-difference Jacobian: ~sqrt(ε) of each state's natural scale.
JACOBIAN_INCREMENT = 1e-7
#: A factorisation I - hA⊗J serves for a step within 0.1% of its h (the mismatch only changes the
#: Newton contraction, not the converged stages); at most this many are kept for one Jacobian.
FACTOR_REUSE_REL = 1e-3
FACTOR_CACHE_SIZE = 4
#: First step (nondimensional time: rotations × 2π): ~1/20 of a rotation, where the guiding-frame
#: equations are resolved (module docstring).
FIRST_STEP = 0.05
#: Step-size collapse: below 1e-9 of the span (or of one time unit) the integration is abandoned.
MIN_STEP_REL = 1e-9
#: Step control: the new step is SAFETY·err^(-1/(p+1)) times the old, limited to [SHRINK_MAX,
#: GROW_MAX] (Hairer, Nørsett & Wanner, Solving ODE I, Section II.4; the usual factors 0.9, 0.2, 3).
SAFETY = 0.9
SHRINK_MAX = 0.2
GROW_MAX = 3.0
#: An error estimate below this is treated as this (a step whose error vanishes grows by GROW_MAX).
ERROR_FLOOR = 1e-10
#: A step that would grow by less than 30% is kept as it is, and with it its factorisations.
KEEP_STEP_BAND = 1.3


def radau_coefficients(s: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodes c (c_s = 1) and matrix A of the s-stage Radau IIA method (Hairer & Wanner IV.5)."""
    if s < 1:
        raise ParameterError(f"stages must be >= 1, got {show(s)}")
    from numpy.polynomial import legendre as L

    # c: zeros of P_s(2c - 1) - P_{s-1}(2c - 1)
    coef = np.zeros(s + 1)
    coef[s], coef[s - 1] = 1.0, -1.0
    x = np.sort(np.real(L.legroots(coef)))
    c = 0.5 * (x + 1.0)
    c[-1] = 1.0
    # A_ij = ∫_0^{c_i} l_j(τ) dτ with l_j the Lagrange polynomials on c
    a = np.zeros((s, s))
    for j in range(s):
        others = np.delete(c, j)
        p = np.poly(others) / np.prod(c[j] - others)
        pi = np.polyint(p)
        a[:, j] = np.polyval(pi, c) - np.polyval(pi, 0.0)
    return c, a


@dataclass
class SolverStats:
    """What the integrator did (``to_dict`` for JSON)."""

    method: str = "Radau IIA"
    stages: int = 5
    order: int = 9
    steps: int = 0  #: accepted macro steps (each: one step of H and two of H/2)
    rejected: int = 0  #: rejected macro steps (error estimate)
    newton_failures: int = 0  #: macro steps retried because the Newton iteration diverged
    newton_iterations: int = 0
    rhs_calls: int = 0  #: vectorised calls of the right-hand side
    rhs_states: int = 0  #: states evaluated in them
    jacobians: int = 0
    factorizations: int = 0
    h_min: float = math.inf  #: smallest accepted macro step (s)
    h_max: float = 0.0
    wall_time_s: float = 0.0
    rtol: float = 0.0
    atol: float = 0.0

    def to_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass
class Solution:
    t: np.ndarray  #: output times (nondimensional)
    y: np.ndarray  #: states at t, (len(t), n)
    stats: SolverStats = field(default_factory=SolverStats)


class _Newton:
    """Factorised simplified-Newton matrix I - h A ⊗ J for one h."""

    def __init__(self, a, jac, h):
        from scipy.linalg import lu_factor

        s, n = a.shape[0], jac.shape[0]
        self.h = h
        self.lu = lu_factor(np.eye(s * n) - h * np.kron(a, jac), check_finite=False)

    def solve(self, r):
        from scipy.linalg import lu_solve

        return lu_solve(self.lu, r.reshape(-1), check_finite=False).reshape(r.shape)


class Radau:
    """Integrate dy/dτ = f(τ, y) with a vectorised f (module docstring).

    Parameters
    ----------
    fun : callable (tau (m,), y (m, n), data) -> (m, n)
    data_fun : callable tau (m,) -> data for ``fun`` (time-dependent quantities, computed once per step)
    scale : (n,) natural scale of each component: the error weight is atol·scale + rtol·|y|
    check : callable y -> None raising on a non-physical state (called after each step)
    """

    def __init__(self, fun, data_fun, *, scale, stages: int = 5, check=None, time_label=None):
        self.fun, self.data_fun = fun, data_fun
        self.scale = np.asarray(scale, dtype=float)
        self.c, self.a = radau_coefficients(stages)
        self.s = stages
        self.order = 2 * stages - 1
        self.check = check
        self.time_label = time_label or (lambda tau: f"{tau:.6g} (nondimensional)")

    def _f(self, tau, y, data, stats):
        stats.rhs_calls += 1
        stats.rhs_states += y.shape[0]
        return self.fun(tau, y, data)

    def jacobian(self, tau, y, stats):
        n = y.size
        d = JACOBIAN_INCREMENT * np.maximum(self.scale, np.abs(y))
        ys = np.vstack([y, y + np.diag(d)])
        data = self.data_fun(np.full(n + 1, tau))
        f = self._f(np.full(n + 1, tau), ys, data, stats)
        stats.jacobians += 1
        return ((f[1:] - f[0]) / d[:, None]).T

    def _extrapolated_guess(self, hn, *, zz, hh):
        """Starting stages for a step hn: the collocation polynomial of the last step (length hh,
        stages ``zz``) extrapolated, as z(c) relative to its end point."""
        nodes = np.concatenate([[0.0], self.c])
        return _lagrange(nodes, np.vstack([np.zeros(zz.shape[1]), zz]), 1.0 + (hn / hh) * self.c) - zz[-1]

    def step(self, tau, y, h, newton, weights, guess, stats):
        """One Radau IIA step; (y_new, stages Z, converged, theta)."""
        taus = tau + self.c * h
        data = self.data_fun(taus)
        z = guess.copy()
        prev = None
        theta = 0.0
        for _ in range(NEWTON_MAX_SWEEPS):
            f = self._f(taus, y + z, data, stats)
            g = z - h * (self.a @ f)
            dz = -newton.solve(g)
            z += dz
            stats.newton_iterations += 1
            norm = math.sqrt(np.mean((dz / weights) ** 2))
            if not math.isfinite(norm):
                return None, None, False, math.inf
            if prev is not None:
                theta = norm / prev if prev > 0 else 0.0
                if theta >= NEWTON_DIVERGENT_RATE:
                    return None, None, False, theta
                if theta / (1.0 - theta) * norm <= NEWTON_STOP:
                    return y + z[-1], z, True, theta
            elif norm <= NEWTON_FIRST_SWEEP_STOP:
                return y + z[-1], z, True, theta
            prev = norm
        return None, None, False, theta

    def macro_step(self, tau, y, hh, newton_for, weights, guess, stats):
        """One step of ``hh`` and two of ``hh/2`` from (tau, y) (step doubling, module docstring):
        ``(y_big, y_new, z2, theta)`` -- the long step's end, the two half steps' end, the stages of
        the second half step, the largest Newton contraction rate -- or None if an iteration failed.
        The half steps start from the long step's collocation polynomial."""
        g_big = np.zeros((self.s, y.size)) if guess is None else guess(hh)
        y_big, z_big, ok, th1 = self.step(tau, y, hh, newton_for(hh), weights, g_big, stats)
        if not ok:
            return None
        nodes = np.concatenate([[0.0], self.c])
        stages = np.vstack([np.zeros(y.size), z_big])
        g_half = _lagrange(nodes, stages, 0.5 * self.c)
        y_mid, _, ok, th2 = self.step(tau, y, 0.5 * hh, newton_for(0.5 * hh), weights, g_half, stats)
        if not ok:
            return None
        g2 = _lagrange(nodes, stages, 0.5 + 0.5 * self.c) - (y_mid - y)
        y_new, z2, ok, th3 = self.step(tau + 0.5 * hh, y_mid, 0.5 * hh, newton_for(0.5 * hh), weights, g2, stats)
        if not ok:
            return None
        return y_big, y_new, z2, max(th1, th2, th3)

    def error_norm(self, y, y_big, y_new, *, rtol, atol) -> float:
        """The local error of the kept (two half steps) solution by Richardson extrapolation: their
        difference to the long step divided by 2^p - 1 (p = 2s - 1), in the weighted RMS norm."""
        w = atol * self.scale + rtol * np.maximum(np.abs(y), np.abs(y_new))
        return math.sqrt(np.mean(((y_new - y_big) / w) ** 2)) / (2.0**self.order - 1.0)

    def step_factor(self, err: float) -> float:
        """The optimal ratio of the next step to this one for an error ``err`` (1 = the tolerance)."""
        return SAFETY * (1.0 / max(err, ERROR_FLOOR)) ** (1.0 / (self.order + 1))

    @staticmethod
    def next_step(h, hh, fac, max_step):
        """The step after an accepted step ``hh`` (the nominal step being ``h``): a step shortened to
        land on an output time does not let h grow; a small growth keeps h (and its factorisations)."""
        hnew = hh * min(GROW_MAX, max(SHRINK_MAX, fac))
        if hh < h * (1.0 - 1e-12):  # shortened to land on an output time
            if fac < 1.0:
                h = min(h, hnew)
        elif not 1.0 <= hnew / h <= KEEP_STEP_BAND:
            h = hnew
        return min(h, max_step)

    @with_blas_threads(lambda self, tau0, tau1, y0, **_: self.s * np.size(y0))  # stage system size
    def integrate(
        self,
        tau0,
        tau1,
        y0,
        *,
        rtol,
        atol,
        t_eval=None,
        h0=None,
        max_step=None,
        progress=None,
        progress_units: int = 100,
    ):
        """Integrate from ``tau0`` to ``tau1`` from ``y0``: the states at ``t_eval`` (hit exactly) or
        at every accepted step; ``progress(k)`` is called with the units done (of ``progress_units``)."""
        if not (rtol > 0 and atol > 0):
            raise ParameterError(f"rtol and atol must be > 0, got {show(rtol)}, {show(atol)}")
        stats = SolverStats(stages=self.s, order=self.order, rtol=rtol, atol=atol)
        start = time.perf_counter()
        y = np.array(y0, dtype=float)
        if not np.all(np.isfinite(y)):
            raise ParameterError("the initial state is not finite")
        out = _Output(tau0, y, t_eval)
        tau = tau0
        span = tau1 - tau0
        max_step = span if max_step is None else max_step
        h = min(h0 if h0 is not None else FIRST_STEP, max_step, span)
        h_min = MIN_STEP_REL * max(1.0, abs(span))
        newton_for = _Factorisations(self.a, self.jacobian(tau, y, stats), stats)
        guess = None
        done_units = 0
        refresh = False
        while tau < tau1 - 1e-14 * abs(tau1):
            target = out.target(tau1)
            hh = min(h, target - tau)
            last_to_target = hh >= target - tau - 1e-12 * max(1.0, abs(target))
            if last_to_target:
                hh = target - tau
            if refresh:
                newton_for.refresh(self.jacobian(tau, y, stats))
                refresh = False
            weights = atol * self.scale + rtol * np.abs(y)
            taken = self.macro_step(tau, y, hh, newton_for, weights, guess, stats)
            if taken is None:
                stats.newton_failures += 1
                refresh = True
                guess = None
                h = 0.5 * hh
                if h < h_min:
                    raise ConvergenceError(
                        f"step-size collapse at t = {self.time_label(tau)}: the Newton iteration "
                        f"does not converge even with a step of {self.time_label(h)} (a singular "
                        "state or forcing?)"
                    )
                continue
            y_big, y_new, z2, theta = taken
            err = self.error_norm(y, y_big, y_new, rtol=rtol, atol=atol)
            fac = self.step_factor(err)
            if err > 1.0:
                stats.rejected += 1
                h = hh * max(SHRINK_MAX, fac)
                guess = None
                if h < h_min:
                    raise ConvergenceError(
                        f"step-size collapse at t = {self.time_label(tau)}: the error estimate stays "
                        f"above the tolerance with a step of {self.time_label(h)} (rtol {rtol:g} "
                        "too small, or a singular forcing?)"
                    )
                continue
            # accepted
            if self.check is not None:
                self.check(y_new, tau + hh)
            tau, y = tau + hh, y_new
            stats.steps += 1
            if theta > JACOBIAN_REFRESH_RATE:
                refresh = True
            h = self.next_step(h, hh, fac, max_step)
            guess = partial(self._extrapolated_guess, zz=z2, hh=0.5 * hh)
            out.record(tau, y, last_to_target)
            stats.h_min = min(stats.h_min, hh)
            stats.h_max = max(stats.h_max, hh)
            if progress is not None:
                u = int(progress_units * (tau - tau0) / span)
                if u > done_units:
                    progress(u - done_units)
                    done_units = u
        stats.wall_time_s = time.perf_counter() - start
        return Solution(np.array(out.ts), np.array(out.ys), stats)


class _Factorisations:
    """The simplified-Newton matrices I - h A ⊗ J of the current Jacobian J, by step size h."""

    def __init__(self, a, jac, stats):
        self.a, self.jac, self.stats = a, jac, stats
        self.cache: dict[float, _Newton] = {}

    def refresh(self, jac) -> None:
        """A new Jacobian: the factorisations of the old one are dropped."""
        self.jac = jac
        self.cache.clear()

    def __call__(self, hh) -> _Newton:
        for hk, nw in self.cache.items():
            if abs(hk - hh) <= FACTOR_REUSE_REL * hh:
                return nw
        if len(self.cache) > FACTOR_CACHE_SIZE:
            self.cache.clear()
        self.cache[hh] = _Newton(self.a, self.jac, hh)
        self.stats.factorizations += 1
        return self.cache[hh]


class _Output:
    """The states kept: at every accepted step (``t_eval`` None) or at the output times ``t_eval``
    (those at or before the start get the initial state)."""

    def __init__(self, tau0, y, t_eval):
        self.times = np.asarray(t_eval if t_eval is not None else [], dtype=float)
        self.keep_all = t_eval is None
        self.i = 0
        self.ts: list = [tau0] if self.keep_all else []
        self.ys: list = [y.copy()] if self.keep_all else []
        if not self.keep_all:
            while self.i < self.times.size and self.times[self.i] <= tau0:
                self.ts.append(tau0)
                self.ys.append(y.copy())
                self.i += 1

    def target(self, tau1):
        """Where the next step must end at the latest: the next output time, else ``tau1``."""
        return self.times[self.i] if (not self.keep_all and self.i < self.times.size) else tau1

    def record(self, tau, y, landed: bool) -> None:
        if self.keep_all:
            self.ts.append(tau)
            self.ys.append(y.copy())
        elif landed and self.i < self.times.size:
            self.ts.append(tau)
            self.ys.append(y.copy())
            self.i += 1


def _lagrange(x, v, xn):
    """Values at xn of the polynomial through (x_k, v_k) (v: (m, n)), by barycentric weights."""
    x = np.asarray(x, dtype=float)
    w = np.array([1.0 / np.prod(x[j] - np.delete(x, j)) for j in range(x.size)])
    out = np.empty((len(xn), v.shape[1]))
    for i, t in enumerate(xn):
        d = t - x
        hit = np.nonzero(d == 0.0)[0]
        if hit.size:
            out[i] = v[hit[0]]
            continue
        k = w / d
        out[i] = k @ v / k.sum()
    return out
