# SPDX-License-Identifier: GPL-3.0-or-later
"""Figs. 8 and 9: the exponents of S_rho ~ k^-beta1 and S_v ~ k^-beta2 at
R = 0.1 against N and k sigma, with the elastic gas subtracted point by point,
and the elastic baseline's s0."""
import math

import numpy as np

from .. import theory
from ..stats import lin_fit, mean_err, pm, wfit
from .context import PAPER, PHI, plt

FIG89_DROP = [(1024, 1), (4096, 2), (16384, 3)]  # N, segments of 50 time units dropped
KSIG_FIXED = (0.088, 0.71)  # k sigma inside the paper's [2 pi, 100]/L at both N = 1024 and N = 4096
LOCAL_KSIG = [(0.022, 0.09), (0.045, 0.18), (0.09, 0.35), (0.18, 0.7)]  # local exponents' k sigma windows


def structure_runs(ctx, N, R):
    """The runs at N and R: the elastic baseline for R = 1, else the structure campaigns."""
    if float(R) >= 1:
        return ctx.runs(f"elastic_N{N}")
    if ctx.quick:  # one R (0.1, or what the perturbation test makes of it): its runs whatever R they have
        return ctx.runs(f"structure_N{N}")
    return ctx.first([f"structure_N{N}", f"structure_N{N}_R"], R=float(R))


def structure(ctx, N, R, drop, runs=None):
    """S_rho and S_v at (N, R) (or of the given runs): the mean over seeds x segments (the first `drop`
    segments left out), its error over those blocks, and each seed's mean."""
    runs = structure_runs(ctx, N, R) if runs is None else runs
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


def paired(inel, el):
    """Whether every inelastic seed has an elastic run of its own to subtract (independent baselines)."""
    return el["n"] >= inel["n"]


def seed_fits(inel, el, S, Se, lo, hi, errors=False):
    """Each seed's exponent of S minus an elastic S over lo <= k <= hi: seed i's own elastic run i where
    there are enough (paired), so that the seeds' spread contains the baseline's noise; else the
    elastic mean, shared. With errors, (exponents, each fit's own error)."""
    n = inel["n"]
    if paired(inel, el):
        base = el[S + "_seeds"][:n]
        err = np.hypot(inel[S + "_err"] * math.sqrt(n), el[S + "_err"] * math.sqrt(el["n"]))
    else:
        base, err = [el[S]] * n, Se * math.sqrt(n)
    fits = [wfit(inel["k"], s - b, err, lo, hi) for s, b in zip(inel[S + "_seeds"], base)]
    return ([f[0] for f in fits], [f[1] for f in fits], [f[2] for f in fits]) if errors else [f[0] for f in fits]


def exponents(inel, el):
    """Per-seed exponents over the paper's k range and over KSIG_FIXED, the local ones, and s0."""
    k, sig = inel["k"], inel["sigma"]
    Sr, Sre = inel["S_rho"] - el["S_rho"], np.hypot(inel["S_rho_err"], el["S_rho_err"])
    Sv, Sve = inel["S_v"] - el["S_v"], np.hypot(inel["S_v_err"], el["S_v_err"])
    lo, hi = 2 * math.pi - 1e-9, 100
    klo, khi = KSIG_FIXED[0] / sig, KSIG_FIXED[1] / sig
    m = (k >= lo) & (k <= 100)
    ps, cs, chs = lin_fit(np.vstack([-np.ones(m.sum()), k[m] ** 2]).T, el["S_rho"][m], 1 / el["S_rho_err"][m] ** 2)
    loc, loc_seeds = [], []
    for a, b in LOCAL_KSIG:
        if a / sig >= k[0] * 0.99:
            loc.append((a, b, wfit(k, Sr, Sre, a / sig, b / sig)[0], wfit(k, Sv, Sve, a / sig, b / sig)[0]))
            loc_seeds.append((seed_fits(inel, el, "S_rho", Sre, a / sig, b / sig),
                              seed_fits(inel, el, "S_v", Sve, a / sig, b / sig)))
    _, e1, c1 = seed_fits(inel, el, "S_rho", Sre, lo, hi, True)
    e2 = seed_fits(inel, el, "S_v", Sve, lo, hi, True)[1]
    return dict(b1=seed_fits(inel, el, "S_rho", Sre, lo, hi), b2=seed_fits(inel, el, "S_v", Sve, lo, hi),
                fit_err=(float(np.median(e1)), float(np.median(e2))), fit_chi2=float(np.median(c1)), paired=paired(inel, el), n_el=el["n"],
                f1=seed_fits(inel, el, "S_rho", Sre, klo, khi), f2=seed_fits(inel, el, "S_v", Sve, klo, khi),
                s0=ps[0], s0e=math.sqrt(cs[0, 0] * max(1, chs)), k=k, sig=sig, Sr=Sr, Sv=Sv, loc=loc,
                loc_seeds=loc_seeds, n=inel["n"], measure=inel["measure"], kmin=k[0] * sig)


