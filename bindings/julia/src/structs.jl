# SPDX-License-Identifier: GPL-3.0-or-later
# The C structs, field for field. Included by GranularGas.jl, in module GranularGas.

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
    boundary_x::Int32
    boundary_y::Int32
    wall_restitution::Float64
    wall_elastic_speed::Float64
    gravity_x::Float64
    gravity_y::Float64
    vibrating_wall::Int32
    vibration_path::Int32
    vibration_amplitude::Float64
    vibration_frequency::Float64
    vibration_phase::Float64
    threads::Int32
    rotation_draws::Int32
    shear_rate::Float64
    wall_tangential_restitution::Float64
end

"gg_stats: counters and energies (0.4 layout)."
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
    wall_collisions::Int64
    energy_dissipated_walls::Float64
    energy_injected_walls::Float64
    potential_energy::Float64
    energy_injected_shear::Float64
end

"gg_shear_stress: the stress, temperature and boundary work of a sheared gas (0.4)."
mutable struct ShearStress
    struct_size::UInt32
    reserved0::UInt32
    time::Float64
    shear_rate::Float64
    offset::Float64
    temperature::Float64
    kinetic::NTuple{4,Float64}
    collisional::NTuple{4,Float64}
    since::Float64
    collisions::Int64
    work::Float64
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

"""
gg_wall_event: one collision of a disk with a wall (0.4). Velocities along
the wall's inward normal, then along its tangent with the spin (rough
walls); `wall` a GG_WALL_* value, `flags` GG_WALL_EVENT_* bits; energies
with the disk's mass.
"""
struct WallEvent
    time::Float64
    disk::Int64
    wall::Int32
    flags::UInt32
    x::Float64
    y::Float64
    wall_velocity::Float64
    normal_velocity_before::Float64
    normal_velocity_after::Float64
    restitution::Float64
    energy_dissipated::Float64
    energy_injected::Float64
    tangential_velocity_before::Float64
    tangential_velocity_after::Float64
    spin_before::Float64
    spin_after::Float64
    tangential_restitution::Float64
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
    axis::Int32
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
