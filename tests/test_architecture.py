"""The layers of freqlib (docs/architecture.md): imports go down only, and there is no cycle.

The graph is read from the source (every ``import``, at module level and inside functions).  A
module of layer i may import modules of layers <= i; inside one layer the graph must be acyclic.
The facade ``freqlib/__init__.py`` sits above every layer and is imported by nobody inside the
package; ``freqlib.cli`` (the click app, ``cli/``) and ``python -m freqlib`` are the top.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

#: bottom to top; the order docs/architecture.md draws
LAYERS = [
    "foundation",
    "bodies",
    "rheology",
    "tides",
    "catalogue",
    "linear",
    "freemodes",
    "cassini",
    "calibration",
    "studies",
    "inference",
    "parametric",
    "timedomain",
    "plotting",
]
TOP_MODULES = {"freqlib", "freqlib._version"}


def _modules() -> dict[str, Path]:
    out = {}
    for base, pkg in ((ROOT / "freqlib", "freqlib"), (ROOT / "cli", "freqlib.cli")):
        for p in base.rglob("*.py"):
            parts = list(p.relative_to(base).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts = parts[:-1]
            out[".".join([pkg, *parts])] = p
    return out


MODULES = _modules()


def _imports(path: Path) -> set[str]:
    """The freqlib modules ``path`` imports (relative imports resolved)."""
    name = next(k for k, v in MODULES.items() if v == path)
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            candidates = [f"{mod}.{a.name}" for a in node.names] + [mod]
        elif isinstance(node, ast.Import):
            candidates = [a.name for a in node.names]
        else:
            continue
        for c in candidates:
            if c in MODULES:
                found.add(c)
                break
    found.discard(name)
    return found


GRAPH = {m: _imports(p) for m, p in MODULES.items()}


def layer(module: str) -> int:
    """Rank of a module: its layer's index; the facade and the CLI above every layer."""
    if module.startswith("freqlib.cli") or module == "freqlib.__main__":
        return len(LAYERS) + 1
    if module in TOP_MODULES:
        return len(LAYERS)
    sub = module.split(".")[1]
    if sub not in LAYERS:
        raise AssertionError(f"{module}: not in a layer; add its package to LAYERS and docs/architecture.md")
    return LAYERS.index(sub)


def test_every_module_is_in_a_layer():
    for m in MODULES:
        layer(m)
    # and the folder tree holds nothing but the layers, the facade and the version
    flat = sorted(p.name for p in (ROOT / "freqlib").glob("*.py"))
    assert flat == ["__init__.py", "__main__.py", "_version.py"], flat


@pytest.mark.parametrize("module", sorted(MODULES))
def test_imports_go_down(module):
    up = sorted(d for d in GRAPH[module] if layer(d) > layer(module))
    assert not up, f"{module} (layer {layer(module)}) imports upwards: {up}"


def test_no_import_cycle():
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    names = sorted(MODULES)
    index = {m: i for i, m in enumerate(names)}
    rows = [index[m] for m in names for _ in GRAPH[m]]
    cols = [index[d] for m in names for d in GRAPH[m]]
    adj = sp.csr_matrix(([1] * len(rows), (rows, cols)), shape=(len(names), len(names)))
    n, labels = connected_components(adj, directed=True, connection="strong")
    cycles = [[names[i] for i in range(len(names)) if labels[i] == k] for k in range(n)]
    cycles = [c for c in cycles if len(c) > 1]
    assert not cycles, f"import cycles: {cycles}"


def test_the_graph_is_read():
    # the test can fail: the graph sees the imports it should
    assert "freqlib.bodies.records" in GRAPH["freqlib.bodies.derived"]
    assert "freqlib.cli.common" in GRAPH["freqlib.cli.eig"]
    assert "freqlib.cli.eig" in GRAPH["freqlib.cli.main"]
