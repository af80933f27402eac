"""Floquet analysis of the periodic libration equations (:mod:`freqlib.parametric.system`).

For x' = A(u(t)) x with u of period T (time in units of 1/ω), the monodromy matrix Φ(T) is
computed by the fourth-order Magnus integrator with two Gauss nodes per step,

    Ω_k = (h/2)(A(t_k1) + A(t_k2)) + (√3/12) h² [A(t_k2), A(t_k1)],    Φ = exp(Ω_N) ⋯ exp(Ω_1),

which treats the constant part A0 exactly inside every step (the stiff rheological relaxation,
~46 ω for the Moon, needs no small step) and is vectorised over a batch (the ε axis of a map,
the χ axis of a tongue search).  Higher-order Magnus schemes were tried and rejected: their
nested commutators with the stiff A0 diverge at the step sizes that matter here.

The multipliers μ are the eigenvalues of Φ, the Floquet exponents ζ = log(μ)/T (rad/s in SI),
defined modulo 2πi/T.  Each exponent is continued from an eigenvalue λ of the constant-coefficient
model (ε → 0: Φ = e^{A0 T}, μ = e^{λT}) by following the multipliers along the pump's amplitude
s ε, s: 0 -> 1 (optimal assignment, step halved where a match is ambiguous between labels), the
branch of the logarithm chosen nearest to the previous step's exponent -- so every exponent
carries the label of the mode it continues from (:func:`freqlib.freemodes.modes`).  Multipliers below
``RESOLUTION`` x ||Φ|| (a mode that decays by more than ~1e8 in one period: the rheological
relaxation) cannot be computed from Φ in double precision; their exponents are reported as None.

The number of steps is chosen by doubling until the Richardson estimate of the exponents' error,
|μ_2N - μ_N|/(15 |μ| T), is below ``tol`` (units of ω) -- for every resolved exponent, or, for a
stability map, for the largest growth rate only (far fewer steps: the fast polar modes' phases
need not be resolved for the largest modulus to be).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TypedDict

import numpy as np

from freqlib.foundation.errors import ConvergenceError, ParameterError, show
from freqlib.foundation.results import Result
from freqlib.foundation.threads import blas_threads
from freqlib.freemodes.classify import linear_sum_assignment
from freqlib.linear.model import LibrationModel, require_model
from freqlib.parametric.system import (
    PeriodicSystem,
    Pump,
    invariant_blocks,
    is_trivial,
    periodic_system,
    pump_of,
)

_GAUSS = (0.5 - math.sqrt(3.0) / 6.0, 0.5 + math.sqrt(3.0) / 6.0)
_SQ = math.sqrt(3.0) / 12.0
#: multipliers below this fraction of ||Φ|| are not resolved (module docstring)
RESOLUTION = 1e-8
#: default accuracy of the exponents (units of ω)
TOL = 1e-10


#: Padé [13/13] coefficients (Higham 2005, as scipy.linalg.expm)
_PADE13 = (
    64764752532480000.0,
    32382376266240000.0,
    7771770303897600.0,
    1187353796428800.0,
    129060195264000.0,
    10559470521600.0,
    670442572800.0,
    33522128640.0,
    1323241920.0,
    40840800.0,
    960960.0,
    16380.0,
    182.0,
    1.0,
)
_THETA13 = 5.371920351148152
#: below this size the vectorised numpy exponential is faster than scipy's per-matrix loop
_SMALL = 12


def expm(a: np.ndarray) -> np.ndarray:
    """exp of a stack of matrices (..., n, n): scipy.linalg.expm, or for n <= 12 the same scaling and
    squaring with the Padé [13/13] approximant (Higham 2005) vectorised over the stack, with one
    scaling for the whole stack (the largest 1-norm decides)."""
    n = a.shape[-1]
    if n > _SMALL:
        import scipy.linalg  # lazy: scipy.linalg costs ~0.15 s at import freqlib

        return scipy.linalg.expm(a)
    b = _PADE13
    nrm = float(np.max(np.sum(np.abs(a), axis=-2))) if a.size else 0.0
    s = max(0, int(math.ceil(math.log2(nrm / _THETA13)))) if nrm > 0 else 0
    x = a / 2.0**s
    eye = np.eye(n)
    x2 = x @ x
    x4 = x2 @ x2
    x6 = x4 @ x2
    u = x @ (x6 @ (b[13] * x6 + b[11] * x4 + b[9] * x2) + b[7] * x6 + b[5] * x4 + b[3] * x2 + b[1] * eye)
    v = x6 @ (b[12] * x6 + b[10] * x4 + b[8] * x2) + b[6] * x6 + b[4] * x4 + b[2] * x2 + b[0] * eye
    r = np.linalg.solve(v - u, v + u)
    for _ in range(s):
        r = r @ r
    return r


def propagate(amat, periods, steps: int, *, chunk: int = 32) -> np.ndarray:
    """Φ(T) by the Magnus integrator (module docstring), batched.

    ``amat(s)`` returns the matrices (m, *batch, n, n) at the fractions ``s`` (m,) of the period,
    ``periods`` the periods (broadcastable to the batch) or a scalar, nondimensional.  The matrices
    and exponentials of ``chunk`` steps are computed at once.
    """
    h = np.asarray(periods, dtype=float) / steps
    hh = h[..., None, None]
    phi = None
    for k0 in range(0, steps, chunk):
        ks = np.arange(k0, min(k0 + chunk, steps))
        a = amat(np.concatenate([(ks + _GAUSS[0]) / steps, (ks + _GAUSS[1]) / steps]))
        a1, a2 = a[: ks.size], a[ks.size :]
        om = 0.5 * hh * (a1 + a2) + _SQ * hh * hh * (a2 @ a1 - a1 @ a2)
        with blas_threads(om.shape[-1]):  # small matrices: one BLAS thread (freqlib.foundation.threads)
            e = expm(om)
            for i in range(ks.size):
                phi = e[i] if phi is None else e[i] @ phi
    if phi is None:
        raise ParameterError(f"steps must be >= 1, got {steps!r}")
    return phi


def pump_matrices(system: PeriodicSystem, pump: Pump, scale=1.0):
    """``amat(s)`` for :func:`propagate`: A(scale · u(s T)), ``scale`` a scalar or a batch (b,)."""
    period = 2.0 * math.pi * system.omega / pump.chi
    scale = np.asarray(scale, dtype=float)

    def amat(s):
        u = pump.u(np.asarray(s) * period, system.omega)  # (m, 6)
        return system.matrices(u[:, None, :] * scale[:, None] if scale.ndim else scale * u)

    return amat


def monodromy(system: PeriodicSystem, pump: Pump, *, steps: int, scale=1.0) -> np.ndarray:
    """Φ(T) of ``system`` under ``pump`` (amplitudes times ``scale``, a scalar or a batch)."""
    return propagate(pump_matrices(system, pump, scale), 2.0 * math.pi * system.omega / pump.chi, steps)


def _multipliers(phi):
    return np.linalg.eigvals(phi).astype(complex)


def _resolved(mu, phi):
    return np.abs(mu) > RESOLUTION * max(np.linalg.norm(phi, 2), 1e-300)


def _match_error(mu_a, mu_b, period):
    """Largest |μ_a - μ_b|/(|μ_b| T) over optimally matched resolved multipliers."""
    if mu_a.size == 0:
        return 0.0
    rows, cols = linear_sum_assignment(np.abs(mu_a[:, None] - mu_b[None, :]))
    return float(np.max(np.abs(mu_a[rows] - mu_b[cols]) / np.abs(mu_b[cols]))) / period


def log_radius(phi) -> np.ndarray:
    """log of the largest multiplier of each Φ of a stack (..., n, n), at least log(RESOLUTION ||Φ||)
    (below that nothing is resolved) and log of the smallest normal double (Φ underflowed to 0)."""
    top = np.max(np.abs(np.linalg.eigvals(phi)), axis=-1)
    floor = RESOLUTION * np.linalg.norm(phi, 2, axis=(-2, -1))
    return np.log(np.maximum(np.maximum(top, floor), np.finfo(float).tiny))


def choose_steps(
    system: PeriodicSystem,
    pump: Pump,
    *,
    tol: float = TOL,
    scale=1.0,
    start: int | None = None,
    max_steps: int = 1 << 16,
    measure: str = "all",
) -> tuple[int, float]:
    """The number of Magnus steps for exponents accurate to ``tol`` (units of ω) and the estimate.

    Doubling from ``start`` (default: 8 steps per period of the highest harmonic, at least 16) until
    the Richardson estimate (module docstring) is below ``tol`` for every batch member -- of every
    resolved exponent (``measure="all"``), or of the largest growth rate only (``"radius"``, all
    that a stability map reports).
    """
    period = 2.0 * math.pi * system.omega / pump.chi
    n = start or max(16, 8 * max(pump.orders))
    prev = monodromy(system, pump, steps=n, scale=scale)
    while True:
        cur = monodromy(system, pump, steps=2 * n, scale=scale)
        err = 0.0
        if measure == "radius":
            err = float(np.max(np.abs(log_radius(cur) - log_radius(prev)))) / period / 15.0
        for p0, p1 in zip(np.reshape(prev, (-1,) + prev.shape[-2:]), np.reshape(cur, (-1,) + cur.shape[-2:])):
            if measure == "radius":
                break
            m0, m1 = _multipliers(p0), _multipliers(p1)
            m0, m1 = m0[_resolved(m0, p0)], m1[_resolved(m1, p1)]
            if m0.size != m1.size:
                err = np.inf
                break
            err = max(err, _match_error(m1, m0, period) / 15.0)
        if err <= tol:
            return 2 * n, err
        n *= 2
        if 2 * n > max_steps:
            raise ConvergenceError(
                f"Floquet: exponents not converged to {tol:g} omega with {n} steps "
                f"(estimate {err:.2e}); the pump is too fast or too strong"
            )
        prev = cur


class FloquetExponentDict(TypedDict):
    name: str
    model_eigenvalue: complex
    exponent: complex | None
    multiplier: complex


class FloquetResultDict(TypedDict):
    body: str
    pump: str
    chi_rad_per_s: float
    period_s: float
    steps: int
    error_estimate_per_s: float
    growth_rate_per_s: float
    exponents: list[FloquetExponentDict]
    warnings: list[str]


@dataclass(frozen=True)
class FloquetExponent(Result):
    """One Floquet exponent, continued from an eigenvalue of the constant-coefficient model."""

    json_type = FloquetExponentDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)

    name: str  #: label of the mode it continues from (freqlib.freemodes.modes)
    model_eigenvalue: complex  #: λ of the constant-coefficient model (rad/s)
    exponent: complex | None  #: ζ (rad/s), branch continued from λ; None if not resolved
    multiplier: complex  #: μ = e^{ζT} (unresolved: e^{λT} of the constant model)

    @property
    def growth_rate(self) -> float | None:
        """Re ζ (s^-1)."""
        return None if self.exponent is None else self.exponent.real


@dataclass(frozen=True, eq=False)
class FloquetResult(Result):
    """Floquet multipliers and exponents of a model under a pump (see :func:`floquet`)."""

    json_type = FloquetResultDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)

    body: str
    pump: Pump
    period: float  #: T (s)
    steps: int  #: Magnus steps per period
    error_estimate: float  #: Richardson estimate of the exponents' error (rad/s)
    exponents: tuple[FloquetExponent, ...]
    monodromy: tuple[np.ndarray, ...] = field(repr=False)  #: Φ(T) of each invariant block
    blocks: tuple[tuple[str, ...], ...] = ()  #: the state names of each block
    warnings: tuple[str, ...] = ()

    @property
    def growth_rate(self) -> float:
        """The largest Re ζ over the resolved exponents (s^-1); trivial zero modes excluded."""
        vals = [e.exponent.real for e in self.exponents if e.exponent is not None and e.name != "trivial"]
        return max(vals) if vals else -math.inf

    def by_name(self, name: str) -> list[FloquetExponent]:
        return [e for e in self.exponents if e.name == name]

    def representative(self, name: str) -> FloquetExponent | None:
        """The member continued from the model's representative (Im λ > 0, or the real mode)."""
        from freqlib.freemodes.modes import representative_member

        return representative_member(self.by_name(name), lambda e: e.model_eigenvalue.imag)

    def to_dict(self) -> dict:
        def c(z):
            return None if z is None else {"re": z.real, "im": z.imag}

        return {
            "body": self.body,
            "pump": self.pump.name,
            "chi_rad_per_s": self.pump.chi,
            "period_s": self.period,
            "steps": self.steps,
            "error_estimate_per_s": self.error_estimate,
            "growth_rate_per_s": self.growth_rate,
            "exponents": [
                {
                    "name": e.name,
                    "model_eigenvalue": c(e.model_eigenvalue),
                    "exponent": c(e.exponent),
                    "multiplier": c(e.multiplier),
                }
                for e in self.exponents
            ],
            "warnings": list(self.warnings),
        }


