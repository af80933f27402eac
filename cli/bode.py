"""``freqlib bode BODY``: the frequency response of one output to one input."""

from __future__ import annotations

import click

from freqlib.cli.common import (
    body_options,
    check_figure_path,
    checked,
    dpi_option,
    figure_subject,
    format_option,
    load,
    save_figure,
)
from freqlib.cli.output import emit
from freqlib.foundation.errors import check_positive
from freqlib.foundation.parsing import log_grid

SAMPLE = 2000  #: frequencies timed to estimate the run time of the whole grid


@click.command()
@body_options
@click.option(
    "--input",
    "inp",
    default="s22",
    show_default=True,
    metavar="NAME",
    help="Input: s22, c20, ... (eq Stokes2), dJ_12, ..., omega_s1, domega_s1, ...",
)
@click.option(
    "--output",
    "out",
    default="alpha_m3",
    show_default=True,
    metavar="NAME",
    help="Output: alpha_m3, alpha_c3, beta_3, alpha_p3, dB_12, omega_mm1, ...",
)
@click.option("--wmin", type=float, default=1e-2, show_default=True, help="Lowest χ/ω.")
@click.option("--wmax", type=float, default=10.0, show_default=True, help="Highest χ/ω.")
@click.option(
    "--n", "n", type=click.IntRange(2, 10_000_000), default=400, show_default=True, help="Log-spaced frequencies."
)
@click.option("--rigid", is_flag=True, help="Rigid mantle.")
@click.option("--compare-rigid", is_flag=True, help="Add the amplitude ratio deformable/rigid.")
@click.option("--no-core", "no_core", is_flag=True, help="Ignore the fluid core.")
@click.option("--plot", type=click.Path(dir_okay=False), default=None, help="Bode plot into FILE.")
@dpi_option
@click.option(
    "--max-seconds",
    type=float,
    default=60.0,
    show_default=True,
    help="Refuse a grid whose estimated run time (measured on its first points) is longer.",
)
@format_option(default="table", choices=("table", "json", "csv"))
def bode(body, rheology, sets, inp, out, wmin, wmax, n, rigid, compare_rigid, no_core, plot, max_seconds, fmt):
    """Frequency response of one output of BODY to one input (magnitude per unit input, SI).

    The JSON is the library's FrequencyResponse.to_dict() (with --compare-rigid each response
    carries its "ratio")."""
    from freqlib.linear.model import libration_model
    from freqlib.linear.response import UNDERFLOW, estimate_seconds, frequency_response, underflow_start

    checked(None, log_grid, wmin, wmax, n, names=("--wmin", "--wmax"))
    checked("--max-seconds", check_positive, "--max-seconds", max_seconds)
    if plot:
        check_figure_path(plot)
    b, rh = load(body, rheology, sets)
    chi = log_grid(wmin, wmax, n, scale=b.omega)
    model = libration_model(b, rh, rigid=rigid, core=not no_core)
    estimate = estimate_seconds(model, chi, [inp], [out], sample=SAMPLE, repeats=2 if compare_rigid else 1)
    if estimate > max_seconds:
        raise click.BadParameter(
            f"{n} frequencies would take about {estimate:.3g} s (timed on the first {SAMPLE}), "
            f"more than --max-seconds {max_seconds:g}; lower --n or raise --max-seconds",
            param_hint="--n",
        )
    r = frequency_response(model, chi, [inp], [out])
    start = underflow_start(r)  # at --wmax 1e300 the magnitude was 0 with a phase of -360 deg
    if start is not None:
        raise click.BadParameter(
            f"the magnitude underflows double precision from chi/omega = {start:.3g} on "
            f"(|G| < {UNDERFLOW:g}); give a --wmax below it (got {wmax:g})",
            param_hint="--wmax",
        )
    headers = ["chi_over_omega", "magnitude", "phase_deg"]
    if compare_rigid:
        r = r.compared_to(frequency_response(libration_model(b, rh, rigid=True, core=not no_core), chi, [inp], [out]))
        headers.append("ratio")
    if plot:
        from freqlib.freemodes.modes import modes
        from freqlib.plotting.plots import bode_plot

        save_figure(bode_plot(r, modes=modes(model), title=figure_subject(b, rh, rigid)), plot)
    d = r.to_dict()
    pair = {"chi_over_omega": d["chi_over_omega"], **d["responses"][0]}
    emit(
        fmt,
        data=d,
        headers=headers,
        rows=list(zip(*[pair[h] for h in headers])),
        title=f"{b.name}: {out} / {inp} ({r.method}; rheology {rh.name}{', rigid' if rigid else ''})",
    )
