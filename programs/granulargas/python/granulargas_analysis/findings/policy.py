# SPDX-License-Identifier: GPL-3.0-or-later
"""Findings §1, §2: Fig. 4's alpha and Fig. 3's clustering per rotation policy,
with and without the immediate repeats (q1, q1_reference), the default policy
against the paper's rates and Enskog (q2), the first time units after a
random start (transient), and Fig. 4(b)'s alpha against R (fig4b)."""
import numpy as np

from .. import theory
from ..stats import wfit
from .common import N0, PHI, Section, fmt, mean_cpu, paper_fit
from .dissipation import MU_RULE, mu_fit

RANGES = [("full [1/2048, 1/2]", 0, 1), ("low f [1/2048, 1/20] (paper f <= 102)", 0, 0.05),
          ("high f [1/20, 1/2] (paper f >= 102)", 0.05, 1)]
POLICIES = ["anyway", "resample", "skip", "off", "offtc"]


def repeat_lines(s, R):
    """The repeats: rates, their share, their chains, and the later recollisions of a pair."""
    s.say(f"  rate all        {fmt([r['rate_all'] for r in R], 4)} per unit time")
    s.say(f"  rate no repeats {fmt([r['rate_norep'] for r in R], 4)}")
    s.say(f"  repeat fraction {fmt([r['repeat_fraction'] for r in R], 3)}; their share of the "
          f"dissipated energy {fmt([r['repeat_dE_fraction'] for r in R], 2)}")
    ch = np.sum([r["chain_hist"] for r in R], axis=0)
    if ch[1:].sum() > 0:
        s.say(f"  collisions followed by k repeats, k = 0..4: {(ch[:5] / ch.sum()).round(4).tolist()}")
        # A white series in which each place is followed by k copies with the measured
        # probabilities: its spectrum relative to white, and the slope that alone makes.
        pk = ch / ch.sum()
        kk = np.arange(len(pk))
        ff = np.linspace(1 / 2048, 0.5, 4000)
        G = np.array([(pk * np.abs((1 - np.exp(2j * np.pi * x * (kk + 1))) /
                                   (1 - np.exp(2j * np.pi * x))) ** 2).sum() for x in ff]) / (pk * (kk + 1)).sum()
        mh = ff >= 0.05
        s.say(f"  duplication model (white places, each followed by k copies with the measured chain "
              f"probabilities): spectral slope over f in [1/20, 1/2] = "
              f"{-np.polyfit(np.log(ff[mh]), np.log(G[mh]), 1)[0]:.3f}, over the full range "
              f"{-np.polyfit(np.log(ff), np.log(G), 1)[0]:.3f}")
    rc = np.sum([r["recoll_counts"] for r in R], axis=0)
    coll = sum(r["collisions"] for r in R)
    s.say(f"  later same-pair recollisions (both disks' previous collision, dt > 1e-9): "
          f"{rc.sum() / coll:.4f} of all collisions; log10 dt histogram from -16: {rc.astype(int).tolist()}")


def stream_lines(s, R, st):
    """One collision stream (all, or without the repeats): alpha per window, over the
    whole record on three ranges, and the places' clustering."""
    w = [np.mean(r[st + "_alpha_windows"]) for r in R]
    nwin = [len(r[st + "_alpha_windows"]) for r in R]
    sd = np.std(np.concatenate([r[st + "_alpha_windows"] for r in R]), ddof=1)
    s.say(f"  [{st}] alpha, windows of 20480 places (library fit, full range): {fmt(w, 3)}; "
          f"scatter of one window {sd:.3f}; {np.mean(nwin):.0f} windows per run")
    for label, lo, hi in RANGES:
        a = [wfit(r[st + "_long_logf"], r[st + "_long_logP"], r[st + "_long_logP_err"], lo, hi)[0] for r in R]
        s.say(f"  [{st}] alpha over the whole record, {label}: {fmt(a, 3)}")
    places = np.mean([r["collisions"] - (r["repeats"] if st == "norep" else 0) for r in R])
    s.say(f"  [{st}] library alpha over the whole record: {fmt([r[st + '_long_alpha'] for r in R], 3)}"
          f" ({places:.0f} places)")
    d = np.array([r[f"windows_{st}_disp3"] for r in R])
    s.say(f"  [{st}] places' index of dispersion (var/mean of counts, 20480-place windows) on "
          f"7x7, 14x14, 28x28 cells: " + ", ".join(fmt(d[:, g], 3) for g in range(3)))


