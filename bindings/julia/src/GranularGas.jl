# SPDX-License-Identifier: GPL-3.0-or-later
"""
Julia binding of the granulargas C interface (include/granulargas/granulargas.h
and measure.h), with no package dependencies (Libdl only).

NEVER RUN: Julia could not be installed where this was written. The source is
checked mechanically instead (bindings/julia/tools/check_binding.py: every C
function ccalled with its argument count and types, every struct field for
field, every enum value; tree-sitter-julia parses it without errors). Run
test/runtests.jl before relying on it.

Two layers:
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
export observe_collision_records!, set_restitution_law!
export advance_until!, advance_time!, advance_collisions!, advance_events!, stats, config,
       positions, velocities, disks, set_positions!, set_velocities!, validate, collision_model,
       set_collision_model!, save, save_buffer, load, load_buffer, observe_collisions!,
       observe_collision_details!, observe_kicks!, observe_samples!, remove_observer!,
       result, scalar, result_names, detach!, reset!, feed_collisions!, feed_kicks!,
       feed_sample!, set_baseline!, fit_collision_rate, fit_power_law, last_error, version

# ---- locating the library ---------------------------------------------------------

const LIBRARY = Ref{Ptr{Cvoid}}(C_NULL)
const LIBRARY_PATH = Ref{String}("")
const SYMBOLS = Dict{Symbol,Ptr{Cvoid}}()

function find_library_path()
    env = get(ENV, "GRANULARGAS_LIB", "")
    isempty(env) || return env
    found = Libdl.find_library(["libgranulargas", "libgranulargas.so.0"])
    isempty(found) || return found
    libdir = try
        strip(read(`pkg-config --variable=libdir granulargas`, String))
    catch
        ""
    end
    if !isempty(libdir)
        for name in ("libgranulargas.so.0", "libgranulargas.so", "libgranulargas.dylib")
            path = joinpath(libdir, name)
            isfile(path) && return path
        end
    end
    error("granulargas: library not found; set GRANULARGAS_LIB to the path of libgranulargas.so, " *
          "or make it findable by the dynamic loader or pkg-config")
end

"The loaded library's handle (loaded on first use)."
function library()
    if LIBRARY[] == C_NULL
        LIBRARY_PATH[] = find_library_path()
        LIBRARY[] = Libdl.dlopen(LIBRARY_PATH[])
    end
    return LIBRARY[]
end

"Address of a C function of the library."
fn(name::Symbol) = get!(() -> Libdl.dlsym(library(), name), SYMBOLS, name)

# ---- constants (enum values of the headers) -------------------------------------------

const GG_OK = Int32(0)
const GG_STOPPED = Int32(1)
const GG_ERR_NULL_POINTER = Int32(2)
const GG_ERR_STRUCT_SIZE = Int32(3)
const GG_ERR_NOT_FINITE = Int32(4)
const GG_ERR_OUT_OF_RANGE = Int32(5)
const GG_ERR_INVALID_ARGUMENT = Int32(6)
const GG_ERR_ARRAY_LENGTH = Int32(7)
const GG_ERR_OVERLAP = Int32(8)
const GG_ERR_OUTSIDE_BOX = Int32(9)
const GG_ERR_PLACEMENT_FAILED = Int32(10)
const GG_ERR_OUT_OF_MEMORY = Int32(11)
const GG_ERR_IN_CALLBACK = Int32(12)
const GG_ERR_NOT_FOUND = Int32(13)
const GG_ERR_CALLBACK_FAILED = Int32(14)
const GG_ERR_INTERNAL = Int32(15)
const GG_ERR_NO_EVENTS = Int32(16)
const GG_ERR_COLLAPSE = Int32(17)
const GG_ERR_CHECKPOINT = Int32(18)
const GG_ERR_IO = Int32(19)
const GG_ERR_NOT_ENOUGH_DATA = Int32(20)
const GG_ERR_FIT_FAILED = Int32(21)
const GG_ERR_BUSY = Int32(22)

const GG_ROTATION_ROTATE_ANYWAY = Int32(0)
const GG_ROTATION_RESAMPLE = Int32(1)
const GG_ROTATION_SKIP = Int32(2)
const GG_DRIVE_NONE = Int32(0)
const GG_DRIVE_PERIODIC = Int32(1)
const GG_DRIVE_POISSON = Int32(2)
const GG_KICK_UNIFORM = Int32(0)
const GG_KICK_GAUSSIAN = Int32(1)
const GG_COM_SUBTRACT = Int32(0)
const GG_COM_FREE = Int32(1)
const GG_INIT_RANDOM = Int32(0)
const GG_INIT_SQUARE_LATTICE = Int32(1)
const GG_INIT_HEX_LATTICE = Int32(2)
const GG_INIT_COMPRESSED = Int32(3)
const GG_RESTITUTION_CONSTANT = Int32(0)
const GG_RESTITUTION_VISCOELASTIC = Int32(1)
const GG_RESTITUTION_HOST = Int32(2)
const GG_INIT_MAXWELL = Int32(0)
const GG_INIT_AT_REST = Int32(1)
const GG_FRAME_LAB = Int32(0)
const GG_FRAME_COM = Int32(1)
const GG_CONTINUE = Int32(0)
const GG_STOP = Int32(1)
const GG_COLLISION_REPEAT = Int32(1)
const GG_COLLISION_LEAVES_APPROACHING = Int32(2)
const GG_COLLISION_TC_ELASTIC = Int32(4)
const GG_COLLISION_ANGLE_REDRAWN = Int32(8)
const GG_MEASURE_ENERGY = Int32(1)
const GG_MEASURE_COLLISION_RATE = Int32(2)
const GG_MEASURE_SNAPSHOTS = Int32(3)
const GG_MEASURE_DISSIPATION_PLACES = Int32(4)
const GG_MEASURE_VELOCITY = Int32(5)
const GG_MEASURE_CORRELATIONS = Int32(6)
const GG_MEASURE_STRUCTURE = Int32(7)
const GG_MEASURE_DISSIPATED_ENERGY = Int32(8)
const GG_MEASURE_TRACERS = Int32(9)
const GG_MEASURE_REPEATS = Int32(10)
const GG_MEASURE_PLACE_WINDOWS = Int32(11)
const GG_MEASURE_SPECIES = Int32(12)
const GG_WINDOW_HANN = Int32(0)
const GG_WINDOW_RECTANGULAR = Int32(1)

const GG_MAGNITUDE_LIMIT = 1e280
const GG_MIN_SAMPLE_FRACTION = 1e-6
const GG_MIN_KICK_PERIOD_FRACTION = 1e-7
const GG_OVERLAP_TOLERANCE = 1e-9

# ---- the C structs, field for field ---------------------------------------------------
# Mutable where the library fills them through a pointer (Ref{T} passes the
# object's address); immutable for event records, which arrive as arrays.

"gg_config: everything that defines a simulation. `Config()` gives the defaults."
mutable struct Config
    struct_size::UInt32
    reserved0::UInt32
    n_particles::Int64
    box_length::Float64
    diameter::Float64
    area_fraction::Float64
    mass::Float64
    restitution::Float64
    rotation_max::Float64
    rotation_policy::Int32
    drive::Int32
    kick_period::Float64
    kick_amplitude::Float64
    kick_distribution::Int32
    com_policy::Int32
    init_positions::Int32
    init_velocities::Int32
    init_kT::Float64
    seed::UInt64
    tc_time::Float64
    tangential_restitution::Float64
    restitution_law::Int32
    reserved1::Int32
    viscoelastic_delta::Float64
    inertia::Float64
end

"gg_stats: counters and energies (0.3 layout)."
mutable struct Stats
    struct_size::UInt32
    reserved0::UInt32
    time::Float64
    n_particles::Int64
    collisions::Int64
    kicks::Int64
    events::Int64
    cell_crossings::Int64
    stale_events::Int64
    kinetic_energy::Float64
    kinetic_energy_com::Float64
    energy_injected::Float64
    energy_dissipated::Float64
    initial_kinetic_energy::Float64
    roundoff_contacts::Int64
    repeat_collisions::Int64
    rotational_energy::Float64
end

"gg_collision_model: the collision rule, changeable during a run."
mutable struct CollisionModel
    struct_size::UInt32
    reserved0::UInt32
    restitution::Float64
    rotation_max::Float64
    rotation_policy::Int32
    reserved1::Int32
    tc_time::Float64
    tangential_restitution::Float64
    restitution_law::Int32
    reserved2::Int32
    viscoelastic_delta::Float64
end

"gg_collision_event: one collision (frozen layout)."
struct CollisionEvent
    time::Float64
    i::Int64
    j::Int64
    x::Float64
    y::Float64
    normal_speed::Float64
    energy_dissipated::Float64
end

"gg_kick_event: one kick."
struct KickEvent
    time::Float64
    index::Int64
    energy_injected::Float64
end

"gg_sample_event: one sample time."
struct SampleEvent
    time::Float64
    index::Int64
end

"gg_collision_detail: a collision with velocities, geometry and the rule's choices."
struct CollisionDetail
    event::CollisionEvent
    vi_before::NTuple{2,Float64}
    vj_before::NTuple{2,Float64}
    vi_after::NTuple{2,Float64}
    vj_after::NTuple{2,Float64}
    normal::NTuple{2,Float64}
    tangential_speed::Float64
    rotation_angle::Float64
    restitution::Float64
    flags::UInt32
    reserved0::UInt32
end

"gg_mixture: the species of a mixture (arrays are the caller's, read at creation)."
mutable struct Mixture
    struct_size::UInt32
    species_count::Int32
    counts::Ptr{Int64}
    diameters::Ptr{Float64}
    masses::Ptr{Float64}
    inertia::Ptr{Float64}
    kick_amplitudes::Ptr{Float64}
    restitution::Ptr{Float64}
    species::Ptr{Int32}
end

"gg_species_info: one species' properties."
mutable struct SpeciesInfo
    struct_size::UInt32
    reserved0::UInt32
    count::Int64
    diameter::Float64
    mass::Float64
    inertia::Float64
    kick_amplitude::Float64
end

"gg_impact: what a restitution callback is told of an impact."
struct Impact
    struct_size::UInt32
    reserved0::Int32
    time::Float64
    i::Int64
    j::Int64
    species_i::Int32
    species_j::Int32
    normal_speed::Float64
    tangential_speed::Float64
    normal::NTuple{2,Float64}
    vi::NTuple{2,Float64}
    vj::NTuple{2,Float64}
    wi::Float64
    wj::Float64
end

"gg_collision_record: a detailed collision with species and spins."
struct CollisionRecord
    detail::CollisionDetail
    species_i::Int32
    species_j::Int32
    wi_before::Float64
    wj_before::Float64
    wi_after::Float64
    wj_after::Float64
    tangential_restitution::Float64
    contact_tangential_speed::Float64
end

"gg_observer_def: how an observer is delivered."
mutable struct ObserverDef
    struct_size::UInt32
    reserved0::UInt32
    user_data::Ptr{Cvoid}
    batch_size::Int64
    sample_interval::Float64
    sample_start::Float64
end

"gg_measure_def: parameters of a measurement."
mutable struct MeasureDef
    struct_size::UInt32
    kind::Int32
    interval::Float64
    start::Float64
    stop::Float64
    frame::Int32
    window::Int32
    bins::Int64
    range_min::Float64
    range_max::Float64
    cell_size::Float64
    segment_length::Int64
    capacity::Int64
    blocks::Int64
    particles::Ptr{Int64}
    particle_count::Int64
    fit_min::Float64
    fit_max::Float64
    fit2_min::Float64
    fit2_max::Float64
    repeat_window::Float64
end

"gg_fit: parameters of a fit with their standard errors."
mutable struct Fit
    struct_size::UInt32
    n_params::Int32
    params::NTuple{4,Float64}
    errors::NTuple{4,Float64}
    chi2_dof::Float64
    dof::Int64
end

# A zero-filled instance of a struct of plain fields (numbers, pointers, tuples).
zerovalue(::Type{T}) where {T<:Number} = zero(T)
zerovalue(::Type{Ptr{T}}) where {T} = Ptr{T}(C_NULL)
zerovalue(::Type{NTuple{N,T}}) where {N,T} = ntuple(_ -> zerovalue(T), N)
zeroed(::Type{T}) where {T} = T((zerovalue(fieldtype(T, k)) for k in 1:fieldcount(T))...)

# ---- the C functions under their C names (raw statuses) ----------------------------------

gg_status_string(status) = ccall(fn(:gg_status_string), Cstring, (Int32,), status)
gg_last_error() = ccall(fn(:gg_last_error), Cstring, ())
gg_last_error_field() = ccall(fn(:gg_last_error_field), Cstring, ())
gg_version() = ccall(fn(:gg_version), UInt32, ())
gg_version_string() = ccall(fn(:gg_version_string), Cstring, ())
gg_config_default(config, struct_size) =
    ccall(fn(:gg_config_default), Int32, (Ref{Config}, UInt32), config, struct_size)
gg_sim_create(config, out) =
    ccall(fn(:gg_sim_create), Int32, (Ref{Config}, Ref{Ptr{Cvoid}}), config, out)
gg_sim_destroy(sim) = ccall(fn(:gg_sim_destroy), Int32, (Ptr{Cvoid},), sim)
gg_sim_last_error(sim) = ccall(fn(:gg_sim_last_error), Cstring, (Ptr{Cvoid},), sim)
gg_sim_get_config(sim, out) =
    ccall(fn(:gg_sim_get_config), Int32, (Ptr{Cvoid}, Ref{Config}), sim, out)
gg_sim_advance_until(sim, t_end) =
    ccall(fn(:gg_sim_advance_until), Int32, (Ptr{Cvoid}, Float64), sim, t_end)
gg_sim_advance_time(sim, duration) =
    ccall(fn(:gg_sim_advance_time), Int32, (Ptr{Cvoid}, Float64), sim, duration)
gg_sim_advance_collisions(sim, count) =
    ccall(fn(:gg_sim_advance_collisions), Int32, (Ptr{Cvoid}, Int64), sim, count)
gg_sim_advance_events(sim, count) =
    ccall(fn(:gg_sim_advance_events), Int32, (Ptr{Cvoid}, Int64), sim, count)
gg_sim_request_stop(sim) =
    ccall(fn(:gg_sim_request_stop), Int32, (Ptr{Cvoid},), sim)
gg_sim_withdraw_stop_request(sim, pending) =
    ccall(fn(:gg_sim_withdraw_stop_request), Int32, (Ptr{Cvoid}, Ptr{Int32}), sim, pending)
gg_stats_init(stats, struct_size) =
    ccall(fn(:gg_stats_init), Int32, (Ref{Stats}, UInt32), stats, struct_size)
gg_sim_get_stats(sim, out) = ccall(fn(:gg_sim_get_stats), Int32, (Ptr{Cvoid}, Ref{Stats}), sim, out)
gg_sim_get_positions(sim, xy, length) =
    ccall(fn(:gg_sim_get_positions), Int32, (Ptr{Cvoid}, Ptr{Float64}, Int64), sim, xy, length)
gg_sim_get_velocities(sim, frame, v, length) =
    ccall(fn(:gg_sim_get_velocities), Int32, (Ptr{Cvoid}, Int32, Ptr{Float64}, Int64), sim, frame, v, length)
gg_sim_get_disks(sim, first, count, frame, xy, v, length) =
    ccall(fn(:gg_sim_get_disks), Int32, (Ptr{Cvoid}, Int64, Int64, Int32, Ptr{Float64}, Ptr{Float64}, Int64),
          sim, first, count, frame, xy, v, length)
gg_sim_set_positions(sim, xy, length) =
    ccall(fn(:gg_sim_set_positions), Int32, (Ptr{Cvoid}, Ptr{Float64}, Int64), sim, xy, length)
gg_sim_set_velocities(sim, v, length) =
    ccall(fn(:gg_sim_set_velocities), Int32, (Ptr{Cvoid}, Ptr{Float64}, Int64), sim, v, length)
gg_sim_validate(sim, worst_overlap) =
    ccall(fn(:gg_sim_validate), Int32, (Ptr{Cvoid}, Ptr{Float64}), sim, worst_overlap)
gg_collision_model_default(model, struct_size) =
    ccall(fn(:gg_collision_model_default), Int32, (Ref{CollisionModel}, UInt32), model, struct_size)
gg_sim_get_collision_model(sim, out) =
    ccall(fn(:gg_sim_get_collision_model), Int32, (Ptr{Cvoid}, Ref{CollisionModel}), sim, out)
gg_sim_set_collision_model(sim, model) =
    ccall(fn(:gg_sim_set_collision_model), Int32, (Ptr{Cvoid}, Ref{CollisionModel}), sim, model)
gg_mixture_default(mixture, struct_size) =
    ccall(fn(:gg_mixture_default), Int32, (Ref{Mixture}, UInt32), mixture, struct_size)
gg_sim_create_mixture(config, mixture, out) =
    ccall(fn(:gg_sim_create_mixture), Int32, (Ref{Config}, Ref{Mixture}, Ref{Ptr{Cvoid}}), config, mixture, out)
gg_sim_get_species_count(sim, count) =
    ccall(fn(:gg_sim_get_species_count), Int32, (Ptr{Cvoid}, Ref{Int32}), sim, count)
gg_sim_get_species(sim, species, length) =
    ccall(fn(:gg_sim_get_species), Int32, (Ptr{Cvoid}, Ptr{Int32}, Int64), sim, species, length)
gg_species_info_init(info, struct_size) =
    ccall(fn(:gg_species_info_init), Int32, (Ref{SpeciesInfo}, UInt32), info, struct_size)
gg_sim_get_species_info(sim, s, out) =
    ccall(fn(:gg_sim_get_species_info), Int32, (Ptr{Cvoid}, Int32, Ref{SpeciesInfo}), sim, s, out)
gg_sim_get_pair_restitution(sim, a, b, restitution) =
    ccall(fn(:gg_sim_get_pair_restitution), Int32, (Ptr{Cvoid}, Int32, Int32, Ref{Float64}), sim, a, b, restitution)
gg_sim_set_pair_restitution(sim, a, b, restitution) =
    ccall(fn(:gg_sim_set_pair_restitution), Int32, (Ptr{Cvoid}, Int32, Int32, Float64), sim, a, b, restitution)
gg_sim_get_angular_velocities(sim, w, length) =
    ccall(fn(:gg_sim_get_angular_velocities), Int32, (Ptr{Cvoid}, Ptr{Float64}, Int64), sim, w, length)
gg_sim_set_angular_velocities(sim, w, length) =
    ccall(fn(:gg_sim_set_angular_velocities), Int32, (Ptr{Cvoid}, Ptr{Float64}, Int64), sim, w, length)
gg_sim_set_restitution_callback(sim, callback, user_data) =
    ccall(fn(:gg_sim_set_restitution_callback), Int32, (Ptr{Cvoid}, Ptr{Cvoid}, Ptr{Cvoid}), sim, callback, user_data)
gg_viscoelastic_restitution(normal_speed, delta) =
    ccall(fn(:gg_viscoelastic_restitution), Float64, (Float64, Float64), normal_speed, delta)
gg_sim_checkpoint_size(sim, size) =
    ccall(fn(:gg_sim_checkpoint_size), Int32, (Ptr{Cvoid}, Ref{Int64}), sim, size)
gg_sim_save_buffer(sim, buffer, capacity, written) =
    ccall(fn(:gg_sim_save_buffer), Int32, (Ptr{Cvoid}, Ptr{Cvoid}, Int64, Ptr{Int64}),
          sim, buffer, capacity, written)
gg_sim_create_from_buffer(buffer, size, out) =
    ccall(fn(:gg_sim_create_from_buffer), Int32, (Ptr{Cvoid}, Int64, Ref{Ptr{Cvoid}}), buffer, size, out)
gg_sim_create_from_file(path, out) =
    ccall(fn(:gg_sim_create_from_file), Int32, (Cstring, Ref{Ptr{Cvoid}}), path, out)
gg_sim_load_buffer(buffer, size, out) =
    ccall(fn(:gg_sim_load_buffer), Int32, (Ptr{Cvoid}, Int64, Ref{Ptr{Cvoid}}), buffer, size, out)
gg_sim_save_file(sim, path) = ccall(fn(:gg_sim_save_file), Int32, (Ptr{Cvoid}, Cstring), sim, path)
gg_sim_load_file(path, out) = ccall(fn(:gg_sim_load_file), Int32, (Cstring, Ref{Ptr{Cvoid}}), path, out)
gg_observer_def_default(def, struct_size) =
    ccall(fn(:gg_observer_def_default), Int32, (Ref{ObserverDef}, UInt32), def, struct_size)
gg_sim_observe_collisions(sim, def, callback, id) =
    ccall(fn(:gg_sim_observe_collisions), Int32, (Ptr{Cvoid}, Ref{ObserverDef}, Ptr{Cvoid}, Ref{Int64}),
          sim, def, callback, id)
gg_sim_observe_collision_details(sim, def, callback, id) =
    ccall(fn(:gg_sim_observe_collision_details), Int32,
          (Ptr{Cvoid}, Ref{ObserverDef}, Ptr{Cvoid}, Ref{Int64}), sim, def, callback, id)
gg_sim_observe_collision_records(sim, def, record_size, callback, id) =
    ccall(fn(:gg_sim_observe_collision_records), Int32,
          (Ptr{Cvoid}, Ref{ObserverDef}, UInt32, Ptr{Cvoid}, Ref{Int64}), sim, def, record_size, callback, id)
gg_sim_observe_kicks(sim, def, callback, id) =
    ccall(fn(:gg_sim_observe_kicks), Int32, (Ptr{Cvoid}, Ref{ObserverDef}, Ptr{Cvoid}, Ref{Int64}),
          sim, def, callback, id)
gg_sim_observe_samples(sim, def, callback, id) =
    ccall(fn(:gg_sim_observe_samples), Int32, (Ptr{Cvoid}, Ref{ObserverDef}, Ptr{Cvoid}, Ref{Int64}),
          sim, def, callback, id)
gg_sim_remove_observer(sim, id) = ccall(fn(:gg_sim_remove_observer), Int32, (Ptr{Cvoid}, Int64), sim, id)
gg_measure_def_default(def, kind, struct_size) =
    ccall(fn(:gg_measure_def_default), Int32, (Ref{MeasureDef}, Int32, UInt32), def, kind, struct_size)
gg_measure_create(sim, def, out) =
    ccall(fn(:gg_measure_create), Int32, (Ptr{Cvoid}, Ref{MeasureDef}, Ref{Ptr{Cvoid}}), sim, def, out)
gg_measure_destroy(measure) = ccall(fn(:gg_measure_destroy), Int32, (Ptr{Cvoid},), measure)
gg_measure_detach(measure) = ccall(fn(:gg_measure_detach), Int32, (Ptr{Cvoid},), measure)
gg_measure_reset(measure) = ccall(fn(:gg_measure_reset), Int32, (Ptr{Cvoid},), measure)
gg_measure_result_count(measure, count) =
    ccall(fn(:gg_measure_result_count), Int32, (Ptr{Cvoid}, Ref{Int64}), measure, count)
gg_measure_result_name(measure, index) =
    ccall(fn(:gg_measure_result_name), Cstring, (Ptr{Cvoid}, Int64), measure, index)
gg_measure_get_result_name(measure, index, name) =
    ccall(fn(:gg_measure_get_result_name), Int32, (Ptr{Cvoid}, Int64, Ref{Ptr{UInt8}}), measure, index, name)
gg_measure_get(measure, name, out, capacity, length) =
    ccall(fn(:gg_measure_get), Int32, (Ptr{Cvoid}, Cstring, Ptr{Float64}, Int64, Ref{Int64}),
          measure, name, out, capacity, length)
gg_measure_get_scalar(measure, name, value) =
    ccall(fn(:gg_measure_get_scalar), Int32, (Ptr{Cvoid}, Cstring, Ref{Float64}), measure, name, value)
gg_measure_create_detached(config, def, out) =
    ccall(fn(:gg_measure_create_detached), Int32, (Ref{Config}, Ref{MeasureDef}, Ref{Ptr{Cvoid}}),
          config, def, out)
gg_measure_feed_collisions(measure, events, count) =
    ccall(fn(:gg_measure_feed_collisions), Int32, (Ptr{Cvoid}, Ptr{CollisionEvent}, Int64),
          measure, events, count)
gg_measure_feed_kicks(measure, events, count) =
    ccall(fn(:gg_measure_feed_kicks), Int32, (Ptr{Cvoid}, Ptr{KickEvent}, Int64), measure, events, count)
gg_measure_feed_sample(measure, time, positions, velocities, length) =
    ccall(fn(:gg_measure_feed_sample), Int32, (Ptr{Cvoid}, Float64, Ptr{Float64}, Ptr{Float64}, Int64),
          measure, time, positions, velocities, length)
gg_measure_set_baseline(measure, baseline) =
    ccall(fn(:gg_measure_set_baseline), Int32, (Ptr{Cvoid}, Ptr{Cvoid}), measure, baseline)
gg_fit_init(fit, struct_size) = ccall(fn(:gg_fit_init), Int32, (Ref{Fit}, UInt32), fit, struct_size)
gg_fit_collision_rate(eps, gamma, gamma_err, n, out) =
    ccall(fn(:gg_fit_collision_rate), Int32, (Ptr{Float64}, Ptr{Float64}, Ptr{Float64}, Int64, Ref{Fit}),
          eps, gamma, gamma_err, n, out)
gg_fit_power_law(x, y, y_err, n, out) =
    ccall(fn(:gg_fit_power_law), Int32, (Ptr{Float64}, Ptr{Float64}, Ptr{Float64}, Int64, Ref{Fit}),
          x, y, y_err, n, out)

# ---- errors ---------------------------------------------------------------------------

"A failing call: the status, its description and the library's message."
struct GranularGasError <: Exception
    status::Int32
    description::String
    message::String
end
Base.showerror(io::IO, e::GranularGasError) =
    print(io, "granulargas: ", e.description, " (status ", e.status, "): ", e.message)

"An exception thrown by an observer: the run was stopped and the advance call rethrows it."
struct CallbackError <: Exception
    exception::Any
    backtrace::Vector{Any}
end
function Base.showerror(io::IO, e::CallbackError)
    print(io, "granulargas: an observer threw, the run was stopped: ")
    showerror(io, e.exception)
end

status_text(status) = unsafe_string(gg_status_string(status))
last_error() = unsafe_string(gg_last_error())

# Throw on failure; GG_OK and GG_STOPPED pass (returned).
function check(status::Int32, message::Function = last_error)
    (status == GG_OK || status == GG_STOPPED) && return status
    throw(GranularGasError(status, status_text(status), message()))
end

"Version of the loaded library as a VersionNumber."
version() = VersionNumber(unsafe_string(gg_version_string()))

# ---- configuration ------------------------------------------------------------------

"""
    Config(; fields...)

