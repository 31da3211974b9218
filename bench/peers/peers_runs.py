# SPDX-License-Identifier: GPL-3.0-or-later
"""Running the two codes for bench/peers/sweep.py: granulargas through the
C driver gg_peer.c, LAMMPS through the decks in.gas.lmp and in.pair.lmp.
Every process runs alone, at the scheduling priority the sweep was started
with, and its CPU time is its own (os.wait4's rusage: user + system)."""
import json
import math
import os
import subprocess

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
T = 0.002        # kick period
DV = 0.001       # kick amplitude
MASS = 2.0       # disk mass (the paper's m = 2)
N = 1024
PHI = 0.16
SIGMA = math.sqrt(4.0 * PHI / (math.pi * N))   # L = 1
E_START = 1.19e-3    # initial kT: granulargas's steady E at R = 0.8, rotation off
TAU_CV = 3.0     # control variate's time constant (energy autocorrelation)
EVERY = 5        # kicks between samples
RELAX = 200.0    # granulargas relaxation before the common start state
WINDOW = 10.0    # time windows whose means are kept (drift checks)


def timed(cmd, cwd):
    """Run cmd to completion; return (stdout, CPU seconds of that process)."""
    with open(os.path.join(cwd, "last.stderr"), "wb") as err:
        p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=err)
        out = p.stdout.read()
        _, status, usage = os.wait4(p.pid, 0)
        p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        with open(os.path.join(cwd, "last.stderr"), "rb") as err:
            tail = err.read()[-2000:].decode(errors="replace")
        raise RuntimeError(f"{' '.join(cmd)} failed ({p.returncode}): {tail}")
    return out.decode(), usage.ru_utime + usage.ru_stime


def build_driver(build, work):
    """Compile gg_peer.c against the library and headers of a build tree."""
    build = os.path.abspath(build)
    exe = os.path.join(work, "gg_peer")
    src = os.path.join(HERE, "gg_peer.c")
    cmd = ["cc", "-O2", "-std=c99", "-Wall", "-Wextra", "-Werror",
           "-I" + os.path.join(HERE, "..", "..", "include"), "-I" + os.path.join(build, "include"),
           src, "-o", exe, "-L" + build, "-lgranulargas", "-lm", "-Wl,-rpath," + build]
    subprocess.run(cmd, check=True)
    return exe


def parse_pairs(line):
    return {k: (v if k == "code" else float(v)) for k, v in
            (f.split("=", 1) for f in line.split())}


def summarize(t, E, y, v4, burn):
    """Time averages of one replica's samples (times from its start, after
    the burn-in): E, the control variate's mean y and E_cv = E - y, a2 from
    the averaged moments, and the means over consecutive windows."""
    v2 = 2.0 * E / MASS
    w = np.maximum(np.floor((t - burn - 1e-9) / WINDOW).astype(int), 0)
    return {"E": E.mean(), "y": y.mean(), "E_cv": E.mean() - y.mean(),
            "a2": v4.mean() / (2.0 * v2.mean() ** 2) - 1.0, "samples": len(E),
            "E_w": [E[w == i].mean() for i in range(w.max() + 1)],
            "y_w": [y[w == i].mean() for i in range(w.max() + 1)]}


def gg_run(exe, work, seed, R, burn, span, relax=RELAX, every=EVERY):
    """One granulargas replica from the relaxed state of its seed (the state
    LAMMPS starts from). CPU time: the process's, less the relaxation's."""
    series = os.path.join(work, "gg_series.txt")
    out, cpu = timed([exe, "--seed", str(seed), "--restitution", repr(R), "--relax", repr(relax),
                      "--burn-in", repr(burn), "--run", repr(span), "--kT", repr(E_START),
                      "--every", str(every), "--tau", repr(TAU_CV), "--series", series], work)
    r = parse_pairs(out.strip().splitlines()[-1])
    t, E, y, v4 = np.loadtxt(series).T
    res = summarize(t, E, y, v4, burn)
    res.update({"rate": r["rate"], "cpu": cpu - r["cpu_relax"], "sim_time": r["sim_time"]})
    return res


def write_state(exe, work, seed, path, relax=RELAX, kT=E_START):
    """granulargas's state for a seed after `relax` time units at R = 0.8,
    as a LAMMPS data file."""
    timed([exe, "--seed", str(seed), "--kT", repr(kT), "--relax", repr(relax), "--burn-in", "0",
           "--run", "0", "--data", path], work)


