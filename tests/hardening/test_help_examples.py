"""``--help`` examples that work (issue 16): every example printed by every command's ``--help``
(its ``Examples:`` block, cli/examples.py) is run and exits 0; every ``freqlib ...`` command
quoted inline in README.md and docs/*.md names options its command has (the fenced blocks are
run by tests/docs/test_snippets.py)."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import click
import pytest
from click.testing import CliRunner

from freqlib.cli.main import main

ROOT = Path(__file__).resolve().parents[2]


def help_examples() -> list[tuple[str, str]]:
    """(command, line) of every line of the ``Examples:`` block of every command's ``--help``."""
    out = []
    for name in sorted(main.commands):
        text = CliRunner().invoke(main, [name, "--help"]).stdout
        block = text.split("Examples:\n", 1)[1] if "Examples:\n" in text else ""
        out += [(name, line.strip()) for line in block.splitlines() if line.strip().startswith("freqlib ")]
    return out


EXAMPLES = help_examples()


def test_every_command_prints_an_example():
    assert {name for name, _ in EXAMPLES} == set(main.commands)


@pytest.mark.parametrize(("name", "line"), EXAMPLES, ids=[line[8:60] for _, line in EXAMPLES])
def test_help_example_runs(name, line, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # examples that write a file write it here
    argv = shlex.split(line)[1:]
    assert argv[0] == name
    r = CliRunner().invoke(main, argv, catch_exceptions=False)
    assert r.exit_code == 0, (line, r.stderr[-1000:])
    assert r.stdout.strip(), line
    for token in argv:  # a file the example names is written
        if re.fullmatch(r"[\w.-]+\.(png|pdf|svg|csv|npz)", token):
            assert (tmp_path / token).stat().st_size > 0, token


def _inline_commands():
    """(page, text) of every inline `freqlib CMD ...` of README.md and docs/*.md."""
    out = []
    for page in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]:
        for m in re.finditer(r"`(freqlib [^`]+)`", page.read_text(encoding="utf-8")):
            out.append((page.name, m.group(1)))
    return out


def test_inline_commands_of_the_docs_name_real_options():
    checked = 0
    for page, text in _inline_commands():
        words = text.split()
        command = main.commands.get(words[1]) if len(words) > 1 else None
        if command is None:
            assert words[1] in ("...", "CMD", "--version", "--help"), f"{page}: `{text}`: no command {words[1]!r}"
            continue
        options = {o for p in command.params for o in (*getattr(p, "opts", ()), *getattr(p, "secondary_opts", ()))}
        options |= {"--help", "-h"}
        for token in re.findall(r"(?<![\w-])--[a-z][a-z0-9-]*", text):
            assert token in options, f"{page}: `{text}`: {words[1]} has no option {token}"
        concrete = not re.search(r"[\[\]|]|\.\.\.|\b[A-Z]{2,}\b", text)
        if concrete:  # a command a reader can paste: it parses (not run: the fenced blocks are);
            try:  # a fragment (`freqlib study`, `freqlib integrate --forcing ephemeris`) may omit the body
                command.make_context(words[1], shlex.split(text)[2:], parent=click.Context(main))
            except click.MissingParameter:
                pass
            except click.BadOptionUsage as exc:  # `freqlib cassini --sweep`: a fragment naming an option
                if not words[-1].startswith("--"):
                    raise AssertionError(f"{page}: `{text}`: {exc.format_message()}") from None
            except click.UsageError as exc:
                raise AssertionError(f"{page}: `{text}`: {exc.format_message()}") from None
        checked += 1
    assert checked > 50  # README and docs quote some 70 commands
