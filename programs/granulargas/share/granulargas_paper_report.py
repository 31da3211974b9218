# SPDX-License-Identifier: GPL-3.0-or-later
"""The analysis of `granulargas paper`: runs -> numbers, figures, bands, report.

Every "+-" is the standard error of the mean over independent runs (seeds),
the number of runs in parentheses, unless a line says otherwise. Power-law
fits follow the library's rule (weighted least squares of log y on log x,
the error scaled by sqrt(chi^2/dof) when that exceeds 1). Energies are per
disk, E = (m/2) T_g with m = 2 (the paper's). The rules, bands and verdicts
come from investigations/FINDINGS.md (quoted as FINDINGS §N).
"""
import glob
import json
import math
import os
import sys

import numpy as np

import granulargas_paper_theory as theory

N0, PHI = 1024, 0.16
MASS = 2.0
PAPER = {"gamma_text": 2438.0, "fit": (505.045, 130.064, 0.635), "alpha": 0.49, "mu": 0.91, "E_inf": 1.21e-3,
         "A": 4.42e-4, "b": 0.38, "lambda": 0.65, "c0": 4.97e-3, "beta1": 1.39, "beta2": 1.40, "s0": 0.55}
MU_RULE = (1e-5, 1.0)  # FINDINGS §6: dE / <dE> in [1e-5, 1]
MU_VARIANTS = [(lo, hi) for lo in (1e-6, 1e-5, 1e-4) for hi in (10 ** -0.5, 1.0) if (lo, hi) != MU_RULE]
FINDINGS = "../investigations/FINDINGS.md"


class Ctx:
    def __init__(self, d, quick):
        self.dir, self.quick = d, quick
        self.rows, self.checks, self.sections, self.figures = [], [], [], {}

    def load(self, pattern):
        out = []
        for f in sorted(glob.glob(os.path.join(self.dir, "runs", pattern + ".json"))):
            with open(f) as fh:
                d = json.load(fh)
            d["_name"] = os.path.basename(f)[:-5]
            out.append(d)
        return out

    def row(self, quantity, paper, ours, theory_, length, verdict):
        self.rows.append((quantity, paper, ours, theory_, length, verdict))

    def check(self, what, value, lo, hi, basis):
        """A --quick band: value must lie in [lo, hi]."""
        ok = bool(np.isfinite(value) and lo <= value <= hi)
        self.checks.append((what, value, lo, hi, basis, ok))

    def text(self, title, paragraphs, fig=None, caption=None):
        self.sections.append((title, paragraphs, fig, caption))


def mean_err(v):
    v = np.asarray([x for x in v if x is not None and np.isfinite(x)], float)
    if len(v) == 0:
        return float("nan"), float("nan"), 0
    if len(v) == 1:
        return float(v[0]), float("nan"), 1
    return float(v.mean()), float(v.std(ddof=1) / math.sqrt(len(v))), len(v)


def pm(v, digits=3, scale=1.0):
    m, e, n = mean_err(np.asarray(v, float) * scale) if not isinstance(v, tuple) else v
    if not np.isfinite(e):
        return f"{m:.{digits}g} (1 run, no error)"
    return f"{m:.{digits}g} +- {e:.2g} ({n})"


def wfit(x, y, e, lo=-np.inf, hi=np.inf):
    """Weighted power-law fit y ~ x^-a on lo <= x <= hi: (a, error, chi2/dof, n)."""
    x, y, e = (np.asarray(v, float) for v in (x, y, e))
    m = (x >= lo) & (x <= hi) & (y > 0) & (e > 0) & np.isfinite(y)
    if m.sum() < 3:
        return float("nan"), float("nan"), float("nan"), int(m.sum())
    lx, ly, w = np.log(x[m]), np.log(y[m]), (y[m] / e[m]) ** 2
    A = np.vstack([np.ones_like(lx), lx]).T
    cov = np.linalg.inv(A.T @ (A * w[:, None]))
    p = cov @ (A.T @ (w * ly))
    chi2 = float(((ly - A @ p) ** 2 * w).sum() / (m.sum() - 2))
    return -p[1], math.sqrt(cov[1, 1] * max(1.0, chi2)), chi2, int(m.sum())


def lin_fit(X, y, w):
    X, y, w = np.asarray(X, float), np.asarray(y, float), np.asarray(w, float)
    cov = np.linalg.inv(X.T @ (X * w[:, None]))
    p = cov @ (X.T @ (w * y))
    chi2 = float(((y - X @ p) ** 2 * w).sum() / max(1, len(y) - X.shape[1]))
    return p, cov, chi2


def cmp(m, e, ref, ref_err=0.0, rel=0.0):
    """'agrees' or 'disagrees', from the numbers: |ours - ref| against 2 x the combined error
    (ours over seeds, the paper's stated error, and a stated relative tolerance for the paper's
    precision), with the deviation."""
    e = e if np.isfinite(e) else 0.0
    tol = 2 * math.sqrt(e * e + ref_err * ref_err + (rel * ref) ** 2)
    word = "agrees" if abs(m - ref) <= tol else "disagrees"
    return f"{word} ({(m / ref - 1) * 100:+.1f} %)"


def paper_fit(R):
    g0, g1, c = PAPER["fit"]
    return g0 + g1 / (R * R) ** c


def manifest(ctx):
    rows = {}
    path = os.path.join(ctx.dir, "manifest.tsv")
    if os.path.exists(path):
        for line in open(path):
            f = line.rstrip("\n").split("\t")
            rows[f[0]] = (float(f[1]), float(f[3]))
    return rows


def cpu_of(ctx, prefix):
    return sum(c for n, (_, c) in manifest(ctx).items() if n.startswith(prefix))


def plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as p
    return p


# ----------------------------------------------------------------------------
def fig1(ctx):
    st = ctx.load("fig1/steady_s*")
    einf = [np.mean(np.array(r["energy"])[np.array(r["time"]) >= r["t_steady"]]) for r in st]
    Em, Ee, n = mean_err(einf)
    L = st[0]["t_total"] - st[0]["t_steady"] if st else 0
    ctx.row("E_inf, steady energy per disk (R = 0.8, m = 2)", "1.21e-3", pm(einf, 5), "-", f"{L:g} time units after "
            f"{st[0]['t_steady']:g}" if st else "-",
            cmp(Em, Ee, PAPER["E_inf"], rel=0.005) + " (paper's precision 0.5 %)")
    if ctx.quick:
        ctx.check("E_inf (m = 2)", Em, 1.204e-3 - 3.6e-5, 1.204e-3 + 3.6e-5, "FINDINGS §10: 4 sd of 200-unit means")
    I = theory.input_rate_v2(0.001, 0.002, N0)
    K_E = 0.5 * (1 - 0.8 ** 2) * N0 * theory.sigma_of(N0, PHI) * theory.g_henderson(PHI) * math.sqrt(2 * math.pi)
    b_lin, b_ens = 1.5 * I / Em, 1.5 * K_E * math.sqrt(Em)
    bs = {}
    for tag in ["above", "below"]:
        runs = ctx.load(f"fig1/{tag}_s*")
        bs[tag] = [1 / r["fit_tau"][0] for r in runs if r.get("fit_tau") and r["fit_tau"][0]]
    ba, bb = mean_err(bs["above"]), mean_err(bs["below"])
    ctx.row("b', relaxation rate of E(t) (fit E_inf + A exp(-b' t) on [0, 20])", "0.38",
            f"{pm(ba)} from E0 = E_inf + A = 1.652e-3; {pm(bb)} from E0 = 0.768e-3 = E_inf - A (m = 2)",
            f"{b_lin:.3f} (linearised energy balance), {b_ens:.3f} (Enskog)", "40 time units",
            f"from above (the caption's start): {cmp(ba[0], ba[1], PAPER['b'])}; from below: "
            f"{cmp(bb[0], bb[1], PAPER['b'])}")
    if ctx.quick:
        ctx.check("b' from E_inf + A", ba[0], 0.47 - 0.13, 0.47 + 0.13, "FINDINGS §10: per-run sd 0.124 / sqrt(8), 3 sd")
        ctx.check("b' from E_inf - A", bb[0], 0.37 - 0.08, 0.37 + 0.08, "FINDINGS §10: per-run sd 0.072 / sqrt(8), 3 sd")
    paras = [
        f"Steady energy per disk E_inf = {pm(einf, 5)} (m = 2; E = (m/2) T_g = T_g for the paper's m) against the "
        f"paper's 1.21e-3.",
        f"b' disagrees with the paper's 0.38 by {(ba[0] / PAPER['b'] - 1) * 100:+.0f} % when E(t) starts at the "
        f"caption's E_inf + A: {pm(ba)} (one library fit per seed, window [0, 20]). Kinetic theory puts b' at "
        f"{b_lin:.3f} (the energy balance dE/dt = I - K E^(3/2) linearised about the measured E_inf, I = (2 dV^2/3T)"
        f"(1 - 1/N) = {I:.4g} per unit time for m = 2) or {b_ens:.3f} (the same with Enskog's K). Starting the same "
        f"distance below E_inf gives {pm(bb)}, which agrees with 0.38: the nonlinear E^(3/2) loss relaxes a hot "
        f"start faster than a cold one, and the linearised value lies between the two. The paper's 0.38 is what "
        f"a start below E_inf gives (FINDINGS §7 has the windows and starts)."]
    fig = None
    runs_a, runs_b = ctx.load("fig1/above_s*"), ctx.load("fig1/below_s*")
    if not ctx.quick and runs_a and "energy" in runs_a[0]:
        p = plt()
        f, ax = p.subplots(figsize=(6, 4))
        for runs, lab in [(runs_a, "E0 = 1.652e-3 (E_inf + A)"), (runs_b, "E0 = 0.768e-3 (E_inf - A)")]:
            t = np.array(runs[0]["time"])
            E = np.mean([r["energy"] for r in runs], 0)
            ax.plot(t, E * 1e3, label=f"{lab}, {len(runs)} seeds")
        ax.axhline(Em * 1e3, color="k", lw=0.8, ls="--", label=f"E_inf = {Em * 1e3:.4f}e-3")
        t = np.linspace(0, 40, 200)
        ax.plot(t, (1.21e-3 + 4.42e-4 * np.exp(-0.38 * t)) * 1e3, "k:", label="paper's fit")
        ax.set_xlabel("t")
        ax.set_ylabel("E per disk / 1e-3 (m = 2)")
        ax.legend(fontsize=8)
        ax.set_title("Fig. 1: relaxation, R = 0.8, N = 1024")
        fig = save(ctx, f, "fig1")
    ctx.text("Fig. 1: relaxation and the steady energy", paras, fig,
             "Paper (Fig. 1): E(t) fitted by E_inf + A exp(-b't), E_inf = 1.21e-3, A = 4.42e-4, b' = 0.38.")


