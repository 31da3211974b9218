# SPDX-License-Identifier: GPL-3.0-or-later
# The host's restitution law. Included by GranularGas.jl, in module GranularGas.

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
