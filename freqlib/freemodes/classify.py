"""Classification of the free modes by continuation (the idea of Appendix class).

Every eigenvalue of the linear model is labelled by following it from a limit
where the modes are known:

1. the *reference limit*: a rigid mantle (the body's compliance C(λ) scaled by
   s0 = 1e-6, which leaves the rheological relaxation rates unchanged) and an
   evanescent core (I∘c scaled by s0).  There the blocks and the eigenvectors
   identify each mode: rheological relaxation (δB and internal variables
   dominate), libration in longitude (mantle, axis 3, oscillatory), core
   spin-down (core, axis 3, real), wobble (mantle, polar, |Im λ| << ω), free
   libration in latitude (mantle, polar, near ±iω), nearly diurnal free wobble
   (core, polar, near ±iω);
2. stage 1: the compliance scale goes from s0 to 1 (rigid -> deformable);
3. stage 2: the core moment goes from s0 I∘c to I∘c, everything else fixed --
   the deformation of Appendix class (f∘ -> 0 at fixed y, z), so that labels
   never jump along a sweep of f∘.

Along each stage the eigenvalues are matched step by step (optimal assignment
on their distances); a step is halved while a match is ambiguous between
labels.  The ``trivial`` modes (footnote trivialroot) are the exact zero
eigenvalues of states that enter the equations only through their derivatives
(the core angles, and the mantle's longitude when nothing restores it): they
are deflated exactly, not found numerically.

The continuation is what defines the labels; it is not what usually computes them.
:func:`classify_model` (used by :func:`freqlib.freemodes.modes.modes`) first labels the modes
of the model directly (:func:`direct_labels`): the perturbation argument of Appendix class
says that each mode of the full model lies in the neighbourhood of its leading-order closed
form (the seed's Puiseux eigenvalues, the FLL/NDFW roots of eq charpf classified by the
appendix's own algorithm, the rheology's relaxation rates).  When every eigenvalue is
clearly closer to the predictions of one label than to any prediction of another (the
continuation's own criterion, 3x) and the label counts are those of the reference limit,
the labels are those of the continuation.  Otherwise the continuation runs, on the
homotopy assembled once (:class:`Homotopy`: the two homotopy parameters rescale the
coefficients, no body is rebuilt per step).  ``method="continuation"`` is the original
path (one full assembly per step), kept as the reference of the tests and benchmark.
"""

from __future__ import annotations

import numpy as np

from freqlib.bodies.records import Body
from freqlib.foundation.errors import ParameterError
from freqlib.linear.assembly import (
    Physics,
    assemble,
    layout,
    physics_batch,
    reduce_stack,
    reduce_state,
    system_matrices,
)
from freqlib.linear.descriptor import StateSpaceData, trivial_states

LABELS = (
    "libration_in_longitude",
    "wobble",
    "free_libration_in_latitude",
    "nearly_diurnal_free_wobble",
    "core_spin_down",
    "rheological_relaxation",
    "trivial",
)
S0 = 1e-6


#: a direct label is accepted when its eigenvalue is this many times closer to its own label's
#: predictions than to any other label's (the continuation's criterion for an unambiguous match)
DIRECT_RATIO = 0.3
METHODS = ("fast", "homotopy", "continuation")
#: how many times the closed forms' error the FLL/NDFW must stay clear of each other and of the
#: critical set |y| = |z| along the homotopy for the direct labels to be accepted
CHARPF_SAFETY = 10.0


def linear_sum_assignment(cost: np.ndarray):
    """Optimal assignment ``(rows, cols)`` of a cost matrix: :func:`scipy.optimize.linear_sum_assignment`,
    imported here so that ``import freqlib`` does not pay for scipy.optimize (~0.15 s)."""
    from scipy.optimize import linear_sum_assignment as lsa

    return lsa(np.asarray(cost, dtype=float))


