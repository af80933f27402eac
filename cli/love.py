"""``freqlib love BODY``: the Love number, Q and phase lag over a frequency grid."""

from __future__ import annotations

import click

import freqlib
from freqlib.cli.common import body_options, checked, dpi_option, format_option, load, save_figure
from freqlib.cli.output import emit
from freqlib.foundation.parsing import log_grid

COLUMNS = ["sigma_over_omega", "sigma_rad_per_s", "k_re", "k_im", "k_abs", "q", "phase_lag_rad"]


@click.command()
@body_options
@click.option("--wmin", type=float, default=1e-3, show_default=True, help="Lowest σ/ω.")
@click.option("--wmax", type=float, default=10.0, show_default=True, help="Highest σ/ω.")
@click.option(
    "--n",
    "n",
    type=click.IntRange(2, 1_000_000),
    default=41,
    show_default=True,
    help="Number of log-spaced frequencies.",
)
@click.option(
    "--plot",
    "plot",
    type=click.Path(dir_okay=False, writable=True),
    default=None,
    help="Draw Re and Im of k(σ)/k(0) into FILE (png, pdf, svg).",
)
@dpi_option
@format_option()
def love(body, rheology, sets, wmin, wmax, n, plot, fmt):
    """Love number k(σ), Q(σ) and phase lag δ(σ) of BODY over a frequency grid."""
    checked(None, log_grid, wmin, wmax, n, names=("--wmin", "--wmax"))
    b, rh = load(body, rheology, sets)
    curve = freqlib.love_curve(b, rh, log_grid(wmin, wmax, n, scale=b.omega))
    if plot:
        from freqlib.plotting.plots import love_plot

        save_figure(love_plot(curve), plot)
    d = curve.to_dict()
    emit(
        fmt,
        data=d,
        headers=COLUMNS,
        rows=list(zip(*[d[c] for c in COLUMNS])),
        title=f"{b.name}: Love number, rheology {rh.name}, k(0) = {d['k0']:.6g}",
    )
