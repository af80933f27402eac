"""Helpers shared by the commands: options, body loading, figures, sweep grids."""

from __future__ import annotations

import functools
from collections.abc import Callable

import click

import freqlib
from freqlib.cli.output import FORMATS
from freqlib.foundation.errors import FreqlibError
from freqlib.foundation.parsing import sweep_grid


def checked(hint: str | None, fn: Callable, *args, **kwargs):
    """``fn(*args, **kwargs)``; its :class:`FreqlibError` becomes a bad ``hint`` option, or (``hint``
    None: the message names the options) a usage error -- exit code 2 either way."""
    try:
        return fn(*args, **kwargs)
    except FreqlibError as exc:
        if hint is None:
            raise click.UsageError(str(exc)) from None
        raise click.BadParameter(str(exc), param_hint=hint) from None


def format_option(default: str = "table", choices=FORMATS):
    return click.option(
        "--format", "fmt", type=click.Choice(choices), default=default, show_default=True, help="Output format."
    )


def parse_sets(sets: tuple[str, ...]) -> dict:
    """``--set section.key=value`` pairs -> overrides for :func:`freqlib.load_body`."""
    out = {}
    for item in sets:
        key, sep, value = item.partition("=")
        if not sep:
            raise click.BadParameter(f"{item!r} is not KEY=VALUE", param_hint="--set")
        number, _, unit = value.strip().partition(" ")
        try:
            v = float(number)
        except ValueError:
            raise click.BadParameter(
                f"{item!r}: value must be a number, optionally followed by a unit", param_hint="--set"
            ) from None
        out[key.strip()] = {"value": v, "unit": unit.strip()} if unit.strip() else v
    return out


def body_options(f):
    f = click.option(
        "--set",
        "sets",
        multiple=True,
        metavar="SECTION.KEY=VALUE",
        help="Override a table entry: 'core.flattening=1e-3' (in the entry's unit) or 'core.radius=381 km'; "
        "repeatable.",
    )(f)
    f = click.option(
        "--rheology",
        "rheology",
        default=None,
        metavar="NAME|FILE",
        help="A named rheology of the body's table, 'rigid', or a rheology TOML file.",
    )(f)
    return click.argument("body")(f)


def load(body: str, rheology: str | None, sets: tuple[str, ...]):
    b = freqlib.load_body(body, overrides=parse_sets(sets))
    return b, freqlib.resolve_rheology(b, rheology)


FIGURE_FORMATS = ("png", "pdf", "svg", "eps", "ps")  #: by the file's extension; pdf, svg, eps: vector


def _store_dpi(ctx, param, value):
    if value is not None:
        ctx.meta["freqlib.dpi"] = value
    return value


def dpi_option(f):
    """``--dpi N`` of a command with ``--plot`` (read by :func:`save_figure`); the ``--plot`` path
    is checked before the command computes anything (an empty name is an error, not "no plot")."""

    @functools.wraps(f)
    def command(*args, **kwargs):
        if kwargs.get("plot") is not None:
            check_figure_path(kwargs["plot"])
        return f(*args, **kwargs)

    return click.option(
        "--dpi",
        type=click.IntRange(10, 2400),
        default=None,
        expose_value=False,
        callback=_store_dpi,
        help="Resolution of a raster --plot (png); pdf, svg and eps are vector. Default 150.",
    )(command)


def check_figure_path(path: str) -> str:
    """The format of a ``--plot`` file from its extension; an empty name, a directory or an unknown
    extension is a one-line error (no silent ``.png`` appended)."""
    import os

    if not path.strip():
        raise click.BadParameter("empty file name", param_hint="--plot")
    if os.path.isdir(path):
        raise click.BadParameter(f"{path}: is a directory", param_hint="--plot")
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext not in FIGURE_FORMATS:
        raise click.BadParameter(
            f"{path}: give a file ending in {', '.join('.' + e for e in FIGURE_FORMATS)} "
            f"(the extension chooses the format), got {('.' + ext) if ext else 'no extension'}",
            param_hint="--plot",
        )
    return ext


def save_figure(axes, path: str) -> None:
    """Save the figure of ``axes`` (what a ``*_plot`` returns: one axes or a sequence) in the format
    of its extension (``--dpi`` for raster ones), atomically: an interrupted or failing write leaves
    no half-written file.  Bad paths are one-line errors (exit 2)."""
    fig = axes.figure if hasattr(axes, "figure") else list(axes)[0].figure
    from freqlib.catalogue.columns import write_atomic

    ext = check_figure_path(path)
    ctx = click.get_current_context(silent=True)
    dpi = (ctx.meta.get("freqlib.dpi") if ctx is not None else None) or 150
    try:
        write_atomic(path, lambda tmp: fig.savefig(tmp, format=ext, dpi=dpi))
    except (OSError, ValueError) as exc:
        raise click.BadParameter(f"cannot write {path}: {one_line(exc)}", param_hint="--plot") from None


def figure_subject(body, rheology=None, rigid: bool = False) -> str:
    """The subject of a figure's title: the body and its mantle (``Moon, Maxwell mantle``)."""
    from freqlib.plotting.labels import subject

    return subject(body.name, None if rigid or rheology is None else rheology.name)


def parameter_unit(body: str, param: str, sets: tuple[str, ...] = ()) -> str | None:
    """The unit of a swept parameter: of a body-level name, or of the table entry SECTION.KEY
    (the unit ``--from``/``--to`` are given in); None if the table has no such entry."""
    from freqlib.catalogue.entries import table_entries
    from freqlib.plotting.labels import PARAMETER_UNITS

    if param in PARAMETER_UNITS:
        return PARAMETER_UNITS[param]
    entry = table_entries(body).get(param)  # the table's unit (an override keeps the entry's unit)
    return None if entry is None else entry.unit


def one_line(text) -> str:
    return " ".join(str(text).split())


def model_options(f):
    f = click.option("--no-core", "no_core", is_flag=True, help="Ignore the fluid core.")(f)
    return click.option("--rigid", is_flag=True, help="Rigid mantle.")(f)


def sweep_range_options(required: bool):
    """``--from``, ``--to``, ``--n``, ``--log/--linear`` of a sweep."""

    def deco(f):
        f = click.option(
            "--log/--linear", "log", default=None, help="Spacing (default: log when the range spans > 1 decade)."
        )(f)
        f = click.option(
            "--n", "n", type=click.IntRange(2, 100000), default=41, show_default=True, help="Number of values."
        )(f)
        f = click.option("--to", "stop", type=float, required=required, default=None, help="Last value.")(f)
        return click.option("--from", "start", type=float, required=required, default=None, help="First value.")(f)

    return deco


def sweep_values(start: float, stop: float, n: int, log: bool | None, *, hint: str = "--from/--to"):
    """(values, log) of :func:`freqlib.foundation.parsing.sweep_grid` for ``--from/--to/--n/--log``."""
    return checked("--log" if log else hint, sweep_grid, start, stop, n, log)


def body_maker(body: str, param: str, sets: tuple[str, ...]):
    """``value -> Body`` for a sweep of ``param`` (a body-level parameter or a table entry)."""
    from freqlib.freemodes.sweep import body_setter

    setter = body_setter(param)
    overrides = parse_sets(sets)
    if setter is not None:
        base = freqlib.load_body(body, overrides=overrides)
        return lambda v: setter(base, v)
    return lambda v: freqlib.load_body(body, overrides={**overrides, param: v})
