#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""One SIGINT or SIGTERM stops a running `granulargas run` or `sweep` within
a bounded time, however long the simulation's current advance would take,
and leaves checkpoints: exit status 3 and an "interrupted" run.json. The
scenes here have a burn-in of 10^8 time units, whose first advance alone
takes about 20 s (the program advances in chunks of 10^-4 of a phase at
first, then adapts them to 0.1 s of wall time): a signal that is only looked
at between advances waits for it. Where nothing records during the burn-in,
the checkpoint is the state the signal stopped at (inside that advance);
where something records, a resume re-runs from the last checkpoint.
(check_resume.py checks that resumed runs are bitwise the uninterrupted
ones.) Usage: check_signals.py GRANULARGAS"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

program = sys.argv[1]
work = tempfile.mkdtemp()
failures = []
# The bound asserted; the latency measured is printed (milliseconds on an
# idle machine).
BOUND = 2.0
LONG = ["--set", "run.burn_in=1e8", "--set", "run.duration=1.0", "--set", "run.replicas=2", "-j", "2"]


def wait_for(paths, p, seconds=60):
    deadline = time.time() + seconds
    while not all(os.path.exists(x) for x in paths) and p.poll() is None and time.time() < deadline:
        time.sleep(0.01)
    return p.poll() is None


def interrupt(label, cmd, markers, sig, out):
    """Starts cmd, waits for the markers (the run is simulating), sends sig;
    returns the seconds from the signal to the exit."""
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if not wait_for(markers, p):
        failures.append(f"{label}: the run ended (or never started) before the signal: {p.communicate()[1]}")
        return None
    time.sleep(0.5)  # well inside the first advance, which lasts about 20 s
    if p.poll() is not None:
        failures.append(f"{label}: the run ended before the signal")
        return None
    t0 = time.monotonic()
    p.send_signal(sig)
    try:
        _, err = p.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        p.kill()
        p.communicate()
        failures.append(f"{label}: still running 120 s after {sig.name}")
        return None
    latency = time.monotonic() - t0
    print(f"{label}: exit {p.returncode} {latency * 1000:.0f} ms after {sig.name}")
    if p.returncode != 3:
        failures.append(f"{label}: exit {p.returncode}, expected 3 (interrupted): {err.strip()}")
    if latency > BOUND:
        failures.append(f"{label}: {latency:.2f} s from {sig.name} to the exit, more than {BOUND} s")
    with open(os.path.join(out, "run.json" if "sweep" not in cmd else "sweep.json")) as f:
        status = json.load(f)["status"]
    if status != "interrupted":
        failures.append(f"{label}: status {status!r}, expected 'interrupted'")
    return latency


def state(out, k):
    with open(os.path.join(out, "checkpoints", f"replica-{k}.json")) as f:
        return json.load(f)["position"]


# 1. Nothing records in the burn-in: the checkpoint is the stopped state,
#    inside the first advance (its time is past the last chunk's target).
for sig in (signal.SIGINT, signal.SIGTERM):
    out = os.path.join(work, f"quiet_{sig.name}")
    cmd = [program, "run", "-o", out, "-q", "--no-figures", "--set", "measure=[]", *LONG]
    starts = [os.path.join(out, "checkpoints", f"replica-{k}.start.ggck") for k in (0, 1)]
    if interrupt(f"run, nothing recording, {sig.name}", cmd, starts, sig, out) is None:
        continue
    for k in (0, 1):
        try:
            pos = state(out, k)
        except OSError as e:
            failures.append(f"{sig.name}: replica {k} left no checkpoint: {e}")
            continue
        if not pos["time"] > pos["target_time"]:
            failures.append(f"{sig.name}: replica {k}'s checkpoint is at t = {pos['time']}, not inside an advance")

# 2. The default measurements record in the burn-in: the stop is as quick,
#    and the resume will re-run from the start (no checkpoint was due yet).
out = os.path.join(work, "recording")
cmd = [program, "run", "-o", out, "-q", "--no-figures", *LONG]
interrupt("run, recording", cmd, [os.path.join(out, "checkpoints", "replica-1.start.ggck")], signal.SIGINT, out)

# 3. A sweep's runs.
with open(os.path.join(work, "long_sweep.toml"), "w") as f:
    f.write('[sweep]\nname = "long"\nseeds = [1, 2]\n[scene]\nrun.burn_in = 1e8\nrun.duration = 1.0\n'
            'measure = []\n[grid]\nsystem.restitution = [0.5]\n')
out = os.path.join(work, "long")
cmd = [program, "sweep", os.path.join(work, "long_sweep.toml"), "-o", out, "-q", "--no-figures", "-j", "2"]
starts = [os.path.join(out, "runs", r, "checkpoints", "replica-0.start.ggck") for r in ("0000", "0001")]
interrupt("sweep", cmd, starts, signal.SIGTERM, out)

for f in failures:
    print("FAIL " + f)
print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
