"""Stability maps of the parametrically pumped librations: the largest Floquet growth rate on a grid.

Seed Section "Parametric Resonances: limitations of the forced libration model": with the term
[δJ_g, α̂_m] of eq Jprime2 kept, a pump of frequency χ makes the librations unstable in tongues
that start at χ = 2σ0/j, j = 1, 2, 3, ... (σ0 an eigenfrequency of the constant-coefficient
model) and that dissipation lifts from the ε = 0 axis, the more so for large j.

:func:`floquet_map` computes the largest Re ζ over the Floquet exponents (:mod:`freqlib.parametric.floquet`)
of the model pumped by ε cos(χt) Δ (one component of eq Stokes2 or of δJ_g) on a grid of χ and
either of ε or of a damping parameter (``damping=("eta_c_over_omega", values)``: the CMB friction
η_c/ω of eq etac; ``("eta_over_omega", values)``: the Kelvin-Voigt viscosity η/ω of eq def1d).
The trivial zero modes (footnote trivialroot) are left out: their multiplier is exactly 1.

Numerics: the model's invariant blocks are integrated separately (exact; for the c22 pump the
longitude and polar blocks of docs/linear-model.md); one Magnus integration per χ serves every ε
(or damping value) of the column as one batch; the step h is calibrated once at the grid's
corners (Richardson on the largest growth rate, :func:`freqlib.parametric.floquet.choose_steps`), block by
block, and gives each column its first ceil(T/h) steps; every column is then integrated with n/2
and n steps, n doubled until the Richardson estimate is below ``tol`` in every cell of it (inside a
tongue the growing mode needs more steps than the corners show).
Growth rates are accurate to ``tol`` (default 1e-10 ω): a cell with |growth| <= tol is neutral to
that accuracy (the plot draws it as stable).
The columns run on the engine (:func:`freqlib.foundation.engine.run_items`): a local Dask cluster of
``workers`` processes, ``scheduler=`` a cluster of one's own, or this process (``workers=1``, or by
default a map estimated to take less than a few seconds); each column is computed the same way
wherever it runs, so the map does not depend on it.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import NotRequired, TypedDict

import numpy as np

from freqlib.foundation.errors import ParameterError, check_interval, check_positive, show
from freqlib.foundation.results import Result
from freqlib.linear.model import LibrationModel, libration_model, require_model
from freqlib.parametric.floquet import TOL, choose_steps, log_radius, propagate, pump_matrices
from freqlib.parametric.system import (
    LONGITUDE_STATES,
    PeriodicSystem,
    Pump,
    eps_limit,
    harmonic_pump,
    invariant_blocks,
    is_trivial,
    periodic_system,
    pump_component,
    unit_pump_vector,
)

DAMPING_PARAMETERS = {
    "eta_c_over_omega": "CMB friction η_c/ω (eq etac, the Ekman-like number of Table parlist)",
    "eta_over_omega": "Kelvin-Voigt mantle viscosity η/ω (eq def1d)",
}
STATE_SETS = ("longitude", "polar")
#: steps per period beyond which a column is accepted with its error estimate (reported)
MAX_STEPS = 1 << 16


class TongueRootDict(TypedDict):
    name: str
    j: int
    sigma_rad_per_s: float
    chi_rad_per_s: float


class FloquetMapDict(TypedDict):
    """``to_dict()`` of a :class:`FloquetMap`: the grid's rows are keyed by ``y_name``, "eps" or
    one of :data:`DAMPING_PARAMETERS` (exactly one of the three keys is present)."""

    body: str
    pump: str
    states: str
    omega_rad_per_s: float
    chi_over_omega: list[float]
    eps: NotRequired[list[float]]
    eta_c_over_omega: NotRequired[list[float]]
    eta_over_omega: NotRequired[list[float]]
    eps_fixed: float | None
    growth_rate: list[list[float]]
    tongues: list[TongueRootDict]
    step_error_per_s: float
    tol_over_omega: float
    seconds: float


@dataclass(frozen=True, eq=False)
class FloquetMap(Result):
    """The largest Floquet growth rate on a grid (see :func:`floquet_map`)."""

    body: str
    pump: str
    omega: float  #: ω (rad/s)
    chi: np.ndarray  #: χ (rad/s), NCHI
    y_name: str  #: "eps" or the damping parameter
    y: np.ndarray  #: NY values of y_name
    eps: float | None  #: the pump amplitude of a damping map (None for an ε map)
    growth_rate: np.ndarray  #: (NY, NCHI), s^-1
    tongues: tuple[dict, ...]  #: {"name", "j", "sigma_rad_per_s", "chi_rad_per_s"} with χ = 2σ0/j in range
    steps: np.ndarray = field(repr=False)  #: Magnus steps of each column and block (NCHI, blocks)
    step_error: float = 0.0  #: largest Richardson estimate of the growth rates' error (s^-1)
    states: str | None = None  #: None (full model), "longitude" or "polar"
    seconds: float = 0.0
    tol: float = TOL  #: accuracy asked of the growth rates (units of ω)

    @property
    def chi_over_omega(self) -> np.ndarray:
        return self.chi / self.omega

    def row_maxima(self) -> list[tuple[float, float, float]]:
        """(y, largest growth rate (s^-1), the χ/ω where it is reached) of each row of the map."""
        k = np.argmax(self.growth_rate, axis=1)
        return [
            (float(y), float(self.growth_rate[i, k[i]]), float(self.chi_over_omega[k[i]])) for i, y in enumerate(self.y)
        ]

    def tongue_roots(self) -> list[tuple[str, int, float]]:
        """(mode, j, χ/ω) of the tongue roots χ = 2σ0/j in the map's range."""
        return [(t["name"], t["j"], t["chi_rad_per_s"] / self.omega) for t in self.tongues]

    json_type = FloquetMapDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)

    def to_dict(self) -> dict:
        return {
            "body": self.body,
            "pump": self.pump,
            "states": self.states or "full",
            "omega_rad_per_s": self.omega,
            "chi_over_omega": self.chi_over_omega,
            self.y_name: self.y,
            "eps_fixed": self.eps,
            "growth_rate": self.growth_rate,
            "tongues": list(self.tongues),
            "step_error_per_s": self.step_error,
            "tol_over_omega": self.tol,
            "seconds": self.seconds,
        }


