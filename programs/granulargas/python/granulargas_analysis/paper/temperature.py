# SPDX-License-Identifier: GPL-3.0-or-later
"""Figs. 5 and 6: the velocity distribution (a2, the kurtosis) and the
granular temperature over the paper's 75 systems, T_g = c0 zeta^lambda."""
import math

import numpy as np

from .. import theory
from ..stats import lin_fit, mean_err, pm, power_law
from .context import PAPER, plt


def fig5_runs(ctx, N):
    return ctx.first(["fig5_N4096", "fig5_small", "fig5"], N=N)


def fig5_figure(ctx, rows):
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
    return ctx.save(f, "fig5")


def fig5(ctx):
    rows = [(N, runs) for N in [4096, 1024, 256] if (runs := fig5_runs(ctx, N))]
    vne = theory.sonine_a2_vne(0.6)
    N, runs = rows[0]
    a2 = [r["a2"] for r in runs]
    ku = [r["kurtosis"] for r in runs]
    ctx.row(f"a2 = <v^4>/(2<v^2>^2) - 1 and kurtosis of v_x, R = 0.6, N = {N}", "Gaussian (qualitative)",
            f"a2 {pm(a2, 3)}, kurtosis {pm(ku, 4)}", f"{vne:.4f} (van Noije-Ernst first Sonine)",
            "200 + 400 collisions per disk", f"kurtosis within {abs(np.mean(ku) / 3 - 1) * 100:.0f} % of "
            "Gaussian, as the paper says; a2 against first-Sonine: " +
            ctx.verdict(f"a2, R = 0.6, N = {N}, against first-Sonine", a2, vne, rel=0.0, why="theory, computed"))
    if ctx.quick:
        ctx.check("a2, R = 0.6, N = 1024", np.mean(a2), ["fig5"])
    paras = ["a2 against N at R = 0.6: " + "; ".join(f"N = {N}: {pm([r['a2'] for r in rs], 3)}" for N, rs in rows)
             + f"; van Noije-Ernst's first-Sonine value is {vne:.4f}. The kurtosis is 3.1-3.2, so the paper's "
             "'Gaussian' holds to a few per cent, but a2 is resolved and above kinetic theory; its growth with N "
             "is what the long-range velocity correlations do (FINDINGS §9)."]
    fig = None if ctx.quick else fig5_figure(ctx, rows)
    ctx.text("Fig. 5: velocity distribution", paras, fig,
             "Paper (Fig. 5): the distribution of velocities at R = 0.6, N = 4096 is close to Gaussian.")


def grid_points(ctx):
    pts = {}
    for r in ctx.runs("grid"):
        key = (float(r["dV"]), float(r["T"]), float(r["R"]))
        pts.setdefault(key, []).append(r["T_g"])
    out = []
    for (dV, T, R), tg in sorted(pts.items()):
        m, e, n = mean_err(tg)
        out.append(dict(dV=dV, T=T, R=R, D=dV * dV / T, zeta=dV * dV / T / (1 - R * R), tg=m, err=e, n=n))
    return out


def fig6_quick(ctx, pts, glen):
    by = {(p["dV"], p["R"]): p for p in pts}
    r01 = by[(0.002, 0.1)]["tg"] / by[(0.002, 0.1)]["zeta"] ** (2 / 3)
    r89 = by[(0.002, 0.89)]["tg"] / by[(0.002, 0.89)]["zeta"] ** (2 / 3)
    p89 = math.log(by[(0.008, 0.89)]["tg"] / by[(0.002, 0.89)]["tg"]) / math.log(16)
    ctx.check("T_g/zeta^(2/3), R = 0.1 over R = 0.89", r01 / r89, ["grid"])
    ctx.check("p (T_g against dV^2/T) at R = 0.89", p89, ["grid"],
              sanity="2/3 by dimensional analysis (white noise: T_g depends on dV and T through dV^2/T only)")
    ctx.row("T_g / zeta^(2/3), R = 0.1 over R = 0.89 (1 if T_g depended on zeta alone)", "1 (implied)",
            f"{r01 / r89:.3f} (1 run each)", "1.00 (Enskog)", f"{glen} collisions per disk",
            ctx.verdict("T_g/zeta^(2/3), R = 0.1 over 0.89", (r01 / r89, r01 / r89 * 0.028), 1.0, fit=True,
                        rel=0.0, why="exactly 1 if T_g depended on zeta alone") +
            " (2 % per system, FINDINGS §3): T_g is not a function "
            "of zeta alone")
    ctx.row("p, T_g ~ (dV^2/T)^p at R = 0.89", "-", f"{p89:.3f} (2 systems)", "2/3 (dimensional analysis)",
            f"{glen} collisions per disk", ctx.verdict("p at R = 0.89", (p89, 0.0), 2 / 3, printed="2/3", fit=True,
                                                 rel=0.015, why="the spread of p over R"))
    ctx.text("Fig. 6: T_g against zeta", ["(--quick: 6 of the 75 systems.)"])


def fig6_figure(ctx, zeta, tg, te, Rv, c0, lam, per_R):
    p = plt()
    f, (ax, bx) = p.subplots(1, 2, figsize=(10, 4))
    for R in sorted(set(Rv)):
        m = Rv == R
        ax.errorbar(zeta[m], tg[m], te[m], fmt="o", ms=3, label=f"R = {R:g}")
    z = np.logspace(np.log10(zeta.min()), np.log10(zeta.max()), 50)
    ax.loglog(z, c0 * z ** lam, "k:", label=f"fit, lambda = {lam:.3f}")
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
    return ctx.save(f, "fig6")


