"""Hansen coefficients X^{n,m}_k(e) of the Keplerian ellipse.

Implements
    Seed equation ``hanseneq`` (Appendix ``hansen`` of Ragazzo, Boue, Gevorgyan
    & Ruiz, "Librations of a body composed of a deformable mantle and a fluid
    core"), the Fourier expansion in the mean anomaly

        (r/a)^n exp(i m f) = sum_{k=-inf}^{inf} X^{n,m}_k(e) exp(i k M),

    used there for c_3 and c_1 (X^{-3,0}_0, eqs ``c3``, ``c1c3``) and c_2
    (X^{-3,2}_s for an s-to-2 spin-orbit resonance, eq ``c2``); the seed's
    truncated series (eq ``X030``) are tested against this module.

Definition
    r: radius, a: semi-major axis, f: true anomaly, M: mean anomaly, e:
    eccentricity.  Since f and M are odd functions of each other,

        X^{n,m}_k(e) = (1/2pi) int_0^{2pi} (r/a)^n cos(m f - k M) dM   (real),

    and X^{n,-m}_{-k} = X^{n,m}_k.  At e = 0, X^{n,m}_k = delta_{km} for any n.

Method
    The integrand is a smooth periodic function of an anomaly, so the
    trapezoidal rule converges spectrally.  For n >= -1 the variable is the
    eccentric anomaly E (dM = (1 - e cos E) dE, r/a = 1 - e cos E):

        X = (1/2pi) int (1 - e cos E)^(n+1) cos(m f - k (E - e sin E)) dE;

    for n <= -2 it is the true anomaly f (dM = (r/a)^2 (1-e^2)^(-1/2) df,
    r/a = (1-e^2)/(1+e cos f)):

        X = (1-e^2)^(-1/2) (1/2pi) int (r/a)^(n+2) cos(m f - k M(f)) df,

    where (r/a)^(n+2) is a trigonometric polynomial (exact for k = 0).  The
    integrand is even, so nodes lie on [0, pi].  The first node count exceeds
    the largest local frequency of the integrand (|k| max dM/dx + |m| + |n|,
    max dM/dE = 1 + e, max dM/df = (1+e)^(3/2) (1-e)^(-1/2)), so that
    aliasing cannot make the first two rules agree by accident; the count
    is then doubled (reusing the previous nodes) until two successive rules
    agree to 1e-13 max(1, |X|) + 1e-14 A, A = mean |integrand| (the
    rounding scale).
    More than 2^20 nodes on the circle raises ConvergenceError.

Accuracy
    Absolute error <= 1e-12 when |X| <= 1 and relative error <= 1e-12
    otherwise: max 2e-14 (scaled) against 30-digit mpmath quadrature over
    -6 <= n <= 4, |m| <= 3, |k| <= 40, 0.05 <= e <= 0.95, and six cases
    with |k| = 150-300 at e = 0.5-0.95.  Rounding (cancellation
    in the oscillatory sum) limits the absolute error to about
    3e-17 (|k| + 10) A, A = mean |integrand| <= (1+e)^(n+1) for n >= -1; this
    exceeds 1e-12 only for large positive n at e -> 1 and large |k|, e.g.
    2.4e-12 for X^{10,0}_{300}(0.95) ~ -4e-17 (A = 264).  Cost: 0.05-0.2 ms
    per value for |k| <= 300, e <= 0.95 (1 ms at e = 0.99); one quadrature
    per distinct e of an array.

Parameters (all dimensionless)
    n : int, power of r/a (any sign).
    m : int, multiple of the true anomaly f (any sign).
    k : int, multiple of the mean anomaly M (any sign).
    e : float or array, orbital eccentricity, 0 <= e < 1.

Example
    >>> from freqlib.tides.hansen import hansen
    >>> round(hansen(-3, 0, 0, 0.6), 12)   # (1 - e^2)^(-3/2)
    1.953125
    >>> round(hansen(-3, 2, 2, 0.0549), 6)  # Moon, c_2 of eq c2 with s = 2
    0.992472
"""

import functools
import math
import numbers
import operator

import numpy as np

from freqlib.foundation.errors import ConvergenceError, ParameterError, show

#: Largest number of trapezoidal nodes on the full circle before giving up.
_MAX_NODES = 2**20


