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

WHY = ("the claim is that they are equal: the reference is ours, the paper's system (periodic kicks, dV = 0.001, "
       "T = 0.002, phi = 0.16), with its seed error")
AGAINST = "against the paper's system"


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
        out.append((q, pm(v, 3), ctx.verdict(f"{q}, R = 0.1, {label} {AGAINST}",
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


def variants(ctx, ref, campaign, keys, label, what, paper_side):
    """One row for the runs of a campaign at each key (a dict of view values): every exponent of each against ref."""
    parts = []
    for key in keys:
        rs = ctx.runs(campaign, **key)
        if rs:
            lab = label(**key)
            parts += [(f"{lab}, {q}", v, w) for q, v, w in compare(ctx, lab, exps(rs), ref)]
    if parts:
        ctx.row(what, "the same results (no number)", "; ".join(f"{q} {v}" for q, v, _ in parts), "-",
                f"{ctx.runs(campaign)[0]['measure']:g} time units", "; ".join(f"{q} {w}" for q, _, w in parts))
    return paper_side + ": " + ("; ".join(f"{q} {v}: {w}" for q, v, w in parts) if parts else "no runs") + "."


def poisson_row(ctx, ref, poi):
    parts = compare(ctx, "Poisson kicks", exps(poi), ref)
    b = beta_poisson(ctx)
    if b:
        bp, bq = b
        for q, key in [("beta1", "b1"), ("beta2", "b2")]:
            m, e, _ = mean_err(bq[key])
            parts.append((f"{q} (N = 1024)", pm(bp[key], 3),
                          ctx.verdict(f"{q} (N = 1024), R = 0.1, Poisson kicks {AGAINST}", bp[key], m,
                                      printed=f"{m:.4g}", ref_err=e, rel=0.0, why=WHY)))
            ref[f"{q} (N = 1024)"] = bq[key]
    ctx.row("Discussion: the scaling robust to a non-periodic input (R = 0.1, kicks at Poisson times of mean "
            "spacing T, against every T)", "the same results (no number)",
            "Poisson: " + "; ".join(f"{q} {v}" for q, v, _ in parts) + "; periodic: " +
            "; ".join(f"{q} {pm(v, 3)}" for q, v in ref.items() if q != "rate"), "-",
            f"{poi[0]['measure']:g} time units", "; ".join(f"{q} {w}" for q, _, w in parts))
    return parts


def robust(ctx):
    ref_runs = ctx.runs("policy_anyway")
    poi = ctx.runs("robust_poisson")
    if not ref_runs or not poi:
        if ctx.quick:  # the quick plan does not run it
            return
        raise RuntimeError("no robustness runs")
    ref = exps(ref_runs)
    parts = poisson_row(ctx, dict(ref), poi)
    inputs = variants(ctx, ref, "robust_input", [dict(dV=0.003, T=0.002), dict(dV=0.001, T=0.0005)],
                      lambda dV, T: f"dV = {dV:g}, T = {T:g}", "Discussion: the scaling robust to the input's dV and T "
                      "(R = 0.1; dV = 0.003, and T = 0.0005, against dV = 0.001, T = 0.002)",
                      "Other dV and T (9 and 4 times the input rate)")
    density = variants(ctx, ref, "robust_density", [dict(phi=0.08), dict(phi=0.32)], lambda phi: f"phi = {phi:g}",
                       "Discussion: the scaling independent of the density at low density (R = 0.1, phi = 0.08, 0.32 "
                       "against 0.16)", "Density")
    devs = {}
    for v in ctx.verdicts:
        if v.what.endswith(AGAINST):
            devs.setdefault(v.what.split(", R = 0.1")[0], []).append((abs(v.m / v.ref - 1), v.agrees))
    summary = ("Over the variants (Poisson kicks, the other dV and T, the other densities) the exponents move by up to " +
               ", ".join(f"{max(d for d, _ in x) * 100:.1f} % ({q}; {sum(a for _, a in x)} of {len(x)} agree)"
                         for q, x in devs.items()) + " from the paper's system: the exponents are the same only to "
               "within several per cent, and most of the differences are resolved by the seeds.")
    paras = ["The Discussion says the scaling results do not depend on how the energy is put in (other dV and T, and "
             "a non-periodic input) nor on the density while it is low, and gives no number. Tested here on the "
             "exponents that need no long runs: alpha of the places (20480-place windows, the immediate repeats "
             "counted, as the paper's), its low-frequency part without the repeats, mu under Fig. 10's rule, and, "
             "for the Poisson kicks, the structure-factor exponents at N = 1024; each against the paper's own system "
             f"measured the same way (policy_anyway, {len(ref_runs)} seeds; structure_N1024 at R = 0.1). A verdict "
             "of 'agrees' says the exponent is the same within the seed errors of both.",
             "Poisson kicks (each kick at an exponential waiting time of mean T, the same dV): " +
             "; ".join(f"{q} {v}: {w}" for q, v, w in parts) +
             f". Their collision rate is {pm([r['rate_all'] for r in poi], 4)} against "
             f"{pm([r['rate_all'] for r in ref_runs], 4)}. Fig. 6's section shows that the kick period alone does not "
             "move T_g at fixed dV^2/T.", inputs,
             density + " The structure-factor exponents at another density would need their own elastic baselines at "
             "that density and are not run.", summary]
    ctx.text("The Discussion's robustness claims: the drive and the density", paras)
