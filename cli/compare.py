"""``freqlib compare``: every observation of a body beside the model's prediction."""

from __future__ import annotations

import click

from freqlib.cli.common import body_options, dpi_option, format_option, load, save_figure
from freqlib.cli.output import emit


@click.command()
@body_options
@click.option(
    "--observations",
    "observations",
    default=None,
    metavar="NAME|FILE",
    help="An observation table (schema freqlib-observations/1; default: the body's bundled one).",
)
@click.option("--plot", type=click.Path(dir_okay=False), default=None, help="Draw predictions against data into FILE.")
@dpi_option
@format_option()
def compare(body, rheology, sets, observations, plot, fmt):
    """Every observation of BODY beside the full model's prediction and the closed form, z and chi^2."""
    from freqlib.inference.compare import compare as run

    b, rh = load(body, rheology, sets)
    r = run(b, observations, rheology=rh)
    if plot:
        from freqlib.plotting.observations import compare_plot

        save_figure(compare_plot(r), plot)
    rows = [
        [x.name, x.kind, x.observed, x.sigma, x.unit, x.predicted, x.predicted_formula, x.z, x.reason or ""]
        for x in r.rows
    ]
    emit(
        fmt,
        data=r.to_dict(),
        headers=["name", "kind", "observed", "sigma", "unit", "predicted", "formula", "z", "note"],
        rows=rows,
        title=f"{r.body}: model ({r.rheology}) against {r.observations}",
        footer=f"chi2 = {r.chi2:.6g} for {r.dof} predicted values ({len(r.unpredicted)} not predicted); "
        "sources: --format json",
    )
