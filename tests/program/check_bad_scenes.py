#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every kind of bad value in a scene or sweep file, and on the command line:
each must end the program with exit status 2 (or 1 where it can only be
found while running) and a message naming the file, the line, the key and
what is wrong. Usage: check_bad_scenes.py GRANULARGAS"""
import os
import subprocess
import sys
import tempfile

program = sys.argv[1]
work = tempfile.mkdtemp()

# (scene text, expected exit status, expected pieces of the message)
SCENES = [
    ("[system]\nrestitusion = 0.5\n", 2, ["bad.toml:2:1: system.restitusion: unknown key", "restitution"]),
    ("[sytem]\nrestitution = 0.5\n", 2, ["bad.toml:1:2: sytem: unknown key"]),
    ("seed = 1\nsystem = 3\n", 2, ["bad.toml:2:10: system: expected a table [system]"]),
    ("[system]\nrestitution = \"abc\"\n", 2, ["bad.toml:2:15: system.restitution: expected a number, found string"]),
    ("[system]\nrestitution = 1.5\n", 2, ["bad.toml:2:15: system.restitution: 1.5 is outside [0, 1]"]),
    ("[system]\nn_particles = 10.5\n", 2, ["bad.toml:2:15: system.n_particles: expected an integer, found 10.5"]),
    ("[system]\nn_particles = 0\n", 2, ["system.n_particles: 0 is outside [1, 100000000]"]),
    ("[drive]\nkind = \"sometimes\"\n", 2, ["bad.toml:2:8: drive.kind: \"sometimes\" is not one of periodic, poisson, thermostat, none"]),
    ("[drive]\nperiod = nan\n", 2, ["bad.toml:2:10: drive.period: nan is not allowed here"]),
    ("[drive]\nperiod = -1.0\n", 2, ["drive.period: -1 is outside (0, inf)"]),
    ("[drive]\namplitude = inf\n", 2, ["drive.amplitude: inf is outside [0, inf)"]),
    # A period so small that no advance would end (it passed --check and ran for ever).
    ("[drive]\nperiod = 5e-324\n", 2, ["bad.toml:2:10: drive.period:", "GG_MIN_KICK_PERIOD_FRACTION"]),
    ("[drive]\nperiod = 1e-12\n", 2, ["bad.toml:2:10: drive.period:", "is outside [3.47"]),
    ("[system]\nrestitution =\n", 2, ["bad.toml:2:"]),  # TOML syntax, reported by toml++
    ("[system]\ndiameter = 0.01\narea_fraction = 0.2\n", 2,
     ["bad.toml:2:12: system.diameter: give either system.diameter or system.area_fraction, not both"]),
    ("[system]\ndiameter = 0.6\n", 2, ["bad.toml:2:12: system.diameter:", "exceeds close packing"]),
    ("[system]\nn_particles = 1\ndiameter = 0.6\n", 2, ["bad.toml:3:12: system.diameter:", "half the box length"]),
    ("[initial]\npositions = \"file\"\n", 2, ["bad.toml:2:13: initial.positions: \"file\" needs initial.file"]),
    ("[initial]\ncheckpoint = \"x.ggck\"\n[run]\nreplicas = 1\n[system]\nrestitution = 0.5\n", 2,
     ["bad.toml:6:15: system.restitution: not allowed with initial.checkpoint"]),
    ("[initial]\ncheckpoint = \"x.ggck\"\n", 2, ["run.replicas: must be 1 with initial.checkpoint"]),
    ("[run]\nduration_unit = \"steps\"\n", 2, ["bad.toml:2:17: run.duration_unit: \"steps\" is not one of time, collisions"]),
    ("[run]\nduration_unit = \"collisions\"\nduration = 10.5\n", 2, ["run.duration: a number of collisions must be an integer"]),
    ("[run]\nduration = 0.0\n", 2, ["bad.toml:2:12: run.duration: 0 is outside (0, inf)"]),
    ("[run]\nreplicas = 2\n[trajectory]\nreplica = 3\n", 2, ["bad.toml:4:11: trajectory.replica: 3 is not a replica"]),
    ("[output]\nfigures = 1\n", 2, ["bad.toml:2:11: output.figures: expected true or false, found integer"]),
    ("[trajectory]\nformats = \"xyz\"\n", 2, ["bad.toml:2:11: trajectory.formats: expected an array"]),
    ("[trajectory]\nformats = [\"pdb\"]\n", 2, ["trajectory.formats: \"pdb\" is not one of xyz, h5md"]),
    ("[[measure]]\nkind = \"temperature\"\n", 2, ["bad.toml:2:8: measure[0].kind: \"temperature\" is not one of energy"]),
    ("[[measure]]\ninterval = 0.1\n", 2, ["bad.toml:1:1: measure[0]: needs kind"]),
    ("[[measure]]\nkind = \"energy\"\ncell_size = 3.0\n", 2,
     ["bad.toml:3:1: measure[0].cell_size: kind \"energy\" does not read cell_size"]),
    ("[[measure]]\nkind = \"energy\"\nintervall = 0.1\n", 2, ["bad.toml:3:1: measure[0].intervall: unknown key"]),
    ("[[measure]]\nkind = \"energy\"\n[[measure]]\nkind = \"energy\"\n", 2,
     ["measure[1].name: \"energy\" is used by another measurement"]),
    ("[[measure]]\nkind = \"energy\"\ninterval = -0.1\n", 2, ["bad.toml:3:12: measure[0].interval: -0.1 is outside (0, inf]"]),
    ("[[measure]]\nkind = \"velocity\"\nblocks = 1\n", 2, ["bad.toml:3:10: measure[0].blocks: 1 is outside [2, 1000]"]),
    ("[[measure]]\nkind = \"energy\"\nstart = 5.0\n", 2, ["measure[0].start: 5 is outside its window"]),
    ("[[measure]]\nkind = \"tracers\"\nparticle_count = 5000\n", 2,
     ["bad.toml:3:18: measure[0].particle_count: measurement \"tracers\":"]),
    ("[[measure]]\nkind = \"tracers\"\nparticles = [1, 1]\n", 2, ["measure[0].particles"]),
    # The library names the field it refused (gg_last_error_field), not the
    # first key the message mentions: capacity is in the message too.
    ("[[measure]]\nkind = \"structure\"\ncapacity = 1000\nrange_max = 500.0\n", 2,
     ["bad.toml:4:13: measure[0].range_max: measurement \"structure\""]),
    ("[[measure]]\nkind = \"place_windows\"\ncell_size = 1000.0\n", 2,
     ["bad.toml:3:13: measure[0].cell_size: measurement \"place_windows\""]),
    ("[[measure]]\nkind = \"energy\"\nname = \"a b\"\n", 2, ["measure[0].name: must be letters, digits"]),
    ("measure = 3\n", 2, ["bad.toml:1:11: measure: expected an array of tables"]),
    # Found only while running: status 1, with the reason.
    ("[system]\nn_particles = 2000\narea_fraction = 0.7\n[run]\nreplicas = 1\n", 1, ["placement"]),
    ("[run]\nreplicas = 1\nduration = 1.0\nburn_in = 0.0\n[initial]\npositions = \"file\"\nfile = \"state.csv\"\n",
     1, ["state.csv", "no column \"y\""]),
]

SWEEPS = [
    ("[sweep]\nseeds = [1]\nthreads = 2\n", ["bad.toml:3:1: sweep.threads: unknown key"]),
    ("[grid]\nsystem.restitusion = [0.1, 0.2]\n", ["bad.toml:2:22: grid.system.restitusion: not a scene key"]),
    ("[grid]\nsystem.restitution = [0.5, 1.5]\n", ["bad.toml:2:28: system.restitution: 1.5 is outside [0, 1]"]),
    ("[grid]\nseed = [1, 2]\n", ["grid.seed: seeds are given by sweep.seeds"]),
    ("[grid]\nsystem.restitution = 0.5\n", ["grid.system.restitution: expected a non-empty array"]),
    ("[scene]\nrun.replicas = 4\n", ["run.replicas: a sweep runs one replica per run"]),
    ("[sweep]\nseeds = [1, 1]\n", ["sweep.seeds: 1 is listed twice"]),
    ("[sweeps]\n", ["bad.toml:1:2: sweeps: unknown key"]),
]

# (arguments, expected pieces); all exit status 2.
COMMAND_LINES = [
    (["run", "--threads", "abc"], ["--threads: \"abc\" is not a number of threads"]),
    (["run", "--frobnicate"], ["unknown option --frobnicate"]),
    (["run", "--set", "system.restitution=2.0", "--check"], ["--set:1:20: system.restitution: 2 is outside [0, 1]"]),
    (["run", "--set", "restitution"], ["expected KEY=VALUE"]),
    (["run", "no-such-scene.toml"], ["no-such-scene.toml: no such file"]),
    (["sweep"], ["needs a sweep file"]),
    (["frobnicate"], ["unknown command"]),
]

failures = 0


def check(args, expect_status, pieces, label):
    global failures
    p = subprocess.run([program] + args, cwd=work, capture_output=True, text=True, timeout=120)
    msg = p.stderr.strip()
    ok = p.returncode == expect_status and all(piece in msg for piece in pieces)
    if not ok:
        failures += 1
        print(f"FAIL {label}: status {p.returncode} (expected {expect_status})\n  message: {msg}\n  expected: {pieces}")


with open(os.path.join(work, "state.csv"), "w") as f:
    f.write("x\n" + "0.5\n" * 1024)
for n, (text, status, pieces) in enumerate(SCENES):
    with open(os.path.join(work, "bad.toml"), "w") as f:
        f.write(text)
    args = ["run", "bad.toml", "-q", "--no-figures", "-o", "out"]
    # Runs that fail share one folder, which --force lets each take over.
    args.append("--check" if status == 2 else "--force")
    check(args, status, pieces, f"scene {n}: {text!r}")
for n, (text, pieces) in enumerate(SWEEPS):
    with open(os.path.join(work, "bad.toml"), "w") as f:
        f.write(text)
    check(["sweep", "bad.toml", "-q", "--no-figures"], 2, pieces, f"sweep {n}: {text!r}")
for args, pieces in COMMAND_LINES:
    check(args, 2, pieces, " ".join(args))

# A good scene still passes, and the resolved scene reads back to itself.
p = subprocess.run([program, "run", "--check"], cwd=work, capture_output=True, text=True, check=True)
with open(os.path.join(work, "resolved.toml"), "w") as f:
    f.write(p.stdout)
q = subprocess.run([program, "run", "resolved.toml", "--check"], cwd=work, capture_output=True, text=True)
if q.returncode != 0 or q.stdout.replace('name = "resolved"', 'name = "fig1"') != p.stdout:
    failures += 1
    print("FAIL: the resolved default scene does not read back to itself\n" + q.stderr)

total = len(SCENES) + len(SWEEPS) + len(COMMAND_LINES) + 1
print(f"{total - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)
