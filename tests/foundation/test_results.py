"""The result protocol (docs/api.md): every public result is a frozen dataclass whose ``to_dict()``
``json.dumps`` accepts as it is, with the keys the command line prints; its JSON Schema is derived
from the class and accepts the real output (checked by jsonschema)."""

from __future__ import annotations

import dataclasses
import json
import math

import jsonschema
import numpy as np
import pytest

import freqlib
from freqlib.foundation.results import Result, jsonable, schema_of


@pytest.fixture(scope="module")
def moon():
    return freqlib.load_body("moon")


@pytest.fixture(scope="module")
def model(moon):
    return freqlib.libration_model(moon)


def _results(moon, model):
    from freqlib.calibration.fit import ObservedPeriod, ObservedQ, calibrate
    from freqlib.cassini.offsets import cassini_offsets, offsets_sweep
    from freqlib.catalogue.summary import body_summary
    from freqlib.freemodes.sweep import sweep_modes
    from freqlib.linear.forced import forced_librations
    from freqlib.linear.response import frequency_response

    earth = freqlib.load_body("earth")
    mercury = freqlib.load_body("mercury")
    fr = frequency_response(model, [1e-7, 2e-7], ["s22"], ["alpha_m3"])
    return {
        "FrequencyResponse": fr,
        "FrequencyResponse(compared)": fr.compared_to(fr),
        "LoveCurve": freqlib.love_curve(moon, moon.rheology, [0.0, moon.omega]),
        "Modes": freqlib.modes(model),
        "ClosedForms": freqlib.closed_forms(moon),
        "TidalCoefficients": freqlib.tidal_coefficients(moon),
        "SweepResult": sweep_modes(lambda v: moon.with_core(flattening=v), [2e-4, 3e-4], param="f_c"),
        "ForcedLibrations": forced_librations(model),
        "CassiniResult": cassini_offsets(freqlib.libration_model(mercury)),
        "OffsetsSweep": offsets_sweep(lambda v: mercury.with_core(flattening=v), [1e-4, 1.2e-4], param="f_c"),
        "GuidingMotion": freqlib.guiding_motion(mercury),
        "CalibrationResult": calibrate(earth, "kv", [ObservedPeriod(433 * 86400.0), ObservedQ(127.0)]),
        "Quantity": body_summary(moon)[0],
    }


#: the keys the command line prints (docs/cli.md) for the results a command emits as they are
CLI_KEYS = {
    "FrequencyResponse": {"body", "method", "chi_over_omega", "responses", "omega_rad_per_s"},
    "LoveCurve": {"k0", "sigma_over_omega", "k_re", "k_im", "q", "phase_lag_rad"},
    "Modes": {"body", "modes", "wobble_axis_ratio", "all_eigenvalues", "warnings"},
    "SweepResult": {"param", "values", "modes", "formula", "warnings"},
    "ForcedLibrations": {"body", "mean_motion_rad_per_s", "tol", "harmonics"},
    "CassiniResult": {"body", "direct", "formula", "rel_diff"},
    "OffsetsSweep": {"body", "param", "sweep"},
    "CalibrationResult": {"family", "parameters", "observables", "covariance", "predicted"},
}


@pytest.fixture(scope="module")
def results(moon, model):
    return _results(moon, model)


NAMES = [
    "FrequencyResponse",
    "FrequencyResponse(compared)",
    "LoveCurve",
    "Modes",
    "ClosedForms",
    "TidalCoefficients",
    "SweepResult",
    "ForcedLibrations",
    "CassiniResult",
    "OffsetsSweep",
    "GuidingMotion",
    "CalibrationResult",
    "Quantity",
]


@pytest.mark.parametrize("name", NAMES)
def test_result_is_a_frozen_dataclass_and_json_native(results, name):
    r = results[name]
    assert isinstance(r, Result) and dataclasses.is_dataclass(r)
    field = dataclasses.fields(r)[0].name
    with pytest.raises(dataclasses.FrozenInstanceError):
        setattr(r, field, None)
    d = r.to_dict()
    assert json.loads(json.dumps(d, allow_nan=False)) == d  # as it is: no encoder, no NaN
    assert CLI_KEYS.get(name.split("(")[0], set()) <= set(d)


@pytest.mark.parametrize("name", NAMES)
def test_schema_derived_from_the_class_accepts_the_output(results, name):
    r = results[name]
    jsonschema.validate(r.to_dict(), type(r).json_schema())


def test_derived_schema_can_fail(results):
    d = results["ForcedLibrations"].to_dict()
    d["harmonics"][0]["amplitude_arcsec"] = "large"
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(d, type(results["ForcedLibrations"]).json_schema())
    d = results["FrequencyResponse"].to_dict()
    d["undocumented"] = 1
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(d, type(results["FrequencyResponse"]).json_schema())


