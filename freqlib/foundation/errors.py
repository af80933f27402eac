"""Exceptions raised by freqlib.

Every error caused by bad input is a :class:`FreqlibError`, a subclass of
``ValueError``, whose message is one line naming the offending file, key or
argument.  The command-line interface turns these into ``Error: ...`` and exit
code 2.
"""

import numbers


class FreqlibError(ValueError):
    """Base class of every input error raised by freqlib."""


class BodyFileError(FreqlibError):
    """A body parameter file (TOML) is missing, malformed or non-physical."""


class UnknownBodyError(BodyFileError):
    """A body name is neither a bundled table nor a path to a TOML file."""


class ObservationFileError(FreqlibError):
    """An observation table (TOML, ``freqlib-observations/1``) is missing, malformed or non-physical."""


class ParameterError(FreqlibError):
    """A function argument is out of its physical or mathematical range."""


class RheologyError(ParameterError):
    """A rheology has invalid parameters (negative moduli, mismatched lists...)."""


class ConvergenceError(FreqlibError):
    """An iterative computation did not converge to the requested accuracy."""


def show(value, *, limit: int = 60) -> str:
    """``value`` as a user reads it in a message: numbers as numbers (``-1.0``, not
    ``np.float64(-1.0)``), sequences element by element, anything long cut to ``limit`` characters."""
    if isinstance(value, bool) or value is None:
        text = repr(value)
    elif isinstance(value, numbers.Integral):
        text = repr(int(value))
    elif isinstance(value, numbers.Real):
        text = repr(float(value))
    elif isinstance(value, numbers.Complex):
        text = repr(complex(value))
    elif isinstance(value, (tuple, list)):
        inner = ", ".join(show(v, limit=limit) for v in value)
        text = f"({inner}{',' if len(value) == 1 else ''})" if isinstance(value, tuple) else f"[{inner}]"
    elif hasattr(value, "ndim") and hasattr(value, "tolist"):  # numpy arrays and scalars
        text = show(value.tolist(), limit=limit)
    else:
        text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def type_name(value) -> str:
    """The type of ``value`` as a message names it (``str``, ``NoneType``, ``dict``...)."""
    return type(value).__name__


def check_type(name: str, value, kind, what: str, *, error: type = ParameterError):
    """Return ``value`` if it is an instance of ``kind``; else raise ``error`` naming ``name``.

    ``what`` says what is expected and how to get one (e.g. ``"a Body (freqlib.load_body)"``).
    """
    if not isinstance(value, kind):
        raise error(f"{name} must be {what}, got {type_name(value)} {show(value)}")
    return value


def check_choice(name: str, value, choices, *, error: type = ParameterError):
    """Return ``value`` if it is one of ``choices``; else raise ``error`` listing them."""
    choices = tuple(choices)
    try:
        ok = value in choices
    except TypeError:  # unhashable
        ok = False
    if not ok:
        raise error(f"unknown {name} {show(value)} (valid: {', '.join(map(str, choices))})")
    return value


def check_frequencies(name: str, values, *, error: type = ParameterError, complex_ok: bool = False):
    """``values`` as a numpy array of finite reals (or complex if ``complex_ok``); else ``error``.

    A non-finite frequency has no response: it is an input error, not a NaN in the result.
    """
    import numpy as np

    try:
        arr = np.asarray(values, dtype=complex if complex_ok else float)
    except (TypeError, ValueError):
        raise error(f"{name} must be {'complex' if complex_ok else 'real'} numbers, got {show(values)}") from None
    if not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)].ravel()[0]
        raise error(f"{name} must be finite, got {show(bad)}")
    return arr


def check_finite(name: str, value, *, error: type = ParameterError) -> float:
    """Return ``float(value)``, or raise ``error`` naming ``name`` if it is not a finite real."""
    import math

    if isinstance(value, (str, bytes)):
        raise error(f"{name} must be a real number, got {type_name(value)} {show(value)}")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise error(f"{name} must be a real number, got {type_name(value)} {show(value)}") from None
    if not math.isfinite(v):
        raise error(f"{name} must be finite, got {show(value)}")
    return v


def check_positive(name: str, value, *, error: type = ParameterError) -> float:
    """Finite and > 0, else ``error``."""
    v = check_finite(name, value, error=error)
    if v <= 0:
        raise error(f"{name} must be > 0, got {show(v)}")
    return v


def check_nonnegative(name: str, value, *, error: type = ParameterError) -> float:
    """Finite and >= 0, else ``error``."""
    v = check_finite(name, value, error=error)
    if v < 0:
        raise error(f"{name} must be >= 0, got {show(v)}")
    return v


def check_interval(name: str, pair, *, positive: bool, error: type = ParameterError) -> tuple[float, float]:
    """``(lo, hi)`` with lo < hi finite and lo > 0 (``positive``) or >= 0; else ``error`` naming ``name``."""
    import math

    try:
        lo, hi = (float(v) for v in pair)
    except (TypeError, ValueError):
        raise error(f"{name} needs two numbers A < B, got {pair!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)) or hi <= lo:
        raise error(f"{name} needs two finite numbers A < B, got {lo} {hi}")
    if positive and lo <= 0:
        raise error(f"{name} must be > 0, got {lo}")
    if not positive and lo < 0:
        raise error(f"{name} must be >= 0, got {lo}")
    return lo, hi
