#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Tries to break the vibrated bed's scalings (docs/vibrated_bed.md, 'Trying
to break it'): the exponent delta of T ~ V^delta and the dilute constant
K = T N sigma (1 - R^2) / (m L V^2), measured at Gamma = 20 with elastic
walls by bench/vibrated_bed.py, here at other Gamma (the floor's amplitude
A = V^2 / (Gamma g) changed at the same V) and with inelastic walls.

The dilute argument says T depends on V, not on Gamma, while the amplitude is
small against the flights; the particle-wall dissipation McNamara and Luding
find important in dilute beds lowers T and K there, and should matter less in
the dense bed, where the collisions dominate.

Same runs as bench/vibrated_bed.py (gg_vibrated_bed, 4 seeds, R = 0.8), for
the 1-row (N = 80, L = 80) and 6-row (N = 480) beds: Gamma = 5, 20, 80 with
e_w = 1, and Gamma = 20 with e_w = 0.9 (impacts below 0.01 elastic).

Usage: bench/vibrated_bed_breaks.py BUILD_DIR OUT.json
"""
import json
import sys
from concurrent.futures import ThreadPoolExecutor

import vibrated_bed as vb

R = 0.8
BEDS = [b for b in vb.BEDS if b[0] in ("1 layer", "6 layers")]
VARIANTS = [(2.0, 1.0), (5.0, 1.0), (20.0, 1.0), (80.0, 1.0), (20.0, 0.9)]  # (Gamma, e_w)


def main():
    build, out_json = sys.argv[1], sys.argv[2]
    exe = build + "/bench/gg_vibrated_bed"
    jobs = [(label, n, box, v, s, burn, span, gamma, e_w) for label, n, box, vs, burn, span in BEDS
            for gamma, e_w in VARIANTS for v in vs for s in vb.SEEDS]
    with ThreadPoolExecutor(max_workers=2) as pool:
        runs = list(pool.map(lambda j: dict(vb.run_one(exe, j[1], j[2], R, j[3], j[4], j[5], j[6], j[7], j[8]),
                                            bed=j[0], Gamma_set=j[7]), jobs))
    table = []
    for label, n, box, vs, _, _ in BEDS:
        for gamma, e_w in VARIANTS:
            rows = [x for x in runs if x["bed"] == label and x["Gamma_set"] == gamma and x["e_w"] == e_w]
            per_seed = []
            for s in vb.SEEDS:
                one = sorted((x for x in rows if x["seed"] == s), key=lambda x: x["V"])
                per_seed.append(vb.fit_exponent([x["V"] for x in one], [x["T"] for x in one]))
            d, d_se = vb.mean_se(per_seed)
            top = [x for x in rows if abs(x["V"] - max(vs)) < 1e-9]
            k, k_se = vb.mean_se([x["T"] * n * (1 - R * R) / (box * x["V"] ** 2) for x in top])
            share, _ = vb.mean_se([x["wall_share"] for x in rows])
            table.append({"bed": label, "N": n, "L": box, "R": R, "Gamma": gamma, "wall_restitution": e_w,
                          "delta_T": d, "delta_T_se": d_se, "per_seed_delta_T": per_seed, "K_at_top_V": k,
                          "K_at_top_V_se": k_se, "top_V": max(vs), "wall_share_of_dissipation": share,
                          "worst_balance": max(abs(x["balance"]) for x in rows)})
            print(f"{label:9s} Gamma={gamma:4g} e_w={e_w}: T ~ V^{d:.3f} +- {d_se:.3f}; K(V={max(vs)}) = {k:.3f} +- "
                  f"{k_se:.3f}; walls' share of the dissipation {share:.3f}", flush=True)
    meta = {"g": vb.G, "mass": 1.0, "diameter": 1.0, "R": R, "seeds": vb.SEEDS,
            "worst_balance": max(abs(x["balance"]) for x in runs), "cpu_seconds": sum(x["cpu"] for x in runs)}
    with open(out_json, "w") as f:
        json.dump({"meta": meta, "fits": table, "runs": runs}, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