def save(ctx, f, name):
    os.makedirs(ctx.figdir, exist_ok=True)
    path = os.path.join(ctx.figdir, name + ".png")
    f.tight_layout()
    f.savefig(path, dpi=90)
    plt().close(f)
    return name + ".png"


def refit_fig2(Rs, g, e):
    p = np.array(PAPER["fit"], float)
    x = np.asarray(Rs, float) ** 2
    g, e = np.asarray(g, float), np.asarray(e, float)
    w = 1 / e ** 2
    for _ in range(200):
        f = p[0] + p[1] * x ** -p[2]
        J = np.vstack([np.ones_like(x), x ** -p[2], -p[1] * x ** -p[2] * np.log(x)]).T
        H = J.T @ (J * w[:, None])
        step = np.linalg.solve(H, J.T @ (w * (g - f)))
        p = p + step
        if np.max(np.abs(step / p)) < 1e-12:
            break
    f = p[0] + p[1] * x ** -p[2]
    return p, float((((g - f) / e) ** 2).sum() / (len(x) - 3))


def fig2(ctx):
    pol = ctx.load("policy/anyway_s*")
    g = [r["rate_all"] for r in pol]
    gn = [r["rate_norep"] for r in pol]
    rep = [r["repeat_fraction"] for r in pol]
    meas = pol[0]["measure"] if pol else 0
    others = {p: ctx.load(f"policy/{p}_s*") for p in ["resample", "skip"]}
    tr = ctx.load("transient/anyway_s*")
    g7 = [np.mean(np.array(r["rate_v"])[np.array(r["rate_t"]) <= 7 + 1e-9]) for r in tr]
    oth = "; ".join(f"{p} {pm([r['rate_all'] for r in rs], 4)}" for p, rs in others.items() if rs)
    miss = [abs(np.mean([r["rate_all"] for r in rs]) / 2927 - 1) * 100 for rs in others.values() if rs]
    ctx.row("collision rate gamma at R = 0.1, steady (whole system, per unit time)", "2927 (its Fig. 2 fit)",
            f"{pm(g, 4)} rotate anyway; {pm(gn, 4)} with the repeats left out" + (f"; {oth}" if oth else ""),
            f"{theory.gamma_enskog(N0, PHI, np.mean([r['T_g'] for r in pol])):.0f} (Enskog-Henderson at the measured T_g)",
            f"{meas:g} time units after 30", cmp(np.mean(g), mean_err(g)[1], 2927, rel=0.03) +
            " rotating anyway (allowing 3 % for a value read off a fit); " +
            cmp(np.mean(gn), mean_err(gn)[1], 2927, rel=0.03) + " without the repeats")
    ctx.row("gamma at R = 0.1, the first 7 time units after a random start (E0 = 1.652e-3, m = 2)",
            "2438 (text, Fig. 4)", pm(g7, 4) + " rotate anyway", "-", "7 time units",
            cmp(np.mean(g7), mean_err(g7)[1], 2438))
    ctx.row("immediate same-pair repeats / collisions, R = 0.1 rotate anyway", "- (not mentioned)", pm(rep, 3), "0",
            f"{meas:g} time units", "an artefact of rotating inward; the paper's rate and alpha include them")
    r8 = ctx.load("r08/anyway_s*")
    g8 = [r["rate_all"] for r in r8]
    ge8 = [theory.gamma_enskog(N0, PHI, r["T_g"]) for r in r8]
    ratio8 = np.divide(g8, ge8)
    ctx.row("gamma at R = 0.8 (the Fig. 1 system)", f"{paper_fit(0.8):.1f} (its fit, extrapolated)",
            f"{pm(g8, 4)}; / Enskog {pm(ratio8, 3)}",
            f"{theory.gamma_enskog(N0, PHI, PAPER['E_inf']):.1f} (Enskog at the paper's own T_g = E_inf = 1.21e-3)",
            f"{r8[0]['measure']:g} time units" if r8 else "-",
            f"with the paper's fit: {cmp(np.mean(g8), mean_err(g8)[1], paper_fit(0.8))}; with Enskog: "
            f"{cmp(np.mean(ratio8), mean_err(ratio8)[1], 1.0, rel=0.005)} (0.5 %: T_g's error)")
    if ctx.quick:
        ctx.check("gamma(R = 0.1), steady", np.mean(g), 2500, 3100, "FINDINGS §10: per-run sd 55 at 200 units, 4 sd")
        ctx.check("gamma(R = 0.1), first 7 units", np.mean(g7), 2438 - 150, 2438 + 150,
                  "per-seed sd 107 (60 seeds of 7 units, two kick stream designs), mean of 8: 4 sd")
        ctx.check("gamma(R = 0.8) / Enskog", np.mean(ratio8), 0.994 - 0.015, 0.994 + 0.015, "FINDINGS §10")
        ctx.check("repeat fraction, R = 0.1", np.mean(rep), 0.284, 0.304, "FINDINGS §10: seed sd 0.0015")
    paras = [
        f"The default rotation policy is decided on the paper's own numbers (docs/model.md): rotating anyway gives "
        f"{pm(g, 4)} at R = 0.1 against its fit's 2927, and {pm(g7, 4)} over the first 7 time units after a random "
        f"start against its text's 2438; " + (f"{oth} miss the fit by {min(miss):.0f}-{max(miss):.0f} %. " if oth else "") +
        f"At R = 0.1, {np.mean(rep) * 100:.1f} % of the collisions rotating anyway are immediate same-pair repeats "
        f"(same pair as both disks' previous collision, less than 1e-9 time units later); without them the rate is "
        f"{pm(gn, 4)}, that of resample. At R = 0.8 the paper's fit gives {paper_fit(0.8):.1f}, 20 % below Enskog at "
        f"the paper's own T_g and below us ({pm(g8, 4)}, {pm(ratio8, 3)} of Enskog)."]
    fig = None
    if not ctx.quick:
        Rs = sorted({float(r["R"]) for r in ctx.load("fig2/anyway_R*_s*")})
        rows = []
        for key in ["rate_all", "rate_norep"]:
            m_, e_ = zip(*[mean_err([r[key] for r in ctx.load(f"fig2/anyway_R{R:g}_s*")])[:2] for R in Rs])
            rows.append((m_, e_))
        par, chi2 = refit_fig2(Rs, *rows[0])
        dev = max(abs(m / paper_fit(R) - 1) for m, R in zip(rows[0][0], Rs))
        f2 = ctx.load(f"fig2/anyway_R{Rs[0]:g}_s*")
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
        Rr = sorted({float(r["R"]) for r in ctx.load("fig2/resample_R*_s*")})
        if Rr:
            mr = [mean_err([r["rate_all"] for r in ctx.load(f"fig2/resample_R{R:g}_s*")])[0] for R in Rr]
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
        fig = save(ctx, f, "fig2")
    ctx.text("Fig. 2 and the default policy: collision rates", paras, fig,
             "Paper (Fig. 2 and text): gamma = gamma0 + gamma1/(1 - eps)^c, gamma0 = 505.045, gamma1 = 130.064, "
             "c = 0.635 on R <= 0.5; gamma = 2438 at R = 0.1.")


