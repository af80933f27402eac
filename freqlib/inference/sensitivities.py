"""Sensitivities of the free modes and of the observables to table entries.

For a table entry p (``"core.flattening"``, ``"bulk.moment"``, ... in its table unit) the
model's descriptor system E(p) x' = A(p) x (time in units of 1/ω, :mod:`freqlib.linear.descriptor`)
is assembled at p(1 ± h); ∂A, ∂E are their central differences (the matrices are smooth,
mostly polynomial, in p), and the derivative of each finite eigenvalue λ of the pencil is the
first-order perturbation formula with its left and right eigenvectors w, v:

    ∂λ = wᴴ (∂A − λ ∂E) v / (wᴴ E v)

(nondimensional; in SI ∂(ωλ) = λ ∂ω + ω ∂λ).  The eigenvalue's own central difference,
re-solving the eigenproblem at p(1 ± h) and following the mode by its label
(:func:`freqlib.freemodes.modes.modes`), is the independent check (``check=True``; the tests
require agreement to 1e-6).  Observables (:mod:`freqlib.inference.predict`) have no closed
derivative here and are differentiated centrally.  Everything is reported normalised,
∂ ln q / ∂ ln p, where q is a mode's frequency σ = Im λ (so ∂ ln period = −∂ ln σ) or
damping rate ν = −Re λ, or an observable's predicted value.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TypedDict

import numpy as np

from freqlib.catalogue.bodyfile import load_body
from freqlib.catalogue.entries import TableEntry, table_entries
from freqlib.catalogue.rheologyfile import resolve_rheology
from freqlib.foundation.errors import ParameterError
from freqlib.foundation.results import Result

#: relative step of the central differences (truncation ~ h², rounding ~ eps/h: both < 1e-9)
STEP = 1e-5
ROTATIONAL = ("libration_in_longitude", "wobble", "free_libration_in_latitude", "nearly_diurnal_free_wobble")


def entries_with_overrides(name_or_path, overrides: Mapping | None = None) -> dict[str, TableEntry]:
    """The settable entries of a body table (:func:`freqlib.catalogue.entries.table_entries`: every
    ``SECTION.KEY``, ``rheology.KEY``, ``rheologies.NAME.KEY``, ``inpop19a.KEY``) with ``overrides``
    (``{path: value or {"value", "unit"}}``, as ``load_body(overrides=)``) in place of their values."""
    out = dict(table_entries(name_or_path))
    for path, v in (overrides or {}).items():
        old = out.get(path)
        if isinstance(v, Mapping):
            value, unit = float(v["value"]), str(v.get("unit", "1"))
        else:
            value, unit = float(v), (old.unit if old is not None else "1")
        out[path] = (
            dataclasses.replace(old, value=value, unit=unit, source="override", sigma=None)
            if old is not None
            else TableEntry(path, value, unit, "override")
        )
    return out


def unknown_entry(path: str, entries: Mapping[str, TableEntry]) -> str:
    """Why ``path`` is not among ``entries``, naming the valid ones of its section (one short line)."""
    section = path.rpartition(".")[0]
    near = [p for p in entries if p.rpartition(".")[0] == section]
    if near:
        return f"not a numeric entry of the table (the entries of {section}: {', '.join(near)})"
    sections = sorted({p.rpartition(".")[0] for p in entries})
    return f"not a numeric entry of the table (its sections: {', '.join(sections)})"


def default_parameters(entries: Mapping[str, TableEntry]) -> list[str]:
    """The entries :func:`sensitivities` differentiates by default: the nonzero ones of the body's
    sections and its default ``[rheology]`` (not the ``inpop19a.*`` inputs, which the derived
    entries already represent, nor the named ``rheologies.*``)."""
    return [p for p, e in entries.items() if e.value != 0.0 and not p.startswith(("inpop19a.", "rheologies."))]


@dataclass(frozen=True)
class ModeSensitivity:
    """One mode's eigenvalue (rad/s) and its derivatives with respect to each parameter."""

    name: str
    eigenvalue: complex
    d_eigenvalue: dict[str, complex]  #: ∂λ/∂p (rad/s per table unit), analytic
    d_eigenvalue_fd: dict[str, complex] = field(default_factory=dict)  #: central difference (check)

    def dln_frequency(self, path: str, value: float) -> float:
        return value * self.d_eigenvalue[path].imag / self.eigenvalue.imag

    def dln_damping(self, path: str, value: float) -> float | None:
        nu = -self.eigenvalue.real
        return None if nu == 0 else value * (-self.d_eigenvalue[path].real) / nu