#: the default χ range of a map, in units of the libration in longitude's frequency σ_l: it holds
#: the first tongue χ = 2σ_l (j = 1) and the second, χ = σ_l (j = 2)
DEFAULT_CHI_RANGE = (0.5, 2.5)


def chi_grid(model: LibrationModel, n: int, chi_range=None, *, modes=None) -> np.ndarray:
    """``n`` pump frequencies χ (rad/s), evenly spaced over ``chi_range`` (a pair of χ/ω; default
    :data:`DEFAULT_CHI_RANGE` times σ_l/ω, σ_l the libration in longitude's frequency)."""
    if chi_range is None:
        if modes is None:
            from freqlib.freemodes.modes import modes as compute_modes

            modes = compute_modes(model)
        ll = modes.representative("libration_in_longitude")
        if ll is None:
            raise ParameterError(f"{model.body.name} has no libration in longitude: give the chi range (--chi-range)")
        chi_range = tuple(f * ll.frequency / model.omega for f in DEFAULT_CHI_RANGE)
    lo, hi = check_interval("chi range", chi_range, positive=True)
    return model.omega * np.linspace(lo, hi, int(n))


def _check_grid(name: str, values, *, positive: bool) -> np.ndarray:
    v = np.atleast_1d(np.asarray(values, dtype=float))
    if v.ndim != 1 or v.size == 0:
        raise ParameterError(f"{name} must be a non-empty 1-D sequence of numbers")
    if not np.all(np.isfinite(v)):
        raise ParameterError(f"{name} must be finite, got {show(values)}")
    if positive and np.any(v <= 0):
        raise ParameterError(f"{name} must be > 0, got {show(float(v.min()))}")
    if not positive and np.any(v < 0):
        raise ParameterError(f"{name} must be >= 0, got {show(float(v.min()))}")
    return v


def _damped_model(model: LibrationModel, param: str, value: float) -> LibrationModel:
    body, rh = model.body, model.rheology
    if param == "eta_c_over_omega":
        if body.core is None or not model.core:
            raise ParameterError(f"damping parameter eta_c_over_omega needs a core (body {show(body.name)})")
        body = body.with_core(eta_c=value * body.omega)
    elif param == "eta_over_omega":
        if model.rigid or rh.name != "kelvin_voigt":
            raise ParameterError(
                "damping parameter eta_over_omega needs a Kelvin-Voigt mantle "
                f"(the model's rheology is {show(rh.name)}{', rigid' if model.rigid else ''})"
            )
        rh = replace(rh, eta=value * body.omega)
    else:
        raise ParameterError(f"unknown damping parameter {show(param)} (valid: {', '.join(DAMPING_PARAMETERS)})")
    return libration_model(body, rh, rigid=model.rigid, core=model.core)