def spring_energy(path, tc, e, steps):
    """Mean over the samples of the springs' energy per disk,
    (1/N) sum over touching pairs (1/2) kn (sigma - r)^2, from a dump local."""
    kn = (math.pi ** 2 + math.log(e) ** 2) / tc ** 2     # meff = 1
    total, frames = {}, 0
    with open(path) as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines) and lines[i].startswith("ITEM: TIMESTEP"):
        step, n = int(lines[i + 1]), int(lines[i + 3])
        r = np.array([float(w) for w in lines[i + 9:i + 9 + n]])
        total[step] = 0.5 * kn * np.sum((SIGMA - r) ** 2) / N
        i += 9 + n
    kept = [v for s, v in total.items() if s in steps]
    return float(np.mean(kept)), len(kept)


def lmp_gas(exe, work, seed, tc, k, burn, span, e=0.8, check=0, every=EVERY, pe=0):
    """One LAMMPS replica from granulargas's initial state for the same seed
    (kicks seeded 1000 + seed: LAMMPS's own stream)."""
    data = os.path.join(work, f"state{seed}_{'rest' if check else f'relax{RELAX:g}'}.data")
    if not os.path.exists(data):
        write_state(exe, work, seed, data, *((0.0, 0.0) if check else (RELAX, E_START)))
    out = os.path.join(work, "samples.txt")
    cmd = ["lmp", "-nocite", "-echo", "none", "-log", "none", "-screen", "none",
           "-in", os.path.join(HERE, "in.gas.lmp"), "-var", "data", data,
           "-var", "seed", str(1000 + seed), "-var", "e", repr(e), "-var", "tc", repr(tc),
           "-var", "k", str(k), "-var", "burn", repr(burn), "-var", "span", repr(span),
           "-var", "every", str(every), "-var", "tau", repr(TAU_CV), "-var", "out", out,
           "-var", "check", str(check), "-var", "pe", str(pe)]
    _, cpu = timed(cmd, work)
    if check:
        return out
    s = np.loadtxt(out)
    s = s[s[:, 0] > round(burn / T) * k]      # after the burn-in's last kick
    step, E, v4, pairs, y = s.T
    res = summarize(step * T / k, E, y, v4, burn)
    res.update({"pairs": pairs.mean(), "cpu": cpu, "sim_time": burn + span})
    if pe:
        res["spring"], res["spring_samples"] = spring_energy(out + ".pe", tc, e,
                                                             set(int(x) for x in step))
    return res


def pair_geometry(m, g_rms, mode, dt, rng):
    """m pairs about to touch at a uniformly random phase of the step.
    head-on: relative speed g_rms along the line of centres. gas: relative
    velocities and impact parameters as collisions in the gas meet them
    (Gaussian relative velocity of variance g_rms^2 / 2 per component,
    weighted by |g|; impact parameter uniform in (-sigma, sigma))."""
    if mode == "head-on":
        g = np.tile([g_rms, 0.0], (m, 1))
        b = np.zeros(m)
    else:
        g = np.empty((0, 2))
        while len(g) < m:
            c = rng.normal(0.0, g_rms / math.sqrt(2.0), (4 * m, 2))
            speed = np.hypot(c[:, 0], c[:, 1])
            g = np.vstack([g, c[rng.random(4 * m) < speed / (5.0 * g_rms)]])
        g = g[:m]
        b = rng.uniform(-SIGMA, SIGMA, m)
    speed = np.hypot(g[:, 0], g[:, 1])
    gh = g / speed[:, None]
    perp = np.stack([-gh[:, 1], gh[:, 0]], axis=1)
    reach = np.sqrt(SIGMA ** 2 - b ** 2)
    gap = speed * dt * (1.0 + rng.random(m))     # touch during the second step
    r0 = -gh * (reach + gap)[:, None] + perp * b[:, None]   # x2 - x1
    normal = (r0 + g * (gap / speed)[:, None]) / SIGMA      # at first touch
    return g, r0, normal


