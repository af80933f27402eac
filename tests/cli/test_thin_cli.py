"""cli/ holds no numerics: it parses, calls the library and formats (docs/api.md).

The rule, enforced on every module of cli/ by reading its source:

1. it imports no numerical module -- not numpy, scipy, math, cmath, statistics, decimal,
   fractions, nor the library's constants (``freqlib.foundation.constants``): a unit or a
   physical factor the CLI would need lives in the library (``freqlib.foundation.units.convert``);
2. it multiplies, divides or raises to a power nothing (no ``*``, ``/``, ``//``, ``**``, ``@``),
   except repeating a string (``"-" * width``, a table's rule).

Additions and subtractions remain allowed (joining lists of headers, ``elements - 1`` of an option's
meaning), comparisons too (a range check on an option), and so do ``float()`` and ``int()`` of the
text of an option.  A number the CLI prints comes from a library result or a library function.

3. it assembles no JSON: what it prints as JSON -- the ``data=`` of ``emit(...)``, the argument of
   ``to_json(...)`` -- is a library result's ``to_dict()``, called there or bound to a name by
   ``name = result.to_dict()`` and never changed afterwards (no ``name[key] = ...``, no ``del``,
   no ``update``/``setdefault``/``pop``/``clear``, no rebinding).  So a dict literal of result keys,
   a ``{**d, "key": ...}`` or a ``d["key"] = ...`` in cli/ fails, and the JSON of every command is a
   result class's, whose schema docs/schemas/ derives (tests/docs/test_schemas.py).  cli/output.py,
   the emitter itself, receives the payload as a parameter and is exempt from this rule.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

CLI = Path(__file__).resolve().parents[2] / "cli"
NUMERIC_MODULES = {"numpy", "scipy", "math", "cmath", "statistics", "decimal", "fractions"}
FORBIDDEN_FREQLIB = {"freqlib.foundation.constants"}
ARITHMETIC = (ast.Mult, ast.Div, ast.FloorDiv, ast.Pow, ast.MatMult)
MODULES = sorted(CLI.glob("*.py"))


def _violations(source: str) -> list[str]:
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            names = [node.module or ""] + [f"{node.module}.{a.name}" for a in node.names]
        else:
            names = []
        for name in names:
            if name.split(".")[0] in NUMERIC_MODULES or name in FORBIDDEN_FREQLIB:
                out.append(f"line {node.lineno}: imports {name}")
        if isinstance(node, ast.BinOp) and isinstance(node.op, ARITHMETIC):
            strings = [
                side
                for side in (node.left, node.right)
                if isinstance(side, ast.Constant) and isinstance(side.value, str)
            ]
            if not (isinstance(node.op, ast.Mult) and strings):
                out.append(f"line {node.lineno}: arithmetic {ast.unparse(node)}")
    return out


@pytest.mark.parametrize("path", MODULES, ids=[p.name for p in MODULES])
def test_cli_module_holds_no_numerics(path):
    assert _violations(path.read_text()) == []


MUTATORS = {"update", "setdefault", "pop", "popitem", "clear", "__setitem__", "__delitem__"}


def _is_to_dict(node) -> bool:
    return isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "to_dict"


def _payloads(tree) -> list[ast.expr]:
    """The expressions printed as JSON: ``emit(..., data=E)`` and ``to_json(E)``."""
    out = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        name = node.func.id if isinstance(node.func, ast.Name) else getattr(node.func, "attr", None)
        if name == "emit":
            out += [k.value for k in node.keywords if k.arg == "data"]
        elif name == "to_json" and node.args:
            out.append(node.args[0])
    return out


def _json_violations(source: str) -> list[str]:
    out = []
    for func in ast.walk(ast.parse(source)):
        if not isinstance(func, (ast.FunctionDef, ast.AsyncFunctionDef)):
            continue
        bound: dict[str, int] = {}  # name -> number of bindings
        from_dict: set[str] = set()
        for node in ast.walk(func):
            targets = node.targets if isinstance(node, ast.Assign) else []
            if isinstance(node, (ast.AugAssign, ast.AnnAssign)):
                targets = [node.target]
            for t in targets:
                if isinstance(t, ast.Name):
                    bound[t.id] = bound.get(t.id, 0) + 1
                    if isinstance(node, ast.Assign) and _is_to_dict(node.value):
                        from_dict.add(t.id)
        for e in _payloads(func):
            if _is_to_dict(e):
                continue
            if isinstance(e, ast.Name) and e.id in from_dict and bound[e.id] == 1:
                continue
            out.append(f"line {e.lineno}: prints {ast.unparse(e)}, not a result's to_dict()")
        for node in ast.walk(func):
            target = None
            if isinstance(node, (ast.Assign, ast.AugAssign, ast.Delete)):
                for t in node.targets if isinstance(node, (ast.Assign, ast.Delete)) else [node.target]:
                    if isinstance(t, ast.Subscript) and isinstance(t.value, ast.Name):
                        target = t.value.id
            elif (
                isinstance(node, ast.Call)
                and isinstance(node.func, ast.Attribute)
                and node.func.attr in MUTATORS
                and isinstance(node.func.value, ast.Name)
            ):
                target = node.func.value.id
            if target in from_dict:
                out.append(f"line {node.lineno}: changes {target}, a result's to_dict()")
    return out


@pytest.mark.parametrize("path", [p for p in MODULES if p.name != "output.py"], ids=lambda p: p.name)
def test_cli_module_assembles_no_json(path):
    assert _json_violations(path.read_text()) == []


def test_the_json_rule_can_fail():
    ok = "def f(r):\n    d = r.to_dict()\n    emit(fmt, data=d)\n    click.echo(to_json(r.to_dict()))\n"
    assert _json_violations(ok) == []
    literal = "def f(b):\n    emit(fmt, data={'body': b.name})\n"
    assert _json_violations(literal) == ["line 2: prints {'body': b.name}, not a result's to_dict()"]
    spread = "def f(r):\n    click.echo(to_json({'orbit': o, **r.to_dict()}))\n"
    assert _json_violations(spread) == ["line 2: prints {'orbit': o, **r.to_dict()}, not a result's to_dict()"]
    changed = "def f(r):\n    d = r.to_dict()\n    d['tol'] = 1\n    emit(fmt, data=d)\n"
    assert _json_violations(changed) == ["line 3: changes d, a result's to_dict()"]
    updated = "def f(r):\n    d = r.to_dict()\n    d.update(x=1)\n    emit(fmt, data=d)\n"
    assert _json_violations(updated) == ["line 3: changes d, a result's to_dict()"]
    rebound = "def f(r, s):\n    d = r.to_dict()\n    d = s\n    emit(fmt, data=d)\n"
    assert _json_violations(rebound) == ["line 4: prints d, not a result's to_dict()"]


def test_the_rule_can_fail():
    assert _violations("import numpy as np\n") == ["line 1: imports numpy"]
    assert _violations("from math import pi\n") == ["line 1: imports math", "line 1: imports math.pi"]
    assert _violations("from freqlib.foundation import constants\n") == ["line 1: imports freqlib.foundation.constants"]
    assert _violations("x = 2 * y\n") == ["line 1: arithmetic 2 * y"]
    assert _violations("x = a / b\n") == ["line 1: arithmetic a / b"]
    assert _violations("rule = '-' * w\n") == []