The defaults (the paper's Fig. 1 system with m = 1), with keyword arguments
setting fields: `Config(mass = 2.0, seed = 20261215)`.
"""
function Config(; kw...)
    c = zeroed(Config)
    check(gg_config_default(c, UInt32(sizeof(Config))))
    for (k, v) in kw
        setfield!(c, k, convert(fieldtype(Config, k), v))
    end
    return c
end

"""
    CollisionModel(; fields...)

The default collision model, fields set by keyword.
"""
function CollisionModel(; kw...)
    m = zeroed(CollisionModel)
    check(gg_collision_model_default(m, UInt32(sizeof(CollisionModel))))
    for (k, v) in kw
        setfield!(m, k, convert(fieldtype(CollisionModel, k), v))
    end
    return m
end

# ---- simulations ----------------------------------------------------------------------

"""
One registered observer: the user's function, the simulation, and what it
receives. Its address is the C callback's user_data; the Sim keeps it alive
while it is registered.
"""
mutable struct Observer
    f::Any
    sim::Any          # the Sim (typed Any: Sim is defined below)
    copy::Bool        # hand the callback copies instead of views of C memory
end

"""
    Sim(config = Config())

A simulation; destroyed by `close(sim)` or by the garbage collector.
"""
mutable struct Sim
    ptr::Ptr{Cvoid}
    observers::Dict{Int64,Observer}   # keep user_data objects alive while registered
    pending::Union{Nothing,CallbackError}
    law::Union{Nothing,Base.RefValue{Any}}  # the host restitution law's user_data, kept alive
    function Sim(ptr::Ptr{Cvoid})
        s = new(ptr, Dict{Int64,Observer}(), nothing, nothing)
        finalizer(destroy_quietly, s)
        return s
    end
end

# Finalizers must not throw; close() is the checked way.
function destroy_quietly(s)
    s.ptr == C_NULL || gg_sim_destroy(s.ptr)
    s.ptr = C_NULL
    return nothing
end

function Sim(c::Config = Config())
    out = Ref{Ptr{Cvoid}}(C_NULL)
    check(gg_sim_create(c, out))
    return Sim(out[])
end

function Base.close(s::Sim)
    if s.ptr != C_NULL
        check(gg_sim_destroy(s.ptr), () -> sim_error(s))
        s.ptr = C_NULL
        empty!(s.observers)
    end
    return nothing
end

function handle(s::Sim)
    s.ptr == C_NULL && throw(GranularGasError(GG_ERR_NULL_POINTER, status_text(GG_ERR_NULL_POINTER),
                                              "the simulation was closed"))
    return s.ptr
end

sim_error(s::Sim) = unsafe_string(gg_sim_last_error(s.ptr))
"Message of the last failing call on this simulation."
last_error(s::Sim) = sim_error(s)
checks(s::Sim, status::Int32) = check(status, () -> sim_error(s))

# After an advance: an observer's exception is rethrown here, whatever the status.
function finish_advance(s::Sim, status::Int32)
    if s.pending !== nothing
        e = s.pending
        s.pending = nothing
        throw(e)
    end
    return checks(s, status) == GG_OK
end

"Run until time t_end. True when it got there, false when an observer stopped it."
advance_until!(s::Sim, t_end::Real) = finish_advance(s, gg_sim_advance_until(handle(s), Float64(t_end)))
"Run for a span of time."
advance_time!(s::Sim, duration::Real) = finish_advance(s, gg_sim_advance_time(handle(s), Float64(duration)))
"Run for `count` more collisions."
advance_collisions!(s::Sim, count::Integer) = finish_advance(s, gg_sim_advance_collisions(handle(s), Int64(count)))
"Run for `count` more events (collisions and kicks)."
advance_events!(s::Sim, count::Integer) = finish_advance(s, gg_sim_advance_events(handle(s), Int64(count)))

function stats(s::Sim)
    st = zeroed(Stats)
    check(gg_stats_init(st, UInt32(sizeof(Stats))))
    checks(s, gg_sim_get_stats(handle(s), st))
    return st
end

function config(s::Sim)
    c = Config()
    checks(s, gg_sim_get_config(handle(s), c))
    return c
end

"Positions as a 2 x N matrix (a fresh array)."
function positions(s::Sim)
    n = stats(s).n_particles
    xy = Matrix{Float64}(undef, 2, n)
    checks(s, gg_sim_get_positions(handle(s), xy, 2n))
    return xy
end

"Velocities as a 2 x N matrix; `com = true` for the centre-of-mass frame."
function velocities(s::Sim; com::Bool = false)
    n = stats(s).n_particles
    v = Matrix{Float64}(undef, 2, n)
    checks(s, gg_sim_get_velocities(handle(s), com ? GG_FRAME_COM : GG_FRAME_LAB, v, 2n))
    return v
end

"Positions and velocities (2 x count each) of disks first .. first + count - 1 (0-based, as in C)."
function disks(s::Sim, first::Integer, count::Integer; com::Bool = false)
    xy = Matrix{Float64}(undef, 2, count)
    v = Matrix{Float64}(undef, 2, count)
    checks(s, gg_sim_get_disks(handle(s), Int64(first), Int64(count), com ? GG_FRAME_COM : GG_FRAME_LAB,
                               xy, v, 2 * Int64(count)))
    return xy, v
end

set_positions!(s::Sim, xy::AbstractMatrix{<:Real}) =
    (a = Matrix{Float64}(xy); checks(s, gg_sim_set_positions(handle(s), a, length(a))); s)
set_velocities!(s::Sim, v::AbstractMatrix{<:Real}) =
    (a = Matrix{Float64}(v); checks(s, gg_sim_set_velocities(handle(s), a, length(a))); s)

"Check the state; returns the worst relative overlap 1 - d / sigma (0 if none)."
function validate(s::Sim)
    w = Ref{Float64}(0.0)
    checks(s, gg_sim_validate(handle(s), w))
    return w[]
end

function collision_model(s::Sim)
    m = CollisionModel()
    checks(s, gg_sim_get_collision_model(handle(s), m))
    return m
end
set_collision_model!(s::Sim, m::CollisionModel) = (checks(s, gg_sim_set_collision_model(handle(s), m)); s)

# ---- checkpoints ----------------------------------------------------------------------

"The checkpoint as bytes."
function save_buffer(s::Sim)
    n = Ref{Int64}(0)
    checks(s, gg_sim_checkpoint_size(handle(s), n))
    buf = Vector{UInt8}(undef, n[])
    written = Ref{Int64}(0)
    checks(s, gg_sim_save_buffer(handle(s), buf, n[], written))
    return resize!(buf, written[])
end
"Write a checkpoint file (atomically)."
save(s::Sim, path::AbstractString) = (checks(s, gg_sim_save_file(handle(s), path)); s)

"A simulation from checkpoint bytes."
function load_buffer(bytes::AbstractVector{UInt8})
    buf = Vector{UInt8}(bytes)
    out = Ref{Ptr{Cvoid}}(C_NULL)
    check(gg_sim_create_from_buffer(buf, length(buf), out))
    return Sim(out[])
end
"A simulation from a checkpoint file."
function load(path::AbstractString)
    out = Ref{Ptr{Cvoid}}(C_NULL)
    check(gg_sim_create_from_file(path, out))
    return Sim(out[])
end

# ---- observers ------------------------------------------------------------------------
# One trampoline per record type, made into C function pointers at load time
# (__init__). No closure crosses into C: the Observer object is the
# user_data. A Julia exception must not unwind through C frames: it is
# stored on the Sim, the run is stopped (GG_STOP), and the advance call
# rethrows it as a CallbackError.

const COLLISION_TRAMPOLINE = Ref{Ptr{Cvoid}}(C_NULL)
const DETAIL_TRAMPOLINE = Ref{Ptr{Cvoid}}(C_NULL)
const KICK_TRAMPOLINE = Ref{Ptr{Cvoid}}(C_NULL)
const SAMPLE_TRAMPOLINE = Ref{Ptr{Cvoid}}(C_NULL)
const RECORD_TRAMPOLINE = Ref{Ptr{Cvoid}}(C_NULL)
const RESTITUTION_TRAMPOLINE = Ref{Ptr{Cvoid}}(C_NULL)

callback_value(r) = r === :stop ? GG_STOP : GG_CONTINUE

function deliver(user::Ptr{Cvoid}, events::Ptr{T}, count::Int64)::Int32 where {T}
    obs = unsafe_pointer_to_objref(user)::Observer
    try
        view = unsafe_wrap(Array, events, count; own = false)
        return callback_value(obs.f(obs.copy ? copy(view) : view))
    catch e
        obs.sim.pending = CallbackError(e, catch_backtrace())
        return GG_STOP
    end
end

collision_trampoline(user::Ptr{Cvoid}, ::Ptr{Cvoid}, ev::Ptr{CollisionEvent}, n::Int64)::Int32 =
    deliver(user, ev, n)
detail_trampoline(user::Ptr{Cvoid}, ::Ptr{Cvoid}, ev::Ptr{CollisionDetail}, n::Int64)::Int32 =
    deliver(user, ev, n)
kick_trampoline(user::Ptr{Cvoid}, ::Ptr{Cvoid}, ev::Ptr{KickEvent}, n::Int64)::Int32 = deliver(user, ev, n)
record_trampoline(user::Ptr{Cvoid}, ::Ptr{Cvoid}, ev::Ptr{CollisionRecord}, n::Int64)::Int32 =
    deliver(user, ev, n)

# A restitution law given as a Julia function f(impact, e, beta) -> (e, beta);
# user_data is a Ref{Any} holding it (set_restitution_law!). An exception is
# the law's failure (non-zero): the advance reports GG_ERR_CALLBACK_FAILED.
function restitution_trampoline(user::Ptr{Cvoid}, impact::Ptr{Impact}, normal::Ptr{Float64},
                                tangential::Ptr{Float64})::Int32
    try
        f = (unsafe_pointer_to_objref(user)::Base.RefValue{Any})[]
        e, beta = f(unsafe_load(impact), unsafe_load(normal), unsafe_load(tangential))
        unsafe_store!(normal, Float64(e))
        unsafe_store!(tangential, Float64(beta))
        return GG_CONTINUE
    catch
        return Int32(-1)
    end
end

function sample_trampoline(user::Ptr{Cvoid}, ::Ptr{Cvoid}, sample::Ptr{SampleEvent})::Int32
    obs = unsafe_pointer_to_objref(user)::Observer
    try
        return callback_value(obs.f(obs.sim, unsafe_load(sample)))
    catch e
        obs.sim.pending = CallbackError(e, catch_backtrace())
        return GG_STOP
    end
end

function __init__()
    # The C library's int64_t is Julia's Int only on a 64-bit Julia (where
    # the checker, tools/check_binding.py, accepts Int for it).
    Sys.WORD_SIZE == 64 || error("GranularGas needs a 64-bit Julia")
    COLLISION_TRAMPOLINE[] = @cfunction(collision_trampoline, Int32,
                                        (Ptr{Cvoid}, Ptr{Cvoid}, Ptr{CollisionEvent}, Int64))
    DETAIL_TRAMPOLINE[] = @cfunction(detail_trampoline, Int32,
                                     (Ptr{Cvoid}, Ptr{Cvoid}, Ptr{CollisionDetail}, Int64))
    KICK_TRAMPOLINE[] = @cfunction(kick_trampoline, Int32, (Ptr{Cvoid}, Ptr{Cvoid}, Ptr{KickEvent}, Int64))
    SAMPLE_TRAMPOLINE[] = @cfunction(sample_trampoline, Int32, (Ptr{Cvoid}, Ptr{Cvoid}, Ptr{SampleEvent}))
    RECORD_TRAMPOLINE[] = @cfunction(record_trampoline, Int32,
                                     (Ptr{Cvoid}, Ptr{Cvoid}, Ptr{CollisionRecord}, Int64))
    RESTITUTION_TRAMPOLINE[] = @cfunction(restitution_trampoline, Int32,
                                          (Ptr{Cvoid}, Ptr{Impact}, Ptr{Float64}, Ptr{Float64}))
    return nothing
end

# record_size > 0: register_call takes the record's size before the callback
# (gg_sim_observe_collision_records).
function register(register_call::Function, s::Sim, f, trampoline::Ptr{Cvoid};
                  batch::Integer = 1, copy::Bool = false, interval::Real = 0.1, start::Real = NaN,
                  record_size::Integer = 0)
    obs = Observer(f, s, copy)
    def = zeroed(ObserverDef)
    check(gg_observer_def_default(def, UInt32(sizeof(ObserverDef))))
    def.user_data = pointer_from_objref(obs)
    def.batch_size = batch
    def.sample_interval = interval
    def.sample_start = start
    id = Ref{Int64}(0)
    GC.@preserve obs checks(s, record_size > 0 ?
                                register_call(handle(s), def, UInt32(record_size), trampoline, id) :
                                register_call(handle(s), def, trampoline, id))
    s.observers[id[]] = obs
    return id[]
end

"""
    observe_collisions!(f, sim; batch = 1, copy = false) -> id

`f(events::Vector{CollisionEvent})` after each collision (or batch of
`batch`). Without `copy = true`, `events` is a view of C memory valid only
during the call: `copy(events)` what must outlive it. Return `:stop` to stop
the run; anything else continues. An exception stops the run and is
rethrown, as a CallbackError, by the advance call.
"""
observe_collisions!(f, s::Sim; batch::Integer = 1, copy::Bool = false) =
    register(gg_sim_observe_collisions, s, f, COLLISION_TRAMPOLINE[]; batch = batch, copy = copy)

"As observe_collisions!, with CollisionDetail records."
observe_collision_details!(f, s::Sim; batch::Integer = 1, copy::Bool = false) =
    register(gg_sim_observe_collision_details, s, f, DETAIL_TRAMPOLINE[]; batch = batch, copy = copy)

"`f(events::Vector{KickEvent})` after each kick (or batch); as observe_collisions!."
observe_kicks!(f, s::Sim; batch::Integer = 1, copy::Bool = false) =
    register(gg_sim_observe_kicks, s, f, KICK_TRAMPOLINE[]; batch = batch, copy = copy)

"""
    observe_samples!(f, sim; interval, start = NaN) -> id

`f(sim, sample::SampleEvent)` at start, start + interval, ...; read the
state with positions(sim), velocities(sim), stats(sim) inside.
"""
observe_samples!(f, s::Sim; interval::Real, start::Real = NaN) =
    register(gg_sim_observe_samples, s, f, SAMPLE_TRAMPOLINE[]; interval = interval, start = start)

"""
    observe_collision_records!(f, sim; batch = 1, copy = false) -> id

As observe_collisions!, with CollisionRecord records: the detailed record,
the species of both disks and, for rough disks, their spins before and after.
"""
observe_collision_records!(f, s::Sim; batch::Integer = 1, copy::Bool = false) =
    register(gg_sim_observe_collision_records, s, f, RECORD_TRAMPOLINE[]; batch = batch, copy = copy,
             record_size = sizeof(CollisionRecord))

"""
    set_restitution_law!(f, sim) -> sim
    set_restitution_law!(nothing, sim) -> sim

The host's restitution law of GG_RESTITUTION_HOST: `f(impact::Impact, e, beta)`
returns `(e, beta)` for one impact, before it happens (e in [0, 1], beta in
[-1, 1]). An exception, or a value out of range, fails the advance
(GG_ERR_CALLBACK_FAILED) with the state as before the impact. `nothing`
removes the law.
"""
function set_restitution_law!(f, s::Sim)
    if f === nothing
        checks(s, gg_sim_set_restitution_callback(handle(s), C_NULL, C_NULL))
        s.law = nothing
        return s
    end
    law = Ref{Any}(f)
    GC.@preserve law checks(s, gg_sim_set_restitution_callback(handle(s), RESTITUTION_TRAMPOLINE[],
                                                               pointer_from_objref(law)))
    s.law = law
    return s
end

function remove_observer!(s::Sim, id::Integer)
    checks(s, gg_sim_remove_observer(handle(s), Int64(id)))
    delete!(s.observers, Int64(id))
    return s
end

# ---- measurements ---------------------------------------------------------------------

const KINDS = Dict(:energy => GG_MEASURE_ENERGY, :collision_rate => GG_MEASURE_COLLISION_RATE,
                   :snapshots => GG_MEASURE_SNAPSHOTS, :dissipation_places => GG_MEASURE_DISSIPATION_PLACES,
                   :velocity => GG_MEASURE_VELOCITY, :correlations => GG_MEASURE_CORRELATIONS,
                   :structure => GG_MEASURE_STRUCTURE, :dissipated_energy => GG_MEASURE_DISSIPATED_ENERGY,
                   :tracers => GG_MEASURE_TRACERS, :repeats => GG_MEASURE_REPEATS,
                   :place_windows => GG_MEASURE_PLACE_WINDOWS)

"A built-in measurement; closed by `close(m)` or the garbage collector."
mutable struct Measure
    ptr::Ptr{Cvoid}
    sim::Union{Sim,Nothing}   # keeps the simulation alive as long as the measurement
    function Measure(ptr::Ptr{Cvoid}, sim)
        m = new(ptr, sim)
        finalizer(measure_destroy_quietly, m)
        return m
    end
end

function measure_def(kind::Symbol, kw)
    d = zeroed(MeasureDef)
    check(gg_measure_def_default(d, KINDS[kind], UInt32(sizeof(MeasureDef))))
    particles = nothing
    for (k, v) in kw
        if k === :particles
            particles = Vector{Int64}(v)   # copied by the library at creation
            d.particle_count = length(particles)
        else
            setfield!(d, k, convert(fieldtype(MeasureDef, k), v))
        end
    end
    return d, particles
end

"""
    Measure(sim, :energy; interval = 0.05, fit_max = 20.0)

Attach a built-in measurement; keyword arguments set gg_measure_def fields
(`particles` takes a vector of 0-based disk indices).
"""
function Measure(s::Sim, kind::Symbol; kw...)
    d, particles = measure_def(kind, kw)
    out = Ref{Ptr{Cvoid}}(C_NULL)
    GC.@preserve particles begin
        particles === nothing || (d.particles = pointer(particles))
        checks(s, gg_measure_create(handle(s), d, out))
    end
    return Measure(out[], s)
end

"""
    Measure(config, :velocity; fields...)

A detached measurement, fed with feed_collisions!, feed_kicks! and feed_sample!.
"""
function Measure(c::Config, kind::Symbol; kw...)
    d, particles = measure_def(kind, kw)
    out = Ref{Ptr{Cvoid}}(C_NULL)
    GC.@preserve particles begin
        particles === nothing || (d.particles = pointer(particles))
        check(gg_measure_create_detached(c, d, out))
    end
    return Measure(out[], nothing)
end

function measure_destroy_quietly(m)
    m.ptr == C_NULL || gg_measure_destroy(m.ptr)
    m.ptr = C_NULL
    return nothing
end

function Base.close(m::Measure)
    if m.ptr != C_NULL
        check(gg_measure_destroy(m.ptr))
        m.ptr = C_NULL
    end
    return nothing
end

function handle(m::Measure)
    m.ptr == C_NULL && throw(GranularGasError(GG_ERR_NULL_POINTER, status_text(GG_ERR_NULL_POINTER),
                                              "the measurement was closed"))
    return m.ptr
end

detach!(m::Measure) = (check(gg_measure_detach(handle(m))); m)
reset!(m::Measure) = (check(gg_measure_reset(handle(m))); m)

"The names of the results of this measurement."
function result_names(m::Measure)
    n = Ref{Int64}(0)
    check(gg_measure_result_count(handle(m), n))
    names = String[]
    for k in 0:n[]-1
        p = Ref{Ptr{UInt8}}(C_NULL)
        check(gg_measure_get_result_name(handle(m), k, p))
        push!(names, unsafe_string(p[]))
    end
    return names
end

"The name of result `index` (0-based), by the status-less call (nothing for a bad index)."
function result_name(m::Measure, index::Integer)
    p = gg_measure_result_name(handle(m), Int64(index))
    return p == C_NULL ? nothing : unsafe_string(p)
end

"A result array by name (a fresh vector)."
function result(m::Measure, name::AbstractString)
    n = Ref{Int64}(0)
    check(gg_measure_get(handle(m), name, C_NULL, 0, n))
    v = Vector{Float64}(undef, n[])
    check(gg_measure_get(handle(m), name, v, n[], n))
    return v
end

"A scalar result by name."
function scalar(m::Measure, name::AbstractString)
    v = Ref{Float64}(0.0)
    check(gg_measure_get_scalar(handle(m), name, v))
    return v[]
end

feed_collisions!(m::Measure, events::Vector{CollisionEvent}) =
    (check(gg_measure_feed_collisions(handle(m), events, length(events))); m)
feed_kicks!(m::Measure, events::Vector{KickEvent}) =
    (check(gg_measure_feed_kicks(handle(m), events, length(events))); m)
function feed_sample!(m::Measure, time::Real, xy::AbstractMatrix{<:Real}, v::AbstractMatrix{<:Real})
    a, b = Matrix{Float64}(xy), Matrix{Float64}(v)
    length(a) == length(b) || throw(GranularGasError(GG_ERR_ARRAY_LENGTH, status_text(GG_ERR_ARRAY_LENGTH),
                                                     "positions and velocities differ in size"))
    check(gg_measure_feed_sample(handle(m), Float64(time), a, b, length(a)))
    return m
end

"Subtract a baseline measurement's S(k) (nothing removes it)."
set_baseline!(m::Measure, baseline::Union{Measure,Nothing}) =
    (check(gg_measure_set_baseline(handle(m), baseline === nothing ? C_NULL : handle(baseline))); m)

# ---- fits -------------------------------------------------------------------------------

function run_fit(call, a, b, err)
    length(a) == length(b) && (err === nothing || length(err) == length(a)) ||
        throw(GranularGasError(GG_ERR_ARRAY_LENGTH, status_text(GG_ERR_ARRAY_LENGTH), "arrays differ in length"))
    f = zeroed(Fit)
    check(gg_fit_init(f, UInt32(sizeof(Fit))))
    x, y = Vector{Float64}(a), Vector{Float64}(b)
    e = err === nothing ? nothing : Vector{Float64}(err)
    check(call(x, y, e === nothing ? Ptr{Float64}(C_NULL) : e, length(x), f))
    return f
end

"Fit gamma(eps) = gamma0 + gamma1 / (1 - eps)^c (the paper's eq. 8); params = (gamma0, gamma1, c)."
fit_collision_rate(eps, gamma; errors = nothing) = run_fit(gg_fit_collision_rate, eps, gamma, errors)
"Fit y = c0 x^lambda; params = (c0, lambda)."
fit_power_law(x, y; errors = nothing) = run_fit(gg_fit_power_law, x, y, errors)

end # module
