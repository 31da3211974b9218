# SPDX-License-Identifier: GPL-3.0-or-later
"""granulargas: the driven granular gas of Peng & Ohta, exact event-driven
dynamics, from Python (ctypes over the C interface; numpy for arrays).

    import granulargas as gg
    with gg.Sim(mass=2.0, seed=7) as sim:
        energy = sim.measure(gg.Kind.ENERGY, interval=0.05)
        with sim.record(collisions=True) as rec:
            sim.advance_time(20.0)
        print(rec.collisions["normal_speed"].mean(), energy.results().tau)

Sim is one simulation, Config its configuration, Measure a built-in
measurement, Recorder the events of a span as numpy structured arrays.
Every failure is a GranularGasError that is also the standard exception
(ValueError, TypeError, MemoryError, OSError, LookupError, RuntimeError).
`granulargas._capi` is the raw layer: every C function with its argtypes and
restype, the structs, and numpy dtypes of the event records.
"""
from ._capi import (collision_detail_dtype, collision_dtype, collision_record_dtype, kick_dtype, library_path,
                    sample_dtype, wall_dtype)
from ._config import (Boundary, CollisionFlags, CollisionModel, ComPolicy, Config, Drive, Fit, Frame, InitPositions,
                      InitVelocities, KickDistribution, Kind, RestitutionLaw, RotationDraws, RotationPolicy, Sample, Stats,
                      VibrationPath, Wall, WallEventFlags, Window)
from ._errors import (ArgumentTypeError, ArrayLengthError, BusyError, CallbackFailedError, CheckpointError,
                      ClosedError, CollapseError, FieldError, FileError, FitFailedError, GranularGasError,
                      InCallbackError, InternalError, InvalidArgumentError, NoEventsError, NotEnoughDataError,
                      NotFiniteError, NotFoundError, NullPointerError, OutOfMemoryError, OutOfRangeError,
                      OutsideBoxError, OverlapError, PlacementFailedError, Status, StructSizeError, error_for,
                      status_string)
from ._interrupt import set_interrupt_handling
from ._measure import Measure, Results, fit_collision_rate, fit_power_law
from ._observers import Recorder
from ._law import Impact
from ._shear import ShearStress
from ._sim import Sim
from ._species import Species
from . import _capi

CONTINUE: int = _capi.GG_CONTINUE
STOP: int = _capi.GG_STOP


def version() -> str:
    """The loaded C library's version string ("MAJOR.MINOR.PATCH")."""
    return _capi.lib.gg_version_string().decode()


__version__ = "0.3.0"
__all__ = [
    "CONTINUE", "STOP", "Boundary", "CollisionFlags", "CollisionModel", "ComPolicy", "Config", "Drive", "Fit", "Frame",
    "Impact", "InitPositions", "InitVelocities", "KickDistribution", "Kind", "Measure", "Recorder", "Results",
    "RestitutionLaw", "RotationDraws", "RotationPolicy", "Sample", "ShearStress", "Sim", "Species", "Stats", "Status", "VibrationPath", "Wall", "WallEventFlags", "Window",
    "collision_detail_dtype", "collision_dtype", "collision_record_dtype", "error_for", "fit_collision_rate", "fit_power_law", "kick_dtype",
    "library_path", "sample_dtype", "set_interrupt_handling", "status_string", "version", "wall_dtype",
    "GranularGasError", "ArgumentTypeError", "ArrayLengthError", "BusyError", "CallbackFailedError",
    "CheckpointError", "ClosedError", "CollapseError", "FieldError", "FileError", "FitFailedError",
    "InCallbackError", "InternalError", "InvalidArgumentError", "NoEventsError", "NotEnoughDataError",
    "NotFiniteError", "NotFoundError", "NullPointerError", "OutOfMemoryError", "OutOfRangeError",
    "OutsideBoxError", "OverlapError", "PlacementFailedError", "StructSizeError",
]
