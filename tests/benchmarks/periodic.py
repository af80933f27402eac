"""Benchmark: the Moon's periodic response (Hill's method) against the shortest time-domain run that
resolves the same harmonics; Hill-matrix Floquet exponents against the Magnus monodromy per cell.

Targets (issue 15):

1. freqlib.periodic_response of the Moon (Kelvin-Voigt, INPOP19a rheology; all 20 outputs, every
   harmonic above 0.01") in <= 2 s, against >= 10 s for the shortest nonlinear time-domain run
   (Radau IIA, rtol 1e-10) that resolves the same harmonics.  "Resolves" is the crosscheck's rule:
   a harmonic closer than 2/T in frequency to a free mode cannot be told from it in a run of length
   T (freqlib.timedomain.crosscheck), so T >= 2 x 2π / min |χ_h - σ_mode| over the harmonics above
   0.01" and the modes (the 1095.42 d term beside the 1058.5 d libration in longitude sets it).
   The run is timed in full; the harmonics are then fitted as in the crosscheck.
   The harmonic balance carried to orders 2 and 3 in the nonlinear remainder
   (freqlib.timedomain.secondorder) is timed beside it and its amplitudes printed in the same table.
2. Floquet exponents per map cell: hill_floquet (all rotational modes, tol 1e-11 ω) against
   floquet (Magnus, tol 1e-10 ω) on a few cells of the Moon's (χ, ε) c22 map, time per cell and
   ratio printed, with the largest difference of the exponents (units of ω).

Run: python tests/benchmarks/periodic.py [--years Y]   (default: the resolving length)
"""

from __future__ import annotations

import argparse
import math
import time

import freqlib
from freqlib.foundation.constants import DAY, YEAR
from freqlib.parametric.floquet import floquet
from freqlib.parametric.hill import fold, hill_floquet, periodic_response
from freqlib.parametric.system import harmonic_pump


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--years", type=float, default=None)
    args = ap.parse_args()
    moon = freqlib.load_body("moon")
    rh = moon.rheologies["inpop19a"]
    model = freqlib.libration_model(moon, rh)
    spec = freqlib.orbital_forcing(moon)
    periodic_response(model, spec, threshold=1e-3)  # warm-up (imports)
    t0 = time.perf_counter()
    r = periodic_response(model, spec, outputs=model.output_names, min_arcsec=1e-2)
    t_hill = time.perf_counter() - t0
    angles = [t for t in r.terms if t.output.startswith("alpha_m")]
    print(
        f'periodic_response (Moon, {len(model.output_names)} outputs, harmonics >= 0.01"): {t_hill:.2f} s; '
        f"{r.harmonics} harmonics, {r.unknowns} unknowns, error estimate {r.error_estimate:.1e}, "
        f"{len(r.terms)} terms ({len(angles)} of alpha_m)"
    )
    from freqlib.timedomain.secondorder import higher_order_response

    orders = {}
    for order in (1, 2, 3):
        t0 = time.perf_counter()
        orders[order] = higher_order_response(moon, rh, order=order)
        orders[order] = (orders[order], time.perf_counter() - t0)
    h2 = orders[2][0]
    print(
        f'higher orders (alpha_m, harmonics >= 0.001", {h2.harmonics} labels, remainder sampled over '
        f"{h2.span_days / 365.25:.1f} yr, {h2.samples} samples): order 1 {orders[1][1]:.2f} s, order 2 "
        f"{orders[2][1]:.2f} s, order 3 {orders[3][1]:.2f} s; ratio order 2 / periodic_response "
        f"{orders[2][1] / t_hill:.1f}x; remainder after order 2 {h2.residual:.2e}, after order 3 "
        f"{orders[3][0].residual:.2e} of its first-order rms"
    )
    ms = freqlib.modes(model)
    free = [m for m in ms.all if m.frequency > 0]
    gap = min(abs(m.frequency - t.frequency) for m in free for t in angles)
    worst = min(angles, key=lambda t: min(abs(m.frequency - t.frequency) for m in free))
    years = args.years or 2 * 2 * math.pi / gap / YEAR
    print(
        f"shortest resolving run: {years:.1f} yr (the {worst.output} {worst.period_days:.2f} d term, "
        f"{gap:.3e} rad/s from a free mode)"
    )

    from freqlib.timedomain.crosscheck import _run
    from freqlib.timedomain.fitting import fit_harmonics
    from freqlib.timedomain.run import forced_initial_state
    from freqlib.timedomain.system import LibrationSystem

    system = LibrationSystem(moon, rh)
    y0 = forced_initial_state(system, model)
    samples = int(years * YEAR / (2 * DAY)) + 1
    t0 = time.perf_counter()
    t, y, stats = _run(system, y0, years, samples, 1e-10)
    t_td = time.perf_counter() - t0
    out = system.outputs(t, y)
    for o in ("alpha_m3", "alpha_m1", "alpha_m2"):
        basis = [x for x in r.terms if x.output == o and x.periodic_amplitude_arcsec > 1e-3]
        fit = fit_harmonics(t, out[o], [x.frequency for x in basis], extra=[m.eigenvalue for m in free])
        shown = [(x, a) for x, a in zip(basis, fit) if x.periodic_amplitude_arcsec > 1.0]
        for x, a in shown:
            o2 = orders[2][0].term(o, x.period_days, rel=1e-6).amplitude_arcsec
            o3 = orders[3][0].term(o, x.period_days, rel=1e-6).amplitude_arcsec
            print(
                f'  {o} {x.period_days:9.4f} d: periodic {x.periodic_amplitude_arcsec:9.4f}", '
                f'order 2 {o2:9.4f}", order 3 {o3:9.4f}", '
                f'time domain {abs(a) / 4.84813681109536e-06:9.4f}", linear {x.amplitude_arcsec:9.4f}"'
            )
    print(
        f"time domain ({years:.1f} yr, rtol 1e-10): {t_td:.1f} s, {stats.steps} steps; "
        f"ratio time domain / periodic response = {t_td / t_hill:.0f}x (target: <= 2 s against >= 10 s)"
    )

    sigma = ms.representative("libration_in_longitude").frequency
    cells = [(c, e) for c in (0.8, 1.3, 2.2) for e in (0.05, 0.3)]
    th = tm = 0.0
    diff = 0.0
    for c, e in cells:
        pump = harmonic_pump("c22", e, c * sigma)
        t0 = time.perf_counter()
        f = floquet(model, pump, modes=ms)
        tm += time.perf_counter() - t0
        t0 = time.perf_counter()
        h = hill_floquet(model, pump, modes=ms)
        th += time.perf_counter() - t0
        for x in h.exponents:
            zs = [z.exponent for z in f.by_name(x.name) if z.exponent is not None]
            if zs:
                diff = max(diff, min(abs(complex(fold(x.exponent - z, pump.chi, 0.0))) for z in zs) / moon.omega)
    n = len(cells)
    print(
        f"Floquet per cell ({n} cells, c22, chi = 0.8-2.2 sigma_l, eps 0.05-0.3): Magnus {tm / n:.3f} s, "
        f"Hill {th / n:.3f} s, ratio Hill/Magnus {th / tm:.1f}x; largest difference {diff:.1e} omega"
    )


if __name__ == "__main__":
    main()
