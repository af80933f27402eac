"""Rheology specifications in TOML: ``[rheology]`` of a body table, or a
rheology file (``freqlib-rheology/1``, written by ``freqlib calibrate --save``).

``model`` is one of ``kelvin_voigt`` (alias ``kv``), ``maxwell``, ``voigt``,
``andrade``, ``rigid``.  Parameters are given either in SI (the seed's scaled
units: moduli in ``1/s2``, viscosities in ``1/s``) under the model's field
names, or nondimensional by ω under the keys of the model's
``nondimensional()`` (``mu0_over_omega2``, ``eta_over_omega``, ...).
Kelvin-Voigt also accepts a calibration (eq k2dt) from a Love number at a
frequency (``frequency = "diurnal"`` -- the default -- or a rate entry):
``love_k2`` with ``quality_factor`` or ``love_k2_over_q``, or ``love_re`` with
``love_im``; or its characteristic time: ``tau_omega`` with
``eta_over_omega``, or ``mu0_plus_gamma`` with ``tau`` (then μ0 = (γ+μ0) - γ).
See ``docs/body-schema.md``.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from freqlib.bodies.records import require_body
from freqlib.catalogue.tomlvalues import TomlReader, check_path_argument, is_file, parse_toml, read_text_file
from freqlib.foundation.errors import BodyFileError, FreqlibError, ParameterError, show, type_name
from freqlib.rheology import Andrade, GeneralizedMaxwell, GeneralizedVoigt, KelvinVoigt, Rigid
from freqlib.rheology.base import RheologyModel

RHEOLOGY_SCHEMA = "freqlib-rheology/1"
MODELS: dict[str, type[RheologyModel]] = {
    "kelvin_voigt": KelvinVoigt,
    "kv": KelvinVoigt,
    "maxwell": GeneralizedMaxwell,
    "voigt": GeneralizedVoigt,
    "andrade": Andrade,
    "rigid": Rigid,
}
_KV_FORMS = {
    "love_k2_q": ("love_k2", "quality_factor"),
    "love_k2_k2q": ("love_k2", "love_k2_over_q"),
    "love_complex": ("love_re", "love_im"),
    "mu0_plus_gamma": ("mu0_plus_gamma", "tau"),
    "tau_omega": ("tau_omega", "eta_over_omega"),
    "si": ("mu0", "eta"),
    "nondimensional": ("mu0_over_omega2", "eta_over_omega"),
}
_DIMS = {"tau": "time", "tau_a": "time", "alpha": "1"}


def _si_dimension(field: str) -> str:
    if field in _DIMS:
        return _DIMS[field]
    return "modulus" if field.startswith("mu") else "viscosity"


def _kv(tab: Mapping[str, Any], section: str, reader: TomlReader, body) -> KelvinVoigt:
    from freqlib.bodies.derived import gravitational_modulus
    from freqlib.rheology.love import kelvin_voigt_from_love, love_from_modulus_and_q

    for form, keys in _KV_FORMS.items():
        if all(k in tab for k in keys) and (form != "nondimensional" or "tau_omega" not in tab):
            break
    else:
        options = " | ".join("+".join(k) for k in _KV_FORMS.values())
        raise reader.fail(f"[{section}]", f"Kelvin-Voigt needs one of: {options}")
    allowed = {"model", "note", *keys} | ({"frequency"} if form.startswith("love") else set())
    reader.check_keys(tab, section, allowed)
    g = lambda k, **kw: reader.quantity(tab, section, k, "1", **kw)  # noqa: E731
    omega = body.omega
    if form.startswith("love"):
        freq = tab.get("frequency", "diurnal")
        if freq == "diurnal":
            sigma = omega
        elif isinstance(freq, dict):
            sigma = reader.quantity(tab, section, "frequency", "rate", positive=True)
        else:
            raise reader.fail(f"{section}.frequency", f'must be "diurnal" or a rate entry, got {show(freq)}')
        if form == "love_complex":
            k = complex(g("love_re", positive=True), g("love_im"))
        else:
            k2 = g("love_k2", positive=True)
            q = g("quality_factor", positive=True) if form == "love_k2_q" else k2 / g("love_k2_over_q", positive=True)
            k = love_from_modulus_and_q(k2, q)
        return kelvin_voigt_from_love(body, k, sigma)
    if form == "mu0_plus_gamma":
        s = reader.quantity(tab, section, "mu0_plus_gamma", "modulus", positive=True)
        tau = reader.quantity(tab, section, "tau", "time", nonnegative=True)
        return KelvinVoigt(mu0=s - gravitational_modulus(body), eta=s * tau)
    if form == "tau_omega":
        eta = g("eta_over_omega", nonnegative=True) * omega
        tau = g("tau_omega", positive=True) / omega
        return KelvinVoigt(mu0=eta / tau - gravitational_modulus(body), eta=eta)
    if form == "si":
        return KelvinVoigt(
            mu0=reader.quantity(tab, section, "mu0", "modulus"), eta=reader.quantity(tab, section, "eta", "viscosity")
        )
    return KelvinVoigt.from_nondimensional(
        omega, mu0_over_omega2=g("mu0_over_omega2"), eta_over_omega=g("eta_over_omega")
    )


def _field_type(cls, name: str):
    return next((f.type for f in dataclasses.fields(cls) if f.name == name), None)


def parse_rheology(tab: Mapping[str, Any], section: str, reader: TomlReader, body):
    """Build the rheology described by ``tab`` (a ``[rheology]``-like table) for ``body``."""
    model = reader.plain(tab, section, "model", str, required=True)
    cls = MODELS.get(model)
    if cls is None:
        raise reader.fail(f"{section}.model", f"unknown rheology {show(model)} (accepted: {', '.join(MODELS)})")
    try:
        if cls is Rigid:
            reader.check_keys(tab, section, {"model", "note"})
            return Rigid()
        if cls is KelvinVoigt:
            return _kv(tab, section, reader, body)
        fields = [f.name for f in dataclasses.fields(cls)]
        # SI parameters under the field names (alpha is dimensionless: it does not decide the form)
        if any(f in tab for f in fields if _si_dimension(f) != "1"):
            reader.check_keys(tab, section, {"model", "note", *fields})
            kw: dict[str, float | tuple[float, ...]] = {}
            for f in fields:
                if f in tab and isinstance(tab[f], dict) and isinstance(tab[f].get("value"), list):
                    kw[f] = reader.quantity_list(tab, section, f, _si_dimension(f))
                elif f in tab:
                    kw[f] = reader.quantity(tab, section, f, _si_dimension(f))
            return cls(**kw)
        keys = [k for k in tab if k not in ("model", "note")]
        # an element list of one element may be a number (then it is a settable entry, rheology.KEY)
        lists = {key for f, key, _ in cls._SCALING if "tuple" in str(_field_type(cls, f))}
        kw = {}
        for k in keys:
            entry = tab[k]
            if isinstance(entry, dict) and isinstance(entry.get("value"), list):
                kw[k] = reader.quantity_list(tab, section, k, "1")
            elif k in lists:
                kw[k] = (reader.quantity(tab, section, k, "1"),)
            else:
                kw[k] = reader.quantity(tab, section, k, "1")
        return cls.from_nondimensional(body.omega, **kw)
    except TypeError as exc:
        raise reader.fail(f"[{section}]", f"bad parameters for {model}: {exc}") from None
    except FreqlibError as exc:
        if str(exc).startswith(reader.source):
            raise
        raise reader.fail(f"[{section}]", str(exc)) from None


def load_rheology(path: str | os.PathLike, body):
    """Read a rheology file (``schema = "freqlib-rheology/1"`` and a ``[rheology]`` table)."""
    path = check_path_argument(path, "rheology file")
    require_body(body)
    p = Path(path)
    doc = parse_toml(read_text_file(path, "rheology file"), path)
    reader = TomlReader(str(p))
    schema = reader.plain(doc, "", "schema", str, required=True)
    if schema != RHEOLOGY_SCHEMA:
        raise reader.fail("schema", f"expected {show(RHEOLOGY_SCHEMA)}, got {show(schema)}")
    return parse_rheology(reader.table(doc, "rheology"), "rheology", reader, body)


def rheology_toml(model: str, parameters: Mapping[str, Any], *, source: str, title: str = "") -> str:
    """A rheology file (``schema = "freqlib-rheology/1"``) of nondimensional ``parameters`` (the keys
    of the model's ``nondimensional()``; floats or sequences of floats), each with unit ``"1"`` and
    ``source``; ``title`` becomes a comment line.  Written by ``tomli_w`` (strings escaped, floats
    as their shortest round-tripping repr), so :func:`load_rheology` reads back exactly these values."""
    import tomli_w

    if model not in MODELS:
        raise FreqlibError(f"rheology_toml: unknown model {show(model)} (known: {', '.join(MODELS)})")
    table: dict[str, Any] = {"model": model}
    for key, v in parameters.items():
        value = [float(x) for x in v] if isinstance(v, (list, tuple)) else float(v)
        table[key] = {"value": value, "unit": "1", "source": source}
    comment = "# " + " ".join(title.split()) + "\n" if title.strip() else ""
    return comment + tomli_w.dumps({"schema": RHEOLOGY_SCHEMA, "rheology": table})


def resolve_rheology(body, spec: str | None):
    """The rheology named by ``spec`` for ``body``: ``None`` (the body's default),
    a name of the body's ``[rheologies]``, ``rigid``, or a path to a rheology file."""
    require_body(body)
    if spec is not None and not isinstance(spec, str):
        raise ParameterError(f"rheology must be a name or a path (str) or None, got {type_name(spec)} {show(spec)}")
    if spec is None or spec == "default":
        return body.rheology
    if spec in body.rheologies:
        return body.rheologies[spec]
    if spec == "rigid":
        return Rigid()
    if spec.endswith(".toml") or os.sep in spec or is_file(Path(spec)):
        return load_rheology(spec, body)
    names = ", ".join(["default", "rigid", *body.rheologies])
    raise BodyFileError(
        f"unknown rheology {show(spec)} for body {show(body.name)} (available: {names}; or a rheology file)"
    )