def mu_lines(s, R):
    for st, lab in [("deall", "all"), ("denorep", "repeats dropped")]:
        rule = []
        for r in R:
            mean = r[st + "_total_dissipated"] / r[st + "_collisions"]
            rule.append(mu_fit(r[st + "_dE"], r[st + "_counts"], r[st + "_collisions"],
                               MU_RULE[0] * mean, MU_RULE[1] * mean)[0])
        s.say(f"  mu, {lab}: library automatic range {fmt([r[st + '_mu'] for r in R], 3)}; the Q6 rule "
              f"{fmt(rule, 3)}")
    s.say("  mu, repeats merged: not measured (no measurement kind merges a repeat into the collision it "
          "repeats; the investigation's own observer did: 0.903 automatic, 0.929 the Q6 rule)")


def q1(s):
    s.say("# Q1: Fig. 4 alpha at R = 0.1 per rotation policy, with and without repeats")
    s.say("campaign policy: N = 1024, phi = 0.16, dV = 0.001, T = 0.002, m = 1, 30 + 200 time units, seeds 1-8")
    for camp, pols in [("policy", POLICIES), ("policy_n4096", ["anyway", "resample", "skip"])]:
        s.say(f"\n## campaign {camp}")
        for p in pols:
            R = s.runs(camp, policy=p)
            if not R:
                continue
            s.say(f"\n{p} ({len(R)} seeds; {mean_cpu(R):.1f} CPU s each):")
            repeat_lines(s, R)
            s.say(f"  T_g {fmt([r['T_g'] for r in R], 4)}, a2 {fmt([r['a2'] for r in R], 3)}")
            for st in ["all", "norep"]:
                stream_lines(s, R, st)
            dd = np.array([r["windows_all_disk3"] for r in R])
            s.say("  disks' own index of dispersion, same grids: " + ", ".join(fmt(dd[:, g], 3) for g in range(3)))
            mu_lines(s, R)


def q1_reference(s):
    s.say("# Q1 reference: the places' clustering statistic without dissipation (R = 1) and at R = 0.8")
    for camp, pol, lab in [("places_ref", "off", "R = 1, undriven, T_g = 7e-4 (campaign places_ref)"),
                           ("policy_r08", "anyway", "R = 0.8, driven (campaign policy_r08)")]:
        R = s.runs(camp, policy=pol)
        if not R:
            continue
        d = np.array([r["windows_all_disp3"] for r in R])
        dd = np.array([r["windows_all_disk3"] for r in R])
        s.say(f"{lab}: rate {fmt([r['rate_all'] for r in R], 4)}; places' index of dispersion (7x7, 14x14, "
              f"28x28): " + ", ".join(fmt(d[:, g], 3) for g in range(3)) + "; disks': "
              + ", ".join(fmt(dd[:, g], 3) for g in range(3))
              + f"; alpha (20480-place windows) {fmt([np.mean(r['all_alpha_windows']) for r in R], 2)}"
              + f"; T_g {fmt([r['T_g'] for r in R], 4)}, Enskog rate at that T_g "
              + f"{fmt([theory.gamma_enskog(N0, PHI, r['T_g']) for r in R], 4)}")


def q2(s):
    s.say("# Q2: the default policy against the paper's own rates; Enskog")
    s.say(f"Enskog-Henderson: omega = n sigma g(sigma) sqrt(2 pi T_g), g = (1 - 7 phi/16)/(1 - phi)^2 = "
          f"{theory.g_henderson(PHI):.5f}, sigma = {theory.sigma_of(N0, PHI):.6f}; gamma = N omega / 2")
    s.say(f"paper: gamma = 2438 at R = 0.1 (text, Fig. 4); its fit gamma0 + gamma1 / R^(2c) gives "
          f"{paper_fit(0.1):.1f} at R = 0.1, {paper_fit(0.5):.1f} at R = 0.5, {paper_fit(0.8):.1f} at R = 0.8")
    s.say(f"Enskog at the paper's Fig. 1 T_g = E_inf (m = 2) = 1.21e-3, R = 0.8: gamma_E = "
          f"{theory.gamma_enskog(N0, PHI, 1.21e-3):.1f}; the paper's fit is "
          f"{paper_fit(0.8) / theory.gamma_enskog(N0, PHI, 1.21e-3):.3f} of it")
    mc = theory.sonine_mc(0.8, samples=1_000_000)
    for camp, R in [("policy", 0.1), ("policy_r08", 0.8)]:
        s.say(f"\n## R = {R} (campaign {camp})")
        for p in POLICIES:
            runs = s.runs(camp, policy=p)
            if runs:
                s.say(policy_rates(runs, p, R, mc))
    s.say(f"(a2 correction of the collision frequency: omega = omega_M (1 + c a2), c = {mc['c_omega']:.4f} "
          f"+- {mc['c_omega_err']:.4f} by Monte Carlo; -1/16 expected)")


