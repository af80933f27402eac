"""Redraw every figure of docs/figures/ into docs/gallery/ (the images of docs/gallery.md).

The gallery's PNGs are committed (the site build does not run the scripts, so it stays fast);
the test suite runs every script at a lower resolution (tests/docs/test_scripts.py) and checks
that each script has its image here and its entry in docs/gallery.md (tests/docs/test_site.py).
Regenerate after a change of a script or of the numbers behind it:

    python docs/figures/gallery.py [--only NAME ...]
"""

from __future__ import annotations

import argparse
import importlib.util
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
GALLERY = HERE.parent / "gallery"

#: script -> its arguments for the gallery (resolution between the tests' and the scripts' default)
ARGS = {
    "examples": ["--n", "60"],
    "lovefig": ["--n", "200"],
    "mercury": ["--n", "80"],
    "moonamp": ["--n", "400"],
    "omegaxy": ["--years", "2"],
    "parametric_maps": ["--n", "60", "30"],
    "study_moon": ["--samples", "2000", "--workers", "0"],
    "invert_mercury": ["--steps", "6000"],
    "invert_moon": ["--steps", "5000"],
}


def scripts() -> list[str]:
    """The figure scripts: every module of docs/figures/ but this one."""
    return sorted(p.stem for p in HERE.glob("*.py") if p.stem != "gallery")


def run(name: str) -> Path:
    spec = importlib.util.spec_from_file_location(name, HERE / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    out = GALLERY / f"{name}.png"
    mod.main(["--out", str(out), *ARGS.get(name, [])])
    return out


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--only", nargs="*", default=None)
    a = p.parse_args(argv)
    GALLERY.mkdir(exist_ok=True)
    for name in a.only or scripts():
        t0 = time.perf_counter()
        out = run(name)
        size, seconds = out.stat().st_size / 1024, time.perf_counter() - t0
        print(f"{out.relative_to(HERE.parent.parent)}: {size:.0f} KiB, {seconds:.0f} s")


if __name__ == "__main__":
    main()
