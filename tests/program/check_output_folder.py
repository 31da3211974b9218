#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""An output folder has one owner, and nothing in it is replaced unasked:
- two writers into one folder: the second is refused at once (exit 2, naming
  the first), the first's files are complete and its own (before, the folder
  mixed both: one's CSVs and run.json, the other's scene.toml, an XYZ file
  starting with megabytes of NUL bytes, an H5MD file h5py could not read);
- a folder holding a finished run or a user's files is refused (exit 2)
  unless --resume (the same run) or --force (which replaces what a run
  writes and leaves other files alone);
- links: the path to the folder may pass through links (the user's
  choice), links inside the folder are refused, never written through;
- names and paths from scene and sweep files stay below the working
  directory: sweep.name = "../x", name = "..", output.directory and
  sweep.directory with ".." or absolute are refused by key (-o may name any
  folder).
Usage: check_output_folder.py GRANULARGAS"""
import json
import os
import subprocess
import sys
import tempfile
import time

program = sys.argv[1]
work = tempfile.mkdtemp()
cwd = os.path.join(work, "cwd")
os.mkdir(cwd)
failures = []
SMALL = ["--set", "system.n_particles=256", "--set", "run.replicas=2", "--set", "run.burn_in=1.0",
         "--set", "run.duration=2.0", "-q", "--no-figures"]


def run(args, status=0, pieces=(), label=None, timeout=300):
    p = subprocess.run([program] + args, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    label = label or " ".join(args)[:120]
    if p.returncode != status or not all(x in p.stderr for x in pieces):
        failures.append(f"{label}: status {p.returncode} (expected {status}); message: {p.stderr.strip()[-400:]}; "
                        f"expected: {list(pieces)}")
    return p


def files(d):
    out = {}
    for root, _, names in os.walk(d):
        for n in names:
            path = os.path.join(root, n)
            if not os.path.islink(path):
                with open(path, "rb") as f:
                    out[os.path.relpath(path, d)] = f.read()
    return out


def results(d):
    """The run's results, without what differs between sessions."""
    out = {k: v for k, v in files(d).items() if k.endswith(".csv") or k == "trajectory.xyz"}
    with open(os.path.join(d, "run.json")) as f:
        j = json.load(f)
    j.pop("execution")
    j["scene"]["output"].pop("directory")
    out["run.json"] = j
    return out


# 1. Two writers, one folder.
busy = os.path.join(cwd, "busy")
long_run = ["--set", "run.duration=600.0", "--set", 'trajectory.formats=["xyz","h5md"]',
            "--set", "trajectory.interval=50.0"]
first = subprocess.Popen([program, "run", "-o", busy, "--set", "seed=1", *SMALL, *long_run], cwd=cwd,
                         stderr=subprocess.PIPE, text=True)
start = os.path.join(busy, "checkpoints", "replica-1.start.ggck")
deadline = time.time() + 60
while not os.path.exists(start) and first.poll() is None and time.time() < deadline:
    time.sleep(0.01)
if first.poll() is not None:
    failures.append("two writers: the first run ended before the second began; it must last longer")
t0 = time.monotonic()
run(["run", "-o", busy, "--set", "seed=2", *SMALL, *long_run], 2,
    ["busy is being written by another granulargas (pid", "one folder has one writer"], "second writer")
print(f"second writer refused in {time.monotonic() - t0:.3f} s")
run(["sweep", "/dev/null", "-o", busy], 2, ["is not a regular file"], "a sweep file that is not one")
with open(os.path.join(work, "s.toml"), "w") as f:
    f.write('[sweep]\nseeds = [1]\n[grid]\nsystem.restitution = [0.5]\n')
run(["sweep", os.path.join(work, "s.toml"), "-o", busy, "-q", "--no-figures"], 2, ["is being written by another"],
    "a sweep into the busy folder")
if first.wait(timeout=300) != 0:
    failures.append(f"two writers: the first run failed: {first.stderr.read()}")
run(["run", "-o", os.path.join(work, "alone"), "--set", "seed=1", *SMALL, *long_run])
if results(busy) != results(os.path.join(work, "alone")):
    failures.append("two writers: the first run's results differ from the same run alone")
with open(os.path.join(busy, "trajectory.xyz"), "rb") as f:
    if b"\0" in f.read():
        failures.append("two writers: trajectory.xyz holds NUL bytes")
with open(os.path.join(busy, "scene.toml")) as f:
    if "seed = 1\n" not in f.read():
        failures.append("two writers: scene.toml is not the first run's")

# 2. A finished run, a user's files: refused unless asked.
before = files(busy)
run(["run", "-o", busy, *SMALL], 2, ["busy already holds a run (run.json)", "--force", "--resume"], "a finished run")
if files(busy) != before:
    failures.append("a finished run: its folder changed although the new run was refused")
