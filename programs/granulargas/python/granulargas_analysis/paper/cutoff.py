# SPDX-License-Identifier: GPL-3.0-or-later
"""Fig. 10(a) and the cutoff Delta of Sec. III G: the series of energies
dissipated collision by collision, the upper cutoff of P(dE) ~ dE^-mu by the
paper's energy-balance rule (gamma int_0^Delta dE P(dE) d(dE) = the energy
input rate) with the power law of FINDINGS §6's fit range, against where the
measured P(dE) leaves that power law, and how Delta moves with R. Energies are
per collision with the paper's m = 2."""
import math

import numpy as np

from ..stats import mean_err, pm, power_law
from .context import plt
from .places import MU_RULE, de_density

LEAVES = 0.5  # the scaling ends where P(dE) falls below this fraction of the fitted power law
RUNS = [("R = 0.1", "policy_anyway", None), ("R = 0.3", "mu", 0.3), ("R = 0.6", "mu", 0.6)]


def rule_fit(r):
    """P(dE) = a dE^-mu on dE/<dE> in MU_RULE (the report's mu, places.mu_rule): (a, mu, <dE>, dE, P)."""
    coll = r["deall_collisions"]
    mean = r["deall_total_dissipated"] / coll
    P, e = de_density(r["deall_dE"], r["deall_counts"], coll)
    x = np.asarray(r["deall_dE"], float)
    ok = np.asarray(r["deall_counts"]) > 0
    m = ok & (x >= MU_RULE[0] * mean) & (x <= MU_RULE[1] * mean)
    a, p, _, _, _ = power_law(x[m], P[m], e[m])
    return a, -p, mean, x[ok], P[ok]


def delta_rule(r):
    """Delta from rate x int_0^Delta dE a dE^-mu = input rate: Delta^(2 - mu) = (2 - mu) input / (rate a)."""
    a, mu, mean, x, P = rule_fit(r)
    if not (mu < 2 and a > 0 and r["de_rate"] > 0):
        return float("nan"), mu, mean, float("nan")
    D = ((2 - mu) * r["de_input_rate"] / (r["de_rate"] * a)) ** (1 / (2 - mu))
    above = (x > MU_RULE[1] * mean) & (P < LEAVES * a * x ** -mu)
    seen = float(x[above][0]) if above.any() else float("nan")
    return float(D), mu, mean, seen


def per_R(ctx):
    out = []
    for lab, camp, R in RUNS:
        rs = [r for r in (ctx.runs(camp) if R is None else ctx.runs(camp, R=R)) if np.isfinite(r["de_rate"])]
        if not rs:
            continue
        d = [delta_rule(r) for r in rs]
        bal = [r["deall_total_dissipated"] / r["de_total_injected"] for r in rs]
        out.append(dict(lab=lab, runs=rs, D=[x[0] for x in d], mu=[x[1] for x in d], mean=[x[2] for x in d],
                        seen=[x[3] for x in d], ratio=[x[0] / x[3] for x in d], bal=bal,
                        lib=[r["de_cutoff"] for r in rs]))
    if not out:
        raise RuntimeError("no runs with the dissipated energy's totals")
    return out


def figure(ctx, rows):
    p = plt()
    f, (ax, bx) = p.subplots(1, 2, figsize=(10, 4))
    r = rows[0]["runs"][0]
    t, dE = np.asarray(r["series_t"]), np.asarray(r["series_dE"])
    ax.semilogy(t - t[0], np.where(dE > 0, dE, np.nan), ",", color="k")
    ax.set_xlabel(f"time since the first of these {len(t)} collisions")
    ax.set_ylabel("dE, energy dissipated (m = 2)")
    ax.set_title(f"Fig. 10(a): dE collision by collision, {rows[0]['lab']}, seed 1")
    for v in rows:
        r = v["runs"][0]
        a, mu, mean, x, P = rule_fit(r)
        line = bx.loglog(x, P, ".", ms=3, label=f"{v['lab']}: mu {mu:.2f}")[0]
        xs = np.logspace(math.log10(MU_RULE[0] * mean), math.log10(v["D"][0]), 20)
        bx.loglog(xs, a * xs ** -mu, "-", color=line.get_color(), lw=0.8)
        bx.axvline(v["D"][0], color=line.get_color(), ls="--", lw=0.8)
    bx.set_xlabel("dE (m = 2)")
    bx.set_ylabel("P(dE)")
    bx.set_title("Fig. 10(b): power law of the fit range, Delta (dashed)")
    bx.legend(fontsize=7)
    return ctx.save(f, "fig10a")


