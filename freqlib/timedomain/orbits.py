"""Point masses on precessing Keplerian orbits and the guiding motion of the body.

Seed Appendix hansen:

* eq xapp    r = R3(Ω_p) R1(ι_p) R3(ω_p) (r cos f, r sin f, 0) in the inertial frame κ, with
             r = a (1 - e²)/(1 + e cos f) and f the true anomaly of the mean anomaly M;
* eq true.an the truncated series f = M + e(2 - e²/4) sin M + (5/4) e² sin 2M + (13/12) e³ sin 3M,
             which the seed's Section integration uses; freqlib solves Kepler's equation
             E - e sin E = M exactly by default (``exact=False`` gives the series);
* eq Rgapp   R_g = R3(ψ_g) R1(θ_g) R3(φ_g): K_g -> κ, with constant θ_g and uniform ψ_g, φ_g;
             ω = φ̇_g + ψ̇_g cos θ_g (the footnote of eq psiOmega), ω_{g,g} = ω e3 + ω_{s,g}
             (eqs omegag, osg);
* eqs psiOmega, chi and the resonance condition s M_p = 2(φ_g - ω_p): the Cassini state.

Angles in rad, rates in rad/s, lengths in m, GM in m^3 s^-2, times in s from the epoch.
Every element is linear in time (node, argument of pericentre, mean anomaly).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from freqlib.foundation.errors import ConvergenceError, ParameterError, show
from freqlib.foundation.rotations import rot1, rot3


def solve_kepler(mean_anomaly, e: float) -> np.ndarray:
    """Eccentric anomaly E of E - e sin E = M, to rounding (Newton's method, any shape)."""
    if not 0.0 <= e < 1.0:
        raise ParameterError(f"eccentricity must be in [0, 1), got {show(e)}")
    m = np.asarray(mean_anomaly, dtype=float)
    m = np.remainder(m + math.pi, 2.0 * math.pi) - math.pi  # M in [-π, π)
    big = m + e * np.sin(m)
    E = np.where(e > 0.8, np.pi * np.sign(m) + 0.0 * m, big)  # safe start for large e
    for _ in range(60):
        f = E - e * np.sin(E) - m
        d = f / (1.0 - e * np.cos(E))
        E = E - d
        if np.all(np.abs(d) <= 4e-16 * (1.0 + np.abs(E))):
            return E
    raise ConvergenceError(f"Kepler's equation did not converge for e = {show(e)}")  # pragma: no cover


def true_anomaly(mean_anomaly, e: float, *, exact: bool = True) -> np.ndarray:
    """f(M): exact (Kepler's equation) or the seed's series eq true.an (error O(e⁴))."""
    m = np.asarray(mean_anomaly, dtype=float)
    if not exact:
        return (
            m + e * (2.0 - 0.25 * e * e) * np.sin(m) + 1.25 * e * e * np.sin(2 * m) + 13.0 / 12.0 * e**3 * np.sin(3 * m)
        )
    E = solve_kepler(m, e)
    f = 2.0 * np.arctan2(math.sqrt(1.0 + e) * np.sin(0.5 * E), math.sqrt(1.0 - e) * np.cos(0.5 * E))
    # f - M is periodic: keep f on the branch of the unreduced M
    mr = np.remainder(m + math.pi, 2.0 * math.pi) - math.pi
    return f + (m - mr)


@dataclass(frozen=True)
class KeplerOrbit:
    """A point mass on a precessing Keplerian orbit about the body (eq xapp).

    Parameters
    ----------
    name : str
    gm : float
        G m of the point mass (m^3 s^-2).
    semi_major_axis, eccentricity, inclination : float
        a (m), e, ι (rad, to the invariable plane of κ).
    node, node_rate : float
        Ω_p at t = 0 (rad) and dΩ_p/dt (rad/s).
    pericentre, pericentre_rate : float
        ω_p (from the node) at t = 0 (rad) and its rate (rad/s).
    mean_anomaly, mean_motion : float
        M at t = 0 (rad) and n = dM/dt (rad/s, > 0).
    center : int or None
        None: the elements give the position relative to the body; an index: relative to that
        earlier point mass (the Sun about the Earth, the Earth about the Moon).
    """

    name: str
    gm: float
    semi_major_axis: float
    eccentricity: float
    inclination: float
    node: float
    node_rate: float
    pericentre: float
    pericentre_rate: float
    mean_anomaly: float
    mean_motion: float
    center: int | None = None

    def __post_init__(self):
        for key in ("gm", "semi_major_axis", "mean_motion"):
            v = getattr(self, key)
            if not (math.isfinite(v) and v > 0):
                raise ParameterError(f"orbit {show(self.name)}: {key} must be > 0, got {show(v)}")
        if not 0.0 <= self.eccentricity < 1.0:
            raise ParameterError(
                f"orbit {show(self.name)}: eccentricity must be in [0, 1), got {show(self.eccentricity)}"
            )
        for key in ("inclination", "node", "node_rate", "pericentre", "pericentre_rate", "mean_anomaly"):
            if not math.isfinite(getattr(self, key)):
                raise ParameterError(f"orbit {show(self.name)}: {key} must be finite")

    def relative_position(self, t, *, exact: bool = True) -> np.ndarray:
        """Position (m) relative to its centre at times ``t`` (s), shape t.shape + (3,)."""
        t = np.asarray(t, dtype=float)
        e, a = self.eccentricity, self.semi_major_axis
        m = self.mean_anomaly + self.mean_motion * t
        f = true_anomaly(m, e, exact=exact)
        r = a * (1.0 - e * e) / (1.0 + e * np.cos(f))
        u = self.pericentre + self.pericentre_rate * t + f
        om = self.node + self.node_rate * t
        ci, si = math.cos(self.inclination), math.sin(self.inclination)
        cu, su, co, so = np.cos(u), np.sin(u), np.cos(om), np.sin(om)
        return r[..., None] * np.stack([co * cu - so * su * ci, so * cu + co * su * ci, su * si], -1)

    def relative_velocity(self, t) -> np.ndarray:
        """d/dt of :meth:`relative_position` (exact Kepler orbit), m/s."""
        t = np.asarray(t, dtype=float)
        e, a, n = self.eccentricity, self.semi_major_axis, self.mean_motion
        m = self.mean_anomaly + n * t
        E = solve_kepler(m, e)
        den = 1.0 - e * np.cos(E)
        r = a * den
        rdot = a * e * np.sin(E) * n / den
        fdot = n * math.sqrt(1.0 - e * e) / den**2
        f = true_anomaly(m, e)
        u = self.pericentre + self.pericentre_rate * t + f
        udot = self.pericentre_rate + fdot
        om = self.node + self.node_rate * t
        ci, si = math.cos(self.inclination), math.sin(self.inclination)
        cu, su, co, so = np.cos(u), np.sin(u), np.cos(om), np.sin(om)
        c = np.stack([co * cu - so * su * ci, so * cu + co * su * ci, su * si], -1)
        dc_du = np.stack([-co * su - so * cu * ci, -so * su + co * cu * ci, cu * si], -1)
        dc_dom = np.stack([-so * cu - co * su * ci, co * cu - so * su * ci, 0.0 * cu], -1)
        return rdot[..., None] * c + (r * udot)[..., None] * dc_du + (r * self.node_rate)[..., None] * dc_dom


def positions(orbits, t, *, exact: bool = True) -> np.ndarray:
    """Positions relative to the body of every point mass, shape (len(orbits),) + t.shape + (3,)."""
    out: list[np.ndarray] = []
    for orb in orbits:
        p = orb.relative_position(t, exact=exact)
        if orb.center is not None:
            p = p + out[orb.center]
        out.append(p)
    return np.array(out)


def velocities(orbits, t) -> np.ndarray:
    """Velocities relative to the body (m/s), same shape as :func:`positions`."""
    out: list[np.ndarray] = []
    for orb in orbits:
        v = orb.relative_velocity(t)
        if orb.center is not None:
            v = v + out[orb.center]
        out.append(v)
    return np.array(out)


@dataclass(frozen=True)
class GuidingRotation:
    """R_g(t) = R3(ψ0 + ψ̇ t) R1(θ) R3(φ0 + φ̇ t) (eq Rgapp); angles in rad, rates in rad/s."""

    psi0: float
    psidot: float
    theta: float
    phi0: float
    phidot: float

    @property
    def omega(self) -> float:
        """Sidereal rate ω = φ̇ + ψ̇ cos θ (rad/s)."""
        return self.phidot + self.psidot * math.cos(self.theta)

    def rotation(self, t) -> np.ndarray:
        """R_g(t): K_g -> κ, shape t.shape + (3, 3)."""
        t = np.asarray(t, dtype=float)
        return rot3(self.psi0 + self.psidot * t) @ rot1(self.theta) @ rot3(self.phi0 + self.phidot * t)

    def angular_velocity(self, t) -> np.ndarray:
        """ω_{g,g}(t) = ψ̇ (sin θ sin φ, sin θ cos φ, cos θ) + φ̇ e3 in K_g (eqs omegag, osg)."""
        t = np.asarray(t, dtype=float)
        phi = self.phi0 + self.phidot * t
        s, c = math.sin(self.theta), math.cos(self.theta)
        return np.stack(
            [self.psidot * s * np.sin(phi), self.psidot * s * np.cos(phi), self.psidot * c + self.phidot + 0.0 * phi],
            -1,
        )
