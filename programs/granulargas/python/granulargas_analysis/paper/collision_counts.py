# SPDX-License-Identifier: GPL-3.0-or-later
"""Fig. 2(a): the total number of collisions C(t) counted from a steady
configuration, linear in time at every R < 1; its slope, the rate, measured
over each half of the record, so that a drift would show."""
import numpy as np

from ..stats import mean_err, pm
from .context import plt

FIG2A_R = [0.2, 0.3, 0.4, 0.5]  # the paper's Fig. 2(a), top to bottom 0.5 .. 0.2


def halves(r):
    """The rate over the first and the second half of the record, and the largest distance of C(t) from
    its straight-line fit relative to the count at the end."""
    t, C = np.asarray(r["count_t"]), np.asarray(r["count_C"])
    h = len(t) // 2
    g1 = (C[h] - C[0]) / (t[h] - t[0])
    g2 = (C[-1] - C[h]) / (t[-1] - t[h])
    p = np.polyfit(t, C, 1)
    dev = float(np.max(np.abs(C - np.polyval(p, t))) / C[-1])
    return g1, g2, dev


def figure(ctx, per_R):
    p = plt()
    f, ax = p.subplots(figsize=(6, 4))
    for R, rs in per_R:
        r = rs[0]
        ax.plot(np.asarray(r["count_C"]), np.asarray(r["count_t"]), label=f"R = {R:g}")
    ax.set_xlabel("C, total number of collisions since the steady configuration")
    ax.set_ylabel("t (time units)")
    ax.set_title("Fig. 2(a): time against C, seed 1 (rotate anyway)")
    ax.legend(fontsize=8)
    return ctx.save(f, "fig2a")


def fig2a(ctx):
    per_R = [(R, rs) for R in FIG2A_R
             if (rs := [r for c in ("fig2_anyway", "fig2a") for r in ctx.runs(c, R=R) if r["count_t"]])]
    if not per_R:
        if ctx.quick:  # the quick plan does not run it
            return
        raise RuntimeError("no collision counts in fig2_anyway")
    drift, devs, slopes, by_R = [], [], [], []
    for R, rs in per_R:
        h = [halves(r) for r in rs]
        d = [(g2 - g1) / (0.5 * (g1 + g2)) for g1, g2, _ in h]
        drift += d
        by_R.append((R, d))
        devs += [d for _, _, d in h]
        slopes.append((R, [0.5 * (g1 + g2) for g1, g2, _ in h]))
    order = all(mean_err(a[1])[0] > mean_err(b[1])[0] for a, b in zip(slopes, slopes[1:]))
    r0 = per_R[0][1][0]
    ctx.row("Fig. 2(a): C(t) from a steady configuration linear in t (R = " +
            ", ".join(f"{R:g}" for R, _ in per_R) + "): the rate's change from the first to the second half",
            "linear for all R < 1; the slope rises as R falls", f"relative change {pm(drift, 2)}; C(t) within "
            f"{max(devs) * 100:.2g} % of its line (the largest of {len(devs)} runs); slopes " +
            ", ".join(f"{np.mean(s):.0f}" for _, s in slopes) + " at R = " + ", ".join(f"{R:g}" for R, _ in slopes),
            "0 in a steady state", f"{r0['measure']:g} time units after {r0['relax']:g}",
            ctx.verdict("Fig. 2(a): the rate's relative change between the halves", drift, 0.0, rel=0.0,
                        why="exactly 0 in a steady state") +
            (f" (C(t) straight to {max(devs) * 100:.2g} %, but the rate still drifts by {np.mean(drift) * 100:+.1f} % "
             "between the halves)" if not ctx.verdicts[-1].agrees else "") +
            ("; the slopes fall as R rises, as the paper's curves" if order else "; the slopes are not ordered in R"))
    paras = [f"C(t) is read every time unit from a steady configuration (after a burn-in of {r0['relax']:g} time "
             f"units; the fig2_anyway and fig2a runs, rotating anyway, {len(devs)} runs over R = " +
             ", ".join(f"{R:g}" for R, _ in per_R) + "). Its largest distance from a straight line is "
             f"{max(devs) * 100:.2g} % of the final count, and the rate over the second half differs from the first "
             f"half's by {pm(drift, 2)} (relative; the paper's 'linear' is this difference being zero; per R: " +
             ", ".join(f"{R:g}: {pm(d, 2)}" for R, d in by_R) + ")" + ("" if ctx.verdicts[-1].agrees else
                   ": C(t) is as straight as the paper's lines, but after a burn-in of "
                   f"{r0['relax']:g} time units the rate is still rising slowly, by about "
                   f"{np.mean(drift) * 100:.1f} % over {r0['measure']:g} time units, which the seeds resolve; the "
                   "structure's slow growth (FINDINGS §5) is the likely cause, not shown here") + ". The paper's "
             "Fig. 2(a) plots real time against C, so its lines are steeper for the slower (larger-R) gases; ours "
             "are drawn the same way."]
    fig = None if ctx.quick else figure(ctx, per_R)
    ctx.text("Fig. 2(a): the collision count against time", paras, fig,
             "Paper (Fig. 2(a)): the total number of collisions is linear in time for all R < 1 (R = 0.5, 0.4, 0.3, "
             "0.2), the rate rising as R falls.")