mine = os.path.join(cwd, "mine")
os.mkdir(mine)
with open(os.path.join(mine, "results.csv"), "w") as f:
    f.write("my,own\n1,2\n")
with open(os.path.join(mine, "notes.txt"), "w") as f:
    f.write("keep me\n")
run(["run", "-o", mine, *SMALL], 2, ["mine already holds 2 entries (", "results.csv"], "a user's results.csv")
with open(os.path.join(mine, "results.csv")) as f:
    if f.read() != "my,own\n1,2\n":
        failures.append("a user's results.csv was replaced although the run was refused")
if sorted(os.listdir(mine)) != ["notes.txt", "results.csv"]:
    failures.append(f"a refused run left something in the user's folder: {sorted(os.listdir(mine))}")
run(["run", "-o", mine, "--force", *SMALL], 0, [], "--force")
with open(os.path.join(mine, "notes.txt")) as f:
    if f.read() != "keep me\n":
        failures.append("--force removed or changed a file no run writes")
run(["run", "-o", mine, "--resume", *SMALL], 0, [], "--resume of a finished run")
# The default folder is the scene's name: a second run of a scene is refused too.
run(["run", *SMALL])
run(["run", *SMALL], 2, ["fig1 already holds a run (run.json)"], "the same scene twice")

# 3. Links.
outside = os.path.join(work, "outside")
os.mkdir(outside)
with open(os.path.join(outside, "passwd"), "w") as f:
    f.write("root:x:0:0\n")
os.symlink(outside, os.path.join(cwd, "to_outside"))
run(["run", "-o", "to_outside", *SMALL], 2, ["to_outside already holds 1 entry (passwd)"], "a link to a full folder")
os.symlink(os.path.join(work, "empty_target"), os.path.join(cwd, "to_empty"))
os.mkdir(os.path.join(work, "empty_target"))
run(["run", "-o", "to_empty", *SMALL], 0, [], "a link to an empty folder (the path is the user's)")
victim = os.path.join(work, "victim")
with open(victim, "w") as f:
    f.write("precious\n")
planted = os.path.join(cwd, "planted")
os.mkdir(planted)
os.symlink(victim, os.path.join(planted, "results.csv"))
run(["run", "-o", planted, "--force", *SMALL], 2, ["planted/results.csv is a symbolic link"], "a link inside (--force)")
os.makedirs(os.path.join(cwd, "planted_ckpt", "checkpoints"))
os.symlink(victim, os.path.join(cwd, "planted_ckpt", "checkpoints", "replica-0.json"))
run(["run", "-o", "planted_ckpt", "--force", *SMALL], 2, ["replica-0.json is a symbolic link"], "a link in checkpoints/")
lockdir = os.path.join(cwd, "planted_lock")
os.mkdir(lockdir)
os.symlink(victim, os.path.join(lockdir, ".granulargas.lock"))
run(["run", "-o", lockdir, *SMALL], 2, ["cannot open the lock file", "Too many levels of symbolic links"],
    "a link as the lock file")
with open(victim) as f:
    if f.read() != "precious\n":
        failures.append("a link inside the output folder was written through")

# 4. Names and paths from files stay below the working directory.
for label, text, pieces in (
        ("scene name ..", 'name = ".."\n', ['bad.toml:1:8: name: ".." must be a name other than']),
        ("output.directory ../x", '[output]\ndirectory = "../x"\n', ['bad.toml:2:13: output.directory: "../x" leaves']),
        ("output.directory a/../../x", '[output]\ndirectory = "a/../../x"\n', ["output.directory:", "leaves"]),
        ("output.directory absolute", '[output]\ndirectory = "/tmp/x"\n', ['"/tmp/x" is an absolute path'])):
    with open(os.path.join(cwd, "bad.toml"), "w") as f:
        f.write(text)
    run(["run", "bad.toml", "--check"], 2, pieces, label)
for label, text, pieces in (
        ("sweep.name ../x", '[sweep]\nname = "../x"\n', ['bad.toml:2:8: sweep.name: "../x" must be a name without']),
        ("sweep.directory ../y", '[sweep]\ndirectory = "../y"\n', ['sweep.directory: "../y" leaves'])):
    with open(os.path.join(cwd, "bad.toml"), "w") as f:
        f.write(text + '[grid]\nsystem.restitution = [0.5]\n')
    run(["sweep", "bad.toml"], 2, pieces, label)
run(["run", "-o", "../from_the_command_line", *SMALL], 0, [], "-o outside the working directory")
if os.path.exists(os.path.join(work, "x")) or os.path.exists(os.path.join(work, "y")):
    failures.append("a refused path was written")

for f in failures:
    print("FAIL " + f)
print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
