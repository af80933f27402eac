"""JSON schemas of every command's ``--format json`` output (docs/schemas/<command>.schema.json).

    python docs/schemas/schemas.py            # regenerate the schemas from the result classes

Each schema (JSON Schema draft 2020-12) is derived from the result class the command prints
(``freqlib.cli.main.RESULTS``): the class's ``json_schema()``, built from its ``json_type``
TypedDict by ``freqlib.foundation.results.schema_of`` -- or ``anyOf`` the classes where an option
chooses between two results (``forced --periodic``, ``cassini --sweep``).  Nothing is inferred
from an output, so an output that drifts from its class fails: tests/docs/test_schemas.py
validates the real output of every ``<!-- json-keys: ... -->`` example of docs/cli.md against the
committed schema with ``jsonschema``, and checks the committed files equal the regenerated ones.
Numbers are ``["number", "null"]``: a non-finite float is written as ``null`` (docs/cli.md).
"""

from __future__ import annotations

import json
import re
import shlex
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
CLI_DOC = HERE.parent / "cli.md"
DIALECT = "https://json-schema.org/draft/2020-12/schema"


def examples() -> list[list[str]]:
    """The documented invocations (argument lists, without --format json)."""
    return [shlex.split(a) for a in re.findall(r"<!-- json-keys: (.*?) -->", CLI_DOC.read_text())]


def schema(command: str) -> dict:
    """The JSON Schema of ``command``'s ``--format json``, from its result class(es)."""
    from freqlib.cli.main import result_types

    parts = [cls.json_schema() for cls in result_types(command)]
    body = parts[0] if len(parts) == 1 else {"anyOf": parts}
    return {"$schema": DIALECT, "title": f"freqlib {command} --format json", **body}


def generate() -> dict[str, dict]:
    """Every command's schema."""
    from freqlib.cli.main import main

    return {command: schema(command) for command in sorted(main.commands)}


def run(args: list[str]) -> dict:
    """The parsed ``--format json`` output of ``freqlib ARGS`` (in-process)."""
    from click.testing import CliRunner

    from freqlib.cli.main import main

    r = CliRunner().invoke(main, args + ["--format", "json"], catch_exceptions=False)
    if r.exit_code != 0:
        raise RuntimeError(f"freqlib {' '.join(args)}: exit {r.exit_code}: {r.output}")
    return json.loads(r.stdout)


def main(argv=None) -> None:
    for old in HERE.glob("*.schema.json"):
        old.unlink()
    for cmd, s in generate().items():
        (HERE / f"{cmd}.schema.json").write_text(json.dumps(s, indent=1) + "\n")
        print(f"wrote docs/schemas/{cmd}.schema.json", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1:])
