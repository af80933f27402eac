"""What drives a time-domain run: the point masses' orbits and the guiding motion.

* :func:`table_forcing` -- the body's own ``[orbit]`` (the setting of freqlib's frequency domain):
  for an s:2 resonant body one point mass in its Cassini state (eqs psiOmega, chi: ψ_g = Ω_p + π in
  state 2, Ω_p otherwise; the resonance s M_p = 2(φ_g - ω_p); t = 0 at a pericentre passage,
  ω_p(0) from the table, as in :func:`freqlib.orbital_forcing`), the node regressing at ψ̇_g and the
  pericentre advancing at the table's rate, n = (2/s)(φ̇_g - ω̇_p), φ̇_g = ω - ψ̇_g cos θ_g; for
  non-resonant point masses Kepler's third law and fixed orbits; no orbit: uniform rotation.
* :func:`ephemeris_forcing` -- the table's ``[ephemeris]`` (the Moon: the Earth and the Sun, seed
  Section integration), with the guiding motion of Cassini state 2 on the Earth's orbit.
* :func:`circular_equatorial` -- a copy of a body whose single point mass is on a circular orbit in
  its equator, synchronous: an exact equilibrium of the nonlinear equations (the free-mode
  cross-check).

Angles in rad, times in s, rates in rad/s.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from freqlib.bodies.records import Body, Orbit, PointMass
from freqlib.catalogue.tomlvalues import TomlReader
from freqlib.foundation.errors import BodyFileError, ParameterError, show
from freqlib.tides.coefficients import guiding_obliquity, precession_rate
from freqlib.timedomain.orbits import GuidingRotation, KeplerOrbit


@dataclass(frozen=True)
class Forcing:
    """Point masses, guiding motion and an optional synthetic tide of a run.

    ``tidal_input(t)`` (t in s, any shape) returns an extra tidal matrix δJ_g (s^-2, shape
    t.shape + (3, 3), symmetric) in the guiding frame, added to the point masses' J (eq Fk);
    ``exact_kepler=False`` uses the seed's series eq true.an for the true anomaly.
    """

    orbits: tuple[KeplerOrbit, ...]
    guiding: GuidingRotation
    label: str = ""
    exact_kepler: bool = True
    tidal_input: Callable | None = None

    def with_tidal_input(self, f: Callable | None) -> Forcing:
        return replace(self, tidal_input=f)


def free_rotation(omega: float) -> GuidingRotation:
    return GuidingRotation(psi0=0.0, psidot=0.0, theta=0.0, phi0=0.0, phidot=omega)


def table_forcing(body: Body) -> Forcing:
    """The forcing of the body's own ``[orbit]`` (module docstring)."""
    orbit = body.orbit
    if orbit is None:
        return Forcing((), free_rotation(body.omega), "free body")
    theta = guiding_obliquity(body)
    assert theta is not None  # a body with an orbit has an obliquity
    psidot = precession_rate(body) or 0.0
    phidot = body.omega - psidot * math.cos(theta)
    if orbit.resonance is not None:
        pm = orbit.point_masses[0]
        s = orbit.resonance
        n = 2.0 / s * (phidot - pm.pericentre_rate)
        if not n > 0:
            raise ParameterError(
                f"body {show(body.name)}: non-positive mean motion {show(n)} from the resonance condition"
            )
        orb = KeplerOrbit(
            pm.name,
            pm.gm,
            pm.semi_major_axis,
            pm.eccentricity,
            pm.inclination,
            node=0.0,
            node_rate=psidot,
            pericentre=pm.pericentre_argument,
            pericentre_rate=pm.pericentre_rate,
            mean_anomaly=0.0,
            mean_motion=n,
        )
        psi0 = math.pi if orbit.cassini_state == 2 else 0.0
        return Forcing(
            (orb,),
            GuidingRotation(psi0, psidot, theta, pm.pericentre_argument, phidot),
            f"{pm.name}: Cassini state {orbit.cassini_state}, {s}:2 resonance",
        )
    orbs = tuple(
        KeplerOrbit(
            pm.name,
            pm.gm,
            pm.semi_major_axis,
            pm.eccentricity,
            pm.inclination,
            0.0,
            0.0,
            pm.pericentre_argument,
            0.0,
            0.0,
            math.sqrt((pm.gm + body.gm) / pm.semi_major_axis**3),
        )
        for pm in orbit.point_masses
    )
    return Forcing(
        orbs,
        GuidingRotation(0.0, psidot, theta, 0.0, phidot),
        "non-resonant point masses (Kepler's third law, fixed orbits)",
    )


def circular_equatorial(body: Body) -> Body:
    """``body`` with one point mass on a circular synchronous orbit in its equator (module docstring)."""
    orbit = body.orbit
    if orbit is None:
        raise ParameterError(f"body {show(body.name)} has no point mass to put on a circular equatorial orbit")
    pm = orbit.point_masses[0]
    circ = PointMass(pm.name, pm.gm, pm.semi_major_axis, 0.0, 0.0, 0.0, 0.0)
    return body.replace(
        orbit=Orbit(point_masses=(circ,), resonance=2, cassini_state=2, obliquity=0.0, precession_rate=0.0)
    )


