"""One real dask.distributed LocalCluster for the study tests (2 worker processes, 1 thread each)."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def client():
    from freqlib.studies.engine import connect

    with connect(workers=2) as c:
        yield c


@pytest.fixture(scope="session")
def assert_same():
    """``assert_same(a, b)``: two Datasets equal bit for bit (every variable and coordinate, NaNs
    included, and the attributes)."""
    import numpy as np
    import xarray as xr

    def same(a, b) -> None:
        xr.testing.assert_identical(a, b)
        for name in [*a.data_vars, *a.coords]:
            x, y = a[name].values, b[name].values
            if x.dtype.kind == "f":
                assert np.array_equal(x.view(np.uint64), y.view(np.uint64)), name
            else:
                assert np.array_equal(x, y), name

    return same
