"""The Mercury inversion of the bundled data (docs/observations.md, "The Mercury inversion").

C/MR² (``bulk.polar_moment``, uniform 0.3-0.4) and the shell's fraction of the moment
(``core.mantle_fraction``, uniform 0.3-0.6) from the bundled C/MR² of Margot et al. 2012 and
Genova et al. 2019 and Cm/C of Margot et al. 2012 -- the same as

    freqlib invert mercury --free bulk.polar_moment=uniform:0.3:0.4 --free core.mantle_fraction=uniform:0.3:0.6 \\
        --only polar_moment_margot2012 --only polar_moment_genova2019 --only mantle_fraction_margot2012 \\
        --steps 6000 --plot mercury-posterior.png

The figure is the corner plot of the posterior and the posterior predictive against the data.

Run: python docs/figures/invert_mercury.py [--steps 6000] [--out docs/gallery/invert_mercury.png]
"""

from __future__ import annotations

import argparse
import json

FREE = {"bulk.polar_moment": "uniform:0.3:0.4", "core.mantle_fraction": "uniform:0.3:0.6"}
ONLY = ["polar_moment_margot2012", "polar_moment_genova2019", "mantle_fraction_margot2012"]


def inversion(steps: int, seed: int = 0):
    from freqlib.catalogue.observations import load_observations
    from freqlib.inference.invert import invert

    return invert("mercury", load_observations("mercury").select(ONLY), FREE, steps=steps, seed=seed)


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=6000)
    ap.add_argument("--out", default="docs/gallery/invert_mercury.png")
    args = ap.parse_args(argv)
    r = inversion(args.steps)
    from freqlib.plotting.observations import inversion_plot

    fig, _ = inversion_plot(r)
    fig.savefig(args.out, dpi=150)
    print(json.dumps(r.to_dict(), indent=1))
    return r


if __name__ == "__main__":
    main()
