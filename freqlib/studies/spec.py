"""What a study varies: grid axes (a full factorial grid) and distributions, in table units.

A ``vary`` entry maps a table path (:mod:`freqlib.catalogue.entries`) to a spec string --
``lin:A:B:N``, ``log:A:B:N`` (grid axes), ``normal:MEAN:SD``, ``lognormal:MEDIAN:SIGMA_LN``,
``uniform:A:B``, ``loguniform:A:B``, ``truncnormal:MEAN:SD:LOW:HIGH``, ``sigma`` (normal about the
table value with the entry's own published uncertainty) -- or to a :class:`Grid` /
:class:`Distribution`, or to a sequence of values (an explicit grid axis).

Points: the grid's points (C order over the axes, in the order given) times ``samples`` draws
of the distributions (the flat index p = g * samples + s).  Chunk c holds the points
[c K, (c+1) K); its draws come from ``numpy.random.default_rng(SeedSequence(seed,
spawn_key=(c,)))``, so every point's value depends on (seed, chunk size, its index) only --
never on the number of workers or the order chunks finish in.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from freqlib.foundation.errors import FreqlibError


class StudyError(FreqlibError):
    """A study is ill-defined (bad path, spec, quantity, store, scheduler or budget)."""


@dataclass(frozen=True)
class Grid:
    """A grid axis: explicit ``values`` (table unit)."""

    values: tuple[float, ...]
    spacing: str = "explicit"  #: lin, log or explicit

    def to_dict(self) -> dict:
        return {"kind": "grid", "spacing": self.spacing, "values": list(self.values)}


@dataclass(frozen=True)
class Distribution:
    """A distribution of one input: ``kind`` and its parameters (table unit)."""

    kind: str  #: normal, lognormal, uniform, loguniform, truncnormal
    params: tuple[float, ...]

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        p = self.params
        if self.kind == "normal":
            return p[0] + p[1] * rng.standard_normal(n)
        if self.kind == "lognormal":
            return p[0] * np.exp(p[1] * rng.standard_normal(n))
        if self.kind == "uniform":
            return p[0] + (p[1] - p[0]) * rng.random(n)
        if self.kind == "loguniform":
            return np.exp(math.log(p[0]) + (math.log(p[1]) - math.log(p[0])) * rng.random(n))
        from scipy.special import ndtr, ndtri

        lo, hi = ndtr((p[2] - p[0]) / p[1]), ndtr((p[3] - p[0]) / p[1])  # truncnormal by inverse CDF
        return p[0] + p[1] * ndtri(lo + (hi - lo) * rng.random(n))

    def to_dict(self) -> dict:
        return {"kind": self.kind, "params": list(self.params)}


_DIST_ARGS = {"normal": 2, "lognormal": 2, "uniform": 2, "loguniform": 2, "truncnormal": 4}


def parse_spec(path: str, spec, entry=None) -> Grid | Distribution:
    """A :class:`Grid` or :class:`Distribution` from a spec (module docstring); ``entry``: the
    path's :class:`~freqlib.catalogue.entries.TableEntry` (needed by ``sigma``)."""
    if isinstance(spec, (Grid, Distribution)):
        return spec
    if not isinstance(spec, str):
        if isinstance(spec, Sequence) or isinstance(spec, np.ndarray):
            vals = tuple(float(v) for v in np.asarray(spec, dtype=float).ravel())
            if not vals or not all(math.isfinite(v) for v in vals):
                raise StudyError(f"vary {path}: a grid needs at least one finite value")
            return Grid(vals)
        raise StudyError(f"vary {path}: {spec!r} is not a spec (lin:A:B:N, normal:MEAN:SD, sigma, ...)")
    kind, *args = spec.strip().split(":")
    kind = kind.lower()
    if kind == "sigma" and not args:
        if entry is None or entry.sigma is None:
            raise StudyError(f"vary {path}=sigma: the table gives no uncertainty for {path}")
        if entry.sigma == 0:
            raise StudyError(f"vary {path}=sigma: the table's uncertainty of {path} is 0")
        return Distribution("normal", (entry.value, entry.sigma))
    try:
        nums = [float(a) for a in args]
    except ValueError:
        raise StudyError(f"vary {path}={spec}: parameters must be numbers") from None
    if not all(math.isfinite(v) for v in nums):
        raise StudyError(f"vary {path}={spec}: parameters must be finite")
    if kind in ("lin", "log"):
        if len(nums) != 3 or nums[2] != int(nums[2]):
            raise StudyError(f"vary {path}={spec}: a grid axis is {kind}:A:B:N with N an integer")
        a, b, n = nums[0], nums[1], int(nums[2])
        if n < 1:
            raise StudyError(f"vary {path}={spec}: a grid with no points (N = {n})")
        if n > 1 and a == b:
            raise StudyError(f"vary {path}={spec}: A and B must differ")
        if kind == "log":
            if not (a > 0 and b > 0):
                raise StudyError(f"vary {path}={spec}: a log axis needs A, B > 0")
            return Grid(tuple(np.geomspace(a, b, n).tolist()), "log")
        return Grid(tuple(np.linspace(a, b, n).tolist()), "lin")
    if kind not in _DIST_ARGS:
        raise StudyError(f"vary {path}={spec}: unknown spec {kind!r} (lin, log, {', '.join(_DIST_ARGS)}, sigma)")
    if len(nums) != _DIST_ARGS[kind]:
        raise StudyError(f"vary {path}={spec}: {kind} takes {_DIST_ARGS[kind]} parameters")
    ok = {
        "normal": nums[1:2] and nums[1] > 0,
        "lognormal": len(nums) == 2 and nums[0] > 0 and nums[1] > 0,
        "uniform": len(nums) == 2 and nums[1] > nums[0],
        "loguniform": len(nums) == 2 and 0 < nums[0] < nums[1],
        "truncnormal": len(nums) == 4 and nums[1] > 0 and nums[2] < nums[3],
    }[kind]
    if not ok:
        need = {
            "normal": "SD > 0",
            "lognormal": "MEDIAN > 0 and SIGMA_LN > 0",
            "uniform": "A < B",
            "loguniform": "0 < A < B",
            "truncnormal": "SD > 0 and LOW < HIGH",
        }[kind]
        raise StudyError(f"vary {path}={spec}: {kind} needs {need}")
    return Distribution(kind, tuple(nums))


