"""The batched path of a study (issue 12's stacked eigenproblem per chunk) against modes() point by
point: the same labels and the same numbers, bit for bit (docs/studies.md "Batched free modes")."""

from __future__ import annotations

import numpy as np
import pytest

from freqlib.studies.quantities import EIGENVECTOR_FIELDS, batchable, eig_dicts, resolve_quantities
from freqlib.studies.study import run_study


def _batchable_names(body: str) -> list[str]:
    """Every eigenvalue-derived field of every mode (what ``modes`` expands to, less condition_number),
    and the mode counts: the labels themselves."""
    import freqlib

    b = freqlib.load_body(body)
    d = freqlib.modes(freqlib.libration_model(b)).to_dict()
    qs = resolve_quantities(["modes"], {("eig", 1.0): d})
    names = [q.name for q in qs if batchable(q)]
    assert len(names) < len(qs)  # condition_number is left out
    return names + [f"mode_counts.{n}" for n in d["mode_counts"]] + ["wobble_axis_ratio_formula"]


def test_labels_and_values_identical_on_a_few_hundred_points(assert_same):
    # 200 Moons: the core flattening over two decades (across the FLL/NDFW near-crossing, where the
    # labels need the continuation) and k2 over its range, in chunks of 50
    vary = {"core.flattening": "loguniform:1e-5:1e-3", "rheology.love_k2": "uniform:0.02:0.03"}
    names = _batchable_names("moon")
    kw = dict(samples=200, seed=11, chunk_size=50, workers=0)
    point, _ = run_study("moon", vary, names, batch=False, **kw)
    batch, run = run_study("moon", vary, names, batch=True, **kw)
    assert run.failed == 0 and run.points == 200
    assert_same(point, batch)
    # the labels did change along the sample: the mode counts and x of the FLL are not constant
    assert np.ptp(batch["modes.free_libration_in_latitude.x"].values) > 0


def test_failed_points_have_the_same_reason_on_both_paths(assert_same):
    vary = {"inpop19a.C20c": [-4.3e-8, 1e-8, -3e-8]}  # the second: a prolate core, refused by the table check
    names = ["modes.nearly_diurnal_free_wobble.x", "modes.wobble.period_years"]
    point, _ = run_study("moon", vary, names, batch=False, workers=0)
    batch, run = run_study("moon", vary, names, batch=True, workers=0)
    assert_same(point, batch)
    assert list(batch["status"].values) == [0, 1, 0] and "flattening" in str(batch["reason"].values[1])


def test_eigenvector_fields_go_point_by_point():
    assert "condition_number" in EIGENVECTOR_FIELDS and "wobble_axis_ratio" in EIGENVECTOR_FIELDS
    import freqlib

    b = freqlib.load_body("moon")
    full = freqlib.modes(freqlib.libration_model(b)).to_dict()
    (d,) = eig_dicts([b], [b.rheology], rigid=False, core=True)
    assert d["modes"] == [{k: v for k, v in row.items() if k != "condition_number"} for row in full["modes"]]
    assert d["mode_counts"] == full["mode_counts"]
    with pytest.raises(freqlib.ParameterError, match="one structure"):
        eig_dicts([b, b.replace(core=None)], [b.rheology] * 2, rigid=False, core=True)
