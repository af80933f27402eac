"""Statistics of a study: per quantity mean, standard deviation, 2.5/50/97.5 % quantiles, range,
and, for sampled inputs, which inputs dominate (Spearman rank correlations).

Statistics are over the points where the quantity is defined (status 0 or the quantity finite);
``n`` says how many.  The rank correlation ρ_s of a quantity with each sampled input measures a
monotone dependence; ``rho2_share`` = ρ_s² / Σ ρ_s² is the share of each input in the sum of
squared rank correlations: for a nearly additive, monotone response it approximates the first-order
variance decomposition, which is what the "dominant" input reports (docs/studies.md).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NotRequired, TypedDict

import numpy as np

from freqlib.foundation.results import Result


def _rank(a: np.ndarray) -> np.ndarray:
    from scipy.stats import rankdata

    return rankdata(a)


class QuantitySummaryDict(TypedDict):
    unit: str
    n: int
    mean: float | None
    std: float | None
    q025: float | None
    q50: float | None
    q975: float | None
    min: float | None
    max: float | None
    #: with sampled inputs: Spearman's rho per input path, its share of sum rho^2, the dominant input
    rank_correlation: NotRequired[dict[str, float | None]]
    rho2_share: NotRequired[dict[str, float | None]]
    dominant: NotRequired[str | None]


class StudySummaryDict(TypedDict):
    points: int
    computed: int
    failed: int
    partial: int
    seconds: float
    out: str | None
    workers: int
    sampled_inputs: list[str]
    summary: dict[str, QuantitySummaryDict]  #: keyed by the quantity's name


@dataclass(frozen=True)
class QuantitySummary(Result):
    json_type = QuantitySummaryDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)

    name: str
    unit: str
    n: int
    mean: float | None
    std: float | None
    q025: float | None
    q50: float | None
    q975: float | None
    min: float | None
    max: float | None
    rank_correlation: dict = field(default_factory=dict)  #: input path -> Spearman ρ
    dominant: str | None = None

    def to_dict(self) -> dict:
        d = {k: getattr(self, k) for k in ("unit", "n", "mean", "std", "q025", "q50", "q975", "min", "max")}
        if self.rank_correlation:
            tot = sum(r * r for r in self.rank_correlation.values() if r is not None and np.isfinite(r))
            d["rank_correlation"] = dict(self.rank_correlation)
            d["rho2_share"] = {
                k: (r * r / tot if tot > 0 and r is not None and np.isfinite(r) else None)
                for k, r in self.rank_correlation.items()
            }
            d["dominant"] = self.dominant
        return d


def summarize_arrays(values: np.ndarray, inputs: dict[str, np.ndarray], name: str, unit: str) -> QuantitySummary:
    """Statistics of one quantity's values (any shape) over its finite points."""
    v = np.asarray(values, dtype=float).ravel()
    ok = np.isfinite(v)
    if not ok.any():
        return QuantitySummary(name, unit, 0, None, None, None, None, None, None, None)
    x = v[ok]
    q = np.quantile(x, [0.025, 0.5, 0.975])
    rho: dict[str, float | None] = {}
    for path, a in inputs.items():
        a = np.asarray(a, dtype=float).ravel()[ok]
        if x.size < 3 or np.ptp(a) == 0 or np.ptp(x) == 0:
            rho[path] = None
            continue
        rho[path] = float(np.corrcoef(_rank(a), _rank(x))[0, 1])
    finite = {k: r for k, r in rho.items() if r is not None}
    dominant = max(finite, key=lambda k: abs(finite[k])) if finite else None
    return QuantitySummary(
        name, unit, int(x.size), float(x.mean()), float(x.std(ddof=1)) if x.size > 1 else 0.0,
        float(q[0]), float(q[1]), float(q[2]), float(x.min()), float(x.max()), rho, dominant,
    )  # fmt: skip


@dataclass(frozen=True)
class StudySummary(Result):
    """The JSON of ``freqlib study``: points, failures, time, output, and per-quantity statistics."""

    json_type = StudySummaryDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)

    points: int
    computed: int
    failed: int
    partial: int
    seconds: float
    out: str | None
    workers: int
    sampled: tuple[str, ...]
    quantities: tuple[QuantitySummary, ...]

    def to_dict(self) -> dict:
        return {
            "points": self.points,
            "computed": self.computed,
            "failed": self.failed,
            "partial": self.partial,
            "seconds": self.seconds,
            "out": self.out,
            "workers": self.workers,
            "sampled_inputs": list(self.sampled),
            "summary": {q.name: q.to_dict() for q in self.quantities},
        }


def summarize(ds, run) -> StudySummary:
    """The :class:`StudySummary` of a study's Dataset and :class:`~freqlib.studies.study.StudyRun`."""
    import json

    names = json.loads(ds.attrs["quantities"])
    vary = json.loads(ds.attrs["vary"])
    sampled = tuple(p for p, s in vary.items() if s["kind"] != "grid")
    inputs = {p: np.asarray(ds[p].values) for p in sampled}
    qs = tuple(summarize_arrays(ds[n].values, inputs, n, ds[n].attrs.get("units", "")) for n in names)
    return StudySummary(
        run.points, run.computed, run.failed, run.partial, run.seconds, run.out, run.workers, sampled, qs
    )
