# SPDX-License-Identifier: GPL-3.0-or-later
# A sheared gas (Config shear_rate > 0, Lees-Edwards boundaries; docs/shear.md): its stress and
# velocity profile. Included by GranularGas.jl, in module GranularGas.

"""
    shear_stress(s::Sim) -> ShearStress

The stress, temperature and boundary work now (gg_sim_get_shear_stress, O(N)): components in the
order xx, xy, yx, yy (x the flow, y the gradient), mass / time^2; `pressure(p)` is kinetic +
collisional. A GranularGasError (GG_ERR_INVALID_ARGUMENT) for a scene without shear.
"""
function shear_stress(s::Sim)
    p = zeroed(ShearStress)
    check(gg_shear_stress_init(p, UInt32(sizeof(ShearStress))))
    checks(s, gg_sim_get_shear_stress(handle(s), p))
    return p
end

"The pressure tensor kinetic + collisional of a ShearStress (xx, xy, yx, yy; yx < 0 under shear)."
pressure(p::ShearStress) = p.kinetic .+ p.collisional

"Start a new collisional average now (ShearStress since)."
reset_shear_stress!(s::Sim) = (checks(s, gg_sim_reset_shear_stress(handle(s))); s)

"""
    velocity_profile(s::Sim, bins) -> (u, counts)

The mean lab-frame velocity of the disks in each of `bins` equal slabs of y, from y = 0 up
(gg_sim_get_velocity_profile): `u` is 2 x bins ((u_x, u_y) per slab, NaN when empty), `counts` the
disks per slab. With shear, u_x is about shear_rate (y - L/2).
"""
function velocity_profile(s::Sim, bins::Integer)
    b = max(Int(bins), 0)
    u = Matrix{Float64}(undef, 2, b)
    counts = Vector{Int64}(undef, b)
    checks(s, gg_sim_get_velocity_profile(handle(s), Int32(bins), u, counts, Int64(2b)))
    return u, counts
end
