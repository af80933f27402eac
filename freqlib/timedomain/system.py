"""A body, its rheology and its forcing, made into the nondimensional system of
:mod:`freqlib.timedomain.equations`; initial states and physical outputs.

Seed references: eq BKov2 (fossil deformation, the default prestress), eq prestress_inpop (the
INPOP19a fossil deformation of Section INPOP, ``prestress="inpop19a"``), eq apr1m and
docs/conventions.md (the map between the linear model's states α_m, α̇_m, α_c, α̇_c, δB, z and the
nonlinear ones), Table frames (ω_{m,m}, ω_{T,m}), eq eqrot1 (total angular momentum).

Time inside is τ = ω t with ω = ``body.omega``; SI at the interfaces (s, rad, rad/s, kg m² s⁻¹).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from freqlib.bodies import derived
from freqlib.bodies.records import Body
from freqlib.foundation.errors import ParameterError, show
from freqlib.foundation.rotations import expm_so3, matvec, right_jacobian, tmatvec
from freqlib.linear.model import RATIONAL_BAND_OVER_OMEGA, RATIONAL_ELEMENTS
from freqlib.rheology import Rigid
from freqlib.tides.prestress import mean_shear
from freqlib.timedomain.equations import Equations, components, matrices, solve3
from freqlib.timedomain.orbits import positions, velocities
from freqlib.timedomain.scenario import Forcing, table_forcing

PRESTRESS = ("equilibrium", "inpop19a")


def mantle_rheology(body: Body, rheology):
    """(rational rheology or None for a rigid mantle, the exact one if approximated)."""
    rh = body.rheology if rheology is None else rheology
    if rh is None or isinstance(rh, Rigid) or getattr(rh, "name", "") == "rigid":
        return None, None
    if not getattr(rh, "is_rational", False):
        lo, hi = RATIONAL_BAND_OVER_OMEGA
        approx, _ = rh.rational_approximation((lo * body.omega, hi * body.omega), n=RATIONAL_ELEMENTS)
        return approx, rh
    return rh, None


class LibrationSystem:
    """The time-domain system of one body (see the module docstring).

    Parameters
    ----------
    body : Body
    rheology : rheology model, optional (default the body's; Andrade is replaced by the rational
        approximation the linear model uses; ``Rigid()`` freezes B = B̄)
    forcing : Forcing, optional (default :func:`~freqlib.timedomain.scenario.table_forcing`)
    core : model the fluid core (default True when the body has one)
    tilt : tilt of the core cavity about e1 of K_m (rad), replacing the table's
    prestress : "equilibrium" (eq BKov2: the guiding motion is the mean state) or "inpop19a"
        (eq prestress_inpop: the centrifugal part of F̄ only, with γ = 0 folded into μ0)
    energy : carry the energy accumulators (diagnostics)
    """

    def __init__(
        self,
        body: Body,
        rheology=None,
        *,
        forcing: Forcing | None = None,
        core: bool = True,
        tilt: float | None = None,
        prestress: str = "equilibrium",
        energy: bool = False,
    ):
        if prestress not in PRESTRESS:
            raise ParameterError(f"prestress must be one of {', '.join(PRESTRESS)}, got {show(prestress)}")
        if tilt is not None:
            if body.core is None:
                raise ParameterError(f"body {show(body.name)} has no core to tilt")
            body = body.with_core(tilt=float(tilt))
        self.body = body
        self.omega = body.omega
        self.forcing = table_forcing(body) if forcing is None else forcing
        self.rheology, self.exact_rheology = mantle_rheology(body, rheology)
        self.prestress_kind = prestress
        w = self.omega
        has_core = core and body.core is not None
        self.b_bar = components(np.diag(derived.nominal_deformation(body)))
        real = None if self.rheology is None else self.rheology.realisation().nondimensional(w)
        gamma = derived.gravitational_modulus(body) / w**2
        pre = np.zeros(5)
        if real is not None:
            mu0 = float(getattr(self.rheology, "mu0", 0.0)) / w**2
            if prestress == "equilibrium":
                fbar = components(np.diag(mean_shear(body))) / w**2
            else:
                fbar = components(np.diag([1.0, 1.0, -2.0]) / 3.0)
            pre = (gamma + mu0) * self.b_bar - fbar  # μ0 B_0 (eq BKov2 / prestress_inpop)
            self.mu0 = mu0
        f = derived.core_fraction(body)
        self.eq = Equations(
            inertia_bar=derived.nominal_inertia(body),
            core_inertia=derived.core_inertia(body) if has_core else None,
            kc=(body.core.eta_c * f * (1.0 - f) / w) if has_core and body.core is not None else 0.0,
            gamma=gamma,
            realisation=real,
            prestress=pre,
            energy=energy,
            b_bar=self.b_bar,
        )
        self.layout = self.eq.layout
        self.core = has_core

    # ------------------------------------------------------------------ time-dependent data
    def time_data(self, tau) -> dict:
        """Guiding-frame quantities at nondimensional times τ (any shape): ω_{g,g}/ω, r̂_β in K_g,
        s_β = 3 GM_β/(ω²|r_β|³), the velocities for the energy balance, the synthetic tide."""
        tau = np.asarray(tau, dtype=float)
        t = tau / self.omega
        g = self.forcing.guiding
        rg = g.rotation(t)
        data: dict[str, Any] = {"w": g.angular_velocity(t) / self.omega, "u": [], "s": [], "v": [], "rg": rg}
        orbs = self.forcing.orbits
        if orbs:
            pos = positions(orbs, t, exact=self.forcing.exact_kepler)
            vel = velocities(orbs, t) if self.layout.energy else None
            for k, orb in enumerate(orbs):
                r = np.sqrt(np.sum(pos[k] ** 2, -1))
                data["u"].append(tmatvec(rg, pos[k] / r[..., None]))
                data["s"].append(3.0 * orb.gm / (self.omega**2 * r**3))
                if vel is not None:
                    data["v"].append(tmatvec(rg, vel[k] / (r * self.omega)[..., None]))
        if self.forcing.tidal_input is not None:
            data["dJ"] = np.asarray(self.forcing.tidal_input(t), dtype=float) / self.omega**2
        return data

    def rhs(self, tau, y, data=None):
        return self.eq.rhs(y, self.time_data(tau) if data is None else data)

    # ------------------------------------------------------------------ initial states
    def state(
        self,
        *,
        alpha_m=(0, 0, 0),
        alpha_m_dot=(0, 0, 0),
        alpha_c=(0, 0, 0),
        alpha_c_dot=(0, 0, 0),
        dB=(0, 0, 0, 0, 0),
        dz=None,
        t: float = 0.0,
    ) -> np.ndarray:
        """The nonlinear state at time t (s) of the linear model's states (SI: rad, rad/s; δB, δz
        dimensionless) added to the guiding motion; all zero: the guiding motion, B = B̄, z at rest.
        ρ = α; ω_{m,m} = Q^T ω_{g,g} + J_r(ρ) α̇ (eq apr1m, exact); ω_{c,m} likewise."""
        lay, w = self.layout, self.omega
        y = np.zeros(lay.size)
        data = self.time_data(np.array([t * w]))
        wgg = data["w"][0]
        am = np.asarray(alpha_m, dtype=float)
        qm = expm_so3(am)
        wmm = qm.T @ wgg + right_jacobian(am) @ (np.asarray(alpha_m_dot, dtype=float) / w)
        y[lay.slices["rho_m"]] = am
        b = self.b_bar + np.asarray(dB, dtype=float) if self.eq.deformable else self.b_bar
        if lay.differential_b:
            y[lay.slices["b"]] = b
        if lay.nz:
            z = (
                self.rest_strains(b)
                if dz is None
                else self.rest_strains(self.b_bar) + np.asarray(dz).reshape(5, lay.nz)
            )
            y[lay.slices["z"]] = z.reshape(-1)
        if not lay.differential_b and self.eq.deformable:
            b = self.algebraic_b(y, wmm, data)
        it = np.eye(3) - matrices(b)
        y[lay.slices["p_m"]] = qm @ ((it - self.eq.ic) @ wmm)
        if self.core:
            ac = np.asarray(alpha_c, dtype=float)
            qc = expm_so3(ac)
            wcc = qc.T @ wgg + right_jacobian(ac) @ (np.asarray(alpha_c_dot, dtype=float) / w)
            wcm = qm.T @ qc @ wcc
            y[lay.slices["p_c"]] = qm @ (self.eq.ic @ wcm)
        return y

    def rest_strains(self, b) -> np.ndarray:
        """Internal strains z at rest under a constant deformation b: a z + bvec b = 0, (5, nz)."""
        r = self.eq
        return -np.linalg.solve(r.ra, np.outer(r.rb, b)).T

    def algebraic_b(self, y, wmm, data):
        """B of an η = 0 rheology for the state y with mantle angular velocity wmm (its algebraic equation)."""
        lay = self.layout
        z = lay.get(y, "z")
        cz = 0.0 if z is None else z.reshape(5, lay.nz) @ self.eq.rc
        d1 = {k: (v[0:1] if isinstance(v, np.ndarray) else [a[0:1] for a in v]) for k, v in data.items()}
        _, jm = self.eq.tide(expm_so3(y[lay.slices["rho_m"]])[None], d1, (1,))
        return (components(jm[0]) - components(np.outer(wmm, wmm)) - cz + self.eq.prestress) / self.eq.stiff

    def linear_state(self, model, vector) -> np.ndarray:
        """The nonlinear state of a linear-model state vector (the descriptor's states, nondimensional,
        e.g. a :class:`~freqlib.freemodes.modes.Mode` vector's real part) added to the guiding motion at t = 0."""
        names = model.descriptor.state_names
        v = np.asarray(vector, dtype=float)
        w = self.omega

        def pick(prefix, n, suffix=""):
            return np.array(
                [
                    v[names.index(f"{prefix}{i + 1}{suffix}")] if f"{prefix}{i + 1}{suffix}" in names else 0.0
                    for i in range(n)
                ]
            )

        dB = np.array(
            [v[names.index(n)] if n in names else 0.0 for n in ("dB_12", "dB_13", "dB_23", "dB_33", "dB_11_22")]
        )
        dz = None
        if self.layout.nz:
            zn = [n for n in names if ":" in n]
            dz = np.array([v[names.index(n)] for n in zn]) if zn else None
        return self.state(
            alpha_m=pick("alpha_m", 3),
            alpha_m_dot=w * pick("alpha_m", 3, "_dot"),
            alpha_c=pick("alpha_c", 3),
            alpha_c_dot=w * pick("alpha_c", 3, "_dot"),
            dB=dB,
            dz=dz,
        )

    # ------------------------------------------------------------------ outputs
    OUTPUTS = (
        "alpha_m1",
        "alpha_m2",
        "alpha_m3",
        "omega_mm1",
        "omega_mm2",
        "omega_mm3",
        "omega_cm1",
        "omega_cm2",
        "omega_cm3",
        "omega_Tm1",
        "omega_Tm2",
        "omega_Tm3",
        "dB_12",
        "dB_13",
        "dB_23",
        "dB_33",
        "dB_11_22",
        "pi_T1",
        "pi_T2",
        "pi_T3",
        "energy",
    )

    def outputs(self, t, y) -> dict[str, np.ndarray]:
        """Physical quantities (SI) of states y (N, n) at times t (N,) s (docs/timedomain.md)."""
        lay, w = self.layout, self.omega
        t = np.asarray(t, dtype=float)
        data = self.time_data(t * w)
        q = self.eq.evaluate(y, data)
        io = derived.mean_moment(self.body)
        out = {}
        for i in range(3):
            out[f"alpha_m{i + 1}"] = y[:, lay.slices["rho_m"]][:, i]
        for i in range(3):
            out[f"omega_mm{i + 1}"] = w * q["wm"][:, i]
        for i in range(3):
            out[f"omega_cm{i + 1}"] = w * q["wc"][:, i] if self.core else w * q["wm"][:, i]
        ptot = q["pm"] + (q["pc"] if self.core else 0.0)
        wt = solve3(q["it"], ptot)
        for i in range(3):
            out[f"omega_Tm{i + 1}"] = w * wt[:, i]
        for i, n in enumerate(("dB_12", "dB_13", "dB_23", "dB_33", "dB_11_22")):
            out[n] = q["b"][:, i] - self.b_bar[i]
        pg = lay.get(y, "p_m") + (lay.get(y, "p_c") if self.core else 0.0)
        pk = matvec(data["rg"], pg) * io * w
        for i in range(3):
            out[f"pi_T{i + 1}"] = pk[:, i]
        e = self.eq.energy(q, data)
        out["energy"] = e * io * w**2 if e is not None else np.full(len(t), np.nan)
        if lay.energy:
            wk = lay.get(y, "work") * io * w**2
            out["work_dissipated"], out["work_tide"] = wk[:, 0], wk[:, 1]
        return out

    def to_dict(self) -> dict:
        g = self.forcing.guiding
        return {
            "body": self.body.name,
            "rheology": None if self.rheology is None else self.rheology.name,
            "rheology_approximated_from": None if self.exact_rheology is None else self.exact_rheology.name,
            "core": self.core,
            "tilt_deg": math.degrees(self.body.core.tilt) if self.core and self.body.core is not None else None,
            "prestress": self.prestress_kind,
            "forcing": self.forcing.label,
            "point_masses": [o.name for o in self.forcing.orbits],
            "exact_kepler": self.forcing.exact_kepler,
            "omega_rad_per_s": self.omega,
            "guiding_omega_rad_per_s": g.omega,
            "states": list(self.layout.names),
        }