def fig6_text(ctx, tg, te, zeta, D, Rv, lam, per_R, fall):
    y = np.log(tg)
    pz, cz, chz = lin_fit(np.vstack([np.ones_like(y), np.log(D), np.log(1 - Rv * Rv)]).T, y, np.ones_like(y))
    var_d, var_r = np.var(np.log(D)), np.var(np.log(1 - Rv * Rv))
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
        f"lambda = {lam:.3f} is then the compromise a straight line in ln zeta makes between them, weighted "
        f"by the grid's spans: Var(ln dV^2/T) = {var_d:.3f} against Var(ln(1 - R^2)) = {var_r:.3f}, so lambda = "
        f"(p Var_D + q Var_R)/(Var_D + Var_R) = {(pz[1] * var_d - pz[2] * var_r) / (var_d + var_r):.3f}. "
        "lambda = 0.65 says nothing about zeta being the right variable."]
    kp = ctx.runs("kickperiod")
    if kp:
        parts = []
        for R in [0.1, 0.89]:
            v = [r["T_g"] for r in kp if abs(float(r["R"]) - R) < 1e-9]
            parts.append(f"R = {R:g}: {min(v):.4g} .. {max(v):.4g}")
        paras.append("The kick period does not matter: at fixed dV^2/T = 0.01, T = 1e-4, 1e-2 and 0.1 give T_g "
                     + "; ".join(parts) + ".")
    return paras


def fig6(ctx):
    pts = grid_points(ctx)
    g0 = ctx.runs("grid")[0]
    glen = f"{g0['relax_cpp']:g} + {g0['measure_cpp']:g}"
    if ctx.quick:
        return fig6_quick(ctx, pts, glen)
    tg, te, zeta, D, Rv = (np.array([p[k] for p in pts]) for k in ("tg", "err", "zeta", "D", "R"))
    _, lam_w, _, chw, _ = power_law(zeta, tg, te)
    c0, lam, lam_e, _, _ = power_law(zeta, tg)
    per_R = {}
    for R in sorted(set(Rv)):
        m = Rv == R
        _, pr, pe, _, _ = power_law(D[m], tg[m], te[m])
        ratio = tg[m] / zeta[m] ** (2 / 3)
        per_R[R] = (pr, pe, ratio.mean(), ratio.min(), ratio.max(),
                    theory.tg_enskog(1, 1, R) / (1 / (1 - R * R)) ** (2 / 3))
    fall = per_R[0.1][2] / per_R[0.89][2]
    # its error from the spread over each R's 15 systems (+-2 % within an R, FINDINGS §3)
    sp = [np.std(tg[Rv == R] / zeta[Rv == R] ** (2 / 3), ddof=1) / per_R[R][2] / math.sqrt((Rv == R).sum())
          for R in (0.1, 0.89)]
    ns = min(p["n"] for p in pts)
    ctx.row("lambda, T_g = c0 zeta^lambda over the 75 systems (unweighted, as the paper)", "0.65 +- 0.01",
            f"{lam:.4f} +- {lam_e:.4f} (fit error; weighted by the seed errors {lam_w:.4f}, chi2/dof {chw:.0f})",
            "2/3 at fixed R (dimensional analysis)", f"{glen} collisions per disk, {ns} seeds per system",
            ctx.verdict("lambda over the 75 systems", (lam, lam_e), PAPER["lambda"], printed="0.65", ref_err=0.01,
                        fit=True) + f"; the form itself is rejected (chi2/dof {chw:.0f})")
    ctx.row("T_g / zeta^(2/3) at R = 0.1 over R = 0.89 (1 if T_g depended on zeta alone)", "1 (implied)",
            f"{fall:.3f} (each the mean over 15 systems)", "1.00 (Enskog, a function of zeta alone)",
            "same runs", ctx.verdict("T_g/zeta^(2/3), R = 0.1 over 0.89, 15 systems each",
                                     (fall, fall * math.hypot(*sp)), 1.0, fit=True, rel=0.0,
                                     why="exactly 1 if T_g depended on zeta alone") +
            ": T_g is not a function of zeta alone")
    ctx.row("c0", "4.97e-3", f"{c0:.4f}; at the Fig. 1 system (zeta = 1.389e-3) it gives T_g = "
            f"{c0 * 1.389e-3 ** lam:.4g}", "-", "same runs",
            ctx.verdict("c0 over the 75 systems", (c0, 0.0), PAPER["c0"], printed="4.97e-3", fit=True) +
            ": the paper's c0 predicts T_g = "
            f"{PAPER['c0'] * 1.389e-3 ** 0.65:.2g} for its own Fig. 1, whose E_inf (m = 2) is 1.21e-3")
    ctx.text("Fig. 6: T_g against zeta over the 75 systems", fig6_text(ctx, tg, te, zeta, D, Rv, lam, per_R, fall),
             fig6_figure(ctx, zeta, tg, te, Rv, c0, lam, per_R),
             "Paper (Fig. 6): T_g = c0 zeta^lambda, c0 = 4.97e-3, lambda = 0.65 +- 0.01, over dV = 0.001-0.008, "
             "T = 1e-4-1e-3, R = 0.1-0.89.")
