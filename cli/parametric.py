"""``freqlib parametric BODY``: parametric resonances (Floquet analysis, docs/parametric.md)."""

from __future__ import annotations

import click

from freqlib.cli.common import (
    body_options,
    checked,
    dpi_option,
    figure_subject,
    format_option,
    load,
    model_options,
    save_figure,
)
from freqlib.cli.output import emit, render_table
from freqlib.cli.progress import progress_bar, quiet_option

TABLE_HEADERS = [
    "mode",
    "Re lambda (1/s)",
    "Floquet Re (1/s)",
    "Floquet Im (1/s)",
    "j",
    "harmonic (d)",
    "margin",
    "half-width (chi/w)",
    "lifted",
]


def _table_rows(table, omega):
    rows = []
    for row in table.table_rows(omega):
        name, lam_re, fl_re, fl_im, j, period_d, margin, lower, half, lifted = row
        margin_text = None if margin is None else (f">{margin:.4g}" if lower else margin)
        rows.append([name, lam_re, fl_re, fl_im, j, period_d, margin_text, half, lifted])
    return rows


@click.command()
@body_options
@model_options
@click.option("--map", "do_map", is_flag=True, help="Compute the stability map (largest Floquet growth rate).")
@click.option(
    "--pump",
    default="c22",
    show_default=True,
    metavar="NAME",
    help="Pumped component of the map: c20, c21, s21, c22, s22 (eq Stokes2) or dJ_11 ... dJ_23.",
)
@click.option(
    "--chi-range",
    type=(float, float),
    default=None,
    metavar="A B",
    help="chi/omega range of the map [default: 0.5 to 2.5 sigma_l/omega].",
)
@click.option(
    "--eps-range",
    type=(float, float),
    default=(0.0, 0.5),
    show_default=True,
    metavar="C D",
    help="Pump amplitude range (units of omega^2, as c1, c2).",
)
@click.option(
    "--n",
    "n",
    type=(click.IntRange(1, 2000), click.IntRange(1, 2000)),
    default=(41, 21),
    show_default=True,
    metavar="NCHI NEPS",
    help="Grid size.",
)
@click.option(
    "--damping",
    type=click.Choice(["eta_c_over_omega", "eta_over_omega"]),
    default=None,
    help="Map over (chi, this damping parameter) at --eps instead of (chi, eps).",
)
@click.option(
    "--damping-range",
    type=(float, float),
    default=None,
    metavar="LO HI",
    help="Damping range (log-spaced, NEPS values).",
)
@click.option("--eps", "eps_fixed", type=float, default=0.1, show_default=True, help="Pump amplitude of a damping map.")
@click.option(
    "--states",
    type=click.Choice(["full", "longitude", "polar"]),
    default="full",
    show_default=True,
    help="Analyse the full model or one of its invariant blocks.",
)
@click.option(
    "--workers",
    type=click.IntRange(1, 64),
    default=None,
    help="Local Dask worker processes of the map (1: in this process) [default: in this process if short, "
    "else one per core].",
)
@click.option(
    "--scheduler", default=None, metavar="ADDRESS", help="A Dask scheduler (tcp://host:port or a scheduler file)."
)
@click.option(
    "--max-seconds",
    type=float,
    default=600.0,
    show_default=True,
    help="Refuse a map whose estimated run time is longer.",
)
@click.option("--plot", type=click.Path(dir_okay=False), default=None, help="Draw the map into FILE.")
@dpi_option
@quiet_option
@format_option(choices=("table", "json"))
def parametric(
    body,
    rheology,
    sets,
    rigid,
    no_core,
    do_map,
    pump,
    chi_range,
    eps_range,
    n,
    damping,
    damping_range,
    eps_fixed,
    states,
    workers,
    scheduler,
    max_seconds,
    plot,
    quiet,
    fmt,
):
    """Parametric resonances of BODY: Floquet exponents and tongue margins under its own orbit, and maps."""
    from freqlib.foundation.parsing import linear_grid, log_interval_grid
    from freqlib.foundation.units import convert
    from freqlib.freemodes.modes import modes as compute_modes
    from freqlib.linear.model import libration_model
    from freqlib.parametric.maps import chi_grid, floquet_map
    from freqlib.parametric.tongues import ParametricReport, parametric_resonances

    if plot and not do_map:
        raise click.BadParameter("--plot draws the map: add --map", param_hint="--plot")
    if (damping is None) != (damping_range is None):
        raise click.BadParameter("--damping and --damping-range go together", param_hint="--damping")
    if not max_seconds > 0:
        raise click.BadParameter(f"must be > 0, got {max_seconds}", param_hint="--max-seconds")
    b, rh = load(body, rheology, sets)
    model = libration_model(b, rh, rigid=rigid, core=not no_core)
    ms = compute_modes(model)
    result = None
    if do_map:  # first: its bad input (ε bound, run time) is refused before any work
        nchi, ny = n
        chi = checked("--chi-range", chi_grid, model, nchi, chi_range, modes=ms)
        if damping is None:
            eps = checked("--eps-range", linear_grid, *eps_range, ny, name="--eps-range")
            damp = None
        else:
            ys = checked("--damping-range", log_interval_grid, *damping_range, ny, name="--damping-range")
            eps, damp = eps_fixed, (damping, ys)
        with progress_bar(nchi, f"{b.name}: Floquet map", quiet=quiet) as progress:
            result = floquet_map(
                model,
                chi,
                eps,
                pump=pump,
                damping=damp,
                states=None if states == "full" else states,
                workers=workers,
                scheduler=scheduler,
                max_seconds=max_seconds,
                progress=progress,
            )
        if plot:
            from freqlib.plotting.floquet import floquet_map_plot

            save_figure(floquet_map_plot(result, title=figure_subject(b, rh, rigid)), plot)
    resonances = None
    if b.orbit is not None and b.orbit.resonance is not None:
        with progress_bar(5, f"{b.name}: own forcing", quiet=quiet) as progress:
            resonances = parametric_resonances(model, modes=ms, progress=progress)
    report = ParametricReport(b.name, b.omega, resonances, result)
    for w in report.warnings:
        click.echo(f"Warning: {w}", err=True)
    if fmt == "json":
        emit(fmt, data=report.to_dict(), headers=[], rows=[])
        return
    if resonances is None and result is None:
        click.echo(f"{b.name}: no spin-orbit resonance, no orbital forcing to analyse (a map: --map --chi-range A B)")
    if resonances is not None:
        table = resonances.to_dict()
        click.echo(
            f"{b.name}: own orbital forcing, {table['harmonics']} harmonics on a common period of "
            f"{convert(table['period_s'], 's', 'day', 'time'):.6g} d "
            f"(largest frequency shift {table['frequency_error_rad_per_s']:.2g} rad/s); "
            f"largest Floquet growth rate {table['growth_rate_per_s']:.4g} 1/s"
        )
        click.echo(render_table(TABLE_HEADERS, _table_rows(resonances, b.omega), digits=5))
        click.echo(
            "margin: distance of the harmonic from its tongue's centre in half-widths (< 1: inside; '>': "
            "a lower bound, the tongue is too thin to resolve); lifted: damped even at the tongue's centre"
        )
    if result is not None:
        rows = [list(r) for r in result.row_maxima()]
        click.echo("")
        click.echo(f"{b.name}: {pump} pump, largest growth rate per row ({result.seconds:.1f} s)")
        click.echo(render_table([result.y_name, "max growth (1/s)", "at chi/omega"], rows, digits=5))
        if result.tongues:
            click.echo(
                "tongue roots chi = 2 sigma0/j: "
                + ", ".join(f"{name} j={j} at {x:.5g}" for name, j, x in result.tongue_roots())
            )
