"""Plots of a time-domain run (matplotlib imported here only).

:func:`run_plot`: the librations α_m1..3 (arcsec) against time and the path of the normalised
angular velocities (ω_1, ω_2)/|ω| (×1e-4) of the mantle and of the whole body in the mantle frame
(the seed's Figure omegaxybf)."""

from __future__ import annotations

import numpy as np

from freqlib.foundation.constants import ARCSEC, YEAR


def omega_path(run, which: str = "mm") -> np.ndarray:
    """(ω_1, ω_2)/|ω| in K_m of ``omega_mm`` (mantle) or ``omega_Tm`` (Tisserand frame of the body)."""
    c = run.columns
    w = np.column_stack([c[f"omega_{which}{i}"] for i in (1, 2, 3)])
    return w[:, :2] / np.linalg.norm(w, axis=1)[:, None]


def run_plot(run, ax=None, *, title: str | None = None):
    """The librations and the path of (ω1, ω2)/|ω| (module docstring); ``ax``: two axes or None;
    ``title``: the figure's subject (default the body and rheology of the run).  Returns the two axes."""
    from freqlib.foundation.errors import check_type
    from freqlib.timedomain.run import TimeDomainRun

    check_type("run", run, TimeDomainRun, "a TimeDomainRun (freqlib.integrate)")
    from matplotlib.figure import Figure

    from freqlib.plotting.labels import subject, with_unit

    if ax is None:
        a, b = Figure(figsize=(10, 4.5), layout="constrained").subplots(1, 2)
    else:
        a, b = ax
    years = run.t / YEAR
    for i in (1, 2, 3):
        a.plot(years, run.columns[f"alpha_m{i}"] / ARCSEC, lw=0.8, label=f"α_m{i}")
    a.set_xlabel(with_unit("t", "yr"))
    a.set_ylabel(with_unit("α_m", "arcsec"))
    a.legend(fontsize=8)
    a.set_title("librations about the guiding motion")
    for which, col, lab in (("mm", "tab:blue", "ω_m"), ("Tm", "tab:red", "ω_T")):
        p = omega_path(run, which) * 1e4
        b.plot(p[:, 0], p[:, 1], color=col, lw=0.5, label=lab)
    b.set_aspect("equal", adjustable="datalim")
    b.set_xlabel(with_unit("ω_1/|ω|", "10⁻⁴"))
    b.set_ylabel(with_unit("ω_2/|ω|", "10⁻⁴"))
    b.legend(fontsize=8)
    b.set_title("path in the mantle frame")
    system = run.system
    rheology = None if system.rheology is None else (system.exact_rheology or system.rheology).name
    a.figure.suptitle(f"{title or subject(system.body.name, rheology)}: time-domain run, {run.t[-1] / YEAR:.4g} yr")
    return [a, b]
