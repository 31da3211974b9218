#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""An interrupted and resumed run writes the same files as an uninterrupted
one: every CSV and the XYZ trajectory byte for byte, the H5MD trajectory
equal by h5diff, run.json equal but for its "execution" record (wall time,
host, resume details) and the output folder. Interruptions: the testing
option --interrupt-at (in the burn-in, in the run, twice in a row), a real
SIGTERM while every phase records and one that stops an advance inside its
chunk (nothing recording), and SIGINT after a replica finished (it must not
be run again). Also a scene whose interrupted phase records nothing,
which resumes from the checkpoint without re-running anything.
Usage: check_resume.py GRANULARGAS SCENE"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

program, scene = sys.argv[1:3]
work = tempfile.mkdtemp()
failures = []


def run(out, *extra, expect=0):
    p = subprocess.run([program, "run", scene, "-o", os.path.join(work, out), "-q", "--no-figures", *extra],
                       capture_output=True, text=True, timeout=300)
    if p.returncode != expect:
        failures.append(f"{out} {extra}: exit {p.returncode}, expected {expect}: {p.stderr.strip()}")
    return p


def load_run(d):
    with open(os.path.join(d, "run.json")) as f:
        j = json.load(f)
    j.pop("execution", None)
    j["scene"]["output"].pop("directory", None)
    return j


def same_outputs(a, b, label):
    da, db = os.path.join(work, a), os.path.join(work, b)
    names = sorted(f for f in os.listdir(da) if f.endswith(".csv") or f.endswith(".xyz"))
    if not names:
        failures.append(f"{label}: {a} has no outputs")
    for f in names:
        if not os.path.exists(os.path.join(db, f)):
            failures.append(f"{label}: {b} has no {f}")
            continue
        with open(os.path.join(da, f), "rb") as x, open(os.path.join(db, f), "rb") as y:
            if x.read() != y.read():
                failures.append(f"{label}: {f} differs")
    if os.path.exists(os.path.join(da, "trajectory.h5")):
        why = h5_differ(os.path.join(da, "trajectory.h5"), os.path.join(db, "trajectory.h5"))
        if why:
            failures.append(f"{label}: trajectory.h5 differs: {why}")
    if not os.path.exists(os.path.join(db, "run.json")) or load_run(da) != load_run(db):
        failures.append(f"{label}: run.json differs")
    return len(names)


def h5_differ(a, b):
    """Every group, dataset (shape and values) and attribute equal? (h5diff
    returns 0 for datasets of different shapes, so h5py compares.)"""
    import h5py
    import numpy as np

    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        names_a, names_b = [], []
        fa.visit(names_a.append)
        fb.visit(names_b.append)
        if names_a != names_b:
            return f"objects {names_a} != {names_b}"
        for n in names_a:
            x, y = fa[n], fb[n]
            if dict(x.attrs.items()).keys() != dict(y.attrs.items()).keys():
                return f"{n}: attributes differ"
            for k in x.attrs:
                if not np.array_equal(np.asarray(x.attrs[k]), np.asarray(y.attrs[k])):
                    return f"{n}: attribute {k} differs"
            if isinstance(x, h5py.Dataset):
                if x.shape != y.shape:
                    return f"{n}: shape {x.shape} != {y.shape}"
                if not np.array_equal(x[()], y[()]):
                    return f"{n}: values differ"
    return ""


def execution(d):
    with open(os.path.join(work, d, "run.json")) as f:
        return json.load(f)["execution"]


run("whole")
# 1. In the burn-in, then in the run phase, then twice in a row.
for label, at in (("burn_in", "1.0"), ("run", "4.3")):
    run(label, "--interrupt-at", at, expect=3)
    run(label, "--resume")
    same_outputs("whole", label, f"interrupted in the {label}")
run("twice", "--interrupt-at", "2.5", expect=3)
run("twice", "--resume", "--interrupt-at", "5.0", expect=3)
run("twice", "--resume")
n = same_outputs("whole", "twice", "interrupted twice")
if not any(r["replayed_time"] > 0 for r in execution("twice")["replicas"]):
    failures.append("interrupted twice: the resume re-ran nothing, but measurements were recording")
# Twice at a checkpoint's time (1.0): the resume re-runs to that checkpoint,
# whose trajectory frames are all in the files already, and checkpoints
# again there before writing a frame; the files' resume positions it
# records must be where they end, not 0 (a file reopened for appending had
# not been positioned yet, so the last resume cut the XYZ file to nothing).
run("same_time", "--interrupt-at", "1.0", expect=3)
run("same_time", "--resume", "--interrupt-at", "1.0", expect=3)
run("same_time", "--resume")
same_outputs("whole", "same_time", "interrupted twice at a checkpoint's time")

# 2. A real SIGTERM, at whatever moment it lands, on a run long enough (a
#    second or two) that it lands while the run is simulating: the signal is
#    sent once the run has written its start checkpoint and is still running.
#    a) measurements and trajectories record throughout: the resume re-runs
#       them from the start (no periodic checkpoint) and arrives at the same
#       files; b) nothing records in the burn-in: the signal stops an advance
#       inside its chunk and that state is the checkpoint (its time is past
#       the chunk's last target), from which the resume goes on.


