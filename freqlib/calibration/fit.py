"""Calibration of a rheology from observations (seed Section chandler, made general).

:func:`calibrate` finds the free parameters of a rheology family -- ``kv``
(Kelvin-Voigt), ``maxwell`` (generalised Maxwell, n elements), ``voigt``
(generalised Voigt), ``andrade`` -- by nonlinear least squares (in the logarithms
of the parameters nondimensional by ω, so that they stay positive) on the
relative residuals of the observables:

* :class:`ObservedLove`: a complex Love number k at a frequency (eq kcomplex2): two residuals;
* :class:`ObservedPeriod`, :class:`ObservedQ`: the period 2π/σ and the quality factor
  Q = σ/(2ν) of a free mode (the footnote of Section chandler: Re λ = -σ/(2 Q_w)),
  computed either by the seed's closed forms (``method="formula"``: eq lambdaw2,
  which is eq lambdaw3 for the Earth) or by the eigenvalue of the full linear model
  (``method="eigen"``: :func:`freqlib.freemodes.exact.mode_eigenvalue`, exact for
  Andrade too); the result reports both;
* :class:`ObservedCharacteristicTime`: τ of eq tau.

Each observable may carry an uncertainty; the parameter covariance is
(JᵀWJ)⁻¹ with W the inverse variances (unit relative uncertainties if none are
given), J the Jacobian in the nondimensional parameters.
"""

from __future__ import annotations

import dataclasses
import math
import re
from dataclasses import dataclass, field
from typing import NotRequired, TypedDict

import numpy as np

from freqlib.bodies import derived
from freqlib.bodies.records import Body, require_body
from freqlib.catalogue.rheologyfile import rheology_toml
from freqlib.foundation.errors import ConvergenceError, ParameterError
from freqlib.foundation.parsing import half_unit_of_last_digit
from freqlib.foundation.results import Result
from freqlib.foundation.roots import central_jacobian
from freqlib.foundation.units import period_of, quality_factor_of
from freqlib.freemodes.closedforms import closed_forms
from freqlib.freemodes.exact import mode_eigenvalue
from freqlib.linear.model import LibrationModel
from freqlib.rheology import Andrade, GeneralizedMaxwell, GeneralizedVoigt, KelvinVoigt
from freqlib.rheology.base import RheologyModel
from freqlib.rheology.love import kelvin_voigt_from_love, love_number

FAMILIES = ("kv", "maxwell", "voigt", "andrade")


@dataclass(frozen=True)
class ObservedLove:
    """A complex Love number ``k`` at ``frequency`` (rad/s; ``None``: the diurnal ω)."""

    k: complex
    frequency: float | None = None
    sigma: complex | None = None  #: uncertainty of Re k and Im k (as a complex number)


def parse_love(text: str, omega: float) -> ObservedLove:
    """The observed Love number written ``K@FREQ``: ``0.2803-0.01944j@diurnal`` (the default when
    ``@FREQ`` is omitted), ``@0.5w`` (a multiple of the body's ω = ``omega``) or ``@1.2e-5`` (rad/s).
    The uncertainty of Re k and Im k is half a unit of their last printed digits."""
    k_text, _, f_text = text.partition("@")
    m = re.fullmatch(
        r"\s*([+-]?[0-9.]+(?:e[+-]?[0-9]+)?)\s*([+-])\s*([0-9.]+(?:e[+-]?[0-9]+)?)\s*[ij]\s*", k_text.lower()
    )
    if not m:
        raise ParameterError(f"{text!r}: give a complex Love number like 0.2803-0.01944j@diurnal")
    re_, im_ = float(m.group(1)), float(m.group(3)) * (1 if m.group(2) == "+" else -1)
    sigma = complex(half_unit_of_last_digit(m.group(1)), half_unit_of_last_digit(m.group(3)))
    f_text = f_text.strip().lower() or "diurnal"
    if f_text == "diurnal":
        freq = None
    elif f_text.endswith("w"):
        try:
            freq = float(f_text[:-1]) * omega
        except ValueError:
            freq = math.nan
    else:
        try:
            freq = float(f_text)
        except ValueError:
            freq = math.nan
    if freq is not None and not math.isfinite(freq):
        raise ParameterError(f"{text!r}: frequency must be 'diurnal', a multiple of omega like 0.5w, or rad/s")
    return ObservedLove(complex(re_, im_), freq, sigma)


@dataclass(frozen=True)
class ObservedPeriod:
    """The period (s) of a free mode (default: the wobble)."""

    period: float
    mode: str = "wobble"
    sigma: float | None = None


