"""Forced response of the linear model: G(iχ) = C (iχ - A)^-1 B + D.

Seed Section forcedlib: "the Fourier coefficient of each angle is written as a
complex rational function of the forcing frequency ... the denominator is always
the characteristic polynomial of the homogeneous system".

:func:`frequency_response` evaluates the reduced state-space model (exact, see
:mod:`freqlib.linear.descriptor`) at forcing frequencies χ (rad/s), for any
subset of the named inputs and outputs, in SI units (output unit per input
unit; docs/conventions.md).  Two methods, chosen automatically and reported:

* ``"modal"``: A = V Λ V^-1, G = (C V) diag(1/(iχ' - λ)) (V^-1 B) + D, O(n) per
  frequency and input-output pair.  The structural zero modes (footnote
  trivialroot) are deflated exactly first -- left in, the nearly defective pair
  they form with the core spin-down costs ~6 digits -- and the rest is
  decomposed block by block on the decoupled blocks of A (polar motion,
  longitude, ...): a single decomposition would leak rounding between uncoupled
  blocks, amplified near a resonance, where the exact response is zero.  It is used where the
  eigenvector condition number κ(V) <= 1e5, and at each frequency its relative error is estimated as
  ε (κ(V) + 10 Σ_k |(CV)_k (V^-1 B)_k / (iχ' - λ_k)| / |G|) (the eigenvectors'
  conditioning and the cancellation between modal terms); frequencies where the
  estimate exceeds 1e-10 are recomputed by the direct method ("modal+direct").
* ``"direct"``: batched LU solves of (iχ' I - A) X = B (numpy; zero modes deflated,
  decoupled blocks solved apart, only the inputs and outputs that reach a block),
  robust for defective or nearly defective A.  (A Hessenberg reduction, as in
  SLICOT's TB05AD, mixes the badly scaled states of a block -- angles, rates,
  deformation -- and lost up to 4 digits on small outputs near the poles here.)  ``"auto"`` takes it
  also for many input-output pairs (more than 16), where it is the cheaper of the two.

χ' = χ/ω is the nondimensional frequency.  The forcing convention is e^{iχt}
(docs/conventions.md): a response y = G u e^{iχt}.
"""

from __future__ import annotations

import csv
import dataclasses
import io
from dataclasses import dataclass, field
from typing import NotRequired, TypedDict

import numpy as np

from freqlib.foundation.errors import ParameterError, show
from freqlib.foundation.results import Result
from freqlib.foundation.threads import with_blas_threads
from freqlib.linear.model import LibrationModel, _input_scale, require_model

#: modal method allowed up to this eigenvector condition number (error ~ κ ε <= 1e-10)
MODAL_CONDITION_LIMIT = 1e5
#: a modal frequency is recomputed directly when its estimated relative error exceeds this
MODAL_ERROR_LIMIT = 1e-10
#: "auto" uses the modal method for at most this many input-output pairs
MODAL_MAX_PAIRS = 16
_CHUNK = 2048


class PairResponse(TypedDict):
    """One (output, input) pair of :meth:`FrequencyResponse.to_dict`."""

    output: str
    input: str
    re: list[float]
    im: list[float]
    magnitude: list[float]
    phase_deg: list[float]
    ratio: NotRequired[list[float]]  #: with a reference (:meth:`FrequencyResponse.compared_to`)


class FrequencyResponseDict(TypedDict):
    body: str
    rigid: bool
    omega_rad_per_s: float
    method: str
    condition: float
    chi_rad_per_s: list[float]
    chi_over_omega: list[float]
    inputs: list[str]
    outputs: list[str]
    responses: list[PairResponse]


