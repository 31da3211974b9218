#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Cost per collision event of a collision observer, per binding and batch
size (not a test): C (gg_bench_binding_cost), Rust
(bindings/rust/bench/observer_cost.rs) and Python
(bindings/python/bench/observer_cost.py) run the same Fig. 1 system
(N = 1024, m = 2, relaxed for 2 time units) for the same collisions with an
observer summing energy_dissipated, delivered 1, 64 or 1024 events per call,
and without one ("bare"). Each run is its own process; the runs are
interleaved (every language and batch size once per round, the order turned
each round) and timed by the process CPU time of the advance call.
Prints per language and batch size the median and smallest ns per
collision, and the observer's cost: the median minus the bare median.

With --callgrind K each case instead runs once for K collisions under
valgrind's callgrind, collecting only inside the library's advance_count
(what gg_sim_advance_collisions runs; the observer calls included, start-up
and relaxation left out): instructions per collision, which do not depend
on the machine's load.

Usage: bench/bindings_cost.py BUILD_DIR [--rounds R] [--collisions K] [--callgrind K]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(HERE)
MODES = ["bare", "1", "64", "1024"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--collisions", type=int, default=200000)
    ap.add_argument("--callgrind", type=int, default=0)
    a = ap.parse_args()
    build = os.path.abspath(a.build)
    env = dict(os.environ, GRANULARGAS_LIB_DIR=build, LD_LIBRARY_PATH=build,
               PYTHONPATH=os.path.join(SRC, "bindings", "python"))
    cargo = os.path.join(os.path.expanduser("~"), ".cargo", "bin", "cargo")
    subprocess.run([cargo if os.path.exists(cargo) else "cargo", "build", "--offline", "--quiet", "--release",
                    "--example", "observer_cost", "--manifest-path",
                    os.path.join(SRC, "bindings", "rust", "Cargo.toml"), "--target-dir",
                    os.path.join(build, "rust")], env=env, check=True)
    programs = {
        "C": [os.path.join(build, "bench", "gg_bench_binding_cost")],
        "Rust": [os.path.join(build, "rust", "release", "examples", "observer_cost")],
        "Python": ["/usr/bin/python3", os.path.join(SRC, "bindings", "python", "bench", "observer_cost.py")],
    }
    cases = [(lang, mode) for lang in programs for mode in MODES]
    if a.callgrind:
        return instructions(programs, cases, a.callgrind, env)
    ns = {c: [] for c in cases}
    sums = {}
    for r in range(a.rounds):
        k = r % len(cases)
        for lang, mode in cases[k:] + cases[:k]:
            out = subprocess.run(programs[lang] + [mode, str(a.collisions)], env=env, check=True,
                                 capture_output=True, text=True).stdout.split()
            ns[(lang, mode)].append(1e9 * float(out[0]) / int(out[1]))
            sums.setdefault(mode, set()).add(float(out[2]))
    print(f"# {a.collisions} collisions per run, {a.rounds} interleaved rounds, N = 1024, "
          f"process CPU time; {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    print("language\tbatch\tmedian_ns_per_collision\tmin_ns\tobserver_ns_per_collision")
    for lang in programs:
        bare = statistics.median(ns[(lang, "bare")])
        for mode in MODES:
            med = statistics.median(ns[(lang, mode)])
            extra = "" if mode == "bare" else f"{med - bare:.1f}"
            print(f"{lang}\t{mode}\t{med:.1f}\t{min(ns[(lang, mode)]):.1f}\t{extra}")
    # Every language sums the same events (Python adds numpy's sum of each
    # batch, in another order: to round-off).
    bad = {m: s for m, s in sums.items() if m != "bare" and max(s) - min(s) > 1e-12 * max(s)}
    if bad:
        sys.exit(f"the sums differ between languages: {bad}")


def instructions(programs, cases, collisions, env):
    ir = {}
    with tempfile.TemporaryDirectory() as tmp:
        for lang, mode in cases:
            out = os.path.join(tmp, f"{lang}.{mode}.out")
            subprocess.run(["valgrind", "--tool=callgrind", "--toggle-collect=*guard<advance_count*",
                            f"--callgrind-out-file={out}"] + programs[lang] + [mode, str(collisions)],
                           env=env, check=True, capture_output=True)
            with open(out) as f:
                totals = [line for line in f if line.startswith(("summary:", "totals:"))]
            ir[(lang, mode)] = int(totals[-1].split()[1])
    print(f"# callgrind, {collisions} collisions, instructions inside gg_sim_advance_collisions (its advance_count)")
    print("language\tbatch\tinstructions_per_collision\tobserver_instructions_per_collision")
    for lang in programs:
        bare = ir[(lang, "bare")] / collisions
        for mode in MODES:
            per = ir[(lang, mode)] / collisions
            extra = "" if mode == "bare" else f"{per - bare:.0f}"
            print(f"{lang}\t{mode}\t{per:.0f}\t{extra}")


if __name__ == "__main__":
    main()
