# SPDX-License-Identifier: GPL-3.0-or-later
"""Findings, Fig. 2: the collision rate against R per rotation policy, and the
paper's eq. (8) refitted with the library's gg_fit_collision_rate."""
import numpy as np

from ..stats import binding, mean_err
from .common import PAPER, Section, mean_cpu, paper_fit  # noqa: F401

RS = [0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5]


def fit(eps, g, e):
    """gamma = gamma0 + gamma1 / (1 - eps)^c weighted by e (the library's fit): (params,
    their errors, chi2/dof)."""
    f = binding().fit_collision_rate(np.asarray(eps, float), np.asarray(g, float), np.asarray(e, float))
    return np.asarray(f.params), np.asarray(f.errors), float(f.chi2_dof)


def policy_lines(s, p, key, lab):
    g, e, per_seed, tg = [], [], [], []
    for R in RS:
        runs = s.runs("fig2", policy=p, R=R)
        m, er, _ = mean_err([r[key] for r in runs])
        g.append(m)
        e.append(er)
        per_seed.append([r[key] for r in runs])
        tg.append(mean_err([r["T_g"] for r in runs])[0])
    eps = [1 - R * R for R in RS]
    par, perr, chi2 = fit(eps, g, e)
    seeds = []
    for row in np.array(per_seed).T:
        try:
            seeds.append(f"{fit(eps, row, e)[0][2]:.3f}")
        except binding().GranularGasError:
            seeds.append("no fit")
    s.say(f"\n{p}, {lab}:")
    s.say("  R:      " + " ".join(f"{R:7.2f}" for R in RS))
    s.say("  gamma:  " + " ".join(f"{x:7.0f}" for x in g))
    s.say("  +-:     " + " ".join(f"{x:7.0f}" for x in e))
    s.say("  paper:  " + " ".join(f"{paper_fit(R):7.0f}" for R in RS))
    s.say(f"  fit: gamma0 = {par[0]:.1f} +- {perr[0]:.1f}, gamma1 = {par[1]:.1f} +- {perr[1]:.1f}, "
          f"c = {par[2]:.3f} +- {perr[2]:.3f}, chi2/dof = {chi2:.2f} "
          f"(paper 505.045, 130.064, 0.635); the 4 seeds' own fits: c = " + ", ".join(seeds))
    s.say("  T_g per R: " + " ".join(f"{x:.3g}" for x in tg))


def fig2(s):
    s.say("# Fig. 2: collision rate against R = 0.1 .. 0.5 per policy; eq. (8) refitted")
    s.say("campaign fig2: N = 1024, 30 + 100 time units, seeds 1-4; the library's fit (gg_fit_collision_rate, "
          "weighted by the seed errors), errors from the fit covariance and from the fits of the 4 seeds")
    for p in ["anyway", "resample", "skip"]:
        for key, lab in [("rate_all", "all collisions"), ("rate_norep", "repeats left out")]:
            if p == "anyway" or key == "rate_all":
                policy_lines(s, p, key, lab)
    s.say(f"\nCPU per run: mean {mean_cpu(s.runs('fig2')):.2f} s")