@dataclass(frozen=True)
class Plan:
    """The points of a study (module docstring)."""

    paths: tuple[str, ...]  #: every varied path, in the order given
    specs: tuple[Grid | Distribution, ...]
    units: tuple[str, ...]  #: the table unit of each path
    samples: int  #: draws per grid point (1 for a pure grid)
    seed: int
    chunk_size: int
    grid_shape: tuple[int, ...] = field(init=False)

    def __post_init__(self):
        object.__setattr__(self, "grid_shape", tuple(len(s.values) for s in self.specs if isinstance(s, Grid)))

    @property
    def grid_paths(self) -> tuple[str, ...]:
        return tuple(p for p, s in zip(self.paths, self.specs) if isinstance(s, Grid))

    @property
    def sampled_paths(self) -> tuple[str, ...]:
        return tuple(p for p, s in zip(self.paths, self.specs) if isinstance(s, Distribution))

    @property
    def n_points(self) -> int:
        return int(math.prod(self.grid_shape)) * self.samples

    @property
    def n_chunks(self) -> int:
        return -(-self.n_points // self.chunk_size)

    def chunk_range(self, chunk: int) -> tuple[int, int]:
        a = chunk * self.chunk_size
        return a, min(a + self.chunk_size, self.n_points)

    def points(self, chunk: int) -> np.ndarray:
        """The (n, len(paths)) input values of the points of ``chunk`` (table units)."""
        a, b = self.chunk_range(chunk)
        flat = np.arange(a, b)
        out = np.empty((b - a, len(self.paths)))
        gidx = np.unravel_index(flat // self.samples, self.grid_shape) if self.grid_shape else ()
        rng = np.random.default_rng(np.random.SeedSequence(self.seed, spawn_key=(chunk,)))
        g = 0
        for j, s in enumerate(self.specs):
            if isinstance(s, Grid):
                out[:, j] = np.asarray(s.values)[gidx[g]]
                g += 1
            else:
                out[:, j] = s.draw(rng, b - a)
        return out

    def to_dict(self) -> dict:
        return {
            "paths": list(self.paths),
            "specs": [s.to_dict() for s in self.specs],
            "units": list(self.units),
            "samples": self.samples,
            "seed": self.seed,
            "chunk_size": self.chunk_size,
            "grid_shape": list(self.grid_shape),
            "n_points": self.n_points,
        }


def make_plan(
    vary: Mapping[str, object], entries: Mapping, *, samples: int | None, seed: int, chunk_size: int | None
) -> Plan:
    """The :class:`Plan` of ``vary`` over a table's ``entries`` (path -> TableEntry)."""
    if not isinstance(vary, Mapping):
        raise StudyError(f"vary must be a mapping {{path: spec}}, got {type(vary).__name__}")
    if not vary:
        raise StudyError("vary: give at least one table entry to vary (e.g. core.flattening=lin:1e-4:3e-4:5)")
    paths, specs, units = [], [], []
    for path, spec in vary.items():
        if path not in entries:
            raise StudyError(f"vary {path}: not a settable entry of this table (valid: {', '.join(entries)})")
        paths.append(path)
        specs.append(parse_spec(path, spec, entries[path]))
        units.append(entries[path].unit)
    random = any(isinstance(s, Distribution) for s in specs)
    if random and not samples:
        raise StudyError("samples: distributions need a number of samples (--samples N)")
    if samples is not None and (isinstance(samples, bool) or int(samples) != samples or samples < 1):
        raise StudyError(f"samples must be an integer >= 1, got {samples!r}")
    if not random and samples not in (None, 1):
        raise StudyError("samples: a pure grid study takes no --samples (vary a distribution to sample)")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise StudyError(f"seed must be an integer >= 0, got {seed!r}")
    n = int(samples) if random and samples is not None else 1
    total = math.prod(len(s.values) for s in specs if isinstance(s, Grid)) * n
    if chunk_size is None:
        chunk_size = int(min(256, max(1, math.ceil(total / 64))))
    if isinstance(chunk_size, bool) or int(chunk_size) != chunk_size or chunk_size < 1:
        raise StudyError(f"chunk size must be an integer >= 1, got {chunk_size!r}")
    return Plan(tuple(paths), tuple(specs), tuple(units), n, int(seed), int(chunk_size))
