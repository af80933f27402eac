"""Foundations every layer stands on: the error classes (:mod:`~freqlib.foundation.errors`),
physical constants and time units (:mod:`~freqlib.foundation.constants`, :mod:`~freqlib.foundation.units`),
rotations and the hat map (seed Section sechat; :mod:`~freqlib.foundation.rotations`), one-dimensional
root finding and finite-difference Jacobians (:mod:`~freqlib.foundation.roots`), one BLAS thread for
small-matrix numerics (:mod:`~freqlib.foundation.threads`), the Dask engine every loop over many items
runs on (:mod:`~freqlib.foundation.engine`; dask imported on first use).  Nothing here knows
what a body is; nothing here imports another freqlib layer.
"""
