"""State-space realisation of a rational rheology on one deformation component.

The rheological stress s on one scalar component b of the deformation δB
(by isotropy each of the 5 components of δB obeys the same scalar law;
seed eqs ``def2d``, ``def3d``, ``maineq2``, ``Beq``) is written as

    s = eta·ḃ + d·b + c·z,        ż = a·z + bvec·b,

so that the deformation equation reads γ b + s = f.  The internal variables z
are strains (dimensionless) driven by b, not by ḃ, which keeps eta = 0 an
index-1 algebraic relation with no derivative of the forcing.  The transfer
function is  s/b = eta λ + d + c (λI − a)⁻¹ bvec = R(−iλ).

Units (dimensional form): eta in s^-1, d and c in s^-2, a and bvec in s^-1.
The nondimensional form (time t' = ωt, moduli in units of ω²) has
eta/ω, d/ω², c/ω², a/ω, bvec/ω; its transfer at λ/ω, times ω², equals the
dimensional transfer at λ.

Numerical note: at |λ| much below the slowest relaxation rate the strains
follow b, and the transfer is the small difference d + c·z; with μ0 = 0 its
relative rounding error grows like ε/(|λ| τ_max).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from freqlib.foundation.errors import RheologyError, show
from freqlib.rheology.validation import finite, nonnegative, rotation_rate


def _frozen_array(owner: str, name: str, value, shape: tuple[int, ...]) -> np.ndarray:
    arr = np.array(value, dtype=float).reshape(shape) if np.size(value) == int(np.prod(shape)) else None
    if arr is None:
        raise RheologyError(f"{owner}: {name} must have shape {shape}, got {np.shape(value)}")
    if not np.all(np.isfinite(arr)):
        raise RheologyError(f"{owner}: {name} must be finite, got {show(value)}")
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class Realisation:
    """Minimal state-space law s = eta ḃ + d b + c·z, ż = a z + bvec b.

    Attributes
    ----------
    eta : float
        Parallel viscosity (s^-1, >= 0); 0 means γ b + s = f is algebraic.
    d : float
        Instantaneous (unrelaxed) modulus seen by b, s^-2.
    a : numpy.ndarray, shape (n, n)
        State matrix, s^-1 (read-only).
    bvec : numpy.ndarray, shape (n,)
        Input vector, s^-1 (read-only).
    c : numpy.ndarray, shape (n,)
        Output vector, s^-2 (read-only).
    names : tuple of str
        Names of the n internal strains, e.g. ``("e_1", "e_2")``.
    """

    eta: float
    d: float
    a: np.ndarray
    bvec: np.ndarray
    c: np.ndarray
    names: tuple[str, ...]

    def __post_init__(self):
        owner = "Realisation"
        names = tuple(str(v) for v in self.names)
        n = len(names)
        object.__setattr__(self, "names", names)
        object.__setattr__(self, "eta", nonnegative(owner, "eta", self.eta))
        object.__setattr__(self, "d", finite(owner, "d", self.d))
        object.__setattr__(self, "a", _frozen_array(owner, "a", self.a, (n, n)))
        object.__setattr__(self, "bvec", _frozen_array(owner, "bvec", self.bvec, (n,)))
        object.__setattr__(self, "c", _frozen_array(owner, "c", self.c, (n,)))

    @property
    def order(self) -> int:
        """Number n of internal variables."""
        return len(self.names)

    def transfer(self, lam):
        """Transfer function eta λ + d + c (λI − a)⁻¹ bvec (s^-2), vectorised.

        Parameters
        ----------
        lam : complex or array_like
            Laplace variable λ in s^-1, any shape.

        Returns
        -------
        complex or numpy.ndarray
            Same shape as ``lam``; equals the model's ``rigidity_laplace(lam)``.
        """
        lam = np.asarray(lam, dtype=complex)
        out = self.eta * lam + self.d
        if self.order:
            matrices = lam[..., None, None] * np.eye(self.order) - self.a
            rhs = np.broadcast_to(self.bvec.astype(complex)[:, None], lam.shape + (self.order, 1))
            states = np.linalg.solve(matrices, rhs)[..., 0]
            out = out + states @ self.c
        return out[()] if out.ndim == 0 else out

    def nondimensional(self, omega: float) -> Realisation:
        """The same law with time t' = ωt and moduli in units of ω² (ω in rad/s).

        Returns ``Realisation(eta/ω, d/ω², a/ω, bvec/ω, c/ω², names)``: with
        s' = s/ω² the law reads s' = (eta/ω) db/dt' + (d/ω²) b + (c/ω²)·z and
        dz/dt' = (a/ω) z + (bvec/ω) b; the strains b and z are unchanged.
        """
        w = rotation_rate("Realisation", omega)
        return Realisation(
            eta=self.eta / w,
            d=self.d / w**2,
            a=self.a / w,
            bvec=self.bvec / w,
            c=self.c / w**2,
            names=self.names,
        )
