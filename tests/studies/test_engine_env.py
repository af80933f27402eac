"""engine.connect leaves the caller's environment as it found it: distributed's nanny writes its
pre-spawn environment (OMP_NUM_THREADS=1, MKL_NUM_THREADS=1, ...) into the parent process, which
would silently pin every later BLAS call of the caller to one thread (commit e903005)."""

from __future__ import annotations

import os


def test_connect_restores_the_environment(monkeypatch):
    for k in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        monkeypatch.delenv(k, raising=False)
    monkeypatch.setenv("FREQLIB_ENV_PROBE", "kept")
    before = dict(os.environ)
    from freqlib.studies.engine import connect

    with connect(workers=1) as client:
        now = dict(os.environ)
        assert now == before, {k: (before.get(k), now.get(k)) for k in {*now, *before} if now.get(k) != before.get(k)}
        (worker_omp,) = client.run(os.getenv, "OMP_NUM_THREADS").values()
    assert dict(os.environ) == before  # and after it closed
    assert worker_omp == "1"  # the worker, not the caller, runs with one BLAS thread
