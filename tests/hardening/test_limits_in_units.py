"""Limits in the unit the user typed (issue 16): a bound on an argument given in degrees (or days,
hours) is reported in degrees (days, hours), with the value as typed -- some were reported in
radians (``core.tilt must be <= 1.5708, got 1.7453292519943295`` for ``--to 100`` degrees) or in
seconds (``mode period must be > 0, got -37411200.0`` for ``--chandler-period -433d``)."""

from __future__ import annotations

import tomllib
from importlib import resources

import pytest
import tomli_w
from click.testing import CliRunner

import freqlib
from freqlib.cli.main import main


def error(args) -> str:
    r = CliRunner().invoke(main, args, catch_exceptions=False)
    lines = r.stderr.strip().splitlines()
    assert r.exit_code == 2 and len(lines) == 1 and lines[0].startswith("Error: "), (r.exit_code, r.stderr)
    return lines[0]


RADIANS = ("1.5708", "1.745", "1.57079", "pi/2", "rad")


@pytest.mark.parametrize(
    "args",
    [
        ["eig-sweep", "moon", "--param", "core_tilt_deg", "--from", "0", "--to", "100", "--n", "3"],
        ["cassini", "moon", "--sweep", "core_tilt_deg", "--from", "-100", "--to", "10", "--n", "2"],
    ],
)
def test_core_tilt_sweep_in_degrees(args):
    msg = error(args)
    assert "core_tilt_deg must be in [-90, 90] deg" in msg and "00.0 deg" in msg, msg
    assert not any(r in msg for r in RADIANS), msg


def test_integrate_tilt_in_degrees():
    msg = error(["integrate", "moon", "--years", "0.01", "--tilt", "95"])
    assert "(-90, 90) degrees, got 95.0" in msg, msg


@pytest.mark.parametrize(
    ("option", "value", "name"), [("--chandler-period", "-433d", "Chandler period"), ("--tau", "-3h", "tau")]
)
def test_durations_as_typed(option, value, name):
    args = ["calibrate", "earth", "--rheology", "kv", option, value]
    msg = error(args + (["--chandler-q", "127"] if option == "--chandler-period" else ["--chandler-period", "433d"]))
    assert f"{name} must be > 0, got {value}" in msg and option in msg, msg
    assert "37411200" not in msg and "10800" not in msg, msg


def _table(name: str) -> dict:
    return tomllib.loads((resources.files("freqlib.tables") / f"{name}.toml").read_text(encoding="utf-8"))


@pytest.mark.parametrize(("value", "unit", "bound"), [(100.0, "deg", "±90 deg"), (2.0, "rad", "±π/2 rad")])
def test_core_tilt_of_a_table_in_its_unit(tmp_path, value, unit, bound):
    doc = _table("mercury")
    doc["core"]["tilt"] = {"value": value, "unit": unit, "source": "test"}
    path = tmp_path / "tilted.toml"
    path.write_text(tomli_w.dumps(doc), encoding="utf-8")
    with pytest.raises(freqlib.BodyFileError) as info:
        freqlib.load_body(str(path))
    msg = str(info.value)
    assert msg.startswith(str(path)) and f"core.tilt: must be within {bound}, got {value} {unit}" in msg, msg
    msg = error(["eig", str(path)])
    assert f"within {bound}" in msg


def test_obliquity_bound_of_the_offsets_in_degrees():
    msg = error(["cassini", "earth", "--set", "orbit.obliquity=100"])
    assert "orbit.obliquity must be in (0, 90) deg for the offsets, got 100 deg" in msg, msg
    assert "rad" not in msg.split("got", 1)[1], msg
