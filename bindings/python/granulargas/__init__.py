# SPDX-License-Identifier: GPL-3.0-or-later
"""granulargas: the driven granular gas of Peng & Ohta, exact event-driven
dynamics, from Python (ctypes over the C interface; numpy for arrays).

    import granulargas as gg
    with gg.Sim(mass=2.0, seed=7) as sim:
        energy = sim.measure(gg.Kind.ENERGY, interval=0.05)
        sim.observe_collisions(lambda ev: print(ev["normal_speed"].mean()), batch_size=1024)
        sim.advance_time(20.0)
        print(energy.scalar("tau"))

`granulargas._capi` is the raw layer: every C function with its argtypes
and restype, the structs, and numpy dtypes of the event records.
"""
from ._capi import (collision_detail_dtype, collision_dtype, kick_dtype, library_path,
                    sample_dtype)
from .core import (CONTINUE, STOP, CollisionFlags, CollisionModel, ComPolicy, Config, Drive, Fit,
                   Frame, GranularGasError, InitPositions, InitVelocities, Kind, KickDistribution,
                   Measure, RotationPolicy, Sample, Sim, Stats, Status, Window, fit_collision_rate,
                   fit_power_law, status_string, version)

__version__ = "0.2.0"
__all__ = ["CONTINUE", "STOP", "CollisionFlags", "CollisionModel", "ComPolicy", "Config", "Drive", "Fit",
           "Frame", "GranularGasError", "InitPositions", "InitVelocities", "Kind", "KickDistribution",
           "Measure", "RotationPolicy", "Sample", "Sim", "Stats", "Status", "Window", "collision_detail_dtype",
           "collision_dtype", "fit_collision_rate", "fit_power_law", "kick_dtype", "library_path",
           "sample_dtype", "status_string", "version"]