def spectrum(a: np.ndarray, *, condition: bool = False):
    """Eigenvalues and right eigenvectors of A with the structural zero modes deflated exactly.

    Returns ``(lam, vecs, trivial)``: ``vecs[:, k]`` are full-length unit eigenvectors, ``trivial``
    a boolean mask of the deflated zero modes (λ = 0 exactly, eigenvector a unit vector).  With
    ``condition=True`` also the eigenvalue condition numbers ‖x‖‖y‖/|yᴴx| of the deflated
    problem (left eigenvectors y; NaN for the trivial modes, which are exact).
    """
    n = a.shape[0]
    zero = ~np.any(a != 0.0, axis=0)  # trivial_states(a), as a mask
    triv, keep = np.flatnonzero(zero), np.flatnonzero(~zero)
    sub = a[keep][:, keep]
    if condition:
        import scipy.linalg

        lam_k, v_l, v_k = scipy.linalg.eig(sub, left=True, right=True)
        dots = np.abs(np.einsum("ij,ij->j", v_l.conj(), v_k))
        with np.errstate(divide="ignore"):
            cond_k = np.linalg.norm(v_l, axis=0) * np.linalg.norm(v_k, axis=0) / dots
    else:
        lam_k, v_k = np.linalg.eig(sub)
    vecs = np.zeros((n, n), dtype=complex)
    vecs[keep, : keep.size] = v_k
    if triv.size:
        # the deflated rows follow from x_triv' = A[triv, keep] x_keep, i.e. x_triv = (...)/λ
        with np.errstate(divide="ignore", invalid="ignore"):
            rows = a[np.ix_(triv, keep)] @ v_k / lam_k
        vecs[triv, : keep.size] = np.where(np.isfinite(rows), rows, 0.0)
        for j, t in enumerate(triv):
            vecs[t, keep.size + j] = 1.0
    lam = np.concatenate([lam_k, np.zeros(triv.size, dtype=complex)])
    vecs /= np.linalg.norm(vecs, axis=0)
    trivial = np.zeros(n, dtype=bool)
    trivial[keep.size :] = True
    if condition:
        return lam, vecs, trivial, np.concatenate([cond_k, np.full(triv.size, np.nan)])
    return lam, vecs, trivial


def _groups(names: tuple[str, ...]):
    idx = lambda pred: np.array([i for i, n in enumerate(names) if pred(n)], dtype=int)  # noqa: E731
    return {
        "rheology": idx(lambda n: n.startswith("dB_")),
        "mantle_polar": idx(lambda n: n[:8] in ("alpha_m1", "alpha_m2")),
        "mantle_long": idx(lambda n: n[:8] == "alpha_m3"),
        "core_polar": idx(lambda n: n[:8] in ("alpha_c1", "alpha_c2")),
        "core_long": idx(lambda n: n[:8] == "alpha_c3"),
    }


def relaxation_rates(rheology, omega: float, gamma: float, s: float = 1.0) -> np.ndarray:
    """Nondimensional relaxation rates of one deformation component: the poles of C(λ)
    (zeros of γ + J^-1(-iλ)), from the rheology's realisation."""
    r = rheology.realisation().nondimensional(omega)
    stiff = float(r.d) + gamma / omega**2
    a, b, c = np.atleast_2d(r.a), np.asarray(r.bvec), np.asarray(r.c)
    if r.eta > 0:
        m = (
            np.block([[np.array([[-stiff / r.eta]]), -c[None, :] / r.eta], [b[:, None], a]])
            if c.size
            else np.array([[-stiff / r.eta]])
        )
    else:
        m = a - np.outer(b, c) / stiff
    return np.linalg.eigvals(m) if m.size else np.zeros(0, dtype=complex)


def relaxation_rates_of_model(model) -> np.ndarray:
    """:func:`relaxation_rates` read off the model's own descriptor: the block of one deformation
    component (dB_12 and its internal strains), E_b z' = A_b z, reduced exactly (a dashpot on δB:
    E_b^-1 A_b; none: the Schur complement of the algebraic row)."""
    names = model.descriptor.state_names
    idx = [i for i, n in enumerate(names) if n == "dB_12" or n.startswith("dB_12:")]
    if not idx:
        return np.zeros(0, dtype=complex)
    e = model.descriptor.E[np.ix_(idx, idx)]
    a = model.descriptor.A[np.ix_(idx, idx)]
    if e[0, 0] != 0.0:
        m = np.vstack([a[:1] / e[0, 0], a[1:]])
    else:
        m = a[1:, 1:] - np.outer(a[1:, 0], a[0, 1:]) / a[0, 0]
    return np.linalg.eigvals(m) if m.size else np.zeros(0, dtype=complex)


