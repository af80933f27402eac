"""``freqlib cassini``: the Cassini state and the inertial offsets of the mantle and the core."""

from __future__ import annotations

import click

import freqlib
from freqlib.cli.common import (
    body_maker,
    body_options,
    dpi_option,
    figure_subject,
    format_option,
    load,
    model_options,
    parameter_unit,
    save_figure,
    sweep_range_options,
    sweep_values,
)
from freqlib.cli.output import emit
from freqlib.cli.progress import progress_bar, quiet_option
from freqlib.foundation.units import convert

KEYS = ("delta_m1", "delta_m2", "delta_c1", "delta_c2")


def _rows(r) -> list[list]:
    rows = []
    f = r.formula
    diff = r.difference()
    for k in KEYS + ("libration_amplitude",):
        d = getattr(r.direct, k)
        fv = getattr(f, k) if f is not None else None
        rel = diff.get(k)
        rows.append([k, d, convert(d, "rad", "arcsec", "angle") if d is not None else None, fv, rel])
    return rows


@click.command()
@body_options
@model_options
@click.option(
    "--sweep",
    "param",
    default=None,
    metavar="PARAM",
    help="Sweep f_c, f0, eta_c_over_omega, core_tilt_deg or a table entry SECTION.KEY.",
)
@sweep_range_options(required=False)
@click.option(
    "--plot",
    type=click.Path(dir_okay=False),
    default=None,
    help="Draw the mean spin on the orbital plane (and the offsets along the sweep) into FILE.",
)
@dpi_option
@click.option(
    "--workers",
    type=click.IntRange(1),
    default=None,
    help="Local Dask workers of --sweep (1: in this process) [default: in this process if short, else one per core].",
)
@click.option(
    "--scheduler", default=None, metavar="ADDRESS", help="A Dask scheduler (tcp://host:port or a scheduler file)."
)
@quiet_option
@format_option(choices=("table", "json"))
def cassini(body, rheology, sets, rigid, no_core, param, start, stop, n, log, plot, workers, scheduler, quiet, fmt):
    """Cassini state of BODY and the inertial offsets of its mantle and core (Section offsetsec)."""
    from freqlib.cassini.offsets import cassini_offsets, offsets_sweep
    from freqlib.linear.model import libration_model

    core = not no_core
    if param is None:
        if start is not None or stop is not None:
            raise click.BadParameter("--from/--to need --sweep PARAM", param_hint="--sweep")
        if workers is not None or scheduler is not None:
            raise click.BadParameter("--workers/--scheduler run a sweep: add --sweep PARAM", param_hint="--sweep")
        b, rh = load(body, rheology, sets)
        r = cassini_offsets(libration_model(b, rh, rigid=rigid, core=core))
        if plot:
            from freqlib.plotting.plots import cassini_plot

            save_figure(cassini_plot(r, title=figure_subject(b, rh, rigid)), plot)
        g = r.guiding
        title = (
            f"{b.name}: theta_g = {convert(g.theta_g, 'rad', 'deg', 'angle'):.6g} deg, psidot = {g.psidot:.6g} rad/s, "
            f"phidot/omega = {g.phidot_over_omega:.12g}"
            + (f", Cassini state {g.state}, obliquity {g.chi_p:.6g} rad" if g.resonant else "")
        )
        footer = f"formula: {r.formula.method}" if r.formula else f"no closed form: {r.formula_note}"
        emit(
            fmt,
            data=r.to_dict(),
            headers=["quantity", "direct (rad)", "direct (arcsec)", "formula (rad)", "formula/direct - 1"],
            rows=_rows(r),
            title=title,
            footer=footer,
        )
        return
    if start is None or stop is None:
        raise click.BadParameter("--sweep needs --from and --to", param_hint="--sweep")
    values, _ = sweep_values(start, stop, n, log)
    make = body_maker(body, param, sets)
    rh = None if rheology is None else (lambda b: freqlib.resolve_rheology(b, rheology))
    with progress_bar(len(values), f"{body}: offsets along {param}", quiet=quiet) as progress:
        res = offsets_sweep(make, values, param=param, rheology=rh, rigid=rigid, core=core, progress=progress,
                            workers=workers, scheduler=scheduler)  # fmt: skip
    if plot:
        from freqlib.plotting.plots import cassini_plot

        base = make(values[0])
        rh0 = base.rheology if rheology is None else freqlib.resolve_rheology(base, rheology)
        title = figure_subject(base, rh0, rigid)
        save_figure(cassini_plot(res, param, unit=parameter_unit(body, param, sets), title=title), plot)
    data = res.to_dict()
    headers = [
        param,
        "delta_m1_rad",
        "delta_m2_rad",
        "delta_c1_rad",
        "delta_c2_rad",
        "libration_amplitude",
        "formula_delta_m1_rad",
        "formula_delta_m2_rad",
    ]
    rows = [
        [
            v,
            r.direct.delta_m1,
            r.direct.delta_m2,
            r.direct.delta_c1,
            r.direct.delta_c2,
            r.direct.libration_amplitude,
            r.formula.delta_m1 if r.formula else None,
            r.formula.delta_m2 if r.formula else None,
        ]
        for v, r in res
    ]
    emit(fmt, data=data, headers=headers, rows=rows, title=f"{data['body']}: inertial offsets against {param}")
