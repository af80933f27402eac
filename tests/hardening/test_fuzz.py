"""Property-based fuzzing of the CLI contract (issue 16; harness in tests/hardening/fuzzing.py).

In the suite the example counts are bounded (the whole file stays well under 60 s on a loaded
2-core machine); by hand, ``pytest -m fuzz --hypothesis-profile=long tests/hardening`` runs the
long profile registered in tests/conftest.py.  docs/reliability.md records the long run.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

pytestmark = pytest.mark.fuzz

_spec = importlib.util.spec_from_file_location("fuzzing", Path(__file__).with_name("fuzzing.py"))
fuzzing = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(fuzzing)


LONG = settings.default.max_examples > 1000  # the ``long`` profile (tests/conftest.py) is loaded


def _examples(suite: int, long: int) -> int:
    """``suite`` examples in the test suite, ``long`` under ``--hypothesis-profile=long`` (times
    ``FREQLIB_FUZZ_SCALE``, default 1, to size a run to the time it has)."""
    import os

    return max(1, int(long * float(os.environ.get("FREQLIB_FUZZ_SCALE", "1")))) if LONG else suite


COMMON = dict(deadline=None, suppress_health_check=list(HealthCheck), derandomize=not LONG, database=None)


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    return tmp_path_factory.mktemp("fuzz")


def _write(workdir: Path, content, name: str) -> str:
    path = workdir / name
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8", errors="surrogateescape")
    return str(path)


BASES = {name: fuzzing.bundled_document(name) for name in ("moon", "mercury")}
ALL_BASES = {name: fuzzing.bundled_document(name) for name in fuzzing.BODIES}


@settings(max_examples=_examples(60, 100_000), **COMMON)
@given(data=st.data())
def test_documents_through_the_api(workdir, data):
    """The library's side of the contract, fast enough for 10^5 documents: ``load_body`` and
    ``load_rheology`` return a record or raise a one-line FreqlibError that starts with the file."""
    import freqlib

    if data.draw(st.booleans()):
        name = data.draw(st.sampled_from(sorted(ALL_BASES)))
        content, what = data.draw(fuzzing.mutated_document(ALL_BASES[name]))
        path = _write(workdir, content, "api_body.toml")
        load = freqlib.load_body
    else:
        content, what = data.draw(fuzzing.mutated_document(fuzzing.rheology_document()))
        path = _write(workdir, content, "api_rheology.toml")
        moon = freqlib.load_body("moon")

        def load(p):
            return freqlib.load_rheology(p, moon)

    event(f"input: {'body' if load is freqlib.load_body else 'rheology'} {fuzzing.input_class(what)}")
    try:
        load(path)
    except freqlib.FreqlibError as exc:
        msg = str(exc)
        assert msg.startswith(path) and "\n" not in msg and len(msg) < 1000, (what, msg)
        event("outcome: refused (FreqlibError naming the file)")
    else:
        event("outcome: loaded")


@settings(max_examples=_examples(40, 600), **COMMON)
@given(data=st.data())
def test_body_documents(workdir, data):
    name = data.draw(st.sampled_from(sorted(BASES)))
    content, what = data.draw(fuzzing.mutated_document(BASES[name]))
    path = _write(workdir, content, "body.toml")
    event(f"input: {fuzzing.input_class(what)}")
    for command in (["show", path], ["eig", path]):
        r = fuzzing.run(command)
        event(f"outcome {command[0]}: {fuzzing.assert_contract(r, command, must_name=(path,))}")
        if r.exit_code != 0:
            break  # eig of a body that show refuses refuses it too


@settings(max_examples=_examples(25, 400), **COMMON)
@given(data=st.data())
def test_rheology_documents(workdir, data):
    content, what = data.draw(fuzzing.mutated_document(fuzzing.rheology_document()))
    path = _write(workdir, content, "rheology.toml")
    command = ["love", "moon", "--rheology", path, "--n", "5"]
    event(f"input: {fuzzing.input_class(what)}")
    event(f"outcome: {fuzzing.assert_contract(fuzzing.run(command), command, must_name=(path,))}")


def _commands():
    from freqlib.cli.main import main

    return sorted(main.commands)


@pytest.mark.parametrize("name", _commands())
def test_command_arguments(name):
    from freqlib.cli.main import main

    command = main.commands[name]

    @settings(max_examples=_examples(6, 100), **COMMON)
    @given(args=fuzzing.command_arguments(command))
    def check(args):
        event(f"outcome: {fuzzing.assert_contract(fuzzing.run(args), args)}")

    check()
