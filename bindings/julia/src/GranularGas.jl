# SPDX-License-Identifier: GPL-3.0-or-later
"""
Julia binding of the granulargas C interface (include/granulargas/granulargas.h
and measure.h), with no package dependencies (Libdl only).

NEVER RUN: Julia could not be installed where this was written. The source is
checked mechanically instead (bindings/julia/tools/check_binding.py: every C
function ccalled with its argument count and types, every struct field for
field, every enum value; tree-sitter-julia parses it without errors). Run
test/runtests.jl before relying on it.

Two layers (the files included below, one concept each):
- `GranularGas.gg_*`: every C function under its C name, returning the raw
  status (or pointer), arguments as C takes them.
- `Sim`, `Measure` and functions on them: Julia strings and arrays, errors as
  `GranularGasError` (status, status string, the handle's message),
  observers as Julia functions.

The library is found at run time (first use), not at precompile time:
the environment variable `GRANULARGAS_LIB` (a path), else
`Libdl.find_library("libgranulargas")`, else `pkg-config --variable=libdir
granulargas`.
"""
module GranularGas

using Libdl

export Config, Sim, Measure, Stats, CollisionModel, CollisionEvent, CollisionDetail, KickEvent,
       SampleEvent, Fit, GranularGasError, CallbackError
export observe_collision_records!, set_restitution_law!, Impact, CollisionRecord, SpeciesInfo, mixture,
       species_count, species, species_info, angular_velocities, set_angular_velocities!, pair_restitution,
       set_pair_restitution!, WallEvent, observe_wall_collisions!
export ShearStress, shear_stress, pressure, reset_shear_stress!, velocity_profile
export advance_until!, advance_time!, advance_collisions!, advance_events!, stats, config,
       positions, velocities, disks, set_positions!, set_velocities!, validate, collision_model,
       set_collision_model!, set_threads!, save, save_buffer, load, load_buffer, observe_collisions!,
       observe_collision_details!, observe_kicks!, observe_samples!, remove_observer!,
       result, scalar, result_names, detach!, reset!, feed_collisions!, feed_kicks!,
       feed_sample!, set_baseline!, fit_collision_rate, fit_power_law, last_error, version

include("library.jl")
include("constants.jl")
include("structs.jl")
include("capi.jl")
include("errors.jl")
include("sim.jl")
include("observers.jl")
include("species.jl")
include("measure.jl")
include("shear.jl")

end # module
