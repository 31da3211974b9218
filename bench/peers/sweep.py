#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Soft-sphere DEM (LAMMPS, pair gran/hooke) against granulargas on Peng &
Ohta's Fig. 1 system with the rotation off: the sweep. See README.md.

    nice -n 19 /usr/bin/python3 bench/peers/sweep.py --build build [--stage S]

Stages, in order (`all` runs every one; each skips the runs its results
file already holds, so an interrupted sweep continues where it stopped):
  check   the deck's kick against the paper's (uniform in [-dV, dV] per
          component, independent, centre of mass removed)
  pairs   the two-particle test at every (tc, dt) of the plan
  gg      granulargas: the exact E(R) near R = 0.8 from the same relaxed
          starting states, and the relaxation from a random start
  lammps  the LAMMPS gas at every (tc, dt) of the plan, over seeds
  spring  the energy held in the springs, LAMMPS at the coarser settings
          (not timed)
  report  the table, the figure and the section of docs/performance.md
          (bench/peers/report.py)
"""
import argparse
import json
import os
import sys

import numpy as np
from scipy import stats

import peers_runs as pr

# The plan. LAMMPS settings (tc, k, replicas): dt = T / k, tc / dt steps
# per contact. Sweep A: the contact duration at 20 steps per contact; sweep
# B: the step at tc = 0.01. Replicas chosen for a statistical error of
# about a tenth of the expected systematic one where that is affordable
# (the error per replica of 120 time units is about 0.7 %).
SWEEP_A = [(0.04, 1, 24), (0.02, 2, 48), (0.01, 4, 48), (0.005, 8, 48), (0.0025, 16, 24),
           (0.00125, 32, 12), (0.000625, 64, 8)]
SWEEP_B = [(0.01, 1, 24), (0.01, 2, 24), (0.01, 8, 12), (0.01, 16, 12)]
TC_B = 0.01
# Steps per contact of the head-on restitution curve (two-particle test only).
S_DENSE = [4, 5, 6, 7, 8, 10, 12, 14, 17, 20, 24, 28, 34, 40, 48, 56, 68, 80, 96, 113, 136,
           160, 226, 320, 452, 640]
# granulargas references: (R, replicas); E(R) is fitted through them.
GG_R = [(0.795, 32), (0.798, 32), (0.8, 64), (0.802, 32), (0.805, 32), (0.81, 32)]
GG_SPAN = 600.0
RELAX_CHECK = (100, 300.0)   # replicas, span of the relaxation from a random start
# The springs' energy (diagnostic, not timed): sweep A settings with
# tc >= 0.0025, replicas and span.
SPRING = (4, 30.0)


def settings():
    return SWEEP_A + SWEEP_B


def read_dump(path, n):
    """Frames of a dump custom id vx vy: (steps, array frames x n x 2)."""
    steps, frames = [], []
    with open(path) as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines) and lines[i].startswith("ITEM: TIMESTEP"):
        steps.append(int(lines[i + 1]))
        a = np.array([[float(w) for w in line.split()] for line in lines[i + 9:i + 9 + n]])
        frames.append(a[np.argsort(a[:, 0])][:, 1:3])
        i += 9 + n
    return np.array(steps), np.array(frames)


def check_kick(exe, work):
    """The deck's kick, contact force off, from rest, 400 kicks: its
    increments against numpy's uniform kicks with the mean removed."""
    out = pr.lmp_gas(exe, work, 1, 0.01, 1, 2 * pr.T, 400 * pr.T, check=1, every=1)
    steps, v = read_dump(out + ".vel", pr.N)
    s = np.loadtxt(out)
    if not np.all(np.diff(steps) == 1):
        raise RuntimeError("kick check: dumps not one kick apart")
    d = np.diff(v, axis=0)                  # kicks x N x 2
    x = d.ravel() / pr.DV
    rng = np.random.default_rng(12345)
    ref = rng.uniform(-1.0, 1.0, d.shape)
    ref = (ref - ref.mean(axis=1, keepdims=True)).ravel()
    ks = stats.ks_2samp(x, ref)
    var_expected = (1.0 - 1.0 / pr.N) / 3.0
    com = np.abs(v.mean(axis=1)).max() / pr.DV
    r_next = np.corrcoef(d[:-1].ravel(), d[1:].ravel())[0, 1]
    r_xy = np.corrcoef(d[:, :, 0].ravel(), d[:, :, 1].ravel())[0, 1]
    E = s[:, 1]
    dE = np.diff(E)[1:]                     # per disk, per kick (first line: setup)
    J = (pr.N - 1) * pr.MASS * pr.DV ** 2 / 3.0 / pr.N
    res = {"kicks": len(d), "values": len(x), "max_abs": float(np.abs(x).max()),
           "variance_ratio": float(x.var() / var_expected),
           "kurtosis": float(np.mean(x ** 4) / np.mean(x ** 2) ** 2),
           "kurtosis_ref": float(np.mean(ref ** 4) / np.mean(ref ** 2) ** 2),
           "ks_p": float(ks.pvalue), "ks_D": float(ks.statistic),
           "com_max": float(com), "r_next": float(r_next), "r_xy": float(r_xy),
           "energy_per_kick_ratio": float(dE.mean() / J),
           "energy_per_kick_error": float(dE.std(ddof=1) / np.sqrt(len(dE)) / J)}
    n = len(x)
    ok = (0.95 < res["max_abs"] < 1.1 and abs(res["variance_ratio"] - 1) < 5 * np.sqrt(0.8 / n)
          and abs(res["kurtosis"] - res["kurtosis_ref"]) < 0.02 and res["ks_p"] > 1e-3
          and res["com_max"] < 1e-12 and abs(r_next) < 5 / np.sqrt(d[:-1].size)
          and abs(r_xy) < 5 / np.sqrt(d[:, :, 0].size)
          and abs(res["energy_per_kick_ratio"] - 1) < 5 * res["energy_per_kick_error"])
    res["passed"] = bool(ok)
    return res


