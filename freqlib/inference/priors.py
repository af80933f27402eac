"""Priors of the inversion's free parameters (``uniform:A:B``, ``loguniform:A:B``,
``normal:MEAN:SD``, ``sigma``), in the table unit of the entry they constrain.

Each prior maps the entry's value p to the sampling coordinate x (x = p, or x = ln p for
``loguniform``, where the prior is flat in x) and gives log π(x) (up to a constant) and
the least-squares residual it adds to the MAP problem (normal priors only).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from freqlib.foundation.errors import ParameterError

KINDS = ("uniform", "loguniform", "normal", "sigma")


@dataclass(frozen=True)
class Prior:
    kind: str  #: uniform, loguniform or normal ("sigma" is resolved to normal)
    a: float  #: lower bound, or the mean
    b: float  #: upper bound, or the standard deviation

    @property
    def log_space(self) -> bool:
        return self.kind == "loguniform"

    def to_x(self, p: float) -> float:
        return math.log(p) if self.log_space else p

    def to_p(self, x: float) -> float:
        return math.exp(x) if self.log_space else x

    def bounds_x(self) -> tuple[float, float]:
        if self.kind == "normal":
            return -math.inf, math.inf
        return self.to_x(self.a), self.to_x(self.b)

    def log_density(self, x: float) -> float:
        if self.kind == "normal":
            return -0.5 * ((x - self.a) / self.b) ** 2
        lo, hi = self.bounds_x()
        return 0.0 if lo <= x <= hi else -math.inf

    def residual(self, x: float) -> float | None:
        return (x - self.a) / self.b if self.kind == "normal" else None

    def describe(self) -> str:
        return f"{self.kind}:{self.a:g}:{self.b:g}"


def parse_prior(text: str, path: str, *, value: float, uncertainty: float | None = None) -> Prior:
    """A :class:`Prior` from ``text``; ``value`` is the table's value of the entry (it must lie in the
    prior's support) and ``uncertainty`` the entry's own (for ``sigma``)."""
    kind, *args = text.strip().split(":")
    if kind not in KINDS:
        raise ParameterError(
            f"--free {path}={text}: unknown prior {kind!r} (valid: uniform:A:B, loguniform:A:B, normal:MEAN:SD, sigma)"
        )
    if kind == "sigma":
        if args:
            raise ParameterError(f"--free {path}={text}: 'sigma' takes no arguments")
        if uncertainty is None:
            raise ParameterError(
                f"--free {path}=sigma: the table gives no uncertainty for {path}; give uniform:, loguniform: or normal:"
            )
        return Prior("normal", value, uncertainty)
    if len(args) != 2:
        raise ParameterError(f"--free {path}={text}: {kind} needs two numbers, {kind}:A:B")
    try:
        a, b = float(args[0]), float(args[1])
    except ValueError:
        raise ParameterError(f"--free {path}={text}: {args[0]!r}, {args[1]!r} are not numbers") from None
    if not (math.isfinite(a) and math.isfinite(b)):
        raise ParameterError(f"--free {path}={text}: the numbers must be finite")
    if kind == "normal":
        if b <= 0:
            raise ParameterError(f"--free {path}={text}: the standard deviation must be > 0")
        return Prior("normal", a, b)
    if not a < b:
        raise ParameterError(f"--free {path}={text}: needs A < B")
    if kind == "loguniform" and a <= 0:
        raise ParameterError(f"--free {path}={text}: loguniform needs 0 < A < B")
    if not a <= value <= b:
        raise ParameterError(f"--free {path}={text}: the prior has no support at the table value {value:g}")
    return Prior(kind, a, b)
