# SPDX-License-Identifier: GPL-3.0-or-later
"""Figs. 3, 4 and 10: the places of dissipation, their spectrum exponent
alpha (per window of 20480 places, with and without the immediate repeats),
their clustering, and the distribution of the energy dissipated per
collision with its exponent mu under FINDINGS §6's rule."""
import math

import numpy as np

from ..stats import mean_err, pm, wfit
from .context import PAPER, plt

MU_RULE = (1e-5, 1.0)  # FINDINGS §6: dE / <dE> in [1e-5, 1]
MU_VARIANTS = [(lo, hi) for lo in (1e-6, 1e-5, 1e-4) for hi in (10 ** -0.5, 1.0) if (lo, hi) != MU_RULE]


def low_f(r, stream):
    """alpha of the whole record's spectrum below 1/20 cycle per collision."""
    return wfit(r[stream + "_long_logf"], r[stream + "_long_logP"], r[stream + "_long_logP_err"], 0, 0.05)[0]


def de_density(x, c, coll, bins=10):
    x, c = np.asarray(x, float), np.asarray(c, float)
    w = x * (10 ** (0.5 / bins) - 10 ** (-0.5 / bins))
    return c / (coll * w), np.sqrt(np.maximum(c, 1)) / (coll * w)


def mu_rule(r, st, lo, hi):
    coll = r[st + "_collisions"]
    mean = r[st + "_total_dissipated"] / coll
    P, e = de_density(r[st + "_dE"], r[st + "_counts"], coll)
    P = np.where(np.asarray(r[st + "_counts"]) > 0, P, 0)
    return wfit(r[st + "_dE"], P, e, lo * mean, hi * mean)[0]


def policy_table(pol):
    """Per policy, with and without the repeats: one line each."""
    tab = ["| R = 0.1 | rate | repeats / collisions | alpha (20480-place windows) | alpha, low f (f <= 1/20) | "
           "places' dispersion, 7 x 7 | mu (rule) |", "|---|---|---|---|---|---|---|"]
    for pname, rs in pol.items():
        if not rs:
            continue
        for st, lab in [("all", pname), ("norep", pname + ", repeats left out")]:
            if st == "norep" and pname != "anyway":
                continue
            rate = pm([r["rate_all" if st == "all" else "rate_norep"] for r in rs], 4)
            frac = pm([r["repeat_fraction"] for r in rs], 3) if st == "all" else "0"
            al = pm([np.mean(r[st + "_alpha_windows"]) for r in rs if r[st + "_alpha_windows"]], 3)
            lf = pm([low_f(r, st) for r in rs], 3)
            dsp = pm([r[st + "_disp"][0] for r in rs], 3)
            mu = pm([mu_rule(r, "deall" if st == "all" else "denorep", *MU_RULE) for r in rs], 3)
            tab.append(f"| {lab} | {rate} | {frac} | {al} | {lf} | {dsp} | {mu} |")
    return "\n".join(tab)


def spectrum_figure(ctx, A, pol):
    p = plt()
    f, (ax, bx) = p.subplots(1, 2, figsize=(10, 4))
    r = A[0]
    # log_frequency / log_power are the log-binned spectrum (cycles per collision, power), not logarithms
    ax.loglog(2048 * np.array(r["all_long_logf"]), np.array(r["all_long_logP"]), label="rotate anyway, all collisions")
    ax.loglog(2048 * np.array(r["norep_long_logf"]), np.array(r["norep_long_logP"]),
              label="rotate anyway, repeats left out")
    if pol["resample"]:
        rr = pol["resample"][0]
        ax.loglog(2048 * np.array(rr["all_long_logf"]), np.array(rr["all_long_logP"]), label="resample")
    ax.set_xlabel("f (paper's units: 2048 x cycles per collision)")
    ax.set_ylabel("P(f) (library's normalisation)")
    ax.set_title("Fig. 4: spectrum of places, R = 0.1, seed 1")
    ax.legend(fontsize=8)
    Rs = sorted({float(x["R"]) for x in ctx.runs("fig2_anyway")})
    for key, lab in [("all_alpha_windows", "with repeats"), ("norep_alpha_windows", "without repeats")]:
        m_, e_ = zip(*[mean_err([np.mean(x[key]) for x in ctx.runs("fig2_anyway", R=R) if x[key]])[:2]
                       for R in Rs])
        bx.errorbar(Rs, m_, e_, fmt="o-", label=lab)
    bx.axhline(0.49, color="k", ls=":", label="paper, R = 0.1")
    bx.set_xlabel("R")
    bx.set_ylabel("alpha")
    bx.set_title("Fig. 4(b): alpha against R, rotate anyway")
    bx.legend(fontsize=8)
    return ctx.save(f, "fig4")


