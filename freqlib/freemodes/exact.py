"""Eigenvalues of the full linear model for any rheology, rational or not.

The rheology enters the linear equations only through the body's compliance:
eliminating the deformation and the rheology's internal variables from
(λE - A)x = 0 gives b = C(λ) δF (eq love2, every component alike), hence the
nonlinear eigenproblem on the rotational states x_r

    M(λ) x_r = 0,   M(λ) = λ I - A_rr - C(λ) (A_rb - λ E_rb) A_br

(time in units of 1/ω, C the nondimensional compliance of eq Ck).  For a rational
rheology its roots are eigenvalues of the state-space model (a test checks them
to 1e-10); for Andrade, whose compliance is not rational, they are the exact
eigenvalues the rational approximation only approaches.  The root is found by
secant iterations on det M(λ) from a starting value (the closed form of
:mod:`freqlib.freemodes.closedforms`); the structural zero modes are deflated, the polar and
longitude blocks solved apart.
"""

from __future__ import annotations

import numpy as np

from freqlib.bodies.records import Body, require_body
from freqlib.foundation.errors import ParameterError, show
from freqlib.foundation.roots import secant
from freqlib.freemodes.closedforms import closed_forms
from freqlib.linear.assembly import assemble
from freqlib.rheology import KelvinVoigt, Rigid
from freqlib.rheology.base import require_rheology

POLAR = ("alpha_m1", "alpha_m2", "alpha_m1_dot", "alpha_m2_dot", "alpha_c1_dot", "alpha_c2_dot")
LONGITUDE = ("alpha_m3", "alpha_m3_dot", "alpha_c3_dot")
_BLOCK = {
    "wobble": POLAR,
    "free_libration_in_latitude": POLAR,
    "nearly_diurnal_free_wobble": POLAR,
    "libration_in_longitude": LONGITUDE,
}


def _blocks(body: Body, block: tuple[str, ...], core: bool):
    # the rotational rows and their coupling to δB do not depend on the rheology: assemble with any
    d = assemble(body, KelvinVoigt(mu0=1.0, eta=1.0), core=core)
    names = d.state_names
    r = [names.index(n) for n in block if n in names]
    bi = [i for i, n in enumerate(names) if n.startswith("dB_") and ":" not in n]
    return d.A[np.ix_(r, r)], d.A[np.ix_(r, bi)], d.E[np.ix_(r, bi)], d.A[np.ix_(bi, r)]


def mode_eigenvalue(
    body: Body,
    rheology,
    mode: str = "wobble",
    *,
    guess: complex | None = None,
    core: bool = True,
    tol: float = 1e-13,
    maxiter: int = 100,
) -> complex:
    """The eigenvalue (rad/s) of ``mode`` of the full linear model of ``body`` with ``rheology``.

    ``mode``: wobble, free_libration_in_latitude, nearly_diurnal_free_wobble or
    libration_in_longitude; ``guess`` (rad/s): starting value (default: the closed form).
    """
    require_body(body)
    require_rheology(rheology)
    if mode not in _BLOCK:
        raise ParameterError(f"unknown mode {show(mode)} (valid: {', '.join(_BLOCK)})")
    w = body.omega
    if guess is None:
        lam = getattr(closed_forms(body, rheology, core=core), mode)
        if lam is None:
            raise ParameterError(f"body {show(body.name)} has no {mode}")
        guess = complex(lam.real, abs(lam.imag))
    arr, arb, erb, abr = _blocks(body, _BLOCK[mode], core)
    eye = np.eye(arr.shape[0])
    rigid = isinstance(rheology, Rigid)
    from freqlib.bodies.derived import gravitational_modulus

    gam = gravitational_modulus(body) / w**2

    def f(lam):  # lam nondimensional
        c = 0.0 if rigid else 1.0 / (gam + complex(rheology.rigidity_laplace(lam * w)) / w**2)
        return np.linalg.det(lam * eye - arr - c * (arb - lam * erb) @ abr)

    x0 = guess / w
    x1 = x0 * (1 + 1e-6) + 1e-9j * abs(x0)
    root = secant(
        f, x0, x1, tol=tol, maxiter=maxiter, accept=1e3, what=f"the {mode} eigenvalue from {show(guess)} rad/s"
    )
    return complex(root * w)