def figure(ctx, res):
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
    return ctx.save(f, "fig8")


def independence(v):
    """How independent the per-seed exponents are, and one run's own fit error beside their scatter."""
    sd1, sd2 = (float(np.std(v[q], ddof=1)) if len(v[q]) > 1 else float("nan") for q in ("b1", "b2"))
    base = (f"each seed minus its own elastic run ({v['n_el']} elastic runs: independent baselines)" if v["paired"]
            else f"every seed minus the mean of {v['n_el']} elastic runs (a shared baseline: the seeds' spread "
                 "leaves out its noise)")
    few = (f"; {v['n']} seeds: their standard error is itself uncertain by about "
           f"{100 / math.sqrt(2 * (v['n'] - 1)):.0f} %" if 1 < v["n"] < 4 else "; one seed: no scatter" if v["n"] < 2
           else "")
    fit = f"one run's own fit error (median, chi2-scaled) is {v['fit_err'][0]:.2g} (beta1) and " \
          f"{v['fit_err'][1]:.2g} (beta2)"
    if v["n"] < 2:
        return f"Per-seed fits: {base}; {fit}{few}."
    big = v["fit_err"][0] > 2 * sd1 or v["fit_err"][1] > 2 * sd2
    return (f"Per-seed fits: {base}; {fit} against the seeds' standard deviation {sd1:.2g} and {sd2:.2g}" +
            (f": the fit error is more than twice the scatter. It is scaled by sqrt(chi2/dof), and one run's chi2/dof "
             f"(median, beta1) is {v['fit_chi2']:.1f}" + (": chi2 measures how far S is from one power law over the range "
             "(a curvature every seed shares), not noise, so the seeds' scatter is the statistical error quoted and "
             "the fit error says how ill-defined a single exponent over this range is" if v["fit_chi2"] > 3 else
             ": not a misfit, so the seeds may agree by chance and the fit error is the safer error") if big else
             ": the two agree within a factor 2") +
            f"{few}.")


def paragraphs(res):
    paras = [f"N = {N} (k sigma from {v['kmin']:.3f}): over the paper's k range beta1 = {pm(v['b1'], 3)}, "
             f"beta2 = {pm(v['b2'], 3)} (per-seed fits); at fixed k sigma: " +
             "; ".join(f"[{a}, {b}]: {x:.2f}, {y:.2f}" for a, b, x, y in v["loc"]) +
             f"; the elastic baseline's s0 = {v['s0']:.4f} +- {v['s0e']:.4f} (fit). " + independence(v)
             for N, v in res.items()]
    allloc = [x for v in res.values() for a, b, x, y in v["loc"]] + [y for v in res.values() for a, b, x, y in v["loc"]]
    Ns = sorted(res)
    paras.append(f"At one k sigma range for every N, [{KSIG_FIXED[0]}, {KSIG_FIXED[1]}] (per-seed fits): beta1 = " +
                 ", ".join(f"{pm(res[N]['f1'], 3)}" for N in Ns) + " and beta2 = " +
                 ", ".join(f"{pm(res[N]['f2'], 3)}" for N in Ns) + f" at N = {', '.join(str(N) for N in Ns)}; "
                 "over the paper's range, fixed in units of 1/L, beta1 = " +
                 ", ".join(f"{np.mean(res[N]['b1']):.2f}" for N in Ns) + " and beta2 = " +
                 ", ".join(f"{np.mean(res[N]['b2']):.2f}" for N in Ns) + ".")
    a, b, x, y = res[Ns[-1]]["loc"][0]
    x, y = res[Ns[-1]]["loc_seeds"][0]
    paras.append("The paper's k range is fixed in units of 1/L, so it sits at different k sigma for different N; at "
                 f"fixed k sigma the local exponent runs from {min(allloc):.2f} to {max(allloc):.2f} here, and at the "
                 f"smallest k sigma, [{a}, {b}] at N = {Ns[-1]}, it is {pm(x, 3)} (S_rho) and {pm(y, 3)} (S_v) (per-seed "
                 "fits). Where it rises, it rises towards the k^-2 (with a logarithm) that van Noije, Ernst, Trizac and "
                 "Pagonabarraga (PRE 59, 4326, 1999) derive for the randomly driven gas at small k. There is no "
                 "universal exponent. FINDINGS §5 has its own runs of the same lengths, with local exponents in more "
                 "windows and errors from seed x segment blocks.")
    return paras