@dataclass(frozen=True, eq=False)
class FrequencyResponse(Result):
    """Complex frequency response on a grid (returned by :func:`frequency_response`).

    Attributes
    ----------
    chi : (F,) forcing frequencies (rad/s)
    omega : the body's sidereal rate (rad/s)
    inputs, outputs : names
    response : (n_out, n_in, F) complex, output unit per input unit (SI)
    method : "modal" or "direct"; condition : κ(V) of the modal basis (inf if defective)
    reference_ratio : (n_out, n_in, F) |self| / |reference| of :meth:`compared_to`, or None
    """

    chi: np.ndarray
    omega: float
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    response: np.ndarray = field(repr=False)
    method: str
    condition: float
    body: str = ""
    rigid: bool = False
    reference_ratio: np.ndarray | None = field(default=None, repr=False)

    def __post_init__(self):
        object.__setattr__(self, "chi", np.asarray(self.chi, dtype=float))
        object.__setattr__(self, "omega", float(self.omega))
        object.__setattr__(self, "inputs", tuple(self.inputs))
        object.__setattr__(self, "outputs", tuple(self.outputs))
        object.__setattr__(self, "condition", float(self.condition))

    @property
    def magnitude(self) -> np.ndarray:
        return np.abs(self.response)

    @property
    def phase(self) -> np.ndarray:
        """Phase (rad), unwrapped along the frequency grid in its given order."""
        return np.unwrap(np.angle(self.response), axis=-1)

    def pair(self, output: str, input: str) -> np.ndarray:
        """The complex response of one output to one input, shape (F,)."""
        if output not in self.outputs:
            raise ParameterError(f"unknown output {show(output)} (in this result: {', '.join(self.outputs)})")
        if input not in self.inputs:
            raise ParameterError(f"unknown input {show(input)} (in this result: {', '.join(self.inputs)})")
        return self.response[self.outputs.index(output), self.inputs.index(input)]

    def ratio(self, other: FrequencyResponse) -> np.ndarray:
        """Amplitude ratio |self| / |other| on the same grid and names (e.g. deformable / rigid)."""
        if self.chi.shape != other.chi.shape or not np.array_equal(self.chi, other.chi):
            raise ParameterError("the two responses must share the frequency grid")
        if self.inputs != other.inputs or self.outputs != other.outputs:
            raise ParameterError("the two responses must share inputs and outputs")
        with np.errstate(divide="ignore", invalid="ignore"):
            return self.magnitude / other.magnitude

    def compared_to(self, other: FrequencyResponse) -> FrequencyResponse:
        """This response carrying the amplitude ratio to ``other`` (:meth:`ratio`; in ``to_dict()``
        as each response's ``ratio``)."""
        return dataclasses.replace(self, reference_ratio=self.ratio(other))

    json_type = FrequencyResponseDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)

    def to_dict(self) -> dict:
        d: dict = {
            "body": self.body,
            "rigid": self.rigid,
            "omega_rad_per_s": self.omega,
            "method": self.method,
            "condition": self.condition,
            "chi_rad_per_s": self.chi,
            "chi_over_omega": self.chi / self.omega,
            "inputs": list(self.inputs),
            "outputs": list(self.outputs),
            "responses": [],
        }
        mag, ph = self.magnitude, self.phase
        for i, o in enumerate(self.outputs):
            for j, u in enumerate(self.inputs):
                d["responses"].append(
                    {
                        "output": o,
                        "input": u,
                        "re": self.response[i, j].real,
                        "im": self.response[i, j].imag,
                        "magnitude": mag[i, j],
                        "phase_deg": np.degrees(ph[i, j]),
                    }
                )
                if self.reference_ratio is not None:
                    d["responses"][-1]["ratio"] = self.reference_ratio[i, j]
        return d

    def to_csv(self) -> str:
        """One row per frequency: chi_over_omega, then magnitude and phase_deg of every pair."""
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        pairs = [(i, j) for i in range(len(self.outputs)) for j in range(len(self.inputs))]
        w.writerow(
            ["chi_over_omega"]
            + [f"{self.outputs[i]}/{self.inputs[j]}:{q}" for i, j in pairs for q in ("magnitude", "phase_deg")]
        )
        mag, ph = self.magnitude, np.degrees(self.phase)
        for k, x in enumerate(self.chi / self.omega):
            row = [repr(float(x))]
            for i, j in pairs:
                row += [repr(float(mag[i, j, k])), repr(float(ph[i, j, k]))]
            w.writerow(row)
        return buf.getvalue()