def policy_rates(runs, p, R, mc):
    g = [r["rate_all"] for r in runs]
    gn = [r["rate_norep"] for r in runs]
    tg = [r["T_g"] for r in runs]
    ge = [theory.gamma_enskog(N0, PHI, t) for t in tg]
    ge2 = [theory.gamma_enskog(N0, PHI, t) * (1 + mc["c_omega"] * r["a2"]) for t, r in zip(tg, runs)]
    line = (f"{p:9s} gamma {fmt(g, 4)}, without repeats {fmt(gn, 4)}; T_g {fmt(tg, 4)}; "
            f"Enskog {fmt(ge, 4)} (with a2: {fmt(ge2, 4)}); gamma/Enskog {fmt(np.divide(g, ge), 3)}")
    if R == 0.1:
        return line + (f"; gamma/2438 {fmt(np.divide(g, 2438), 3)}, without repeats "
                       f"{fmt(np.divide(gn, 2438), 3)}; gamma/fit(0.1) {fmt(np.divide(g, paper_fit(0.1)), 3)}")
    return line + f"; gamma/fit(0.8) {fmt(np.divide(g, paper_fit(0.8)), 3)}"


def transient(s):
    s.say("# Q2: R = 0.1 from a random start at the paper's Fig. 1 start energy, measured from t = 0")
    s.say("campaign transient: m = 2, init_kT = 1.652e-3 (T_g(0) = 1.652e-3), relax 0, measure 30, seeds 1-8;")
    s.say("and campaign policy (steady: 30 + 200, T_g(0) = 2e-3) for comparison")
    for camp in ["transient", "policy"]:
        for p in ["anyway", "resample", "skip"]:
            R = s.runs(camp, policy=p)
            out = []
            for a, b in [(0, 7), (0, 10), (10, 20), (20, 30)] + ([(30, 230)] if camp == "policy" else []):
                v = [np.mean(np.array(r["rate_v"])[(np.array(r["rate_t"]) > a) & (np.array(r["rate_t"]) <= b)])
                     for r in R]
                out.append(f"t in ({a}, {b}]: {fmt(v, 4)}")
            s.say(f"{camp:9s} {p:8s} rate " + "; ".join(out))
            if camp == "transient":
                for st in ["all", "norep"]:
                    w = [r[st + "_alpha_windows"][0] for r in R if len(r[st + "_alpha_windows"])]
                    s.say(f"          {st:5s} alpha of the first 20480 places: {fmt(w, 3)}")


def fig4b(s):
    s.say("# Fig. 4(b): alpha (20480-place windows, full range) against R, with and without repeats")
    s.say("campaigns fig2 (R = 0.1 .. 0.5, 30 + 100, 4 seeds), mu (R = 0.3, 0.6, 30 + 400, 4 seeds), "
          "policy_r08 (R = 0.8, m = 2, 30 + 200, 4 seeds)")
    rows = [("fig2", R) for R in [0.1, 0.2, 0.3, 0.4, 0.5]] + [("mu_R", R) for R in [0.3, 0.6]] + [("policy_r08", 0.8)]
    for camp, R in rows:
        line = []
        for p in ["anyway", "resample"]:
            runs = s.runs(camp, policy=p, R=R)
            if not runs:
                continue
            a = [np.mean(r["all_alpha_windows"]) for r in runs if len(r["all_alpha_windows"])]
            b = [np.mean(r["norep_alpha_windows"]) for r in runs if len(r["norep_alpha_windows"])]
            line.append(f"{p}: {fmt(a, 3)}" + (f", without repeats {fmt(b, 3)}" if p == "anyway" else ""))
        s.say(f"R = {R} ({camp}): " + "; ".join(line))
