"""``freqlib bodies``: the bundled bodies, one line each."""

from __future__ import annotations

import click

from freqlib.cli.common import format_option
from freqlib.cli.output import emit


@click.command()
@format_option()
def bodies(fmt):
    """The bundled bodies, one line each."""
    from freqlib.catalogue.listing import bundled_bodies

    result = bundled_bodies()
    emit(fmt, data=result.to_dict(), headers=["name", "description"], rows=[[b.name, b.description] for b in result])
