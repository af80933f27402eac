"""What the offsets model needs to match an observed offset (Section subwith).

The seed: "If we multiply by 2.7 the value of k_c we have used for the Moon ... we will get the
observed value δ_m1 = -0.26''".  :func:`kc_factor_for_delta_m1` finds that factor by a secant
iteration on the direct solution (:func:`freqlib.cassini.offsets.direct_offsets`), k_c ∝ η_c.
"""

from __future__ import annotations

from freqlib.bodies.records import Body
from freqlib.cassini.offsets import direct_offsets
from freqlib.foundation.errors import ParameterError, show
from freqlib.foundation.roots import secant


def kc_factor_for_delta_m1(body: Body, target: float, rheology=None, *, tol: float = 1e-10, maxiter: int = 60) -> float:
    """The factor on the CMB friction k_c (η_c) for which δ_m1 = ``target`` (rad)."""
    if body.core is None:
        raise ParameterError(f"body {body.name!r}: k_c needs a core")
    eta = body.core.eta_c

    def f(k):
        return direct_offsets(body.with_core(eta_c=k * eta), rheology).delta_m1 - target

    return float(
        secant(
            f,
            1.0,
            2.0,
            tol=tol,
            maxiter=maxiter,
            what=f"the k_c factor for delta_m1 = {show(target)} rad ({show(body.name)})",
        )
    )