@dataclass(frozen=True)
class ObservedQ:
    """The quality factor Q = σ/(2ν) of a free mode (footnote of Section chandler)."""

    q: float
    mode: str = "wobble"
    sigma: float | None = None


@dataclass(frozen=True)
class ObservedCharacteristicTime:
    """The characteristic time τ (s) of eq tau."""

    tau: float
    sigma: float | None = None


def _param_names(family: str, n: int) -> list[str]:
    if family == "kv":
        return ["mu0_over_omega2", "eta_over_omega"]
    if family == "maxwell":
        return (
            ["mu0_over_omega2", "eta_over_omega"]
            + [f"mu{j}_over_omega2" for j in range(1, n + 1)]
            + [f"eta{j}_over_omega" for j in range(1, n + 1)]
        )
    if family == "voigt":
        return (
            ["mu0_over_omega2", "mu1_over_omega2", "eta1_over_omega"]
            + [f"mu{j}_over_omega2" for j in range(2, n + 2)]
            + [f"eta{j}_over_omega" for j in range(2, n + 2)]
        )
    if family == "andrade":
        return ["mu0_over_omega2", "mu1_over_omega2", "eta1_over_omega", "tauA_omega", "alpha"]
    raise ParameterError(f"unknown rheology family {family!r} (valid: {', '.join(FAMILIES)})")


def build(family: str, omega: float, p: dict[str, float], n: int = 1):
    """The rheology of ``family`` from nondimensional parameters ``p``."""
    if family == "kv":
        return KelvinVoigt.from_nondimensional(
            omega, mu0_over_omega2=p["mu0_over_omega2"], eta_over_omega=p["eta_over_omega"]
        )
    if family == "maxwell":
        return GeneralizedMaxwell.from_nondimensional(
            omega,
            mu0_over_omega2=p["mu0_over_omega2"],
            eta_over_omega=p["eta_over_omega"],
            mu_j_over_omega2=[p[f"mu{j}_over_omega2"] for j in range(1, n + 1)],
            eta_j_over_omega=[p[f"eta{j}_over_omega"] for j in range(1, n + 1)],
        )
    if family == "voigt":
        return GeneralizedVoigt.from_nondimensional(
            omega,
            mu0_over_omega2=p["mu0_over_omega2"],
            mu1_over_omega2=p["mu1_over_omega2"],
            eta1_over_omega=p["eta1_over_omega"],
            mu_j_over_omega2=[p[f"mu{j}_over_omega2"] for j in range(2, n + 2)],
            eta_j_over_omega=[p[f"eta{j}_over_omega"] for j in range(2, n + 2)],
        )
    return Andrade.from_nondimensional(
        omega,
        mu0_over_omega2=p["mu0_over_omega2"],
        mu1_over_omega2=p["mu1_over_omega2"],
        eta1_over_omega=p["eta1_over_omega"],
        tauA_omega=p["tauA_omega"],
        alpha=p["alpha"],
    )


def _check(body: Body, obs) -> None:
    seen: dict[str, object] = {}
    for o in obs:
        if isinstance(o, ObservedLove):
            k = complex(o.k)
            if not (math.isfinite(k.real) and math.isfinite(k.imag)) or k.real <= 0:
                raise ParameterError(f"Love number target {k!r}: needs a finite Re k > 0")
            if k.imag > 0:
                raise ParameterError(f"Love number target {k!r}: Im k must be <= 0 (a lagging response)")
            if o.frequency is not None and not (math.isfinite(o.frequency) and o.frequency > 0):
                raise ParameterError(f"Love number frequency must be > 0 rad/s, got {o.frequency!r}")
        elif isinstance(o, ObservedPeriod):
            if not (math.isfinite(o.period) and o.period > 0):
                raise ParameterError(f"mode period must be > 0, got {o.period!r}")
        elif isinstance(o, ObservedQ):
            if not (math.isfinite(o.q) and o.q > 0):
                raise ParameterError(f"mode quality factor must be > 0, got {o.q!r}")
        elif isinstance(o, ObservedCharacteristicTime):
            if not (math.isfinite(o.tau) and o.tau > 0):
                raise ParameterError(f"characteristic time must be > 0, got {o.tau!r}")
        else:
            raise ParameterError(f"unknown observable {o!r}")
        key, value = _quantity(body, o)
        if key in seen and seen[key] != value:
            raise ParameterError(f"contradictory targets: {key} is given as {seen[key]!r} and as {value!r}")
        seen[key] = value


