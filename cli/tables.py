"""``freqlib tables``: the seed's Tables 1 and 2 recomputed."""

from __future__ import annotations

import click

from freqlib.cli.common import format_option
from freqlib.cli.output import emit


@click.command()
@format_option()
def tables(fmt):
    """The seed's Tables 1 and 2 recomputed, beside the seed's values."""
    from freqlib.catalogue.seedtables import seed_tables

    result = seed_tables()
    emit(
        fmt,
        data=result.to_dict(),
        headers=["body", "column", "freqlib", "seed", "rel. diff"],
        rows=result.table_rows(),
        title="Seed Tables 1-2 (and footnote mol) recomputed from the seed's inputs",
    )
