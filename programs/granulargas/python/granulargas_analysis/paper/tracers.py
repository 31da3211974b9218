# SPDX-License-Identifier: GPL-3.0-or-later
"""Fig. 11: the tracers' spectrum S(f), its slopes at high and low frequency,
and whether the centre of mass's walk can make the paper's f^-4.17."""
import math

import numpy as np

from ..stats import mean_err, periodogram, pm, slope
from .context import N0, plt

BANDS = [(0.01, 0.1), (0.1, 1), (1, 10)]


def com_walk(runs):
    """The spectrum of the centre of mass's displacement (x and y of every run), against the tracers'."""
    dt = runs[0]["interval"]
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
    return dict(f=f, Sc=Sc, fx=fx[0], Px=Px, ratio1=ratio1, fc=fc, rc=rc, D_V=D_V, need=need)


def lab_frame_rows(ctx, runs):
    """The lab-frame slopes with the centre of mass free and subtracted (R = 0.1), and at R = 0.8."""
    pol = {c: ctx.runs("tracers_R0.1", com=c) for c in ["free", "subtract"]}
    lab = {c: ([slope(r["frequency"], r["S"], 0.01, 0.1) for r in rs], [slope(r["frequency"], r["S"], 1, 10) for r in rs])
           for c, rs in pol.items() if rs}
    if "subtract" in lab:
        (lf, hf), (ls, hs) = lab["free"], lab["subtract"]
        d, de = np.mean(lf) - np.mean(ls), math.hypot(mean_err(lf)[1], mean_err(ls)[1])
        ctx.row("tracer S(f) slopes in the lab frame, COM free against COM subtracted (R = 0.1): f in [0.01, 0.1] "
                "and [1, 10]", "-4.17 (low f), -1.97 (high f)", f"free {pm(lf, 3)} and {pm(hf, 3)}; subtracted "
                f"{pm(ls, 3)} and {pm(hs, 3)}", "-2 diffusive (low f), -4 ballistic (high f)", "same length",
                f"the free walk moves the low-f slope by {d:+.3f} +- {de:.2g}; low f with COM subtracted "
                + ctx.verdict("tracer S(f) low-f slope, R = 0.1, COM subtracted", ls, -4.17) + ", COM free " +
                ctx.verdict("tracer S(f) low-f slope, R = 0.1, COM free (lab frame)", lf, -4.17))
    r8 = {c: [[slope(r["frequency"], r["S"], a, b) for r in rs] for a, b in BANDS]
          for c in ["free", "subtract"] if (rs := ctx.runs("tracers_R0.8", com=c))}
    if r8:
        ours8 = "; ".join(f"{c}: " + ", ".join(pm(v, 3) for v in sl) for c, sl in r8.items())
        first = next(iter(r8.values()))
        r8len = ctx.runs("tracers_R0.8")[0]
        sub = r8.get("subtract", first)
        order = ("the same order as at R = 0.1 (f^-4 at high f, flatter below)"
                 if np.mean(first[2]) < np.mean(first[0]) else "not the order seen at R = 0.1")
        ctx.row("tracer S(f) slopes at R = 0.8 (Fig. 11(c)), lab frame: f in [0.01, 0.1], [0.1, 1], [1, 10]",
                "-4.16 (low f) and -1.93 (high f) (Fig. 11(c)'s caption); a shorter low-f region than at R = 0.1 "
                "(text)", ours8, "-2 diffusive (low f), -4 ballistic (high f)", f"{r8len['record']:g} time units = "
                f"{r8len['collisions_per_particle_C_over_N']:.0f} collisions per disk (C/N)",
                "COM subtracted: low f " + ctx.verdict("tracer S(f) low-f slope, R = 0.8, COM subtracted", sub[0],
                                                        -4.16) +
                ", high f " + ctx.verdict("tracer S(f) high-f slope, R = 0.8, COM subtracted", sub[2], -1.93) +
                "; " + order)
    return lab, r8


def delta_row(ctx, lo):
    """The paper's dimensional argument, delta = (3 beta - 1)/(beta + 1) with S(f) ~ f^-(2 + beta) at low f, against
    the exponent of S_v ~ k^-delta (Fig. 9's beta2), which the paper finds near 1.4 against the 5/3 of beta = 2."""
    if "beta2" not in ctx.shared:
        return
    N, b2 = ctx.shared["beta2"]
    beta = [-s - 2 for s in lo]
    delta = [(3 * b - 1) / (b + 1) for b in beta]
    m2, e2, n2 = mean_err(b2)
    ctx.row("delta = (3 beta - 1)/(beta + 1) (Sec. III H) from the tracer's low-f S(f) ~ f^-(2 + beta), R = 0.1, "
            f"against S_v ~ k^-delta (beta2, N = {N})", "beta close to 2, so 5/3; its Fig. 9 gives delta of about "
            "1.4 (the paper leaves the discrepancy open)", f"beta {pm(beta, 3)}, so delta {pm(delta, 3)}; beta2 "
            f"{pm(b2, 3)}", "-", "same runs", "the relation: " +
            ctx.verdict("delta from the tracer's beta against beta2", delta, m2, printed=f"{m2:.3f}", ref_err=e2,
                        rel=0.0, why="the reference is ours (beta2), with its seed error") +
            "; in the paper it fails too (5/3 against 1.4)")