def relaxation_rates_of(p: Physics) -> np.ndarray:
    """:func:`relaxation_rates` from assembled coefficients (compliance scale 1), vectorised over a
    batch (:func:`freqlib.linear.assembly.physics_batch`): shape (..., 1 + nz) or (..., nz)."""
    eta, stiff = np.asarray(p.eta, dtype=float), np.asarray(p.stiff, dtype=float)
    a, b, c = np.asarray(p.ra, dtype=float), np.asarray(p.rb, dtype=float), np.asarray(p.rc, dtype=float)
    nz = len(p.znames)
    if np.all(eta > 0):
        m = np.zeros(eta.shape + (1 + nz, 1 + nz))
        m[..., 0, 0] = -stiff / eta
        if nz:
            m[..., 0, 1:] = -c / eta[..., None]
            m[..., 1:, 0] = b
            m[..., 1:, 1:] = a.reshape(eta.shape + (nz, nz))
    elif np.all(eta == 0):
        if not nz:
            return np.zeros(eta.shape + (0,), dtype=complex)
        m = a.reshape(eta.shape + (nz, nz)) - b[..., :, None] * c[..., None, :] / stiff[..., None, None]
    else:
        raise ParameterError("a batch mixes rheologies with and without a dashpot on δB")
    return np.linalg.eigvals(m)


def reference_labels(lam, x_vectors, trivial, names, rates, s0: float = S0) -> list[str]:
    """Labels at the reference limit (module docstring).

    ``rates`` are the relaxation rates (:func:`relaxation_rates`); each occurs five times (one
    per component of δB) and is matched to the nearest eigenvalues.  A mode whose mantle part is
    below sqrt(s0) of its core part is a core mode (NDFW, spin-down): at the evanescent core the
    mantle does not feel the core, while the core follows the mantle's modes.
    """
    g = _groups(names)
    labels = ["trivial" if t else "" for t in trivial]
    free = [k for k in range(lam.size) if not trivial[k]]
    targets = np.repeat(np.asarray(rates), 5)
    if targets.size:
        cost = np.abs(lam[free][:, None] - targets[None, :])
        rows, _ = linear_sum_assignment(cost)
        for r in rows:
            labels[free[r]] = "rheological_relaxation"
    tol_zero = 1e3 * np.finfo(float).eps * max(1.0, float(np.max(np.abs(lam))))
    thresh = np.sqrt(s0)
    for k in free:
        if labels[k]:
            continue
        w = {key: float(np.sum(np.abs(x_vectors[ix, k]) ** 2)) if ix.size else 0.0 for key, ix in g.items()}
        mantle, corew = w["mantle_polar"] + w["mantle_long"], w["core_polar"] + w["core_long"]
        is_core = mantle < thresh**2 * corew
        l = lam[k]
        if abs(l) <= tol_zero:
            labels[k] = "trivial"
        elif w["mantle_long"] + w["core_long"] > w["mantle_polar"] + w["core_polar"]:
            if is_core:
                labels[k] = "core_spin_down"
            elif abs(l.imag) > tol_zero:
                labels[k] = "libration_in_longitude"
            else:
                labels[k] = "trivial"  # no restoring torque in longitude: free spin
        elif abs(l.imag) < 0.5:
            labels[k] = "wobble"
        else:
            labels[k] = "nearly_diurnal_free_wobble" if is_core else "free_libration_in_latitude"
    return labels


def _reduced(body: Body, rheology, rigid: bool, core: bool, s_def: float, s_core: float) -> StateSpaceData:
    b = (
        body
        if (not core or body.core is None or s_core == 1.0)
        else body.with_core(fraction=body.core.fraction * s_core)
    )
    return assemble(b, rheology, rigid=rigid, core=core, compliance_scale=s_def).reduce()


def _match(prev: np.ndarray, new: np.ndarray) -> np.ndarray:
    """perm with new[perm[i]] the continuation of prev[i] (optimal assignment on |Δλ|)."""
    cost = np.abs(prev[:, None] - new[None, :])
    rows, cols = linear_sum_assignment(cost)
    perm = np.empty(prev.size, dtype=int)
    perm[rows] = cols
    return perm


