# SPDX-License-Identifier: GPL-3.0-or-later
"""Fig. 7: the zero crossings of the density and transverse-velocity
correlations, against N."""
import numpy as np

from ..stats import pm
from .context import plt

READ_OFF = "'about 20 sigma', 'above 15 sigma': read off the paper's figure"


def first_zero(r, c, rmin=0.5):
    r, c = np.asarray(r), np.asarray(c)
    for i in range(len(r) - 1):
        if r[i] > rmin and c[i] > 0 and c[i + 1] <= 0:
            return r[i] + (r[i + 1] - r[i]) * c[i] / (c[i] - c[i + 1])
    return float("nan")


def figure(ctx, rows):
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
    return ctx.save(f, "fig7")


def fig7(ctx):
    rows = []
    for N in [1024, 4096]:
        runs = ctx.runs(f"correl_N{N}")
        if runs:
            rows.append((N, runs, [first_zero(r["r"], r["C_rhorho"]) for r in runs],
                         [first_zero(r["r"], r["C_perp"]) for r in runs]))
    N, runs, zr, zp = rows[0]
    extra = ""
    if len(rows) > 1:
        extra = f"; N = 4096: {pm(rows[1][2], 3)} and {pm(rows[1][3], 3)} sigma"
    ctx.row("zero crossings of C_rhorho and C_perp (R = 0.4, N = 1024, cells of 5 sigma)", "about 20 and 15 sigma",
            f"{pm(zr, 3)} and {pm(zp, 3)} sigma" + extra, "-", f"{runs[0]['measure']:g} time units",
            "C_rhorho " + ctx.verdict(f"C_rhorho zero crossing, N = {N}", zr, 20, rel=0.1, why=READ_OFF) +
            ", C_perp " + ctx.verdict(f"C_perp zero crossing, N = {N}", zp, 15, rel=0.1, why=READ_OFF) + "; "
            "they scale with the box")
    if ctx.quick:
        box = "the box sets it: a field with its mean removed correlates to zero over the box, a fixed fraction of L"
        ctx.check("C_rhorho zero crossing (sigma)", np.mean(zr), ["correl_N1024"], sanity=box)
        ctx.check("C_perp zero crossing (sigma)", np.mean(zp), ["correl_N1024"], sanity=box)
    paras = ["Zero crossings: " + "; ".join(
        f"N = {N} (L = {rs[0]['L_over_sigma']:.1f} sigma): C_rhorho {pm(a, 3)} sigma ({np.nanmean(a) / rs[0]['L_over_sigma']:.3f} L), "
        f"C_perp {pm(b, 3)} sigma" for N, rs, a, b in rows) +
        ". Every field has its sample mean removed, so the correlation sums to zero over the box and must turn "
        "negative at a fixed fraction of L: the crossings scale with L (FINDINGS §9: 41 and 30 sigma at N = 4096, "
        "the same 0.29 L)."]
    fig = None if ctx.quick else figure(ctx, rows)
    ctx.text("Fig. 7: spatial correlations", paras, fig,
             "Paper (Fig. 7): C_rhorho positive below about 20 sigma, C_perp below about 15 sigma; no energy "
             "correlation.")
