"""Titles and axis labels of the figures: who the figure is about, and the unit of every axis.

Every axis label ends with its unit in brackets (``[arcsec]``, ``[yr]``; ``[1]`` for a
dimensionless quantity, the SI convention), every figure's title starts with its *subject*: the
body and its mantle (``Moon, Kelvin-Voigt mantle``).  docs/reliability.md, "Figures".
"""

from __future__ import annotations

from freqlib.linear.assembly import STOKES_INPUTS, TIDAL_INPUTS

DIMENSIONLESS = "1"

#: rheology names as a paper writes them
RHEOLOGY_NAMES = {
    "kelvin_voigt": "Kelvin-Voigt",
    "maxwell": "Maxwell",
    "andrade": "Andrade",
    "burgers": "Burgers",
    "sls": "standard linear solid",
    "rigid": "rigid",
}

#: units of the body-level sweep parameters (freqlib.freemodes.sweep.body_setter) and the damping
#: parameters of the Floquet maps (freqlib.parametric.maps.DAMPING_PARAMETERS)
PARAMETER_UNITS = {
    "f0": DIMENSIONLESS,
    "f_c": DIMENSIONLESS,
    "eta_c_over_omega": DIMENSIONLESS,
    "eta_over_omega": DIMENSIONLESS,
    "core_tilt_deg": "deg",
    "eps": "ω²",
}


def with_unit(label: str, unit: str | None) -> str:
    """``label [unit]`` (``[1]`` for a dimensionless quantity, ``[unit not given]`` for None)."""
    return f"{label} [{unit if unit not in (None, '') else 'unit not given'}]"


def parameter_label(name: str, unit: str | None = None) -> str:
    """The label of a swept parameter: ``unit`` if given, else the known unit of a body-level name."""
    return with_unit(name, unit if unit else PARAMETER_UNITS.get(name))


def rheology_label(name: str | None) -> str:
    """``'Kelvin-Voigt mantle'``, ``'rigid mantle'``... of a rheology's ``name`` (None: rigid)."""
    if name is None or name == "":
        return "rigid mantle"
    return f"{RHEOLOGY_NAMES.get(name, name.replace('_', ' '))} mantle"


def subject(body: str, rheology: str | None = "", *, rigid: bool = False) -> str:
    """``'Moon, Kelvin-Voigt mantle'``: the body (capitalised as a name) and its mantle.
    ``rheology`` ``""`` leaves the mantle out (a result that does not know it); None or ``rigid``
    says "rigid mantle"."""
    name = body[:1].upper() + body[1:] if body and body.islower() else body
    if rigid or rheology is None:
        return f"{name}, rigid mantle"
    return f"{name}, {rheology_label(rheology)}" if rheology else name


def signal_unit(name: str) -> str:
    """The SI unit of a state-space input or output of :func:`freqlib.libration_model`
    (freqlib.linear.model: outputs in rad, rad/s or 1; inputs per SI unit)."""
    if name in TIDAL_INPUTS:
        return "s⁻²"
    if name in STOKES_INPUTS or name.startswith("dB_"):
        return DIMENSIONLESS
    if name.startswith("domega_s"):
        return "rad/s²"
    if name.startswith(("omega_s", "omega_mm")):
        return "rad/s"
    return "rad"  # alpha_m*, alpha_c*, beta_*, alpha_p* (eq ad3)


def ratio_unit(output: str, input: str) -> str:
    """The unit of |output/input| (``1`` when they agree)."""
    o, i = signal_unit(output), signal_unit(input)
    if o == i:
        return DIMENSIONLESS
    if i == DIMENSIONLESS:
        return o
    return f"{o} / ({i})" if o != DIMENSIONLESS else f"1 / ({i})"


def title(subject: str, what: str, *, width: int = 46) -> str:
    """``subject: what`` on one line, or on two when longer than ``width`` characters (a title that
    does not fit the figure is cut by its edge)."""
    one = f"{subject}: {what}"
    return one if len(one) <= width else f"{subject}\n{what}"


SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def power_of_ten(values, unit: str) -> tuple[float, str]:
    """(factor, unit) to draw ``values`` in: ``(1e-7, "10⁻⁷ yr")`` when their size is below 1e-3 or
    above 1e4, so that the factor is in the axis label (a narrow panel has no room for matplotlib's
    offset text beside a long label); ``(1, unit)`` otherwise."""
    import numpy as np

    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    size = float(np.max(np.abs(v))) if v.size else 0.0
    if size == 0.0 or 1e-3 <= size < 1e4:
        return 1.0, unit
    e = int(np.floor(np.log10(size)))
    power = f"10{str(e).translate(SUPERSCRIPT)}"
    return 10.0**e, power if unit in ("", DIMENSIONLESS) else f"{power} {unit}"


def readable_ticks(*axes) -> None:
    """Linear axes with very small or large numbers get a power-of-ten factor (``×10⁻⁴``) instead
    of long tick labels that run into each other (``0.000100 0.000125``)."""
    from matplotlib.ticker import ScalarFormatter

    for ax in axes:
        for name, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            if isinstance(axis.get_major_formatter(), ScalarFormatter):
                ax.ticklabel_format(axis=name, style="sci", scilimits=(-3, 4), useMathText=True)


def vertical_labels(ax, xs, texts, *, color="0.4", fontsize=6, spacing=0.025) -> None:
    """Rotated labels of vertical lines at data x ``xs``, hung from the top of ``ax``.  A label
    goes to the left of its line, or to its right, or one level (a third of the axes) lower,
    whichever first clears the labels already placed (``spacing``: a label's width, axes
    fraction), so that labels of nearby lines do not overlap."""
    placed: list[tuple[float, float, int]] = []  # (left, right, level) in axes fraction
    to_axes = ax.transAxes.inverted()
    for x, text in sorted(zip(xs, texts)):
        u = to_axes.transform(ax.transData.transform((x, 1.0)))[0]
        for level, side in [(k, s) for k in range(3) for s in ("right", "left")]:
            lo, hi = (u - spacing, u) if side == "right" else (u, u + spacing)
            if all(lv != level or hi <= l0 or lo >= r0 for l0, r0, lv in placed):
                break
        placed.append((lo, hi, level))
        ax.annotate(
            text,
            (x, 1.0 - level / 3),
            xycoords=("data", "axes fraction"),
            rotation=90,
            va="top",
            ha=side,
            fontsize=fontsize,
            color=color,
        )
