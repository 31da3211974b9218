#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""What reading the state costs from Python at N = 10^6 (not a test):
positions() after each change of the state, positions() again without a
change, and positions(out=) into the caller's array. Each is timed over
`repeats` calls (median of 7 rounds, process CPU time per call). Run it with
the package on PYTHONPATH and GRANULARGAS_LIB_DIR set; an older package
without out= reports only the first line.
Usage: state_cost.py [N] [repeats]"""
import statistics
import sys
import time

import numpy as np

import granulargas as gg

n = int(sys.argv[1]) if len(sys.argv) > 1 else 10 ** 6
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 20
sim = gg.Sim(n_particles=n, init_positions=gg.InitPositions.SQUARE_LATTICE, drive=gg.Drive.NONE, seed=1)


def per_call(body, change):
    rounds = []
    for _ in range(7):
        total = 0.0
        for _ in range(repeats):
            if change:
                sim.set_velocities(velocities)  # a change of state: no cache
            t0 = time.process_time()
            body()
            total += time.process_time() - t0
        rounds.append(total / repeats)
    return statistics.median(rounds)


velocities = np.array(sim.velocities())
print(f"N = {n}: positions() after a change of state: {per_call(sim.positions, True) * 1e3:.3f} ms per call")
try:
    out = np.empty((n, 2))
    sim.positions(out=out)
except TypeError:
    sys.exit(0)
print(f"N = {n}: positions() without a change: {per_call(sim.positions, False) * 1e6:.3f} us per call")
print(f"N = {n}: positions(out=) after a change: {per_call(lambda: sim.positions(out=out), True) * 1e3:.3f} ms "
      "per call")
