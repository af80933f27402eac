"""Plotting of the parametric-resonance maps (freqlib.parametric.maps).  matplotlib imported here only.

:func:`floquet_map_plot` takes a :class:`freqlib.parametric.maps.FloquetMap` and an optional axes and
returns its axes, like the functions of :mod:`freqlib.plotting.plots`.
"""

from __future__ import annotations

import numpy as np

from freqlib.foundation.errors import check_type
from freqlib.plotting.labels import parameter_label, subject, vertical_labels, with_unit
from freqlib.plotting.labels import title as title_of


def floquet_map_plot(result, ax=None, *, lines: bool = True, title: str | None = None):
    """The largest Floquet growth rate over (χ/ω, ε) or (χ/ω, damping) with the lines χ = 2σ0/j.

    Unstable cells (growth above the map's accuracy ``result.tol``, units of ω) are coloured by
    log10(growth/ω); the others are grey; the contour growth = tol is the boundary of the tongues.
    ``lines`` draws χ = 2σ0/j of the rotational modes (dotted), labelled with the mode and j
    (seed Section "Parametric Resonances").  ``title``: the figure's subject (default the body).
    """
    from freqlib.parametric.maps import FloquetMap

    check_type("result", result, FloquetMap, "a FloquetMap (freqlib.floquet_map)")
    from matplotlib.colors import ListedColormap
    from matplotlib.figure import Figure

    if ax is None:
        fig = Figure(figsize=(6.4, 4.4), layout="constrained")
        a = fig.subplots()
    else:
        fig, a = ax.figure, ax
    x, y = result.chi_over_omega, result.y
    g = result.growth_rate / result.omega
    unstable = g > result.tol
    a.pcolormesh(x, y, np.where(unstable, np.nan, 0.0), cmap=ListedColormap(["0.85"]), shading="nearest")
    pos = np.where(unstable, g, np.nan)
    if np.any(np.isfinite(pos)):
        mesh = a.pcolormesh(x, y, np.log10(pos), cmap="viridis", shading="nearest")
        fig.colorbar(mesh, ax=a, label=with_unit("log10(growth rate / ω)", "1"))
        if x.size > 1 and y.size > 1:
            a.contour(x, y, g, levels=[result.tol], colors="k", linewidths=0.6)
    if lines:
        cs = [t["chi_rad_per_s"] / result.omega for t in result.tongues]
        for c in cs:
            a.axvline(c, color="tab:red", lw=0.6, ls=":")
        names = [f"{t['name'].replace('_', ' ')} j={t['j']}" for t in result.tongues]
        vertical_labels(a, cs, names, color="tab:red")
    if result.y_name != "eps" and y.size > 1 and np.all(y > 0) and y.max() / y.min() > 10:
        a.set_yscale("log")
    a.set_xlabel(with_unit("χ/ω", "1"))
    a.set_ylabel(with_unit("ε", "ω²") if result.y_name == "eps" else parameter_label(result.y_name))
    eps = "" if result.eps is None else f", ε = {result.eps:g} ω²"
    name = title or subject(result.body)
    a.set_title(title_of(name, f"{result.pump} pump{eps}, {result.states or 'full model'}"), fontsize=9)
    return a
