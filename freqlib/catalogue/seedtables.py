"""The seed's Tables 1 and 2 (and footnote mol) recomputed.

For each body whose table has ``[seed.table1]`` and ``[seed.table2]``, the
inputs the seed used (its Table 1 row: m, R, I∘/(mR²), k2 and Q -- or the
complex k of the caption --; its Table 2 sidereal period and the gravity data
it cites) replace the body's own, and the columns are recomputed:

* R_I/R = sqrt(5 I∘/(2 m R²))  and  k_f ≈ (3/2)(R_I/R)^5      (Table rheo, eq kf)
* 2π/√γ with γ of eq gm, 2π/√μ0 and 1/η from eq k2dt at σ = ω  (Table 2)
* τ = η/(γ + μ0) (eq tauKV) and ‖B̄ - B_{0,m}‖ = ‖F̄ - γB̄‖/μ0  (Table 2, eq BKov1)
* μ_mol = (15/(152π)) (m/R_I) μ0, η_mol = (15/(152π)) (m/R_I) η  (footnote mol)

Each row carries the seed's printed values and the relative differences.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, TypedDict

from freqlib.bodies.derived import gravitational_modulus, inertial_radius, stokes_to_deformation
from freqlib.bodies.records import Body
from freqlib.catalogue.bodyfile import load_body
from freqlib.foundation.constants import G
from freqlib.foundation.errors import BodyFileError
from freqlib.foundation.results import Result
from freqlib.foundation.units import to_si
from freqlib.rheology.love import kelvin_voigt_from_love, love_from_modulus_and_q
from freqlib.tides.prestress import prestress_deformation_norm

#: Column key -> (seed group, seed key, dimension, scale from SI to the column's unit)
TABLE_BODIES = ("moon", "mercury", "earth", "mars")  #: the seed's row order

COLUMNS: dict[str, tuple[str, str, str, float]] = {
    "RI_over_R": ("table1", "RI_over_R", "1", 1.0),
    "kf": ("table1", "kf", "1", 1.0),
    "T_gamma_hours": ("table2", "T_gamma", "time", 1.0 / 3600.0),
    "T_mu0_hours": ("table2", "T_mu0", "time", 1.0 / 3600.0),
    "inv_eta_s": ("table2", "inv_eta", "time", 1.0),
    "tau_min": ("table2", "tau", "time", 1.0 / 60.0),
    "B_minus_B0": ("table2", "B_minus_B0", "1", 1.0),
    "mu_mol_GPa": ("molecular", "mu", "pressure", 1e-9),
    "eta_mol_Pa_s": ("molecular", "eta", "dynvisc", 1.0),
}


def seed_value(body: Body, group: str, key: str, dimension: str) -> float | None:
    """A value of the body table's ``[seed.<group>]`` in SI, or ``None`` if absent."""
    entry = body.seed.get(group, {}).get(key)
    if entry is None:
        return None
    try:
        return to_si(entry["value"], entry["unit"], dimension)
    except (KeyError, TypeError) as exc:
        raise BodyFileError(f"{body.source}: seed.{group}.{key}: {exc}") from None


def _required(body: Body, group: str, key: str, dimension: str = "1") -> float:
    value = seed_value(body, group, key, dimension)
    if value is None:
        raise BodyFileError(f"{body.source}: seed.{group}.{key}: missing")
    return value