def _select_blocks(system: PeriodicSystem, components, states: str | None) -> list[np.ndarray]:
    """The invariant blocks to integrate: not the trivial (exactly zero 1 x 1) ones; only those of
    the longitude or polar states if ``states`` says so."""
    out = []
    for b in invariant_blocks(system, components):
        if is_trivial(system.restrict(b)):
            continue
        names = [system.state_names[i].split(":")[0] for i in b]
        lon = [n in LONGITUDE_STATES for n in names]
        if states is not None:
            if any(lon) and not all(lon):
                raise ParameterError(
                    f"the pump couples the longitude and polar blocks: states={show(states)} cannot be separated"
                )
            if (states == "longitude") != all(lon):
                continue
        out.append(b)
    if not out:
        raise ParameterError(f"no {states or ''} states to analyse".replace("  ", " "))
    return out


def _column(task):
    """Growth rates (NY,) of one χ column (units of ω), the Richardson error estimate and the steps.

    Each block is integrated with n/2 and n steps; n doubles until the largest growth rate of every
    cell agrees to 15 tol (the fourth-order estimate of the error of the n-step result, tol).
    """
    blocks, pump, scale, steps, period, tol = task
    best, err, used = None, 0.0, []
    for sub, n in zip(blocks, steps):
        n = int(n)
        amat = pump_matrices(sub, pump, scale)
        half = log_radius(propagate(amat, period, n // 2))
        while True:
            full = log_radius(propagate(amat, period, n))
            e = float(np.max(np.abs(full - half))) / period / 15.0
            if e <= tol or n >= MAX_STEPS:
                break
            half, n = full, 2 * n
        rate = full / period
        best = rate if best is None else np.maximum(best, rate)
        err, used = max(err, e), used + [n]
    return best, err, used


def tongue_lines(model: LibrationModel, chi_lo: float, chi_hi: float, *, modes=None, j_max: int = 10) -> list[dict]:
    """χ = 2σ0/j of the rotational modes (σ0 = Im λ > 0) that fall in [chi_lo, chi_hi] (rad/s)."""
    from freqlib.freemodes.modes import modes as compute_modes

    ms = modes if modes is not None else compute_modes(model)
    out = []
    for m in ms.rotational:
        s = abs(m.frequency)
        for j in range(1, j_max + 1):
            c = 2.0 * s / j
            if chi_lo <= c <= chi_hi and s > 0:
                out.append({"name": m.name, "j": j, "sigma_rad_per_s": s, "chi_rad_per_s": c})
    return out


def floquet_map(
    model: LibrationModel,
    chi,
    eps,
    *,
    pump: str | Pump = "c22",
    damping: tuple[str, object] | None = None,
    states: str | None = None,
    deformation_torque: bool = False,
    tol: float = TOL,
    workers: int | None = None,
    max_seconds: float | None = None,
    progress: Callable[[int], None] | None = None,
    scheduler: str | None = None,
    client=None,
) -> FloquetMap:
    """The largest Floquet growth rate (s^-1) over a grid (module docstring).

    Parameters
    ----------
    model : LibrationModel
    chi : sequence of float
        Pump frequencies χ (rad/s), > 0.
    eps : sequence of float, or float with ``damping``
        Pump amplitudes ε (units of ω², as c1, c2), 0 <= ε <= :func:`freqlib.parametric.system.eps_limit`.
    pump : str or Pump
        The pumped component: c20, c21, s21, c22, s22 (eq Stokes2) or dJ_11 ... dJ_23, or a
        one-harmonic :class:`~freqlib.parametric.system.Pump` (``harmonic_pump``) whose component
        is taken (its χ and ε are the grid's).
    damping : (name, values), optional
        A damping map at the fixed ``eps``: name in ``DAMPING_PARAMETERS``, values > 0.
    states : None, "longitude" or "polar"
        Analyse only the blocks of those states (None: the full model).
    tol : float
        Accuracy of the growth rates, units of ω (calibrated at the grid corners).
    workers : int, optional
        Local worker processes over the χ columns (1: in this process; default: in this process
        if the map is estimated to take less than ``IN_PROCESS_SECONDS``, else one per core).
        The result does not depend on it.
    max_seconds : float, optional
        Refuse (ParameterError) a grid whose estimated run time is longer.
    progress : callable, optional
        Called with 1 after each column.
    scheduler, client : optional
        A Dask scheduler's address (or scheduler file), or a ``distributed.Client``, to run the
        columns on (:func:`freqlib.foundation.engine.connect`).
    """
    require_model(model)
    t_start = time.perf_counter()
    pump = pump_component(pump)
    if states is not None and states not in STATE_SETS:
        raise ParameterError(f"states must be None, 'longitude' or 'polar', got {show(states)}")
    chi = _check_grid("chi", chi, positive=True)
    check_positive("tol", tol)
    if workers is not None and not (isinstance(workers, int) and not isinstance(workers, bool) and workers >= 1):
        raise ParameterError(f"workers must be an integer >= 1, got {show(workers)}")
    direction = unit_pump_vector(pump)
    w = model.omega
    if damping is None:
        eps = _check_grid("eps", eps, positive=False)
        models, y_name, y, scale, eps_fixed = [model], "eps", eps, eps, None
    else:
        param, values = damping
        y = _check_grid(param, values, positive=True)
        eps_fixed = float(np.asarray(eps, dtype=float)) if np.ndim(eps) == 0 else None
        if eps_fixed is None or not np.isfinite(eps_fixed) or eps_fixed < 0:
            raise ParameterError(f"eps of a damping map must be one number >= 0, got {show(eps)}")
        models = [_damped_model(model, param, v) for v in y]
        y_name, scale = param, np.full(y.size, eps_fixed)
    bound = min(eps_limit(m, direction) for m in models)
    if np.max(scale) > bound:
        raise ParameterError(
            f"eps = {np.max(scale):g} is beyond the linearisation's bound {bound:.6g} for a "
            f"{pump} pump of {model.body.name} (the pump would reverse a restoring torque or tilt "
            "the equilibrium by 1 rad; docs/parametric.md)"
        )
    systems = [periodic_system(m, deformation_torque=deformation_torque) for m in models]
    comps = [j for j in range(6) if direction[j] != 0]
    system = (
        systems[0]
        if len(systems) == 1
        else replace(systems[0], a0=np.stack([s.a0 for s in systems]), a1=np.stack([s.a1 for s in systems]))
    )
    if any(s.algebraic is not None for s in systems) and len(systems) > 1:
        raise ParameterError("a damping map needs a rheology with a dashpot on δB (η > 0)")
    blocks = [system.restrict(b) for b in _select_blocks(system, comps, states)]
    # step calibration, block by block, at the grid's corners: the longest and the shortest period
    # at the largest ε (every damping value of a damping map)
    h_block, err = [math.inf] * len(blocks), 0.0
    big = scale if damping is not None else float(np.max(scale))
    for c in (chi.min(), chi.max()):
        p = harmonic_pump(pump, 1.0, c)
        period = 2 * math.pi * w / c
        for i, sub in enumerate(blocks):
            n, e = choose_steps(sub, p, tol=tol, scale=big, measure="radius")
            h_block[i], err = min(h_block[i], period / n), max(err, e)
    periods = 2 * math.pi * w / chi
    steps = np.maximum(16, np.ceil(periods[:, None] / np.array(h_block)[None, :])).astype(int)  # (NCHI, blocks)
    # run-time estimate from one timed column (the cheapest) before committing to the grid
    t0 = time.perf_counter()
    k0 = int(np.argmin(steps.sum(axis=1)))
    first = _column((blocks, harmonic_pump(pump, 1.0, chi[k0]), scale, steps[k0], periods[k0], tol))
    per_step = (time.perf_counter() - t0) / (1.5 * np.sum(first[2]))
    from freqlib.foundation.engine import IN_PROCESS_SECONDS, default_workers, n_threads, run_items

    one = per_step * 1.5 * float(np.sum(steps))  # in one process
    if client is not None:
        slots = n_threads(client)
    elif scheduler is not None:
        slots = 1  # not known before connecting: the estimate is for one worker
    elif workers is None:
        slots = 1 if one < IN_PROCESS_SECONDS else default_workers()
    else:
        slots = min(workers, default_workers())
    estimate = one / min(slots, chi.size)
    if max_seconds is not None and estimate > max_seconds:
        raise ParameterError(
            f"the map would take about {estimate:.0f} s (> max_seconds = {max_seconds:g}): "
            "use fewer grid points or raise the limit"
        )
    tasks = [(blocks, harmonic_pump(pump, 1.0, c), scale, n, T, tol) for c, n, T in zip(chi, steps, periods)]
    cols: list = [None] * chi.size
    cols[k0] = first
    if progress is not None:
        progress(1)
    rest = [k for k in range(chi.size) if k != k0]
    # each worker's BLAS on one thread, no more local workers than cores: no oversubscription
    done = run_items(_column, [tasks[k] for k in rest], workers=workers, scheduler=scheduler, client=client,
                     estimate=one, progress=progress)  # fmt: skip
    for k, c in zip(rest, done):
        cols[k] = c
    rate = np.column_stack([c[0] for c in cols]) * w
    err = max(err, max(c[1] for c in cols))
    steps = np.array([c[2] for c in cols])
    lines = [
        t
        for t in tongue_lines(model, chi.min(), chi.max())
        if states is None or (t["name"] == "libration_in_longitude") == (states == "longitude")
    ]
    return FloquetMap(
        model.body.name,
        pump,
        w,
        chi,
        y_name,
        y,
        eps_fixed,
        rate,
        tuple(lines),
        steps,
        err * w,
        states,
        time.perf_counter() - t_start,
        tol,
    )
