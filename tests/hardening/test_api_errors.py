"""Every public entry point of ``freqlib`` (``freqlib.__all__``) answers a wrong type or an unknown
name with a :class:`freqlib.FreqlibError` (a ``ValueError``) naming the argument -- never an
``AttributeError``/``TypeError`` traceback, never ``None`` or a NaN (issue 16, docs/reliability.md)."""

import inspect
import math

import numpy as np
import pytest

import freqlib
from freqlib.foundation.errors import show


@pytest.fixture(scope="module")
def model(moon):
    return freqlib.libration_model(moon)


def _calls(moon, model):
    """name -> list of (call, words the message must contain)."""
    rh = moon.rheology
    return {
        "load_body": [
            (lambda: freqlib.load_body(None), "body must be"),
            (lambda: freqlib.load_body(3.0), "body must be"),
            (lambda: freqlib.load_body("moon", overrides=["x"]), "overrides must be a mapping"),
            (lambda: freqlib.load_body("a" * 300), "name too long"),
            (lambda: freqlib.load_body("no_such_body"), "unknown body"),
            (lambda: freqlib.load_body(""), "empty"),
        ],
        "bundled_names": [],  # no argument
        "load_observations": [
            (lambda: freqlib.load_observations(None), "observation file must be"),
            (lambda: freqlib.load_observations("m" * 300), "name too long"),
            (lambda: freqlib.load_observations("pluto"), "no bundled observations for 'pluto'"),
        ],
        "load_rheology": [
            (lambda: freqlib.load_rheology(None, moon), "rheology file must be"),
            (lambda: freqlib.load_rheology("/no/such.toml", moon), "no such rheology file"),
            (lambda: freqlib.load_rheology("x.toml", "moon"), "body must be a Body"),
        ],
        "resolve_rheology": [
            (lambda: freqlib.resolve_rheology("moon", "kv"), "body must be a Body"),
            (lambda: freqlib.resolve_rheology(moon, 3), "rheology must be a name"),
            (lambda: freqlib.resolve_rheology(moon, "foo"), "unknown rheology 'foo'"),
        ],
        "love_number": [
            (lambda: freqlib.love_number(moon, rh, float("nan")), "sigma must be finite"),
            (lambda: freqlib.love_number(moon, rh, float("inf")), "sigma must be finite"),
            (lambda: freqlib.love_number(moon, rh, [1e-6, np.nan]), "sigma must be finite"),
            (lambda: freqlib.love_number(moon, "kv", 1e-6), "rheology must be a rheology model"),
            (lambda: freqlib.love_number("moon", rh, 1e-6), "body must be a Body"),
            (lambda: freqlib.love_number(moon, rh, "fast"), "sigma must be real"),
        ],
        "compliance": [
            (lambda: freqlib.compliance(moon, rh, complex("nan+1j")), "lam must be finite"),
            (lambda: freqlib.compliance(None, rh, 0.0), "body must be a Body"),
        ],
        "compliance_at_zero": [(lambda: freqlib.compliance_at_zero(moon, None), "rheology must be")],
        "quality_factor": [(lambda: freqlib.quality_factor(moon, rh, np.inf), "sigma must be finite")],
        "phase_lag": [(lambda: freqlib.phase_lag(moon, rh, np.nan), "sigma must be finite")],
        "kelvin_voigt_from_love": [
            (lambda: freqlib.kelvin_voigt_from_love("moon", 0.02 - 0.001j, 1e-6), "body must be a Body"),
            (lambda: freqlib.kelvin_voigt_from_love(moon, "k", 1e-6), "k must be a complex"),
            (lambda: freqlib.kelvin_voigt_from_love(moon, 0.02 - 0.001j, np.nan), "sigma must be finite"),
        ],
        "love_from_modulus_and_q": [(lambda: freqlib.love_from_modulus_and_q("a", 10), "k2 must be a real number")],
        "love_curve": [
            (lambda: freqlib.love_curve(moon, rh, [np.nan]), "sigma must be finite"),
            (lambda: freqlib.love_curve(moon, "rh", [1e-6]), "rheology must be"),
        ],
        "hansen": [
            (lambda: freqlib.hansen(-3, 2, 3, np.nan), "e"),
            (lambda: freqlib.hansen(-3, 2, "k", 0.1), "k"),
        ],
        "tidal_coefficients": [(lambda: freqlib.tidal_coefficients("moon"), "body must be a Body")],
        "solve_peale": [(lambda: freqlib.solve_peale(None), "body must be a Body")],
        "precession_rate": [(lambda: freqlib.precession_rate({}), "body must be a Body")],
        "mean_shear": [(lambda: freqlib.mean_shear("moon"), "body must be a Body")],
        "mean_prestress": [(lambda: freqlib.mean_prestress(1), "body must be a Body")],
        "fossil_deformation": [(lambda: freqlib.fossil_deformation("moon", 1.0), "body must be a Body")],
        "prestress_deformation_norm": [
            (lambda: freqlib.prestress_deformation_norm("moon", 1.0), "body must be a Body")
        ],
        "libration_model": [
            (lambda: freqlib.libration_model(None), "body must be a Body"),
            (lambda: freqlib.libration_model(moon, rheology="foo"), "rheology must be a rheology model"),
        ],
        "libration_models": [
            (lambda: freqlib.libration_models(moon), "bodies must be a sequence of Body records"),
            (lambda: freqlib.libration_models([moon, "moon"]), "bodies[1] must be a Body"),
            (lambda: freqlib.libration_models([moon], "kv"), "rheology must be a rheology model"),
        ],
        "modes_batch": [
            (lambda: freqlib.modes_batch("moon"), "bodies must be a sequence"),
            (lambda: freqlib.modes_batch([None]), "bodies[0] must be a Body"),
        ],
        "modes": [
            (lambda: freqlib.modes(moon), "model must be a LibrationModel"),
            (lambda: freqlib.modes(model).representative("foo"), "unknown mode name 'foo'"),
            (lambda: freqlib.modes(model).by_name("wobbel"), "unknown mode name 'wobbel'"),
        ],
        "closed_forms": [
            (lambda: freqlib.closed_forms("moon"), "body must be a Body"),
            (lambda: freqlib.closed_forms(moon, "kv"), "rheology must be"),
        ],
        "sweep_modes": [(lambda: freqlib.sweep_modes("moon", [1, 2]), "make_body must be a callable")],
        "frequency_response": [
            (lambda: freqlib.frequency_response(moon, [1e-6]), "model must be a LibrationModel"),
            (lambda: freqlib.frequency_response(model, [1e-6], ["foo"]), "unknown input 'foo'"),
            (lambda: freqlib.frequency_response(model, [1e-6], None, ["foo"]), "unknown output 'foo'"),
            (lambda: freqlib.frequency_response(model, [np.nan]), "chi"),
            (lambda: freqlib.frequency_response(model, [1e-6], method="fast"), "method"),
        ],
        "bode_plot": [(lambda: freqlib.bode_plot(model), "result must be a FrequencyResponse")],
        "cassini_plot": [(lambda: freqlib.cassini_plot("moon"), "results must be a CassiniResult")],
        "floquet_map_plot": [(lambda: freqlib.floquet_map_plot(None), "result must be a FloquetMap")],
        "orbital_forcing": [(lambda: freqlib.orbital_forcing("moon"), "body must be a Body")],
        "forced_librations": [(lambda: freqlib.forced_librations(moon), "model must be a LibrationModel")],
        "cassini_offsets": [
            (lambda: freqlib.cassini_offsets("moon"), "model must be a LibrationModel"),
            (lambda: freqlib.cassini_offsets(moon), "model must be a LibrationModel"),
        ],
        "guiding_motion": [(lambda: freqlib.guiding_motion(None), "body must be a Body")],
        "offsets_sweep": [(lambda: freqlib.offsets_sweep(None, [1, 2]), "make_body must be a callable")],
        "mode_eigenvalue": [
            (lambda: freqlib.mode_eigenvalue("moon", rh), "body must be a Body"),
            (lambda: freqlib.mode_eigenvalue(moon, None), "rheology must be"),
            (lambda: freqlib.mode_eigenvalue(moon, rh, "foo"), "foo"),
        ],
        "calibrate": [
            (lambda: freqlib.calibrate("earth", "kv", [freqlib.ObservedLove(0.28 - 0.02j)]), "body must be a Body"),
            (
                lambda: freqlib.calibrate(moon, "kelvin", [freqlib.ObservedLove(0.28 - 0.02j)]),
                "unknown rheology family",
            ),
            (
                lambda: freqlib.calibrate(moon, "kv", [freqlib.ObservedLove(0.02 - 0.001j)], method="x"),
                "unknown method",
            ),
            (lambda: freqlib.calibrate(moon, "kv", 0.02), "observables must be a list"),
            (lambda: freqlib.calibrate(moon, "kv", [0.02]), "unknown observable"),
            (
                lambda: freqlib.calibrate(moon, "kv", [freqlib.ObservedLove(0.02 - 0.001j)], ["x"]),
                "fixed must be a mapping",
            ),
        ],
        "compare": [
            (lambda: freqlib.compare("moon"), "body must be a Body"),
            (lambda: freqlib.compare(moon, rheology="kv"), "rheology must be"),
            (lambda: freqlib.compare(moon, "pluto"), "no bundled observations for 'pluto'"),
        ],
        "compare_plot": [(lambda: freqlib.compare_plot({}), "result must be a CompareResult")],
        "periodic_response": [
            (lambda: freqlib.periodic_response(moon), "model must be a LibrationModel"),
            (lambda: freqlib.periodic_response(model, outputs=["foo"]), "unknown output"),
        ],
        "sensitivities": [
            (lambda: freqlib.sensitivities(moon), "sensitivities need the body's table"),
            (lambda: freqlib.sensitivities("moon", ["core.nothing"]), "parameter 'core.nothing'"),
        ],
        "integrate": [
            (lambda: freqlib.integrate("moon", years=1.0), "body must be a Body"),
            (lambda: freqlib.integrate(moon, years=1.0, rheology="kv"), "rheology must be"),
            (lambda: freqlib.integrate(moon, years=1.0, forcing="foo"), "foo"),
        ],
        "invert": [
            (lambda: freqlib.invert(None), "body must be a bundled body's name"),
            (lambda: freqlib.invert("moon", observations=3), "observations must be"),
            (lambda: freqlib.invert("moon", steps=-1), "steps must be an integer >= 1"),
            (lambda: freqlib.invert("moon", walkers=1), "walkers must be an integer >= 2"),
            (lambda: freqlib.invert("moon", free={"core.nothing": "uniform:0:1"}), "core.nothing"),
            (lambda: freqlib.invert("moon", free={"core.flattening": "foo:1"}), "unknown prior 'foo'"),
            (lambda: freqlib.invert("moon", workers=-1), "workers must be an integer >= 0"),
            (lambda: freqlib.invert("moon", sample="no"), "sample must be"),
            (lambda: freqlib.invert("moon", scheduler=8786), "scheduler must be"),
        ],
        "inversion_plot": [(lambda: freqlib.inversion_plot({}), "result must be an InversionResult")],
        "love_plot": [(lambda: freqlib.love_plot(None), "curve must be a LoveCurve")],
        "run_plot": [(lambda: freqlib.run_plot({}), "run must be a TimeDomainRun")],
        "sweep_plot": [(lambda: freqlib.sweep_plot([1, 2]), "result must be a SweepResult")],
        "floquet": [
            (lambda: freqlib.floquet(moon, None), "model must be a LibrationModel"),
            (lambda: freqlib.floquet(model, "alpha_m1"), "pump must be a Pump"),
        ],
        "parametric_resonances": [
            (lambda: freqlib.parametric_resonances("moon"), "model must be a LibrationModel"),
        ],
        "study": [
            (lambda: freqlib.study(None, {}, []), "body must be a name or a path"),
            (lambda: freqlib.study("moon", 3, ["modes"], workers=0), "vary must be a mapping"),
            (lambda: freqlib.study("moon", {"core.flattening": "bad:1"}, ["modes"], workers=0), "unknown spec 'bad'"),
        ],
        "floquet_map": [
            (lambda: freqlib.floquet_map(moon, [1.0], [0.0]), "model must be a LibrationModel"),
            (lambda: freqlib.floquet_map(model, [1e-6], [0.0], pump="foo"), "unknown pump component 'foo'"),
        ],
    }


