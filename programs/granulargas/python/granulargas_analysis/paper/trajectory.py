# SPDX-License-Identifier: GPL-3.0-or-later
"""Fig. 11(a), one marked disk's trajectory, and the crossover of Fig. 11(b):
the paper puts its two regimes apart at f ~ 100, 'about 60 T'; what period
each reading of f gives, and where our tracers' spectrum turns from its
high-frequency slope to its low-frequency one (the local slope at -3, halfway
between ballistic -4 and diffusive -2)."""
import math

import numpy as np

from ..stats import pm
from .context import plt

T_KICK = 0.002
F_PAPER = 100.0


def log_binned(f, S, per_decade=10):
    f, S = np.asarray(f, float), np.asarray(S, float)
    k = np.arange(math.floor(math.log10(f[0]) * per_decade), math.ceil(math.log10(f[-1]) * per_decade) + 1)
    e = 10 ** (k / per_decade)
    lf, lS = [], []
    for a, b in zip(e[:-1], e[1:]):
        m = (f >= a) & (f < b)
        if m.any():
            lf.append(math.exp(np.log(f[m]).mean()))
            lS.append(S[m].mean())
    return np.log10(lf), np.log10(lS)


def crossover(r, level=-3.0, smooth=5):
    """The lowest frequency above which the smoothed local slope of log S against log f stays below level."""
    lf, lS = log_binned(r["frequency"], r["S"])
    s = np.convolve(np.gradient(lS, lf), np.ones(smooth) / smooth, "same")
    ok = np.where(s > level)[0]
    ok = ok[ok < len(s) - smooth]
    return float(10 ** lf[ok[-1] + 1]) if len(ok) else float("nan")


def readings(gamma, cpp_rate):
    """The period, in units of T, that f = 100 means under each reading of the paper's f."""
    return [("cycles per unit time", 1 / F_PAPER),
            ("angular frequency, radians per unit time", 2 * math.pi / F_PAPER),
            ("cycles per record of 512 collisions per disk (C/N)", 512 / cpp_rate / F_PAPER),
            ("cycles per record of 512 collisions per disk (2C/N, each collision counted for both disks)",
             512 / (2 * cpp_rate) / F_PAPER),
            ("Fig. 4's convention t = f_max/(gamma f), f_max = 1024, gamma of R = 0.1", 1024 / (gamma * F_PAPER))]


def figure(ctx, runs8, runs1):
    p = plt()
    f, axs = p.subplots(1, 2, figsize=(10, 4.4))
    for ax, rs in zip(axs, [runs1, runs8]):
        if not rs:
            continue
        r = rs[0]
        x, y = np.asarray(r["traj_x"]), np.asarray(r["traj_y"])
        ax.plot(x - x[0], y - y[0], "-", lw=0.4, color="k")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x - x(0) (units of L, unwrapped)")
        ax.set_ylabel("y - y(0)")
        ax.set_title(f"Fig. 11(a): one disk, R = {r['R']:g}, {r['record']:g} time units")
    return ctx.save(f, "fig11a")


def fig11a(ctx):
    runs = ctx.runs("tracers_R0.1", com="subtract")
    runs8 = ctx.runs("tracers_R0.8", com="subtract")
    if not runs:
        if ctx.quick:  # the quick plan does not run it
            return
        raise RuntimeError("no tracer runs")
    fc = [crossover(r) for r in runs]
    fc8 = [crossover(r) for r in runs8]
    cpp_rate = np.mean([r["collisions_per_particle_C_over_N"] / r["record"] for r in runs])
    gamma = cpp_rate * runs[0]["N"]
    reads = readings(gamma, cpp_rate)
    near = min(reads, key=lambda w: abs(math.log(w[1] / (60 * T_KICK))))
    periods = ", ".join(f"{what}: {t / T_KICK:.3g} T" for what, t in reads)
    ctx.row("Fig. 11(b)'s crossover: 'f ~ 100', 'about 60 T' (R = 0.1)", "f ~ 100 and 60 T (one sentence)",
            f"f = 100 is a period of {periods}; our crossover (local slope -3) f_c = {pm(fc, 3)} per unit time, "
            f"a period of {1 / np.mean(fc) / T_KICK:.3g} T (R = 0.8: {pm(fc8, 3)})", "-", "the tracer runs",
            "the two numbers are inconsistent under every reading of f tried (none gives 60 T); ours is neither")
    paras = [f"Fig. 11(a): one marked disk (disk 0) over the tracer record ({runs[0]['record']:g} time units at R = 0.1, " +
             (f"{runs8[0]['record']:g} at R = 0.8" if runs8 else "no R = 0.8 run here") + "), unwrapped, the centre of mass held at rest. The paper's "
             "figure is 'a typical one' and gives no number, so there is no verdict. At R = 0.1 the disk moves in long, "
             "smooth, curving excursions (it moves with its neighbours: the long-ranged velocity correlation of "
             "Fig. 7); at R = 0.8 the path is a rougher walk of shorter steps.",
             "The paper separates its two regimes at f ~ 100 and calls that about 60 T. 60 T is 0.12 time units, a "
             f"frequency of {1 / (60 * T_KICK):.3g} per unit time; f = 100 gives a period of " + periods +
             f" (gamma = {gamma:.0f} and {cpp_rate:.2f} collisions per disk per unit time, C/N, from our runs). No "
             "reading makes f ~ 100 and 60 T the same time; the nearest is " + near[0] + f" ({near[1] / T_KICK:.3g} T). Our spectrum turns from its f^-4 to its flatter low-frequency "
             f"part (local slope -3) at f_c = {pm(fc, 3)} per unit time (R = 0.1), a period of "
             f"{1 / np.mean(fc) / T_KICK:.3g} T, and at {pm(fc8, 3)} at R = 0.8: far below either of the paper's "
             "numbers, so neither reading of the paper's crossover is ours."]
    fig = None if ctx.quick else figure(ctx, runs8, runs)
    ctx.text("Fig. 11(a) and the crossover of Fig. 11(b)", paras, fig,
             "Paper (Fig. 11(a), Sec. III H): a typical trajectory of a marked disk, N = 1024, R = 0.1; in S(f) two "
             "regimes 'separated by f ~ 100 which corresponds to a time period of about 60 T'.")
