"""Section chandler as a special case of the inversion: ``calibrate``'s fits are the MAP of ``invert``.

Both solve the same equations -- the full model's Chandler period and Q (and, for the generalised
Maxwell, the diurnal Love number) equal to the observed values -- by least squares, ``calibrate`` in
the logarithms of the nondimensional parameters, ``invert`` in the table entries it is given free
(flat priors), through two independent prediction paths (``calibration.fit.predict`` against
``inference.predict.Predictor``).  With as many observed values as parameters both fits are exact
(χ² ~ 1e-18), so their parameters must agree to the rounding of the least-squares tolerances: the
issue's bound, 1e-6 relative, is asserted.
"""

import math

import pytest

from freqlib.calibration.fit import ObservedLove, ObservedPeriod, ObservedQ, calibrate
from freqlib.catalogue.bodyfile import load_body, table_text
from freqlib.foundation.constants import DAY
from freqlib.inference.invert import invert
from freqlib.rheology.love import love_number

# the seed's Section chandler values, with half a unit of their last printed digit as sigma (as calibrate's CLI)
PERIOD, Q, K_DIURNAL = 433.0, 127.0, 0.2803 - 0.01944j

OBSERVATIONS = f"""schema = "freqlib-observations/1"
body = "earth"
[[observation]]
kind = "mode_period"
name = "chandler_period"
mode = "wobble"
frame = "guiding"
value = {PERIOD}
uncertainty = 0.5
unit = "day"
source = "seed Section chandler: 433 d"
[[observation]]
kind = "mode_q"
name = "chandler_q"
mode = "wobble"
value = {Q}
uncertainty = 0.5
unit = "1"
source = "seed Section chandler: Q_w = 127 (nastula2015chandler)"
[[observation]]
kind = "love_number"
name = "k_diurnal_re"
part = "re"
period = {{ value = 86164.0989, unit = "s" }}
value = {K_DIURNAL.real}
uncertainty = 0.00005
unit = "1"
source = "seed Table 1 caption"
[[observation]]
kind = "love_number"
name = "k_diurnal_im"
part = "im"
period = {{ value = 86164.0989, unit = "s" }}
value = {K_DIURNAL.imag}
uncertainty = 0.000005
unit = "1"
source = "seed Table 1 caption"
"""
CHANDLER = [ObservedPeriod(PERIOD * DAY, sigma=0.5 * DAY), ObservedQ(Q, sigma=0.5)]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("chandler")
    (d / "chandler.toml").write_text(OBSERVATIONS, encoding="utf-8")
    return d


def test_kelvin_voigt_fit_is_the_map_of_invert(files):
    # the bundled Earth's Kelvin-Voigt is given by its diurnal Love number: free rheology.love_re, love_im
    from freqlib.catalogue.observations import load_observations

    earth = load_body("earth")
    fit = calibrate(earth, "kv", CHANDLER)
    obs = load_observations(str(files / "chandler.toml")).select(["chandler_period", "chandler_q"])
    r = invert(
        "earth", obs, {"rheology.love_re": "uniform:0.01:0.6", "rheology.love_im": "uniform:-0.5:-0.001"}, sample=False
    )
    assert r.map_chi2 < 1e-12  # two values, two parameters: an exact fit
    re, im = (p.map for p in r.parameters)
    b = load_body("earth", overrides={"rheology.love_re": re, "rheology.love_im": im})
    assert b.rheology.mu0 == pytest.approx(fit.rheology.mu0, rel=1e-6)  # the 1e-6
    assert b.rheology.eta == pytest.approx(fit.rheology.eta, rel=1e-6)
    k = love_number(earth, fit.rheology, earth.omega)  # calibrate's fit seen in invert's coordinates
    assert re == pytest.approx(k.real, rel=1e-6) and im == pytest.approx(k.imag, rel=1e-6)
    # the seed's finding: the KV that has the Chandler wobble has a diurnal k far from 0.2803 - 0.0194i
    assert abs(k - K_DIURNAL) > 0.1


def test_generalised_maxwell_fit_is_the_map_of_invert(files):
    # a user's Earth whose [rheology] is a one-element Maxwell in nondimensional entries, starting from
    # calibrate's first starting point; loguniform priors: invert samples ln p, as calibrate fits ln p
    fit = calibrate(load_body("earth"), "maxwell", [*CHANDLER, ObservedLove(K_DIURNAL, None, 0.00005 + 0.000005j)])
    table = table_text("earth")[0]
    head, rest = table.split("[rheology]", 1)
    tail = rest[rest.index("[orbit]") :]
    start = {"mu0_over_omega2": 500.0, "eta_over_omega": 50.0, "mu_j_over_omega2": 214.0, "eta_j_over_omega": 2127.0}
    rh = "".join(f'{k} = {{ value = {v}, unit = "1", source = "a starting point" }}\n' for k, v in start.items())
    path = files / "earth_maxwell.toml"
    path.write_text(head + '[rheology]\nmodel = "maxwell"\n' + rh + "\n" + tail, encoding="utf-8")
    r = invert(
        str(path),
        str(files / "chandler.toml"),
        {f"rheology.{k}": "loguniform:1:1e5" for k in start},
        sample=False,
    )
    assert r.map_chi2 < 1e-12  # four values, four parameters
    got = dict(zip(start, (p.map for p in r.parameters)))
    want = {
        "mu0_over_omega2": fit.parameters["mu0_over_omega2"],
        "eta_over_omega": fit.parameters["eta_over_omega"],
        "mu_j_over_omega2": fit.parameters["mu1_over_omega2"],
        "eta_j_over_omega": fit.parameters["eta1_over_omega"],
    }
    for k in start:
        assert got[k] == pytest.approx(want[k], rel=1e-6), k  # the 1e-6
    # the MAP's Laplace sigma of a parameter is finite and positive: the four values determine the four
    assert all(0 < p.map_sigma < math.inf for p in r.parameters)
