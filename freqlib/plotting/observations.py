"""Plots of the model against the data (matplotlib imported lazily, as in :mod:`freqlib.plotting.plots`)."""

from __future__ import annotations

import numpy as np

from freqlib.foundation.errors import check_type


def compare_plot(result, ax=None):
    """Each observation (value/observed = 1, error bar σ/observed) beside the model's prediction.

    ``result`` is a :class:`freqlib.inference.compare.CompareResult`; the full model is a cross,
    the closed form a plus; a row the model cannot predict says so.  Returns the axes.
    """
    from freqlib.inference.compare import CompareResult

    check_type("result", result, CompareResult, "a CompareResult (freqlib.compare)")
    from matplotlib.figure import Figure

    rows = result.rows
    if ax is None:
        fig = Figure(figsize=(7.0, 0.45 * len(rows) + 1.4), layout="constrained")
        ax = fig.subplots()
    else:
        fig = ax.figure
    y = np.arange(len(rows))[::-1]
    for yi, r in zip(y, rows):
        scale = abs(r.observed) if r.observed else 1.0
        lo = (r.sigma_minus if r.sigma_minus is not None else r.sigma) / scale
        hi = (r.sigma_plus if r.sigma_plus is not None else r.sigma) / scale
        ax.errorbar([r.observed / scale], [yi], xerr=[[lo], [hi]], fmt="o", color="k", capsize=3)
        if r.predicted is None:
            ax.annotate("no prediction", (1.0, yi), xytext=(8, 0), textcoords="offset points", va="center", fontsize=8)
            continue
        ax.plot([r.predicted / scale], [yi], "x", color="C3", ms=8)
        if r.predicted_formula is not None:
            ax.plot([r.predicted_formula / scale], [yi], "+", color="C0", ms=9)
    ax.set_yticks(y, [f"{r.name} ({r.unit})" for r in rows], fontsize=8)
    ax.set_xlabel("value / observed  (o data ± 1σ, x full model, + closed form)")
    ax.set_title(f"{result.body}: model against data, χ² = {result.chi2:.4g} for {result.dof} values")
    ax.axvline(1.0, color="0.8", lw=0.8, zorder=0)
    return ax


def inversion_plot(result, axes=None):
    """Corner plot of the posterior samples and the posterior predictive against the data.

    ``result``: :class:`freqlib.inference.invert.InversionResult`.  The last row of panels shows,
    for each observation, the data (± 1σ) and the 5-95 % range of the predictions of posterior draws,
    both over the observed value.  Returns ``(fig, axes)``.
    """
    from freqlib.inference.invert import InversionResult

    check_type("result", result, InversionResult, "an InversionResult (freqlib.invert)")
    from matplotlib.figure import Figure

    n = len(result.parameters)
    fig = Figure(figsize=(2.4 * max(n, 2), 2.4 * (n + 1)), layout="constrained")
    gs = fig.add_gridspec(n + 1, max(n, 1))
    grid = np.empty((n + 1, max(n, 1)), dtype=object)
    s = result.samples
    for i in range(n):
        for j in range(i + 1):
            ax = grid[i, j] = fig.add_subplot(gs[i, j])
            if j == i:
                ax.hist(s[:, i], bins=40, color="0.4", histtype="step")
                ax.axvline(result.parameters[i].map, color="C3", lw=0.8)
            else:
                ax.hist2d(s[:, j], s[:, i], bins=40, cmap="Greys")
            if i == n - 1:
                ax.set_xlabel(result.parameters[j].path, fontsize=8)
            if j == 0 and i > 0:
                ax.set_ylabel(result.parameters[i].path, fontsize=8)
    ax = grid[n, 0] = fig.add_subplot(gs[n, :])
    obs = result.observed
    y = np.arange(len(obs))[::-1]
    ratio = result.predictive / obs[:, 0][None, :]
    lo, hi = np.percentile(ratio, [5, 95], axis=0)
    ax.errorbar(np.ones(len(obs)), y, xerr=[obs[:, 1] / abs(obs[:, 0]), obs[:, 2] / abs(obs[:, 0])], fmt="o", color="k")
    ax.hlines(y, lo, hi, color="C3", lw=3, alpha=0.6)
    ax.set_yticks(y, list(result.observations), fontsize=7)
    ax.set_xlabel("value / observed (o data, bar: 5-95 % of predictions)", fontsize=8)
    return fig, grid
