"""The library-side rows of issue 16's table, each reproduced and now answered (docs/reliability.md)."""

import math
import re
from importlib import resources

import pytest

import freqlib
from freqlib.rheology import Andrade
from freqlib.rheology.andrade_fit import fit_cache_info
from freqlib.tides.coefficients import resonance_eccentricity_bound
from freqlib.tides.hansen import hansen


def _table(name: str) -> str:
    return (resources.files("freqlib.tables") / f"{name}.toml").read_text(encoding="utf-8")


def _with(text: str, key: str, value: str) -> str:
    """``text`` with the first ``key = { value = ...`` entry's value replaced."""
    new, n = re.subn(rf"^({key} = \{{ value = )[^,]+", rf"\g<1>{value}", text, count=1, flags=re.M)
    assert n == 1, key
    return new


@pytest.fixture
def write(tmp_path):
    def _write(text: str, name: str = "body.toml"):
        p = tmp_path / name
        p.write_text(text, encoding="utf-8")
        return str(p)

    return _write


# --------------------------------------------------------------------------- TOML documents
@pytest.mark.parametrize("depth", [300, 500, 5000])
def test_deep_nesting_is_one_line(write, moon, depth):
    # row 1: 500 nested arrays gave a RecursionError traceback (300 was handled)
    path = write("zz = " + "[" * depth + "]" * depth + "\n" + _table("moon"))  # top level
    with pytest.raises(freqlib.BodyFileError) as info:
        freqlib.load_body(path)
    assert str(info.value).startswith(path) and "\n" not in str(info.value)
    with pytest.raises(freqlib.BodyFileError) as info:
        freqlib.load_rheology(path, moon)
    assert str(info.value).startswith(path)


def test_over_long_body_name():
    # row 2: a 300-character name gave "OSError: File name too long" from bodyfile._resolve
    with pytest.raises(freqlib.BodyFileError, match="name too long"):
        freqlib.load_body("m" * 300)
    with pytest.raises(freqlib.BodyFileError, match="name too long"):
        freqlib.load_body("/tmp/" + "m" * 300 + ".toml")


def test_directory_as_body(tmp_path):
    with pytest.raises(freqlib.BodyFileError, match="is a directory"):
        freqlib.load_body(str(tmp_path))


def test_huge_string_value(write):
    text = _table("moon").replace('name = "moon"', 'name = "' + "x" * 20000 + '"', 1)
    assert text != _table("moon")
    with pytest.raises(freqlib.BodyFileError, match="string of 20000 characters"):
        freqlib.load_body(write(text))


# --------------------------------------------------------------------------- physical validity
def test_eccentricity_bound_is_the_zero_of_the_hansen_coefficient():
    # c2 ∝ X^{-3,2}_s(e) (eq c2): the bound is its first zero; checked against the coefficient itself
    for s in (2, 3):
        e = resonance_eccentricity_bound(s)
        assert hansen(-3, 2, s, e - 1e-6) > 0 > hansen(-3, 2, s, e + 1e-6)
    assert resonance_eccentricity_bound(3) == pytest.approx(0.78817, abs=1e-5)  # 4-digit value quoted in docs
    assert resonance_eccentricity_bound(2) == pytest.approx(0.68194, abs=1e-5)
    assert resonance_eccentricity_bound(1) == 0.0  # X^{-3,2}_1 = -e/2 + O(e^3) < 0


@pytest.mark.parametrize("e", ["0.8", "0.99"])
def test_mercury_eccentricity_beyond_the_bound(write, e):
    # rows 5-6: e = 0.99 gave "wobble axis ratio 0 (formula nan)", e = 0.8 an unstable "trivial"
    # mode; both without the libration in longitude.  Now refused at load, naming key and bound.
    path = write(_with(_table("mercury"), "eccentricity", e))
    with pytest.raises(freqlib.FreqlibError) as info:
        freqlib.load_body(path)
    msg = str(info.value)
    assert msg.startswith(path) and "orbit.point_mass[0]" in msg and "e < 0.7882" in msg, msg


def test_mercury_below_the_bound_keeps_its_libration(write):
    b = freqlib.load_body(write(_with(_table("mercury"), "eccentricity", "0.78")))
    ms = freqlib.modes(freqlib.libration_model(b))
    ll = ms.representative("libration_in_longitude")
    assert ll is not None and ll.decay_rate > 0
    assert not ms.warnings
    ratio = ms.wobble_axis_ratio()
    assert ratio is not None and math.isfinite(ratio) and 0 < ratio <= 1


def test_orbit_inside_the_body(write):
    # row 7: semi_major_axis = 1e-3 km was accepted (periods of 4.7e-19 d)
    path = write(_with(_table("mercury"), "semi_major_axis", "1e-3"))  # km
    with pytest.raises(freqlib.FreqlibError, match="inside the body"):
        freqlib.load_body(path)


