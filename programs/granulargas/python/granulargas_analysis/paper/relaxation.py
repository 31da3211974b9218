# SPDX-License-Identifier: GPL-3.0-or-later
"""Fig. 1: the relaxation rate b' of E(t) from above and below E_inf, and the
steady energy E_inf."""
import math

import numpy as np

from .. import theory
from ..stats import mean_err, pm
from .context import N0, PAPER, PHI, plt
from .relaxation_rate import row_and_text


def library_rates(ctx, tag):
    """Each run's b' from the library's own fit (the --quick bands use these)."""
    return mean_err([1 / r["fit_tau"][0] for r in ctx.runs(f"fig1_{tag}") if r["fit_tau"] and r["fit_tau"][0]])


def figure(ctx, Em):
    runs_a, runs_b = ctx.runs("fig1_above"), ctx.runs("fig1_below")
    if ctx.quick or not runs_a:
        return None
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
    return ctx.save(f, "fig1")


def fig1(ctx):
    st = ctx.runs("fig1_steady")
    einf = [np.mean(np.array(r["energy"])[np.array(r["time"]) >= r["t_steady"]]) for r in st]
    Em, Ee, n = mean_err(einf)
    L = st[0]["t_total"] - st[0]["t_steady"] if st else 0
    ctx.row("E_inf, steady energy per disk (R = 0.8, m = 2)", "1.21e-3", pm(einf, 5), "-", f"{L:g} time units after "
            f"{st[0]['t_steady']:g}" if st else "-",
            ctx.verdict("E_inf, R = 0.8", einf, PAPER["E_inf"], printed="1.21e-3"))
    if ctx.quick:
        # T_g = 2 E / m: the mass cannot change the velocities (the kicks are velocity increments), so the
        # band is on T_g, which a change of mass leaves alone, not on the energy, which scales with it.
        ctx.check("E_inf as T_g = 2 E_inf / m (R = 0.8)", Em * 2 / st[0]["mass"], ["fig1_steady"])
    I = theory.input_rate_v2(0.001, 0.002, N0)
    K_E = 0.5 * (1 - 0.8 ** 2) * N0 * theory.sigma_of(N0, PHI) * theory.g_henderson(PHI) * math.sqrt(2 * math.pi)
    b_lin, b_ens = 1.5 * I / Em, 1.5 * K_E * math.sqrt(Em)
    b_text = row_and_text(ctx, b_lin, b_ens)
    ba, bb = library_rates(ctx, "above"), library_rates(ctx, "below")
    if ctx.quick:
        ctx.check("b' from E_inf + A (library's fit, mean of runs)", ba[0], ["fig1_above"])
        ctx.check("b' from E_inf - A (library's fit, mean of runs)", bb[0], ["fig1_below"])
    paras = [
        f"Steady energy per disk E_inf = {pm(einf, 5)} (m = 2; E = (m/2) T_g = T_g for the paper's m) against the "
        f"paper's 1.21e-3.",
        f"Kinetic theory puts b' at {b_lin:.3f} (the energy balance dE/dt = I - K E^(3/2) linearised about the "
        f"measured E_inf, I = (2 dV^2/3T)(1 - 1/N) = {I:.4g} per unit time for m = 2) or {b_ens:.3f} (the same with "
        "Enskog's K)."] + ([b_text] if b_text else [])
    ctx.text("Fig. 1: relaxation and the steady energy", paras, figure(ctx, Em),
             "Paper (Fig. 1): E(t) fitted by E_inf + A exp(-b't), E_inf = 1.21e-3, A = 4.42e-4, b' = 0.38.")
