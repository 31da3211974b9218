# SPDX-License-Identifier: GPL-3.0-or-later
"""Fig. 8's own plot: S_rho(k) of the elastic, undriven gas with the fit
-s0 + s1 k^2 of the paper's eq. (18) over its k range, s0 and s1 per seed
(each elastic run is an independent gas), against the paper's s0 = 0.55,
s1 = 1.35e-6 and against the hard-core exclusion model the paper derives
eq. (18) from (w12 = 0 inside sigma, 1 outside), which gives
S_rho(k) = -4 phi 2 J1(k sigma)/(k sigma), so s0 = 4 phi and s1 = phi sigma^2 / 2."""
import math

import numpy as np

from ..stats import lin_fit, pm
from .context import PHI, plt
from .structure import structure

K_RANGE = (2 * math.pi - 1e-9, 100.0)  # the paper's k range of Figs. 8 and 9, in units of 1/L


def seed_fits(el):
    """s0 and s1 of each elastic run over K_RANGE, weighted by one run's error (the block error x sqrt(runs))."""
    k = el["k"]
    m = (k >= K_RANGE[0]) & (k <= K_RANGE[1])
    X = np.vstack([-np.ones(m.sum()), k[m] ** 2]).T
    w = 1 / (el["S_rho_err"][m] * math.sqrt(el["n"])) ** 2
    fits = [lin_fit(X, s[m], w)[0] for s in el["S_rho_seeds"]]
    return [f[0] for f in fits], [f[1] for f in fits]


def resolved_text(res):
    """At which N the fit resolves s1 (2 standard errors from 0), and s1 / sigma^2 there."""
    ok = {N: np.mean(v[2]) / v[0]["sigma"] ** 2 for N, v in res.items()
          if len(v[2]) > 1 and abs(np.mean(v[2])) > 2 * np.std(v[2], ddof=1) / math.sqrt(len(v[2]))}
    out = ("s1 is resolved (2 standard errors from 0) at N = " + ", ".join(str(N) for N in ok) + ", where s1/sigma^2 = "
           + ", ".join(f"{x:.4f}" for x in ok.values())) if ok else "s1 is resolved at no N"
    bad = [N for N in res if N not in ok]
    if bad:
        out += ("; at N = " + ", ".join(f"{N} (k sigma up to {100 * res[N][0]['sigma']:.2f})" for N in bad) +
                " the k^2 term is not resolved over the paper's range with these runs")
    return out + (". With the range fixed in units of 1/L, k sigma differs with N, and S_rho(k) is not a parabola "
                  "beyond k sigma of about 0.7 (the figure), so s1 depends on N and on the range.")


def figure(ctx, res):
    p = plt()
    f, ax = p.subplots(figsize=(6, 4))
    for N, (el, s0, s1) in res.items():
        k = el["k"]
        line = ax.errorbar(k, el["S_rho"], el["S_rho_err"], fmt=".", ms=3, label=f"N = {N}")[0]
        ks = np.linspace(K_RANGE[0], K_RANGE[1], 50)
        ax.plot(ks, -np.mean(s0) + np.mean(s1) * ks ** 2, "-", color=line.get_color(), lw=0.8)
    ax.axvspan(*K_RANGE, color="0.93")
    ax.set_xscale("log")
    ax.set_xlabel("k (units of 1/L)")
    ax.set_ylabel("S_rho(k), self term dropped")
    ax.set_title("Fig. 8: the elastic gas, fit -s0 + s1 k^2 (shaded: its k range)")
    ax.legend(fontsize=8)
    return ctx.save(f, "fig8_elastic")


def fig8(ctx):
    res = {}
    for N in (1024, 4096, 16384):
        extra = ctx.runs(f"elastic_N{N}_s1")  # more runs for s1 alone (not Figs. 8-9's baseline)
        el = structure(ctx, N, "1", 0, runs=ctx.runs(f"elastic_N{N}") + extra if extra else None)
        if el is not None:
            res[N] = (el, *seed_fits(el))
    if 4096 not in res:
        if ctx.quick:  # the quick plan does not run it
            return
        raise RuntimeError("no elastic runs at N = 4096")
    el, s0, s1 = res[4096]
    sig = el["sigma"]
    model_s1 = PHI * sig * sig / 2
    ctx.row("s1, elastic S_rho(k) = -s0 + s1 k^2 (N = 4096, k in [2 pi, 100]/L, L = 1)", "1.35e-6 (s0 = 0.55)",
            f"{pm(s1, 3)} (s0 {pm(s0, 3)}); in sigma^2: " +
            ", ".join(f"N = {N}: {np.mean(v[2]) / v[0]['sigma'] ** 2:.4f}" for N, v in res.items()),
            f"{model_s1:.3g} (the paper's exclusion model: phi sigma^2/2 = {PHI / 2:.2f} sigma^2; its s0 = 4 phi = "
            f"{4 * PHI:.2f})", f"{el['measure']:g} time units x {el['n']} seeds",
            "with the paper: " + ctx.verdict("s1, elastic, N = 4096, against the paper", s1, 1.35e-6, printed="1.35e-6") +
            "; with the exclusion model: " +
            ctx.verdict("s1, elastic, N = 4096, against the exclusion model phi sigma^2/2", s1, model_s1, rel=0.0,
                        why="the paper's own model, computed") +
            ("" if abs(np.mean(s1)) > 2 * np.std(s1, ddof=1) / math.sqrt(len(s1)) else
             "; s1 is not resolved at N = 4096 (within 2 errors of 0), so agreeing with the paper says little"))
    paras = ["The elastic, undriven gas (R = 1, no rotation, no kicks) at N = " + ", ".join(str(N) for N in res) +
             ", each elastic run an independent gas, fitted by -s0 + s1 k^2 over the paper's k range in units of 1/L "
             "(per run, weighted by one run's error): " + "; ".join(
                 f"N = {N}: s0 = {pm(v[1], 3)}, s1 = {pm(v[2], 3)} = {np.mean(v[2]) / v[0]['sigma'] ** 2:.4f} sigma^2"
                 for N, v in res.items()) + ". " + resolved_text(res),
             f"The paper's own model (Sec. III F: w12 = 0 for r <= sigma, 1 beyond) gives S_rho = -4 phi 2 J1(k sigma)/"
             f"(k sigma), s0 = 4 phi = {4 * PHI:.2f} and s1 = phi sigma^2/2 = {model_s1:.3g} at N = 4096: the real gas's "
             f"s0 ({np.mean(s0):.3f}) is Henderson's 1 - S(0) (Fig. 8's row), below the model's, and its s1 "
             f"({np.mean(s1):.3g}) is {np.mean(s1) / model_s1:.2f} of the model's. The paper's s1 = 1.35e-6 is "
             f"{1.35e-6 / model_s1:.2f} of its own model's and {1.35e-6 / np.mean(s1):.2f} of ours; its s0 = 0.55 lies "
             "between the model and the gas. Over [2 pi, 100]/L, k sigma reaches 0.7, where the quadratic is only "
             "the start of 2 J1(x)/x, so s1 depends on the range fitted; the paper does not state its range for Fig. 8."]
    fig = None if ctx.quick else figure(ctx, res)
    ctx.text("Fig. 8: the elastic gas's structure factor and s1", paras, fig,
             "Paper (Fig. 8): S_rho(k) of the elastic gas (R = 1), N = 4096, phi = 0.16, fitted by -s0 + s1 k^2 with "
             "s0 = 0.55 and s1 = 1.35e-6.")
