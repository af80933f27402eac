"""The inversion's likelihoods in process against the studies engine (docs/observations.md,
"Parallel evaluation"): seconds per likelihood and per chain step, and their ratio, for a cheap
problem (Mercury's C/MR² from its two measurements: a table read per evaluation) and an expensive
one (C/MR² from the 88-day libration and the obliquity: the forced librations and the Cassini
state per evaluation), in this process and on a local cluster of ``--workers`` processes -- all
measured in the same run.  The chains are checked equal (same seed).

Run: python tests/benchmarks/invert.py [--steps 20] [--workers 2]
"""

from __future__ import annotations

import argparse
import time

FREE = {"bulk.polar_moment": "uniform:0.3:0.4"}
CHEAP = ["polar_moment_margot2012", "polar_moment_genova2019"]
EXPENSIVE = ["libration_88d_margot2012", "obliquity_margot2012"]


def main(argv=None) -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args(argv)
    import numpy as np

    from freqlib.catalogue.observations import load_observations
    from freqlib.inference.invert import Problem, invert
    from freqlib.studies.engine import connect

    obs = load_observations("mercury")
    t0 = time.perf_counter()
    with connect(workers=args.workers) as client:
        start = time.perf_counter() - t0
        print(f"local cluster of {args.workers}: started in {start:.2f} s")
        for label, names in (("cheap", CHEAP), ("expensive", EXPENSIVE)):
            sel = obs.select(names)
            pb = Problem("mercury", sel, FREE)
            x = pb.to_x(pb.table_values)
            pb.log_prob(x)
            n = 20
            t = time.perf_counter()
            for _ in range(n):
                pb.log_prob(x)
            one = (time.perf_counter() - t) / n
            t = time.perf_counter()
            here = invert("mercury", sel, FREE, steps=args.steps, predictive_draws=0)
            t_here = time.perf_counter() - t
            t = time.perf_counter()
            there = invert(
                "mercury", sel, FREE, steps=args.steps, predictive_draws=0, scheduler=client.scheduler.address
            )
            t_there = time.perf_counter() - t
            same = np.array_equal(here.samples, there.samples)
            print(
                f"{label:9s}: {one * 1e3:8.1f} ms per likelihood; {args.steps} steps x {here.walkers} walkers: "
                f"in process {t_here:7.2f} s, on {args.workers} workers {t_there:7.2f} s "
                f"(ratio {t_here / t_there:.2f}); same chain: {same}"
            )


if __name__ == "__main__":
    main()