def fig3_4(ctx):
    pol = {p: ctx.runs(f"policy_{p}") for p in ["anyway", "resample", "skip"]}
    A = pol["anyway"]
    aw = [np.mean(r["all_alpha_windows"]) for r in A if r["all_alpha_windows"]]
    nw = [np.mean(r["norep_alpha_windows"]) for r in A if r["norep_alpha_windows"]]
    low = [low_f(r, "norep") for r in A]
    nwin = sum(len(r["all_alpha_windows"]) for r in A)
    other = "; ".join(f"{p} {pm([np.mean(r['all_alpha_windows']) for r in rs if r['all_alpha_windows']], 3)}"
                      for p, rs in pol.items() if p != "anyway" and rs)
    ctx.row("alpha (Fig. 4, R = 0.1): spectrum of collision places, 20480-place windows, full range",
            "0.49 +- 0.01", f"{pm(aw, 3)} rotate anyway ({nwin} windows)", "-",
            f"{A[0]['measure']:g} time units" if A else "-",
            ctx.verdict("alpha, R = 0.1, with the repeats", aw, PAPER["alpha"], ref_err=0.01) +
            " with the repeats; without them " +
            ctx.verdict("alpha, R = 0.1, repeats left out", nw, PAPER["alpha"], ref_err=0.01))
    v_with = "marginal" if ctx.verdicts[-2].marginal else ctx.verdicts[-2].word()
    ctx.row("alpha without the repeats (same windows)", "-", f"{pm(nw, 3)}" + (f"; {other}" if other else ""), "-",
            "same runs", "no single power law: white above 1/20 cycle per collision")
    ctx.row("alpha without the repeats, low f (f <= 1/20 cycle per collision, whole record)", "-", pm(low, 3), "-",
            "same runs", "the correlated part, present in every policy")
    if ctx.quick:
        ctx.check("alpha with repeats", np.mean(aw), ["policy_anyway"])
        ctx.check("alpha without repeats", np.mean(nw), ["policy_anyway"])
        ctx.check("alpha low f without repeats", np.mean(low), ["policy_anyway"])
    d_all = np.array([r["all_disp"] for r in A])
    d_nr = np.array([r["norep_disp"] for r in A])
    dd = np.array([r["all_disk_disp"] for r in A])
    ctx.row("Fig. 3 clustering: index of dispersion of the places' counts on 7 x 7 cells (20480-place windows)",
            "clustered (qualitative)", f"{pm(d_all[:, 0], 3)} with repeats, {pm(d_nr[:, 0], 3)} without; "
            f"the disks' own {pm(dd[:, 0], 2)}", "1 for independent uniform places; 5.5 for the elastic gas "
            "(FINDINGS §1)", "same runs", "agrees in every policy; not an artefact of the repeats")
    paras = [
        f"alpha = {pm(aw, 3)} rotating anyway, with the immediate repeats counted, is "
        f"{(np.mean(aw) / PAPER['alpha'] - 1) * 100:+.1f} % from the paper's 0.49 ({v_with}); without them it is "
        f"{pm(nw, 3)}" + (f" (other policies: {other})" if other else "") +
        f". Without repeats the spectrum is not one power law: slope {pm(low, 3)} below 1/20 cycle per collision, "
        f"white above; the repeats put a place twice or more in a row, which rolls the high-frequency half off "
        f"(FINDINGS §1 has the duplication model that reproduces the roll-off from the measured chain lengths). "
        f"The clustering of Fig. 3 is real in every policy: the places' index of dispersion on 7 x 7 cells is "
        f"{pm(d_all[:, 0], 3)} with and {pm(d_nr[:, 0], 3)} without repeats, against 1 for independent places. That "
        f"the paper's alpha includes the repeats is the same inference as for its rate (Fig. 2's section): with them "
        f"ours is {(np.mean(aw) / PAPER['alpha'] - 1) * 100:+.0f} % from 0.49, without them "
        f"{(np.mean(nw) / PAPER['alpha'] - 1) * 100:+.0f} %; the paper does not say.",
        policy_table(pol)]
    fig = spectrum_figure(ctx, A, pol) if not ctx.quick and A else None
    ctx.text("Figs. 3 and 4: places of dissipation and their spectrum", paras, fig,
             "Paper (Fig. 4): P(f) ~ f^-alpha with alpha = 0.49 +- 0.01 at R = 0.1 (gamma = 2438), "
             "20480 places; alpha falls to 0 as R -> 1.")


