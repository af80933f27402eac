"""``freqlib calibrate BODY``: fit a rheology to observed Love numbers and free modes."""

from __future__ import annotations

from pathlib import Path

import click

import freqlib
from freqlib.catalogue.columns import write_atomic
from freqlib.cli.common import checked, format_option, parse_sets
from freqlib.cli.output import emit, render_table
from freqlib.foundation.parsing import parse_duration, parse_number


@click.command()
@click.argument("body")
@click.option(
    "--rheology",
    "family",
    type=click.Choice(["kv", "maxwell", "voigt", "andrade"]),
    required=True,
    help="The rheology family to fit.",
)
@click.option(
    "--elements",
    type=click.IntRange(1, 20),
    default=1,
    show_default=True,
    help="Number of Maxwell elements (maxwell) or of Kelvin elements (voigt).",
)
@click.option("--chandler-period", "period", default=None, metavar="TIME", help="Observed wobble period, e.g. 433d.")
@click.option("--chandler-q", "q", default=None, metavar="Q", help="Observed wobble quality factor, e.g. 127.")
@click.option(
    "--love",
    "loves",
    multiple=True,
    metavar="K@FREQ",
    help="Complex Love number at a frequency: 0.2803-0.01944j@diurnal, @0.5w, or @rad/s; repeatable.",
)
@click.option("--tau", "tau", default=None, metavar="TIME", help="Characteristic time (eq tau), e.g. 10.6h.")
@click.option("--fix", "fixes", multiple=True, metavar="NAME=VALUE", help="Hold a nondimensional parameter fixed.")
@click.option(
    "--method",
    type=click.Choice(["eigen", "formula"]),
    default="eigen",
    show_default=True,
    help="Mode observables by the full model's eigenvalue or by the closed forms.",
)
@click.option("--spread", is_flag=True, help="Refit with every input moved by half a unit of its last digit.")
@click.option("--save", type=click.Path(dir_okay=False), default=None, help="Write the fitted rheology (TOML).")
@click.option("--set", "sets", multiple=True, metavar="SECTION.KEY=VALUE", help="Override a table entry.")
@format_option(choices=("table", "json"))
def calibrate(body, family, elements, period, q, loves, tau, fixes, method, spread, save, sets, fmt):
    """Fit a rheology of BODY to observed Love numbers and free-mode periods and Q (Section chandler).

    Every observation's uncertainty is half a unit of its last printed digit."""
    from freqlib.calibration.fit import (
        ObservedCharacteristicTime,
        ObservedPeriod,
        ObservedQ,
        parse_love,
        rounding_spread,
    )
    from freqlib.calibration.fit import calibrate as fit

    b = freqlib.load_body(body, overrides=parse_sets(sets))
    obs = []
    if period is not None:
        p, sp = checked("--chandler-period", parse_duration, period, "the Chandler period")
        obs.append(ObservedPeriod(p, sigma=sp))
    if q is not None:
        qv, sq = checked("--chandler-q", parse_number, q, "the Chandler Q")
        obs.append(ObservedQ(qv, sigma=sq))
    obs += [checked("--love", parse_love, text, b.omega) for text in loves]
    if tau is not None:
        t, st = checked("--tau", parse_duration, tau, "tau")
        obs.append(ObservedCharacteristicTime(t, sigma=st))
    fixed = {}
    for item in fixes:
        k, sep, v = item.partition("=")
        try:
            fixed[k.strip()] = float(v)
        except ValueError:
            raise click.BadParameter(f"{item!r} is not NAME=NUMBER", param_hint="--fix") from None
    n = {"maxwell": elements, "voigt": elements - 1}.get(family, 1)  # voigt: Kelvin elements beyond the first
    r = fit(b, family, obs, fixed, method=method, n=n)
    if spread:
        r = r.with_spread(rounding_spread(b, family, obs, fixed, method=method, n=n))
    if save:
        try:
            text = r.toml(b)
            write_atomic(save, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"))
        except OSError as exc:
            raise click.BadParameter(f"cannot write {save}: {exc}", param_hint="--save") from None
    if not r.exact:
        click.echo("Warning: no exact solution; the best fit is shown (residuals below)", err=True)
    if fmt == "json":
        emit(fmt, data=r.to_dict(), headers=[], rows=[])
        return
    sd = r.standard_deviations
    rows = [
        [k, v, "fixed" if k not in sd else ("no sigma" if sd[k] is None else sd[k])]
        + (list(r.spread[k]) if spread else [])
        for k, v in r.parameters.items()
    ]
    click.echo(f"{b.name}: {family} fitted by method {method} ({'exact' if r.exact else 'best fit'})")
    click.echo(
        render_table(
            ["parameter", "value", "std (from the inputs' rounding)"]
            + (["spread min", "spread max"] if spread else []),
            rows,
        )
    )
    click.echo("")
    click.echo(
        render_table(
            ["observable", "target", "fitted", "residual", "formula", "eigen"],
            [[o["name"], o["target"], o["fitted"], o["residual"], o["formula"], o["eigen"]] for o in r.observables],
            digits=8,
        )
    )
    click.echo("")
    click.echo(render_table(["predicted", "value"], [[k, v] for k, v in r.predicted.items()]))