def figure(ctx, w):
    p = plt()
    fg, ax = p.subplots(figsize=(6, 4))
    ax.loglog(w["f"], w["Sc"], label="tracer S_com(f), COM free")
    ax.loglog(w["fx"], w["Px"], label="COM displacement S_X(f)")
    ax.loglog(w["fx"], 2 * w["D_V"] / (2 * math.pi * w["fx"]) ** 4, "k:", label="2 D_V / (2 pi f)^4")
    ax.axvline(w["fc"], color="0.5", ls="--", label="paper's crossover 1/(60 T)")
    ax.set_xlabel("f (per unit time)")
    ax.set_ylabel("S(f) (L^2 x time)")
    ax.legend(fontsize=7)
    ax.set_title("Fig. 11: tracer spectrum, R = 0.1")
    return ctx.save(fg, "fig11")


def paragraphs(runs, w, hi, lo, cpp, lab, r8):
    paras = [f"Within the paper's record length ({runs[0]['record']:g} time units, {cpp:.0f} collisions per disk "
             f"as C/N) the tracer's spectrum is f^-4 at high frequency (slope {pm(hi, 3)}: ballistic flight) and "
             f"flattens towards f^-2 at low frequency ({pm(lo, 3)}): the reverse of the paper's order.",
             f"The centre-of-mass walk is the model's only t^3 source: every kick adds to the mean velocity the mean "
             f"of N uniform increments, so V diffuses with D_V = dV^2/(3 N T) = {w['D_V']:.3g} per unit time, and its "
             f"displacement X has S_X = 2 D_V/(2 pi f)^4. Measured with the centre of mass free, S_X is {w['ratio1']:.2g} "
             f"of the tracer's spectrum at f = 1 and {w['rc']:.2g} at the paper's crossover 1/(60 T); to reach it there "
             f"D_V would have to be {w['need']:.2g} times larger (N = {N0 / w['need']:.2g} disks). So the walk cannot "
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
                     ", ".join(pm([slope(r["frequency"], r["S"], a, b) for r in runs], 3) for a, b in BANDS) +
                     ". Neither R has a steep low-frequency region below a flatter one, the paper's Fig. 11 shape (its caption: -4.17 and -1.97 at R = 0.1, -4.16 and -1.93 at R = 0.8).")
    return paras


def fig11(ctx):
    runs = ctx.runs("tracers_R0.1", com="free")
    if not runs:
        raise RuntimeError("no tracer runs")
    hi = [slope(r["frequency"], r["S_com"], 1, 10) for r in runs]
    lo = [slope(r["frequency"], r["S_com"], 0.01, 0.1) for r in runs]
    w = com_walk(runs)
    cpp = np.mean([r["collisions_per_particle_C_over_N"] for r in runs])
    ctx.row("tracer spectrum S(f) slopes (R = 0.1): f in [1, 10] and [0.01, 0.1] per unit time",
            "-1.97 (high f), -4.17 (low f), crossover at 60 T", f"{pm(hi, 3)} (high), {pm(lo, 3)} (low)",
            "-4 ballistic (high f), -2 diffusive (low f)", f"{runs[0]['record']:g} time units = {cpp:.0f} "
            "collisions per disk (C/N; paper 512)", "high f " +
            ctx.verdict("tracer S(f) high-f slope, R = 0.1", hi, -1.97) + ", low f " +
            ctx.verdict("tracer S(f) low-f slope, R = 0.1", lo, -4.17) + ": the order is the reverse of the paper's")
    ctx.row("centre-of-mass walk S_X / tracer S at the paper's crossover f = 1/(60 T) (COM free)", "- (proposed as "
            "the origin of f^-4.17)", f"{w['rc']:.2g}", f"D_V = dV^2/(3 N T) = {w['D_V']:.3g}: the walk would need D_V "
            f"{w['need']:.2g} times larger", "same runs", "the walk cannot make the paper's f^-4.17")
    lab, r8 = lab_frame_rows(ctx, runs)
    delta_row(ctx, lo)
    if ctx.quick:
        ctx.check("S(f) slope at high f, R = 0.1", np.mean(hi), ["tracers_R0.1"],
                  sanity="-4 for any ballistic flight between collisions")
        ctx.check("S_X / S_com at f = 1", w["ratio1"], ["tracers_R0.1"])
    fig = None if ctx.quick else figure(ctx, w)
    ctx.text("Fig. 11: tracer diffusion", paragraphs(runs, w, hi, lo, cpp, lab, r8), fig,
             "Paper (Fig. 11): S(f) ~ f^-4.17 below and f^-1.97 above a crossover near 60 T, over 512 collisions "
             "per particle.")