def _quantity(body: Body, o) -> tuple[str, object]:
    """What an observable measures (to find contradictory duplicates) and its value."""
    if isinstance(o, ObservedLove):
        return f"k at {body.omega if o.frequency is None else o.frequency:.12g} rad/s", complex(o.k)
    if isinstance(o, ObservedPeriod):
        return f"the {o.mode} period", o.period
    if isinstance(o, ObservedQ):
        return f"the {o.mode} Q", o.q
    return "the characteristic time", o.tau


def _mode(body: Body, rh, name: str, method: str) -> complex:
    if method == "formula":
        lam = getattr(closed_forms(body, rh), name)
        if lam is None:
            raise ParameterError(f"body {body.name!r} has no {name}")
        return complex(lam.real, abs(lam.imag))
    return mode_eigenvalue(body, rh, name)


def predict(body: Body, rh, obs, method: str) -> list[tuple[str, float, float, float]]:
    """(label, target, model value, σ) for each real residual of ``obs``."""
    out = []
    for o in obs:
        if isinstance(o, ObservedLove):
            sig = body.omega if o.frequency is None else o.frequency
            k = complex(love_number(body, rh, sig))
            s = o.sigma if o.sigma is not None else complex(abs(o.k), abs(o.k))
            lab = f"k({'diurnal' if o.frequency is None else f'{sig:.6g} rad/s'})"
            out += [(f"Re {lab}", o.k.real, k.real, s.real), (f"Im {lab}", o.k.imag, k.imag, s.imag)]
        elif isinstance(o, (ObservedPeriod, ObservedQ)):
            lam = _mode(body, rh, o.mode, method)
            if isinstance(o, ObservedPeriod):
                out.append(
                    (
                        f"{o.mode} period (s)",
                        o.period,
                        period_of(lam.imag),
                        o.sigma if o.sigma is not None else o.period,
                    )
                )
            else:  # a growing or undamped mode has no finite Q to fit
                q = (quality_factor_of(lam) or 0.0) if lam.real < 0 else math.inf
                out.append((f"{o.mode} Q", o.q, q, o.sigma if o.sigma is not None else o.q))
        else:
            tau = rh.tau(derived.gravitational_modulus(body))
            out.append(("tau (s)", o.tau, tau, o.sigma if o.sigma is not None else o.tau))
    return out


class ObservableRow(TypedDict):
    name: str
    target: float
    fitted: float | None
    formula: float | None
    eigen: float | None
    residual: float | None
    sigma: float | None


class Covariance(TypedDict):
    parameters: list[str]
    matrix: list[list[float]] | None  #: None unless every observable carries its sigma


class CalibrationDict(TypedDict):
    family: str
    method: str
    exact: bool
    parameters: dict[str, float | list[float] | dict[str, float | list[float]]]
    free: list[str]
    observables: list[ObservableRow]
    covariance: Covariance
    predicted: dict[str, float]
    spread: NotRequired[dict[str, list[float]]]


@dataclass(frozen=True, eq=False)
class CalibrationResult(Result):
    """The fitted rheology, the residual of every observable, the parameter covariance."""

    family: str
    rheology: RheologyModel
    parameters: dict[str, float]  #: nondimensional, free and fixed
    free: list[str]
    observables: list[dict]  #: target, fitted (method), formula, eigen, residual
    covariance: np.ndarray | None  #: of the free nondimensional parameters; None unless every observable has its sigma
    exact: bool  #: residuals below 1e-10 relative
    method: str
    cost: float
    predicted: dict = field(default_factory=dict)
    spread: dict | None = None  #: name -> (min, max) of :func:`rounding_spread`, when computed

    @property
    def standard_deviations(self) -> dict[str, float | None]:
        """Standard deviation of each free parameter: the square root of the covariance's diagonal.

        ``None`` for each parameter when some observable was given without its σ (no covariance).
        """
        if self.covariance is None:
            return {k: None for k in self.free}
        sd = np.sqrt(np.abs(np.diag(self.covariance)))
        return {k: float(sd[i]) for i, k in enumerate(self.free)}

    def with_spread(self, spread: dict) -> CalibrationResult:
        """This result carrying :func:`rounding_spread`'s ranges (``to_dict()["spread"]``)."""
        return dataclasses.replace(self, spread=dict(spread))

    json_type = CalibrationDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)

    def to_dict(self) -> dict:
        si = {f.name: _plain(getattr(self.rheology, f.name)) for f in dataclasses.fields(self.rheology)}
        extra = {} if self.spread is None else {"spread": {k: list(v) for k, v in self.spread.items()}}
        return {
            "family": self.family,
            "method": self.method,
            "exact": self.exact,
            "parameters": {**self.parameters, "si": si},
            "free": self.free,
            "observables": self.observables,
            "covariance": {
                "parameters": self.free,
                "matrix": None if self.covariance is None else self.covariance.tolist(),
            },
            "predicted": self.predicted,
            **extra,
        }

    def toml(self, body: Body, source: str = "freqlib calibrate") -> str:
        """The fitted rheology as a rheology file (``schema = "freqlib-rheology/1"``)."""
        return rheology_toml(
            {"kv": "kelvin_voigt"}.get(self.family, self.family),
            self.rheology.nondimensional(body.omega),
            source=f"{source} ({body.name}, method {self.method})",
            title=f"{self.family} fitted for {body.name} by {source}",
        )


