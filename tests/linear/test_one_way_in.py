"""One way in: the computations of a body take its model too (docs/api.md, "One way in"), with
the same numbers as the body path."""

import numpy as np
import pytest

import freqlib
from freqlib.foundation.errors import ParameterError


def test_closed_forms_of_a_model_are_those_of_its_body(moon):
    for kw in ({}, {"rigid": True}, {"core": False}):
        model = freqlib.libration_model(moon, **kw)
        assert freqlib.closed_forms(model) == freqlib.closed_forms(moon, moon.rheology, **kw)
    with pytest.raises(ParameterError, match="come from the model"):
        freqlib.closed_forms(model, moon.rheology)
    with pytest.raises(ParameterError, match="come from the model"):
        freqlib.closed_forms(model, core=True)


def test_love_curve_of_a_model(moon):
    sigma = np.array([0.0, 1e-7, moon.omega])
    model = freqlib.libration_model(moon)
    assert freqlib.love_curve(model, sigma).to_dict() == freqlib.love_curve(moon, moon.rheology, sigma).to_dict()
    assert freqlib.love_curve(model, sigma=sigma).to_dict() == freqlib.love_curve(moon, sigma=sigma).to_dict()
    rigid = freqlib.love_curve(freqlib.libration_model(moon, rigid=True), sigma)
    assert np.all(rigid.k == 0)  # a rigid mantle does not deform
    with pytest.raises(ParameterError, match="the rheology is the model's"):
        freqlib.love_curve(model, moon.rheology, sigma)
    with pytest.raises(ParameterError, match="sigma"):
        freqlib.love_curve(moon)


def test_a_model_brings_its_exact_rheology(earth):
    """A model of a non-rational rheology carries the rational approximation it integrates and the
    exact rheology it stands for; the closed forms and the Love numbers take the exact one.  (The
    model is built with dataclasses.replace: the approximation itself is tests/linear/test_model.py's.)"""
    from dataclasses import replace

    from freqlib.rheology import Andrade

    w = earth.omega
    rh = Andrade(495 * w**2, 728 * w**2, 2250 * w, 1e80 / w, 0.2)
    model = replace(freqlib.libration_model(earth), exact_rheology=rh)
    sigma = np.array([1e-7, w])
    assert freqlib.love_curve(model, sigma).to_dict() == freqlib.love_curve(earth, rh, sigma).to_dict()
    assert freqlib.closed_forms(model) == freqlib.closed_forms(earth, rh)


def test_calibrate_a_model_is_calibrating_its_body(earth):
    obs = [freqlib.ObservedLove(0.2803 - 0.01944j)]
    by_model = freqlib.calibrate(freqlib.libration_model(earth), "kv", obs)
    assert by_model.to_dict() == freqlib.calibrate(earth, "kv", obs).to_dict()


def test_integrate_a_model(moon):
    model = freqlib.libration_model(moon, core=False)
    a = freqlib.integrate(model, years=0.002)
    b = freqlib.integrate(moon, years=0.002, core=False)
    np.testing.assert_array_equal(a.table(), b.table())  # the same system: the same steps
    with pytest.raises(ParameterError, match="the rheology is the model's"):
        freqlib.integrate(model, years=0.002, rheology=moon.rheology)
    with pytest.raises(ParameterError, match="contradicts"):
        freqlib.integrate(model, years=0.002, core=True)
