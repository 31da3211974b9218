#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A full disk is an error, not a crash: on a 2 MB tmpfs (N = 2048, both
trajectory formats) `granulargas run` ends with exit status 1 and the
reason (before: SIGSEGV in HDF5's exit handler, a 0-byte run.json.tmp left
behind), no temporary file is left, every file there is complete (scene.toml,
the checkpoints' records), and once space is freed --resume finishes the run
with the same files as a run that never ran out. A sweep on the full disk
ends the same way (status 1 or 4, no crash). Needs root to mount the tmpfs;
skipped (status 77) where mounting is not allowed.
Usage: check_full_disk.py GRANULARGAS"""
import json
import os
import subprocess
import sys
import tempfile

program = sys.argv[1]
work = tempfile.mkdtemp()
disk = os.path.join(work, "disk")
os.mkdir(disk)
if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", disk], capture_output=True).returncode != 0:
    print("cannot mount a tmpfs here (needs root): skipped")
    sys.exit(77)

failures = []
SCENE = ["--set", "system.n_particles=2048", "--set", 'trajectory.formats=["xyz","h5md"]', "--set",
         "trajectory.interval=0.5", "--set", "run.replicas=2", "--set", "run.duration=10.0", "-q", "--no-figures"]


# An H5MD file that could not be closed is left, with HDF5's memory for
# it, to the operating system (HDF5 1.10 crashes closing it again): the
# leak checker of sanitizer builds is told so, for HDF5's allocations only.
suppressions = os.path.join(work, "lsan.supp")
with open(suppressions, "w") as f:
    f.write("leak:libhdf5\n")
env = dict(os.environ, LSAN_OPTIONS=f"suppressions={suppressions}")


def run(args, cwd):
    return subprocess.run([program] + args, cwd=cwd, capture_output=True, text=True, timeout=300, env=env)


def leftovers(d):
    return [os.path.join(r, n) for r, _, names in os.walk(d) for n in names if ".tmp" in n]


try:
    p = run(["run", "-o", "out", *SCENE], disk)
    print(f"run on the full disk: exit {p.returncode}: {p.stderr.strip()[:300]}")
    if p.returncode != 1:
        failures.append(f"full disk: exit {p.returncode}, expected 1 (a negative status is a signal)")
    if "No space left on device" not in p.stderr:
        failures.append("full disk: the message does not say the disk is full")
    out = os.path.join(disk, "out")
    if leftovers(out):
        failures.append(f"full disk: temporary files left: {leftovers(out)}")
    with open(os.path.join(out, "scene.toml")) as f:
        if "n_particles = 2048" not in f.read():
            failures.append("full disk: scene.toml is not complete")
    for name in os.listdir(os.path.join(out, "checkpoints")):
        if name.endswith(".json"):
            with open(os.path.join(out, "checkpoints", name)) as f:
                json.load(f)  # complete, or this raises
    # Space again: the run resumes and ends as if the disk had never filled.
    subprocess.run(["mount", "-o", "remount,size=64m", disk], check=True)
    p = run(["run", "-o", "out", "--resume", *SCENE], disk)
    if p.returncode != 0:
        failures.append(f"--resume after freeing space: exit {p.returncode}: {p.stderr.strip()}")
    ref = os.path.join(work, "ref")
    run(["run", "-o", ref, *SCENE], work)
    for name in sorted(os.listdir(ref)):
        if name.endswith(".csv") or name == "trajectory.xyz":
            with open(os.path.join(ref, name), "rb") as a, open(os.path.join(out, name), "rb") as b:
                if a.read() != b.read():
                    failures.append(f"--resume after freeing space: {name} differs from the run that had space")
    import h5py
    import numpy as np
    with h5py.File(os.path.join(ref, "trajectory.h5"), "r") as a, h5py.File(os.path.join(out, "trajectory.h5"), "r") as b:
        for k in ("particles/all/position/value", "particles/all/velocity/value", "observables/collisions/value"):
            if not np.array_equal(a[k][()], b[k][()]):
                failures.append(f"--resume after freeing space: trajectory.h5 {k} differs")
    # A sweep on a full disk.
    subprocess.run(["umount", disk], check=True)
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", disk], check=True)
    with open(os.path.join(work, "sweep.toml"), "w") as f:
        f.write('[sweep]\nseeds = [1, 2]\n[scene]\nsystem.n_particles = 2048\nrun.duration = 10.0\n'
                'trajectory.formats = ["xyz", "h5md"]\ntrajectory.interval = 0.5\n[grid]\nsystem.restitution = [0.5]\n')
    p = run(["sweep", os.path.join(work, "sweep.toml"), "-o", "sweep", "-q", "--no-figures", "-j", "2"], disk)
    print(f"sweep on the full disk: exit {p.returncode}")
    if p.returncode not in (1, 4):
        failures.append(f"sweep on a full disk: exit {p.returncode}, expected 1 or 4: {p.stderr.strip()[-300:]}")
    if leftovers(os.path.join(disk, "sweep")):
        failures.append(f"sweep on a full disk: temporary files left: {leftovers(os.path.join(disk, 'sweep'))}")
finally:
    subprocess.run(["umount", disk])

for f in failures:
    print("FAIL " + f)
print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
