"""The fuzz harness of issue 16: generated hostile inputs and the contract they must meet.

The contract (docs/reliability.md): a command either exits 0 with a non-empty output that holds
no NaN, or exits 2 with exactly one line on stderr, ``Error: ...``, naming the file, key or
argument at fault.  Never a traceback (exit 1 with an exception), never a NaN in the output,
never a silently empty result.

Strategies here generate (1) body and rheology documents -- valid bundled tables mutated by
deleted keys, wrong types, extreme and non-finite numbers, deep nesting, huge strings, or
replaced by random bytes -- and (2) argument lists for every command of ``freqlib``.
Commands run in-process through click's ``CliRunner`` (the same ``main`` the console script
calls), so a Python exception that escapes is seen as such.
"""

from __future__ import annotations

import copy
import math
import re
import tomllib
from importlib import resources

import tomli_w
from click.testing import CliRunner
from hypothesis import strategies as st

from freqlib.cli.main import main

BODIES = ("moon", "mercury", "earth", "enceladus", "mars")
NAN_TOKEN = re.compile(r"(?<![\w.])-?nan(?![\w])", re.IGNORECASE)


def bundled_document(name: str) -> dict:
    return tomllib.loads((resources.files("freqlib.tables") / f"{name}.toml").read_text(encoding="utf-8"))


def rheology_document() -> dict:
    """A valid rheology file (schema freqlib-rheology/1): the Moon's Kelvin-Voigt, nondimensional."""
    return {
        "schema": "freqlib-rheology/1",
        "rheology": {
            "model": "kelvin_voigt",
            "mu0_over_omega2": {"value": 6.48, "unit": "1", "source": "fuzz seed document"},
            "eta_over_omega": {"value": 1.43e5, "unit": "1", "source": "fuzz seed document"},
        },
    }


# ----------------------------------------------------------------------------- values
FINITE_EXTREMES = [0.0, -0.0, 1e-308, -1e-308, 5e-324, 1e308, -1e308, 1.7976931348623157e308, -1.0, 1e-30, 1e30]
NON_FINITE = [math.nan, math.inf, -math.inf]
WRONG_TYPES = st.one_of(
    st.booleans(),
    st.text(max_size=20),
    st.lists(st.floats(allow_nan=True), max_size=3),
    st.dictionaries(st.text(max_size=5), st.integers(), max_size=2),
    st.integers(min_value=-(2**63), max_value=2**63 - 1),
    st.datetimes(),
)
NUMBERS = st.one_of(
    st.sampled_from(FINITE_EXTREMES + NON_FINITE),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10**6), max_value=10**6),
)
HUGE_STRINGS = st.sampled_from([10**3, 10**4, 10**5, 10**6]).map(lambda n: "x" * n)
REPLACEMENTS = st.one_of(NUMBERS, WRONG_TYPES, HUGE_STRINGS)


def _paths(doc, prefix=()):
    """Every (path, value) of a nested document (dicts and lists)."""
    out = []
    if isinstance(doc, dict):
        items = doc.items()
    elif isinstance(doc, list):
        items = enumerate(doc)
    else:
        return out
    for k, v in items:
        out.append((prefix + (k,), v))
        out += _paths(v, prefix + (k,))
    return out


def _parent(doc, path):
    for k in path[:-1]:
        doc = doc[k]
    return doc


@st.composite
def mutated_document(draw, base: dict) -> tuple[str | bytes, str]:
    """(text or bytes of a TOML file, what was done): ``base`` with 1-3 mutations."""
    kind = draw(st.sampled_from(["mutate", "mutate", "mutate", "mutate", "deep", "bytes", "truncate"]))
    if kind == "bytes":
        return draw(st.binary(min_size=0, max_size=2000)), "random bytes"
    if kind == "deep":
        depth = draw(st.sampled_from([10, 100, 300, 500, 1000, 10000]))
        opener, closer = draw(st.sampled_from([("[", "]"), ("{a = ", "}")]))
        text = tomli_w.dumps(base)
        return f"zz = {opener * depth}1{closer * depth}\n" + text, f"nesting depth {depth}"
    doc = copy.deepcopy(base)
    done = []
    for _ in range(draw(st.integers(1, 3))):
        paths = _paths(doc)
        if not paths:
            break
        path, _ = draw(st.sampled_from(paths))
        parent = _parent(doc, path)
        action = draw(st.sampled_from(["delete", "replace", "replace", "rename"]))
        key = path[-1]
        if action == "delete":
            del parent[key]
        elif action == "replace":
            parent[key] = draw(REPLACEMENTS)
        elif isinstance(parent, dict):
            parent[draw(st.text(min_size=1, max_size=draw(st.sampled_from([5, 300]))))] = parent.pop(key)
        done.append(f"{action} {'.'.join(map(str, path))}")
    try:
        text = tomli_w.dumps(doc)
    except (TypeError, ValueError):  # a value TOML cannot hold (tomli_w refuses it): write it raw
        text = tomli_w.dumps(base) + "\n# unserialisable mutation\n"
    if kind == "truncate":
        text = text[: draw(st.integers(0, len(text)))]
        done.append("truncated")
    return text, "; ".join(done) or "unchanged"