def stage_check(a, exe):
    res = check_kick(exe, a.work)
    with open(os.path.join(a.results, "kick_check.json"), "w") as f:
        json.dump(res, f, indent=1)
    print("kick check:", json.dumps(res))
    if not res["passed"]:
        sys.exit("the deck's kick is not the paper's: stopping")


def stage_pairs(a, store):
    todo = [(tc, pr.T / k, mode) for tc, k, _ in settings() for mode in ("head-on", "gas")]
    todo += [(TC_B, TC_B / s, "head-on") for s in S_DENSE]
    for tc, dt, mode in todo:
        if store.has(tc=tc, dt=dt, mode=mode):
            continue
        r = pr.lmp_pairs(a.work, tc, dt, mode)
        store.add(r, tc=tc, dt=dt, mode=mode)
        print(f"pairs {mode} tc={tc:g} tc/dt={tc / dt:.4g}: e = {r['e_mean']:.6f} "
              f"(rms {r['e_rms']:.6f}, sd {r['e_sd']:.2e}), duration/tc = {r['duration'] / tc:.4f}")


def stage_gg(a, exe, store):
    plan = [("reference", R, seed, a.burn, GG_SPAN, pr.RELAX, pr.EVERY)
            for R, n in GG_R for seed in range(1, n + 1)]
    n, span = RELAX_CHECK
    plan += [("relaxation", 0.8, seed, 0.0, span, 0.0, 25) for seed in range(1, n + 1)]
    for kind, R, seed, burn, span, relax, every in plan:
        if store.has(kind=kind, R=R, seed=seed, burn=burn, span=span, relax=relax):
            continue
        r = pr.gg_run(exe, a.work, seed, R, burn, span, relax, every)
        store.add(r, kind=kind, R=R, seed=seed, burn=burn, span=span, relax=relax)
    print("granulargas runs:", len(store.rows), flush=True)


def stage_lammps(a, exe, store):
    for tc, k, seeds in settings():
        for seed in range(1, round(seeds * a.replica_scale) + 1):
            if store.has(tc=tc, k=k, seed=seed, burn=a.burn, span=a.span):
                continue
            r = pr.lmp_gas(exe, a.work, seed, tc, k, a.burn, a.span)
            store.add(r, tc=tc, k=k, seed=seed, burn=a.burn, span=a.span)
            print(f"lammps tc={tc:g} k={k} seed={seed}: E_cv={r['E_cv']:.6e} "
                  f"cpu/time={r['cpu'] / r['sim_time']:.4f} s", flush=True)


def stage_spring(a, exe, store):
    n, span = SPRING
    for tc, k, _ in sweep_a_coarse():
        for seed in range(1, n + 1):
            if store.has(tc=tc, k=k, seed=seed, burn=a.burn, span=span):
                continue
            r = pr.lmp_gas(exe, a.work, seed, tc, k, a.burn, span, pe=1)
            store.add(r, tc=tc, k=k, seed=seed, burn=a.burn, span=span)
            print(f"spring energy tc={tc:g} seed={seed}: {r['spring'] / r['E']:.4%} of E", flush=True)


def sweep_a_coarse():
    return [s for s in SWEEP_A if s[0] >= 0.0025]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--build", default="build", help="granulargas build tree (Release)")
    p.add_argument("--work", default=os.path.join(pr.HERE, "work"), help="scratch directory")
    p.add_argument("--results", default=os.path.join(pr.HERE, "results"))
    p.add_argument("--stage", default="all",
                   choices=["all", "check", "pairs", "gg", "lammps", "spring", "report"])
    p.add_argument("--replica-scale", type=float, default=1.0,
                   help="LAMMPS replicas per setting, as a fraction of the plan's")
    p.add_argument("--burn", type=float, default=6.0, help="burn-in, time units")
    p.add_argument("--span", type=float, default=120.0, help="LAMMPS run per replica")
    p.add_argument("--doc", default=os.path.join(pr.HERE, "..", "..", "docs", "performance.md"))
    a = p.parse_args()
    if os.nice(0) < 19:
        os.nice(19 - os.nice(0))
    os.makedirs(a.work, exist_ok=True)
    os.makedirs(a.results, exist_ok=True)
    exe = pr.build_driver(a.build, a.work) if a.stage != "report" else None
    pairs = pr.Store(os.path.join(a.results, "pairs.jsonl"))
    gg = pr.Store(os.path.join(a.results, "granulargas.jsonl"))
    lmp = pr.Store(os.path.join(a.results, "lammps.jsonl"))
    spring = pr.Store(os.path.join(a.results, "spring.jsonl"))
    st = a.stage
    if st in ("all", "check"):
        stage_check(a, exe)
    if st in ("all", "pairs"):
        stage_pairs(a, pairs)
    if st in ("all", "gg"):
        stage_gg(a, exe, gg)
    if st in ("all", "lammps"):
        stage_lammps(a, exe, lmp)
    if st in ("all", "spring"):
        stage_spring(a, exe, spring)
    if st in ("all", "report"):
        import report
        report.main(a, pairs, gg, lmp, spring)


if __name__ == "__main__":
    main()