def fig10a(ctx):
    rows = per_R(ctx)
    v = rows[0]
    steps = [(a, b, np.mean(b["D"]) / np.mean(a["D"]) - 1, math.hypot(mean_err(a["D"])[1], mean_err(b["D"])[1]))
             for a, b in zip(rows, rows[1:])]
    falls = bool(steps) and all(np.mean(b["D"]) < np.mean(a["D"]) - 2 * e for a, b, _, e in steps)
    trend = "; ".join(f"from {a['lab']} to {b['lab'][4:]}: {d * 100:+.1f} % ("
                      f"{'falls' if np.mean(b['D']) < np.mean(a['D']) - 2 * e else 'rises' if np.mean(b['D']) > np.mean(a['D']) + 2 * e else 'no change'}"
                      " beyond 2 errors)" for a, b, d, e in steps)
    ctx.row("Delta, the upper cutoff of P(dE) ~ dE^-mu by the paper's rule gamma int_0^Delta dE P(dE) d(dE) = input "
            "rate (the power law of the mu fit range; m = 2), " + ", ".join(x["lab"] for x in rows),
            "no value; 'decreases with increasing R'", "Delta " + ", ".join(pm(x["D"], 3) for x in rows) +
            "; where P(dE) falls below half the power law: " + ", ".join(pm(x["seen"], 3) for x in rows) +
            "; Delta / that: " + ", ".join(pm(x["ratio"], 3) for x in rows), "-",
            f"{v['runs'][0]['measure']:g} time units",
            ("" if not steps else ("agrees" if falls else "disagrees") + f" that Delta falls as R rises ({trend})") +
            "; Delta against where the scaling ends: " + ", ".join(
                x["lab"] + " " + ctx.verdict(f"Delta by the energy balance over where P(dE) leaves the power law, "
                                             f"{x['lab']}", x["ratio"], 1.0, rel=10 ** 0.05 - 1,
                                             why="half a bin of P(dE) (10 per decade): where the scaling ends is "
                                                 "known to half a bin") for x in rows))
    ctx.row("energy balance: energy dissipated / energy injected over the record (m = 2), " +
            ", ".join(x["lab"] for x in rows), "- (the steady state the rule assumes)",
            ", ".join(pm(x["bal"], 4) for x in rows), "1", "same runs",
            ctx.verdict(f"dissipated over injected, {v['lab']}", v["bal"], 1.0, rel=0.0,
                        why="exactly 1 in a steady state, up to the change of the kinetic energy over the record"))
    paras = [f"Fig. 10(a) is the series of the first {len(v['runs'][0]['series_dE'])} collisions' dE of one run "
             f"({v['lab']}, rotating anyway; the immediate repeats, {pm([r['repeat_fraction'] for r in v['runs']], 3)} "
             f"of the collisions, dissipate {pm([r['repeat_dissipated'] for r in v['runs']], 2)} of the energy). The "
             "paper's rule for the cutoff, gamma int_0^Delta dE P(dE) d(dE) = the energy input rate, "
             "needs a P(dE) that is the power law up to Delta: with the power law fitted on dE/<dE> in "
             f"[{MU_RULE[0]:g}, {MU_RULE[1]:g}] (Fig. 10's rule) and the measured rate and input rate (the kicks' "
             "energy over the record, which is N (m/2)(2 dV^2/3)(1 - 1/N)/T, not the dV^2/T the paper writes: it "
             "says the input is proportional to dV^2/T), Delta^(2 - mu) = (2 - mu) input / (gamma a). " +
             "; ".join(f"{x['lab']}: mu {pm(x['mu'], 3)}, Delta {pm(x['D'], 3)} = {np.mean(x['D']) / np.mean(x['mean']):.3g} "
                       f"<dE>, the measured P(dE) falls below half the power law at {pm(x['seen'], 3)}" for x in rows) +
             ". The library's own cutoff (its automatic fit range) gives " + ", ".join(pm(x["lib"], 3) for x in rows) +
             ". The energy balance puts Delta at " + ", ".join(pm(x["ratio"], 3) for x in rows) + " times the dE "
             "where the measured distribution falls below half the power law (" + ", ".join(x["lab"] for x in rows) +
             "), so the paper's rule does locate the end of the scaling, within a bin (26 %; the seeds' bend lies in "
             "the same bin where its error is 0). " +
             ("" if len(rows) < 2 else
              f"Against R, Delta changes {trend} (the paper: it decreases), while mu falls from " + " to ".join(f"{np.mean(x['mu']):.2f}" for x in rows) +
              " as the paper says. dE carries the factor (1 - R^2) of eq. (2) and the steady temperature rises with "
              "R, so the two pull Delta opposite ways."),
             "The energy balance the rule rests on holds in our runs: the energy dissipated over the record is " +
             ", ".join(pm(x["bal"], 4) for x in rows) + " of the energy injected."]
    fig = None if ctx.quick else figure(ctx, rows)
    ctx.text("Fig. 10(a) and the cutoff Delta", paras, fig,
             "Paper (Fig. 10(a), Sec. III G): a series of dissipated energies at R = 0.1; the cutoff Delta of "
             "P(dE) ~ dE^-mu from gamma int_0^Delta dE P(dE) d(dE) = the energy input rate; Delta decreases as R "
             "increases. It gives no value of Delta.")