def fig3_4(ctx):
    paras = []
    pol = {p: ctx.load(f"policy/{p}_s*") for p in ["anyway", "resample", "skip"]}
    A = pol["anyway"]
    aw = [np.mean(r["all_alpha_windows"]) for r in A if r["all_alpha_windows"]]
    nw = [np.mean(r["norep_alpha_windows"]) for r in A if r["norep_alpha_windows"]]
    low = [wfit(r["norep_long_logf"], r["norep_long_logP"], r["norep_long_logP_err"], 0, 0.05)[0] for r in A]
    nwin = sum(len(r["all_alpha_windows"]) for r in A)
    other = "; ".join(f"{p} {pm([np.mean(r['all_alpha_windows']) for r in rs if r['all_alpha_windows']], 3)}"
                      for p, rs in pol.items() if p != "anyway" and rs)
    ctx.row("alpha (Fig. 4, R = 0.1): spectrum of collision places, 20480-place windows, full range",
            "0.49 +- 0.01", f"{pm(aw, 3)} rotate anyway ({nwin} windows)", "-",
            f"{A[0]['measure']:g} time units" if A else "-",
            f"{cmp(np.mean(aw), mean_err(aw)[1], PAPER['alpha'], 0.01)} with the repeats; without them "
            f"{cmp(np.mean(nw), mean_err(nw)[1], PAPER['alpha'], 0.01)}")
    ctx.row("alpha without the repeats (same windows)", "-", f"{pm(nw, 3)}" + (f"; {other}" if other else ""), "-",
            "same runs", "no single power law: white above 1/20 cycle per collision")
    ctx.row("alpha without the repeats, low f (f <= 1/20 cycle per collision, whole record)", "-", pm(low, 3), "-",
            "same runs", "the correlated part, present in every policy")
    if ctx.quick:
        ctx.check("alpha with repeats", np.mean(aw), 0.455, 0.495, "FINDINGS §10")
        ctx.check("alpha without repeats", np.mean(nw), 0.125, 0.165, "FINDINGS §10")
        ctx.check("alpha low f without repeats", np.mean(low), 0.38, 0.48, "FINDINGS §10")
    d_all = np.array([r["all_disp"] for r in A])
    d_nr = np.array([r["norep_disp"] for r in A])
    dd = np.array([r["all_disk_disp"] for r in A])
    ctx.row("Fig. 3 clustering: index of dispersion of the places' counts on 7 x 7 cells (20480-place windows)",
            "clustered (qualitative)", f"{pm(d_all[:, 0], 3)} with repeats, {pm(d_nr[:, 0], 3)} without; "
            f"the disks' own {pm(dd[:, 0], 2)}", "1 for independent uniform places; 5.5 for the elastic gas "
            "(FINDINGS §1)", "same runs", "agrees in every policy; not an artefact of the repeats")
    paras.append(
        f"alpha = {pm(aw, 3)} rotating anyway reproduces the paper's 0.49, but only with the immediate repeats "
        f"counted: without them it is {pm(nw, 3)}" + (f" (other policies: {other})" if other else "") +
        f". Without repeats the spectrum is not one power law: slope {pm(low, 3)} below 1/20 cycle per collision, "
        f"white above; the repeats put a place twice or more in a row, which rolls the high-frequency half off "
        f"(FINDINGS §1 has the duplication model that reproduces the roll-off from the measured chain lengths). "
        f"The clustering of Fig. 3 is real in every policy: the places' index of dispersion on 7 x 7 cells is "
        f"{pm(d_all[:, 0], 3)} with and {pm(d_nr[:, 0], 3)} without repeats, against 1 for independent places.")
    # Per policy, with and without the repeats (issue 19): one line each.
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
            lf = pm([wfit(r[st + "_long_logf"], r[st + "_long_logP"], r[st + "_long_logP_err"], 0, 0.05)[0]
                     for r in rs], 3)
            dsp = pm([r[st + "_disp"][0] for r in rs], 3)
            mu = pm([mu_rule(r, "deall" if st == "all" else "denorep", *MU_RULE) for r in rs], 3)
            tab.append(f"| {lab} | {rate} | {frac} | {al} | {lf} | {dsp} | {mu} |")
    paras.append("\n".join(tab))
    fig = None
    if not ctx.quick and A:
        p = plt()
        f, (ax, bx) = p.subplots(1, 2, figsize=(10, 4))
        r = A[0]
        # log_frequency / log_power are the log-binned spectrum (cycles per collision, power), not logarithms
        ff = 2048 * np.array(r["all_long_logf"])
        ax.loglog(ff, np.array(r["all_long_logP"]), label="rotate anyway, all collisions")
        ax.loglog(2048 * np.array(r["norep_long_logf"]), np.array(r["norep_long_logP"]),
                  label="rotate anyway, repeats left out")
        if pol["resample"]:
            rr = pol["resample"][0]
            ax.loglog(2048 * np.array(rr["all_long_logf"]), np.array(rr["all_long_logP"]), label="resample")
        ax.set_xlabel("f (paper's units: 2048 x cycles per collision)")
        ax.set_ylabel("P(f) (library's normalisation)")
        ax.set_title("Fig. 4: spectrum of places, R = 0.1, seed 1")
        ax.legend(fontsize=8)
        Rs = sorted({float(x["R"]) for x in ctx.load("fig2/anyway_R*_s*")})
        for key, lab in [("all_alpha_windows", "with repeats"), ("norep_alpha_windows", "without repeats")]:
            m_, e_ = zip(*[mean_err([np.mean(x[key]) for x in ctx.load(f"fig2/anyway_R{R:g}_s*") if x[key]])[:2]
                           for R in Rs])
            bx.errorbar(Rs, m_, e_, fmt="o-", label=lab)
        bx.axhline(0.49, color="k", ls=":", label="paper, R = 0.1")
        bx.set_xlabel("R")
        bx.set_ylabel("alpha")
        bx.set_title("Fig. 4(b): alpha against R, rotate anyway")
        bx.legend(fontsize=8)
        fig = save(ctx, f, "fig4")
    ctx.text("Figs. 3 and 4: places of dissipation and their spectrum", paras, fig,
             "Paper (Fig. 4): P(f) ~ f^-alpha with alpha = 0.49 +- 0.01 at R = 0.1 (gamma = 2438), "
             "20480 places; alpha falls to 0 as R -> 1.")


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


def fig10(ctx):
    rows = []
    for lab, pat in [("R = 0.1, rotate anyway", "policy/anyway_s*"), ("R = 0.1, resample", "policy/resample_s*"),
                     ("R = 0.3", "mu/R0.3_s*"), ("R = 0.6", "mu/R0.6_s*")]:
        runs = ctx.load(pat)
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
    lab, mu, munr, rng, auto, runs = rows[0]
    ctx.row("mu (Fig. 10, R = 0.1): P(dE) ~ dE^-mu, fitted on dE/<dE> in [1e-5, 1]", "0.91 +- 0.02",
            f"{pm(mu, 3)} +- {rng:.2f} (range) rotate anyway; {pm(munr, 3)} repeats left out; the library's "
            f"automatic range {pm(auto, 3)}", "-", f"{runs[0]['measure']:g} time units",
            f"{cmp(np.mean(mu), math.hypot(mean_err(mu)[1], rng), PAPER['mu'], 0.02)} within the range error; "
            f"without it {cmp(np.mean(mu), mean_err(mu)[1], PAPER['mu'], 0.02)}")
    if ctx.quick:
        ctx.check("mu, rule [1e-5, 1] <dE>, R = 0.1", np.mean(mu), 0.96, 1.00, "FINDINGS §10")
    paras = ["Rule (FINDINGS §6): fit P(dE) on dE/<dE> in [1e-5, 1], <dE> the run's mean dissipated energy per "
             "collision; the range error is half the spread of mu when either end moves by a decade (the upper "
             "end down by half a decade). Under this rule mu does not drift with the run length, unlike the "
             "library's automatic range."]
    paras.append("; ".join(f"{lab}: mu = {pm(mu, 3)} +- {rng:.2f} (range), without repeats {pm(munr, 3)}"
                           for lab, mu, munr, rng, auto, runs in rows) + ".")
    fig = None
    if not ctx.quick:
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
        fig = save(ctx, f, "fig10")
    ctx.text("Fig. 10: energy dissipated per collision", paras, fig,
             "Paper (Fig. 10): P(dE) ~ dE^-mu with mu = 0.91 +- 0.02 at R = 0.1.")


def fig5(ctx):
    rows = []
    for N in [4096, 1024, 256]:
        runs = ctx.load(f"fig5/N{N}_s*")
        if runs:
            rows.append((N, runs))
    vne = theory.sonine_a2_vne(0.6)
    N, runs = rows[0]
    a2 = [r["a2"] for r in runs]
    ku = [r["kurtosis"] for r in runs]
    ctx.row(f"a2 = <v^4>/(2<v^2>^2) - 1 and kurtosis of v_x, R = 0.6, N = {N}", "Gaussian (qualitative)",
            f"a2 {pm(a2, 3)}, kurtosis {pm(ku, 4)}", f"{vne:.4f} (van Noije-Ernst first Sonine)",
            "200 + 400 collisions per disk", f"kurtosis within {abs(np.mean(ku) / 3 - 1) * 100:.0f} % of "
            f"Gaussian, as the paper says; a2 against first-Sonine: {cmp(np.mean(a2), mean_err(a2)[1], vne)}")
    if ctx.quick:
        ctx.check("a2, R = 0.6, N = 1024", np.mean(a2), 0.029, 0.059, "FINDINGS §10: seed sd 0.0054")
    paras = [f"a2 against N at R = 0.6: " + "; ".join(f"N = {N}: {pm([r['a2'] for r in rs], 3)}" for N, rs in rows)
             + f"; van Noije-Ernst's first-Sonine value is {vne:.4f}. The kurtosis is 3.1-3.2, so the paper's "
             "'Gaussian' holds to a few per cent, but a2 is resolved and above kinetic theory; its growth with N "
             "is what the long-range velocity correlations do (FINDINGS §9)."]
    fig = None
    if not ctx.quick:
        p = plt()
        f, ax = p.subplots(figsize=(6, 4))
        for N, rs in rows:
            ed = np.array(rs[0]["v2_edges"])
            c = np.sum([r["v2_counts"] for r in rs], 0)
            x = 0.5 * (ed[1:] + ed[:-1])
            tg = np.mean([r["T_g"] for r in rs])
            dens = c / c.sum() / np.diff(ed)
            ax.semilogy(x / tg, dens * tg, ".", label=f"N = {N}")
        x = np.linspace(0, 12, 100)
        ax.semilogy(x, np.exp(-x), "k-", label="Gaussian (exp(-v^2/T_g))")
        ax.set_xlabel("v^2 / T_g")
        ax.set_ylabel("P(v^2) T_g")
        ax.set_title("Fig. 5: velocity distribution, R = 0.6")
        ax.legend(fontsize=8)
        fig = save(ctx, f, "fig5")
    ctx.text("Fig. 5: velocity distribution", paras, fig,
             "Paper (Fig. 5): the distribution of velocities at R = 0.6, N = 4096 is close to Gaussian.")


def grid_points(ctx):
    pts = {}
    for r in ctx.load("grid/*"):
        key = (float(r["dV"]), float(r["T"]), float(r["R"]))
        pts.setdefault(key, []).append(r["T_g"])
    out = []
    for (dV, T, R), tg in sorted(pts.items()):
        m, e, n = mean_err(tg)
        out.append(dict(dV=dV, T=T, R=R, D=dV * dV / T, zeta=dV * dV / T / (1 - R * R), tg=m, err=e, n=n))
    return out


