"""Plotting.  matplotlib is imported here, lazily -- never by ``import freqlib``.

Each function ``*_plot(result, ax=None)`` takes a result object and optional axes and returns
its axes (``axes[0].figure.savefig(...)``).  Without axes a :class:`matplotlib.figure.Figure`
is created directly (no pyplot, no GUI backend).
"""

from __future__ import annotations

import numpy as np

from freqlib.foundation.errors import ParameterError, check_type, show, type_name
from freqlib.plotting.labels import (
    parameter_label,
    ratio_unit,
    readable_ticks,
    subject,
    vertical_labels,
    with_unit,
)
from freqlib.plotting.labels import title as title_of


def _new_axes(nrows: int):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 2.8 * nrows), layout="constrained")
    axes = fig.subplots(nrows, 1, sharex=True, squeeze=False)[:, 0]
    return fig, list(axes)


def love_plot(curve, ax=None, *, title: str | None = None):
    """Re and Im of k(σ)/k(0) against σ/ω on a log axis (as the seed's Figure Lovefig).

    ``curve`` is a :class:`freqlib.rheology.love.LoveCurve`; ``ax`` two axes or ``None``;
    ``title``: the figure's subject (default the body and rheology of ``curve``).
    """
    from freqlib.rheology.love import LoveCurve

    check_type("curve", curve, LoveCurve, "a LoveCurve (freqlib.love_curve)")
    fig, axes = _new_axes(2) if ax is None else (ax[0].figure, list(ax))
    x = curve.sigma / curve.omega
    r = curve.k / curve.k0.real
    axes[0].semilogx(x, r.real, label=curve.rheology)
    axes[1].semilogx(x, r.imag, label=curve.rheology)
    axes[0].set_ylabel(with_unit("Re k(σ)/k(0)", "1"))
    axes[1].set_ylabel(with_unit("Im k(σ)/k(0)", "1"))
    axes[1].set_xlabel(with_unit("σ/ω", "1"))
    axes[0].set_title(title_of(title or subject(curve.body, curve.rheology), "tidal Love number k(σ)"))
    axes[0].legend()
    return axes


def sweep_plot(result, ax=None, *, unit: str | None = None, title: str | None = None):
    """x_la and x_dw (FLL and NDFW, numeric and closed form) against the swept parameter.

    ``unit``: of the parameter (default the known unit of a body-level name, see
    :data:`freqlib.plotting.labels.PARAMETER_UNITS`); ``title``: the figure's subject (default the
    body and rheology of the sweep).
    """
    from freqlib.freemodes.sweep import SweepResult

    check_type("result", result, SweepResult, "a SweepResult (freqlib.sweep_modes)")
    fig, axes = _new_axes(1) if ax is None else (ax.figure, [ax])
    a = axes[0]
    for name, style, label in (
        ("free_libration_in_latitude", "-", "FLL x_la"),
        ("nearly_diurnal_free_wobble", "--", "NDFW x_dw"),
    ):
        if name in result.numeric:
            a.plot(result.values, result.x(name), style, label=f"{label} (model)")
            a.plot(result.values, result.x(name, formula=True), ":", label=f"{label} (eq charpf)")
    if result.values.min() > 0 and result.values.max() / result.values.min() > 10:
        a.set_xscale("log")
    a.set_xlabel(parameter_label(result.param, unit))
    a.set_ylabel(with_unit("x = σ/ω − 1", "1"))
    a.set_title(title_of(title or subject(result.body, result.rheology), f"diurnal free modes against {result.param}"))
    a.legend(fontsize=8)
    readable_ticks(a)
    return axes


def bode_plot(
    result, ax=None, *, output=None, input=None, modes=None, parametric_orders=(1, 2, 3), title: str | None = None
):
    """Bode plot of a :class:`freqlib.linear.response.FrequencyResponse`: magnitude and phase against χ/ω.

    Every (output, input) pair is drawn unless ``output``/``input`` select one.  ``modes`` (a
    :class:`freqlib.freemodes.modes.Modes`) marks the rotational eigenfrequencies (solid grey lines) and,
    as a second layer, the frequencies χ = 2σ0/j, j in ``parametric_orders``, where parametric
    resonance can occur (dotted; seed Section "Parametric Resonances").  ``title``: the figure's
    subject (default the body of ``result``).  Returns the axes.
    """
    from freqlib.linear.response import FrequencyResponse

    check_type("result", result, FrequencyResponse, "a FrequencyResponse (freqlib.frequency_response)")
    fig, axes = _new_axes(2) if ax is None else (ax[0].figure, list(ax))
    x = result.chi / result.omega
    pairs = [
        (o, i)
        for o in result.outputs
        for i in result.inputs
        if (output is None or o == output) and (input is None or i == input)
    ]
    coupled = [(o, i) for o, i in pairs if np.any(np.abs(result.pair(o, i)) > 0)]  # |G| = 0: nothing on a log axis
    if pairs and not coupled:
        raise ParameterError(
            f"nothing to draw: {', '.join(f'{o} / {i}' for o, i in pairs)} is zero at every frequency (no coupling)"
        )
    pairs = coupled
    for o, i in pairs:
        g = result.pair(o, i)
        unit = ratio_unit(o, i)
        axes[0].loglog(x, np.abs(g), label=f"{o} / {i} [{unit}]{' (rigid)' if result.rigid else ''}")
        axes[1].semilogx(x, np.degrees(np.unwrap(np.angle(g))))
    if modes is not None:
        marks = []
        for m in modes.rotational:
            f = abs(m.frequency) / result.omega
            if f > 0:
                for a in axes:
                    a.axvline(f, color="0.5", lw=0.8)
                marks.append((f, m.name.replace("_", " ")))
                for j in parametric_orders:
                    for a in axes:
                        a.axvline(2 * f / j, color="tab:purple", lw=0.6, ls=":")
        axes[0].set_xlim(x.min(), x.max())  # the labels are placed in the final limits
        vertical_labels(axes[0], [f for f, _ in marks], [t for _, t in marks])
    units = {ratio_unit(o, i) for o, i in pairs}
    axes[0].set_ylabel(with_unit("|G(iχ)|", units.pop() if len(units) == 1 else "SI, per legend"))
    axes[1].set_ylabel(with_unit("phase", "deg"))
    axes[1].set_xlabel(with_unit("χ/ω", "1"))
    name = title or subject(result.body, None if result.rigid else "")
    axes[0].set_title(
        title_of(name, "frequency response" + (f" {pairs[0][0]} / {pairs[0][1]}" if len(pairs) == 1 else ""))
    )
    axes[0].legend(fontsize=7)
    return axes


