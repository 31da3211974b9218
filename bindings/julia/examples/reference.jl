# SPDX-License-Identifier: GPL-3.0-or-later
# The reference scenario (bindings/reference/reference_scenario.c) in Julia:
# the paper's Fig. 1 system with m = 2, seed 20261215, 20000 collisions; a
# collision observer in batches of 64 summing the energy dissipated and
# histogramming the normal speed (40 bins of 0.005, plus overflow), and the
# built-in velocity measurement sampled every 0.05. Prints the same
# "name value" lines as the C program (reals with 17 significant digits).
# NEVER RUN (no Julia where it was written):
#   GRANULARGAS_LIB=build/libgranulargas.so julia --project=bindings/julia bindings/julia/examples/reference.jl
using GranularGas
using Printf

const BINS = 40
const BIN_WIDTH = 0.005

sim = Sim(Config(mass = 2.0, seed = 20261215))
observed = Ref(0)
dissipated = Ref(0.0)
histogram = zeros(Int, BINS + 1)          # the last bin: normal_speed >= BINS * BIN_WIDTH
observe_collisions!(sim; batch = 64) do events
    for e in events                       # a view of C memory, used only during the call
        observed[] += 1
        dissipated[] += e.energy_dissipated
        histogram[min(floor(Int, e.normal_speed / BIN_WIDTH), BINS) + 1] += 1
    end
    return :continue
end
velocity = Measure(sim, :velocity; interval = 0.05)
advance_collisions!(sim, 20000)

s = stats(sim)
line(name, x::Integer) = println(name, " ", x)
line(name, x::Float64) = println(name, " ", @sprintf("%.17g", x))
line("time", s.time)
line("collisions", s.collisions)
line("kicks", s.kicks)
line("kinetic_energy_com", s.kinetic_energy_com)
line("energy_injected", s.energy_injected)
line("energy_dissipated", s.energy_dissipated)
line("observed_collisions", observed[])
line("mean_dissipated_per_collision", dissipated[] / observed[])
for b in 0:BINS
    line("normal_speed_hist_$b", histogram[b+1])
end
for name in ("T_g", "T_g_error", "a2", "a2_error", "kurtosis", "kurtosis_error")
    line(name, scalar(velocity, name))
end
close(velocity)
close(sim)