def table_inputs(body: Body) -> Body:
    """The body with the seed's Table 1/2 inputs substituted (see module docstring)."""
    t = lambda key, dim="1": _required(body, "table1", key, dim)  # noqa: E731
    u = lambda key, dim="1": _required(body, "table2", key, dim)  # noqa: E731
    if (
        seed_value(body, "table1", "mass", "mass") is None
        or seed_value(body, "table2", "sidereal_period", "time") is None
    ):
        raise BodyFileError(f"{body.source}: no [seed.table1]/[seed.table2] inputs")
    moment = t("moment")
    c22 = math.hypot(u("c22"), seed_value(body, "table2", "s22", "1") or 0.0)
    b = body.replace(
        gm=t("mass", "mass") * G,
        radius=t("radius", "length"),
        moment=moment,
        omega=2.0 * math.pi / u("sidereal_period", "time"),
        b_bar=stokes_to_deformation(u("c20"), c22, moment),
        gravitational_modulus=None,
    )
    if seed_value(body, "table1", "love_re", "1") is not None:
        k = complex(t("love_re"), t("love_im"))
    else:
        k = love_from_modulus_and_q(t("k2"), t("Q"))
    return b.replace(rheology=kelvin_voigt_from_love(b, k, b.omega))


def table_row(body: Body) -> dict[str, Any]:
    """One row of the seed's Tables 1-2 recomputed for ``body`` (keys as :data:`COLUMNS`)."""
    b = table_inputs(body)
    kv = b.rheology
    gamma = gravitational_modulus(b)
    ri = inertial_radius(b)
    mol = 15.0 / (152.0 * math.pi) * (b.gm / G) / ri
    ours = {
        "RI_over_R": ri / b.radius,
        "kf": 1.5 * (ri / b.radius) ** 5,
        "T_gamma_hours": 2.0 * math.pi / math.sqrt(gamma) / 3600.0,
        "T_mu0_hours": 2.0 * math.pi / math.sqrt(kv.mu0) / 3600.0,
        "inv_eta_s": 1.0 / kv.eta,
        "tau_min": kv.tau(gamma) / 60.0,
        "B_minus_B0": prestress_deformation_norm(b, kv.mu0),
        "mu_mol_GPa": mol * kv.mu0 / 1e9,
        "eta_mol_Pa_s": mol * kv.eta,
    }
    seed = {}
    for col, (group, key, dim, scale) in COLUMNS.items():
        v = seed_value(body, group, key, dim)
        seed[col] = None if v is None else v * scale
    rel = {c: (None if seed[c] is None else (ours[c] - seed[c]) / seed[c]) for c in ours}
    return {"body": body.name, **ours, "seed": seed, "rel_diff": rel}


def seed_table_rows(names: list[str] | None = None) -> list[dict[str, Any]]:
    """Rows for the bundled bodies that carry the seed's Table 1-2 inputs."""
    rows = []
    for name in names or TABLE_BODIES:
        body = load_body(name)
        if "table1" in body.seed and "table2" in body.seed:
            rows.append(table_row(body))
    return rows


class ColumnsDict(TypedDict):
    """One value per column of :data:`COLUMNS` (null: the seed prints none)."""

    RI_over_R: float
    kf: float
    T_gamma_hours: float
    T_mu0_hours: float
    inv_eta_s: float
    tau_min: float
    B_minus_B0: float
    mu_mol_GPa: float
    eta_mol_Pa_s: float


class SeedTableRowDict(ColumnsDict):
    """A row of :func:`table_row`: freqlib's columns, the seed's printed values, their relative differences."""

    body: str
    seed: ColumnsDict
    rel_diff: ColumnsDict


class SeedTablesDict(TypedDict):
    rows: list[SeedTableRowDict]


@dataclass(frozen=True)
class SeedTables(Result):
    """The seed's Tables 1-2 recomputed (:func:`seed_tables`; ``freqlib tables``): rows of :func:`table_row`."""

    rows: tuple[dict[str, Any], ...]

    json_type = SeedTablesDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)

    def table_rows(self) -> list[list[Any]]:
        """(body, column, freqlib, seed, relative difference) per body and column of :data:`COLUMNS`."""
        return [[r["body"], c, r[c], r["seed"][c], r["rel_diff"][c]] for r in self.rows for c in COLUMNS]

    def to_dict(self) -> dict:
        return {"rows": list(self.rows)}


def seed_tables(names: list[str] | None = None) -> SeedTables:
    """:func:`seed_table_rows` as a :class:`SeedTables` result."""
    return SeedTables(tuple(seed_table_rows(names)))