def _plain(v):
    return [float(x) for x in v] if isinstance(v, (tuple, list, np.ndarray)) else float(v)


def _initial(body: Body, family: str, n: int, obs, fixed: dict) -> list[dict]:
    """Deterministic starting points (several; the best fit wins)."""
    w = body.omega
    love = next((o for o in obs if isinstance(o, ObservedLove)), None)
    if love is not None:
        kv = kelvin_voigt_from_love(body, love.k, w if love.frequency is None else love.frequency)
        mu, eta = max(kv.mu0 / w**2, 1e-6), max(kv.eta / w, 1e-6)
    else:
        mu, eta = 1e3, 1e2
    starts = []
    for split in (0.7, 0.5, 0.9):
        if family == "kv":
            starts.append({"mu0_over_omega2": mu, "eta_over_omega": eta})
        elif family == "maxwell":
            p = {"mu0_over_omega2": split * mu, "eta_over_omega": 0.7 * eta}
            for j in range(1, n + 1):
                p[f"mu{j}_over_omega2"] = (1 - split) * mu / n
                p[f"eta{j}_over_omega"] = 30.0 * eta * 10.0 ** (j - 1)
            starts.append(p)
        elif family == "voigt":
            p = {"mu0_over_omega2": split * mu, "mu1_over_omega2": (1 - split) * mu * 3, "eta1_over_omega": 30 * eta}
            for j in range(2, n + 2):
                p[f"mu{j}_over_omega2"] = mu
                p[f"eta{j}_over_omega"] = eta * 10.0 ** (j - 1)
            starts.append(p)
        else:
            starts.append(
                {
                    "mu0_over_omega2": split * mu,
                    "mu1_over_omega2": 1.5 * mu,
                    "eta1_over_omega": 30 * eta,
                    "tauA_omega": 0.02,
                    "alpha": 0.2,
                }
            )
    for s in starts:
        s.update(fixed)
    return starts


def multistart_least_squares(resid, starts, *, bounds=None, max_nfev: int = 2000):
    """The best of nonlinear least-squares fits of ``resid`` from each start (``None`` if none converged).

    Levenberg-Marquardt without ``bounds``, the trust-region reflective method with them; the
    tolerances are at rounding (1e-15).  A start from which the residuals leave the finite range
    (an exception of the model) is skipped.  Shared by :func:`calibrate` and the inversion's
    maximum a posteriori (:func:`freqlib.inference.invert.maximum_a_posteriori`).
    """
    from scipy.optimize import least_squares  # lazy: scipy.optimize costs ~0.15 s

    best = None
    for x0 in starts:
        kw = {"method": "lm"} if bounds is None else {"method": "trf", "bounds": bounds}
        try:
            r = least_squares(resid, x0, xtol=1e-15, ftol=1e-15, gtol=1e-15, max_nfev=max_nfev, **kw)
        except (ValueError, ConvergenceError, FloatingPointError, OverflowError):
            continue
        if r.status > 0 and np.all(np.isfinite(r.x)) and (best is None or r.cost < best.cost):
            best = r
    return best


def _validated(body: Body, family: str, observables, fixed, method: str, n: int):
    """Step 1 of :func:`calibrate`: the parameter names, the free ones, the checked observables."""
    if method not in ("eigen", "formula"):
        raise ParameterError(f"unknown method {method!r} (valid: eigen, formula)")
    names = _param_names(family, n)
    for k in fixed:
        if k not in names:
            raise ParameterError(f"cannot fix {k!r}: {family} has the parameters {', '.join(names)}")
    obs = list(observables)
    if not obs:
        raise ParameterError("no observables given")
    _check(body, obs)
    return names, [k for k in names if k not in fixed], obs