def _check_grid(chi) -> np.ndarray:
    chi = np.atleast_1d(np.asarray(chi, dtype=float))
    if chi.ndim != 1 or chi.size == 0:
        raise ParameterError("chi must be a non-empty 1-D array of forcing frequencies (rad/s)")
    bad = ~np.isfinite(chi) | (chi <= 0)
    if np.any(bad):
        raise ParameterError(f"chi: forcing frequencies must be finite and > 0 (rad/s); got {show(chi[bad][0])}")
    return chi


def coupled_blocks(a: np.ndarray) -> list[np.ndarray]:
    """The index sets of the connected components of the coupling graph of A (a_ij != 0 or a_ji != 0),
    each sorted, ordered by their smallest index."""
    from scipy.sparse.csgraph import connected_components

    link = (a != 0) | (a.T != 0)
    count, label = connected_components(link.astype(int), directed=False)
    blocks = [np.nonzero(label == c)[0] for c in range(count)]
    return sorted(blocks, key=lambda b: b[0])


def _clusters(lam: np.ndarray, rel: float = 1e-6) -> list[np.ndarray]:
    """Groups of eigenvalues closer than ``rel`` (relative): a group's eigenvectors are ill-determined
    but the sum of its modal terms (its invariant subspace) is not."""
    order = list(range(lam.size))
    groups = []
    while order:
        k = order.pop(0)
        g = [k] + [j for j in order if abs(lam[j] - lam[k]) <= rel * max(abs(lam[j]), abs(lam[k]), 1e-300)]
        order = [j for j in order if j not in g]
        groups.append(np.array(g))
    return groups


def modal_basis(a: np.ndarray):
    """The modal data of A: the structural zero modes deflated exactly (states whose column of A
    is zero: the core angles, a freely spinning mantle's longitude), then, per decoupled block of
    the rest, (indices, λ, V, V^-1, clusters, δ, κ, ‖A‖) with δ = ε (1 + ‖A‖ / gap to the other
    clusters) and κ the norm of each cluster's spectral projector.  Returns ``((trivial, keep, blocks), κ)`` with κ
    the largest eigenvector condition number (inf, and no blocks, if a block is defective)."""
    from freqlib.linear.descriptor import trivial_states

    eps = np.finfo(float).eps
    n = a.shape[0]
    triv = trivial_states(a)
    keep = np.setdiff1d(np.arange(n), triv)
    akk = a[np.ix_(keep, keep)]
    blocks, worst = [], 1.0
    for idx in coupled_blocks(akk):
        sub = akk[np.ix_(idx, idx)]
        lam, v = np.linalg.eig(sub)
        cond = np.linalg.cond(v)
        if not np.isfinite(cond) or cond > 1e14:
            return None, np.inf
        groups = _clusters(lam)
        norm = np.linalg.norm(sub, 2)
        vinv = np.linalg.inv(v)
        delta, kappa = [], []
        for grp in groups:
            others = np.setdiff1d(np.arange(lam.size), grp)
            gap = np.min(np.abs(lam[others][:, None] - lam[grp][None, :])) if others.size else np.inf
            delta.append(eps * (1.0 + norm / gap))
            # norm of the cluster's spectral projector (its eigenvalue condition number)
            kappa.append(np.linalg.norm(v[:, grp], 2) * np.linalg.norm(vinv[grp, :], 2))
        blocks.append((keep[idx], lam, v, vinv, groups, np.array(delta), np.array(kappa), norm))
        worst = max(worst, cond)
    return (triv, keep, blocks), worst


