#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The reference scenario (bindings/reference/reference_scenario.c) in
Python: the Fig. 1 system with m = 2 from seed 20261215, 20000 collisions, a
host observer (batches of 64) summing the energy dissipated and
histogramming the normal speed, and the built-in velocity measurement.
Prints the same "name value" lines as the C program."""
import numpy as np

import granulargas as gg

BINS, BIN_WIDTH = 40, 0.005
tally = {"collisions": 0, "dissipated": 0.0, "histogram": np.zeros(BINS + 1, dtype=np.int64)}


def on_collisions(events):
    tally["collisions"] += len(events)
    for e in events["energy_dissipated"].tolist():  # one by one: the C program's order of the sum
        tally["dissipated"] += e
    bins = np.minimum((events["normal_speed"] / BIN_WIDTH).astype(np.int64), BINS)
    np.add.at(tally["histogram"], bins, 1)


with gg.Sim(mass=2.0, seed=20261215) as sim:
    sim.observe_collisions(on_collisions, batch_size=64)
    velocity = sim.measure(gg.Kind.VELOCITY, interval=0.05)
    sim.advance_collisions(20000)

    s = sim.stats()
    print(f"time {s.time!r}")
    print(f"collisions {s.collisions}")
    print(f"kicks {s.kicks}")
    print(f"kinetic_energy_com {s.kinetic_energy_com!r}")
    print(f"energy_injected {s.energy_injected!r}")
    print(f"energy_dissipated {s.energy_dissipated!r}")
    print(f"observed_collisions {tally['collisions']}")
    print(f"mean_dissipated_per_collision {tally['dissipated'] / tally['collisions']!r}")
    for b, n in enumerate(tally["histogram"]):
        print(f"normal_speed_hist_{b} {n}")
    for name in ["T_g", "T_g_error", "a2", "a2_error", "kurtosis", "kurtosis_error"]:
        print(f"{name} {velocity.scalar(name)!r}")
