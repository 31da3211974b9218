# SPDX-License-Identifier: GPL-3.0-or-later
"""Findings §6 (q6): Fig. 10's mu against run length, and the fixed fit-range
rule that makes it run-length independent."""
import math

import numpy as np

from ..stats import mean_err, power_law, wfit
from .common import Section, fmt  # noqa: F401

MU_RULE = (1e-5, 1.0)  # the rule: fit over dE / <dE> in [1e-5, 1]
# Range variations: each end moved by a decade (upper end down by half a decade only: the
# cutoff Delta is 1.7 <dE> at R = 0.8, so the upper end must stay at or below <dE>).
MU_VARIANTS = [(lo, hi) for lo in (1e-6, 1e-5, 1e-4) for hi in (10 ** -0.5, 1.0) if (lo, hi) != (1e-5, 1.0)]


def de_density(x, c, coll, bins=10):
    """P(dE) and its Poisson error from the counts of logarithmic bins (bins per decade)."""
    x, c = np.asarray(x, float), np.asarray(c, float)
    w = x * (10 ** (0.5 / bins) - 10 ** (-0.5 / bins))  # geometric centre -> bin width
    return c / (coll * w), np.sqrt(c) / (coll * w)


def mu_fit(x, c, coll, lo, hi):
    """The library's weighted power-law fit of P(dE) on lo <= dE <= hi: (mu, error, chi2/dof, n)."""
    P, e = de_density(x, c, coll)
    return wfit(x, P, e, lo, hi)


def mu_auto(x, c, coll, rate, in_rate):
    """The library's automatic range, re-implemented (to check the fit code): from the
    bins with 10 counts or more, the upper end moved to a tenth of the cutoff Delta until
    the bins used stop changing."""
    x, c = np.asarray(x, float), np.asarray(c, float)
    ok = np.where(c >= 10)[0]
    lo, hi = x[ok[0]], x[ok[-1]]
    P, e = de_density(x, c, coll)
    used, mu = None, float("nan")
    for _ in range(21):
        mu, err, chi, n = wfit(x, P, e, lo, hi)
        m = (x >= lo) & (x <= hi)
        amp = power_law(x[m], P[m], e[m])[0]
        delta = ((2 - mu) * in_rate / (rate * amp)) ** (1 / (2 - mu))
        if used == n:
            break
        used = n
        hi = delta / 10
    return mu


def snapshot_rule(s, runs, k, T_run, check):
    """One run length's mu: the library's automatic range, the rule, the rule's range error."""
    auto, rule, var = [], [], []
    for r in runs:
        x, c, coll = r[f"snap{k}_dE"], r[f"snap{k}_counts"], r[f"snap{k}_collisions"]
        mean = r[f"snap{k}_total_dissipated"] / coll
        auto.append(r[f"snap{k}_mu"])
        if k == len(r["snap_t"]) - 1:
            check.append((auto[-1], mu_auto(x, c, coll, coll / T_run, r[f"snap{k}_total_injected"] / T_run)))
        rule.append(mu_fit(x, c, coll, MU_RULE[0] * mean, MU_RULE[1] * mean)[0])
        vs = [mu_fit(x, c, coll, a * mean, b * mean)[0] for a, b in MU_VARIANTS]
        var.append(0.5 * (max(vs + [rule[-1]]) - min(vs + [rule[-1]])))
    m, e, _ = mean_err(rule)
    s.say(f"  [all   ] run {T_run:5g}: automatic mu {fmt(auto, 3)};  rule mu {m:.3f} "
          f"+- {e:.3f} (seeds) +- {np.mean(var):.3f} (range)")


def mu_campaigns(s):
    """(R, policy, runs) of the mu campaigns."""
    out = []
    for camp, R in [("mu_R0.1", 0.1), ("mu_R", 0.3), ("mu_R", 0.6)]:
        for p in ["anyway", "resample"]:
            runs = s.runs(camp, R=R, policy=p)
            if runs:
                out.append((R, p, runs))
    return out


def q6(s):
    s.say("# Q6: Fig. 10's mu against run length; a fixed fit-range rule")
    s.say("campaigns mu_R0.1, mu_R: N = 1024, 30 time units of warm-up, then P(dE) over the first 2 .. 400 time "
          "units; R = 0.1 (8 seeds), 0.3 and 0.6 (4 seeds); policies anyway and resample; m = 1 (mu does not "
          "depend on m)")
    s.say(f"rule: fit P(dE) ~ dE^-mu over dE / <dE> in [{MU_RULE[0]:g}, {MU_RULE[1]:g}], <dE> = total dissipated / "
          f"collisions of the same run (= input rate / collision rate); weighted as the library does. "
          f"Range error: half the spread of mu over the variants (decades) " +
          ", ".join(f"[{math.log10(a):+.1f}, {math.log10(b):+.1f}]" for a, b in MU_VARIANTS))
    check = []
    camps = mu_campaigns(s)
    for R, p, runs in camps:
        s.say(f"\nR = {R}, {p} ({len(runs)} seeds):")
        for k, T_run in enumerate(runs[0]["snap_t"]):
            snapshot_rule(s, runs, k, T_run, check)
    s.say("  (the investigation also fitted the stream with each repeat merged into the collision it repeats; "
          "no measurement kind makes that stream)")
    s.say("\nother fixed ranges (dE / <dE>), seed means, against run length (the rule's value depends on the range, "
          "not on the run length):")
    for R, p, runs in camps:
        for lo, hi in [(1e-6, 0.1), (1e-4, 0.1), (1e-3, 1.0), (1e-2, 1.0)]:
            row = []
            for k, T_run in enumerate(runs[0]["snap_t"]):
                v = [mu_fit(r[f"snap{k}_dE"], r[f"snap{k}_counts"], r[f"snap{k}_collisions"],
                            lo * r[f"snap{k}_total_dissipated"] / r[f"snap{k}_collisions"],
                            hi * r[f"snap{k}_total_dissipated"] / r[f"snap{k}_collisions"])[0] for r in runs]
                row.append(f"{T_run:g}: {np.mean(v):.3f}")
            s.say(f"  R = {R}, {p:8s} [{lo:g}, {hi:g}]: " + ", ".join(row))
    for camp, p, R in [("policy", "anyway", 0.1), ("policy", "resample", 0.1), ("policy_r08", "anyway", 0.8)]:
        runs = s.runs(camp, policy=p)
        s.say(f"library (automatic range) at R = {R}, {p}: cutoff Delta / <dE> = "
              f"{fmt([r['deall_cutoff'] / (r['deall_total_dissipated'] / r['deall_collisions']) for r in runs], 3)}; "
              f"one run's own mu_error {np.mean([r['deall_mu_error'] for r in runs]):.2g}")
    if check:
        s.say(f"\ncheck of the re-implemented automatic rule against the library (last snapshots): max |diff| = "
              f"{max(abs(a - b) for a, b in check):.2g} over {len(check)} runs")
