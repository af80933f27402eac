"""freqlib: linear, frequency-domain analysis of the librations of a body made
of a deformable viscoelastic mantle and a fluid core.

The theory is Ragazzo, Boué, Gevorgyan & Ruiz, "Librations of a body composed
of a deformable mantle and a fluid core" (the "seed"); docstrings cite its
equations by their LaTeX labels (eq kcomplex2, Table frames2, ...).

Units are SI (s, m, kg, rad, rad/s); rheological moduli in s^-2 and
viscosities in s^-1 as in the seed.  Conventions: docs/conventions.md.

``import freqlib`` imports numpy and scipy only; matplotlib and python-control
are imported inside the functions that need them (the ``*_plot`` functions are
loaded on first use).

The public API (docs/api.md): a body is loaded (:func:`load_body`), its linear
model built once (:func:`libration_model`), and every computation takes the
model and returns a frozen result whose ``to_dict()`` is JSON-native; a result
is drawn by ``*_plot(result, ax=None)``, which returns its axes.  Lower-level
functions stay importable from their modules (``freqlib.rheology.love``,
``freqlib.tides.hansen``, ``freqlib.tides.prestress``, ...).
"""

from freqlib._version import __version__
from freqlib.bodies.records import Body, Core, Orbit, PointMass
from freqlib.calibration.fit import (
    CalibrationResult,
    ObservedCharacteristicTime,
    ObservedLove,
    ObservedPeriod,
    ObservedQ,
    calibrate,
)
from freqlib.cassini.guiding import GuidingMotion, OffsetSet, guiding_motion
from freqlib.cassini.offsets import CassiniResult, OffsetsSweep, cassini_offsets, offsets_sweep
from freqlib.catalogue.bodyfile import bundled_names, load_body
from freqlib.catalogue.observations import Observation, ObservationSet, load_observations
from freqlib.catalogue.rheologyfile import load_rheology, resolve_rheology
from freqlib.foundation.errors import (
    BodyFileError,
    ConvergenceError,
    FreqlibError,
    ObservationFileError,
    ParameterError,
    RheologyError,
    UnknownBodyError,
)
from freqlib.foundation.results import Result
from freqlib.freemodes.batch import ModesBatch, modes_batch
from freqlib.freemodes.closedforms import ClosedForms, closed_forms
from freqlib.freemodes.exact import mode_eigenvalue
from freqlib.freemodes.modes import Mode, Modes, modes
from freqlib.freemodes.sweep import SweepResult, sweep_modes
from freqlib.inference.compare import CompareResult, compare
from freqlib.inference.invert import InversionResult, invert
from freqlib.inference.sensitivities import SensitivityResult, sensitivities
from freqlib.linear.forced import ForcedLibrations, ForcedTerm, ForcingSpectrum, forced_librations, orbital_forcing
from freqlib.linear.model import LibrationModel, ModelBatch, libration_model, libration_models
from freqlib.linear.response import FrequencyResponse, frequency_response
from freqlib.parametric.floquet import FloquetResult, floquet
from freqlib.parametric.hill import PeriodicResponse, periodic_response
from freqlib.parametric.maps import FloquetMap, floquet_map
from freqlib.parametric.tongues import ResonanceTable, parametric_resonances
from freqlib.rheology import Andrade, GeneralizedMaxwell, GeneralizedVoigt, KelvinVoigt, Rigid
from freqlib.rheology.love import LoveCurve, love_curve, love_number, phase_lag, quality_factor
from freqlib.tides.coefficients import TidalCoefficients, tidal_coefficients
from freqlib.timedomain.run import TimeDomainRun, integrate

#: the plotting functions, imported with matplotlib on first use: name -> module of freqlib.plotting
_PLOTS = {
    "love_plot": "plots",
    "sweep_plot": "plots",
    "bode_plot": "plots",
    "cassini_plot": "plots",
    "floquet_map_plot": "floquet",
    "run_plot": "timedomain",
    "compare_plot": "observations",
    "inversion_plot": "observations",
}


def __getattr__(name: str):
    if name in _PLOTS:
        import importlib

        return getattr(importlib.import_module(f"freqlib.plotting.{_PLOTS[name]}"), name)
    raise AttributeError(f"module 'freqlib' has no attribute {name!r}")


def __dir__():
    return sorted(__all__)


def study(body, vary, quantities, **kwargs):
    """A parameter study of ``body`` on Dask, as a labelled ``xarray.Dataset`` (docs/studies.md).

    ``vary`` maps table paths (``core.flattening``, ``rheology.love_k2``, ``inpop19a.k2``) to grid
    axes or distributions; ``quantities`` names what to compute per point (``modes``,
    ``modes.wobble.q``, ``love.k_abs@2``, ``cassini.direct.delta_m2_rad``).  Keywords: see
    :func:`freqlib.studies.study.run_study` (``samples``, ``seed``, ``scheduler``, ``workers``,
    ``client``, ``out``, ``resume``, ...).  Needs the ``study`` extra (dask, distributed, xarray,
    zarr), imported here only."""
    from freqlib.studies.study import run_study

    return run_study(body, vary, quantities, **kwargs)[0]


__all__ = [
    "__version__",
    # bodies and rheologies
    "Body",
    "Core",
    "Orbit",
    "PointMass",
    "load_body",
    "bundled_names",
    "KelvinVoigt",
    "GeneralizedMaxwell",
    "GeneralizedVoigt",
    "Andrade",
    "Rigid",
    "load_rheology",
    "resolve_rheology",
    "Observation",
    "ObservationSet",
    "load_observations",
    # errors
    "FreqlibError",
    "BodyFileError",
    "UnknownBodyError",
    "ObservationFileError",
    "ParameterError",
    "RheologyError",
    "ConvergenceError",
    # the result protocol
    "Result",
    # Love number of the mantle
    "love_number",
    "quality_factor",
    "phase_lag",
    "love_curve",
    "LoveCurve",
    # tides
    "tidal_coefficients",
    "TidalCoefficients",
    # the linear model and its answers
    "LibrationModel",
    "libration_model",
    "ModelBatch",
    "libration_models",
    "modes",
    "Mode",
    "Modes",
    "ModesBatch",
    "modes_batch",
    "closed_forms",
    "ClosedForms",
    "mode_eigenvalue",
    "sweep_modes",
    "SweepResult",
    "frequency_response",
    "FrequencyResponse",
    "orbital_forcing",
    "ForcingSpectrum",
    "forced_librations",
    "ForcedLibrations",
    "ForcedTerm",
    "periodic_response",
    "PeriodicResponse",
    # Cassini states
    "guiding_motion",
    "GuidingMotion",
    "cassini_offsets",
    "CassiniResult",
    "OffsetSet",
    "offsets_sweep",
    "OffsetsSweep",
    # calibration and data
    "calibrate",
    "CalibrationResult",
    "ObservedLove",
    "ObservedPeriod",
    "ObservedQ",
    "ObservedCharacteristicTime",
    "compare",
    "CompareResult",
    "sensitivities",
    "invert",
    "InversionResult",
    "inversion_plot",
    "SensitivityResult",
    # parametric resonances
    "floquet",
    "FloquetResult",
    "floquet_map",
    "FloquetMap",
    "parametric_resonances",
    "ResonanceTable",
    # time domain
    "integrate",
    "TimeDomainRun",
    # plots (matplotlib on first use)
    *_PLOTS,
    # parameter studies (dask, xarray on first use)
    "study",
]