def _modal(basis, a, b, c, s):
    """G - D by modes (module docstring), and an estimate of its absolute error.

    With T the deflated states (x_T' = A_TK x_K + B_T u): G = (C_K + C_T A_TK/s) X_K + C_T B_T/s,
    X_K = Σ_k V_k (V^-1 B_K)_k / (s - λ_k).  Each modal sum Σ_k w_k/(s - λ_k) is also evaluated in
    its Markov-corrected form (Σ_k w_k)/s + Σ_k w_k λ_k/(s (s - λ_k)), Σ_k w_k = C B computed
    exactly: above the eigenfrequencies it has no cancellation of the 1/s terms.  The estimate,
    Σ_clusters |cluster term| δ_c, sees rounding and cancellation; at each frequency and pair the form
    with the smaller estimate is kept.  (It cannot see an inaccurate small residue: the caller
    verifies the result on a sparse set of frequencies, see :func:`frequency_response`.)
    """
    triv, keep, blocks = basis
    no, ni = c.shape[0], b.shape[1]
    eps = np.finfo(float).eps
    npair = no * ni
    g1, e1 = np.zeros((npair, s.size), dtype=complex), np.zeros((npair, s.size))
    g2, e2 = np.zeros((npair, s.size), dtype=complex), np.zeros((npair, s.size))
    ct = c[:, triv]
    cta = ct @ a[np.ix_(triv, keep)] if triv.size else np.zeros((no, keep.size))
    for idx, lam, v, vinv, groups, delta, _kappa, _norm in blocks:
        pos = np.searchsorted(keep, idx)
        bk = b[idx, :]
        vb = vinv @ bk  # (nb, ni)
        w1 = ((c[:, idx] @ v)[:, None, :] * vb.T[None]).reshape(npair, -1)
        w2 = ((cta[:, pos] @ v)[:, None, :] * vb.T[None]).reshape(npair, -1)
        if not (np.any(w1) or np.any(w2)):
            continue
        m1 = (c[:, idx] @ bk).reshape(npair)  # Σ_k w1_k, exactly
        m2 = (cta[:, pos] @ bk).reshape(npair)
        for k0 in range(0, s.size, 8 * _CHUNK):
            sl = slice(k0, k0 + 8 * _CHUNK)
            sf = s[sl]
            res = 1.0 / (sf[:, None] - lam[None, :])  # (F, nb)
            inv_s = 1.0 / sf[None, :]
            for grp, dl in zip(groups, delta):
                r = res[:, grp].T
                t = w1[:, grp] @ r + (w2[:, grp] @ r) * inv_s
                u = ((w1[:, grp] * lam[grp]) @ r + ((w2[:, grp] * lam[grp]) @ r) * inv_s) * inv_s
                g1[:, sl] += t
                e1[:, sl] += dl * np.abs(t)
                g2[:, sl] += u
                e2[:, sl] += dl * np.abs(u)
            mk = (m1[:, None] + m2[:, None] * inv_s) * inv_s
            g2[:, sl] += mk
            e2[:, sl] += eps * np.abs(mk)
    use2 = e2 < e1
    g = np.where(use2, g2, g1)
    err = np.where(use2, e2, e1)
    if triv.size:
        direct_t = (ct @ b[triv, :]).reshape(npair, 1) / s[None, :]
        g = g + direct_t
        err = err + eps * np.abs(direct_t)
    return g.reshape(no, ni, s.size), err.reshape(no, ni, s.size)