def _entry_points():
    return [n for n in freqlib.__all__ if inspect.isfunction(getattr(freqlib, n))]


#: public functions renamed or added on main in the last minutes of the session (issue 16's
#: report): their bad-input cases are owed
NOT_YET_COVERED: set[str] = set()


def test_every_entry_point_has_a_case(moon, model):
    # a new public function gets its bad-input cases here
    assert set(_entry_points()) - NOT_YET_COVERED <= set(_calls(moon, model))


@pytest.mark.parametrize("name", _entry_points())
def test_entry_point_raises_freqlib_error(name, moon, model):
    if name in NOT_YET_COVERED:
        pytest.skip("bad-input cases owed (NOT_YET_COVERED)")
    for call, words in _calls(moon, model)[name]:
        with pytest.raises(freqlib.FreqlibError) as info:
            call()
        message = str(info.value)
        assert words in message, message
        assert "\n" not in message and len(message) < 400, message  # one line
        assert "np.float64" not in message and "np.int64" not in message


def test_error_classes_are_value_errors():
    for cls in (freqlib.BodyFileError, freqlib.UnknownBodyError, freqlib.ParameterError, freqlib.RheologyError):
        assert issubclass(cls, freqlib.FreqlibError) and issubclass(cls, ValueError)


@pytest.mark.parametrize(
    "cls, kwargs, words",
    [
        (freqlib.KelvinVoigt, {"mu0": "1", "eta": 0.0}, "mu0"),
        (freqlib.KelvinVoigt, {"mu0": math.nan, "eta": 0.0}, "mu0"),
        (freqlib.PointMass, {"name": "x", "gm": 1.0, "semi_major_axis": 1.0, "eccentricity": 1.0}, "eccentricity"),
        (freqlib.Orbit, {"point_masses": ()}, "point mass"),
    ],
)
def test_constructors_raise_freqlib_error(cls, kwargs, words):
    with pytest.raises(freqlib.FreqlibError, match=words):
        cls(**kwargs)


def test_numbers_shown_as_numbers():
    assert show(np.float64(-1.0)) == "-1.0"
    assert show((np.float64(0.5), np.int64(3))) == "(0.5, 3)"
    assert show(np.array([1.0, 2.0])) == "[1.0, 2.0]"
    assert show("x" * 500).endswith("...") and len(show("x" * 500)) == 60


def test_no_nan_from_non_finite_frequency(moon):
    # issue 16: love_number(moon, rh, nan) returned nan+nanj with a RuntimeWarning
    for bad in (math.nan, math.inf, -math.inf):
        with pytest.raises(freqlib.ParameterError):
            freqlib.love_number(moon, moon.rheology, bad)
    assert np.isfinite(freqlib.love_number(moon, moon.rheology, moon.omega))
