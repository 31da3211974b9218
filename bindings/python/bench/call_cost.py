#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""What a call costs the Python binding on top of the C call (not a test):
the raw ctypes call, advance_time(0) with and without the Ctrl-C handling
(set_interrupt_handling), advance_collisions(1), and stats(); CPU time per
call, the median of 7 rounds of `calls` calls each. With an older package
(no set_interrupt_handling) the rows it cannot run are left out.
Usage: call_cost.py [calls]"""
import statistics
import sys
import time

import granulargas as gg
from granulargas import _capi as C

calls = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
sim = gg.Sim(n_particles=64, seed=1)


def per_call(body):
    rounds = []
    for _ in range(7):
        t0 = time.process_time()
        for _ in range(calls):
            body()
        rounds.append((time.process_time() - t0) / calls)
    return statistics.median(rounds) * 1e6


h = sim.handle
print(f"raw ctypes gg_sim_advance_time(0): {per_call(lambda: C.lib.gg_sim_advance_time(h, 0.0)):.2f} us")
rows = [("advance_time(0)", lambda: sim.advance_time(0.0)),
        ("advance_collisions(1)", lambda: sim.advance_collisions(1)),
        ("stats()", sim.stats)]
if hasattr(gg, "set_interrupt_handling"):
    for on in (True, False):
        gg.set_interrupt_handling(on)
        for name, body in rows[:2]:
            print(f"{name}, Ctrl-C handling {'on' if on else 'off'}: {per_call(body):.2f} us")
    gg.set_interrupt_handling(True)
else:
    for name, body in rows[:2]:
        print(f"{name}: {per_call(body):.2f} us")
print(f"stats(): {per_call(rows[2][1]):.2f} us")