def test_orbit_inside_the_roche_limit(mercury):
    # the Sun at 10 Mercury radii: outside the body, inside R (2 m_sun/m)^(1/3) = 229 R
    pm = mercury.orbit.point_masses[0]
    close = freqlib.PointMass(pm.name, pm.gm, 10 * mercury.radius, 0.0)
    orbit = freqlib.Orbit((close,), resonance=3, cassini_state=1)
    with pytest.raises(freqlib.ParameterError, match="Roche limit"):
        mercury.replace(orbit=orbit)
    roche = mercury.radius * (2 * pm.gm / mercury.gm) ** (1 / 3)
    assert roche / mercury.radius == pytest.approx(229.0, rel=0.01)  # (2 x 6.02e6)^(1/3)


@pytest.mark.parametrize(
    "key, value, words",
    [
        ("c20", "-0.9", "bulk.polar_moment: with gravity.c20 implies"),  # I∘ = C + (2/3) C20 < 0
        ("c20", "-0.3", "no mass distribution has"),  # B̄33 < -1/2
        ("c22", "0.3", "no mass distribution has"),  # B̄11 > 1/2
    ],
)
def test_impossible_figure_names_the_key(write, key, value, words):
    # "messages use internal names (b_bar[0])": now the table's keys
    with pytest.raises(freqlib.FreqlibError) as info:
        freqlib.load_body(write(_with(_table("mercury"), key, value)))
    assert words in str(info.value) and "b_bar" not in str(info.value), str(info.value)


# --------------------------------------------------------------------------- API rows
def test_andrade_fitted_once_per_rheology(earth):
    w = earth.omega
    rh = Andrade.from_nondimensional(
        w, mu0_over_omega2=495, mu1_over_omega2=728, eta1_over_omega=2250, tauA_omega=0.0151, alpha=0.2
    )
    band = (1e-3 * w, 1e1 * w)
    before = fit_cache_info().misses
    first = rh.rational_approximation(band, n=4)
    second = rh.rational_approximation(band, n=4)
    again = Andrade.from_nondimensional(  # an equal model (same parameters) is the same key
        w, mu0_over_omega2=495, mu1_over_omega2=728, eta1_over_omega=2250, tauA_omega=0.0151, alpha=0.2
    ).rational_approximation(band, n=4)
    assert fit_cache_info().misses == before + 1
    assert first is second is again
    other = rh.rational_approximation(band, n=3)  # another n: another fit
    assert fit_cache_info().misses == before + 2 and other.n_requested == 3


# --------------------------------------------------------------------------- found by the long fuzz run
def test_unit_of_a_wrong_type(write):
    # a list as unit raised "TypeError: unhashable type: 'list'" from units.to_si
    text = _table("mercury").replace('unit = "km"', "unit = [1, 2]", 1)
    with pytest.raises(freqlib.BodyFileError, match="unit must be a string"):
        freqlib.load_body(write(text))


def test_orbit_errors_name_the_file(write):
    # without its resonance Mercury's orbit needs an obliquity: said at load, naming the file
    text = re.sub(r"^resonance = 3\n", "", _table("mercury"), count=1, flags=re.M)
    path = write(text)
    with pytest.raises(freqlib.FreqlibError) as info:
        freqlib.load_body(path)
    assert str(info.value).startswith(path) and "obliquity" in str(info.value)


# --------------------------------------------------------------------------- calibrate without σ
def test_calibrate_without_sigma_gives_no_covariance(earth):
    # the last row: observables built without σ got σ = their target, and the reported covariance
    # (σ of μ0 ≈ 1300 for μ0 ≈ 495) meant nothing; now no covariance unless every observable has σ
    import json

    from freqlib.calibration.fit import ObservedLove, ObservedPeriod, ObservedQ, calibrate
    from freqlib.foundation.constants import DAY

    k = 0.2803 - 0.01944j  # seed Table 1 caption
    with_sigma = [
        ObservedPeriod(433 * DAY, sigma=0.5 * DAY),
        ObservedQ(127, sigma=0.5),
        ObservedLove(k, None, 5e-5 + 5e-6j),
    ]
    without = [ObservedPeriod(433 * DAY), ObservedQ(127), ObservedLove(k)]
    one_missing = [*with_sigma[:2], ObservedLove(k)]
    for obs in (without, one_missing):
        r = calibrate(earth, "maxwell", obs, method="formula")
        assert r.covariance is None
        assert all(v is None for v in r.standard_deviations.values())
        d = json.loads(json.dumps(r.to_dict()))
        assert d["covariance"]["matrix"] is None
    r = calibrate(earth, "maxwell", with_sigma, method="formula")
    assert r.covariance is not None
    sd, mu0 = r.standard_deviations["mu0_over_omega2"], r.parameters["mu0_over_omega2"]
    assert sd is not None and 0.0 < sd < mu0  # a σ from the inputs' rounding, not one equal to the targets


def test_calibrate_period_without_unit_is_refused():
    # 'calibrate earth --rheology kv --chandler-period 433' (no unit) was read as 433 seconds
    from click.testing import CliRunner

    from freqlib.cli.main import main

    r = CliRunner().invoke(main, ["calibrate", "earth", "--rheology", "kv", "--chandler-period", "433"])
    lines = r.stderr.strip().splitlines()
    assert r.exit_code == 2 and len(lines) == 1, r.stderr
    assert "--chandler-period" in lines[0] and "give a number and a unit" in lines[0], lines[0]