def _ambiguous(prev, new, perm, labels) -> bool:
    """True if some eigenvalue's match is not clearly closer than a rival of another label."""
    new_labels = np.empty(new.size, dtype=object)
    new_labels[perm] = labels
    for i in range(prev.size):
        d = np.abs(prev[i] - new)
        rivals = d[new_labels != labels[i]]
        if rivals.size and d[perm[i]] > 0.3 * rivals.min():
            return True
    return False


def continue_labels(
    labels: list[str], lam: np.ndarray, evaluate, points, *, midpoint, max_halvings: int = 12, max_steps: int = 600
):
    """Carry ``labels`` of ``lam`` (the eigenvalues at ``points[0]``) to each of ``points``.

    ``evaluate(p)`` returns the (non-trivial) eigenvalues at ``p``; ``midpoint(p, q)`` a point
    between two.  A step whose match is ambiguous between labels is halved (at most
    ``max_halvings`` times in a row, ``max_steps`` evaluations in all).  Returns
    ``(results, ambiguous_at)`` with ``results[k] = (labels, lam)`` at ``points[k]`` and
    ``ambiguous_at`` the first point where a match had to be accepted ambiguous (or None).
    """
    results = [(list(labels), lam)]
    grid = [(p, True) for p in points]
    p_prev, lam_prev, labels = points[0], lam, list(labels)
    i, halvings, steps, ambiguous_at = 1, 0, 0, None
    while i < len(grid):
        p_next, is_target = grid[i]
        lam_next = evaluate(p_next)
        steps += 1
        perm = _match(lam_prev, lam_next)
        if _ambiguous(lam_prev, lam_next, perm, labels):
            if halvings < max_halvings and steps < max_steps:
                grid.insert(i, (midpoint(p_prev, p_next), False))
                halvings += 1
                continue
            ambiguous_at = p_next if ambiguous_at is None else ambiguous_at
        new_labels = [""] * lam_next.size
        for a_i, b_j in enumerate(perm):
            new_labels[b_j] = labels[a_i]
        labels, lam_prev, p_prev = new_labels, lam_next, p_next
        halvings = 0
        if is_target:
            results.append((list(labels), lam_next))
        i += 1
    return results, ambiguous_at


class Homotopy:
    """The model along the homotopy of the classification, assembled once.

    ``reduced(s_def, s_core)`` is the reduced model with the compliance scaled by ``s_def`` and
    the core moment by ``s_core`` (:meth:`freqlib.linear.assembly.Physics.scaled`): the same
    matrix as assembling ``body.with_core(fraction=s_core * fraction)`` with
    ``compliance_scale=s_def``, to rounding, without re-evaluating the body's tables, tides
    and rheology at each step.
    """

    def __init__(self, body: Body, rheology, *, rigid: bool, core: bool):
        self.physics = Physics(body, rheology, rigid=rigid, core=core)
        self.index, self.nx, names, _, _ = layout(self.physics)
        self.state_names = tuple(names)

    def reduced(self, s_def: float, s_core: float) -> StateSpaceData:
        q = self.physics.scaled(compliance_scale=s_def, core_scale=s_core)
        e, a, _ = system_matrices(q, self.index, self.nx, inputs=False)
        return reduce_state(e, a, self.state_names)

    def eigenvalues(self, params, keep: np.ndarray) -> np.ndarray:
        """Eigenvalues (len(params), keep.size) of the reduced models at the points ``params`` (pairs
        (s_def, s_core)), deflated to the states ``keep``: one stacked assembly and eigenproblem."""
        q = physics_batch([self.physics.scaled(compliance_scale=a, core_scale=b) for a, b in params])
        e, a, _ = system_matrices(q, self.index, self.nx, inputs=False)
        a = reduce_stack(e, a, self.state_names)
        return np.linalg.eigvals(a[:, keep[:, None], keep[None, :]])


