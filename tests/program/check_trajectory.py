#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The trajectory files read back by readers that share nothing with the
program: extended XYZ by a small parser written here (the format as OVITO
and ASE read it: a count line, a comment of key=value pairs with Lattice and
Properties, one row per atom), H5MD by h5py and by h5dump (hdf5-tools). Their
frames must hold exactly the positions and velocities of the library's own
snapshots measurement at the same times, and the H5MD layout must be H5MD
1.1's. Each disk's species, radius and mass must be those the scene makes
(for a mixture: disks numbered species by species, sigma the unit that
makes them cover system.area_fraction). Usage: check_trajectory.py
GRANULARGAS SCENE"""
import csv
import os
import shlex
import subprocess
import sys
import tempfile
import tomllib

import h5py
import numpy as np

program, scene = sys.argv[1:3]
work = tempfile.mkdtemp()
out = os.path.join(work, "run")
subprocess.run([program, "run", scene, "-o", out, "-q", "--no-figures"], check=True)
failures = []

# What the scene makes: each disk's species, radius and mass.
sc = tomllib.loads(subprocess.run([program, "run", scene, "--check"], check=True, capture_output=True,
                                  text=True).stdout)  # the scene resolved: every default given
system = sc.get("system", {})
N, phi, m = system["n_particles"], system["area_fraction"], system["mass"]
species = sc.get("species", [{"name": "A"}])
counts = [sp.get("count", N) for sp in species]
rel_d = [sp.get("diameter", 1.0) for sp in species]
sigma = np.sqrt(4 * phi / (np.pi * sum(c * d * d for c, d in zip(counts, rel_d))))
kind = np.repeat(np.arange(len(species)), counts)
radius = (0.5 * sigma * np.array(rel_d))[kind]
mass = (m * np.array([sp.get("mass", 1.0) for sp in species]))[kind]
names = [sp["name"] for sp in species]
mixture = len(species) > 1

# The library's snapshots (lab frame): time, x, y, vx, vy per disk.
snap = {}
with open(os.path.join(out, "snapshots.csv"), newline="") as f:
    r = csv.reader(f)
    head = [h.split(" [")[0] for h in next(r)]
    for row in r:
        d = dict(zip(head, row))
        s = int(d["snapshot"])
        snap.setdefault(s, {"time": float(d["time"]), "rows": []})["rows"].append(
            [float(d["x"]), float(d["y"]), float(d["vx"]), float(d["vy"])])
times = [snap[s]["time"] for s in sorted(snap)]
ref = [np.array(snap[s]["rows"]) for s in sorted(snap)]


def read_xyz(path):
    frames = []
    with open(path) as f:
        while True:
            line = f.readline()
            if not line:
                break
            n = int(line)
            info = {}
            for item in shlex.split(f.readline()):
                k, v = item.split("=", 1)
                info[k] = v
            props = info["Properties"].split(":")
            columns, at = {}, 0
            for name, kind, width in zip(props[0::3], props[1::3], props[2::3]):
                columns[name] = (at, int(width), kind)
                at += int(width)
            rows = [f.readline().split() for _ in range(n)]
            data = {}
            for name, (start, width, typ) in columns.items():
                if typ == "R":
                    data[name] = np.array([[float(x) for x in r[start:start + width]] for r in rows])
                else:
                    data[name] = [r[start] for r in rows]
            lattice = np.array([float(x) for x in info["Lattice"].split()]).reshape(3, 3)
            frames.append({"time": float(info["Time"]), "lattice": lattice, "pbc": info["pbc"], **data})
    return frames


xyz = read_xyz(os.path.join(out, "trajectory.xyz"))
if [f["time"] for f in xyz] != times:
    failures.append(f"XYZ times {[f['time'] for f in xyz]} != snapshot times {times}")
for f, r in zip(xyz, ref):
    if not (np.array_equal(f["pos"][:, :2], r[:, :2]) and np.array_equal(f["velo"][:, :2], r[:, 2:])):
        failures.append(f"XYZ frame at t = {f['time']}: positions or velocities differ from the snapshot")
    if not (np.all(f["pos"][:, 2] == 0) and f["lattice"][0, 0] == 1.0 and f["pbc"] == "T T F"):
        failures.append("XYZ: not a 2D periodic box of side 1")
    if not np.allclose(f["radius"][:, 0], radius, rtol=1e-15, atol=0):
        failures.append("XYZ: the radii are not the scene's")
    want = [names[k].replace(" ", "_") if mixture else "A" for k in kind]
    if f["species"] != want:
        failures.append(f"XYZ: species {sorted(set(f['species']))}, not the scene's {sorted(set(want))}")
    if mixture != ("mass" in f) or (mixture and not np.allclose(f["mass"][:, 0], mass, rtol=1e-15, atol=0)):
        failures.append("XYZ: a mixture's masses are missing or not the scene's (or a mass column for one species)")

with h5py.File(os.path.join(out, "trajectory.h5"), "r") as h:
    if list(h["h5md"].attrs["version"]) != [1, 1]:
        failures.append("H5MD: /h5md version is not [1, 1]")
    for g in ("h5md/author", "h5md/creator"):
        if "name" not in h[g].attrs:
            failures.append(f"H5MD: {g} has no name")
    box = h["particles/all/box"]
    if box.attrs["dimension"] != 2 or [b.decode() if isinstance(b, bytes) else b for b in box.attrs["boundary"]] != ["periodic", "periodic"]:
        failures.append("H5MD: box is not 2D periodic")
    if list(box["edges"][()]) != [1.0, 1.0]:
        failures.append("H5MD: box edges are not [1, 1]")
    al = h["particles/all"]
    if not (np.array_equal(al["species"][()], kind) and np.allclose(al["radius"][()], radius, rtol=1e-15, atol=0)
            and np.allclose(al["mass"][()], mass, rtol=1e-15, atol=0)):
        failures.append("H5MD: species, radius or mass per disk are not the scene's")
    if [n.decode() if isinstance(n, bytes) else n for n in h["parameters"].attrs["species_names"]] != (names if mixture else ["A"]):
        failures.append("H5MD: /parameters/species_names are not the scene's")
    pos, vel = h["particles/all/position"], h["particles/all/velocity"]
    if list(pos["time"][()]) != times or list(vel["time"][()]) != times:
        failures.append("H5MD: times differ from the snapshots'")
    if list(pos["step"][()]) != list(range(len(times))):
        failures.append("H5MD: steps are not 0, 1, ...")
    if pos["value"].shape != (len(times), N, 2):
        failures.append(f"H5MD: position/value has shape {pos['value'].shape}")
    for k, r in enumerate(ref):
        if not (np.array_equal(pos["value"][k], r[:, :2]) and np.array_equal(vel["value"][k], r[:, 2:])):
            failures.append(f"H5MD frame {k}: differs from the snapshot")
    coll = h["observables/collisions/value"][()]
    if not np.all(np.diff(coll) >= 0):
        failures.append("H5MD: the collision count decreases")

# h5dump (the HDF Group's own reader) sees the same layout.
d = subprocess.run(["h5dump", "-H", os.path.join(out, "trajectory.h5")], capture_output=True, text=True)
for piece in ('GROUP "h5md"', 'ATTRIBUTE "version"', 'GROUP "particles"', 'DATASET "value"',
              f"( {len(times)}, {N}, 2 ) / ( H5S_UNLIMITED, {N}, 2 )"):
    if piece not in d.stdout:
        failures.append(f"h5dump -H: no {piece!r}")

for f in failures:
    print("FAIL " + f)
print(f"{len(times)} frames of {N} disks ({len(species)} species) checked in both formats; {len(failures)} failed")
sys.exit(1 if failures else 0)