def _require_determined(resid, x0, free: list[str], nres: int) -> None:
    """Step 2: refuse fewer observable values than free parameters, naming the unconstrained ones."""
    if nres >= len(free):
        return
    jac = central_jacobian(resid, x0, 1e-6)
    _, sv, vt = np.linalg.svd(jac, full_matrices=True)
    null = vt[len(sv) :] if vt.shape[0] > len(sv) else vt[-1:]
    worst = sorted({free[int(np.argmax(np.abs(v)))] for v in null})
    raise ParameterError(
        f"{nres} observable values for {len(free)} free parameters ({', '.join(free)}): "
        f"underdetermined -- {', '.join(worst)} cannot be fixed by these observables; "
        "add observables or fix parameters"
    )


def _covariance(resid, x, fitted, values: np.ndarray) -> np.ndarray:
    """Step 4: (JᵀWJ)⁻¹ of the free parameters, W = diag(1/(σ/|target|)²) in relative units, d p = p d(log p)."""
    jac = central_jacobian(resid, x, 1e-6)
    sig = np.array([s / abs(t if t != 0 else s) for _, t, _, s in fitted])
    jw = jac / sig[:, None]
    try:
        cov_log = np.linalg.inv(jw.T @ jw)
    except np.linalg.LinAlgError:
        cov_log = np.full((x.size, x.size), np.inf)
    return cov_log * np.outer(values, values)


def _observable_table(body: Body, rh, obs, method: str, fitted) -> list[dict]:
    """Step 5: each observable's target, fitted value, both methods' values, residual, sigma."""
    other = predict(body, rh, obs, "eigen" if method == "formula" else "formula")
    pf, pe = (fitted, other) if method == "formula" else (other, fitted)
    return [
        {
            "name": lab,
            "target": t,
            "fitted": m,
            "formula": mf,
            "eigen": me,
            "residual": (m - t) / abs(t if t != 0 else s),
            "sigma": s,
        }
        for (lab, t, m, s), (_, _, mf, _), (_, _, me, _) in zip(fitted, pf, pe)
    ]


def _predictions(body: Body, rh, method: str) -> dict:
    """Step 6: the fitted rheology's Chandler period and Q (both methods), τω and k(0)."""
    predicted = {}
    try:
        for mth in ("formula", "eigen"):
            lam = _mode(body, rh, "wobble", mth)
            predicted[f"chandler_period_days_{mth}"] = period_of(lam.imag, "day")
            predicted[f"chandler_q_{mth}"] = quality_factor_of(lam)
        predicted["chandler_period_days"] = predicted[f"chandler_period_days_{method}"]
        predicted["chandler_q"] = predicted[f"chandler_q_{method}"]
    except (ParameterError, ConvergenceError):
        pass
    gam = derived.gravitational_modulus(body)
    predicted["tau_omega"] = rh.tau(gam) * body.omega
    predicted["k0"] = float(love_number(body, rh, 0.0).real)
    return predicted