def test_every_exported_result_type_is_a_result():
    exported = [getattr(freqlib, n) for n in freqlib.__all__]
    returned = [
        freqlib.FrequencyResponse,
        freqlib.LoveCurve,
        freqlib.Modes,
        freqlib.TidalCoefficients,
        freqlib.CassiniResult,
        freqlib.GuidingMotion,
        freqlib.CalibrationResult,
        freqlib.FloquetMap,
        freqlib.TimeDomainRun,
    ]
    for cls in returned:
        assert cls in exported and issubclass(cls, Result), cls


def test_jsonable_rules():
    assert jsonable({"z": 1 - 2j, "a": np.array([1.0, np.inf]), "n": np.int64(3), "b": np.bool_(True)}) == {
        "z": {"re": 1.0, "im": -2.0},
        "a": [1.0, None],
        "n": 3,
        "b": True,
    }
    assert jsonable((math.nan,)) == [None]
    with pytest.raises(TypeError):
        jsonable(object())
    assert schema_of(float | None) == {"anyOf": [{"type": ["number", "null"]}, {"type": "null"}]}


def _all_result_classes() -> list[type]:
    import importlib
    import pkgutil

    for m in pkgutil.walk_packages(freqlib.__path__, "freqlib."):
        if not m.name.endswith("__main__"):
            importlib.import_module(m.name)
    out, todo = [], list(Result.__subclasses__())
    while todo:
        cls = todo.pop()
        out.append(cls)
        todo += cls.__subclasses__()
    return sorted(out, key=lambda c: f"{c.__module__}.{c.__qualname__}")


RESULT_CLASSES = _all_result_classes()


@pytest.mark.parametrize("cls", RESULT_CLASSES, ids=lambda c: c.__qualname__)
def test_every_result_class_declares_its_json_type(cls):
    import typing

    assert dataclasses.is_dataclass(cls) and cls.__dataclass_params__.frozen, cls
    assert cls.__dict__.get("json_type") is not None, f"{cls.__module__}.{cls.__qualname__} has no json_type"
    assert typing.is_typeddict(cls.json_type)
    schema = cls.json_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    assert schema["type"] == "object" and schema["additionalProperties"] is False


def test_result_classes_are_found():
    names = {c.__name__ for c in RESULT_CLASSES}
    assert {"Modes", "CrossCheck", "ParametricReport", "BodyList", "InversionResult", "StudySummary"} <= names
    assert len(RESULT_CLASSES) >= 44


def _cli_results(moon):
    """The results the commands without a computation of their own print (docs/cli.md)."""
    from freqlib.catalogue.listing import bundled_bodies, package_info
    from freqlib.catalogue.seedtables import seed_tables
    from freqlib.catalogue.summary import summarize_body
    from freqlib.linear.forced import ForcedReport, forced_librations
    from freqlib.parametric.tongues import ParametricReport
    from freqlib.timedomain.crosscheck import Check, CrossCheck

    earth = freqlib.load_body("earth")
    ok = Check("period", 1.0, 1.001, 1e-3, 5e-3, "d")
    bad = Check("decay", 1.0, 1.5, 0.5, 5e-2)
    return {
        "BodyList": bundled_bodies(),
        "PackageInfo": package_info("0.0"),
        "BodySummary": summarize_body(moon),
        "SeedTables": seed_tables(["moon"]),
        "ForcedReport": ForcedReport("keplerian", forced_librations(freqlib.libration_model(moon)).above(1.0)),
        "ParametricReport": ParametricReport(earth.name, earth.omega),
        "CrossCheck": CrossCheck("moon", "kv", free_modes=(ok,), orbit=(bad,)),
    }


def test_cli_results_are_json_native_and_match_their_schema(moon):
    for name, r in _cli_results(moon).items():
        d = r.to_dict()
        assert json.loads(json.dumps(d, allow_nan=False)) == d, name
        jsonschema.validate(d, type(r).json_schema())


def test_cli_results_keep_the_printed_keys(moon):
    r = _cli_results(moon)
    assert [b["name"] for b in r["BodyList"].to_dict()["bodies"]] == freqlib.bundled_names()
    info = r["PackageInfo"].to_dict()
    assert list(info) == ["versions", "tables", "bodies"] and info["versions"]["freqlib"] == "0.0"
    show = r["BodySummary"].to_dict()
    assert show["name"] == "moon" and show["rheology"]["name"] == moon.rheology.name and show["source"] == moon.source
    assert "cassini_state" in show  # the Moon: 1:1 resonance on a precessing orbit (eq peale)
    assert list(r["ForcedReport"].to_dict())[:2] == ["orbit", "body"]
    assert r["ParametricReport"].to_dict() == {
        "body": "earth",
        "omega_rad_per_s": freqlib.load_body("earth").omega,
        "modes": [],
        "warnings": ["earth has no spin-orbit resonance: no orbital forcing table"],
    }
    cc = r["CrossCheck"].to_dict()
    assert [row["kind"] for row in cc["free_modes"] + cc["forced"]] == ["free mode", "orbit"]
    assert cc["all_passed"] is False  # the orbit row fails its 5 % tolerance
