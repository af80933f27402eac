"""Figures a paper can use (issue 16): every figure the CLI writes (``--plot`` of every command that
has it) and every ``*_plot`` function, opened as a figure object and checked by
tests/hardening/figures.py -- a title naming the body (and, from the CLI, its mantle), a unit on
every axis, no overlapping texts."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import matplotlib.figure
import numpy as np
import pytest
from click.testing import CliRunner

import freqlib
from freqlib.cli.main import main

_spec = importlib.util.spec_from_file_location("figures", Path(__file__).with_name("figures.py"))
figures = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(figures)


@pytest.fixture
def saved(monkeypatch):
    """The figures the command saves: Figure.savefig wrapped (it still writes the real file)."""
    out = []
    real = matplotlib.figure.Figure.savefig

    def savefig(self, *args, **kwargs):
        out.append(self)
        return real(self, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", savefig)
    return out


#: every command with --plot: (arguments, body, mantle the title must name); small grids, fast
CLI_FIGURES = {
    "love": (["love", "moon", "--n", "20"], "Moon", "Kelvin-Voigt mantle"),
    "bode": (["bode", "enceladus", "--n", "60"], "Enceladus", "Kelvin-Voigt mantle"),
    "bode-rigid": (["bode", "moon", "--n", "40", "--rigid"], "Moon", "rigid mantle"),
    "eig-sweep": (
        ["eig-sweep", "moon", "--param", "core.flattening", "--from", "1e-4", "--to", "3e-4", "--n", "4"],
        "Moon",
        "Kelvin-Voigt mantle",
    ),
    "cassini": (["cassini", "mercury"], "Mercury", "Kelvin-Voigt mantle"),
    "cassini-sweep": (
        ["cassini", "mercury", "--sweep", "eta_c_over_omega", "--from", "1e-6", "--to", "1e-4", "--n", "3"],
        "Mercury",
        "Kelvin-Voigt mantle",
    ),
    "compare": (["compare", "enceladus"], "Enceladus", "Kelvin-Voigt mantle"),
    "parametric": (
        ["parametric", "enceladus", "--map", "--n", "4", "3", "--eps-range", "0", "0.3", "--states", "longitude"],
        "Enceladus",
        "Kelvin-Voigt mantle",
    ),
    "integrate": (["integrate", "moon", "--years", "0.05", "--true-anomaly", "series"], "Moon", "Kelvin-Voigt mantle"),
    "invert": (
        [
            "invert",
            "mercury",
            "--free",
            "bulk.polar_moment=uniform:0.2:0.5",
            "--only",
            "polar_moment_margot2012",
            "--only",
            "polar_moment_genova2019",
            "--steps",
            "60",
        ],  # fmt: skip
        "Mercury",
        "Kelvin-Voigt mantle",
    ),
    "study": (
        [
            "study",
            "moon",
            "--vary",
            "core.flattening=lin:1e-4:3e-4:3",
            "--quantity",
            "modes.wobble.period_years",
            "--workers",
            "0",
        ],  # fmt: skip
        "Moon",
        "Kelvin-Voigt mantle",
    ),
    "study-samples": (
        [
            "study",
            "moon",
            "--uncertainties",
            "--samples",
            "6",
            "--quantity",
            "modes.free_libration_in_latitude.x",
            "--quantity",
            "modes.wobble.period_years",
            "--workers",
            "0",
        ],  # fmt: skip
        "Moon",
        "Kelvin-Voigt mantle",
    ),
}


def test_every_plot_option_is_covered():
    with_plot = {name for name, c in main.commands.items() if any(p.name == "plot" for p in c.params)}
    assert with_plot == {args[0] for args, _, _ in CLI_FIGURES.values()}


@pytest.mark.parametrize("case", sorted(CLI_FIGURES))
def test_cli_figure(case, saved, tmp_path):
    args, body, mantle = CLI_FIGURES[case]
    path = tmp_path / "f.png"
    r = CliRunner().invoke(main, [*args, "--plot", str(path), "--quiet"] if "--quiet" in _options(args[0]) else
                           [*args, "--plot", str(path)], catch_exceptions=False)  # fmt: skip
    assert r.exit_code == 0, r.output[-2000:]
    assert path.exists() and len(saved) == 1
    assert figures.figure_problems(saved[0], body) == []
    titles = [saved[0]._suptitle.get_text() if saved[0]._suptitle else ""] + [a.get_title() for a in saved[0].axes]
    assert any(body in t and mantle in t for t in titles), titles


def _options(command: str) -> set[str]:
    return {o for p in main.commands[command].params for o in getattr(p, "opts", [])}


# --------------------------------------------------------------------------- the API's *_plot
def _api_figures():
    moon, enceladus, mercury = (freqlib.load_body(n) for n in ("moon", "enceladus", "mercury"))
    w = moon.omega
    model = freqlib.libration_model(enceladus)
    yield (
        "love_plot",
        "moon",
        freqlib.love_plot(freqlib.love_curve(moon, moon.rheology, np.geomspace(1e-3, 10, 30) * w)),
    )
    r = freqlib.sweep_modes(lambda v: moon.with_core(flattening=v), [1e-4, 2e-4, 3e-4], param="f_c")
    yield "sweep_plot", "moon", freqlib.sweep_plot(r)
    resp = freqlib.frequency_response(model, np.geomspace(1e-2, 10, 60) * enceladus.omega)
    yield "bode_plot", "enceladus", freqlib.bode_plot(resp, output="alpha_m3", input="s22")
    yield "bode_plot (all pairs)", "enceladus", freqlib.bode_plot(resp, output="alpha_m3")
    yield "cassini_plot", "mercury", freqlib.cassini_plot(freqlib.cassini_offsets(freqlib.libration_model(mercury)))
    yield "compare_plot", "enceladus", freqlib.compare_plot(freqlib.compare(enceladus))


@pytest.mark.parametrize("name", ["love_plot", "sweep_plot", "bode_plot", "cassini_plot", "compare_plot"])
def test_api_figure_names_body_and_units(name):
    found = [(n, body, ax) for n, body, ax in _api_figures() if n.split()[0] == name]
    assert found
    for n, body, ax in found:
        fig = ax.figure if hasattr(ax, "figure") else list(ax)[0].figure
        assert figures.figure_problems(fig, body) == [], n


def test_the_checker_fails_a_bad_figure():
    # the check can fail: no unit, no title, overlapping labels, a label cut by the edge
    fig = matplotlib.figure.Figure(figsize=(2, 1.5))
    ax = fig.subplots()
    ax.plot([0, 1], [0, 1])
    ax.set_xlabel("time")
    ax.set_ylabel("a very long label that cannot fit beside so small an axes" * 2)
    ax.text(0.5, 0.5, "here", transform=ax.transAxes)
    ax.text(0.5, 0.5, "there", transform=ax.transAxes)
    problems = " | ".join(figures.figure_problems(fig, "moon"))
    assert "no title names" in problems
    assert "x label 'time' gives no unit" in problems
    assert "cut by the edge" in problems
    assert "overlaps" in problems


def test_bode_plot_of_an_uncoupled_pair_is_refused(enceladus):
    # alpha_m3 does not respond to c22 (|G| = 0 at every frequency): the log axes were left empty
    resp = freqlib.frequency_response(
        freqlib.libration_model(enceladus), np.geomspace(1e-2, 10, 20) * enceladus.omega, ["c22"], ["alpha_m3"]
    )
    with pytest.raises(freqlib.FreqlibError, match="nothing to draw: alpha_m3 / c22 is zero"):
        freqlib.bode_plot(resp)