def hansen(n, m, k, e):
    """Hansen coefficient X^{n,m}_k(e), seed eq ``hanseneq``.

    Parameters
    ----------
    n, m, k : int
        Power of r/a, multiple of the true anomaly, multiple of the mean
        anomaly.  Any sign; integral floats such as ``2.0`` are accepted.
    e : float or array_like of float
        Eccentricity, finite, 0 <= e < 1.

    Returns
    -------
    float or numpy.ndarray
        X^{n,m}_k(e); a float for scalar ``e``, else an array of the shape of
        ``e``.  Absolute error <= 1e-12 where |X| <= 1, relative elsewhere.

    Raises
    ------
    ParameterError
        If n, m or k is not an integer, or e is not finite or not in [0, 1).
    ConvergenceError
        If the quadrature needs more than 2**20 nodes (huge |k| or e -> 1)
        or the value overflows (huge |n|).
    """
    n, m, k = _as_int("n", n), _as_int("m", m), _as_int("k", k)
    ecc = _as_eccentricity(e)
    if ecc.ndim == 0:  # one eccentricity: no np.unique (the models ask for these many times)
        with np.errstate(over="ignore", invalid="ignore"):
            return float(_hansen_one(n, m, k, float(ecc)))
    values, inverse = np.unique(ecc.ravel(), return_inverse=True)
    with np.errstate(over="ignore", invalid="ignore"):  # overflow -> ConvergenceError
        result = np.array([_hansen_one(n, m, k, float(v)) for v in values], dtype=float)
    result = result[inverse.ravel()].reshape(ecc.shape)
    return float(result) if ecc.ndim == 0 else result


def _as_int(name, value):
    """Return ``value`` as an int, or raise ParameterError naming ``name``."""
    if not isinstance(value, (bool, np.bool_)):
        try:
            return operator.index(value)
        except TypeError:
            pass
        if isinstance(value, numbers.Real) and float(value).is_integer():
            return int(value)
    raise ParameterError(f"{name} must be an integer, got {show(value)}")


def _as_eccentricity(e):
    """Return ``e`` as a float array with 0 <= e < 1, else ParameterError."""
    try:
        raw = np.asarray(e)
    except (TypeError, ValueError):
        raw = np.asarray(None)
    if raw.dtype.kind not in "iuf":
        raise ParameterError(f"e must be a real number or array of them, got {show(e)}")
    ecc = raw.astype(float)
    bad = ~(np.isfinite(ecc) & (ecc >= 0.0) & (ecc < 1.0))
    if bad.any():
        first = ecc.ravel()[np.flatnonzero(bad.ravel())[0]]
        where = "" if ecc.ndim == 0 else f" (element of the array e, shape {ecc.shape})"
        raise ParameterError(f"e must be finite with 0 <= e < 1, got {show(first)}{where}")
    return ecc


@functools.lru_cache(maxsize=4096)
def _hansen_one(n, m, k, e):
    """X^{n,m}_k(e) for one eccentricity by the doubling trapezoidal rule.

    Memoised (a pure function of four numbers): every model of a body, its closed forms and its
    classification ask for the same few coefficients (issue 12: they dominated the assembly)."""
    if e == 0.0:
        return 1.0 if k == m else 0.0
    b = math.sqrt((1.0 - e) * (1.0 + e))

    if n >= -1:  # eccentric anomaly: (1 - e cos E)^(n+1) cos(m f - k M)
        max_rate = 1.0 + e

        def integrand(x):
            c, s = np.cos(x), np.sin(x)
            f = np.arctan2(b * s, c - e)
            return (1.0 - e * c) ** (n + 1) * np.cos(m * f - k * (x - e * s))

    else:  # true anomaly: (r/a)^(n+2) (1-e^2)^(-1/2) cos(m f - k M)
        max_rate = (1.0 + e) ** 1.5 / math.sqrt(1.0 - e)

        def integrand(x):
            c, s = np.cos(x), np.sin(x)
            den = 1.0 + e * c
            mean_anomaly = np.arctan2(b * s, e + c) - e * b * s / den
            return (b * b / den) ** (n + 2) / b * np.cos(m * x - k * mean_anomaly)

    # Intervals on [0, pi] (half the nodes of the full circle, by evenness).
    bandwidth = abs(k) * max_rate + abs(m) + abs(n) + 16.0
    half = 2 ** max(3, math.ceil(math.log2(bandwidth / 2.0)))
    if 2 * half > _MAX_NODES:
        _fail(n, m, k, e, f"needs {2 * half} quadrature nodes")
    g = integrand(np.linspace(0.0, math.pi, half + 1))
    total = (g.sum() - 0.5 * (g[0] + g[-1])) / half
    absolute = (np.abs(g).sum() - 0.5 * (abs(g[0]) + abs(g[-1]))) / half
    while 4 * half <= _MAX_NODES:
        g = integrand((np.arange(half) + 0.5) * (math.pi / half))
        refined = 0.5 * total + g.sum() / (2 * half)
        absolute = 0.5 * absolute + np.abs(g).sum() / (2 * half)
        half *= 2
        if not math.isfinite(refined):
            _fail(n, m, k, e, "overflows double precision")
        if abs(refined - total) <= 1e-13 * max(1.0, abs(refined)) + 1e-14 * absolute:
            return float(refined)
        total = refined
    _fail(n, m, k, e, f"did not converge within {_MAX_NODES} quadrature nodes")


def _fail(n, m, k, e, reason):
    raise ConvergenceError(f"hansen(n={n}, m={m}, k={k}, e={show(e)}) {reason} (cap {_MAX_NODES})")
