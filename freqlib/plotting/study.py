"""Figures of a parameter study (a Dataset of :func:`freqlib.study`): what fits its shape.

One grid axis: a line per quantity against the axis; two or more: a map of each quantity over
the first two axes (the others at their first value); samples: a histogram of each quantity and,
with two or more quantities, their corner plot (pairwise scatter).  At most ``max_quantities``
quantities are drawn.  Every axis is labelled with its unit (``[1]`` when dimensionless), the
figure titled with the study's body and rheology.  Imports matplotlib (no pyplot: a
:class:`matplotlib.figure.Figure`, as the other plots).
"""

from __future__ import annotations

import json

import numpy as np

from freqlib.plotting.labels import power_of_ten, readable_ticks, subject, title, with_unit


def _label(ds, name: str) -> str:
    return with_unit(name, ds[name].attrs.get("units") or "1")


def _title(ds, what: str) -> str:
    return title(subject(str(ds.attrs.get("body", "")), ds.attrs.get("rheology") or ""), what)


def plot_study(ds, *, max_quantities: int = 4):
    """(figure, axes) of a study (module docstring)."""
    from matplotlib.figure import Figure

    names = json.loads(ds.attrs["quantities"])[:max_quantities]
    grid = [d for d in ds[names[0]].dims if d != "sample"]
    if "sample" not in ds.dims:
        fig = Figure(figsize=(6, 2.6 * len(names) + 0.4), layout="constrained")
        axes = fig.subplots(len(names), 1, squeeze=False)
        for ax, n in zip(axes[:, 0], names):
            da = ds[n]
            if len(grid) == 1:
                ax.plot(ds[grid[0]].values, da.values, "o-", ms=3)
                ax.set_xlabel(_label(ds, grid[0]))
                ax.set_ylabel(_label(ds, n))
                if ds[grid[0]].attrs.get("spacing") == "log":
                    ax.set_xscale("log")
            else:
                da2 = da.isel({d: 0 for d in grid[2:]})
                m = ax.pcolormesh(ds[grid[1]].values, ds[grid[0]].values, da2.transpose(grid[0], grid[1]).values,
                                  shading="auto")  # fmt: skip
                fig.colorbar(m, ax=ax, label=_label(ds, n))
                ax.set_xlabel(_label(ds, grid[1]))
                ax.set_ylabel(_label(ds, grid[0]))
        readable_ticks(*axes.ravel())
        fig.suptitle(_title(ds, f"study over {', '.join(grid)}"), fontsize=10)
        return fig, axes
    k = len(names)
    fig = Figure(figsize=(2.6 * k + 1, 2.6 * k + 1.3), layout="constrained")
    axes = fig.subplots(k, k, squeeze=False)
    data = [np.asarray(ds[n].values, dtype=float).ravel() for n in names]
    ok = np.all([np.isfinite(x) for x in data], axis=0)
    labels = []
    for q, x in enumerate(data):  # a narrow spread about a large value: drawn as the deviation from
        name, unit = names[q], ds[names[q]].attrs.get("units") or "1"  # the median; a power of ten in the label
        c = float(np.median(x[ok])) if ok.any() else 0.0
        if c != 0.0 and np.ptp(x[ok]) < 1e-3 * abs(c):
            data[q], name = x - c, f"{name} − {c:.6g}"
        factor, unit = power_of_ten(data[q][ok], unit)
        data[q] = data[q] / factor
        labels.append(with_unit(name, unit))
    for i in range(k):
        for j in range(k):
            ax = axes[i, j]
            if j > i:
                ax.axis("off")
                continue
            if i == j:
                ax.hist(data[i][ok], bins=40, color="0.4")
                ax.set_yticks([])
            else:
                ax.plot(data[j][ok], data[i][ok], ".", ms=1.5, alpha=0.4)
            ax.tick_params(labelsize=6)
            if i == k - 1:
                ax.tick_params(axis="x", labelrotation=30)
                ax.set_xlabel(labels[j], fontsize=7)
            else:
                ax.tick_params(labelbottom=False)  # inner panels share the bottom row's labels
            if j == 0 and i > 0:
                ax.set_ylabel(labels[i], fontsize=7)
            elif j > 0:
                ax.tick_params(labelleft=False)
    if k == 1:
        axes[0, 0].set_ylabel(with_unit("samples per bin", "1"), fontsize=7)
    fig.suptitle(_title(ds, f"{int(ds.sizes['sample'])} samples"), fontsize=10)
    return fig, axes
