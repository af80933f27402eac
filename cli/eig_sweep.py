"""``freqlib eig-sweep BODY``: the free modes along a parameter sweep."""

from __future__ import annotations

import click

import freqlib
from freqlib.cli.common import (
    body_maker,
    body_options,
    dpi_option,
    format_option,
    model_options,
    parameter_unit,
    save_figure,
    sweep_range_options,
    sweep_values,
)
from freqlib.cli.output import emit
from freqlib.cli.progress import progress_bar, quiet_option


@click.command("eig-sweep")
@body_options
@model_options
@click.option(
    "--param",
    required=True,
    metavar="NAME",
    help="f0, f_c, eta_c_over_omega, core_tilt_deg, or a table entry SECTION.KEY.",
)
@sweep_range_options(required=True)
@click.option(
    "--plot",
    type=click.Path(dir_okay=False),
    default=None,
    help="Draw x_la and x_dw (numeric and closed form) against the parameter into FILE.",
)
@dpi_option
@click.option(
    "--workers",
    type=click.IntRange(1),
    default=None,
    help="Local Dask worker processes (1: in this process) [default: in this process if short, else one per core].",
)
@click.option(
    "--scheduler", default=None, metavar="ADDRESS", help="A Dask scheduler (tcp://host:port or a scheduler file)."
)
@quiet_option
@format_option()
def eig_sweep(body, rheology, sets, rigid, no_core, param, start, stop, n, log, plot, workers, scheduler, quiet, fmt):
    """Free modes of BODY along a parameter sweep (labels carried continuously)."""
    from freqlib.freemodes.sweep import sweep_modes

    values, log = sweep_values(start, stop, n, log)
    make = body_maker(body, param, sets)
    base = make(values[0])
    rh = None if rheology is None else (lambda b: freqlib.resolve_rheology(b, rheology))
    with progress_bar(len(values), f"{body}: sweeping {param}", quiet=quiet) as progress:
        r = sweep_modes(
            make, values, param=param, rheology=rh, rigid=rigid, core=not no_core, log=log, progress=progress,
            workers=workers, scheduler=scheduler,
        )  # fmt: skip
    for w in r.warnings:
        click.echo(f"Warning: {w}", err=True)
    if plot:
        from freqlib.plotting.plots import sweep_plot

        save_figure(sweep_plot(r, unit=parameter_unit(body, param, sets)), plot)
    cols = r.columns()
    emit(
        fmt,
        data=r.to_dict(),
        headers=list(cols),
        rows=list(zip(*cols.values())),
        title=f"{base.name}: free modes against {param}",
    )
