# SPDX-License-Identifier: GPL-3.0-or-later
"""Fig. 9(c): the exponents against R.

The paper subtracts the elastic gas's finite-size S_rho (its eq. (18)) from
S_rho only; the baseline subtracted here is that eq. (18) fitted to the
elastic runs (with a k^4 term, which the fit needs up to k sigma = 1.4), not
the elastic runs point by point: at R = 0.9 the signal left after the
subtraction is a few per cent of S_rho, the size of the elastic runs' own
noise, and a smooth baseline keeps that noise out of the exponent. S_v is
not subtracted (the paper does not; the elastic gas's S_v is that of another
temperature and near zero)."""
import math

import numpy as np

from ..stats import lin_fit, mean_err, pm, wfit
from .context import plt
from .structure import KSIG_FIXED, structure

FIG9C_R = [0.1, 0.3, 0.5, 0.7, 0.9]
BETA1_PAPER_R = (1.42, 0.06)  # the paper's beta1 "irrespective of R"


def elastic_baseline(el):
    """-s0 + s1 k^2 + s2 k^4 fitted to the elastic runs on k <= 1.5 / sigma: (values at el's k, chi2/dof)."""
    k = el["k"]
    m = k * el["sigma"] <= 1.5
    X = np.vstack([-np.ones(m.sum()), k[m] ** 2, k[m] ** 4]).T
    p, cov, chi2 = lin_fit(X, el["S_rho"][m], 1 / el["S_rho_err"][m] ** 2)
    return -p[0] + p[1] * k ** 2 + p[2] * k ** 4, chi2


def beta_row(inel, el, base):
    """At one R: the per-seed exponents over the paper's range and over KSIG_FIXED, and how many
    k bins of the paper's range carry a resolved positive S_rho (the scaling region)."""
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
    return row


def beta_vs_R(ctx, N, drop):
    el = structure(ctx, N, "1", 0)
    if el is None:
        return None, None
    base, chi2 = elastic_baseline(el)
    out = {}
    for R in FIG9C_R:
        inel = structure(ctx, N, f"{R:g}", drop)
        if inel is not None and inel["n"] >= 1:
            out[R] = beta_row(inel, el, base)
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


def per_n_text(N, r, chi2, summary):
    lo1, hi1 = BETA1_PAPER_R[0] - BETA1_PAPER_R[1], BETA1_PAPER_R[0] + BETA1_PAPER_R[1]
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
    return [f"N = {N} ({r[Rs[0]]['measure']:g} time units per run, seeds per R: "
            f"{', '.join(str(r[R]['n']) for R in Rs)}; the elastic baseline's fit has chi2/dof "
            f"{chi2:.1f}): " + "; ".join(parts) + ".",
            f"The scaling region (N = {N}): S_rho minus the elastic baseline is resolved (above twice "
            f"its error) at " + ", ".join(f"{r[R]['resolved']}" for R in Rs) + f" of the "
            f"{r[Rs[0]]['bins']} k bins of the paper's range at R = {', '.join(f'{R:g}' for R in Rs)}; "
            "chi2/dof of one power law over that range (seed means): " +
            ", ".join(f"{r[R]['chi2_b1_paper']:.1f}" for R in Rs) + "."]


def figure(ctx, res):
    lo1, hi1 = BETA1_PAPER_R[0] - BETA1_PAPER_R[1], BETA1_PAPER_R[0] + BETA1_PAPER_R[1]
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
    return ctx.save(f, "fig9c")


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
    summary, paras = {}, []
    for N, (r, chi2) in res.items():
        paras += per_n_text(N, r, chi2, summary)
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
    ctx.text("Fig. 9(c): the exponents against R", paras, figure(ctx, res),
             "Paper (Fig. 9(c) and text): beta1 stays at 1.42 +- 0.06 whatever R, beta2 depends on the "
             "inelasticity, and the power-law region becomes shorter as R grows.")