# --------------------------------------------------------------------------- [ephemeris]
EPHEMERIS_KEYS = {
    "name": None,
    "gm": "gm",
    "semi_major_axis": "length",
    "eccentricity": "1",
    "inclination": "angle",
    "node": "angle",
    "node_rate": "rate",
    "longitude_of_pericentre": "angle",
    "pericentre_rate": "rate",
    "mean_longitude": "angle",
    "mean_longitude_rate": "rate",
    "reversed": None,
    "center": None,
}


def _table_text(body: Body) -> tuple[str, str, bool]:
    from freqlib.catalogue.bodyfile import _resolve

    src = body.source or body.name
    try:
        return _resolve(src)
    except BodyFileError:
        return _resolve(body.name)


def ephemeris_orbits(body: Body) -> tuple[KeplerOrbit, ...]:
    """The point masses of the body table's ``[ephemeris]`` (docs/body-schema.md)."""
    text, label, strict = _table_text(body)
    doc = tomllib.loads(text)
    reader = TomlReader(label, strict=strict)
    eph = reader.table(doc, "ephemeris", required=False)
    if eph is None:
        raise BodyFileError(f"{label}: no [ephemeris] section (the orbits of the tide-raising bodies)")
    reader.check_keys(eph, "ephemeris", {"epoch", "point_mass"})
    pms = eph.get("point_mass")
    if not isinstance(pms, list) or not pms:
        raise reader.fail("ephemeris.point_mass", "give at least one [[ephemeris.point_mass]]")
    out: list[KeplerOrbit] = []
    names: list[str] = []
    for i, pm in enumerate(pms):
        sec = f"ephemeris.point_mass[{i}]"
        reader.check_keys(pm, sec, EPHEMERIS_KEYS)
        q = {k: reader.quantity(pm, sec, k, d) for k, d in EPHEMERIS_KEYS.items() if d is not None}
        name = reader.plain(pm, sec, "name", str, required=True)
        rev = reader.plain(pm, sec, "reversed", bool, default=False)
        center = reader.plain(pm, sec, "center", str, default=None)
        if center is not None and center not in names:
            raise reader.fail(f"{sec}.center", f"must name an earlier point mass (have: {', '.join(names) or 'none'})")
        e = q["eccentricity"]
        if not 0.0 <= e < 1.0:
            raise reader.fail(f"{sec}.eccentricity", f"must be in [0, 1), got {show(e)}")
        omega = q["longitude_of_pericentre"] - q["node"]
        mean = q["mean_longitude"] - q["longitude_of_pericentre"]
        orb = KeplerOrbit(
            name,
            q["gm"],
            q["semi_major_axis"],
            e,
            q["inclination"],
            q["node"],
            q["node_rate"],
            omega + (math.pi if rev else 0.0),
            q["pericentre_rate"] - q["node_rate"],
            mean,
            q["mean_longitude_rate"] - q["pericentre_rate"],
            center=None if center is None else names.index(center),
        )
        out.append(orb)
        names.append(name)
    return tuple(out)


def ephemeris_forcing(body: Body, *, exact_kepler: bool = True) -> Forcing:
    """The ``[ephemeris]`` point masses with the guiding motion of a Cassini state on the first one's
    orbit: ψ_g = Ω_p + π (state 2) or Ω_p, θ_g of the body, φ_g = ω_p + (s/2) M_p (the resonance)."""
    orbits = ephemeris_orbits(body)
    orbit = body.orbit
    if orbit is None or orbit.resonance is None:
        raise ParameterError(f"body {show(body.name)}: the ephemeris forcing needs a spin-orbit resonance in [orbit]")
    first = orbits[0]
    s = orbit.resonance
    theta = guiding_obliquity(body)
    assert theta is not None  # a body with an orbit has an obliquity
    psi0 = first.node + (math.pi if orbit.cassini_state == 2 else 0.0)
    phi0 = first.pericentre + 0.5 * s * first.mean_anomaly
    phidot = first.pericentre_rate + 0.5 * s * first.mean_motion
    return Forcing(
        orbits,
        GuidingRotation(psi0, first.node_rate, theta, phi0, phidot),
        "ephemeris: " + ", ".join(o.name for o in orbits),
        exact_kepler=exact_kepler,
    )


def synthetic_tide(amplitude: np.ndarray, frequency: float) -> Callable:
    """δJ_g(t) = Re(A e^{iχt}) (s^-2), A a complex symmetric 3x3 matrix, χ in rad/s."""
    a = np.asarray(amplitude, dtype=complex)
    if a.shape != (3, 3) or not np.allclose(a, a.T):
        raise ParameterError("a synthetic tide needs a symmetric 3x3 complex amplitude")

    def tide(t):
        t = np.asarray(t, dtype=float)
        return np.real(a * np.exp(1j * frequency * t)[..., None, None])

    return tide
