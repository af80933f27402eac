"""Plots of the model against the data (matplotlib imported lazily, as in :mod:`freqlib.plotting.plots`)."""

from __future__ import annotations

import numpy as np

from freqlib.foundation.errors import check_type
from freqlib.plotting.labels import subject, with_unit
from freqlib.plotting.labels import title as title_of


def compare_plot(result, ax=None, *, title: str | None = None):
    """Each observation (value/observed = 1, error bar σ/observed) beside the model's prediction.

    ``result`` is a :class:`freqlib.inference.compare.CompareResult`; the full model is a cross,
    the closed form a plus; a row the model cannot predict says so.  ``title``: the figure's
    subject (default the body and rheology of ``result``).  Returns the axes.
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
        ax.errorbar([r.observed / scale], [yi], xerr=[[lo], [hi]], fmt="o", color="k", capsize=3,
                    label="data ± 1σ" if yi == y[0] else None)  # fmt: skip
        if r.predicted is None:
            ax.annotate("no prediction", (1.0, yi), xytext=(8, 0), textcoords="offset points", va="center", fontsize=8)
            continue
        ax.plot([r.predicted / scale], [yi], "x", color="C3", ms=8, label="full model" if yi == y[0] else None)
        if r.predicted_formula is not None:
            ax.plot(
                [r.predicted_formula / scale], [yi], "+", color="C0", ms=9, label="closed form" if yi == y[0] else None
            )
    ax.set_yticks(y, [f"{r.name} [{r.unit}]" for r in rows], fontsize=8)
    ax.set_xlabel(with_unit("value / observed", "1"))
    ax.set_ylabel("observation")
    ax.legend(fontsize=7, loc="best")
    name = title or subject(result.body, result.rheology)
    ax.set_title(title_of(name, f"model against data, χ² = {result.chi2:.4g} for {result.dof} values"), fontsize=9)
    ax.axvline(1.0, color="0.8", lw=0.8, zorder=0)
    return ax


def inversion_plot(result, axes=None, *, title: str | None = None):
    """Corner plot of the posterior samples and the posterior predictive against the data.

    ``result``: :class:`freqlib.inference.invert.InversionResult`.  The last row of panels shows,
    for each observation, the data (± 1σ) and the 5-95 % range of the predictions of posterior draws,
    both over the observed value.  Inner panels share the tick labels of the outer row and column
    (as corner plots do).  ``title``: the figure's subject (default the body).  Returns ``(fig, axes)``.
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
            if j == i:
                ax.set_yticks([])
            ax.tick_params(labelsize=7)
            if i == n - 1:
                ax.set_xlabel(with_unit(result.parameters[j].path, result.parameters[j].unit), fontsize=8)
            else:
                ax.tick_params(labelbottom=False)
            if j == 0 and i > 0:
                ax.set_ylabel(with_unit(result.parameters[i].path, result.parameters[i].unit), fontsize=8)
            elif j > 0:
                ax.tick_params(labelleft=False)
    ax = grid[n, 0] = fig.add_subplot(gs[n, :])
    obs = result.observed
    y = np.arange(len(obs))[::-1]
    ratio = result.predictive / obs[:, 0][None, :]
    lo, hi = np.percentile(ratio, [5, 95], axis=0)
    ax.errorbar(np.ones(len(obs)), y, xerr=[obs[:, 1] / abs(obs[:, 0]), obs[:, 2] / abs(obs[:, 0])], fmt="o", color="k")
    ax.hlines(y, lo, hi, color="C3", lw=3, alpha=0.6)
    ax.set_yticks(y, list(result.observations), fontsize=7)
    ax.set_xlabel(with_unit("value / observed (o data, bar: 5-95 % of predictions)", "1"), fontsize=8)
    ax.set_ylabel("observation", fontsize=8)
    fig.suptitle(f"{title or subject(_body_name(result.body))}: posterior and posterior predictive", fontsize=10)
    return fig, grid


def _body_name(body: str) -> str:
    """The name of a body given as a bundled name or a path (``tables/moon.toml`` -> ``moon``)."""
    import os

    return os.path.splitext(os.path.basename(body))[0] or body
