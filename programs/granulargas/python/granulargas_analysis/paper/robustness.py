# SPDX-License-Identifier: GPL-3.0-or-later
"""The Discussion's robustness claims: the scaling results hold for a
non-periodic energy input and at any low density. The exponents of Figs. 4,
9 and 10 at R = 0.1 with kicks at Poisson times (mean spacing T) and at
phi = 0.08 and 0.32, each against the paper's own system (periodic kicks,
phi = 0.16) measured the same way."""
import numpy as np

from ..stats import mean_err, pm
from .places import MU_RULE, low_f, mu_rule
from .structure import FIG89_DROP, exponents, structure

WHY = "the claim is that they are equal: the reference is ours, periodic kicks at phi = 0.16, with its seed error"


def exps(rs):
    """Per run: alpha (20480-place windows, repeats counted), alpha at low f without the repeats, mu (rule)."""
    return {"alpha": [np.mean(r["all_alpha_windows"]) for r in rs if r["all_alpha_windows"]],
            "alpha, low f, no repeats": [low_f(r, "norep") for r in rs],
            "mu": [mu_rule(r, "deall", *MU_RULE) for r in rs]}


def compare(ctx, label, ours, ref):
    """One verdict per exponent: ours (per seed) against the reference runs' mean and standard error."""
    out = []
    for q, v in ours.items():
        m, e, _ = mean_err(ref[q])
        out.append((q, pm(v, 3), ctx.verdict(f"{q}, R = 0.1, {label} against periodic kicks at phi = 0.16",
                                             v, m, printed=f"{m:.4g}", ref_err=e, rel=0.0, why=WHY)))
    return out


def beta_poisson(ctx):
    """beta1, beta2 at N = 1024, R = 0.1 with Poisson kicks and periodic ones, each minus the elastic runs."""
    drop = dict(FIG89_DROP)[1024]
    el = structure(ctx, 1024, "1", 0)
    per = structure(ctx, 1024, "0.1", drop)
    poi = structure(ctx, 1024, "0.1", drop, runs=ctx.runs("robust_structure"))
    if el is None or per is None or poi is None:
        return None
    return exponents(poi, el), exponents(per, el)


def robust(ctx):
    ref_runs = ctx.runs("policy_anyway")
    poi = ctx.runs("robust_poisson")
    if not ref_runs or not poi:
        if ctx.quick:  # the quick plan does not run it
            return
        raise RuntimeError("no robustness runs")
    ref = exps(ref_runs)
    ref["rate"] = [r["rate_all"] for r in ref_runs]
    parts = compare(ctx, "Poisson kicks", exps(poi), ref)
    b = beta_poisson(ctx)
    if b:
        (bp, bq) = b
        for q, key in [("beta1", "b1"), ("beta2", "b2")]:
            m, e, _ = mean_err(bq[key])
            parts.append((f"{q} (N = 1024)", pm(bp[key], 3),
                          ctx.verdict(f"{q}, R = 0.1, N = 1024, Poisson kicks against periodic kicks", bp[key], m,
                                      printed=f"{m:.4g}", ref_err=e, rel=0.0,
                                      why="the claim is that they are equal: the reference is ours, periodic kicks, "
                                          "with its seed error")))
            ref[f"{q} (N = 1024)"] = bq[key]
    ctx.row("Discussion: the scaling robust to a non-periodic input (R = 0.1, kicks at Poisson times of mean "
            "spacing T, against every T)", "the same results (no number)",
            "Poisson: " + "; ".join(f"{q} {v}" for q, v, _ in parts) + "; periodic: " +
            "; ".join(f"{q} {pm(v, 3)}" for q, v in ref.items() if q != "rate"), "-",
            f"{poi[0]['measure']:g} time units", "; ".join(f"{q} {w}" for q, _, w in parts))
    dens = {}
    for phi in (0.08, 0.32):
        rs = ctx.runs("robust_density", phi=phi)
        if rs:
            dens[phi] = (rs, exps(rs))
    dparts = []
    for phi, (rs, ex) in dens.items():
        dparts += [(f"phi = {phi:g}, {q}", v, w) for q, v, w in compare(ctx, f"phi = {phi:g}", ex, ref)]
    if dens:
        ctx.row("Discussion: the scaling independent of the density at low density (R = 0.1, phi = " +
                ", ".join(f"{p:g}" for p in dens) + " against 0.16)", "the same results (no number)",
                "; ".join(f"{q} {v}" for q, v, _ in dparts), "-",
                f"{next(iter(dens.values()))[0][0]['measure']:g} time units",
                "; ".join(f"{q} {w}" for q, _, w in dparts))
    rate_poi = [r["rate_all"] for r in poi]
    paras = ["The Discussion says the scaling results do not depend on how the energy is put in (other dV and T, and "
             "a non-periodic input) nor on the density while it is low, and gives no number. Tested here on the "
             "exponents that need no long runs: alpha of the places (20480-place windows, the immediate repeats "
             "counted, as the paper's), its low-frequency part without the repeats, mu under Fig. 10's rule, and the "
             "structure-factor exponents at N = 1024; each against the paper's own system measured the same way "
             f"(policy_anyway, {len(ref_runs)} seeds; structure_N1024 at R = 0.1). A verdict of 'agrees' says the "
             "exponent is the same within the seed errors of both.",
             "Poisson kicks (each kick at an exponential waiting time of mean T, the same dV): " +
             "; ".join(f"{q} {v}: {w}" for q, v, w in parts) +
             f". Their collision rate is {pm(rate_poi, 4)} against {pm(ref['rate'], 4)}. Fig. 6's section shows that "
             "the kick period alone does not move T_g at fixed dV^2/T; other dV and T at the same R are not run "
             "here for the exponents.",
             "Density: " + ("; ".join(f"{q} {v}: {w}" for q, v, w in dparts) if dparts else "no runs") + ". The structure-factor exponents at "
             "another density would need their own elastic baselines at that density and are not run."]
    ctx.text("The Discussion's robustness claims: the drive and the density", paras)
