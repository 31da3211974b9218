#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The vibrated bed's temperature and centre of mass against the floor's
peak speed V = A omega at fixed Gamma = A omega^2 / g (docs/vibrated_bed.md).

Runs gg_vibrated_bed (bench/vibrated_bed.c) for four beds (a quarter of a
layer of disks, N = 40 in a channel of width and height 160; 1, 3 and 6
layers, N = 80, 240, 480 in one of 80), three restitutions and four or five
values of V, each with independent seeds, two
runs at a time under nice; fits T = c V^delta and h = c' V^delta' (h the
centre of mass height above the floor's mean place; also h less the height
of the bed at rest) per seed by least
squares in logs, and reports each exponent as the mean over the seeds with
its standard error (from the seeds' scatter). Writes the numbers as JSON and
a figure.

Usage: bench/vibrated_bed.py BUILD_DIR OUT.json [FIGURE.png]
"""
import json
import math
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

# label, N, L, the values of V, burn-in, span (a sparse bed heats slowly).
V5 = [0.5, 0.71, 1.0, 1.41, 2.0]
BEDS = [("1/4 layer", 40, 160.0, [0.35, 0.5, 0.71, 1.0], 2000.0, 4000.0),
        ("1 layer", 80, 80.0, V5, 100.0, 300.0),
        ("3 layers", 240, 80.0, V5, 100.0, 300.0),
        ("6 layers", 480, 80.0, V5, 100.0, 300.0)]
RESTITUTIONS = [0.9, 0.8, 0.7]
GAMMA = 20.0  # A omega^2 / g, held fixed: omega = Gamma g / V, A = V^2 / (Gamma g)
G = 1.0
SEEDS = [1, 2, 3, 4]


def run_one(exe, n, box, r, v, seed, burn, span, gamma=GAMMA, wall_restitution=1.0):
    omega = gamma * G / v
    a = v / omega
    args = ["nice", "-n", "10", exe, str(n), str(box), str(r), repr(wall_restitution), repr(a), repr(omega), str(G),
            str(seed),
            str(burn), str(span)]
    out = subprocess.run(args, capture_output=True, text=True, check=True, timeout=1800).stdout
    rec = dict(kv.split("=") for kv in out.split())
    return {k: (float(x) if k not in ("seed", "N") else int(x)) for k, x in rec.items()}


def fit_exponent(vs, ys):
    slope, _ = np.polyfit(np.log(vs), np.log(ys), 1)
    return float(slope)


def mean_se(xs):
    xs = np.asarray(xs, float)
    return float(xs.mean()), float(xs.std(ddof=1) / math.sqrt(len(xs)))


def main():
    build, out_json = sys.argv[1], sys.argv[2]
    figure = sys.argv[3] if len(sys.argv) > 3 else None
    exe = build + "/bench/gg_vibrated_bed"
    jobs = [(n, box, r, v, s, burn, span) for _, n, box, vs, burn, span in BEDS for r in RESTITUTIONS for v in vs
            for s in SEEDS]
    with ThreadPoolExecutor(max_workers=2) as pool:
        runs = list(pool.map(lambda j: run_one(exe, *j), jobs))
    table = []
    for label, n, box, vs, burn, span in BEDS:
        for r in RESTITUTIONS:
            rows = [x for x in runs if x["N"] == n and x["R"] == r]
            # The rise of the centre of mass above that of the bed at rest,
            # taken as a hexagonal pile of N sigma / L rows (no rise below
            # one row): its centre of mass (rows - 1) sqrt(3) / 4 above the
            # first row's centres. An assumption, stated with the numbers.
            rows_at_rest = n / box
            h_rest = max(rows_at_rest - 1.0, 0.0) * math.sqrt(3.0) / 4.0
            d_t, d_h, d_rise = [], [], []
            for s in SEEDS:
                one = sorted((x for x in rows if x["seed"] == s), key=lambda x: x["V"])
                d_t.append(fit_exponent([x["V"] for x in one], [x["T"] for x in one]))
                d_h.append(fit_exponent([x["V"] for x in one], [x["com"] for x in one]))
                d_rise.append(fit_exponent([x["V"] for x in one], [x["com"] - h_rest for x in one]))
            per_v = []
            for v in vs:
                at = [x for x in rows if abs(x["V"] - v) < 1e-9]
                t, t_se = mean_se([x["T"] for x in at])
                h, h_se = mean_se([x["com"] for x in at])
                # U / E: the potential energy above the floor's mean place
                # (m g h) over the kinetic energy per disk (T, 2D).
                u_e, u_e_se = mean_se([G * x["com"] / x["T"] for x in at])
                # The floor's work per unit time over N m g V (McNamara and
                # Luding's form), against sqrt(T / m) / V.
                j, j_se = mean_se([x["work_rate"] / (n * G * v) for x in at])
                per_v.append({"V": v, "T": t, "T_se": t_se, "h": h, "h_se": h_se, "U_over_E": u_e,
                              "U_over_E_se": u_e_se, "work_over_NmgV": j, "work_over_NmgV_se": j_se,
                              "sqrtT_over_V": math.sqrt(t) / v,
                              "worst_balance": max(abs(x["balance"]) for x in at),
                              "cpu": sum(x["cpu"] for x in at)})
            dt, dt_se = mean_se(d_t)
            dh, dh_se = mean_se(d_h)
            dr, dr_se = mean_se(d_rise)
            table.append({"bed": label, "N": n, "L": box, "burn_in": burn, "span": span, "R": r, "delta_T": dt, "delta_T_se": dt_se, "delta_h": dh,
                          "delta_h_se": dh_se, "h_rest": h_rest, "delta_rise": dr, "delta_rise_se": dr_se,
                          "per_seed_delta_T": d_t, "per_V": per_v})
            print(f"{label:9s} N={n:3d} L={box:g} R={r}: T ~ V^{dt:.3f} +- {dt_se:.3f}, h ~ V^{dh:.3f} +- {dh_se:.3f}, h - h_rest ~ V^{dr:.3f} +- {dr_se:.3f}; "
                  + " ".join(f"V={p['V']}: T={p['T']:.4g} U/E={p['U_over_E']:.3f} J/NmgV={p['work_over_NmgV']:.3f}"
                             for p in per_v))
    meta = {"Gamma": GAMMA, "g": G, "mass": 1.0, "diameter": 1.0, "wall_restitution": 1.0,
            "seeds": SEEDS, "sample_interval": 0.05,
            "worst_balance": max(abs(x["balance"]) for x in runs), "cpu_seconds": sum(x["cpu"] for x in runs)}
    with open(out_json, "w") as f:
        json.dump({"meta": meta, "fits": table, "runs": runs}, f, indent=1)
        f.write("\n")
    if figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        for row, marker in zip(table, "osv^" * 3):
            vs = [p["V"] for p in row["per_V"]]
            lab = f"{row['bed']}, R = {row['R']}"
            ax[0].errorbar(vs, [p["T"] for p in row["per_V"]], [p["T_se"] for p in row["per_V"]], marker=marker,
                           label=lab, ls="-")
            ax[1].plot([p["sqrtT_over_V"] for p in row["per_V"]], [p["work_over_NmgV"] for p in row["per_V"]],
                       marker=marker, ls="", label=lab)
        vv = np.array([0.35, 2.0])
        ax[0].plot(vv, 2.0 * vv ** 2, "k--", label="slope 2")
        ax[0].plot(vv, 0.3 * vv ** 1.5, "k:", label="slope 1.5")
        ax[0].set(xscale="log", yscale="log", xlabel="V = A omega", ylabel="T (m = 1)",
                  title=f"Gamma = A omega^2 / g = {GAMMA:g}")
        ax[0].legend(fontsize=6, ncol=2)
        ax[1].set(xscale="log", xlabel="sqrt(T / m) / V", ylabel="floor's power / (N m g V)")
        fig.tight_layout()
        fig.savefig(figure, dpi=110)


if __name__ == "__main__":
    main()
