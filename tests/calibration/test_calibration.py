"""Rheology calibration (freqlib.calibration.fit): the seed's Section chandler reproduced, and bad input."""

import math

import numpy as np
import pytest

from freqlib.calibration.fit import (
    ObservedCharacteristicTime,
    ObservedLove,
    ObservedPeriod,
    ObservedQ,
    build,
    calibrate,
    chandler_inversion,
    rounding_spread,
)
from freqlib.foundation.constants import DAY
from freqlib.foundation.errors import ConvergenceError, ParameterError
from freqlib.freemodes.exact import mode_eigenvalue
from freqlib.rheology import Andrade, KelvinVoigt
from freqlib.rheology.love import love_number

K_DIURNAL = 0.2803 - 0.01944j  # seed Table 1 caption
# the Section chandler observables, each with half a unit of its last printed digit as uncertainty
CHANDLER = [
    ObservedPeriod(433 * DAY, sigma=0.5 * DAY),
    ObservedQ(127, sigma=0.5),
    ObservedLove(K_DIURNAL, None, 0.00005 + 0.000005j),
]
ALPHA = {"alpha": 0.2}


@pytest.fixture(scope="module")
def fits(earth):
    return {
        (fam, m): calibrate(earth, fam, CHANDLER, ALPHA if fam == "andrade" else None, method=m)
        for fam in ("maxwell", "andrade")
        for m in ("formula", "eigen")
    }


def test_kelvin_voigt_at_the_diurnal_frequency(earth):
    r = calibrate(earth, "kv", [ObservedLove(K_DIURNAL)])
    assert r.exact
    # Figure Lovefig caption: mu0/omega^2 = 712, eta/omega = 70.8 (issue: within 1%)
    assert r.parameters["mu0_over_omega2"] == pytest.approx(712, rel=0.01)
    assert r.parameters["eta_over_omega"] == pytest.approx(70.8, rel=0.01)
    # Section chandler: the Chandler period 382.5 d (issue: within 0.5%)
    assert r.predicted["chandler_period_days"] == pytest.approx(382.5, rel=5e-3)


def test_closed_form_route_of_section_chandler(earth):
    c = chandler_inversion(earth, 433 * DAY, 127)
    assert c["re_k_sigma_w"] == pytest.approx(0.358, rel=0.01)  # eq ksigmaw: "approximately 0.358"
    assert c["mu0_over_omega2"] == pytest.approx(495, rel=0.02)  # issue: within 2%
    assert c["tau_omega"] == pytest.approx(2.79, rel=0.02)  # issue: within 2%
    assert c["tau_omega"] / earth.omega / 3600 == pytest.approx(10.6, rel=0.02)  # tau = 10.6 h


@pytest.mark.parametrize("method", ["formula", "eigen"])
def test_generalised_maxwell(fits, method):
    r = fits["maxwell", method]
    assert r.exact  # 4 residuals, 4 unknowns: < 1e-10
    p = r.parameters
    # Figure Lovefig caption (issue tolerances: mu0, eta1 within 2%; mu1, eta within 5%)
    assert p["mu0_over_omega2"] == pytest.approx(495, rel=0.02)
    assert p["eta1_over_omega"] == pytest.approx(2200, rel=0.02)
    assert p["mu1_over_omega2"] == pytest.approx(219, rel=0.05)
    assert p["eta_over_omega"] == pytest.approx(49.1, rel=0.05)
    # tau omega = 2.79 (eq taugM; within 2%)
    assert r.predicted["tau_omega"] == pytest.approx(2.79, rel=0.02)


@pytest.mark.parametrize("method", ["formula", "eigen"])
def test_andrade(fits, method):
    r = fits["andrade", method]
    assert r.exact
    p = r.parameters
    assert p["alpha"] == 0.2
    assert p["mu0_over_omega2"] == pytest.approx(495, rel=0.02)
    assert p["eta1_over_omega"] == pytest.approx(2250, rel=0.02)
    assert p["mu1_over_omega2"] == pytest.approx(728, rel=0.10)  # ill-conditioned (issue: within 10%)


def test_andrade_tau_a_within_the_rounding_spread(earth, fits):
    # tau_A omega = 0.0151 (caption) is tested only against the spread from the inputs' rounding
    lo, hi = rounding_spread(earth, "andrade", CHANDLER, ALPHA, method="eigen")["tauA_omega"]
    assert lo < 0.0151 < hi
    # the fit's covariance says the same: one standard deviation is of the size of the half-spread
    r = fits["andrade", "eigen"]
    sd = math.sqrt(r.covariance[r.free.index("tauA_omega"), r.free.index("tauA_omega")])
    assert 0.5 < sd / ((hi - lo) / 2) < 2