def _labels_for(block_lam: np.ndarray, model_lam: np.ndarray, model_names) -> list[str]:
    """Labels of a block's eigenvalues: the model's modes matched by optimal assignment (one each)."""
    rows, cols = linear_sum_assignment(np.abs(block_lam[:, None] - model_lam[None, :]))
    out = [""] * block_lam.size
    for r, cidx in zip(rows, cols):
        out[r] = model_names[cidx]
    return out


def _continue(system, pump, steps, lam, labels, period, max_halvings=10):
    """Exponents continued from ``lam`` along s: 0 -> 1 (module docstring).

    Returns (ζ, μ, resolved, warning or None, Φ at s = 1), nondimensional.
    """
    lam = np.asarray(lam, dtype=complex)
    res0 = np.abs(np.exp(lam * period)) > RESOLUTION
    zeta, mu = lam.copy(), np.exp(lam * period)
    track = np.nonzero(res0)[0]
    s_prev, targets, warn = 0.0, [1.0], None
    halvings = 0
    phi = None
    while targets:
        s = targets[0]
        phi = monodromy(system, pump, steps=steps, scale=s)
        new = _multipliers(phi)
        cost = np.abs(mu[track][:, None] - new[None, :])
        rows, cols = linear_sum_assignment(cost)
        amb = False
        for r, cidx in zip(rows, cols):
            others = [k for k in range(rows.size) if labels[track[rows[k]]] != labels[track[r]]]
            rival = np.min(np.abs(mu[track[r]] - new[[cols[k] for k in others]])) if others else np.inf
            if cost[r, cidx] > 0.3 * rival:
                amb = True
        if amb and halvings < max_halvings:
            targets.insert(0, 0.5 * (s_prev + s))
            halvings += 1
            continue
        if amb and warn is None:
            warn = f"exponent continuation ambiguous at s = {s:.3g} of the pump amplitude (modes strongly mixed)"
        for r, cidx in zip(rows, cols):
            i = track[r]
            z = np.log(new[cidx]) / period
            k = np.round((zeta[i].imag - z.imag) * period / (2 * math.pi))
            zeta[i] = z + 2j * math.pi * k / period
            mu[i] = new[cidx]
        s_prev, halvings = s, 0
        targets.pop(0)
    ok = np.zeros(lam.size, dtype=bool)
    ok[track] = True
    return np.where(ok, zeta, np.nan), mu, ok, warn, phi