def calibrate(
    body: Body | LibrationModel,
    family: str,
    observables,
    fixed: dict | None = None,
    *,
    method: str = "eigen",
    n: int = 1,
    max_nfev: int = 2000,
) -> CalibrationResult:
    """Fit the free parameters of ``family`` (``n`` Maxwell or extra Voigt elements) to ``observables``.

    ``fixed``: nondimensional parameters held fixed (e.g. ``{"alpha": 0.2}`` for Andrade).
    ``method``: "eigen" (mode observables by the full model's eigenvalue) or "formula" (closed forms).
    ``max_nfev``: residual evaluations allowed per starting point; a fit that uses them all
    without meeting its tolerances from every start raises :class:`ConvergenceError`.

    Steps: validate (:func:`_validated`), refuse an underdetermined fit (:func:`_require_determined`),
    least squares from several starts in log parameters (:func:`multistart_least_squares`), covariance
    (:func:`_covariance`), the observable table and the predictions.

    ``body``: a Body, or a :class:`~freqlib.linear.model.LibrationModel` whose body is calibrated
    (the rheology is what the fit finds: the model's own is not used).
    """
    if isinstance(body, LibrationModel):
        body = body.body
    require_body(body)
    if isinstance(observables, (str, bytes)) or not hasattr(observables, "__iter__"):
        raise ParameterError(f"observables must be a list of Observed* records, got {type(observables).__name__}")
    if fixed is not None and not isinstance(fixed, dict):
        raise ParameterError(f"fixed must be a mapping of parameter name to value, got {type(fixed).__name__}")
    fixed = dict(fixed or {})
    names, free, obs = _validated(body, family, observables, fixed, method, n)
    nres = sum(2 if isinstance(o, ObservedLove) else 1 for o in obs)
    w = body.omega

    def params(x):
        p = dict(fixed)
        p.update({k: math.exp(v) for k, v in zip(free, x)})
        return p

    def resid(x):
        rh = build(family, w, params(x), n)
        return np.array([(m - t) / abs(t if t != 0 else s) for _, t, m, s in predict(body, rh, obs, method)])

    starts = _initial(body, family, n, obs, fixed)
    _require_determined(resid, np.log([starts[0][k] for k in free]), free, nres)
    best = multistart_least_squares(resid, [np.log([s[k] for k in free]) for s in starts], max_nfev=max_nfev)
    if best is None:
        raise ConvergenceError(
            f"the {family} fit did not converge: from each of {len(starts)} starting points it "
            f"left the range of finite parameters or used its {max_nfev} evaluations"
        )
    p = params(best.x)
    rh = build(family, w, p, n)
    fitted = predict(body, rh, obs, method)
    # a missing sigma is replaced by |target| to weight the fit, but then (J^T W J)^-1 is no covariance
    has_sigma = all(o.sigma is not None for o in obs)
    cov = _covariance(resid, best.x, fitted, np.array([p[k] for k in free])) if has_sigma else None
    table = _observable_table(body, rh, obs, method, fitted)
    exact = bool(np.max(np.abs([row["residual"] for row in table])) < 1e-10)
    return CalibrationResult(
        family, rh, p, free, table, cov, exact, method, float(best.cost), _predictions(body, rh, method)
    )


def rounding_spread(
    body: Body, family: str, observables, fixed=None, *, method="formula", n: int = 1
) -> dict[str, tuple[float, float]]:
    """(min, max) of each fitted parameter when each observable moves by its uncertainty ``sigma``
    (e.g. half a unit of its last printed digit), one at a time in both directions."""
    base = calibrate(body, family, observables, fixed, method=method, n=n)
    lo = dict(base.parameters)
    hi = dict(base.parameters)
    obs = list(observables)
    for i, o in enumerate(obs):
        variants = []
        if isinstance(o, ObservedLove):
            s = o.sigma if o.sigma is not None else 0j
            for dk in (s.real, -s.real, 1j * s.imag, -1j * s.imag):
                variants.append(dataclasses.replace(o, k=o.k + dk))
        else:
            key = {ObservedPeriod: "period", ObservedQ: "q", ObservedCharacteristicTime: "tau"}[type(o)]
            for sgn in (1, -1):
                variants.append(dataclasses.replace(o, **{key: getattr(o, key) + sgn * (o.sigma or 0.0)}))
        for v in variants:
            r = calibrate(body, family, obs[:i] + [v] + obs[i + 1 :], fixed, method=method, n=n)
            for k, val in r.parameters.items():
                lo[k] = min(lo[k], val)
                hi[k] = max(hi[k], val)
    return {k: (lo[k], hi[k]) for k in base.parameters}


def chandler_inversion(body: Body, period: float, q: float) -> dict[str, float]:
    """The seed's closed-form route from the Chandler wobble to the rheology (Section chandler).

    eq ksigmaw: Re k(σ_w) ≈ (3 I∘ G/(ω² R^5)) (ᾱ - (I∘m/I∘) σ_w/ω); then Re k(σ_w) ≈ k(0) gives
    C(0) and μ0 = ω²/C(0) - γ; and eq lambdaw3 without the CMB friction, Re λ_w = -σ_w/(2 Q_w),
    gives τω = (I∘m/I∘) C(0)^-1 Q_w^-1 / 2.
    """
    w = body.omega
    sw = 2 * math.pi / period
    scale = derived.love_scale(body) / w**2
    fm = derived.mantle_fraction(body)
    rek = scale * (derived.ellipticities(body).alpha - fm * sw / w)
    c0 = rek / scale
    mu0 = w**2 / c0 - derived.gravitational_modulus(body)
    return {"re_k_sigma_w": rek, "C0": c0, "mu0_over_omega2": mu0 / w**2, "tau_omega": fm / c0 / q / 2.0, "sigma_w": sw}