def _direct(a, b, c, s):
    """C (s I - A)^-1 B by batched LU solves: the structural zero modes deflated exactly (as in
    :func:`_modal`), then block by block of the coupling graph of the rest."""
    from freqlib.linear.descriptor import trivial_states

    triv = trivial_states(a)
    keep = np.setdiff1d(np.arange(a.shape[0]), triv)
    akk = a[np.ix_(keep, keep)]
    ceff_k = c[:, keep]  # C_K, plus C_T A_TK / s below
    cta = c[:, triv] @ a[np.ix_(triv, keep)] if triv.size else None
    no, ni = c.shape[0], b.shape[1]
    blocks = []
    for idx in coupled_blocks(akk):
        bb = b[keep[idx], :]
        cols = np.nonzero(np.any(bb != 0, axis=0))[0]  # inputs that reach this block
        ct_full = cta[:, idx] if cta is not None else np.zeros((no, idx.size))
        rows = np.nonzero(np.any(ceff_k[:, idx] != 0, axis=1) | np.any(ct_full != 0, axis=1))[0]
        if cols.size and rows.size:
            trow = np.nonzero(np.any(ct_full[rows] != 0, axis=1))[0]  # rows of C_T A_TK
            ct = (trow, ct_full[rows[trow]].astype(complex)) if trow.size else None
            blocks.append(
                (akk[np.ix_(idx, idx)], bb[:, cols], rows, cols, ceff_k[np.ix_(rows, idx)].astype(complex), ct)
            )
    static = (c[:, triv] @ b[triv, :]).astype(complex) if triv.size else None
    g = np.zeros((no, ni, s.size), dtype=complex)
    if static is not None:  # C_T B_T / s: only its non-zero pairs
        r0, c0 = np.nonzero(static)
        g[r0, c0, :] = static[r0, c0, None] / s[None, :]
    for ab, bb, rows, cols, cc, ct in blocks:
        nb, nc = ab.shape[0], cols.size
        eye = np.eye(nb)
        for k0 in range(0, s.size, _CHUNK):
            sl = slice(k0, k0 + _CHUNK)
            sf = s[sl]
            f = sf.size
            x = np.linalg.solve(sf[:, None, None] * eye - ab, np.broadcast_to(bb, (f, nb, nc)))
            xt = x.transpose(1, 2, 0).reshape(nb, nc * f)  # one matrix product for all frequencies
            y = (cc @ xt).reshape(rows.size, nc, f)
            if ct is not None:
                y[ct[0]] += (ct[1] @ xt).reshape(-1, nc, f) / sf
            g[rows[:, None], cols[None, :], sl] += y
    return g


def _verify(g, a, b, c, d, s, redo, basis, every: int = 64) -> np.ndarray:
    """A-posteriori check of the modal result against direct solves on a sparse set of frequencies
    (every ``every``-th, and the two nearest to each eigenfrequency); where a check misses
    MODAL_ERROR_LIMIT, the frequencies up to the neighbouring passing checks are marked for redo."""
    f = s.size
    checks = set(range(0, f, every)) | {f - 1}
    im = s.imag
    for _, lam, *_ in basis[2]:
        for l in lam:
            k = int(np.searchsorted(im, abs(l.imag)))
            checks |= {j for j in (k - 1, k) if 0 <= j < f}
    idx = np.array(sorted(j for j in checks if not redo[j]), dtype=int)
    out = np.zeros(f, dtype=bool)
    if idx.size == 0:
        return out
    ref = _direct(a, b, c, s[idx]) + d[:, :, None]
    got = g[:, :, idx] + d[:, :, None]
    scale = np.max(np.abs(ref), axis=2, keepdims=True)
    floor = np.where(scale > 0, 1e-12 * scale, 1.0)
    bad = np.any(np.abs(got - ref) / np.maximum(np.abs(ref), floor) > MODAL_ERROR_LIMIT, axis=(0, 1))
    g[:, :, idx] = ref - d[:, :, None]  # the checked points are exact anyway
    if not np.any(bad):
        return out
    order = np.argsort(im, kind="stable")  # regions in frequency order
    pos = np.empty(f, dtype=int)
    pos[order] = np.arange(f)
    ok = np.sort(pos[idx[~bad]])
    for p in pos[idx[bad]]:
        k = np.searchsorted(ok, p)
        lo = ok[k - 1] if k > 0 else 0
        hi = ok[k] if k < ok.size else f - 1
        out[order[lo : hi + 1]] = True
    return out


