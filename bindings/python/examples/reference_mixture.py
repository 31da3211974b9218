#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The mixture reference scenario (bindings/reference/reference_mixture.c)
in Python: a driven binary mixture of 256 + 256 rough disks (diameters
1 : 1.4, masses 1 : 2, q = 0.4 and 0.5, kick amplitudes 0.001 and 0.0008,
pair restitutions 0.9 / 0.8 / 0.7, beta = 0.5, no rotation) from seed
20261224, 10000 collisions, a collision-record observer (batches of 64)
counting the collisions, summing the energy dissipated per pair of species
and the change of spin per ordered pair, and the built-in species
measurement. Prints the same "name value" lines as the C program."""
import granulargas as gg

S = 2
collisions = [[0] * S for _ in range(S)]
dissipated = [[0.0] * S for _ in range(S)]
spin_change = [[0.0] * S for _ in range(S)]


def on_records(records):
    # Record by record, as Python floats: the C program's order of the sums.
    columns = ("species_i", "species_j", "wi_before", "wi_after", "wj_before", "wj_after")
    energies = records["detail"]["event"]["energy_dissipated"].tolist()
    for e, (a, b, wib, wia, wjb, wja) in zip(energies, zip(*(records[c].tolist() for c in columns))):
        lo, hi = min(a, b), max(a, b)
        collisions[lo][hi] += 1
        dissipated[lo][hi] += e
        spin_change[a][b] += wia - wib
        spin_change[b][a] += wja - wjb


with gg.Sim.mixture([256, 256], diameters=[1.0, 1.4], masses=[1.0, 2.0], inertia=[0.4, 0.5],
                    kick_amplitudes=[0.001, 0.0008], pair_restitution=[[0.9, 0.8], [0.8, 0.7]],
                    n_particles=512, rotation_max=0.0, tangential_restitution=0.5, seed=20261224) as sim:
    sim.observe_collision_records(on_records, batch_size=64)
    species = sim.measure(gg.Kind.SPECIES, interval=0.05)
    sim.advance_collisions(10000)

    s = sim.stats()
    print(f"time {s.time!r}")
    print(f"collisions {s.collisions}")
    print(f"kicks {s.kicks}")
    print(f"kinetic_energy {s.kinetic_energy!r}")
    print(f"rotational_energy {s.rotational_energy!r}")
    print(f"energy_injected {s.energy_injected!r}")
    print(f"energy_dissipated {s.energy_dissipated!r}")
    for a in range(S):
        for b in range(a, S):
            print(f"collisions_{a}{b} {collisions[a][b]}")
            print(f"dissipated_{a}{b} {dissipated[a][b]!r}")
    for a in range(S):
        for b in range(S):
            print(f"spin_change_{a}{b} {spin_change[a][b]!r}")
    for name in ["T_mean", "T_mean_error", "T_rot_mean", "T_rot_mean_error", "T_ratio", "a2", "collision_rate"]:
        for k, v in enumerate(species.get(name).tolist()):
            print(f"{name}_{k} {v!r}")