@dataclass(frozen=True)
class ObservableSensitivity:
    name: str
    kind: str
    predicted: float | None  #: SI
    dln: dict[str, float | None]  #: ∂ ln q / ∂ ln p (None where there is no prediction)


class SensitivityParameterDict(TypedDict):
    path: str
    value: float
    unit: str


class ModeSensitivityDict(TypedDict):
    """One mode; the derivatives keyed by the parameter's path, ∂λ as [re, im]."""

    name: str
    lambda_re_per_s: float
    lambda_im_per_s: float
    d_lambda: dict[str, list[float]]
    d_lambda_fd: dict[str, list[float]]
    dln_period: dict[str, float]
    dln_damping: dict[str, float]


class ObservableSensitivityDict(TypedDict):
    name: str
    kind: str
    predicted: float | None
    dln: dict[str, float]


class SensitivityResultDict(TypedDict):
    body: str
    parameters: list[SensitivityParameterDict]
    modes: list[ModeSensitivityDict]
    observables: list[ObservableSensitivityDict]


@dataclass(frozen=True)
class SensitivityResult(Result):
    """∂λ of every rotational mode (analytic) and ∂ ln q/∂ ln p of modes and observables."""

    json_type = SensitivityResultDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)

    body: str
    parameters: tuple[tuple[str, float, str], ...]  #: (path, value, unit)
    modes: tuple[ModeSensitivity, ...]
    observables: tuple[ObservableSensitivity, ...] = ()

    def table(self) -> list[tuple[str, dict[str, float | None]]]:
        """Rows (quantity, {path: ∂ ln q/∂ ln p}) for display."""
        rows: list[tuple[str, dict[str, float | None]]] = []
        for m in self.modes:
            rows.append((f"{m.name} period", {p: -m.dln_frequency(p, v) for p, v, _ in self.parameters}))
            rows.append((f"{m.name} damping", {p: m.dln_damping(p, v) for p, v, _ in self.parameters}))
        for o in self.observables:
            rows.append((o.name, dict(o.dln)))
        return rows

    def to_dict(self) -> dict:
        return {
            "body": self.body,
            "parameters": [{"path": p, "value": v, "unit": u} for p, v, u in self.parameters],
            "modes": [
                {
                    "name": m.name,
                    "lambda_re_per_s": m.eigenvalue.real,
                    "lambda_im_per_s": m.eigenvalue.imag,
                    "d_lambda": {p: [d.real, d.imag] for p, d in m.d_eigenvalue.items()},
                    "d_lambda_fd": {p: [d.real, d.imag] for p, d in m.d_eigenvalue_fd.items()},
                    "dln_period": {p: -m.dln_frequency(p, v) for p, v, _ in self.parameters},
                    "dln_damping": {p: m.dln_damping(p, v) for p, v, _ in self.parameters},
                }
                for m in self.modes
            ],
            "observables": [
                {"name": o.name, "kind": o.kind, "predicted": o.predicted, "dln": o.dln} for o in self.observables
            ],
        }


def _model(body, rheology):
    from freqlib.linear.model import libration_model

    return libration_model(body, resolve_rheology(body, rheology) if rheology is not None else None)


def _pencil(model):
    """Finite eigenvalues (nondimensional) with left and right eigenvectors of (A, E)."""
    from scipy.linalg import eig

    d = model.descriptor
    lam, w, v = eig(d.A, d.E, left=True, right=True)
    ok = np.isfinite(lam)
    return lam[ok], w[:, ok], v[:, ok]


def _eigenvalue_difference(body, base, path, val, unit, name, rheology) -> complex:
    """∂λ/∂p by central differences of the re-solved eigenvalue, Richardson-extrapolated over
    the steps 1e-3 and 5e-4 (relative): truncation O(h⁴) ~ 1e-12, rounding ~ eps |λ| cond/h."""
    from freqlib.freemodes.modes import modes as all_modes

    def central(rel):
        h = rel * abs(val)
        lam = []
        for sgn in (1, -1):
            b = load_body(body, overrides={**base, path: {"value": val + sgn * h, "unit": unit}})
            lam.append(all_modes(_model(b, rheology)).representative(name).eigenvalue)
        return (lam[0] - lam[1]) / (2 * h)

    d1, d2 = central(1e-3), central(5e-4)
    return complex((4 * d2 - d1) / 3)