def sigterm_during(out, extra, label, attempts=1, inside=False):
    """Interrupts `out` with SIGTERM; True when the run was interrupted
    (and, with inside, its checkpoint lies inside an advance)."""
    for attempt in range(attempts):
        d = os.path.join(work, out)
        subprocess.run(["rm", "-rf", d])
        p = subprocess.Popen([program, "run", scene, "-o", d, "-q", "--no-figures", *extra],
                             stderr=subprocess.PIPE, text=True)
        started = os.path.join(d, "checkpoints", "replica-1.start.ggck")
        deadline = time.time() + 120
        while not os.path.exists(started) and p.poll() is None and time.time() < deadline:
            time.sleep(0.005)
        time.sleep(0.2)
        if p.poll() is not None:
            failures.append(f"{label}: the run ended before the signal (exit {p.returncode}); it must last longer")
            return False
        p.send_signal(signal.SIGTERM)
        rc = p.wait(timeout=300)
        if rc != 3:
            failures.append(f"{label}: exit {rc}, expected 3 (interrupted): {p.stderr.read().strip()}")
            return False
        if not inside:
            return True
        with open(os.path.join(d, "checkpoints", "replica-0.json")) as f:
            pos = json.load(f)["position"]
        if pos["time"] > pos["target_time"]:
            return True
    failures.append(f"{label}: in {attempts} attempts the signal never stopped an advance inside its chunk")
    return False


def lasting(seconds, key, base, *extra):
    """A value of the scene's time `key` (run.duration or run.burn_in) that
    makes the run with `extra` settings last about `seconds` of wall time
    on this build: a Release build runs the walls scene about 13 times
    faster than a Debug or sanitized one, where a fixed 1000 time units
    took 250 s of the test's 300. Timed from a run of `base` time units
    with the same settings (the faster of two, so that a moment of load
    makes it longer, not shorter); kept within [20, 1000] time units."""
    walls = []
    for attempt in range(2):
        d = os.path.join(work, f"calibrate_{key}_{attempt}")
        t0 = time.perf_counter()
        subprocess.run([program, "run", scene, "-o", d, "-q", "--no-figures", *extra, "--set", f"{key}={base}"],
                       capture_output=True, timeout=300)
        walls.append(max(time.perf_counter() - t0, 1e-3))
        subprocess.run(["rm", "-rf", d])
    return min(1000.0, max(20.0, round(base * seconds / min(walls))))


long_duration = lasting(2.0, "run.duration", 40, "--set", "checkpoint.interval=0.0", "--set", "trajectory.interval=1.0")
longer = ["--set", f"run.duration={long_duration:.1f}", "--set", "checkpoint.interval=0.0",
          "--set", f"trajectory.interval={long_duration / 40:.3f}"]
run("long_whole", *longer)
if sigterm_during("long", longer, "SIGTERM while recording"):
    run("long", "--resume", *longer)
    same_outputs("long_whole", "long", "SIGTERM while recording")
quiet_burn_in = ["--set", "trajectory.during=\"run\"", "--set", "measure=[{kind=\"energy\"}]",
                 "--set", "checkpoint.interval=0.0"]
inside = [*quiet_burn_in, "--set", f"run.burn_in={lasting(1.5, 'run.burn_in', 60, *quiet_burn_in):.1f}"]
run("inside_whole", *inside)
if sigterm_during("inside", inside, "SIGTERM inside an advance", attempts=3, inside=True):
    run("inside", "--resume", *inside)
    same_outputs("inside_whole", "inside", "SIGTERM inside an advance")

# 3. SIGINT once replica 0 has finished (one thread, so replica 1 is running):
#    the resume keeps replica 0's results and runs only replica 1.
three = ["--set", "run.replicas=3", "--set", "run.duration=12.0", "-j", "1"]
run("three_whole", *three)
p = subprocess.Popen([program, "run", scene, "-o", os.path.join(work, "three"), "-q", "--no-figures", *three])
marker = os.path.join(work, "three", "checkpoints", "replica-0.result.json")
deadline = time.time() + 120
while not os.path.exists(marker) and p.poll() is None and time.time() < deadline:
    time.sleep(0.01)
p.send_signal(signal.SIGINT)
rc = p.wait(timeout=300)
if rc == 3:
    run("three", "--resume", *three)
    same_outputs("three_whole", "three", "SIGINT after a finished replica")
    reps = execution("three")["replicas"]
    if not reps[0]["from_earlier_session"]:
        failures.append("SIGINT after a finished replica: replica 0 was run again")
else:
    failures.append(f"SIGINT after a finished replica: exit {rc}, expected 3 (interrupted)")

# 4. Nothing records during the burn-in: the resume loads the checkpoint.
quiet = ["--set", "trajectory.during=\"run\"", "--set", "measure=[{kind=\"energy\"}]"]
run("direct_whole", *quiet)
run("direct", *quiet, "--interrupt-at", "1.0", expect=3)
run("direct", *quiet, "--resume")
same_outputs("direct_whole", "direct", "resumed from the checkpoint")
if any(r["replayed_time"] != 0 for r in execution("direct")["replicas"]):
    failures.append("resumed from the checkpoint: something was re-run")

# 5. --resume of another scene is refused.
p = run("direct", "--set", "system.restitution=0.7", "--resume", expect=2)
if "differs" not in p.stderr:
    failures.append("--resume with another scene: " + p.stderr)

for f in failures:
    print("FAIL " + f)
print(f"{n} files compared per resume; long run {long_duration:g} time units, quiet burn-in {inside[-1]}; "
      f"{len(failures)} failed")
sys.exit(1 if failures else 0)