def mu_rows(ctx):
    rows = []
    for lab, camp, R in [("R = 0.1, rotate anyway", "policy_anyway", None), ("R = 0.1, resample", "policy_resample", None),
                         ("R = 0.3", "mu", 0.3), ("R = 0.6", "mu", 0.6)]:
        runs = ctx.runs(camp) if R is None else ctx.runs(camp, R=R)
        if not runs:
            continue
        mu = [mu_rule(r, "deall", *MU_RULE) for r in runs]
        munr = [mu_rule(r, "denorep", *MU_RULE) for r in runs]
        rng = np.mean([0.5 * (max(v) - min(v)) for v in
                       ([mu_rule(r, "deall", a, b) for a, b in MU_VARIANTS + [MU_RULE]] for r in runs)])
        auto = [r["deall_mu"] for r in runs]
        rows.append((lab, mu, munr, rng, auto, runs))
    if not rows:
        raise RuntimeError("no runs with P(dE)")
    return rows


def mu_figure(ctx, rows):
    p = plt()
    f, ax = p.subplots(figsize=(6, 4))
    for lab, mu, munr, rng, auto, runs in rows:
        r = runs[0]
        mean = r["deall_total_dissipated"] / r["deall_collisions"]
        P, e = de_density(r["deall_dE"], r["deall_counts"], r["deall_collisions"])
        ok = np.asarray(r["deall_counts"]) > 0
        ax.loglog(np.asarray(r["deall_dE"])[ok] / mean, P[ok] * mean, ".", label=f"{lab}: mu {np.mean(mu):.3f}")
    ax.axvspan(*MU_RULE, color="0.9")
    ax.set_xlabel("dE / <dE> (energies with m = 2)")
    ax.set_ylabel("P(dE) <dE>")
    ax.set_title("Fig. 10: dissipated energy per collision (shaded: fit range)")
    ax.legend(fontsize=7)
    return ctx.save(f, "fig10")


def fig10(ctx):
    rows = mu_rows(ctx)
    lab, mu, munr, rng, auto, runs = rows[0]
    ctx.row("mu (Fig. 10, R = 0.1): P(dE) ~ dE^-mu, fitted on dE/<dE> in [1e-5, 1]", "0.91 +- 0.02",
            f"{pm(mu, 3)} +- {rng:.2f} (range) rotate anyway; {pm(munr, 3)} repeats left out; the library's "
            f"automatic range {pm(auto, 3)}", "-", f"{runs[0]['measure']:g} time units",
            ctx.verdict("mu, R = 0.1, with the range error", mu, PAPER["mu"], ref_err=0.02, sys_err=rng) +
            " within the range error; without it " +
            ctx.verdict("mu, R = 0.1, seed error alone", mu, PAPER["mu"], ref_err=0.02))
    if ctx.quick:
        ctx.check("mu, fitted on dE / mean dE in [1e-5, 1], R = 0.1", np.mean(mu), ["policy_anyway"])
    paras = ["Rule (FINDINGS §6): fit P(dE) on dE/<dE> in [1e-5, 1], <dE> the run's mean dissipated energy per "
             "collision; the range error is half the spread of mu when either end moves by a decade (the upper "
             "end down by half a decade). Under this rule mu does not drift with the run length, unlike the "
             "library's automatic range.",
             "; ".join(f"{lab}: mu = {pm(mu, 3)} +- {rng:.2f} (range), without repeats {pm(munr, 3)}"
                       for lab, mu, munr, rng, auto, runs in rows) + "."]
    fig = None if ctx.quick else mu_figure(ctx, rows)
    ctx.text("Fig. 10: energy dissipated per collision", paras, fig,
             "Paper (Fig. 10): P(dE) ~ dE^-mu with mu = 0.91 +- 0.02 at R = 0.1.")