def _labels_by_continuation(
    reduced, names, body, rheology, *, deformable, has_core, s0, final, homotopy=None, **budget
):
    """Labels and eigenvalues (:func:`spectrum` order of the last point) by the two-stage
    continuation (module docstring); ``reduced(s_def, s_core)`` gives the model along it and
    ``final`` (if not None) the non-trivial eigenvalues at its end, in the order wanted.  With a
    :class:`Homotopy` the eigenvalues of each stage's grid come from one stacked eigenproblem."""
    stages = []
    if deformable:
        stages.append(("compliance", lambda s: (s, s0 if has_core else 1.0)))
    if has_core:
        stages.append(("core", lambda s: (1.0, s)))
    s_start = (s0 if deformable else 1.0, s0 if has_core else 1.0)
    red = reduced(*s_start)
    lam, vecs, triv = spectrum(red.A)
    x = red.recover[:, : red.A.shape[0]] @ vecs
    from freqlib.bodies.derived import gravitational_modulus

    rates = relaxation_rates(rheology, body.omega, gravitational_modulus(body)) if deformable else []
    labels = reference_labels(lam, x, triv, names, rates, s0)
    warnings = []
    # the deflated zero modes are known exactly: they are kept out of the matching
    ntriv = int(np.count_nonzero(triv))
    free = lam.size - ntriv
    labels, lam = labels[:free], lam[:free]
    steps_per_decade = budget.pop("steps_per_decade")
    for k, (stage, params) in enumerate(stages):
        grid = np.logspace(np.log10(s0), 0.0, int(round(-np.log10(s0) * steps_per_decade)) + 1)
        last = k == len(stages) - 1 and final is not None
        known = {}
        if homotopy is not None:
            keep = np.setdiff1d(np.arange(red.A.shape[0]), trivial_states(red.A))
            known = dict(zip(grid, homotopy.eigenvalues([params(x) for x in grid], keep)))

        def evaluate(x, params=params, last=last, known=known):
            if last and x == 1.0:
                return final
            if x in known:
                return known[x]
            return spectrum(reduced(*params(x)).A)[0][:free]

        results, amb = continue_labels(
            labels, lam, evaluate, list(grid), midpoint=lambda a, b: float(np.sqrt(a * b)), **budget
        )
        labels, lam = results[-1]
        if amb is not None:
            warnings.append(
                f"mode classification ambiguous in the {stage} stage from s = {amb:.3g} "
                "(modes strongly mixed; labels are the best match)"
            )
    if not stages and final is not None:
        # nothing to continue (rigid mantle, no core): the reference limit is the model itself
        perm = _match(lam, final)
        new = [""] * free
        for i, j in enumerate(perm):
            new[j] = labels[i]
        labels, lam = new, final
    labels = labels + ["trivial"] * ntriv
    lam = np.concatenate([lam, np.zeros(ntriv, dtype=complex)])
    return labels, lam, warnings


def expected_counts(rates, *, restoring: bool, has_core: bool, free: int) -> dict[str, int] | None:
    """How many non-deflated eigenvalues each label has (those of the reference limit, which the
    continuation keeps): five per relaxation rate, two per oscillatory rotational mode, one
    spin-down; the rest are trivial (free spin).  None if that does not add up to ``free``."""
    counts = {
        "rheological_relaxation": 5 * len(rates),
        "libration_in_longitude": 2 if restoring else 0,
        "wobble": 2,
        "free_libration_in_latitude": 2,
        "nearly_diurnal_free_wobble": 2 if has_core else 0,
        "core_spin_down": 1 if has_core else 0,
    }
    rest = free - sum(counts.values())
    if rest < 0:
        return None
    counts["trivial"] = rest
    return counts


