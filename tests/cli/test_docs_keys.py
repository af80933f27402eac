"""The JSON keys documented in docs/cli.md exist in the real output."""

import re
from pathlib import Path

import pytest

from freqlib.cli.main import main

DOC = (Path(__file__).resolve().parents[2] / "docs" / "cli.md").read_text()
BLOCKS = re.findall(r"<!-- json-keys: (.*?) -->\n(.*?)\n", DOC)


def lookup(obj, path):
    head, _, rest = path.partition(".")
    if head.endswith("[]"):
        items = obj[head[:-2]]
        assert isinstance(items, list) and items, path
        return [lookup(i, rest) if rest else i for i in items]
    assert head in obj, f"{head} missing"
    return lookup(obj[head], rest) if rest else obj[head]


def test_every_command_documented():
    assert {b[0].split()[0] for b in BLOCKS} == set(main.commands)


@pytest.mark.parametrize("args,keys", BLOCKS, ids=[b[0] for b in BLOCKS])
def test_documented_keys(args, keys, cli_json):
    data = cli_json(args)  # run once for this test and tests/docs/test_schemas.py
    for key in re.findall(r"`([^`]+)`", keys):
        lookup(data, key)