def fig8_9(ctx):
    res = {}
    # Segments dropped after the relaxation: S_rho at the smallest k still grows there, longest at the
    # largest N (FINDINGS §5).
    for N, drop in FIG89_DROP:
        inel, el = structure(ctx, N, "0.1", drop), structure(ctx, N, "1", 0)
        if inel is not None and el is not None:
            res[N] = exponents(inel, el)
    h = 1 - theory.s0_henderson(PHI)
    if not res:
        raise RuntimeError("no structure-factor runs")
    Nr = 4096 if 4096 in res else 1024
    r = res[Nr]
    ctx.shared["beta2"] = (Nr, r["b2"])
    others = "; ".join(f"N = {N}: {pm(v['b1'], 3)}, {pm(v['b2'], 3)}" for N, v in res.items() if N != Nr)
    ctx.row(f"beta1, beta2: S_rho ~ k^-beta1, S_v ~ k^-beta2 (R = 0.1, N = {Nr}, k in [2 pi, 100]/L)",
            "1.39 +- 0.02, 1.40 +- 0.04", f"{pm(r['b1'], 3)}, {pm(r['b2'], 3)}" + (f" ({others})" if others else ""),
            "k^-2 asymptote (van Noije et al. 1999) at small k sigma", f"{r['measure']:g} time units",
            "beta1 " + ctx.verdict(f"beta1, R = 0.1, N = {Nr}", r["b1"], PAPER["beta1"], printed="1.39",
                                   ref_err=0.02) + ", beta2 " +
            ctx.verdict(f"beta2, R = 0.1, N = {Nr}", r["b2"], PAPER["beta2"], printed="1.40", ref_err=0.04) +
            "; the exponent depends on N "
            "and on k sigma: not universal")
    ctx.row(f"s0, elastic S_rho(k) = -s0 + s1 k^2 (N = {Nr})", "0.55", f"{r['s0']:.4f} +- {r['s0e']:.4f} (fit)",
            f"{h:.4f} (1 - Henderson's S(0))", f"200 time units x {r['n_el']} elastic runs",
            "with the paper: " + ctx.verdict(f"s0, elastic, N = {Nr}, against the paper", (r["s0"], r["s0e"]),
                                             PAPER["s0"], printed="0.55", fit=True) + "; with Henderson: " +
            ctx.verdict(f"s0, elastic, N = {Nr}, against Henderson", (r["s0"], r["s0e"]), h, fit=True, rel=0.0,
                        why="theory, computed"))
    if ctx.quick:
        ctx.check("beta1 (paper's k range), N = 1024", np.mean(res[1024]["b1"]), ["structure_N1024", "elastic_N1024"])
        ctx.check("s0, elastic, N = 1024", res[1024]["s0"], ["elastic_N1024"])
    fig = None if ctx.quick else figure(ctx, res)
    ctx.text("Figs. 8 and 9: structure factors", paragraphs(res), fig,
             "Paper (Figs. 8-9): S_rho ~ k^-beta1, S_v ~ k^-beta2, beta1 = 1.39 +- 0.02, beta2 = 1.40 +- 0.04 at "
             "R = 0.1, N = 4096; elastic S_rho = -s0 + s1 k^2 with s0 = 0.55.")