def charpf_tracks(y0, eta_c_over_omega, z, fraction, s0: float = S0):
    """:func:`charpf_roots_along_homotopy` vectorised over bodies (arrays of shape (N,)) on its
    initial grid without refinement: ``(x_dw, x_la, gap, margin, clear)``, ``clear`` False where
    some step needs refining (then call the scalar function for that body)."""
    y0, eta, z, fraction = (np.asarray(v) for v in (y0, eta_c_over_omega, z, fraction))
    grid = np.logspace(np.log10(s0), 0.0, int(round(-np.log10(s0) * 8)) + 1)
    fs = fraction[..., None] * grid
    f0 = fs / (1.0 - fs)
    y = y0[..., None] + 1j * eta[..., None] * (1.0 - fs)
    zz = z[..., None]
    p, q = (f0 + 1) * (y + zz), (f0 + 1) * zz * y
    d = np.sqrt(p * p - 4 * q + 0j)
    r1, r2 = (p + d) / 2, (p - d) / 2
    # the first point: the root nearest y is the NDFW; then each step keeps or swaps the order
    first = np.abs(r1[..., 0] - y[..., 0]) <= np.abs(r2[..., 0] - y[..., 0])
    swap = np.abs(r1[..., 1:] - r1[..., :-1]) + np.abs(r2[..., 1:] - r2[..., :-1]) > np.abs(
        r2[..., 1:] - r1[..., :-1]
    ) + np.abs(r1[..., 1:] - r2[..., :-1])
    parity = np.concatenate([~first[..., None], swap], axis=-1).cumsum(axis=-1) % 2 == 1
    dw, la = np.where(parity, r2, r1), np.where(parity, r1, r2)
    ya = y[..., 0]
    clear = np.abs(dw[..., 0] - ya) <= DIRECT_RATIO * np.abs(la[..., 0] - ya)
    step_ok = (np.abs(dw[..., 1:] - dw[..., :-1]) <= DIRECT_RATIO * np.abs(la[..., 1:] - dw[..., :-1])) & (
        np.abs(la[..., 1:] - la[..., :-1]) <= DIRECT_RATIO * np.abs(dw[..., 1:] - la[..., :-1])
    )
    clear = clear & np.all(step_ok, axis=-1)
    gap = np.min(np.abs(r1 - r2), axis=-1)
    margin = np.min(np.abs(np.abs(y) - np.abs(zz)), axis=-1)
    return dw[..., -1], la[..., -1], gap, margin, clear


def charpf_roots_along_homotopy(y0: complex, eta_c_over_omega: float, z: complex, fraction: float, s0: float = S0):
    """(x_dw, x_la, gap, margin): the roots of eq charpf followed along the core stage of the
    homotopy, the smallest distance between them and the smallest ||y| - |z|| along the way (the
    appendix's critical set); None where two roots pass too close to be told apart.

    The continuation scales I∘c by s at fixed I∘ (:class:`Homotopy`), so along it f∘ = s f/(1 - s f)
    and y = f_c + i (η_c/ω)(1 - s f) (eq charpf, I∘m/I∘ = 1 - s f) while z stays.  The appendix's
    algorithm (:func:`~freqlib.freemodes.closedforms.classify_charpf_roots`) continues at fixed y;
    the two agree unless the path crosses |y| = |z| (bodies with f∘ ≳ 1 and f_c ≲ |z|), where only
    this one predicts the continuation's labels.  ``y0`` is f_c; steps of 8 per decade, halved
    while a match is not 3x clearer than the swap (at most 10 times), as the continuation does.
    """
    import cmath

    def roots(s):
        fs = s * fraction
        f0, y = fs / (1.0 - fs), y0 + 1j * eta_c_over_omega * (1.0 - fs)
        p, q = (f0 + 1) * (y + z), (f0 + 1) * z * y
        d = cmath.sqrt(p * p - 4 * q)
        return (p + d) / 2, (p - d) / 2, y

    grid = list(np.logspace(np.log10(s0), 0.0, int(round(-np.log10(s0) * 8)) + 1))
    r1, r2, y = roots(grid[0])
    dw, la = (r1, r2) if abs(r1 - y) <= abs(r2 - y) else (r2, r1)
    if not abs(dw - y) <= DIRECT_RATIO * abs(la - y):
        return None
    prev, i, halvings = grid[0], 1, 0
    gap, margin = abs(dw - la), abs(abs(y) - abs(z))
    while i < len(grid):
        r1, r2, y = roots(grid[i])
        gap, margin = min(gap, abs(r1 - r2)), min(margin, abs(abs(y) - abs(z)))
        a, b = (r1, r2) if abs(r1 - dw) + abs(r2 - la) <= abs(r2 - dw) + abs(r1 - la) else (r2, r1)
        if abs(a - dw) > DIRECT_RATIO * abs(b - dw) or abs(b - la) > DIRECT_RATIO * abs(a - la):
            if halvings >= 10:
                return None
            grid.insert(i, float(np.sqrt(prev * grid[i])))
            halvings += 1
            continue
        dw, la, prev, i, halvings = a, b, grid[i], i + 1, 0
    return dw, la, gap, margin


