"""Parameter checks shared by the rheology models.

Every check raises :class:`freqlib.foundation.errors.RheologyError` (a ``ValueError``)
with a one-line message naming the model, the parameter and the bad value,
e.g. ``GeneralizedMaxwell: mu_j[1] must be > 0, got 0.0``.
"""

from __future__ import annotations

from collections.abc import Iterable

from freqlib.foundation.errors import RheologyError, check_finite, check_nonnegative, check_positive, show


def finite(owner: str, name: str, value) -> float:
    """Return ``float(value)``; raise if it is not a finite real number."""
    return check_finite(f"{owner}: {name}", value, error=RheologyError)


def nonnegative(owner: str, name: str, value) -> float:
    """Finite and >= 0."""
    return check_nonnegative(f"{owner}: {name}", value, error=RheologyError)


def positive(owner: str, name: str, value) -> float:
    """Finite and > 0."""
    return check_positive(f"{owner}: {name}", value, error=RheologyError)


def open_unit_interval(owner: str, name: str, value) -> float:
    """Finite and strictly between 0 and 1."""
    v = finite(owner, name, value)
    if not 0.0 < v < 1.0:
        raise RheologyError(f"{owner}: {name} must satisfy 0 < {name} < 1, got {show(v)}")
    return v


def positive_tuple(owner: str, name: str, values) -> tuple[float, ...]:
    """A sequence of finite values > 0, returned as a tuple of floats."""
    if isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
        raise RheologyError(f"{owner}: {name} must be a sequence of numbers, got {show(values)}")
    return tuple(positive(owner, f"{name}[{i}]", v) for i, v in enumerate(values))


def same_length(owner: str, name_a: str, a: tuple, name_b: str, b: tuple) -> None:
    """Raise unless the two element lists have the same length."""
    if len(a) != len(b):
        raise RheologyError(f"{owner}: {name_a} and {name_b} must have the same length, got {len(a)} and {len(b)}")


def gravitational_modulus(owner: str, gamma, mu0: float) -> float:
    """Check the body's gravitational modulus γ >= 0 (s^-2) with γ + μ0 > 0."""
    g = nonnegative(owner, "gamma", gamma)
    if g + mu0 <= 0:
        raise RheologyError(f"{owner}: gamma + mu0 must be > 0 for a finite characteristic time, got gamma={show(g)}")
    return g


def rotation_rate(owner: str, omega) -> float:
    """Check the rate ω (rad/s) used to make the parameters nondimensional."""
    return positive(owner, "omega", omega)
