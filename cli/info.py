"""``freqlib info``: versions and where the tables are."""

from __future__ import annotations

import click

import freqlib
from freqlib.cli.common import format_option
from freqlib.cli.output import emit


@click.command()
@format_option(choices=("table", "json"))
def info(fmt):
    """Versions of freqlib and its dependencies, and where the tables are."""
    from freqlib.catalogue.listing import package_info

    result = package_info(freqlib.__version__)
    rows = [[k, v] for k, v in result.versions] + [["tables", result.tables], ["bodies", ", ".join(result.bodies)]]
    emit(fmt, data=result.to_dict(), headers=["item", "value"], rows=rows)