def direct_labels(
    lam,
    trivial,
    closed,
    rates,
    body: Body,
    *,
    has_core: bool,
    s0: float = S0,
    ratio: float = DIRECT_RATIO,
    tracked=None,
):
    """Labels of the eigenvalues ``lam`` (nondimensional, any order; ``trivial`` the deflated
    zeros) from the neighbourhoods of their closed forms, or None where that is ambiguous.

    Predictions (nondimensional): each closed form of :mod:`freqlib.freemodes.closedforms` and
    its conjugate -- for the FLL and the NDFW the roots of eq charpf followed along the
    continuation's own path (:func:`charpf_roots_along_homotopy`) --, the relaxation rates (five
    each), 0 for the free-spin trivial modes.  Each
    eigenvalue takes the label of its nearest prediction; accepted only if (a) it is ``ratio``
    times closer to that label's nearest prediction than to any prediction of another label and
    (b) every label has the count of the reference limit (:func:`expected_counts`) and (c) with
    a core, the FLL and the NDFW never come, along the path, within ``CHARPF_SAFETY`` times the
    closed forms' own error (the largest distance of an FLL/NDFW eigenvalue to its prediction) of
    each other or of the critical set |y| = |z|: there the leading-order roots of eq charpf
    cannot say which way the numeric ones pass.  ``tracked``: the result of
    :func:`charpf_roots_along_homotopy` when the caller has it (a batch).
    """
    omega = body.omega
    lam = np.asarray(lam, dtype=complex)
    free = np.flatnonzero(~np.asarray(trivial))
    restoring = closed.libration_in_longitude is not None
    counts = expected_counts(rates, restoring=restoring, has_core=has_core, free=free.size)
    if counts is None:
        return None
    values, names = [], []

    def add(value, name, pair=True):
        if value is None:
            return
        v = complex(value) / omega
        values.extend([v, v.conjugate()] if pair else [v])
        names.extend([name, name] if pair else [name])

    add(closed.libration_in_longitude, "libration_in_longitude")
    add(closed.wobble, "wobble")
    if has_core:
        if tracked is None:
            core = body.core
            assert core is not None  # has_core
            tracks = charpf_tracks(core.flattening, core.eta_c / omega, closed.z, core.fraction, s0)
            if tracks[4]:
                tracked = tuple(complex(t) if k < 2 else float(t) for k, t in enumerate(tracks[:4]))
            else:  # some step needs refining
                tracked = charpf_roots_along_homotopy(core.flattening, core.eta_c / omega, closed.z, core.fraction, s0)
        if tracked is None:
            return None
        add(1j * omega * (1 + tracked[1]), "free_libration_in_latitude")
        add(1j * omega * (1 + tracked[0]), "nearly_diurnal_free_wobble")
        add(closed.core_spin_down, "core_spin_down", pair=False)
    else:
        add(closed.free_libration_in_latitude, "free_libration_in_latitude")
    for r in rates:
        values.append(complex(r))
        names.append("rheological_relaxation")
    if counts["trivial"]:
        values.append(0j)
        names.append("trivial")
    if not values or not np.all(np.isfinite(values)):
        return None
    targets, target_names = np.array(values), np.array(names)
    dist = np.abs(lam[free][:, None] - targets[None, :])
    nearest = np.argmin(dist, axis=1)
    got = target_names[nearest]
    own = dist[np.arange(free.size), nearest]
    rival = np.min(np.where(target_names[None, :] != got[:, None], dist, np.inf), axis=1)
    if not np.all(own <= ratio * rival):
        return None
    got_list = got.tolist()
    labels = ["trivial"] * lam.size
    for k, name in zip(free.tolist(), got_list):
        labels[k] = name
    found = {n: 0 for n in counts}
    for name in got_list:
        found[name] = found.get(name, 0) + 1
    if found != counts:
        return None
    if has_core:
        diurnal = (got == "free_libration_in_latitude") | (got == "nearly_diurnal_free_wobble")
        error = float(np.max(own[diurnal]))
        if min(tracked[2], tracked[3]) <= CHARPF_SAFETY * error:
            return None
    return labels


