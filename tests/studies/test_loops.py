"""The one-parameter loops on the engine (issue 13): ``eig-sweep``, ``cassini --sweep`` and the
Floquet maps run their points on a real dask.distributed cluster (the session's two workers) with
the same numbers, bit for bit, as in this process -- and as the loops before the engine (one
stacked batch over every value: ``SWEEP_CHUNK`` as large as the sweep)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

import freqlib
import freqlib.freemodes.sweep as sweep_module
from freqlib.cassini.offsets import offsets_sweep
from freqlib.freemodes.sweep import body_setter, sweep_modes
from freqlib.parametric.maps import floquet_map


def _equal(a, b, path="") -> None:
    """Two JSON-like results equal exactly (NaN where NaN, every float to the bit)."""
    if isinstance(a, dict):
        assert a.keys() == b.keys(), path
        for k in a:
            _equal(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, (list, tuple)):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            _equal(x, y, f"{path}[{i}]")
    elif isinstance(a, np.ndarray):
        assert a.shape == b.shape and np.array_equal(a, b, equal_nan=True), path
    elif isinstance(a, float) and np.isnan(a):
        assert isinstance(b, float) and np.isnan(b), path
    else:
        assert a == b, path


@pytest.fixture(scope="module")
def moon():
    return freqlib.load_body("moon")


def test_eig_sweep_on_the_cluster_equals_the_loop_before_the_engine(client, moon, monkeypatch):
    # 100 values of f_c over two decades (across the FLL/NDFW near-crossing): two chunks of 64 on
    # the cluster, against one stacked batch over every value in this process (the sweep before the engine)
    values = np.geomspace(2e-5, 2e-3, 100)
    make = lambda v: body_setter("f_c")(moon, v)  # noqa: E731
    ticks: list[int] = []
    on_cluster = sweep_modes(make, values, param="f_c", client=client, progress=ticks.append)
    assert ticks == [1] * 100  # every requested value reported once
    with monkeypatch.context() as m:
        m.setattr(sweep_module, "SWEEP_CHUNK", 10**6)
        before = sweep_modes(make, values, param="f_c", workers=1)
    _equal(on_cluster.to_dict(), before.to_dict())
    assert len(on_cluster.numeric) == 5


def test_offsets_sweep_on_the_cluster(client, moon):
    values = np.linspace(1e-5, 1.4e-4, 20)  # two chunks of 16
    make = lambda v: moon.with_core(flattening=v)  # noqa: E731
    here = offsets_sweep(make, values, param="f_c", workers=1)
    there = offsets_sweep(make, values, param="f_c", client=client)
    _equal(here.to_dict(), there.to_dict())
    # each value is cassini_offsets of its model: the library's one-point result
    r = freqlib.cassini_offsets(freqlib.libration_model(make(values[17])))  # in the second chunk
    _equal(there.results[17].to_dict(), r.to_dict())
    assert len(there) == 20
    # the singular crossing is found in the sweep's order, on the cluster as here
    base = freqlib.load_body("mercury").with_core(eta_c=0.0)
    with pytest.raises(freqlib.ParameterError, match="crosses a singular point"):
        offsets_sweep(lambda v: base.with_core(flattening=v), np.geomspace(1.466e-4, 1e-9, 8), param="f_c",
                      rigid=True, client=client)  # fmt: skip


def test_floquet_map_on_the_cluster(client):
    enc = freqlib.load_body("enceladus")
    model = freqlib.libration_model(enc)
    from freqlib.parametric.maps import chi_grid

    chi = chi_grid(model, 5)
    here = floquet_map(model, chi, [0.0, 0.15, 0.3], states="longitude", workers=1)
    ticks: list[int] = []
    there = floquet_map(model, chi, [0.0, 0.15, 0.3], states="longitude", client=client, progress=ticks.append)
    assert ticks == [1] * 5
    a, b = here.to_dict(), there.to_dict()
    a.pop("seconds"), b.pop("seconds")
    _equal(a, b)
    assert np.array_equal(here.steps, there.steps)


def _cli(*args):
    from freqlib.cli.main import main

    return CliRunner().invoke(main, list(args))


@pytest.mark.parametrize(
    "args",
    [
        ["eig-sweep", "moon", "--param", "f_c", "--from", "1e-4", "--to", "3e-4", "--n", "5"],
        ["cassini", "moon", "--sweep", "f_c", "--from", "1e-5", "--to", "1e-4", "--n", "5"],
    ],
    ids=["eig-sweep", "cassini"],
)
def test_cli_with_scheduler_gives_the_same_json(client, args):
    here = _cli(*args, "--format", "json", "--quiet")
    there = _cli(*args, "--format", "json", "--quiet", "--scheduler", client.scheduler.address)
    assert here.exit_code == 0 and there.exit_code == 0, (here.output, there.output)
    a, b = json.loads(here.stdout), json.loads(there.stdout)
    assert a == b  # (the map's: test_floquet_map_on_the_cluster; its --scheduler reaches the engine: below)


@pytest.mark.parametrize(
    "args",
    [
        ["eig-sweep", "moon", "--param", "f_c", "--from", "1e-4", "--to", "3e-4", "--n", "3"],
        ["cassini", "mercury", "--sweep", "f_c", "--from", "1e-5", "--to", "1e-4", "--n", "3"],
        ["parametric", "enceladus", "--map", "--n", "3", "2"],
    ],
    ids=["eig-sweep", "cassini", "parametric"],
)
def test_cli_scheduler_that_does_not_answer(args):
    r = _cli(*args, "--scheduler", "tcp://127.0.0.1:9", "--quiet")
    assert r.exit_code == 2
    assert "--scheduler tcp://127.0.0.1:9: no Dask scheduler answers" in r.output
    assert "Traceback" not in r.output and len(r.output.strip().splitlines()) == 1


def test_cassini_engine_options_need_a_sweep():
    r = _cli("cassini", "moon", "--workers", "2")
    assert r.exit_code == 2 and "add --sweep" in r.output


def test_no_pool_of_our_own():
    # every loop over many items runs on the engine (freqlib.foundation.engine): no process pool
    root = Path(freqlib.__file__).parent
    for p in root.rglob("*.py"):
        text = p.read_text()
        for name in ("ProcessPoolExecutor", "multiprocessing.Pool", "from multiprocessing import"):
            assert name not in text, f"{p.relative_to(root)}: {name}"