def write_pairs(path, g, r0, spacing):
    m = len(g)
    side = int(math.ceil(math.sqrt(m)))
    box = side * spacing
    with open(path, "w") as f:
        f.write(f"two-particle test\n\n{2 * m} atoms\n1 atom types\n\n")
        f.write(f"0 {box!r} xlo xhi\n0 {box!r} ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n")
        for i in range(m):
            c = np.array([(i % side + 0.5) * spacing, (i // side + 0.5) * spacing])
            for j, x in enumerate((c - 0.5 * r0[i], c + 0.5 * r0[i])):
                f.write(f"{2 * i + j + 1} 1 {SIGMA!r} 1 {x[0]!r} {x[1]!r} 0\n")
        f.write("\nVelocities\n\n")
        for i in range(m):
            for j, v in enumerate((-0.5 * g[i], 0.5 * g[i])):
                f.write(f"{2 * i + j + 1} {v[0]!r} {v[1]!r} 0 0 0 0\n")


def lmp_pairs(work, tc, dt, mode, e=0.8, m=1024, g_rms=None, seed=1):
    """The restitution gran/hooke realises: per pair, head-on
    e = -g'.n / g.n; for gas-like impacts the energy-equivalent e with
    1 - e^2 = (|g|^2 - |g'|^2) / (g.n)^2 (n at first touch), which is e for
    hard disks. Also the mean contact duration."""
    rng = np.random.default_rng(seed)
    g_rms = g_rms or math.sqrt(2.0 * 2.0 * E_START / MASS)
    g, r0, normal = pair_geometry(m, g_rms, mode, dt, rng)
    data = os.path.join(work, "pairs.data")
    write_pairs(data, g, r0, 8.0 * SIGMA)
    dump, contacts = os.path.join(work, "pairs.dump"), os.path.join(work, "contacts.txt")
    nsteps = int(math.ceil((2.0 * dt + 3.0 * tc) / dt)) + 5
    cmd = ["lmp", "-nocite", "-echo", "none", "-log", "none", "-screen", "none",
           "-in", os.path.join(HERE, "in.pair.lmp"), "-var", "data", data, "-var", "e", repr(e),
           "-var", "tc", repr(tc), "-var", "dt", repr(dt), "-var", "nsteps", str(nsteps),
           "-var", "skin", repr(0.5 * SIGMA), "-var", "out", dump, "-var", "contacts", contacts]
    _, cpu = timed(cmd, work)
    a = np.loadtxt(dump, skiprows=9)
    a = a[np.argsort(a[:, 0])]
    x, v = a[:, 1:3], a[:, 3:5]
    gp = v[1::2] - v[0::2]
    sep = x[1::2] - x[0::2]
    if np.any(np.hypot(sep[:, 0], sep[:, 1]) <= SIGMA) or np.any(np.sum(sep * gp, 1) <= 0):
        raise RuntimeError("two-particle test: a pair still touching or approaching at the end")
    gn = -np.sum(g * normal, 1)
    loss = np.sum(g * g, 1) - np.sum(gp * gp, 1)     # (2 / meff) x energy lost
    if mode == "head-on":
        e_pair = np.sum(gp * normal, 1) / gn
    else:
        e_pair = np.sqrt(np.clip(1.0 - loss / gn ** 2, 0, None))
    touching = np.loadtxt(contacts)[1]
    return {"mode": mode, "tc": tc, "dt": dt, "e_nominal": e, "pairs": m,
            "e_mean": e_pair.mean(), "e_rms": math.sqrt(np.mean(e_pair ** 2)),
            # the hard-disk R that loses the same energy from these impacts
            "e_energy": math.sqrt(1.0 - loss.sum() / np.sum(gn ** 2)),
            "e_sd": e_pair.std(ddof=1), "e_min": e_pair.min(), "e_max": e_pair.max(),
            "duration": touching * nsteps * dt / m, "cpu": cpu}


class Store:
    """Results, one JSON object a line, keyed so that a rerun skips what is done."""

    def __init__(self, path):
        self.path = path
        self.rows = []
        if os.path.exists(path):
            with open(path) as f:
                self.rows = [json.loads(line) for line in f if line.strip()]
        self.keys = {self.key(r) for r in self.rows}

    @staticmethod
    def key(r):
        return json.dumps({k: r[k] for k in sorted(r) if k.startswith("k_")})

    def has(self, **k):
        return self.key({"k_" + a: b for a, b in k.items()}) in self.keys

    def add(self, result, **k):
        row = {"k_" + a: b for a, b in k.items()}
        row.update(result)
        with open(self.path, "a") as f:
            f.write(json.dumps(row) + "\n")
        self.rows.append(row)
        self.keys.add(self.key(row))
