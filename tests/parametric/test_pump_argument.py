"""The pump as a name or a Pump, in floquet and in floquet_map alike (docs/api.md, "One way in")."""

import numpy as np
import pytest

from freqlib.foundation.errors import ParameterError
from freqlib.parametric.floquet import floquet
from freqlib.parametric.maps import floquet_map
from freqlib.parametric.system import harmonic_pump, orbital_pump, pump_component, pump_of


def test_floquet_takes_a_name_or_a_pump(moon_model, moon_modes, sigma):
    by_pump = floquet(moon_model, harmonic_pump("c22", 1e-12, sigma), modes=moon_modes)
    by_name = floquet(moon_model, "c22", chi=sigma, eps=1e-12, modes=moon_modes)
    assert by_name.to_dict() == by_pump.to_dict()  # the same pump: the same numbers


def test_floquet_map_takes_a_pump_or_a_name(moon_model, sigma):
    chi = sigma * np.array([1.0, 2.0])
    by_name = floquet_map(moon_model, chi, [0.3], pump="c22", states="longitude", workers=1)
    # a Pump's χ and ε are the grid's: only its component counts
    by_pump = floquet_map(moon_model, chi, [0.3], pump=harmonic_pump("c22", 0.7, 1e-6), states="longitude", workers=1)
    np.testing.assert_array_equal(by_pump.growth_rate, by_name.growth_rate)
    assert by_pump.pump == by_name.pump == "c22"


def test_pump_names_and_their_errors(moon_model, moon):
    p = harmonic_pump("s21", 0.1, 1e-6)
    assert pump_of(moon_model, p) is p
    assert pump_component(p) == "s21" and pump_component("dJ_12") == "dJ_12"
    assert pump_of(moon_model, "orbit").chi == orbital_pump(moon).chi
    with pytest.raises(ParameterError, match="pump must be a Pump"):
        pump_of(moon_model, "alpha_m1")
    with pytest.raises(ParameterError, match="needs chi"):
        pump_of(moon_model, "c22", chi=1e-6)
    with pytest.raises(ParameterError, match="carries its own"):
        pump_of(moon_model, p, eps=0.2)
    with pytest.raises(ParameterError, match="one harmonic"):
        pump_component(orbital_pump(moon))
    with pytest.raises(ParameterError, match="unknown pump component"):
        pump_component("foo")
