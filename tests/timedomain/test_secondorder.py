"""The harmonic balance to second and higher order in the nonlinear remainder
(freqlib.timedomain.secondorder; docs/periodic.md §4)."""

import numpy as np
import pytest

import freqlib
from freqlib.foundation.errors import ParameterError
from freqlib.linear.forced import orbital_forcing
from freqlib.parametric.hill import _OrbitProblem, periodic_response, weighted_closure
from freqlib.timedomain.secondorder import _Remainder, higher_order_response
from freqlib.timedomain.system import LibrationSystem

OUTS = ("alpha_m1", "alpha_m2", "alpha_m3")


@pytest.fixture(scope="module")
def moon():
    return freqlib.load_body("moon")


@pytest.fixture(scope="module")
def setup(moon):
    rh = moon.rheologies["inpop19a"]
    system = LibrationSystem(moon, rh)
    model = freqlib.libration_model(moon, rh)
    return system, model


def test_order_one_is_the_periodic_response(moon, setup):
    """order=1 is the periodic system (no remainder): against freqlib.periodic_response of the same model
    (its own truncation, chosen by its error estimate): 1e-6 of the output's largest term, the Hill
    solution's stated accuracy (``tol``)."""
    _, model = setup
    one = higher_order_response(moon, moon.rheologies["inpop19a"], order=1, min_arcsec=0.01)
    per = periodic_response(model, outputs=OUTS, min_arcsec=0.01)
    top = {o: max(abs(t.periodic) for t in per.terms if t.output == o) for o in OUTS}
    checked = 0
    for t in per.terms:
        u = one.term(t.output, t.period_days, rel=1e-9)
        assert abs(u.value - t.periodic) <= 1e-6 * top[t.output]
        assert u.value == u.first
        checked += 1
    assert checked >= 15


def test_the_remainder_is_quadratic_in_the_librations(moon, setup):
    """r(ε x1) on the periodic solution x1, sampled over a year.  At ε = 0 it is the orbit's forcing
    (r0, the guiding motion alone is not a solution); its even part in ε, (r(ε) + r(-ε))/2 - r0, scales
    as ε² (the quadratic terms: equal at ε = 1 and 0.5 to 1e-4; measured 4.3e-6, the quartic terms);
    its odd part is -ε r0 plus what the periodic system leaves out at first order, m ε (m the same at
    ε = 1 and 0.5 to 1e-3; |m| < 2e-3 |r0|: measured 7.8e-4 of the forcing, 1.3 times the quadratic
    part -- reported in docs/periodic.md §4, both enter the second-order step)."""
    system, model = setup
    prob = _OrbitProblem(model, orbital_forcing(moon))
    top = max(prob.size.values())
    labels = weighted_closure({k: w / top for k, w in prob.size.items()}, prob.pump_size, 1e-4)
    x, freqs = prob.solve(labels)
    rem = _Remainder(system, model)
    tau = np.linspace(0.0, 365.25 * 86400 * model.omega, 1500)

    def r(eps):
        return rem.residual(lambda s: eps * np.real(np.exp(1j * np.outer(tau + s, freqs)) @ x), tau)

    r0 = r(0.0)
    even, mis = {}, {}
    for e in (1.0, 0.5):
        rp, rm = r(e), r(-e)
        even[e] = (rp + rm - 2 * r0) / (2 * e**2)
        mis[e] = (rp - rm) / (2 * e) + r0
    scale = np.max(np.abs(even[1.0]))
    assert np.max(np.abs(even[1.0] - even[0.5])) < 1e-4 * scale
    m = np.max(np.abs(mis[1.0]))
    assert np.max(np.abs(mis[1.0] - mis[0.5])) < 1e-3 * m
    assert m < 2e-3 * np.max(np.abs(r0))


@pytest.mark.parametrize(
    "kwargs,match",
    [
        ({"order": 0}, "order"),
        ({"order": 9}, "order"),
        ({"order": 2.0}, "order"),
        ({"order": True}, "order"),
        ({"threshold": 0.0}, "threshold"),
        ({"pair_threshold": float("nan")}, "pair_threshold"),
        ({"min_arcsec": -1.0}, "min_arcsec"),
        ({"outputs": ("alpha_x",)}, "alpha_x"),
    ],
)
def test_bad_input(moon, kwargs, match):
    with pytest.raises(ParameterError, match=match):
        higher_order_response(moon, **kwargs)


def test_needs_a_resonance(moon):
    with pytest.raises(ParameterError, match="resonance"):
        higher_order_response(moon.replace(orbit=None))
