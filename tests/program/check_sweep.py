#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Sweeps: the results do not depend on the number of threads (results.csv,
results.json and fits.json byte for byte, one thread against two), the
paper's two sweep-level fits are made, and a sweep interrupted by SIGINT
resumes without redoing its finished runs and ends with the same results.
With --mpi MPIEXEC, also the sweep spread over 2 MPI ranks against the
threaded one. Usage: check_sweep.py GRANULARGAS SWEEP [--mpi MPIEXEC]"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

program, sweep = sys.argv[1:3]
mpiexec = sys.argv[4] if len(sys.argv) > 4 and sys.argv[3] == "--mpi" else None
work = tempfile.mkdtemp()
failures = []
FILES = ("results.csv", "results.json", "fits.json")


def run(out, *extra, expect=0, prefix=(), env=None):
    p = subprocess.run([*prefix, program, "sweep", sweep, "-o", os.path.join(work, out), "-q", "--no-figures", *extra],
                       capture_output=True, text=True, timeout=600, env=env)
    if p.returncode != expect:
        failures.append(f"{out}: exit {p.returncode}, expected {expect}: {p.stderr.strip()[-2000:]}")
    return p


def same(a, b, label):
    for f in FILES:
        pa, pb = os.path.join(work, a, f), os.path.join(work, b, f)
        if not os.path.exists(pb):
            failures.append(f"{label}: no {f}")
        elif open(pa, "rb").read() != open(pb, "rb").read():
            failures.append(f"{label}: {f} differs")


if mpiexec:
    run("threads", "-j", "2")
    mpi = [mpiexec, "-n", "2", "--oversubscribe"] + (["--allow-run-as-root"] if os.geteuid() == 0 else [])
    # Under AddressSanitizer, LeakSanitizer reports OpenMPI's own allocations
    # (its plugins keep them until exit): leak checking is off for the ranks.
    env = dict(os.environ)
    if "ASAN_OPTIONS" in env:
        env["ASAN_OPTIONS"] = env["ASAN_OPTIONS"].replace("detect_leaks=1", "detect_leaks=0")
    run("mpi", "-j", "1", prefix=mpi, env=env)
    same("threads", "mpi", "2 MPI ranks against 2 threads")
    with open(os.path.join(work, "mpi", "sweep.json")) as f:
        if json.load(f)["execution"]["ranks"] != 2:
            failures.append("the MPI sweep did not run on 2 ranks")
else:
    run("one", "-j", "1")
    run("two", "-j", "2")
    same("one", "two", "1 thread against 2")
    with open(os.path.join(work, "two", "fits.json")) as f:
        fits = json.load(f)
    made = {(x["fit"], "result" in x) for x in fits}
    for fit in ("collision_rate", "temperature_scaling"):
        if (fit, True) not in made:
            failures.append(f"fit {fit} not made: {[x.get('skipped') for x in fits if x['fit'] == fit]}")
    with open(os.path.join(work, "two", "results.csv")) as f:
        rows = f.read().splitlines()
    if len(rows) != 25:
        failures.append(f"results.csv has {len(rows) - 1} runs, expected 24")
    # results.json carries each run's whole configuration, as its own record.json does.
    with open(os.path.join(work, "two", "results.json")) as f:
        for r in json.load(f)["runs"]:
            with open(os.path.join(work, "two", "runs", r["id"], "record.json")) as g:
                own = json.load(g)["config"]
            if r["config"] != own:
                diff = {k: (v, r["config"].get(k)) for k, v in own.items() if r["config"].get(k) != v}
                failures.append(f"results.json run {r['id']}: config differs from its record.json: {diff}")
                break

    # SIGINT once the first run has finished; one thread, so the next is running.
    p = subprocess.Popen([program, "sweep", sweep, "-o", os.path.join(work, "cut"), "-q", "--no-figures", "-j", "1"])
    first = os.path.join(work, "cut", "runs", "0000", "record.json")
    deadline = time.time() + 120
    while not os.path.exists(first) and p.poll() is None and time.time() < deadline:
        time.sleep(0.005)
    p.send_signal(signal.SIGINT)
    rc = p.wait(timeout=300)
    if rc != 3:
        failures.append(f"interrupted sweep: exit {rc}, expected 3")
    else:
        stamp = os.stat(first).st_mtime_ns
        run("cut", "--resume", "-j", "2")
        same("one", "cut", "resumed sweep")
        if os.stat(first).st_mtime_ns != stamp:
            failures.append("resumed sweep: run 0000 was done again")
        with open(os.path.join(work, "cut", "sweep.json")) as f:
            if json.load(f)["execution"]["runs_from_earlier_sessions"] < 1:
                failures.append("resumed sweep: no run kept from the interrupted session")

for f in failures:
    print("FAIL " + f)
print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