def test_andrade_from_the_seeds_rounded_intermediates(earth):
    # the issue: mu0/omega^2 = 495, eta1/omega = 2250 and the diurnal rigidity 712 + 70.8i give
    # mu1/omega^2 ~ 740 and tau_A omega ~ 0.013 (tolerance: half a unit of the last digit quoted)
    w = earth.omega
    k = complex(love_number(earth, KelvinVoigt.from_nondimensional(w, mu0_over_omega2=712, eta_over_omega=70.8), w))
    r = calibrate(earth, "andrade", [ObservedLove(k)], {"alpha": 0.2, "mu0_over_omega2": 495, "eta1_over_omega": 2250})
    assert r.exact
    assert r.parameters["mu1_over_omega2"] == pytest.approx(740, abs=0.5)
    assert r.parameters["tauA_omega"] == pytest.approx(0.013, abs=0.0005)


def test_andrade_from_the_unrounded_data(fits):
    # the issue: from the unrounded Table 1 data (and the closed forms) mu1/omega^2 ~ 685, tau_A omega ~ 0.027
    p = fits["andrade", "formula"].parameters
    assert p["mu1_over_omega2"] == pytest.approx(685, abs=0.5)
    assert p["tauA_omega"] == pytest.approx(0.027, abs=0.0005)


@pytest.mark.parametrize("family", ["maxwell", "andrade"])
def test_eigen_fits_reproduce_their_observables_by_the_full_model(earth, fits, family):
    r = fits[family, "eigen"]
    lam = mode_eigenvalue(earth, r.rheology, "wobble")
    assert 2 * math.pi / lam.imag / DAY == pytest.approx(433, rel=2e-3)  # issue: within 0.2%
    assert lam.imag / (-2 * lam.real) == pytest.approx(127, rel=0.02)  # issue: within 2%
    assert complex(love_number(earth, r.rheology, earth.omega)) == pytest.approx(K_DIURNAL, abs=1e-6)


@pytest.mark.parametrize(
    "family,p",
    [
        ("maxwell", dict(mu0_over_omega2=495, eta_over_omega=49.1, mu1_over_omega2=219, eta1_over_omega=2200)),
        ("andrade", dict(mu0_over_omega2=495, mu1_over_omega2=728, eta1_over_omega=2250, tauA_omega=0.0151, alpha=0.2)),
    ],
)
def test_seed_caption_models_by_the_full_model(earth, family, p):
    # the caption's rounded parameters, through the full model: 433 d within 0.2%, Q_w = 127 within 2%
    rh = build(family, earth.omega, p)
    lam = mode_eigenvalue(earth, rh, "wobble")
    assert 2 * math.pi / lam.imag / DAY == pytest.approx(433, rel=2e-3)
    assert lam.imag / (-2 * lam.real) == pytest.approx(127, rel=0.02)


@pytest.mark.parametrize("family", ["maxwell", "andrade"])
def test_formula_and_eigen_periods_differ_by_order_sigma_w_over_omega(fits, family):
    # eq lambdaw2 is first order: the full model's period differs from it by O(sigma_w/omega) = 0.0023
    r = fits[family, "formula"]
    diff = r.predicted["chandler_period_days_eigen"] / r.predicted["chandler_period_days_formula"] - 1
    assert 0 < diff < 2 * 0.9973 / 433


def test_both_methods_reported(fits):
    row = fits["maxwell", "eigen"].observables[0]
    assert row["fitted"] == row["eigen"] and row["formula"] != row["eigen"]
    assert set(row) >= {"name", "target", "fitted", "residual", "formula", "eigen"}


def test_covariance_is_symmetric_positive(fits):
    c = fits["maxwell", "eigen"].covariance
    assert np.allclose(c, c.T, rtol=1e-12)
    assert np.all(np.linalg.eigvalsh(c) > 0)


def test_overdetermined_reports_the_best_fit(earth):
    # Kelvin-Voigt cannot meet k(omega) and the Chandler period together: a best fit, not exact
    r = calibrate(earth, "kv", CHANDLER)
    assert not r.exact
    assert max(abs(o["residual"]) for o in r.observables) > 1e-3


def test_characteristic_time_observable(earth):
    w = earth.omega
    r = calibrate(earth, "kv", [ObservedCharacteristicTime(2.79 / w), ObservedLove(K_DIURNAL)])
    assert not r.exact or r.predicted["tau_omega"] == pytest.approx(2.79, rel=1e-10)


def test_generalised_voigt_exact(earth):
    # mu0 + one Kelvin element in series with mu1 (3 parameters): the period and k(omega) exactly
    r = calibrate(earth, "voigt", [CHANDLER[0], ObservedLove(K_DIURNAL)], n=0)
    assert r.exact


