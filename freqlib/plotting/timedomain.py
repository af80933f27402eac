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


def run_plot(run, ax=None):
    """The librations and the path of (ω1, ω2)/|ω| (module docstring); ``ax``: two axes or None.
    Returns the two axes."""
    from freqlib.foundation.errors import check_type
    from freqlib.timedomain.run import TimeDomainRun

    check_type("run", run, TimeDomainRun, "a TimeDomainRun (freqlib.integrate)")
    from matplotlib.figure import Figure

    if ax is None:
        a, b = Figure(figsize=(10, 4.5), layout="constrained").subplots(1, 2)
    else:
        a, b = ax
    years = run.t / YEAR
    for i in (1, 2, 3):
        a.plot(years, run.columns[f"alpha_m{i}"] / ARCSEC, lw=0.8, label=f"α_m{i}")
    a.set_xlabel("t (yr)")
    a.set_ylabel("arcsec")
    a.legend(fontsize=8)
    a.set_title(f"{run.system.body.name}: librations about the guiding motion")
    for which, col, lab in (("mm", "tab:blue", "ω_m"), ("Tm", "tab:red", "ω_T")):
        p = omega_path(run, which) * 1e4
        b.plot(p[:, 0], p[:, 1], color=col, lw=0.5, label=lab)
    b.set_aspect("equal", adjustable="datalim")
    b.set_xlabel("ω_1/|ω| (×1e-4)")
    b.set_ylabel("ω_2/|ω| (×1e-4)")
    b.legend(fontsize=8)
    b.set_title("path in the mantle frame")
    return [a, b]