def input_class(what: str) -> str:
    """The class of a generated document, from ``mutated_document``'s description (for the
    statistics of the long run, docs/reliability.md)."""
    if what.startswith("random bytes"):
        return "random bytes"
    if what.startswith("nesting depth"):
        return "deep nesting"
    return "keys mutated, truncated" if what.endswith("truncated") else "keys mutated"


# ----------------------------------------------------------------------------- arguments
ARG_VALUES = st.one_of(
    st.sampled_from(
        ["nan", "-nan", "inf", "-inf", "-1", "0", "1e300", "-1e300", "1e-300", "abc", "", " ", "1e3", "2", "3", "0.5"]
    ),
    st.sampled_from(["moon", "mercury", "earth", "x" * 300, "/", "/dev/null", "/nonexistent/x.toml", "-"]),
    st.sampled_from(["kv", "maxwell", "andrade", "voigt", "rigid", "s22", "alpha_m3", "foo", "core.flattening=1e-3"]),
    st.text(max_size=12),
)
#: integer options whose large values are legitimate but slow: drawn from these
SMALL_INTS = st.sampled_from(["2", "3", "5", "-1", "0", "1", "abc", "1e3", "nan"])


def command_arguments(command) -> st.SearchStrategy:
    """Argument lists for one click command: a body first (most take one), then options."""
    import click

    options = [p for p in command.params if isinstance(p, click.Option)]

    @st.composite
    def build(draw):
        args = [command.name]
        if any(isinstance(p, click.Argument) for p in command.params):
            args.append(draw(st.sampled_from(BODIES + ("x" * 300, "/tmp", "nobody", ""))))
        for _ in range(draw(st.integers(0, 4))):
            if not options:
                break
            opt = draw(st.sampled_from(options))
            name = draw(st.sampled_from(opt.opts + opt.secondary_opts))
            args.append(name)
            if not opt.is_flag and not opt.count:
                is_int = isinstance(opt.type, (click.IntRange,)) or opt.type is click.INT
                args.append(draw(SMALL_INTS if is_int else ARG_VALUES))
        if draw(st.booleans()):
            args.append(draw(st.sampled_from(["--bogus", "-z", "--format", "extra-positional"])))
        return args

    return build()


# ----------------------------------------------------------------------------- the contract
def run(args: list[str]):
    return CliRunner().invoke(main, args, catch_exceptions=True)


def assert_contract(result, args: list[str], must_name: tuple[str, ...] = ()) -> str:
    """Assert the contract on a CliRunner result; return "ok" or "error" for the statistics."""
    where = f"freqlib {' '.join(a[:60] for a in args)}"
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise AssertionError(f"{where}: uncaught {type(result.exception).__name__}: {result.exception}")
    if result.exit_code == 0:
        out = result.stdout
        assert out.strip(), f"{where}: exit 0 with an empty output"
        assert not NAN_TOKEN.search(out), f"{where}: NaN in the output:\n{out[:2000]}"
        return "ok"
    assert result.exit_code == 2, f"{where}: exit {result.exit_code}\n{result.stderr[-2000:]}"
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, f"{where}: {len(lines)} lines on stderr:\n{result.stderr[-2000:]}"
    assert lines[0].startswith("Error: "), f"{where}: {lines[0]}"
    assert len(lines[0]) < 1000, f"{where}: error line of {len(lines[0])} characters"
    if must_name:
        assert any(n in lines[0] for n in must_name), f"{where}: the error names none of {must_name}: {lines[0]}"
    return "error"