def cassini_plot(
    results, param: str | None = None, ax=None, *, label: str = "", unit: str | None = None, title: str | None = None
):
    """The Cassini offsets (Figure Mercury).

    ``results``: a :class:`freqlib.cassini.offsets.CassiniResult`, or the
    :class:`~freqlib.cassini.offsets.OffsetsSweep` of :func:`freqlib.cassini.offsets.offsets_sweep`
    (or its pairs ``[(value, result), ...]``).  Left: the mean spin of the mantle projected on the
    orbital plane (arcmin; resonant bodies), with the rigid Cassini state; right (sweeps): δ_m1
    and δ_m2 (arcsec) against the parameter, ``unit`` its unit (default the known unit of a
    body-level name).  ``ax``: two axes or ``None``; ``title``: the figure's subject (default the body).
    """
    from freqlib.cassini.offsets import CassiniResult, OffsetsSweep

    if not isinstance(results, (CassiniResult, OffsetsSweep)) and not (
        isinstance(results, list)
        and results
        and all(isinstance(r, tuple) and len(r) == 2 and isinstance(r[1], CassiniResult) for r in results)
    ):
        raise ParameterError(
            "results must be a CassiniResult, an OffsetsSweep or its (value, result) pairs, "
            f"got {type_name(results)} {show(results)}"
        )
    from matplotlib.figure import Figure

    from freqlib.cassini.offsets import CassiniResult, orbit_plane_projection

    sweep = not isinstance(results, CassiniResult)
    pairs: list = list(results) if sweep else [(None, results)]  # type: ignore[arg-type]
    if ax is None:
        fig = Figure(figsize=(11, 4.6) if sweep else (5.5, 4.6), layout="constrained")
        axes = list(fig.subplots(1, 2 if sweep else 1, squeeze=False).ravel())
    else:
        axes = list(np.atleast_1d(ax))
        fig = axes[0].figure
    am, asec = np.degrees(1) * 60, np.degrees(1) * 3600
    g0 = pairs[0][1].guiding
    name = title or subject(g0.body)
    a = axes[0]
    if g0.resonant:
        pts = np.array([orbit_plane_projection(r.guiding, r.direct) for _, r in pairs]) * am
        rig = np.array(orbit_plane_projection(g0)) * am
        a.plot(pts[:, 0], pts[:, 1], "-" if sweep else "o", label=label or "mean spin of the mantle")
        a.plot(*pts[0], "k.", ms=6)
        a.plot(*rig, "o", color="red", ms=8, label="rigid Cassini state")
        a.set_xlabel(with_unit("e1", "arcmin"))
        a.set_ylabel(with_unit("e2", "arcmin"))
        a.set_title("mean spin on the orbital plane" if sweep else title_of(name, "mean spin on the orbital plane"))
    else:
        d = np.array([[r.direct.delta_m1, r.direct.delta_m2] for _, r in pairs]) * asec
        a.plot(d[:, 0], d[:, 1], "-" if sweep else "o", label=label or "δ_m")
        a.plot(0, 0, "o", color="red", label="rigid Cassini state")
        a.set_xlabel(with_unit("δ_m1", "arcsec"))
        a.set_ylabel(with_unit("δ_m2", "arcsec"))
        a.set_title("mantle offset in K_pr" if sweep else title_of(name, "mantle offset in K_pr"))
    a.legend(fontsize=8)
    readable_ticks(a)
    if sweep and len(axes) > 1:
        v = np.array([p for p, _ in pairs])
        b = axes[1]
        b.plot(v, [r.direct.delta_m1 * asec for _, r in pairs], "--", color="C3", label=f"δ_m1 {label}".strip())
        b.plot(v, [r.direct.delta_m2 * asec for _, r in pairs], "-", color="C0", label=f"δ_m2 {label}".strip())
        if v.min() > 0 and v.max() / v.min() > 10:
            b.set_xscale("log")
        b.set_xlabel(parameter_label(param or "parameter", unit))
        b.set_ylabel(with_unit("offset", "arcsec"))
        b.set_title(f"mantle offset against {param or 'the parameter'}")
        b.legend(fontsize=8)
        readable_ticks(b)
        fig.suptitle(f"{name}: Cassini state along a sweep of {param or 'a parameter'}")
    return axes
