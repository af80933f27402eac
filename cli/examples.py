"""The examples printed at the end of every command's ``--help`` (``Examples:``), each a command a
new user can paste: tests/hardening/test_help_examples.py runs every one and checks it exits 0.
A new command adds its lines here (the test fails for a command without one)."""

from __future__ import annotations

EXAMPLES: dict[str, tuple[str, ...]] = {
    "bodies": ("freqlib bodies",),
    "show": ("freqlib show moon", "freqlib show mercury --format json"),
    "love": ("freqlib love moon --n 20", "freqlib love earth --rheology rigid --n 5 --format json"),
    "eig": ("freqlib eig moon", "freqlib eig moon --set core.flattening=1e-3", "freqlib eig earth --rigid"),
    "eig-sweep": ("freqlib eig-sweep moon --param core.flattening --from 1e-4 --to 3e-4 --n 4 --plot sweep.png",),
    "bode": ("freqlib bode enceladus --n 60 --plot bode.pdf",),
    "forced": ("freqlib forced moon --min-arcsec 1",),
    "calibrate": ("freqlib calibrate earth --rheology kv --love 0.2803-0.01944j@diurnal",),
    "tables": ("freqlib tables",),
    "info": ("freqlib info",),
    "cassini": (
        "freqlib cassini mercury",
        "freqlib cassini mercury --sweep eta_c_over_omega --from 1e-6 --to 1e-4 --n 3 --plot cassini.svg",
    ),
    "integrate": ("freqlib integrate moon --years 0.05 --true-anomaly series --output run.csv",),
    "crosscheck": ("freqlib crosscheck enceladus --only orbit --years 0.5",),
    "parametric": (
        "freqlib parametric enceladus",
        "freqlib parametric enceladus --map --n 4 3 --eps-range 0 0.3 --states longitude --plot map.png",
    ),
    "compare": ("freqlib compare enceladus",),
    "compare-librations": ("freqlib compare-librations moon --step-days 2",),
    "sensitivities": ("freqlib sensitivities enceladus --param core.f0",),
    "study": (
        "freqlib study moon --vary core.flattening=lin:1e-4:3e-4:3 --quantity modes.wobble.period_years --workers 0",
    ),
    "invert": (
        "freqlib invert mercury --free bulk.polar_moment=uniform:0.2:0.5 --only polar_moment_margot2012 --steps 60",
    ),
}


def epilog(name: str) -> str | None:
    """The ``Examples:`` block of command ``name`` (``\\b``: click keeps the lines as they are)."""
    lines = EXAMPLES.get(name)
    return None if not lines else "\b\nExamples:\n" + "\n".join(f"  {line}" for line in lines)
