# SPDX-License-Identifier: GPL-3.0-or-later
"""Fig. 2 and the default rotation policy: the collision rate at R = 0.1
(steady and over the first 7 time units), the immediate repeats, R = 0.8
against Enskog, and the Fig. 2 fit over R."""
import numpy as np

from .. import theory
from ..stats import collision_rate_fit, mean_err, pm
from .context import N0, PAPER, PHI, paper_fit, plt

FIT_08 = "R = 0.8, beyond the R = 0.2 .. 0.5 of its Fig. 2(a)"
FIT_WHY = ("the paper's fit evaluated at R = 0.1, not a measured point: a fit of that form misses single points "
           "by a few per cent (see the refit of Fig. 2)")


def steady_rows(ctx):
    """The R = 0.1 rows; returns what the text needs."""
    pol = ctx.runs("policy_anyway")
    g = [r["rate_all"] for r in pol]
    gn = [r["rate_norep"] for r in pol]
    rep = [r["repeat_fraction"] for r in pol]
    meas = pol[0]["measure"] if pol else 0
    others = {p: ctx.runs(f"policy_{p}") for p in ["resample", "skip"]}
    tr = ctx.runs("transient")
    g7 = [np.mean(np.array(r["rate_v"])[np.array(r["rate_t"]) <= 7 + 1e-9]) for r in tr]
    oth = "; ".join(f"{p} {pm([r['rate_all'] for r in rs], 4)}" for p, rs in others.items() if rs)
    miss = [abs(np.mean([r["rate_all"] for r in rs]) / 2927 - 1) * 100 for rs in others.values() if rs]
    ctx.row("collision rate gamma at R = 0.1, steady (whole system, per unit time)", "2927 (its Fig. 2 fit)",
            f"{pm(g, 4)} rotate anyway; {pm(gn, 4)} with the repeats left out" + (f"; {oth}" if oth else ""),
            f"{theory.gamma_enskog(N0, PHI, np.mean([r['T_g'] for r in pol])):.0f} (Enskog-Henderson at the measured T_g)",
            f"{meas:g} time units after 30",
            ctx.verdict("gamma, R = 0.1, rotate anyway, against the paper's fit", g, 2927, rel=0.03, why=FIT_WHY) +
            " rotating anyway; " + ctx.verdict("gamma, R = 0.1, repeats left out, against the paper's fit", gn,
                                              2927, rel=0.03, why=FIT_WHY) + " without the repeats")
    ctx.row("gamma at R = 0.1, the first 7 time units after a random start (E0 = 1.652e-3, m = 2)",
            "2438 (text, Fig. 4)", pm(g7, 4) + " rotate anyway", "-", "7 time units",
            ctx.verdict("gamma, R = 0.1, first 7 time units, against the text's 2438", g7, 2438))
    ctx.row("immediate same-pair repeats / collisions, R = 0.1 rotate anyway", "- (not mentioned)", pm(rep, 3), "0",
            f"{meas:g} time units", "an artefact of rotating inward; the paper's rate and alpha match ours with them "
            "and not without (an inference: the paper does not mention them; see the text)")
    return g, gn, rep, g7, oth, miss


def repeats_inference(g, gn, g7, miss):
    """Why the report says the paper's rate includes the repeats: an inference from the numbers."""
    return ("That the paper's collision rate counts the immediate repeats is an inference, not the paper's word: it "
            "does not mention them, nor how its 5-degree rotation treats a pair it turns inward. The evidence is "
            f"numerical: with the repeats our steady rate is {np.mean(g):.0f}, {(np.mean(g) / 2927 - 1) * 100:+.0f} % "
            f"from the paper's fit at R = 0.1, and {np.mean(g7):.0f} over the first 7 time units, "
            f"{(np.mean(g7) / 2438 - 1) * 100:+.1f} % from its text's 2438; without them {np.mean(gn):.0f}, "
            f"{(np.mean(gn) / 2927 - 1) * 100:+.0f} % from the fit" +
            (f", and the policies that make no repeats miss it by {min(miss):.0f}-{max(miss):.0f} %" if miss else "") +
            ". alpha says the same (Figs. 3 and 4). A simulation that dropped the repeats and "
            "differed otherwise (another rotation, a denser start) could match too; the paper gives nothing to "
            "rule that out.")


def enskog_rows(ctx):
    r8 = ctx.runs("r08")
    g8 = [r["rate_all"] for r in r8]
    ge8 = [theory.gamma_enskog(N0, PHI, r["T_g"]) for r in r8]
    ratio8 = np.divide(g8, ge8)
    ctx.row("gamma at R = 0.8 (the Fig. 1 system)", f"{paper_fit(0.8):.1f} (its fit, extrapolated)",
            f"{pm(g8, 4)}; / Enskog {pm(ratio8, 3)}",
            f"{theory.gamma_enskog(N0, PHI, PAPER['E_inf']):.1f} (Enskog at the paper's own T_g = E_inf = 1.21e-3)",
            f"{r8[0]['measure']:g} time units" if r8 else "-",
            "with the paper's fit: " + ctx.verdict("gamma, R = 0.8, against the paper's fit extrapolated", g8,
                                                   paper_fit(0.8), printed=f"{paper_fit(0.8):.1f}", rel=0.03,
                                                   why=FIT_WHY.replace("R = 0.1", FIT_08))
            + "; with Enskog: " + ctx.verdict("gamma / Enskog, R = 0.8", ratio8, 1.0, rel=0.005,
                                              why="Enskog-Henderson is an approximation (allowed 0.5 %)"))
    return r8, g8, ratio8