def sensitivities(
    body,
    params=None,
    *,
    observations=None,
    rheology: str | None = None,
    overrides: Mapping | None = None,
    check: bool = False,
    step: float = STEP,
) -> SensitivityResult:
    """Sensitivities of ``body``'s rotational modes (and of ``observations``) to table entries.

    ``body``: a bundled name or a path (the table is re-read with each perturbed entry);
    ``params``: table paths ``"section.key"`` (default: every nonzero settable entry);
    ``observations``: an ObservationSet, name or path (default none; ``True``: the body's bundled);
    ``rheology``: a named rheology of the table, ``"rigid"`` or a file (default the body's);
    ``check``: also the eigenvalues' central differences (``d_eigenvalue_fd``).
    """
    from freqlib.catalogue.observations import load_observations
    from freqlib.freemodes.modes import modes as all_modes
    from freqlib.inference.predict import Predictor

    if not isinstance(body, (str, os.PathLike)):
        raise ParameterError("sensitivities need the body's table (a bundled name or a path), not a Body record")
    base = dict(overrides or {})
    entries = entries_with_overrides(body, base)
    if params is None:
        params = default_parameters(entries)
    params = list(params)
    for p in params:
        if p not in entries:
            raise ParameterError(f"parameter {p!r}: {unknown_entry(p, entries)}")
        if entries[p].value == 0.0:
            raise ParameterError(f"parameter {p!r} is 0 in the table: its logarithmic sensitivity is undefined")
    b0 = load_body(body, overrides=base)
    m0 = _model(b0, rheology)
    md0 = all_modes(m0)
    lam, w, v = _pencil(m0)
    picked = []
    for name in ROTATIONAL:
        m = md0.representative(name)
        if m is None:
            continue
        k = int(np.argmin(np.abs(lam - m.eigenvalue / m0.omega)))
        picked.append((name, m.eigenvalue, k))
    obs = []
    if observations is not None:
        obs = list(
            load_observations(b0.name)
            if observations is True
            else (load_observations(observations) if isinstance(observations, (str, os.PathLike)) else observations)
        )
    pred0 = Predictor(b0, resolve_rheology(b0, rheology) if rheology is not None else None)
    obs_base = [pred0.predict(o).value for o in obs]

    d_lam: dict[str, dict[str, complex]] = {name: {} for name, _, _ in picked}
    d_fd: dict[str, dict[str, complex]] = {name: {} for name, _, _ in picked}
    d_obs: list[dict[str, float | None]] = [{} for _ in obs]
    e0 = m0.descriptor.E
    for p in params:
        val, unit = entries[p].value, entries[p].unit
        h = step * abs(val)
        bp = load_body(body, overrides={**base, p: {"value": val + h, "unit": unit}})
        bm = load_body(body, overrides={**base, p: {"value": val - h, "unit": unit}})
        mp, mm = _model(bp, rheology), _model(bm, rheology)
        if (
            mp.descriptor.state_names != m0.descriptor.state_names
            or mm.descriptor.state_names != m0.descriptor.state_names
        ):
            raise ParameterError(f"parameter {p!r}: changing it changes the model's states; no derivative")
        da = (mp.descriptor.A - mm.descriptor.A) / (2 * h)
        de = (mp.descriptor.E - mm.descriptor.E) / (2 * h)
        dw = (mp.omega - mm.omega) / (2 * h)
        for name, _, k in picked:
            ln = lam[k]
            num = w[:, k].conj() @ (da - ln * de) @ v[:, k]
            den = w[:, k].conj() @ e0 @ v[:, k]
            d_lam[name][p] = complex(ln * dw + m0.omega * num / den)
            if check:
                d_fd[name][p] = _eigenvalue_difference(body, base, p, val, unit, name, rheology)
        if obs:
            pp = Predictor(bp, resolve_rheology(bp, rheology) if rheology is not None else None)
            pm = Predictor(bm, resolve_rheology(bm, rheology) if rheology is not None else None)
            for i, o in enumerate(obs):
                a, b, q0 = pp.predict(o).value, pm.predict(o).value, obs_base[i]
                d_obs[i][p] = None if a is None or b is None or q0 is None or q0 == 0 else val * (a - b) / (2 * h) / q0
    modes_out = tuple(ModeSensitivity(name, lam_si, d_lam[name], d_fd[name]) for name, lam_si, _ in picked)
    obs_out = tuple(ObservableSensitivity(o.name, o.kind, obs_base[i], d_obs[i]) for i, o in enumerate(obs))
    return SensitivityResult(b0.name, tuple((p, entries[p].value, entries[p].unit) for p in params), modes_out, obs_out)
