"""The studies' engine: :mod:`freqlib.foundation.engine` (the one engine of every loop over many
items), re-exported here with its errors raised as :class:`~freqlib.studies.spec.StudyError`."""

from __future__ import annotations

from freqlib.foundation.engine import (
    IN_PROCESS_SECONDS,
    EngineError,
    default_workers,
    map_chunks,
    n_threads,
    run_items,
    stream,
)
from freqlib.foundation.engine import connect as _connect
from freqlib.studies.spec import StudyError

__all__ = [
    "IN_PROCESS_SECONDS",
    "EngineError",
    "connect",
    "default_workers",
    "map_chunks",
    "n_threads",
    "run_items",
    "stream",
]


def connect(scheduler: str | None = None, workers: int | None = None, *, timeout: float = 10.0):
    """:func:`freqlib.foundation.engine.connect`, its bad input a :class:`StudyError`."""
    return _connect(scheduler, workers, timeout=timeout, error=StudyError)