def fig6(ctx):
    pts = grid_points(ctx)
    g0 = ctx.load("grid/*")[0]
    glen = f"{g0['relax_cpp']:g} + {g0['measure_cpp']:g}"
    if ctx.quick:
        by = {(p["dV"], p["R"]): p for p in pts}
        r01 = by[(0.002, 0.1)]["tg"] / by[(0.002, 0.1)]["zeta"] ** (2 / 3)
        r89 = by[(0.002, 0.89)]["tg"] / by[(0.002, 0.89)]["zeta"] ** (2 / 3)
        p89 = math.log(by[(0.008, 0.89)]["tg"] / by[(0.002, 0.89)]["tg"]) / math.log(16)
        ctx.check("T_g/zeta^(2/3), R = 0.1 over R = 0.89", r01 / r89, 1.12, 1.20, "FINDINGS §10")
        ctx.check("p (T_g against dV^2/T) at R = 0.89", p89, 0.647, 0.687, "FINDINGS §10")
        ctx.row("T_g / zeta^(2/3), R = 0.1 over R = 0.89 (1 if T_g depended on zeta alone)", "1 (implied)",
                f"{r01 / r89:.3f} (1 run each)", "1.00 (Enskog)", f"{glen} collisions per disk",
                cmp(r01 / r89, r01 / r89 * 0.028, 1.0) + " (2 % per system, FINDINGS §3): T_g is not a function "
                "of zeta alone")
        ctx.row("p, T_g ~ (dV^2/T)^p at R = 0.89", "-", f"{p89:.3f} (2 systems)", "2/3 (dimensional analysis)",
                f"{glen} collisions per disk", cmp(p89, 0, 2 / 3, rel=0.015) + " (1.5 %: the spread of p over R)")
        ctx.text("Fig. 6: T_g against zeta", ["(--quick: 6 of the 75 systems.)"])
        return
    tg = np.array([p["tg"] for p in pts])
    te = np.array([p["err"] for p in pts])
    zeta = np.array([p["zeta"] for p in pts])
    D = np.array([p["D"] for p in pts])
    Rv = np.array([p["R"] for p in pts])
    y, w = np.log(tg), (tg / te) ** 2
    X = np.vstack([np.ones_like(y), np.log(zeta)]).T
    pw, cw, chw = lin_fit(X, y, w)
    pu, cu, chu = lin_fit(X, y, np.ones_like(y))
    lam_e = math.sqrt(cu[1, 1] * chu)
    per_R = {}
    for R in sorted(set(Rv)):
        m = Rv == R
        pr, cr, chr_ = lin_fit(np.vstack([np.ones(m.sum()), np.log(D[m])]).T, y[m], w[m])
        ratio = tg[m] / zeta[m] ** (2 / 3)
        per_R[R] = (pr[1], math.sqrt(cr[1, 1] * max(1, chr_)), ratio.mean(), ratio.min(), ratio.max(),
                    theory.tg_enskog(1, 1, R) / (1 / (1 - R * R)) ** (2 / 3))
    Xz = np.vstack([np.ones_like(y), np.log(D), np.log(1 - Rv * Rv)]).T
    pz, cz, chz = lin_fit(Xz, y, np.ones_like(y))
    fall = per_R[0.1][2] / per_R[0.89][2]
    # its error from the spread over each R's 15 systems (+-2 % within an R, FINDINGS §3)
    sp = [np.std(tg[Rv == R] / zeta[Rv == R] ** (2 / 3), ddof=1) / per_R[R][2] / math.sqrt((Rv == R).sum())
          for R in (0.1, 0.89)]
    fall_e = fall * math.hypot(*sp)
    ns = min(p["n"] for p in pts)
    ctx.row("lambda, T_g = c0 zeta^lambda over the 75 systems (unweighted, as the paper)", "0.65 +- 0.01",
            f"{pu[1]:.4f} +- {lam_e:.4f} (fit error; weighted by the seed errors {pw[1]:.4f}, chi2/dof {chw:.0f})",
            "2/3 at fixed R (dimensional analysis)", f"{glen} collisions per disk, {ns} seeds per system",
            f"{cmp(pu[1], lam_e, PAPER['lambda'], 0.01)}; the form itself is rejected (chi2/dof {chw:.0f})")
    ctx.row("T_g / zeta^(2/3) at R = 0.1 over R = 0.89 (1 if T_g depended on zeta alone)", "1 (implied)",
            f"{fall:.3f} (each the mean over 15 systems)", "1.00 (Enskog, a function of zeta alone)",
            "same runs", f"{cmp(fall, fall_e, 1.0)}: T_g is not a function of zeta alone")
    tg_fig1 = math.exp(pu[0]) * 1.389e-3 ** pu[1]
    ctx.row("c0", "4.97e-3", f"{math.exp(pu[0]):.4f}; at the Fig. 1 system (zeta = 1.389e-3) it gives T_g = "
            f"{tg_fig1:.4g}", "-", "same runs",
            f"{cmp(math.exp(pu[0]), 0, PAPER['c0'])}: the paper's c0 predicts T_g = "
            f"{PAPER['c0'] * 1.389e-3 ** 0.65:.2g} for its own Fig. 1, whose E_inf (m = 2) is 1.21e-3")
    paras = [
        "At fixed R, T_g = c_R (dV^2/T)^p with p = " + ", ".join(f"{v[0]:.4f} +- {v[1]:.4f} (R = {R:g})"
                                                               for R, v in per_R.items()) +
        ": the 2/3 of dimensional analysis (in the white-noise limit T_g can depend on dV and T only through "
        "dV^2/T, and the energy balance then fixes the power), so an exponent near 2/3 tests nothing.",
        "The paper's claim that T_g depends on zeta = (dV^2/T)/(1 - R^2) alone fails: T_g / zeta^(2/3) is " +
        ", ".join(f"{v[2]:.4f} ({v[3]:.4f}-{v[4]:.4f})" for R, v in per_R.items()) +
        f" at R = {', '.join(f'{R:g}' for R in per_R)}, falling {(1 - 1 / fall) * 100:.0f} % from R = 0.1 to "
        f"0.89, far outside the seed errors (median {np.median(te / tg) * 100:.2f} %); Enskog theory gives the "
        f"constant {per_R[0.1][5]:.4f}.",
        f"Separating the variables, T_g ~ (dV^2/T)^p (1 - R^2)^-q gives p = {pz[1]:.3f}, q = {-pz[2]:.3f}. "
        f"lambda = {pu[1]:.3f} is then the compromise a straight line in ln zeta makes between them, weighted "
        f"by the grid's spans: Var(ln dV^2/T) = {np.var(np.log(D)):.3f} against Var(ln(1 - R^2)) = "
        f"{np.var(np.log(1 - Rv * Rv)):.3f}, so lambda = (p Var_D + q Var_R)/(Var_D + Var_R) = "
        f"{(pz[1] * np.var(np.log(D)) - pz[2] * np.var(np.log(1 - Rv * Rv))) / (np.var(np.log(D)) + np.var(np.log(1 - Rv * Rv))):.3f}. "
        "lambda = 0.65 says nothing about zeta being the right variable."]
    kp = ctx.load("kickperiod/*")
    if kp:
        parts = []
        for R in [0.1, 0.89]:
            v = [r["T_g"] for r in kp if abs(float(r["R"]) - R) < 1e-9]
            parts.append(f"R = {R:g}: {min(v):.4g} .. {max(v):.4g}")
        paras.append("The kick period does not matter: at fixed dV^2/T = 0.01, T = 1e-4, 1e-2 and 0.1 give T_g "
                     + "; ".join(parts) + ".")
    p = plt()
    f, (ax, bx) = p.subplots(1, 2, figsize=(10, 4))
    for R in sorted(set(Rv)):
        m = Rv == R
        ax.errorbar(zeta[m], tg[m], te[m], fmt="o", ms=3, label=f"R = {R:g}")
    z = np.logspace(np.log10(zeta.min()), np.log10(zeta.max()), 50)
    ax.loglog(z, math.exp(pu[0]) * z ** pu[1], "k:", label=f"fit, lambda = {pu[1]:.3f}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("zeta = (dV^2/T)/(1 - R^2)")
    ax.set_ylabel("T_g = <v^2> (energy per disk for m = 2)")
    ax.legend(fontsize=7)
    ax.set_title("Fig. 6: 75 systems, N = 1024")
    for R in sorted(set(Rv)):
        m = Rv == R
        bx.plot(np.full(m.sum(), R), tg[m] / zeta[m] ** (2 / 3), "o", ms=3)
    bx.axhline(per_R[0.1][5], color="k", ls="--", label="Enskog")
    bx.set_xlabel("R")
    bx.set_ylabel("T_g / zeta^(2/3)")
    bx.legend(fontsize=8)
    bx.set_title("a function of zeta alone would be flat")
    fig = save(ctx, f, "fig6")
    ctx.text("Fig. 6: T_g against zeta over the 75 systems", paras, fig,
             "Paper (Fig. 6): T_g = c0 zeta^lambda, c0 = 4.97e-3, lambda = 0.65 +- 0.01, over dV = 0.001-0.008, "
             "T = 1e-4-1e-3, R = 0.1-0.89.")


def first_zero(r, c, rmin=0.5):
    r, c = np.asarray(r), np.asarray(c)
    for i in range(len(r) - 1):
        if r[i] > rmin and c[i] > 0 and c[i + 1] <= 0:
            return r[i] + (r[i + 1] - r[i]) * c[i] / (c[i] - c[i + 1])
    return float("nan")


def fig7(ctx):
    rows = []
    for N in [1024, 4096]:
        runs = ctx.load(f"correl/N{N}_cell5_s*")
        if runs:
            rows.append((N, runs, [first_zero(r["r"], r["C_rhorho"]) for r in runs],
                         [first_zero(r["r"], r["C_perp"]) for r in runs]))
    N, runs, zr, zp = rows[0]
    extra = ""
    if len(rows) > 1:
        extra = f"; N = 4096: {pm(rows[1][2], 3)} and {pm(rows[1][3], 3)} sigma"
    ctx.row("zero crossings of C_rhorho and C_perp (R = 0.4, N = 1024, cells of 5 sigma)", "about 20 and 15 sigma",
            f"{pm(zr, 3)} and {pm(zp, 3)} sigma" + extra, "-", f"{runs[0]['measure']:g} time units",
            f"C_rhorho {cmp(np.mean(zr), mean_err(zr)[1], 20, rel=0.1)}, C_perp "
            f"{cmp(np.mean(zp), mean_err(zp)[1], 15, rel=0.1)} (10 %: read off the paper's figure); "
            "they scale with the box")
    if ctx.quick:
        ctx.check("C_rhorho zero crossing (sigma)", np.mean(zr), 16, 24, "FINDINGS §10")
        ctx.check("C_perp zero crossing (sigma)", np.mean(zp), 9, 17, "FINDINGS §10")
    paras = ["Zero crossings: " + "; ".join(
        f"N = {N} (L = {rs[0]['L_over_sigma']:.1f} sigma): C_rhorho {pm(a, 3)} sigma ({np.nanmean(a) / rs[0]['L_over_sigma']:.3f} L), "
        f"C_perp {pm(b, 3)} sigma" for N, rs, a, b in rows) +
        ". Every field has its sample mean removed, so the correlation sums to zero over the box and must turn "
        "negative at a fixed fraction of L: the crossings scale with L (FINDINGS §9: 41 and 30 sigma at N = 4096, "
        "the same 0.29 L)."]
    fig = None
    if not ctx.quick:
        p = plt()
        f, ax = p.subplots(figsize=(6, 4))
        for N, rs, a, b in rows:
            r = np.array(rs[0]["r"])
            for q, ls in [("C_rhorho", "-"), ("C_perp", "--")]:
                c = np.mean([x[q] for x in rs], 0)
                ax.plot(r, c / c[0], ls, label=f"{q}, N = {N}")
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel("r / sigma")
        ax.set_ylabel("C(r) / C(0)")
        ax.set_ylim(-0.1, 0.3)
        ax.legend(fontsize=8)
        ax.set_title("Fig. 7: correlations, R = 0.4")
        fig = save(ctx, f, "fig7")
    ctx.text("Fig. 7: spatial correlations", paras, fig,
             "Paper (Fig. 7): C_rhorho positive below about 20 sigma, C_perp below about 15 sigma; no energy "
             "correlation.")


def structure(ctx, N, R, drop):
    runs = ctx.load(f"structure/N{N}_R{R}_s*")
    if not runs:
        return None
    k = np.array(runs[0]["k"])
    out = {"k": k, "sigma": runs[0]["sigma"], "n": len(runs), "measure": runs[0]["measure"]}
    for q in ["S_rho", "S_v"]:
        B = np.array([r[f"seg{s}_{q}_raw"] for r in runs for s in range(drop, int(r["segments"]))])
        out[q] = B.mean(0)
        out[q + "_err"] = B.std(0, ddof=1) / math.sqrt(len(B)) if len(B) > 1 else np.abs(B.mean(0)) * 0.05
        out[q + "_seeds"] = [np.mean([r[f"seg{s}_{q}_raw"] for s in range(drop, int(r["segments"]))], 0)
                             for r in runs]
    return out


def fig8_9(ctx):
    paras = []
    res = {}
    # Segments dropped after the relaxation: S_rho at the smallest k still grows there, longest at the
    # largest N (FINDINGS §5).
    for N, drop in FIG89_DROP:
        inel, el = structure(ctx, N, "0.1", drop), structure(ctx, N, "1", 0)
        if inel is None or el is None:
            continue
        k, sig = inel["k"], inel["sigma"]
        Sr, Sre = inel["S_rho"] - el["S_rho"], np.hypot(inel["S_rho_err"], el["S_rho_err"])
        Sv, Sve = inel["S_v"] - el["S_v"], np.hypot(inel["S_v_err"], el["S_v_err"])
        lo, hi = 2 * math.pi - 1e-9, 100
        # errors over seeds: each seed's own fit over the paper's range
        b1s = [wfit(k, s - el["S_rho"], Sre * math.sqrt(inel["n"]), lo, hi)[0] for s in inel["S_rho_seeds"]]
        b2s = [wfit(k, s - el["S_v"], Sve * math.sqrt(inel["n"]), lo, hi)[0] for s in inel["S_v_seeds"]]
        # the same per-seed fits at one k sigma range for every N (the one Fig. 9(c) uses)
        klo, khi = KSIG_FIXED[0] / sig, KSIG_FIXED[1] / sig
        f1s = [wfit(k, s - el["S_rho"], Sre * math.sqrt(inel["n"]), klo, khi)[0] for s in inel["S_rho_seeds"]]
        f2s = [wfit(k, s - el["S_v"], Sve * math.sqrt(inel["n"]), klo, khi)[0] for s in inel["S_v_seeds"]]
        m = (k >= lo) & (k <= 100)
        X = np.vstack([-np.ones(m.sum()), k[m] ** 2]).T
        ps, cs, chs = lin_fit(X, el["S_rho"][m], 1 / el["S_rho_err"][m] ** 2)
        loc, loc_seeds = [], []
        for a, b in [(0.022, 0.09), (0.045, 0.18), (0.09, 0.35), (0.18, 0.7)]:
            if a / sig >= k[0] * 0.99:
                loc.append((a, b, wfit(k, Sr, Sre, a / sig, b / sig)[0], wfit(k, Sv, Sve, a / sig, b / sig)[0]))
                loc_seeds.append(([wfit(k, s - el["S_rho"], Sre * math.sqrt(inel["n"]), a / sig, b / sig)[0]
                                   for s in inel["S_rho_seeds"]],
                                  [wfit(k, s - el["S_v"], Sve * math.sqrt(inel["n"]), a / sig, b / sig)[0]
                                   for s in inel["S_v_seeds"]]))
        res[N] = dict(b1=b1s, b2=b2s, f1=f1s, f2=f2s, s0=ps[0], s0e=math.sqrt(cs[0, 0] * max(1, chs)), k=k, sig=sig, Sr=Sr, Sv=Sv,
                      loc=loc, loc_seeds=loc_seeds, n=inel["n"], measure=inel["measure"], kmin=k[0] * sig)
    h = 1 - theory.s0_henderson(PHI)
    if not res:
        raise RuntimeError("no structure-factor runs")
    Nr = 4096 if 4096 in res else 1024
    r = res[Nr]
    others = "; ".join(f"N = {N}: {pm(v['b1'], 3)}, {pm(v['b2'], 3)}" for N, v in res.items() if N != Nr)
    ctx.row(f"beta1, beta2: S_rho ~ k^-beta1, S_v ~ k^-beta2 (R = 0.1, N = {Nr}, k in [2 pi, 100]/L)",
            "1.39 +- 0.02, 1.40 +- 0.04", f"{pm(r['b1'], 3)}, {pm(r['b2'], 3)}" + (f" ({others})" if others else ""),
            "k^-2 asymptote (van Noije et al. 1999) at small k sigma", f"{r['measure']:g} time units",
            f"beta1 {cmp(np.mean(r['b1']), mean_err(r['b1'])[1], PAPER['beta1'], 0.02)}, beta2 "
            f"{cmp(np.mean(r['b2']), mean_err(r['b2'])[1], PAPER['beta2'], 0.04)}; the exponent depends on N "
            "and on k sigma: not universal")
    ctx.row(f"s0, elastic S_rho(k) = -s0 + s1 k^2 (N = {Nr})", "0.55", f"{r['s0']:.4f} +- {r['s0e']:.4f} (fit)",
            f"{h:.4f} (1 - Henderson's S(0))", "200 time units x 2 seeds",
            f"with the paper: {cmp(r['s0'], r['s0e'], PAPER['s0'])}; with Henderson: {cmp(r['s0'], r['s0e'], h)}")
    if ctx.quick:
        # One run's own fit error over the paper's range is 0.06-0.07 (chi2-scaled); FINDINGS §10's band
        # (seed sd 0.009, from 4 seeds that happened to agree) is narrower than that and is not used.
        ctx.check("beta1 (paper's k range), N = 1024", np.mean(res[1024]["b1"]), 1.55 - 0.2, 1.55 + 0.2,
                  "1.55 (FINDINGS §5, 4 seeds) +- 3 x the one-run fit error 0.065")
        ctx.check("s0, elastic, N = 1024", res[1024]["s0"], 0.47, 0.51, "FINDINGS §10")
    for N, v in res.items():
        paras.append(f"N = {N} (k sigma from {v['kmin']:.3f}): over the paper's k range beta1 = {pm(v['b1'], 3)}, "
                     f"beta2 = {pm(v['b2'], 3)} (per-seed fits); at fixed k sigma: " +
                     "; ".join(f"[{a}, {b}]: {x:.2f}, {y:.2f}" for a, b, x, y in v["loc"]) +
                     f"; the elastic baseline's s0 = {v['s0']:.4f} +- {v['s0e']:.4f} (fit).")
    allloc = [x for v in res.values() for a, b, x, y in v["loc"]] + [y for v in res.values() for a, b, x, y in v["loc"]]
    Ns = sorted(res)
    paras.append(f"At one k sigma range for every N, [{KSIG_FIXED[0]}, {KSIG_FIXED[1]}] (per-seed fits): beta1 = " +
                 ", ".join(f"{pm(res[N]['f1'], 3)}" for N in Ns) + " and beta2 = " +
                 ", ".join(f"{pm(res[N]['f2'], 3)}" for N in Ns) + f" at N = {', '.join(str(N) for N in Ns)}; "
                 "over the paper's range, fixed in units of 1/L, beta1 = " +
                 ", ".join(f"{np.mean(res[N]['b1']):.2f}" for N in Ns) + " and beta2 = " +
                 ", ".join(f"{np.mean(res[N]['b2']):.2f}" for N in Ns) + ".")
    Nmax = Ns[-1]
    a, b, x, y = res[Nmax]["loc"][0]
    x, y = res[Nmax]["loc_seeds"][0]
    paras.append("The paper's k range is fixed in units of 1/L, so it sits at different k sigma for different N; at "
                 f"fixed k sigma the local exponent runs from {min(allloc):.2f} to {max(allloc):.2f} here, and at the "
                 f"smallest k sigma, [{a}, {b}] at N = {Nmax}, it is {pm(x, 3)} (S_rho) and {pm(y, 3)} (S_v) (per-seed "
                 "fits). Where it "
                 "rises, it rises towards the k^-2 (with a logarithm) that van Noije, Ernst, Trizac and "
                 "Pagonabarraga (PRE 59, 4326, 1999) derive for the randomly driven gas at small k. There is no "
                 "universal exponent. FINDINGS §5 has its own runs of the same lengths, with local exponents in more "
                 "windows and errors from seed x segment blocks.")
    fig = None
    if not ctx.quick:
        p = plt()
        f, ax = p.subplots(figsize=(6, 4))
        for N, v in res.items():
            ax.loglog(v["k"] * v["sig"], v["Sr"], ".", label=f"S_rho - elastic, N = {N}")
            ax.loglog(v["k"] * v["sig"], v["Sv"], "x", ms=3, label=f"S_v - elastic, N = {N}")
        x = np.array([0.02, 0.5])
        ax.loglog(x, 0.01 * x ** -2, "k:", label="k^-2")
        ax.set_xlabel("k sigma")
        ax.set_ylabel("S(k)")
        ax.legend(fontsize=7)
        ax.set_title("Figs. 8-9: structure factors, R = 0.1")
        fig = save(ctx, f, "fig8")
    ctx.text("Figs. 8 and 9: structure factors", paras, fig,
             "Paper (Figs. 8-9): S_rho ~ k^-beta1, S_v ~ k^-beta2, beta1 = 1.39 +- 0.02, beta2 = 1.40 +- 0.04 at "
             "R = 0.1, N = 4096; elastic S_rho = -s0 + s1 k^2 with s0 = 0.55.")



# Fig. 9(c): the exponents against R. The paper subtracts the elastic gas's finite-size S_rho
# (its eq. (18)) from S_rho only; the baseline subtracted here is that eq. (18) fitted to the elastic
# runs (with a k^4 term, which the fit needs up to k sigma = 1.4), not the elastic runs point by point:
# at R = 0.9 the signal left after the subtraction is a few per cent of S_rho, the size of the elastic
# runs' own noise, and a smooth baseline keeps that noise out of the exponent. S_v is not subtracted
# (the paper does not; the elastic gas's S_v is that of another temperature and near zero).
FIG9C_R = [0.1, 0.3, 0.5, 0.7, 0.9]
FIG89_DROP = [(1024, 1), (4096, 2), (16384, 3)]  # N, segments of 50 time units dropped
KSIG_FIXED = (0.088, 0.71)  # k sigma inside the paper's [2 pi, 100]/L at both N = 1024 and N = 4096
BETA1_PAPER_R = (1.42, 0.06)  # the paper's beta1 "irrespective of R"


def elastic_baseline(el):
    """-s0 + s1 k^2 + s2 k^4 fitted to the elastic runs on k <= 1.5 / sigma: (values at el's k, chi2/dof)."""
    k = el["k"]
    m = k * el["sigma"] <= 1.5
    X = np.vstack([-np.ones(m.sum()), k[m] ** 2, k[m] ** 4]).T
    p, cov, chi2 = lin_fit(X, el["S_rho"][m], 1 / el["S_rho_err"][m] ** 2)
    return -p[0] + p[1] * k ** 2 + p[2] * k ** 4, chi2


def beta_vs_R(ctx, N, drop):
    """Per R: the per-seed exponents over the paper's range and over KSIG_FIXED, and how many k bins of
    the paper's range carry a resolved positive S_rho (the scaling region)."""
    el = structure(ctx, N, "1", 0)
    if el is None:
        return None, None
    base, chi2 = elastic_baseline(el)
    out = {}
    for R in FIG9C_R:
        inel = structure(ctx, N, f"{R:g}", drop)
        if inel is None or inel["n"] < 1:
            continue
        k, sig, n = inel["k"], inel["sigma"], inel["n"]
        Sr, Sre = inel["S_rho"] - base, inel["S_rho_err"]
        row = {"n": n, "measure": inel["measure"], "sigma": sig}
        for tag, lo, hi in [("paper", 2 * math.pi - 1e-9, 100.0), ("ksig", KSIG_FIXED[0] / sig, KSIG_FIXED[1] / sig)]:
            row["b1_" + tag] = [wfit(k, s - base, Sre * math.sqrt(n), lo, hi)[0] for s in inel["S_rho_seeds"]]
            row["b2_" + tag] = [wfit(k, s, inel["S_v_err"] * math.sqrt(n), lo, hi)[0] for s in inel["S_v_seeds"]]
            row["chi2_b1_" + tag] = wfit(k, Sr, Sre, lo, hi)[2]
        # the same fit with the elastic runs subtracted point by point (as Figs. 8-9 do), for comparison
        row["b1_paper_pointwise"] = [wfit(k, s - el["S_rho"], np.hypot(Sre, el["S_rho_err"]) * math.sqrt(n),
                                          2 * math.pi - 1e-9, 100.0)[0] for s in inel["S_rho_seeds"]]
        m = (k >= 2 * math.pi - 1e-9) & (k <= 100)
        row["resolved"] = int((Sr[m] > 2 * Sre[m]).sum())
        row["bins"] = int(m.sum())
        out[R] = row
    return out, chi2


def slope_of(Rs, vals):
    """Straight line through the seed means against R: (slope, its error, chi2/dof of a constant, pooled
    per-run sd). The error of each mean is the per-run scatter pooled over all R (the seeds' spread is a
    property of the run length, and 2 seeds alone give an error uncertain by about 70 %), over sqrt(seeds)."""
    v = [np.asarray([x for x in a if np.isfinite(x)], float) for a in vals]
    dof = sum(len(a) - 1 for a in v if len(a) > 1)
    if len(v) < 3 or dof < 2:
        return float("nan"), float("nan"), float("nan"), float("nan")
    sd = math.sqrt(sum(((a - a.mean()) ** 2).sum() for a in v if len(a) > 1) / dof)
    x = np.array(Rs, float)
    y = np.array([a.mean() for a in v])
    w = np.array([len(a) for a in v], float) / sd ** 2
    p, cov, chi2 = lin_fit(np.vstack([np.ones_like(x), x]).T, y, w)
    c = (w * y).sum() / w.sum()
    chi2c = float(((y - c) ** 2 * w).sum() / (len(x) - 1))
    return p[1], math.sqrt(cov[1, 1] * max(1.0, chi2)), chi2c, sd


def trend(s, e, c):
    """Words for an exponent against R: its straight-line slope s +- e and the chi2/dof c of a constant."""
    if not (np.isfinite(c) and np.isfinite(e)):
        return "undetermined (it needs 3 values of R with 2 seeds each)"
    if c <= 3:
        return f"constant within the errors (a constant: chi2/dof {c:.1f})"
    if abs(s) > 2 * e:
        return f"{'rises' if s > 0 else 'falls'} with R ({s:+.2f} +- {e:.2f} per unit R; a constant: chi2/dof {c:.0f})"
    return f"varies with R, not monotonically (slope {s:+.2f} +- {e:.2f}; a constant: chi2/dof {c:.0f})"


def fig9c(ctx):
    if ctx.quick:
        # No band: the cheapest run that resolves beta2's rise with R (N = 1024, R = 0.9, 450 time units,
        # 5-9 CPU s) would take --quick past its CPU budget, and a shorter one has no measured seed spread.
        ctx.text("Fig. 9(c): the exponents against R", ["(--quick: not run; the full plan has it.)"])
        return
    res = {}
    for N, drop in [(1024, 1), (4096, 2)]:
        r, chi2 = beta_vs_R(ctx, N, drop)
        if r and len(r) >= 2:
            res[N] = (r, chi2)
    if not res:
        raise RuntimeError("no structure-factor runs over R")
    paras = []
    lo1, hi1 = BETA1_PAPER_R[0] - BETA1_PAPER_R[1], BETA1_PAPER_R[0] + BETA1_PAPER_R[1]
    summary = {}
    for N, (r, chi2) in res.items():
        Rs = sorted(r)
        sig = r[Rs[0]]["sigma"]
        parts = []
        for tag, what in [("paper", "k in [2 pi, 100]/L (k sigma in "
                           f"[{2 * math.pi * sig:.3f}, {100 * sig:.2f}])"),
                          ("ksig", f"k sigma in [{KSIG_FIXED[0]}, {KSIG_FIXED[1]}]")]:
            s1, s1e, c1, sd1 = slope_of(Rs, [r[R]["b1_" + tag] for R in Rs])
            s2, s2e, c2, sd2 = slope_of(Rs, [r[R]["b2_" + tag] for R in Rs])
            inband = sum(lo1 <= np.mean(r[R]["b1_" + tag]) <= hi1 for R in Rs)
            summary[(N, tag)] = (s1, s1e, c1, s2, s2e, c2, inband, len(Rs))
            parts.append(
                f"over {what}: beta1 = " + ", ".join(f"{pm(r[R]['b1_' + tag], 3)}" for R in Rs) +
                " and beta2 = " + ", ".join(f"{pm(r[R]['b2_' + tag], 3)}" for R in Rs) +
                f" at R = {', '.join(f'{R:g}' for R in Rs)}; per-run scatter pooled over R {sd1:.2g} (beta1), "
                f"{sd2:.2g} (beta2): beta1 {trend(s1, s1e, c1)}, beta2 {trend(s2, s2e, c2)}; beta1 inside the "
                f"paper's 1.42 +- 0.06 at {inband} of {len(Rs)} R")
        paras.append(f"N = {N} ({r[Rs[0]]['measure']:g} time units per run, seeds per R: "
                     f"{', '.join(str(r[R]['n']) for R in Rs)}; the elastic baseline's fit has chi2/dof "
                     f"{chi2:.1f}): " + "; ".join(parts) + ".")
        paras.append(f"The scaling region (N = {N}): S_rho minus the elastic baseline is resolved (above twice "
                     f"its error) at " + ", ".join(f"{r[R]['resolved']}" for R in Rs) + f" of the "
                     f"{r[Rs[0]]['bins']} k bins of the paper's range at R = {', '.join(f'{R:g}' for R in Rs)}; "
                     "chi2/dof of one power law over that range (seed means): " +
                     ", ".join(f"{r[R]['chi2_b1_paper']:.1f}" for R in Rs) + ".")
    Nr = 4096 if 4096 in res else max(res)
    r, _ = res[Nr]
    Rs = sorted(r)
    s1, s1e, c1, s2, s2e, c2, inband, nR = summary[(Nr, "paper")]
    k1, k1e, kc1, k2, k2e, kc2, kin, _ = summary[(Nr, "ksig")]

    ctx.row(f"beta1, beta2 against R (Fig. 9(c), N = {Nr}, k in [2 pi, 100]/L; R = "
            f"{', '.join(f'{R:g}' for R in Rs)})", "beta1 = 1.42 +- 0.06 for every R; beta2 depends on R",
            "beta1 " + ", ".join(f"{np.mean(r[R]['b1_paper']):.2f}" for R in Rs) + "; beta2 " +
            ", ".join(f"{np.mean(r[R]['b2_paper']):.2f}" for R in Rs) +
            f" (seeds per R: {min(r[R]['n'] for R in Rs)}-{max(r[R]['n'] for R in Rs)})", "-",
            f"{r[Rs[0]]['measure']:g} time units per run",
            f"beta1 {trend(s1, s1e, c1)}, inside 1.42 +- 0.06 at {inband} of {nR} R; beta2 {trend(s2, s2e, c2)}; "
            f"at fixed k sigma in [{KSIG_FIXED[0]}, {KSIG_FIXED[1]}]: beta1 {trend(k1, k1e, kc1)}, beta2 "
            f"{trend(k2, k2e, kc2)}")
    pw = {N: rr[0.1]["b1_paper_pointwise"] for N, (rr, _) in res.items() if 0.1 in rr}
    paras.append(
        f"Against the paper's claim (N = {Nr}, its k range): beta1 {trend(s1, s1e, c1)} and lies inside the "
        f"paper's 1.42 +- 0.06 at {inband} of {nR} values of R; beta2 {trend(s2, s2e, c2)}. At the fixed k sigma "
        f"range: beta1 {trend(k1, k1e, kc1)}, beta2 {trend(k2, k2e, kc2)}. The trends and chi2 use the per-run "
        "scatter pooled over R (2 seeds alone give an error uncertain by about 70 %); with 2-4 seeds per R a "
        "chi2 of a few per degree of freedom is a hint, not a measurement. The baseline matters where the "
        "signal is small: at R = 0.1 the elastic runs subtracted point by point (as in Figs. 8-9) give beta1 = " +
        ", ".join(f"{pm(v, 3)} (N = {N})" for N, v in pw.items()) + " against the smooth baseline's " +
        ", ".join(f"{pm(rr[0.1]['b1_paper'], 3)} (N = {N})" for N, (rr, _) in res.items() if 0.1 in rr) + ".")
    fig = None
    if not ctx.quick:
        p = plt()
        f, axs = p.subplots(1, 2, figsize=(10, 4), sharey=True)
        for ax, tag, title in [(axs[0], "paper", "k in [2 pi, 100]/L (the paper's)"),
                               (axs[1], "ksig", f"k sigma in [{KSIG_FIXED[0]}, {KSIG_FIXED[1]}]")]:
            ax.axhspan(lo1, hi1, color="0.85", label="paper: beta1 = 1.42 +- 0.06, any R")
            for N, (rr, _) in res.items():
                R_ = sorted(rr)
                for q, mk in [("b1", "o"), ("b2", "s")]:
                    m_, e_ = zip(*[mean_err(rr[R][f"{q}_{tag}"])[:2] for R in R_])
                    ax.errorbar(np.array(R_) + (0.01 if N == 4096 else -0.01), m_, np.nan_to_num(e_), fmt=mk + "-",
                                mfc="none" if N == 1024 else None, label=f"beta{q[1]}, N = {N}")
            ax.errorbar([0.1], [1.40], [0.04], fmt="k+", ms=10, label="paper: beta2 at R = 0.1")
            ax.set_xlabel("R")
            ax.set_title(title, fontsize=9)
        axs[0].set_ylabel("exponent")
        axs[0].legend(fontsize=7)
        f.suptitle("Fig. 9(c): S_rho ~ k^-beta1, S_v ~ k^-beta2 against R")
        fig = save(ctx, f, "fig9c")
    ctx.text("Fig. 9(c): the exponents against R", paras, fig,
             "Paper (Fig. 9(c) and text): beta1 stays at 1.42 +- 0.06 whatever R, beta2 depends on the "
             "inelasticity, and the power-law region becomes shorter as R grows.")


def periodogram(x, dt):
    x = np.asarray(x, float)
    m = len(x)
    w = 0.5 - 0.5 * np.cos(2 * math.pi * np.arange(m) / m)
    F = np.fft.rfft((x - x.mean()) * w)
    P = 2 * dt * np.abs(F[1:m // 2 + 1]) ** 2 / (w * w).sum()
    return np.arange(1, m // 2 + 1) / (m * dt), P


def slope(f, S, lo, hi):
    m = (f >= lo) & (f <= hi) & (S > 0)
    return np.polyfit(np.log(f[m]), np.log(S[m]), 1)[0] if m.sum() >= 3 else float("nan")


def fig11(ctx):
    runs = ctx.load("tracers/R0.1_free_s*")
    if not runs:
        raise RuntimeError("no tracer runs")
    dt = runs[0]["interval"]
    hi = [slope(np.array(r["frequency"]), np.array(r["S_com"]), 1, 10) for r in runs]
    lo = [slope(np.array(r["frequency"]), np.array(r["S_com"]), 0.01, 0.1) for r in runs]
    f = np.array(runs[0]["frequency"])
    Sc = np.mean([r["S_com"] for r in runs], 0)
    X = [np.array(r["x_comdisp"]) for r in runs] + [np.array(r["y_comdisp"]) for r in runs]
    fx, Px = zip(*[periodogram(x, dt) for x in X])
    Px = np.mean(Px, 0)
    ratio1 = Px[np.argmin(abs(fx[0] - 1))] / Sc[np.argmin(abs(f - 1))]
    fc = 1 / (60 * 0.002)
    rc = Px[np.argmin(abs(fx[0] - fc))] / Sc[np.argmin(abs(f - fc))]
    D_V = 0.001 ** 2 / (3 * N0 * 0.002)
    need = Sc[np.argmin(abs(f - fc))] / (2 * D_V / (2 * math.pi * fc) ** 4)
    cpp = np.mean([r["collisions_per_particle_C_over_N"] for r in runs])
    ctx.row("tracer spectrum S(f) slopes (R = 0.1): f in [1, 10] and [0.01, 0.1] per unit time",
            "-1.97 (high f), -4.17 (low f), crossover at 60 T", f"{pm(hi, 3)} (high), {pm(lo, 3)} (low)",
            "-4 ballistic (high f), -2 diffusive (low f)", f"{runs[0]['record']:g} time units = {cpp:.0f} "
            "collisions per disk (C/N; paper 512)", f"high f {cmp(np.mean(hi), mean_err(hi)[1], -1.97)}, low f "
            f"{cmp(np.mean(lo), mean_err(lo)[1], -4.17)}: the order is the reverse of the paper's")
    ctx.row("centre-of-mass walk S_X / tracer S at the paper's crossover f = 1/(60 T) (COM free)", "- (proposed as "
            "the origin of f^-4.17)", f"{rc:.2g}", f"D_V = dV^2/(3 N T) = {D_V:.3g}: the walk would need D_V "
            f"{need:.2g} times larger", "same runs", "the walk cannot make the paper's f^-4.17")
    # The paper's model question, both ways: the lab-frame spectrum S (the walk included when the centre
    # of mass is free) against the run whose centre of mass is held at rest.
    pol = {c: ctx.load(f"tracers/R0.1_{c}_s*") for c in ["free", "subtract"]}
    lab = {c: ([slope(np.array(r["frequency"]), np.array(r["S"]), 0.01, 0.1) for r in rs],
               [slope(np.array(r["frequency"]), np.array(r["S"]), 1, 10) for r in rs]) for c, rs in pol.items() if rs}
    if "subtract" in lab:
        (lf, hf), (ls, hs) = lab["free"], lab["subtract"]
        d, de = np.mean(lf) - np.mean(ls), math.hypot(mean_err(lf)[1], mean_err(ls)[1])
        ctx.row("tracer S(f) slopes in the lab frame, COM free against COM subtracted (R = 0.1): f in [0.01, 0.1] "
                "and [1, 10]", "-4.17 (low f), -1.97 (high f)", f"free {pm(lf, 3)} and {pm(hf, 3)}; subtracted "
                f"{pm(ls, 3)} and {pm(hs, 3)}", "-2 diffusive (low f), -4 ballistic (high f)", "same length",
                f"the free walk moves the low-f slope by {d:+.3f} +- {de:.2g}; low f with COM subtracted "
                f"{cmp(np.mean(ls), mean_err(ls)[1], -4.17)}, COM free {cmp(np.mean(lf), mean_err(lf)[1], -4.17)}")
    # Fig. 11(c): R = 0.8, where the paper's low-frequency region is shorter (it gives no exponent).
    bands = [(0.01, 0.1), (0.1, 1), (1, 10)]
    r8 = {c: [[slope(np.array(r["frequency"]), np.array(r["S"]), a, b) for r in rs] for a, b in bands]
          for c in ["free", "subtract"] if (rs := ctx.load(f"tracers/R0.8_{c}_s*"))}
    if r8:
        ours8 = "; ".join(f"{c}: " + ", ".join(pm(v, 3) for v in sl) for c, sl in r8.items())
        first = next(iter(r8.values()))
        r8len = ctx.load("tracers/R0.8_*_s*")[0]
        ctx.row("tracer S(f) slopes at R = 0.8 (Fig. 11(c)), lab frame: f in [0.01, 0.1], [0.1, 1], [1, 10]",
                "a shorter low-f region than at R = 0.1 (no exponent given)", ours8,
                "-2 diffusive (low f), -4 ballistic (high f)", f"{r8len['record']:g} time units = "
                f"{r8len['collisions_per_particle_C_over_N']:.0f} collisions per disk (C/N)",
                "the same order as at R = 0.1 (f^-4 at high f, flatter below)" if np.mean(first[2]) < np.mean(first[0])
                else "not the order seen at R = 0.1")
    if ctx.quick:
        ctx.check("S(f) slope at high f, R = 0.1", np.mean(hi), -4.04, -3.94, "FINDINGS §10")
        ctx.check("S_X / S_com at f = 1", ratio1, 0, 1e-2, "FINDINGS §4")
    paras = [f"Within the paper's record length ({runs[0]['record']:g} time units, {cpp:.0f} collisions per disk "
             f"as C/N) the tracer's spectrum is f^-4 at high frequency (slope {pm(hi, 3)}: ballistic flight) and "
             f"flattens towards f^-2 at low frequency ({pm(lo, 3)}): the reverse of the paper's order.",
             f"The centre-of-mass walk is the model's only t^3 source: every kick adds to the mean velocity the mean "
             f"of N uniform increments, so V diffuses with D_V = dV^2/(3 N T) = {D_V:.3g} per unit time, and its "
             f"displacement X has S_X = 2 D_V/(2 pi f)^4. Measured with the centre of mass free, S_X is {ratio1:.2g} "
             f"of the tracer's spectrum at f = 1 and {rc:.2g} at the paper's crossover 1/(60 T); to reach it there "
             f"D_V would have to be {need:.2g} times larger (N = {N0 / need:.2g} disks). So the walk cannot "
             f"produce f^-4.17 within the paper's record length (FINDINGS §4 has R = 0.8 and the simulated walk)."]
    if "subtract" in lab:
        (lf, hf), (ls, hs) = lab["free"], lab["subtract"]
        paras.append(f"Both centre-of-mass policies, the lab-frame spectrum S (which contains the walk when the "
                     f"centre of mass is free): slope {pm(lf, 3)} (free) against {pm(ls, 3)} (subtracted) on f in "
                     f"[0.01, 0.1], {pm(hf, 3)} against {pm(hs, 3)} on [1, 10]. Holding the centre of mass at rest "
                     f"changes the low-frequency slope by {np.mean(lf) - np.mean(ls):+.3f}, neither is near the "
                     f"paper's -4.17, and the order (f^-4 above, flatter below) is the same in both: the model's "
                     f"spectrum is not the paper's with either policy.")
    else:
        paras.append("Only the run with the centre of mass free is in this output; the plan also runs it "
                     "subtracted.")
    if r8:
        paras.append("Fig. 11(c), R = 0.8: lab-frame slopes on f in [0.01, 0.1], [0.1, 1], [1, 10]: " +
                     "; ".join(f"centre of mass {'free' if c == 'free' else 'subtracted'}: " +
                               ", ".join(pm(v, 3) for v in sl) for c, sl in r8.items()) +
                     "; at R = 0.1 (centre of mass free) the same bands give " +
                     ", ".join(pm([slope(np.array(r["frequency"]), np.array(r["S"]), a, b) for r in runs], 3)
                               for a, b in bands) + ". Neither R has a steep low-frequency region below a flatter "
                     "one, the paper's Fig. 11 shape.")
    fig = None
    if not ctx.quick:
        p = plt()
        fg, ax = p.subplots(figsize=(6, 4))
        ax.loglog(f, Sc, label="tracer S_com(f), COM free")
        ax.loglog(fx[0], Px, label="COM displacement S_X(f)")
        ax.loglog(fx[0], 2 * D_V / (2 * math.pi * fx[0]) ** 4, "k:", label="2 D_V / (2 pi f)^4")
        ax.axvline(fc, color="0.5", ls="--", label="paper's crossover 1/(60 T)")
        ax.set_xlabel("f (per unit time)")
        ax.set_ylabel("S(f) (L^2 x time)")
        ax.legend(fontsize=7)
        ax.set_title("Fig. 11: tracer spectrum, R = 0.1")
        fig = save(ctx, fg, "fig11")
    ctx.text("Fig. 11: tracer diffusion", paras, fig,
             "Paper (Fig. 11): S(f) ~ f^-4.17 below and f^-1.97 above a crossover near 60 T, over 512 collisions "
             "per particle.")


# ----------------------------------------------------------------------------
def report(d, quick, doc, input_hash):
    ctx = Ctx(d, quick)
    ctx.figdir = os.path.splitext(doc)[0] if doc else os.path.join(d, "figures")
    failed = []
    for fn in [fig1, fig2, fig3_4, fig5, fig6, fig7, fig8_9, fig9c, fig10, fig11]:
        try:
            fn(ctx)
        except Exception as e:  # a missing run: say which figure, keep the others
            failed.append(f"{fn.__name__}: {type(e).__name__}: {e}")
    man = manifest(ctx)
    cpu = sum(c for _, c in man.values())
    timing = {}
    tp = os.path.join(d, "timing.tsv")  # per invocation: jobs run, elapsed s, CPU s, threads
    if os.path.exists(tp):
        t = [l.split("\t") for l in open(tp).read().splitlines() if l]
        timing = {"elapsed": sum(float(x[1]) for x in t), "threads": int(t[-1][3]), "invocations": len(t),
                  "each": [(int(x[0]), float(x[1]), int(x[3])) for x in t]}
    print("| quantity | paper | ours | kinetic theory | run length | verdict |")
    print("|---|---|---|---|---|---|")
    for r in ctx.rows:
        print("| " + " | ".join(r) + " |")
    print(f"\n{len(man)} jobs, {cpu:.0f} CPU s (user + system, each job's own)")
    for f in failed:
        print(f"analysis failed: {f}", file=sys.stderr)
    bad = [c for c in ctx.checks if not c[5]]
    if quick:
        print("\n--quick bands:")
        for what, v, lo, hi, basis, ok in ctx.checks:
            print(f"  {'ok  ' if ok else 'FAIL'} {what}: {v:.5g} in [{lo:.5g}, {hi:.5g}] ({basis})")
    if doc:
        write_doc(ctx, doc, input_hash, cpu, len(man), timing, quick)
    if failed:
        return 1
    if quick and bad:
        print(f"{len(bad)} headline number(s) outside their bands", file=sys.stderr)
        return 5
    return 0


def write_doc(ctx, doc, input_hash, cpu, njobs, timing, quick):
    rel = os.path.basename(ctx.figdir)
    L = ["# Peng & Ohta reproduced {#reproduction}", "",
         "Generated by `granulargas paper --doc docs/reproduction.md` from its runs; do not edit by hand "
         f"(the test `paper_input_hash` checks that this file is what the last full run wrote: input hash "
         f"`{input_hash}`, over the plan's job arguments and seeds, the job programs, the analysis and the "
         "program's and library's versions).", "",
         f"- Runs: {njobs} independent jobs (`granulargas paper` runs them on all cores, each in its own process), "
         f"{cpu:.0f} CPU seconds (user + system, each job's own, from wait4)"
         + (f"; {timing['elapsed']:.0f} s elapsed with {timing['threads']} threads (wall time, which any "
            "other work on the machine lengthens)" if timing.get("invocations") == 1 else "")
         # a resumed run: each invocation ran its own jobs, with its own number of threads
         + (f"; elapsed (wall time, which any other work on the machine lengthens), over "
            f"{timing['invocations']} invocations: " + ", ".join(
                f"{n} job{'s' if n != 1 else ''} in {el:.0f} s with {th} thread{'s' if th != 1 else ''}" for n, el, th in timing["each"])
            if timing.get("invocations", 0) > 1 else "")
         + f". On an otherwise idle 2-core machine that CPU time is about {cpu / 2 / 60:.0f} minutes of wall "
         "time (CPU / 2). The plan is `granulargas_paper.py plan`.",
         "- Errors: +- is the standard error of the mean over independent runs (seeds), their number in "
         "parentheses. Energies are per disk, E = (m/2) T_g, with m = 2 as in the paper (so E = T_g).",
         "- System unless said: N = 1024, phi = 0.16, L = 1, dV = 0.001, T = 0.002, 5 degree Deltour-Barrat "
         "rotation, the default rotate-anyway policy, centre of mass subtracted.",
         f"- The evidence behind each rule and verdict, with longer runs, is [FINDINGS.md]({FINDINGS}).",
         f"- The record of these runs is in [{rel}/runs/]({rel}/runs/): the plan, each job's wall and CPU "
         "time (manifest.tsv), and the structure-factor runs of Figs. 8, 9 and 9(c).",
         "- Kinetic theory: Enskog collision rate with Henderson's contact value g = (1 - 7 phi/16)/(1 - phi)^2 "
         "(Mol. Phys. 30, 971, 1975); van Noije and Ernst's first-Sonine a2 (Granular Matter 1, 57, 1998); "
         "Henderson's S(0).", "",
         "## Summary", "",
         "| quantity | paper | ours | kinetic theory | run length | verdict |", "|---|---|---|---|---|---|"]
    for r in ctx.rows:
        L.append("| " + " | ".join(x.replace("|", "/") for x in r) + " |")
    L.append("")
    for title, paras, fig, caption in ctx.sections:
        L += [f"## {title}", ""]
        if caption:
            L += [caption, ""]
        if fig:
            L += [f"![{title}]({rel}/{fig})", ""]
        for p in paras:
            L += [p, ""]
    os.makedirs(os.path.dirname(os.path.abspath(doc)), exist_ok=True)
    with open(doc, "w") as f:
        f.write("\n".join(L))
    # Ship the record of the runs beside the report: the plan, each job's wall and CPU time, and the
    # structure-factor runs (Figs. 8-9, small); the other runs are regenerated by the same command.
    import shutil
    dest = os.path.join(ctx.figdir, "runs")
    os.makedirs(os.path.join(dest, "structure"), exist_ok=True)
    for f in ["plan.tsv", "manifest.tsv", "timing.tsv"]:
        if os.path.exists(os.path.join(ctx.dir, f)):
            shutil.copy(os.path.join(ctx.dir, f), os.path.join(dest, f))
    for f in glob.glob(os.path.join(ctx.dir, "runs", "structure", "*.json")):
        shutil.copy(f, os.path.join(dest, "structure", os.path.basename(f)))