def fit_over_r(ctx, r8, g8, paras):
    """The full plan's Fig. 2: the rates against R, refitted with the paper's form; the figure."""
    Rs = sorted({float(r["R"]) for r in ctx.runs("fig2_anyway")})
    rows = []
    for key in ["rate_all", "rate_norep"]:
        m_, e_ = zip(*[mean_err([r[key] for r in ctx.runs("fig2_anyway", R=R)])[:2] for R in Rs])
        rows.append((m_, e_))
    par, chi2 = collision_rate_fit(Rs, *rows[0])
    dev = max(abs(m / paper_fit(R) - 1) for m, R in zip(rows[0][0], Rs))
    f2 = ctx.runs("fig2_anyway", R=Rs[0])
    ctx.row("Fig. 2 fit gamma0 + gamma1 / R^(2c): c", "0.635", f"{par[2]:.3f} (refitted to our rotate-anyway "
            f"rates, chi2/dof {chi2:.0f})", "-", f"{f2[0]['measure']:g} time units per R, {len(f2)} seeds",
            f"rates within {dev * 100:.0f} % of the paper's fit at every R; the form "
            + ("does not describe the data within errors" if chi2 > 3 else "describes the data"))
    paras.append(f"Fig. 2 (R = {Rs[0]:g} .. {Rs[-1]:g}, 4 seeds, 100 time units each): rotating anyway lies "
                 f"within {dev * 100:.0f} % of the paper's fit at every R; refitted, c = {par[2]:.3f} "
                 f"(gamma0 = {par[0]:.0f}, gamma1 = {par[1]:.0f}; the paper's 505.0, 130.1, 0.635), with "
                 f"chi2/dof = {chi2:.0f}: the form fits the shape only.")
    p = plt()
    f, ax = p.subplots(figsize=(6, 4))
    ax.errorbar(Rs, rows[0][0], rows[0][1], fmt="o", label="rotate anyway")
    ax.errorbar(Rs, rows[1][0], rows[1][1], fmt="s", label="rotate anyway, repeats left out")
    Rr = sorted({float(r["R"]) for r in ctx.runs("fig2_resample")})
    if Rr:
        mr = [mean_err([r["rate_all"] for r in ctx.runs("fig2_resample", R=R)])[0] for R in Rr]
        ax.plot(Rr, mr, "^", label="resample")
    x = np.linspace(0.1, 0.8, 100)
    ax.plot(x, paper_fit(x), "k:", label="paper's fit")
    if r8:
        ax.plot([0.8], [np.mean(g8)], "o", color="C0")
        ax.plot([0.8], [theory.gamma_enskog(N0, PHI, PAPER["E_inf"])], "kx", label="Enskog at the paper's T_g")
    ax.set_xlabel("R")
    ax.set_ylabel("collisions per unit time")
    ax.legend(fontsize=8)
    ax.set_title("Fig. 2: collision rate, N = 1024")
    return ctx.save(f, "fig2")


def fig2(ctx):
    g, gn, rep, g7, oth, miss = steady_rows(ctx)
    r8, g8, ratio8 = enskog_rows(ctx)
    if ctx.quick:
        ctx.check("gamma(R = 0.1), steady", np.mean(g), ["policy_anyway"])
        ctx.check("gamma(R = 0.1), first 7 units", np.mean(g7), ["transient"])
        ctx.check("gamma(R = 0.8) / Enskog", np.mean(ratio8), ["r08"])
        ctx.check("repeat fraction, R = 0.1", np.mean(rep), ["policy_anyway"])
    paras = [
        f"The default rotation policy is decided on the paper's own numbers (docs/model.md): rotating anyway gives "
        f"{pm(g, 4)} at R = 0.1 against its fit's 2927, and {pm(g7, 4)} over the first 7 time units after a random "
        f"start against its text's 2438; " + (f"{oth} miss the fit by {min(miss):.0f}-{max(miss):.0f} %. " if oth else "") +
        f"At R = 0.1, {np.mean(rep) * 100:.1f} % of the collisions rotating anyway are immediate same-pair repeats "
        f"(same pair as both disks' previous collision, less than 1e-9 time units later); without them the rate is "
        f"{pm(gn, 4)}, that of resample. At R = 0.8 the paper's fit gives {paper_fit(0.8):.1f}, 20 % below Enskog at "
        f"the paper's own T_g and below us ({pm(g8, 4)}, {pm(ratio8, 3)} of Enskog)."]
    paras.append(repeats_inference(g, gn, g7, miss))
    fig = None if ctx.quick else fit_over_r(ctx, r8, g8, paras)
    ctx.text("Fig. 2 and the default policy: collision rates", paras, fig,
             "Paper (Fig. 2 and text): gamma = gamma0 + gamma1/(1 - eps)^c, gamma0 = 505.045, gamma1 = 130.064, "
             "c = 0.635 (its Fig. 2(a) shows R = 0.2 .. 0.5; the range of the fit is not stated); gamma = 2438 at R = 0.1 "
             "(text, Fig. 4).")