def floquet(
    model: LibrationModel,
    pump: Pump | str,
    *,
    chi: float | None = None,
    eps: float | None = None,
    deformation_torque: bool = False,
    tol: float = TOL,
    modes=None,
) -> FloquetResult:
    """Floquet multipliers and exponents of ``model`` under ``pump`` (module docstring).

    ``pump``: a :class:`~freqlib.parametric.system.Pump`, ``"orbit"`` (the body's own orbit,
    :func:`~freqlib.parametric.system.orbital_pump`) or a component name (``"c22"``, ...: one
    harmonic of amplitude ``eps`` (units of ω²) at ``chi`` (rad/s), both then required), as
    :func:`~freqlib.parametric.system.pump_of` reads it.

    Every invariant block of the pumped system (:func:`freqlib.parametric.system.invariant_blocks`) is
    integrated on its own; each exponent is labelled by the mode of the constant-coefficient model it
    continues from.  ``modes``: a precomputed :func:`freqlib.freemodes.modes` of ``model`` (optional).
    """
    from freqlib.freemodes.modes import modes as compute_modes

    require_model(model)
    pump = pump_of(model, pump, chi=chi, eps=eps)
    if not (np.isfinite(tol) and tol > 0):
        raise ParameterError(f"tol must be > 0, got {show(tol)}")
    ms = modes if modes is not None else compute_modes(model)
    w = model.omega
    model_lam = np.array([m.eigenvalue / w for m in ms.all])
    model_names = [m.name for m in ms.all]
    system = periodic_system(model, deformation_torque=deformation_torque)
    period = 2.0 * math.pi * w / pump.chi
    exps, phis, names, warnings = [], [], [], []
    steps_all, err_all = 0, 0.0
    for block in invariant_blocks(system, pump.components()):
        sub = system.restrict(block)
        names.append(sub.state_names)
        lam = np.linalg.eigvals(sub.a0).astype(complex)
        labels = _labels_for(lam, model_lam, model_names)
        if is_trivial(sub):
            steps, err = 1, 0.0
            zeta, mu, ok, warn = np.zeros(1, complex), np.ones(1, complex), np.ones(1, bool), None
            phi = np.eye(1)
        else:
            steps, err = choose_steps(sub, pump, tol=tol)
            zeta, mu, ok, warn, phi = _continue(sub, pump, steps, lam, labels, period)
        if warn:
            warnings.append(warn)
        steps_all, err_all = max(steps_all, steps), max(err_all, err)
        phis.append(phi)
        for i in range(lam.size):
            exps.append(
                FloquetExponent(labels[i], complex(lam[i] * w), complex(zeta[i] * w) if ok[i] else None, complex(mu[i]))
            )
    exps.sort(key=lambda e: (e.name, -e.model_eigenvalue.imag, e.model_eigenvalue.real))
    return FloquetResult(
        model.body.name,
        pump,
        pump.period,
        steps_all,
        err_all * w,
        tuple(exps),
        tuple(phis),
        tuple(names),
        tuple(warnings),
    )