def classify_model(model, lam, trivial, *, closed=None, method: str = "fast", s0: float = S0, **budget):
    """Labels of ``lam`` (the :func:`spectrum` of ``model.reduced.A``, nondimensional, in that
    order; ``trivial`` its deflated zeros) and how they were found.

    Returns ``(labels, warnings, how)`` with ``how`` one of ``"direct"`` (the closed forms'
    neighbourhoods, :func:`direct_labels`), ``"homotopy"`` (continuation on the :class:`Homotopy`),
    ``"continuation"`` (the original path, one assembly per step).  ``method``: ``"fast"``
    (direct, else homotopy), ``"homotopy"`` or ``"continuation"`` (always that).
    """
    if method not in METHODS:
        raise ParameterError(f"unknown classification method {method!r} (valid: {', '.join(METHODS)})")
    body, rheology, rigid, core = model.body, model.rheology, model.rigid, model.core
    has_core = core and body.core is not None
    deformable = not rigid and rheology.name != "rigid"
    budget = {"steps_per_decade": 4, "max_halvings": 12, "max_steps": 600, **budget}
    lam = np.asarray(lam, dtype=complex)
    trivial = np.asarray(trivial, dtype=bool)
    free = int(np.count_nonzero(~trivial))
    if method == "fast":
        from freqlib.freemodes.closedforms import closed_forms

        rates: list | np.ndarray = relaxation_rates_of_model(model) if deformable else []
        if closed is None:
            closed = closed_forms(body, rheology, rigid=rigid, core=core)
        labels = direct_labels(lam, trivial, closed, rates, body, has_core=has_core, s0=s0)
        if labels is not None:
            return labels, [], "direct"
    if method == "continuation":
        reduced = lambda sd, sc: _reduced(body, rheology, rigid, core, sd, sc)  # noqa: E731
        names = _original_names(body, rheology, rigid, core)
        how = "continuation"
    else:
        h = Homotopy(body, rheology, rigid=rigid, core=core)
        reduced, names, how = h.reduced, h.state_names, "homotopy"
        budget["homotopy"] = h
    if not np.all(trivial[free:]) or np.any(trivial[:free]):
        raise ValueError("lam must be in the order of spectrum(): the deflated zeros last")
    labels, _, warnings = _labels_by_continuation(
        reduced,
        names,
        body,
        rheology,
        deformable=deformable,
        has_core=has_core,
        s0=s0,
        final=lam[:free],
        **budget,
    )
    return labels, warnings, how


def classify(
    body: Body,
    rheology,
    *,
    rigid: bool = False,
    core: bool = True,
    method: str = "continuation",
    s0: float = S0,
    steps_per_decade: int = 4,
    max_halvings: int = 12,
    max_steps: int = 600,
):
    """Labels of the eigenvalues of the model, in the order of :func:`spectrum` of its reduced A.

    Returns ``(labels, lam, warnings)``.  At most ``max_steps`` eigenproblems per stage: beyond,
    the remaining matches are accepted as they come and a warning says so.  ``method``:
    ``"continuation"`` (the original path: one assembly per step), ``"homotopy"`` (the same
    continuation on the :class:`Homotopy`) or ``"fast"`` (:func:`classify_model`).
    """
    if method not in METHODS:
        raise ParameterError(f"unknown classification method {method!r} (valid: {', '.join(METHODS)})")
    has_core = core and body.core is not None
    deformable = not rigid and rheology.name != "rigid"
    budget = dict(steps_per_decade=steps_per_decade, max_halvings=max_halvings, max_steps=max_steps)
    if method == "continuation":
        return _labels_by_continuation(
            lambda sd, sc: _reduced(body, rheology, rigid, core, sd, sc),
            _original_names(body, rheology, rigid, core),
            body,
            rheology,
            deformable=deformable,
            has_core=has_core,
            s0=s0,
            final=None,
            **budget,
        )
    from freqlib.linear.model import libration_model

    model = libration_model(body, rheology, rigid=rigid, core=core)
    lam, _, triv = spectrum(model.reduced.A)
    labels, warnings, _ = classify_model(model, lam, triv, method=method, s0=s0, **budget)
    return labels, lam, warnings


def _original_names(body, rheology, rigid, core):
    return assemble(body, rheology, rigid=rigid, core=core).state_names
