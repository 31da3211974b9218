#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python side of the bindings' cost per event (bench/bindings_cost.py):
the same run as bench/bench_binding_cost.c, through the granulargas package.
Usage: observer_cost.py bare|BATCH COLLISIONS"""
import sys
import time

import granulargas as gg

mode, collisions = sys.argv[1], int(sys.argv[2])
with gg.Sim(mass=2.0) as sim:
    sim.advance_time(2.0)
    total = [0.0]
    if mode != "bare":
        def on_collisions(ev):
            total[0] += ev["energy_dissipated"].sum()
        sim.observe_collisions(on_collisions, batch_size=int(mode))
    t0 = time.process_time()
    sim.advance_collisions(collisions)
    t1 = time.process_time()
print(f"{t1 - t0:.9f}\t{collisions}\t{total[0]!r}")