@with_blas_threads(lambda model, *_, **__: model.reduced.A.shape[0] if isinstance(model, LibrationModel) else 0)
def frequency_response(
    model: LibrationModel, chi, inputs=None, outputs=None, *, method: str = "auto", _basis=None
) -> FrequencyResponse:
    """Frequency response of ``model`` at forcing frequencies ``chi`` (rad/s).

    Parameters
    ----------
    model : LibrationModel
    chi : array_like, forcing frequencies (rad/s), > 0, any length
    inputs, outputs : names (default: all); see ``model.input_names``, ``model.output_names``
    method : "auto" (default), "modal" or "direct" (module docstring)
    """
    require_model(model)
    chi = _check_grid(chi)
    ii = list(range(len(model.input_names))) if inputs is None else model.input_index(inputs)
    oo = list(range(len(model.output_names))) if outputs is None else model.output_index(outputs)
    if method not in ("auto", "modal", "direct"):
        raise ParameterError(f"method must be 'auto', 'modal' or 'direct', got {show(method)}")
    r = model.reduced
    w = model.omega
    # SI units folded into B, C, D: outputs omega_mm in rad/s, inputs per SI unit
    uscale = np.array([_input_scale(model.input_names[j], w) for j in ii])
    yscale = np.array([w if model.output_names[o].startswith("omega_mm") else 1.0 for o in oo])
    b = r.B[:, ii] * uscale[None, :]
    c = yscale[:, None] * r.C[oo, :]
    d = yscale[:, None] * r.D[np.ix_(oo, ii)] * uscale[None, :]
    s = 1j * chi / w
    basis, cond = _basis if _basis is not None else modal_basis(r.A)
    if method == "auto":
        # the modal sum costs O(pairs x n) per frequency, the direct solve O(n^3 + n^2 inputs): modal
        # for a few input-output pairs and well-conditioned eigenvectors, direct otherwise
        few = len(oo) * len(ii) <= MODAL_MAX_PAIRS
        method = "modal" if (few and cond <= MODAL_CONDITION_LIMIT) else "direct"
    if method == "modal":
        if basis is None:
            raise ParameterError("the modal method needs a diagonalisable model (this one is defective)")
        g, err = _modal(basis, r.A, b, c, s)
        with np.errstate(divide="ignore", invalid="ignore"):
            est = np.finfo(float).eps * cond + 10.0 * err / np.abs(g + d[:, :, None])
        redo = np.any(est > MODAL_ERROR_LIMIT, axis=(0, 1))
        redo |= _verify(g, r.A, b, c, d, s, redo, basis)
        if np.any(redo):
            g[:, :, redo] = _direct(r.A, b, c, s[redo])
            method = "modal+direct"
    else:
        g = _direct(r.A, b, c, s)
    g += d[:, :, None]
    return FrequencyResponse(
        chi,
        w,
        tuple(model.input_names[j] for j in ii),
        tuple(model.output_names[o] for o in oo),
        g,
        method,
        cond,
        model.body.name,
        model.rigid,
    )


#: below this a magnitude has lost its precision (the smallest normal double is 2.2e-308)
UNDERFLOW = 1e-280


def estimate_seconds(
    model: LibrationModel, chi, inputs=None, outputs=None, *, sample: int = 2000, repeats: int = 1
) -> float:
    """Estimated run time (s) of ``repeats`` calls of :func:`frequency_response` on the grid ``chi``,
    measured on its first ``sample`` frequencies (0 for a grid no longer than the sample)."""
    import time

    chi = np.asarray(chi, dtype=float)
    if chi.size <= sample:
        return 0.0
    t0 = time.perf_counter()
    frequency_response(model, chi[:sample], inputs, outputs)
    return repeats * (time.perf_counter() - t0) * chi.size / sample


def underflow_start(result: FrequencyResponse) -> float | None:
    """χ/ω of the first frequency where a magnitude of ``result`` underflows double precision
    (below ``UNDERFLOW``, or not finite); ``None`` if none does, or if a pair is zero everywhere
    (an output its input does not reach: a true zero)."""
    mag = np.abs(result.response)
    flat = mag.reshape(-1, mag.shape[-1])
    for row in flat:
        if np.all(row == 0.0):
            continue
        bad = np.flatnonzero(~np.isfinite(row) | (row < UNDERFLOW))
        if bad.size:
            return float(result.chi[bad[0]] / result.omega)
    return None
