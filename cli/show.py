"""``freqlib show BODY``: parameters and derived quantities of a body."""

from __future__ import annotations

import click

from freqlib.cli.common import body_options, format_option, load
from freqlib.cli.output import emit


@click.command()
@body_options
@format_option()
def show(body, rheology, sets, fmt):
    """Parameters and derived quantities of BODY (a bundled name or a TOML file)."""
    from freqlib.catalogue.summary import summarize_body

    b, rh = load(body, rheology, sets)
    result = summarize_body(b, rh)
    emit(
        fmt,
        data=result.to_dict(),
        headers=["quantity", "value", "unit", "seed reference"],
        rows=[[q.key, q.value, q.unit, q.reference] for q in result],
        title=f"{b.name}  ({b.source})",
    )
