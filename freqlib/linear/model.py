"""The linear libration model: :func:`libration_model` and :class:`LibrationModel`.

The model holds the named descriptor system of :mod:`freqlib.linear.assembly`
(time nondimensional by ω, as in the seed's eqs eq1, eq2) and its exact
state-space reduction.  SI conventions of the public views
(:meth:`LibrationModel.to_statespace`, :func:`freqlib.freemodes.modes`):

* time in seconds; states: angles in rad, angular rates in rad/s, δB and the
  rheology's internal strains dimensionless;
* inputs: ``dJ_ij`` in s^-2 (δJ_g, eq Jprime2), the Stokes form ``c20, c21,
  s21, c22, s22`` of eq Stokes2 (dimensionless, S_g = ω² (...)), ``omega_s1,
  omega_s2`` in rad/s and ``domega_s1, domega_s2`` in rad/s^2 (ω_{s,g} and its
  derivative, eq omegag);
* outputs: ``alpha_m1..3``, ``alpha_c1..3`` (rad), ``dB_12 ... dB_11_22``,
  ``beta_1..3`` and ``alpha_p1..3`` (rad, eq ad3), ``omega_mm1..3``: the
  perturbation of the mantle angular velocity in K_m, ω_{m,m} - ω e3 (rad/s).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from freqlib.bodies.records import Body, require_body
from freqlib.foundation.errors import ParameterError, check_type, show
from freqlib.linear.assembly import (
    STOKES_INPUTS,
    TIDAL_INPUTS,
    Physics,
    assemble,
    layout,
    physics_batch,
    reduce_stack,
    system_matrices,
)
from freqlib.linear.descriptor import Descriptor, StateSpaceData
from freqlib.rheology.base import RheologyModel, require_rheology
from freqlib.tides.derived import DerivedQuantities, derived_quantities


def _input_scale(name: str, omega: float) -> float:
    """Nondimensional input per SI unit."""
    if name in TIDAL_INPUTS:
        return 1.0 / omega**2
    if name in STOKES_INPUTS:
        return 1.0
    if name in ("omega_s1", "omega_s2"):
        return 1.0 / omega
    if name in ("domega_s1", "domega_s2"):
        return 1.0 / omega**2
    raise KeyError(name)


#: band (in units of ω) and number of Maxwell elements of the rational approximation that
#: :func:`libration_model` substitutes for a non-rational rheology (Andrade): the band covers every
#: free mode's body-frame frequency (the Moon's wobble ~1e-3 ω ... the NDFW ~ω) with a decade to spare
#: below; the Earth's Chandler eigenvalue is then within 1e-7 of the exact one (tests/linear/test_model.py)
RATIONAL_BAND_OVER_OMEGA = (1e-5, 10.0)
RATIONAL_ELEMENTS = 16


@dataclass(frozen=True)
class LibrationModel:
    """The linearised libration equations of one body (see the module docstring).

    Attributes
    ----------
    body, rheology : the body and the mantle rheology
    rigid, core : whether the mantle is rigid, whether the fluid core is modelled
    omega : float, the sidereal rate ω (rad/s) used to nondimensionalise time
    descriptor : Descriptor, E x' = A x + B u, y = C x + D u (nondimensional time)
    reduced : StateSpaceData, x' = A x + B u (nondimensional time), exact
    exact_rheology : the rheology asked for, when ``rheology`` is its rational approximation
    approximation_error : max relative compliance error of that approximation over its band
    derived : DerivedQuantities, the body's ellipticities, tidal prefactors and coefficients,
        Cassini state and ψ̇_g, computed once (:func:`freqlib.tides.derived.derived_quantities`);
        the computations on the model read them from here
    """

    body: Body
    rheology: RheologyModel
    rigid: bool
    core: bool
    omega: float
    descriptor: Descriptor = field(repr=False)
    reduced: StateSpaceData = field(repr=False)
    exact_rheology: RheologyModel | None = None
    approximation_error: float | None = None
    derived: DerivedQuantities = field(default=None, repr=False, compare=False)  # type: ignore[assignment]

    def __post_init__(self):
        if self.derived is None:  # a model built by hand: derive once here
            object.__setattr__(self, "derived", derived_quantities(self.body))

    @property
    def approximation(self) -> dict | None:
        """How a non-rational rheology was approximated (``None`` if it was not)."""
        if self.exact_rheology is None:
            return None
        return {
            "of": self.exact_rheology.name,
            "model": self.rheology.name,
            "elements": len(getattr(self.rheology, "mu_j", ())),
            "band_over_omega": list(RATIONAL_BAND_OVER_OMEGA),
            "max_rel_err": self.approximation_error,
        }

    @property
    def state_names(self) -> tuple[str, ...]:
        return self.reduced.state_names

    @property
    def input_names(self) -> tuple[str, ...]:
        return self.reduced.input_names

    @property
    def output_names(self) -> tuple[str, ...]:
        return self.reduced.output_names

    def input_index(self, names) -> list[int]:
        return _indices(names, self.input_names, "input")

    def output_index(self, names) -> list[int]:
        return _indices(names, self.output_names, "output")

    def si_matrices(self):
        """(A, B, C, D) in SI time and units (module docstring)."""
        r, w = self.reduced, self.omega
        s = r.state_scale
        u = np.array([_input_scale(n, w) for n in r.input_names])
        y = np.array([w if n.startswith("omega_mm") else 1.0 for n in r.output_names])
        a = w * (s[:, None] * r.A / s[None, :])
        b = w * (s[:, None] * r.B * u[None, :])
        c = y[:, None] * r.C / s[None, :]
        d = y[:, None] * r.D * u[None, :]
        return a, b, c, d

    def to_statespace(self):
        """A python-control ``StateSpace`` in SI time with the state, input and output names.

        python-control is imported here (``import control`` costs ~1-2 s).
        """
        import control

        a, b, c, d = self.si_matrices()
        return control.ss(
            a,
            b,
            c,
            d,
            states=list(self.state_names),
            inputs=list(self.input_names),
            outputs=list(self.output_names),
            name=f"{self.body.name} libration",
        )


def _indices(names, available, what) -> list[int]:
    if isinstance(names, str):
        names = [names]
    out = []
    for n in names:
        if n not in available:
            raise ParameterError(f"unknown {what} {show(n)} (valid: {', '.join(available)})")
        out.append(available.index(n))
    return out


def _model_rheology(body: Body, rheology, rigid: bool):
    """(rheology used, exact rheology or None, approximation error or None) (see libration_model)."""
    rh = body.rheology if rheology is None else rheology
    if not rigid and rh.name != "rigid" and not getattr(rh, "is_rational", True):
        lo, hi = RATIONAL_BAND_OVER_OMEGA
        approx, err = rh.rational_approximation((lo * body.omega, hi * body.omega), n=RATIONAL_ELEMENTS)
        return approx, rh, err
    return rh, None, None


@dataclass(frozen=True)
class ModelBatch:
    """The reduced state matrices of many bodies' models of one structure (:func:`libration_models`).

    Attributes
    ----------
    bodies : tuple of Body; rheologies : tuple (the rheology each model uses)
    rigid, core : bool, as in :class:`LibrationModel`
    omega : (N,) sidereal rates (rad/s)
    state_names : names of the reduced states (one structure: the same for all)
    A : (N, n, n) reduced state matrices, time in units of 1/ω of each body (as ``model.reduced.A``)
    """

    bodies: tuple
    rheologies: tuple
    rigid: bool
    core: bool
    omega: np.ndarray = field(repr=False)
    state_names: tuple[str, ...]
    A: np.ndarray = field(repr=False)
    #: the stacked coefficients (freqlib.linear.assembly.physics_batch)
    physics: object = field(default=None, repr=False, compare=False)

    def __len__(self) -> int:
        return len(self.bodies)

    def model(self, k: int) -> LibrationModel:
        """The full :class:`LibrationModel` of member ``k`` (assembled again, with inputs and outputs)."""
        return libration_model(self.bodies[k], self.rheologies[k], rigid=self.rigid, core=self.core)


def libration_models(bodies, rheology=None, *, rigid: bool = False, core: bool = True) -> ModelBatch:
    """The reduced models of many bodies at once (Monte Carlo, inversions): one stacked assembly.

    ``rheology``: None (each body's own), one model for all, or a sequence (one per body); a
    non-rational one is approximated as in :func:`libration_model`.  The models must share one
    structure (rigid or not, with or without core, the same number of internal variables);
    bodies with the same orbit, rate and figure share one evaluation of the tidal coefficients.
    ``A[k]`` equals ``libration_model(bodies[k], ...).reduced.A`` (same arithmetic).
    """
    from freqlib.tides.coefficients import tidal_coefficients

    if isinstance(bodies, (str, bytes, Body)) or not hasattr(bodies, "__iter__"):
        raise ParameterError(f"bodies must be a sequence of Body records, got {type(bodies).__name__} {show(bodies)}")
    bodies = tuple(bodies)
    if not bodies:
        raise ParameterError("libration_models needs at least one body")
    for i, body in enumerate(bodies):
        require_body(body, f"bodies[{i}]")
    if rheology is None or not isinstance(rheology, (list, tuple)):
        rheology = [rheology] * len(bodies)
    elif len(rheology) != len(bodies):
        raise ParameterError(f"rheology: {len(rheology)} models for {len(bodies)} bodies")
    for i, rh in enumerate(rheology):
        if rh is not None:
            require_rheology(rh, f"rheology[{i}]" if len(set(map(id, rheology))) > 1 else "rheology")
    tides, physics, used = {}, [], []
    for body, rh in zip(bodies, rheology):
        rh, _, _ = _model_rheology(body, rh, rigid)
        key = (body.orbit, body.omega, body.b_bar)  # all that the tidal coefficients depend on
        if key not in tides:
            tides[key] = tidal_coefficients(body)
        physics.append(Physics(body, rh, rigid=rigid, core=core, tides=tides[key]))
        used.append(rh)
    p = physics_batch(physics)
    ix, nx, names, _, _ = layout(physics[0])
    e, a, _ = system_matrices(p, ix, nx, inputs=False)
    red = reduce_stack(e, a, names)
    first = libration_model(bodies[0], used[0], rigid=rigid, core=core).reduced
    return ModelBatch(
        bodies=bodies,
        rheologies=tuple(used),
        rigid=physics[0].rigid,
        core=physics[0].core,
        omega=np.array([b.omega for b in bodies]),
        state_names=first.state_names,
        A=red,
        physics=p,
    )


def libration_model(body: Body, rheology=None, *, rigid: bool = False, core: bool = True) -> LibrationModel:
    """The linear libration model of ``body``.

    Parameters
    ----------
    body : Body
    rheology : rheology model, optional
        Any rheology of :mod:`freqlib.rheology` (default: the body's).  A non-rational one
        (Andrade) is replaced by its ``rational_approximation`` over
        ``RATIONAL_BAND_OVER_OMEGA`` with ``RATIONAL_ELEMENTS`` Maxwell elements; the model
        keeps the original as ``exact_rheology`` and the fit error as ``approximation_error``
        (exact eigenvalues of the non-rational model: :func:`freqlib.freemodes.exact.mode_eigenvalue`).
    rigid : bool
        Rigid mantle (δB ≡ 0) -- the limit of the same assembly.
    core : bool
        Model the fluid core (ignored for a body without one).
    """
    require_body(body)
    if rheology is not None:
        require_rheology(rheology)
    rh, exact, err = _model_rheology(body, rheology, rigid)
    dq = derived_quantities(body)
    desc = assemble(body, rh, rigid=rigid, core=core, tides=dq.tides)
    return LibrationModel(
        body=body,
        rheology=rh,
        rigid=rigid or rh.name == "rigid",
        core=core and body.core is not None,
        omega=body.omega,
        descriptor=desc,
        reduced=desc.reduce(),
        exact_rheology=exact,
        approximation_error=err,
        derived=dq,
    )


def require_model(value, name: str = "model") -> LibrationModel:
    """``value`` if it is a :class:`LibrationModel`; else a :class:`ParameterError` naming the argument."""
    return check_type(name, value, LibrationModel, "a LibrationModel (freqlib.libration_model(body))")
