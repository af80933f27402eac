"""Every command's JSON output against its committed schema (docs/schemas/), derived from the
result class the command prints (freqlib.cli.main.RESULTS) and checked by jsonschema."""

import copy
import importlib.util
import json
import shlex
from pathlib import Path

import jsonschema
import pytest

from freqlib.cli.main import RESULTS, main, result_types

DIR = Path(__file__).resolve().parents[2] / "docs" / "schemas"
spec = importlib.util.spec_from_file_location("schemas", DIR / "schemas.py")
schemas = importlib.util.module_from_spec(spec)
spec.loader.exec_module(schemas)
EXAMPLES = schemas.examples()


@pytest.fixture
def output(cli_json):
    """The parsed output of an example (run once per session, shared with tests/cli/test_docs_keys.py)."""
    return lambda args: cli_json(shlex.join(args))


def committed(cmd):
    return json.loads((DIR / f"{cmd}.schema.json").read_text())


def errors(doc, schema):
    return [e.message for e in jsonschema.Draft202012Validator(schema).iter_errors(doc)]


def test_every_command_has_a_schema_a_result_class_and_an_example():
    assert {p.name.removesuffix(".schema.json") for p in DIR.glob("*.schema.json")} == set(main.commands)
    assert set(RESULTS) == set(main.commands)
    assert {a[0] for a in EXAMPLES} == set(main.commands)


def test_committed_schemas_are_valid_json_schemas():
    for cmd in main.commands:
        jsonschema.Draft202012Validator.check_schema(committed(cmd))


@pytest.mark.parametrize("args", EXAMPLES, ids=[" ".join(a) for a in EXAMPLES])
def test_output_matches_schema(args, output):
    assert errors(output(args), committed(args[0])) == []


def test_schemas_are_current():
    # regenerate with `python docs/schemas/schemas.py` when a result class changes
    assert schemas.generate() == {cmd: committed(cmd) for cmd in main.commands}


def test_every_result_class_of_a_command_is_exercised(output):
    """A command with two result classes (anyOf) has an example printing each."""
    for cmd in main.commands:
        docs = [output(a) for a in EXAMPLES if a[0] == cmd]
        for cls in result_types(cmd):
            assert any(not errors(d, cls.json_schema()) for d in docs), (cmd, cls.__name__)


def test_schema_can_fail(output):
    doc = output(["forced", "moon"])
    schema = committed("forced")
    extra = dict(doc, undocumented=1)
    assert errors(extra, schema)
    missing = {k: v for k, v in doc.items() if k != "harmonics"}
    assert errors(missing, schema)
    wrong = copy.deepcopy(doc)
    wrong["harmonics"][0]["amplitude_arcsec"] = "large"
    assert errors(wrong, schema)
    wrong = copy.deepcopy(doc)
    wrong["harmonics"][0]["extra"] = 1.0
    assert errors(wrong, schema)
