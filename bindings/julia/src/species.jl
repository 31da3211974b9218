# SPDX-License-Identifier: GPL-3.0-or-later
# Mixtures, rough disks and restitutions: creating a mixture, its species,
# spins, a pair's restitution and the host's restitution law. Included by
# GranularGas.jl, in module GranularGas.

# A per-species argument as the C library reads it: nothing (C_NULL), or
# exactly `n` values, checked here so that C never reads past an array.
function species_values(::Type{T}, x, n::Integer, name::String) where {T}
    x === nothing && return nothing
    v = Vector{T}(vec(collect(x)))
    length(v) == n || throw(GranularGasError(GG_ERR_ARRAY_LENGTH, status_text(GG_ERR_ARRAY_LENGTH),
                                             "$name must have $n values, not $(length(v))"))
    return v
end
values_pointer(::Type{T}, v) where {T} = v === nothing ? Ptr{T}(C_NULL) : pointer(v)

"""
    mixture(config = Config(); counts = nothing, species = nothing, diameters = nothing,
            masses = nothing, inertia = nothing, kick_amplitudes = nothing,
            pair_restitution = nothing) -> Sim

A simulation of a mixture (gg_sim_create_mixture): `counts[s]` disks of
species s - 1 (disk ids in order of species), or each disk's species
(0-based) in `species`; per-species diameters and masses (units of the
configuration's sigma and m), inertia q, absolute kick amplitudes; the S x S
symmetric `pair_restitution` table (NaN: the pair follows
config.restitution). Lengths are checked before the C call
(GG_ERR_ARRAY_LENGTH); values by the library, which names the field.
"""
function mixture(c::Config = Config(); counts = nothing, species = nothing, diameters = nothing,
                 masses = nothing, inertia = nothing, kick_amplitudes = nothing, pair_restitution = nothing)
    # S: the counts' length, else enough species for every disk's and array's.
    n = counts !== nothing ? length(counts) : (species === nothing ? 0 : Int(maximum(species; init = -1)) + 1)
    if counts === nothing
        for x in (diameters, masses, inertia, kick_amplitudes)
            x === nothing || (n = max(n, length(x)))
        end
    end
    species === nothing || length(species) == c.n_particles ||
        throw(GranularGasError(GG_ERR_ARRAY_LENGTH, status_text(GG_ERR_ARRAY_LENGTH),
                               "species must have n_particles = $(c.n_particles) values, not $(length(species))"))
    cs = counts === nothing ? nothing : Vector{Int64}(counts)
    sp = species === nothing ? nothing : Vector{Int32}(species)
    d = species_values(Float64, diameters, n, "diameters")
    m = species_values(Float64, masses, n, "masses")
    q = species_values(Float64, inertia, n, "inertia")
    a = species_values(Float64, kick_amplitudes, n, "kick_amplitudes")
    pair_restitution === nothing || size(pair_restitution) == (n, n) ||
        throw(GranularGasError(GG_ERR_ARRAY_LENGTH, status_text(GG_ERR_ARRAY_LENGTH),
                               "pair_restitution must be $n x $n"))
    r = species_values(Float64, pair_restitution, n * n, "pair_restitution")  # symmetric: either order
    mix = zeroed(Mixture)
    check(gg_mixture_default(mix, UInt32(sizeof(Mixture))))
    mix.species_count = Int32(n)
    out = Ref{Ptr{Cvoid}}(C_NULL)
    GC.@preserve cs sp d m q a r begin
        mix.counts = values_pointer(Int64, cs)
        mix.species = values_pointer(Int32, sp)
        mix.diameters = values_pointer(Float64, d)
        mix.masses = values_pointer(Float64, m)
        mix.inertia = values_pointer(Float64, q)
        mix.kick_amplitudes = values_pointer(Float64, a)
        mix.restitution = values_pointer(Float64, r)
        check(gg_sim_create_mixture(c, mix, out))
    end
    return Sim(out[])
end

"The number of species S (1 for a simulation made by Sim(config))."
function species_count(s::Sim)
    n = Ref{Int32}(0)
    checks(s, gg_sim_get_species_count(handle(s), n))
    return Int(n[])
end

"Every disk's species (0-based, as in C), N values."
function species(s::Sim)
    v = Vector{Int32}(undef, stats(s).n_particles)
    checks(s, gg_sim_get_species(handle(s), v, length(v)))
    return v
end

"Species `k`'s (0-based) count, diameter, mass, inertia and kick amplitude."
function species_info(s::Sim, k::Integer)
    info = zeroed(SpeciesInfo)
    check(gg_species_info_init(info, UInt32(sizeof(SpeciesInfo))))
    checks(s, gg_sim_get_species_info(handle(s), Int32(k), info))
    return info
end

"Every disk's spin (radians per time unit, counter-clockwise), N values; 0 for smooth disks."
function angular_velocities(s::Sim)
    w = Vector{Float64}(undef, stats(s).n_particles)
    checks(s, gg_sim_get_angular_velocities(handle(s), w, length(w)))
    return w
end
set_angular_velocities!(s::Sim, w::AbstractVector{<:Real}) =
    (a = Vector{Float64}(w); checks(s, gg_sim_set_angular_velocities(handle(s), a, length(a))); s)

"""
    pair_restitution(sim, a, b) -> e

The normal restitution of collisions between species a and b (0-based)
under GG_RESTITUTION_CONSTANT: the pair's own, or the collision model's.
"""
function pair_restitution(s::Sim, a::Integer, b::Integer)
    e = Ref{Float64}(NaN)
    checks(s, gg_sim_get_pair_restitution(handle(s), Int32(a), Int32(b), e))
    return e[]
end

"""
    set_pair_restitution!(sim, a, b, e) -> sim

Give the pair of species (a, b) (both orders) its own normal restitution e
in [0, 1] for the rest of the run, or NaN to let it follow the collision
model's again. On an error (GranularGasError, GG_ERR_OUT_OF_RANGE naming
`restitution` or the species) nothing changes.
"""
set_pair_restitution!(s::Sim, a::Integer, b::Integer, e::Real) =
    (checks(s, gg_sim_set_pair_restitution(handle(s), Int32(a), Int32(b), Float64(e))); s)

"""
    set_restitution_law!(f, sim) -> sim
    set_restitution_law!(nothing, sim) -> sim

The host's restitution law of GG_RESTITUTION_HOST: `f(impact::Impact, e, beta)`
returns `(e, beta)`, or just `e` (beta unchanged), for one impact, before it
happens (e in [0, 1], beta in [-1, 1]; on entry e is config.restitution and
beta the model's). An answer out of range or NaN fails the advance with a
GranularGasError (GG_ERR_CALLBACK_FAILED, the library's message naming the
value and the collision); an exception in `f` fails it too and is rethrown
by the advance as a CallbackError. Either way that collision has not
happened, and the next advance asks again. `nothing` removes the law.
"""
function set_restitution_law!(f, s::Sim)
    if f === nothing
        checks(s, gg_sim_set_restitution_callback(handle(s), C_NULL, C_NULL))
        s.law = nothing
        return s
    end
    law = Law(f, s)
    GC.@preserve law checks(s, gg_sim_set_restitution_callback(handle(s), RESTITUTION_TRAMPOLINE[],
                                                               pointer_from_objref(law)))
    s.law = law
    return s
end
