"""``freqlib integrate`` and ``freqlib crosscheck``: the time-domain integrator (docs/timedomain.md)."""

from __future__ import annotations

import os

import click

from freqlib.catalogue.columns import SUFFIXES, write_atomic, write_columns
from freqlib.cli.common import body_options, checked, dpi_option, load, save_figure
from freqlib.cli.output import render_table, to_json
from freqlib.cli.progress import progress_bar, quiet_option
from freqlib.foundation.errors import check_finite, check_positive
from freqlib.foundation.units import convert

OUTPUT_SUFFIXES = SUFFIXES
__all__ = ["integrate", "write_atomic"]  # write_atomic: the library's, used by the tests from here too


def check_output_path(path: str, param: str, suffixes=OUTPUT_SUFFIXES) -> None:
    if not path.endswith(suffixes):
        raise click.BadParameter(f"{path}: give a file ending in {' or '.join(suffixes)}", param_hint=param)
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d) or not os.access(d, os.W_OK):
        raise click.BadParameter(f"{path}: directory {d} does not exist or is not writable", param_hint=param)


@click.command()
@body_options
@click.option("--years", type=float, required=True, help="Simulated Julian years.")
@click.option(
    "--tilt",
    "tilt",
    type=float,
    default=None,
    metavar="DEG",
    help="Tilt of the core cavity about e1 of the mantle frame (degrees).",
)
@click.option("--rtol", type=float, default=1e-10, show_default=True, help="Relative tolerance of each step.")
@click.option("--atol", type=float, default=None, help="Absolute tolerance (rad; default: --rtol).")
@click.option(
    "--forcing",
    type=click.Choice(["table", "ephemeris"]),
    default="table",
    show_default=True,
    help="The body's [orbit] (Cassini state, precessing Keplerian orbit) or its [ephemeris] "
    "(the Moon: the Earth and the Sun).",
)
@click.option(
    "--true-anomaly",
    "anomaly",
    type=click.Choice(["exact", "series"]),
    default="exact",
    show_default=True,
    help="Kepler's equation solved exactly, or the seed's series eq true.an.",
)
@click.option(
    "--prestress",
    type=click.Choice(["equilibrium", "inpop19a"]),
    default="equilibrium",
    show_default=True,
    help="Fossil deformation: eq BKov2 or eq prestress_inpop.",
)
@click.option(
    "--start",
    type=click.Choice(["guiding", "forced"]),
    default="guiding",
    show_default=True,
    help="Initial state: the guiding motion, or the linear forced solution at t = 0.",
)
@click.option(
    "--output-step",
    "output_step",
    type=float,
    default=None,
    metavar="DAYS",
    help="Output interval in days (default: a tenth of a rotation).",
)
@click.option(
    "--output",
    "output",
    type=click.Path(dir_okay=False),
    default=None,
    help="Write the time series to FILE.csv or FILE.npz (atomically).",
)
@click.option(
    "--plot",
    "plot",
    type=click.Path(dir_okay=False),
    default=None,
    help="Draw the librations and the path of (ω1, ω2)/|ω| into FILE (png, pdf, svg).",
)
@dpi_option
@quiet_option
@click.option("--format", "fmt", type=click.Choice(["table", "json"]), default="table", show_default=True)
def integrate(
    body,
    rheology,
    sets,
    years,
    tilt,
    rtol,
    atol,
    forcing,
    anomaly,
    prestress,
    start,
    output_step,
    output,
    plot,
    quiet,
    fmt,
):
    """Integrate the nonlinear libration equations of BODY (seed eqs eqrot3, def1k-def3k)."""
    from freqlib.timedomain.run import default_output_step
    from freqlib.timedomain.run import integrate as run_integrate

    checked("--years", check_positive, "the duration", years)
    if not checked("--rtol", check_positive, "rtol", rtol) < 1e-2:
        raise click.BadParameter(f"must be in (0, 1e-2), got {rtol}", param_hint="--rtol")
    if atol is not None:
        checked("--atol", check_positive, "atol", atol)
    if output_step is not None:
        checked("--output-step", check_positive, "the output step", output_step)
    if tilt is not None and not abs(checked("--tilt", check_finite, "the tilt", tilt)) < 90:
        raise click.BadParameter(f"must be in (-90, 90) degrees, got {tilt}", param_hint="--tilt")
    if output:
        check_output_path(output, "--output")
    b, rh = load(body, rheology, sets)
    if anomaly == "series":
        from dataclasses import replace

        from freqlib.timedomain.run import forcing_of

        forcing = replace(forcing_of(b, forcing), exact_kepler=False)
    step = convert(output_step, "day", "s", "time") if output_step is not None else default_output_step(b)
    with progress_bar(100, f"integrating {b.name}", quiet=quiet) as progress:
        run = run_integrate(
            b,
            years=years,
            rheology=rh,
            tilt=None if tilt is None else convert(tilt, "deg", "rad", "angle"),
            rtol=rtol,
            atol=atol,
            forcing=forcing,
            prestress=prestress,
            start=start,
            output_step=step,
            progress=progress,
        )
    if output:
        write_columns(output, run.column_names, run.table())
    if plot:
        from freqlib.plotting.timedomain import run_plot

        save_figure(run_plot(run), plot)
    d = run.to_dict()
    if fmt == "json":
        click.echo(to_json(d))
        return
    s = d["solver"]
    click.echo(f"{b.name}: {years:g} yr, rheology {d['system']['rheology']}, forcing {d['system']['forcing']}")
    rows = [
        [k, s[k]]
        for k in (
            "method",
            "stages",
            "order",
            "steps",
            "rejected",
            "newton_failures",
            "newton_iterations",
            "rhs_calls",
            "rhs_states",
            "jacobians",
            "factorizations",
            "h_min",
            "h_max",
            "wall_time_s",
            "rtol",
            "atol",
        )
    ]
    rows += [[k, d[k]] for k in ("samples",)]
    rows += [
        [f"{k} (conserved without torque/dissipation)", d[k]]
        for k in ("angular_momentum_rel_drift", "energy_rel_change")
        if k in d
    ]
    click.echo(render_table(["quantity", "value"], rows))
    if output:
        click.echo(f"wrote {output} ({d['samples']} rows, columns: {', '.join(d['columns'])})")