def test_a_fit_that_leaves_the_physical_range_is_reported(earth):
    # five Voigt parameters with one fixed: the least squares run off to infinite moduli from every
    # start -- a ConvergenceError (never an OverflowError or a NaN)
    with pytest.raises(ConvergenceError):
        calibrate(earth, "voigt", CHANDLER, {"eta1_over_omega": 2190.0}, method="formula")


def test_fitted_rheology_round_trips_through_toml(tmp_path, earth, fits):
    from freqlib.catalogue.rheologyfile import load_rheology

    r = fits["andrade", "eigen"]
    path = tmp_path / "andrade.toml"
    path.write_text(r.toml(earth))
    rh = load_rheology(path, earth)
    assert rh == r.rheology


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize(
    "obs,match",
    [
        ([ObservedQ(-127)], "quality factor must be > 0"),
        ([ObservedLove(-0.28 - 0.01j)], "Re k > 0"),
        ([ObservedLove(0.28 + 0.01j)], "Im k must be <= 0"),
        ([ObservedPeriod(-3.0)], "period must be > 0"),
        ([ObservedLove(0.28 - 0.01j), ObservedLove(0.29 - 0.01j)], "contradictory targets"),
        ([], "no observables"),
    ],
)
def test_bad_observables(earth, obs, match):
    with pytest.raises(ParameterError, match=match):
        calibrate(earth, "kv", obs)


def test_underdetermined_names_the_parameters(earth):
    with pytest.raises(ParameterError, match=r"underdetermined -- .*(mu1_over_omega2|eta1_over_omega)"):
        calibrate(earth, "maxwell", [ObservedLove(K_DIURNAL)], {"mu0_over_omega2": 495.0})


def test_unknown_family_and_parameter(earth):
    with pytest.raises(ParameterError, match="unknown rheology family 'burgers'"):
        calibrate(earth, "burgers", CHANDLER)
    with pytest.raises(ParameterError, match="cannot fix 'beta'"):
        calibrate(earth, "andrade", CHANDLER, {"beta": 0.2})


def test_non_convergence_raises(earth):
    with pytest.raises(ConvergenceError, match="did not converge"):
        calibrate(earth, "maxwell", CHANDLER, method="formula", max_nfev=2)


def test_errors_are_value_errors():
    assert issubclass(ParameterError, ValueError) and issubclass(ConvergenceError, ValueError)


def test_rheology_file_writer_escapes_and_round_trips(tmp_path, earth):
    """The writer (tomli_w) escapes quotes, backslashes and newlines in the source string; every
    float is read back bit for bit (shortest round-tripping repr)."""
    import tomllib

    from freqlib.catalogue.rheologyfile import load_rheology, rheology_toml

    nd = Andrade(mu0=1.1e-7 / 3, mu1=2.9e-7, eta1=3.3e-2 / 7, tau_a=1.7e5, alpha=0.27).nondimensional(earth.omega)
    source = 'a "quoted" \\ source\nwith a newline'
    text = rheology_toml("andrade", nd, source=source, title='title with "quotes"\nand a newline')
    doc = tomllib.loads(text)
    assert doc["rheology"]["alpha"]["source"] == source
    assert {k: doc["rheology"][k]["value"] for k in nd} == {k: float(v) for k, v in nd.items()}
    path = tmp_path / "andrade.toml"
    path.write_text(text)
    assert load_rheology(path, earth).nondimensional(earth.omega) == nd


def test_rheology_file_writer_rejects_an_unknown_model():
    from freqlib.catalogue.rheologyfile import rheology_toml
    from freqlib.foundation.errors import FreqlibError

    with pytest.raises(FreqlibError, match="unknown model 'burgers'"):
        rheology_toml("burgers", {}, source="x")


def test_no_covariance_without_every_sigma(earth):
    # issue 16: an observable without its sigma gave a "covariance" weighted by the target itself
    # (sigma of mu0 ~ 1300 for mu0 ~ 495); now there is none, and the JSON says null
    from freqlib.calibration.fit import ObservedPeriod, ObservedQ, calibrate

    with_sigma = calibrate(earth, "kv", CHANDLER[:2])
    assert with_sigma.covariance is not None
    bare = calibrate(earth, "kv", [ObservedPeriod(433 * DAY), ObservedQ(127)])
    assert bare.covariance is None
    assert bare.standard_deviations == {k: None for k in bare.free}
    assert bare.to_dict()["covariance"]["matrix"] is None
    # the fitted values themselves do not depend on the weights of an exact fit
    for k in bare.free:
        assert bare.parameters[k] == pytest.approx(with_sigma.parameters[k], rel=1e-8)
