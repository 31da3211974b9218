# SPDX-License-Identifier: GPL-3.0-or-later
# The second reference scenario (bindings/reference/reference_mixture.c) in
# Julia: a driven binary mixture of 256 + 256 rough disks (diameters 1 : 1.4,
# masses 1 : 2, inertia 0.4 and 0.5, kick amplitudes 0.001 and 0.0008, pair
# restitutions 0.9, 0.8, 0.7, beta = 0.5, no Deltour-Barrat rotation, seed
# 20261224), 10000 collisions; a collision-record observer in batches of 64
# that, per pair of species, counts the collisions, sums the energy
# dissipated and the change of spin, and the built-in species measurement
# sampled every 0.05. Prints the same "name value" lines as the C program,
# summed in the same order (reals with 17 significant digits).
# NEVER RUN (no Julia where it was written):
#   GRANULARGAS_LIB=build/libgranulargas.so julia --project=bindings/julia bindings/julia/examples/reference_mixture.jl
using GranularGas
using Printf

sim = mixture(Config(n_particles = 512, rotation_max = 0.0, tangential_restitution = 0.5, seed = 20261224);
              counts = [256, 256], diameters = [1.0, 1.4], masses = [1.0, 2.0], inertia = [0.4, 0.5],
              kick_amplitudes = [0.001, 0.0008], pair_restitution = [0.9 0.8; 0.8 0.7])
# Indexed by species + 1; (a, b) with a <= b for pairs.
collisions = zeros(Int, 2, 2)
dissipated = zeros(2, 2)
spin_change = zeros(2, 2)                 # of the species-a disk in its collisions with species b
observe_collision_records!(sim; batch = 64) do records
    for r in records                      # a view of C memory, used only during the call
        a, b = r.species_i + 1, r.species_j + 1
        lo, hi = min(a, b), max(a, b)
        collisions[lo, hi] += 1
        dissipated[lo, hi] += r.detail.event.energy_dissipated
        spin_change[a, b] += r.wi_after - r.wi_before
        spin_change[b, a] += r.wj_after - r.wj_before
    end
    return :continue
end
species_measure = Measure(sim, :species; interval = 0.05)
advance_collisions!(sim, 10000)

s = stats(sim)
line(name, x::Integer) = println(name, " ", x)
line(name, x::Float64) = println(name, " ", @sprintf("%.17g", x))
line("time", s.time)
line("collisions", s.collisions)
line("kicks", s.kicks)
line("kinetic_energy", s.kinetic_energy)
line("rotational_energy", s.rotational_energy)
line("energy_injected", s.energy_injected)
line("energy_dissipated", s.energy_dissipated)
for a in 1:2, b in a:2
    line("collisions_$(a - 1)$(b - 1)", collisions[a, b])
    line("dissipated_$(a - 1)$(b - 1)", dissipated[a, b])
end
for a in 1:2, b in 1:2
    line("spin_change_$(a - 1)$(b - 1)", spin_change[a, b])
end
for name in ("T_mean", "T_mean_error", "T_rot_mean", "T_rot_mean_error", "T_ratio", "a2", "collision_rate")
    for (k, v) in enumerate(result(species_measure, name))
        line("$(name)_$(k - 1)", v)
    end
end
close(species_measure)
close(sim)
