#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Analyses of the campaigns (campaigns.py) behind FINDINGS.md.

    /usr/bin/python3 analyse.py [SECTION ...]

prints each section's numbers and writes them to results/SECTION.txt.
Every error is the standard error of the mean over independent runs
(seeds) unless a line says otherwise. Fits of power laws follow the
library's rule (weighted least squares of log y on log x, weights from the
given errors, error scaled by sqrt(chi^2/dof) when that exceeds 1).
"""
import glob
import io
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "programs", "granulargas", "share"))
import granulargas_paper_theory as theory  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PAPER = {"gamma_text_R0.1": 2438.0, "fit": (505.045, 130.064, 0.635), "alpha": 0.49, "mu": 0.91,
         "E_inf": 1.21e-3, "A": 4.42e-4, "b": 0.38, "lambda": 0.65, "c0": 4.97e-3,
         "beta1": 1.39, "beta2": 1.40, "s0": 0.55, "s1": 1.35e-6}
OUT = io.StringIO()


def say(*a):
    s = " ".join(str(x) for x in a)
    print(s)
    OUT.write(s + "\n")


def load(campaign, pattern="*"):
    runs = []
    for f in sorted(glob.glob(os.path.join(HERE, "runs", campaign, pattern + ".json"))):
        with open(f) as fh:
            d = json.load(fh)
        d["_name"] = os.path.basename(f)[:-5]
        runs.append(d)
    return runs


def manifest_wall(campaign, cpu=False):
    """Wall (or, where recorded, CPU) seconds per job name from the manifest."""
    w = {}
    path = os.path.join(HERE, "runs", campaign, "manifest.tsv")
    if os.path.exists(path):
        for line in open(path):
            f = line.rstrip("\n").split("\t")
            if cpu and len(f) < 4:
                continue
            w[f[0]] = float(f[3] if cpu else f[1])
    return w


def mean_err(v):
    v = np.asarray([x for x in v if x is not None and np.isfinite(x)], float)
    if len(v) == 0:
        return float("nan"), float("nan"), 0
    if len(v) == 1:
        return v[0], float("nan"), 1
    return v.mean(), v.std(ddof=1) / math.sqrt(len(v)), len(v)


def fmt(v, digits=3):
    m, e, n = mean_err(v)
    return f"{m:.{digits}g} +- {e:.2g} ({n})"


def paper_fit(R):
    g0, g1, c = PAPER["fit"]
    return g0 + g1 / (R * R) ** c


def wfit(x, y, e, lo=-np.inf, hi=np.inf):
    """Weighted power-law fit y ~ x^-a on lo <= x <= hi, y > 0: (a, error, chi2/dof, n)."""
    x, y, e = (np.asarray(v, float) for v in (x, y, e))
    m = (x >= lo) & (x <= hi) & (y > 0) & (e > 0) & np.isfinite(y)
    if m.sum() < 3:
        return float("nan"), float("nan"), float("nan"), int(m.sum())
    lx, ly, w = np.log(x[m]), np.log(y[m]), (y[m] / e[m]) ** 2
    A = np.vstack([np.ones_like(lx), lx]).T
    cov = np.linalg.inv(A.T @ (A * w[:, None]))
    p = cov @ (A.T @ (w * ly))
    chi2 = float(((ly - A @ p) ** 2 * w).sum() / (m.sum() - 2))
    return -p[1], math.sqrt(cov[1, 1] * max(1.0, chi2)), chi2, int(m.sum())


# ----------------------------------------------------------------------------
def section_q1():
    say("# Q1: Fig. 4 alpha at R = 0.1 per rotation policy, with and without repeats")
    say("campaign policy: N = 1024, phi = 0.16, dV = 0.001, T = 0.002, m = 1, 30 + 200 time units, seeds 1-8")
    ranges = [("full [1/2048, 1/2]", 0, 1), ("low f [1/2048, 1/20] (paper f <= 102)", 0, 0.05),
              ("high f [1/20, 1/2] (paper f >= 102)", 0.05, 1)]
    for camp, pols in [("policy", ["anyway", "resample", "skip", "off", "offtc"]),
                       ("policy_n4096", ["anyway", "resample", "skip"])]:
        say(f"\n## campaign {camp}")
        for p in pols:
            R = load(camp, p + "_s*")
            if not R:
                continue
            say(f"\n{p} ({len(R)} seeds; {np.mean([r['wall'] for r in R]):.1f} s wall each):")
            say(f"  rate all        {fmt([r['rate_all'] for r in R], 4)} per unit time")
            say(f"  rate no repeats {fmt([r['rate_norep'] for r in R], 4)}")
            say(f"  repeat fraction {fmt([r['repeat_fraction'] for r in R], 3)}; their share of the "
                f"dissipated energy {fmt([r['repeat_dE_fraction'] for r in R], 2)}")
            ch = np.sum([r["chain_hist"] for r in R], axis=0)
            if ch[1:].sum() > 0:
                say(f"  collisions followed by k repeats, k = 0..4: {(ch[:5] / ch.sum()).round(4).tolist()}")
            if ch[1:].sum() > 0:
                # A white series in which each place is followed by k copies with the measured
                # probabilities: its spectrum relative to white, and the slope that alone makes.
                pk = ch / ch.sum()
                kk = np.arange(len(pk))
                ff = np.linspace(1 / 2048, 0.5, 4000)
                G = np.array([(pk * np.abs((1 - np.exp(2j * np.pi * x * (kk + 1))) /
                                           (1 - np.exp(2j * np.pi * x))) ** 2).sum() for x in ff]) / (pk * (kk + 1)).sum()
                mh = ff >= 0.05
                say(f"  duplication model (white places, each followed by k copies with the measured chain "
                    f"probabilities): spectral slope over f in [1/20, 1/2] = {-np.polyfit(np.log(ff[mh]), np.log(G[mh]), 1)[0]:.3f}"
                    f", over the full range {-np.polyfit(np.log(ff), np.log(G), 1)[0]:.3f}")
            rc = np.sum([r["recoll_log10dt_hist_from_-16"] for r in R], axis=0)
            coll = sum(r["collisions"] for r in R)
            say(f"  later same-pair recollisions (both disks' previous collision, dt > 1e-9): "
                f"{rc.sum() / coll:.4f} of all collisions; log10 dt histogram from -16: {rc.astype(int).tolist()}")
            say(f"  T_g {fmt([r['T_g'] for r in R], 4)}, a2 {fmt([r['a2'] for r in R], 3)}")
            for st in ["all", "norep"]:
                w = [np.mean(r[st + "_alpha_windows"]) for r in R]
                nwin = [len(r[st + "_alpha_windows"]) for r in R]
                sd = np.std(np.concatenate([r[st + "_alpha_windows"] for r in R]), ddof=1)
                say(f"  [{st}] alpha, windows of 20480 places (library fit, full range): {fmt(w, 3)}; "
                    f"scatter of one window {sd:.3f}; {np.mean(nwin):.0f} windows per run")
                for label, lo, hi in ranges:
                    a = [wfit(r[st + "_long_logf"], r[st + "_long_logP"], r[st + "_long_logP_err"], lo, hi)[0]
                         for r in R]
                    say(f"  [{st}] alpha over the whole record, {label}: {fmt(a, 3)}")
                say(f"  [{st}] library alpha over the whole record: {fmt([r[st + '_long_alpha'] for r in R], 3)}"
                    f" ({np.mean([r[st + '_long_places'] for r in R]):.0f} places)")
                d = np.array([r[st + "_disp"] for r in R])
                say(f"  [{st}] places' index of dispersion (var/mean of counts, 20480-place windows) on "
                    f"7x7, 14x14, 28x28 cells: " +
                    ", ".join(fmt(d[:, g], 3) for g in range(3)))
            dd = np.array([r["all_disk_disp"] for r in R])
            say("  disks' own index of dispersion, same grids: " + ", ".join(fmt(dd[:, g], 3) for g in range(3)))
            for st, lab in [("deall", "all"), ("denorep", "repeats dropped"), ("demerged", "repeats merged")]:
                rule = []
                for r in R:
                    mean = r[st + "_total_dissipated"] / r[st + "_collisions"]
                    rule.append(_mu_fit(r[st + "_dE"], r[st + "_counts"], r[st + "_collisions"],
                                        MU_RULE[0] * mean, MU_RULE[1] * mean)[0])
                say(f"  mu, {lab}: library automatic range {fmt([r[st + '_mu'] for r in R], 3)}; the Q6 rule "
                    f"{fmt(rule, 3)}")


def section_q1_reference():
    say("# Q1 reference: the places' clustering statistic without dissipation (R = 1) and at R = 0.8")
    for camp, pat, lab in [("places_ref", "R1_s*", "R = 1, undriven, T_g = 7e-4 (campaign places_ref)"),
                           ("policy_r08", "anyway_s*", "R = 0.8, driven (campaign policy_r08)")]:
        R = load(camp, pat)
        if not R:
            continue
        d = np.array([r["all_disp"] for r in R])
        dd = np.array([r["all_disk_disp"] for r in R])
        say(f"{lab}: rate {fmt([r['rate_all'] for r in R], 4)}; places' index of dispersion (7x7, 14x14, 28x28): "
            + ", ".join(fmt(d[:, g], 3) for g in range(3)) + "; disks': " + ", ".join(fmt(dd[:, g], 3) for g in range(3))
            + f"; alpha (20480-place windows) {fmt([np.mean(r['all_alpha_windows']) for r in R], 2)}"
            + f"; T_g {fmt([r['T_g'] for r in R], 4)}, Enskog rate at that T_g "
            + f"{fmt([theory.gamma_enskog(1024, 0.16, r['T_g']) for r in R], 4)}")


def section_q2():
    say("# Q2: the default policy against the paper's own rates; Enskog")
    N, phi = 1024, 0.16
    say(f"Enskog-Henderson: omega = n sigma g(sigma) sqrt(2 pi T_g), g = (1 - 7 phi/16)/(1 - phi)^2 = "
        f"{theory.g_henderson(phi):.5f}, sigma = {theory.sigma_of(N, phi):.6f}; gamma = N omega / 2")
    say(f"paper: gamma = 2438 at R = 0.1 (text, Fig. 4); its fit gamma0 + gamma1 / R^(2c) gives "
        f"{paper_fit(0.1):.1f} at R = 0.1, {paper_fit(0.5):.1f} at R = 0.5, {paper_fit(0.8):.1f} at R = 0.8")
    say(f"Enskog at the paper's Fig. 1 T_g = E_inf (m = 2) = 1.21e-3, R = 0.8: gamma_E = "
        f"{theory.gamma_enskog(N, phi, 1.21e-3):.1f}; the paper's fit is "
        f"{paper_fit(0.8) / theory.gamma_enskog(N, phi, 1.21e-3):.3f} of it")
    mc = theory.sonine_mc(0.8, samples=1_000_000)
    for camp, R in [("policy", 0.1), ("policy_r08", 0.8)]:
        say(f"\n## R = {R} (campaign {camp})")
        for p in ["anyway", "resample", "skip", "off", "offtc"]:
            runs = load(camp, p + "_s*")
            if not runs:
                continue
            g = [r["rate_all"] for r in runs]
            gn = [r["rate_norep"] for r in runs]
            tg = [r["T_g"] for r in runs]
            a2 = [r["a2"] for r in runs]
            ge = [theory.gamma_enskog(N, phi, t) for t in tg]
            ge2 = [theory.gamma_enskog(N, phi, t) * (1 + mc["c_omega"] * a) for t, a in zip(tg, a2)]
            line = (f"{p:9s} gamma {fmt(g, 4)}, without repeats {fmt(gn, 4)}; T_g {fmt(tg, 4)}; "
                    f"Enskog {fmt(ge, 4)} (with a2: {fmt(ge2, 4)}); gamma/Enskog {fmt(np.divide(g, ge), 3)}")
            if R == 0.1:
                line += (f"; gamma/2438 {fmt(np.divide(g, 2438), 3)}, without repeats "
                         f"{fmt(np.divide(gn, 2438), 3)}; gamma/fit(0.1) {fmt(np.divide(g, paper_fit(0.1)), 3)}")
            else:
                line += f"; gamma/fit(0.8) {fmt(np.divide(g, paper_fit(0.8)), 3)}"
            say(line)
    say(f"(a2 correction of the collision frequency: omega = omega_M (1 + c a2), c = {mc['c_omega']:.4f} "
        f"+- {mc['c_omega_err']:.4f} by Monte Carlo; -1/16 expected)")


def section_fig2():
    say("# Fig. 2: collision rate against R = 0.1 .. 0.5 per policy; eq. (8) refitted")
    say("campaign fig2: N = 1024, 30 + 100 time units, seeds 1-4; fit by scipy-free Gauss-Newton "
        "(weighted by the seed errors), errors from the fit covariance and from the fits of the 4 seeds")
    Rs = [0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5]

    def fit(eps, g, e):
        # gamma = g0 + g1 / (1 - eps)^c, weighted Gauss-Newton from the paper's values.
        p = np.array(PAPER["fit"], float)
        x = 1 - np.asarray(eps)
        for _ in range(200):
            f = p[0] + p[1] * x ** -p[2]
            J = np.vstack([np.ones_like(x), x ** -p[2], -p[1] * x ** -p[2] * np.log(x)]).T
            w = 1 / np.asarray(e) ** 2
            H = J.T @ (J * w[:, None])
            step = np.linalg.solve(H, J.T @ (w * (np.asarray(g) - f)))
            p = p + step
            if np.max(np.abs(step / p)) < 1e-12:
                break
        f = p[0] + p[1] * x ** -p[2]
        chi2 = float((((np.asarray(g) - f) / np.asarray(e)) ** 2).sum() / (len(x) - 3))
        cov = np.linalg.inv(H)
        return p, np.sqrt(np.diag(cov)), chi2

    for p in ["anyway", "resample", "skip"]:
        for key, lab in [("rate_all", "all collisions"), ("rate_norep", "repeats left out")]:
            if p != "anyway" and key == "rate_norep":
                continue
            g, e, per_seed = [], [], []
            for R in Rs:
                runs = load("fig2", f"{p}_R{R}_s*")
                m, er, _ = mean_err([r[key] for r in runs])
                g.append(m)
                e.append(er)
                per_seed.append([r[key] for r in runs])
            eps = [1 - R * R for R in Rs]
            par, perr, chi2 = fit(eps, g, e)
            seeds = np.array(per_seed).T
            fits = []
            for srow in seeds:
                try:
                    fits.append(fit(eps, srow, e)[0])
                except np.linalg.LinAlgError:
                    pass
            fits = np.array(fits)
            say(f"\n{p}, {lab}:")
            say("  R:      " + " ".join(f"{R:7.2f}" for R in Rs))
            say("  gamma:  " + " ".join(f"{x:7.0f}" for x in g))
            say("  +-:     " + " ".join(f"{x:7.0f}" for x in e))
            say("  paper:  " + " ".join(f"{paper_fit(R):7.0f}" for R in Rs))
            say(f"  fit: gamma0 = {par[0]:.1f} +- {perr[0]:.1f}, gamma1 = {par[1]:.1f} +- {perr[1]:.1f}, "
                f"c = {par[2]:.3f} +- {perr[2]:.3f}, chi2/dof = {chi2:.2f} "
                f"(paper 505.045, 130.064, 0.635); the 4 seeds' own fits: c = "
                + ", ".join(f"{x:.3f}" for x in fits[:, 2]))
            say(f"  T_g per R: " + " ".join(
                f"{mean_err([r['T_g'] for r in load('fig2', f'{p}_R{R}_s*')])[0]:.3g}" for R in Rs))
    w = manifest_wall("fig2")
    say(f"\nwall per run (2 jobs at once): mean {np.mean(list(w.values())):.1f} s")


def section_transient():
    say("# Q2: R = 0.1 from a random start at the paper's Fig. 1 start energy, measured from t = 0")
    say("campaign transient: m = 2, init_kT = 1.652e-3 (T_g(0) = 1.652e-3), relax 0, measure 30, seeds 1-8;")
    say("and campaign policy (steady: 30 + 200, T_g(0) = 2e-3) for comparison")
    for camp in ["transient", "policy"]:
        for p in ["anyway", "resample", "skip"]:
            R = load(camp, p + "_s*")
            out = []
            for a, b in [(0, 7), (0, 10), (10, 20), (20, 30)] + ([(30, 230)] if camp == "policy" else []):
                v = [np.mean(np.array(r["rate_v"])[(np.array(r["rate_t"]) > a) & (np.array(r["rate_t"]) <= b)])
                     for r in R]
                out.append(f"t in ({a}, {b}]: {fmt(v, 4)}")
            say(f"{camp:9s} {p:8s} rate " + "; ".join(out))
            if camp == "transient":
                for st in ["all", "norep"]:
                    w = [r[st + "_alpha_windows"][0] for r in R if r[st + "_alpha_windows"]]
                    say(f"          {st:5s} alpha of the first 20480 places: {fmt(w, 3)}")


def _exp_fit(t, E, lo, hi, sigma=None, e_inf=None):
    from scipy.optimize import curve_fit
    m = (t >= lo) & (t <= hi)
    tt = t[m] - lo
    if sigma is not None:
        sigma = np.maximum(sigma, 1e-6)  # E(0) is exact: no infinite weight
    if e_inf is None:
        p, c = curve_fit(lambda x, Ei, a, b: Ei + a * np.exp(-b * x), tt, E[m],
                         p0=[1.2e-3, E[m][0] - 1.2e-3, 0.5],
                         sigma=None if sigma is None else sigma[m], maxfev=20000)
        return p
    p, c = curve_fit(lambda x, a, b: e_inf + a * np.exp(-b * x), tt, E[m], p0=[E[m][0] - e_inf, 0.5],
                     sigma=None if sigma is None else sigma[m], maxfev=20000)
    return [e_inf, p[0], p[1]]


def _ode(E0, K, I, t):
    from scipy.integrate import solve_ivp
    s = solve_ivp(lambda _, e: I - K * np.abs(e) ** 1.5, (0, t[-1]), [E0], t_eval=t, rtol=1e-10, atol=1e-14)
    return s.y[0]


def section_q7():
    say("# Q7: Fig. 1 relaxation rate b' (R = 0.8, N = 1024, m = 2, E = T_g)")
    say("campaign relax: random start with E0 = init_kT, 40 time units, E every 0.05; 32 seeds at the paper's "
        "E0 = E_inf + A = 1.652e-3, 16 seeds at 0.8e-3, 1.3e-3, 3e-3, 6e-3")
    st = load("steady")
    e_inf = mean_err([np.mean(np.array(r["energy"])[np.array(r["time"]) >= 40]) for r in st]) if st else None
    I = theory.input_rate_v2(0.001, 0.002, 1024)  # = dE/dt per particle for m = 2
    N, phi, R = 1024, 0.16, 0.8
    K_E = 0.5 * (1 - R * R) * N * theory.sigma_of(N, phi) * theory.g_henderson(phi) * math.sqrt(2 * math.pi)
    if e_inf:
        say(f"steady E_inf (campaign steady, 8 x 2000 time units): {e_inf[0]:.5g} +- {e_inf[1]:.2g} (paper 1.21e-3)")
        Einf = e_inf[0]
    else:
        Einf = 1.2053e-3
    t_E = theory.tg_enskog(0.001, 0.002, R)
    say(f"input rate dE/dt per particle (m = 2) = (2 dV^2 / 3T)(1 - 1/N) = {I:.5g}")
    say(f"kinetic theory, linearised: b' = (3/2) I / E_inf = {1.5 * I / Einf:.4f} (measured E_inf), "
        f"{1.5 * I / 1.21e-3:.4f} (paper's E_inf)")
    say(f"Enskog version: dE/dt = I - K_E E^(3/2), K_E = (1/2)(1 - R^2) n sigma g sqrt(2 pi) = {K_E:.4f}; "
        f"b' = (3/2) K_E E^(1/2) = {1.5 * K_E * math.sqrt(Einf):.4f} at the measured E_inf, "
        f"{1.5 * K_E * math.sqrt(t_E):.4f} at Enskog's own E_inf = {t_E:.5g}")
    windows = [(0, 5), (0, 10), (0, 20), (0, 40), (1, 20), (2, 20)]
    for tag, E0 in [("0.001652", 1.652e-3), ("0.000768", 0.768e-3), ("0.0008", 0.8e-3), ("0.0013", 1.3e-3), ("0.003", 3e-3),
                    ("0.006", 6e-3)]:
        runs = load("relax", f"E{tag}_s*")
        if not runs:
            continue
        t = np.array(runs[0]["time"])
        Es = np.array([r["energy"] for r in runs])
        Em, Ee = Es.mean(0), Es.std(0, ddof=1) / math.sqrt(len(runs))
        say(f"\nE0 = {E0:g} ({len(runs)} seeds; A = E0 - E_inf = {E0 - Einf:+.3g}):")
        say("  seed-mean E(t) x 1e3 at t = 0, 0.5, 1, 2, 5, 10, 20, 30, 40: " + ", ".join(
            f"{Em[np.argmin(abs(t - x))] * 1e3:.4f}" for x in [0, 0.5, 1, 2, 5, 10, 20, 30, 40]))
        lib = np.array([r["fit_tau"] for r in runs], float)
        fw = runs[0]["fit_windows"]
        say("  library fit (per seed) b' = 1/tau, window [0, t_fit]: " + "; ".join(
            f"t_fit {w:g}: {fmt(1 / lib[:, k], 3)}" for k, w in enumerate(fw) if w >= 5))
        K_meas = I / Einf ** 1.5
        ode_m = _ode(E0, K_meas, I, t)
        ode_e = _ode(E0, K_E, I, t)
        for lo, hi in windows:
            try:
                pm = _exp_fit(t, Em, lo, hi, Ee)
                pf = _exp_fit(t, Em, lo, hi, Ee, e_inf=1.21e-3)
                po = _exp_fit(t, ode_m, lo, hi)
                pe = _exp_fit(t, ode_e, lo, hi)
                per = []
                for e in Es:
                    try:
                        per.append(_exp_fit(t, e, lo, hi)[2])
                    except RuntimeError:
                        pass
                say(f"  window [{lo}, {hi}]: seed-mean curve b' = {pm[2]:.3f} (E_inf {pm[0]:.4g}, A {pm[1]:.3g}); "
                    f"per seed {fmt(per, 3)}; E_inf held at 1.21e-3: b' = {pf[2]:.3f}; mean-field ODE "
                    f"(K from the measured steady state) {po[2]:.3f}; Enskog ODE {pe[2]:.3f}")
            except RuntimeError as ex:
                say(f"  window [{lo}, {hi}]: fit failed ({ex})")
    w = manifest_wall("relax")
    say(f"\nwall per 40-time-unit run: {np.mean(list(w.values())):.2f} s (2 jobs at once)")


def _acf_tau(x, dt):
    """Integrated autocorrelation time (Sokal's window: the sum stops at the first
    lag M with M >= 5 tau(M)), in time units; and the normalised ACF."""
    x = np.asarray(x, float) - np.mean(x)
    n = len(x)
    f = np.fft.rfft(x, 2 * n)
    acf = np.fft.irfft(f * np.conj(f))[:n] / np.arange(n, 0, -1)
    acf /= acf[0]
    tau = 0.5
    for M in range(1, n // 2):
        tau += acf[M]
        if M >= 5 * tau:
            break
    return tau * dt, acf


def section_q8():
    say("# Q8: errors of the steady energy of the Fig. 1 system (R = 0.8, N = 1024, m = 2)")
    say("campaign steady: 8 seeds, E every 0.05 for 2000 time units after 40")
    runs = load("steady")
    dt = 0.05
    series = [np.array(r["energy"])[np.array(r["time"]) >= 40] for r in runs]
    means = np.array([s.mean() for s in series])
    say(f"seed means x 1e3: {', '.join(f'{m * 1e3:.5f}' for m in means)}")
    say(f"grand mean {means.mean():.6g} +- {means.std(ddof=1) / math.sqrt(len(means)):.2g} (seeds); "
        f"spread of one 2000-unit run (sd of the seed means): {means.std(ddof=1):.3g}")
    taus = []
    for s in series:
        tau, acf = _acf_tau(s, dt)
        taus.append(tau)
    say(f"integrated autocorrelation time of E: {fmt(taus, 3)} time units; the ACF of seed 1 at lags 1, 2, 5, "
        f"10, 20 time units: " + ", ".join(f"{_acf_tau(series[0], dt)[1][int(L / dt)]:.3f}" for L in [1, 2, 5, 10, 20]))
    sd1 = np.mean([s.std(ddof=1) for s in series])
    say(f"sd of E per sample {sd1:.3g} ({sd1 / means.mean() * 100:.2f} %); expected error of a run of length "
        f"T_run: sd sqrt(2 tau / T_run) = {sd1 * math.sqrt(2 * np.mean(taus) / 2000):.3g} for 2000 units")
    say("block errors of one run (mean over the 8 seeds of each run's own block error) against block length:")
    for blen in [0.05, 0.5, 1, 2, 5, 10, 20, 50, 100, 250]:
        k = int(round(blen / dt))
        errs = []
        for s in series:
            nb = len(s) // k
            bm = s[: nb * k].reshape(nb, k).mean(1)
            errs.append(bm.std(ddof=1) / math.sqrt(nb))
        say(f"  block {blen:7.2f} time units ({len(series[0]) // k:6d} blocks): {np.mean(errs):.3g} "
            f"(ratio to the seed spread {np.mean(errs) / means.std(ddof=1):.2f})")
    lib = np.array([r["steady_mean_error"] for r in runs])
    say("the library's mean_error (GG_MEASURE_ENERGY, `blocks` blocks over the 2000 units), mean over seeds: " +
        ", ".join(f"blocks {int(b)}: {lib[:, i].mean():.3g}" for i, b in enumerate(runs[0]["steady_blocks"])))
    for T_run in [50, 200]:
        k = 16 * (int(T_run / dt) // 16)
        sub = np.concatenate([s[: (len(s) // k) * k].reshape(-1, k) for s in series])
        sub_means = sub.mean(1)
        b16 = []
        for row in sub:
            bm = row.reshape(16, -1).mean(1)
            b16.append(bm.std(ddof=1) / 4)
        say(f"runs of {T_run} time units ({len(sub)} pieces of the 8 runs): sd of their means {sub_means.std(ddof=1):.3g}; "
            f"their own 16-block error {np.mean(b16):.3g} (blocks of {T_run / 16:g}): ratio "
            f"{np.mean(b16) / sub_means.std(ddof=1):.2f}")
    w = manifest_wall("steady")
    say(f"wall per 2040-unit run: {np.mean(list(w.values())):.1f} s")
    for camp, p, R in [("policy", "anyway", 0.1), ("policy", "resample", 0.1), ("policy_r08", "anyway", 0.8)]:
        runs = load(camp, p + "_s*")
        taus = []
        for r in runs:
            t, v = np.array(r["rate_t"]), np.array(r["rate_v"])
            taus.append(_acf_tau(v[t > 30], t[1] - t[0])[0])
        say(f"collision rate at R = {R} ({camp}, {p}; 1-unit samples over 200 units, {len(runs)} seeds): "
            f"tau_int = {fmt(taus, 2)} time units")


def _de_density(x, c, coll, bins=10):
    x, c = np.asarray(x, float), np.asarray(c, float)
    w = x * (10 ** (0.5 / bins) - 10 ** (-0.5 / bins))  # geometric centre -> bin width
    return c / (coll * w), np.sqrt(c) / (coll * w)


def _mu_fit(x, c, coll, lo, hi):
    P, e = _de_density(x, c, coll)
    return wfit(x, P, e, lo, hi)


def _mu_auto(x, c, coll, rate, in_rate):
    """The library's automatic rule, re-implemented (to check the fit code)."""
    x, c = np.asarray(x, float), np.asarray(c, float)
    ok = np.where(c >= 10)[0]
    lo, hi = x[ok[0]], x[ok[-1]]
    P, e = _de_density(x, c, coll)
    used = None
    for _ in range(21):
        mu, err, chi, n = wfit(x, P, e, lo, hi)
        m = (x >= lo) & (x <= hi) & (P > 0)
        lx, ly, ww = np.log(x[m]), np.log(P[m]), (P[m] / e[m]) ** 2
        A = np.vstack([np.ones_like(lx), lx]).T
        p = np.linalg.solve(A.T @ (A * ww[:, None]), A.T @ (ww * ly))
        amp = math.exp(p[0])
        delta = ((2 - mu) * in_rate / (rate * amp)) ** (1 / (2 - mu))
        if used == n:
            break
        used = n
        hi = delta / 10
    return mu


MU_RULE = (1e-5, 1.0)  # the proposed rule: dE / <dE> in [1e-5, 1]
# Range variations: each end moved by a decade (upper end down by half a decade only: the
# cutoff Delta is 1.7 <dE> at R = 0.8, so the upper end must stay at or below <dE>).
MU_VARIANTS = [(lo, hi) for lo in (1e-6, 1e-5, 1e-4) for hi in (10 ** -0.5, 1.0) if (lo, hi) != (1e-5, 1.0)]


def section_q6():
    say("# Q6: Fig. 10's mu against run length; a fixed fit-range rule")
    say("campaign mu: N = 1024, 30 time units of warm-up, then P(dE) snapshots after 2 .. 400 time units; "
        "R = 0.1 (8 seeds), 0.3 and 0.6 (4 seeds); policies anyway and resample; m = 1 (mu does not depend on m)")
    say(f"rule: fit P(dE) ~ dE^-mu over dE / <dE> in [{MU_RULE[0]:g}, {MU_RULE[1]:g}], <dE> = total dissipated / "
        f"collisions of the same run (= input rate / collision rate); weighted as the library does. "
        f"Range error: half the spread of mu over the variants (decades) " +
        ", ".join(f"[{math.log10(a):+.1f}, {math.log10(b):+.1f}]" for a, b in MU_VARIANTS))
    check = []
    for R, seeds in [(0.1, 8), (0.3, 4), (0.6, 4)]:
        for p in ["anyway", "resample"]:
            runs = load("mu", f"R{R}_{p}_s*")
            if not runs:
                continue
            say(f"\nR = {R}, {p} ({len(runs)} seeds):")
            snaps = runs[0]["snap_t"]
            for stream in ["all", "merged"] if p == "anyway" else ["all"]:
                for k, T_run in enumerate(snaps):
                    auto, rule, var = [], [], []
                    for r in runs:
                        x = r[f"snap{k}_{stream}_dE"]
                        c = r[f"snap{k}_{stream}_counts"]
                        coll = r[f"snap{k}_{stream}_collisions"]
                        mean = r[f"snap{k}_{stream}_total_dissipated"] / coll
                        auto.append(r[f"snap{k}_{stream}_mu"])
                        if stream == "all" and k == len(snaps) - 1:
                            el = T_run
                            check.append((auto[-1], _mu_auto(x, c, coll, coll / el,
                                                             r[f"snap{k}_total_injected"] / el)))
                        rule.append(_mu_fit(x, c, coll, MU_RULE[0] * mean, MU_RULE[1] * mean)[0])
                        vs = [_mu_fit(x, c, coll, a * mean, b * mean)[0] for a, b in MU_VARIANTS]
                        var.append(0.5 * (max(vs + [rule[-1]]) - min(vs + [rule[-1]])))
                    m, e, _ = mean_err(rule)
                    say(f"  [{stream:6s}] run {T_run:5g}: automatic mu {fmt(auto, 3)};  rule mu {m:.3f} "
                        f"+- {e:.3f} (seeds) +- {np.mean(var):.3f} (range)")
    say("\nother fixed ranges (dE / <dE>), seed means, against run length (the rule's value depends on the range, "
        "not on the run length):")
    for R in [0.1, 0.3, 0.6]:
        for p in ["anyway", "resample"]:
            runs = load("mu", f"R{R}_{p}_s*")
            if not runs:
                continue
            for lo, hi in [(1e-6, 0.1), (1e-4, 0.1), (1e-3, 1.0), (1e-2, 1.0)]:
                row = []
                for k, T_run in enumerate(runs[0]["snap_t"]):
                    v = [_mu_fit(r[f"snap{k}_all_dE"], r[f"snap{k}_all_counts"], r[f"snap{k}_all_collisions"],
                                 lo * r[f"snap{k}_all_total_dissipated"] / r[f"snap{k}_all_collisions"],
                                 hi * r[f"snap{k}_all_total_dissipated"] / r[f"snap{k}_all_collisions"])[0]
                         for r in runs]
                    row.append(f"{T_run:g}: {np.mean(v):.3f}")
                say(f"  R = {R}, {p:8s} [{lo:g}, {hi:g}]: " + ", ".join(row))
    for camp, pat, R in [("policy", "anyway_s*", 0.1), ("policy", "resample_s*", 0.1), ("policy_r08", "anyway_s*", 0.8)]:
        runs = load(camp, pat)
        say(f"library (automatic range) at R = {R}, {pat[:-3]}: cutoff Delta / <dE> = "
            f"{fmt([r['deall_cutoff'] / (r['deall_total_dissipated'] / r['deall_collisions']) for r in runs], 3)}; "
            f"one run's own mu_error {np.mean([r['deall_mu_error'] for r in runs]):.2g}")
    if check:
        say(f"\ncheck of the re-implemented automatic rule against the library (last snapshots): max |diff| = "
            f"{max(abs(a - b) for a, b in check):.2g} over {len(check)} runs")


def _lin_fit(X, y, w):
    """Weighted linear least squares y ~ X p: (p, cov, chi2/dof)."""
    X, y, w = np.asarray(X, float), np.asarray(y, float), np.asarray(w, float)
    H = X.T @ (X * w[:, None])
    cov = np.linalg.inv(H)
    p = cov @ (X.T @ (w * y))
    chi2 = float(((y - X @ p) ** 2 * w).sum() / (len(y) - X.shape[1]))
    return p, cov, chi2


def _grid_points():
    import campaigns
    pts = []
    for dV in campaigns.GRID_DV:
        for T in campaigns.GRID_T:
            for R in campaigns.GRID_R:
                runs = load("grid", f"dV{dV}_T{T}_R{R}_s*")
                if not runs:
                    continue
                tg = [r["T_g"] for r in runs]
                pts.append(dict(dV=dV, T=T, R=R, D=dV * dV / T, zeta=dV * dV / T / (1 - R * R),
                                tg=np.mean(tg), tg_err=np.std(tg, ddof=1) / math.sqrt(len(tg)), n=len(tg),
                                tg_block=np.mean([r["T_g_error"] for r in runs]),
                                a2=np.mean([r["a2"] for r in runs]),
                                a2_err=np.std([r["a2"] for r in runs], ddof=1) / math.sqrt(len(runs)),
                                rate=np.mean([r["rate"] for r in runs]),
                                kpc=np.mean([r["kicks_per_particle_collision"] for r in runs]),
                                t_measure=np.mean([r["t_measure"] for r in runs]),
                                wall=np.mean([r["wall"] for r in runs])))
    return pts


def section_q3():
    say("# Q3: Fig. 6, T_g over the paper's 75-system grid (N = 1024, phi = 0.16)")
    say("campaign grid: 3 seeds per system, 200 collisions per disk of warm-up, 300 measured, T_g = <v^2> sampled "
        "every 0.5 collisions per disk (mass-free: kicks add velocities, collisions change velocities only)")
    pts = _grid_points()
    if not pts:
        return
    tg = np.array([p["tg"] for p in pts])
    te = np.array([p["tg_err"] for p in pts])
    zeta = np.array([p["zeta"] for p in pts])
    D = np.array([p["D"] for p in pts])
    Rv = np.array([p["R"] for p in pts])
    Tv = np.array([p["T"] for p in pts])
    say(f"{len(pts)} systems; relative seed error of T_g: median {np.median(te / tg) * 100:.2f} %, max "
        f"{np.max(te / tg) * 100:.2f} %; the runs' own 16-block error / seed error: median "
        f"{np.median([p['tg_block'] / max(p['tg_err'] * math.sqrt(p['n']), 1e-30) for p in pts]):.2f} "
        f"(block error of one run against the seed sd)")
    say(f"kicks per disk between its collisions: {min(p['kpc'] for p in pts):.0f} .. {max(p['kpc'] for p in pts):.0f}")
    y, w = np.log(tg), (tg / te) ** 2
    # (a) the paper's joint fit
    X = np.vstack([np.ones_like(y), np.log(zeta)]).T
    p, cov, chi2 = _lin_fit(X, y, w)
    say(f"(a) T_g = c0 zeta^lambda over all points, weighted: lambda = {p[1]:.4f} +- "
        f"{math.sqrt(cov[1, 1] * max(1, chi2)):.4f} (error scaled by sqrt(chi2/dof)), c0 = {math.exp(p[0]):.4g}, "
        f"chi2/dof = {chi2:.1f}")
    pu, covu, chu = _lin_fit(X, y, np.ones_like(y))
    say(f"    unweighted: lambda = {pu[1]:.4f} +- {math.sqrt(covu[1, 1] * chu):.4f}, c0 = {math.exp(pu[0]):.4g}; "
        f"rms residual {math.sqrt(chu * (len(y) - 2) / len(y)) * 100:.1f} % (paper: lambda = 0.65 +- 0.01, "
        f"c0 = 4.97e-3)")
    say(f"    our fit at the Fig. 1 system (zeta = 1.389e-3): T_g = {math.exp(p[0]) * 1.389e-3 ** p[1]:.4g}; "
        f"the paper's c0, lambda give {4.97e-3 * 1.389e-3 ** 0.65:.3g}, its Fig. 1 gives 1.21e-3")
    # (b) per R: exponent of dV^2/T
    say("(b) per R, T_g = c_R (dV^2/T)^p: the dimensional-analysis exponent is 2/3 in the white-noise limit")
    cR = {}
    for R in sorted(set(Rv)):
        m = Rv == R
        Xr = np.vstack([np.ones(m.sum()), np.log(D[m])]).T
        pr, cr, chr_ = _lin_fit(Xr, y[m], w[m])
        Xt = np.vstack([np.ones(m.sum()), np.log(D[m]), np.log(Tv[m])]).T
        pt, ct, cht = _lin_fit(Xt, y[m], w[m])
        cR[R] = (pr, cr, chr_)
        say(f"    R = {R:.2f}: p = {pr[1]:.4f} +- {math.sqrt(cr[1, 1] * max(1, chr_)):.4f} (chi2/dof {chr_:.2f}); "
            f"with a kick-period term T_g ~ D^p T^q: p = {pt[1]:.4f}, q = {pt[2]:+.4f} +- "
            f"{math.sqrt(ct[2, 2] * max(1, cht)):.4f} (chi2/dof {cht:.2f})")
    # (c) T_g / zeta^(2/3) against R, and kinetic theory
    say("(c) T_g / zeta^(2/3) (a function of zeta alone with the exponent 2/3 would make it one constant):")
    mc = {}
    for R in sorted(set(Rv)):
        m = Rv == R
        ratio = tg[m] / zeta[m] ** (2 / 3)
        rerr = te[m] / zeta[m] ** (2 / 3)
        wm = 1 / rerr ** 2
        mean = (ratio * wm).sum() / wm.sum()
        a2m = np.mean([pp["a2"] for pp, mm in zip(pts, m) if mm])
        s = theory.sonine_mc(R, samples=400_000, chunks=5)
        mc[R] = s
        kt0 = theory.tg_enskog(1, 1, R) / (1 / (1 - R * R)) ** (2 / 3)
        kt_a2 = theory.tg_enskog(1, 1, R, loss_factor=1 + s["c_loss"] * theory.sonine_a2_vne(R)) / (
            1 / (1 - R * R)) ** (2 / 3)
        kt_meas = theory.tg_enskog(1, 1, R, loss_factor=1 + s["c_loss"] * a2m) / (1 / (1 - R * R)) ** (2 / 3)
        say(f"    R = {R:.2f}: {mean:.5f} (spread over the 15 (dV, T): {ratio.min():.5f} .. {ratio.max():.5f}); "
            f"Enskog {kt0:.5f}; with van Noije-Ernst a2 = {theory.sonine_a2_vne(R):+.3f}: {kt_a2:.5f}; with the "
            f"measured a2 = {a2m:+.3f}: {kt_meas:.5f}; measured / Enskog = {mean / kt0:.3f}")
    # (d) the exponent of (1 - R^2) at fixed D
    Xz = np.vstack([np.ones_like(y), np.log(D), np.log(1 - Rv * Rv)]).T
    pz, cz, chz = _lin_fit(Xz, y, w)
    say(f"(d) T_g = c D^p (1 - R^2)^-q over all points: p = {pz[1]:.4f} +- {math.sqrt(cz[1, 1] * max(1, chz)):.4f}, "
        f"q = {-pz[2]:.4f} +- {math.sqrt(cz[2, 2] * max(1, chz)):.4f}, chi2/dof {chz:.1f}")
    for Rs in [(0.45, 0.63, 0.77, 0.89), (0.1, 0.45)]:
        m = np.isin(Rv, Rs)
        pq, cq, chq = _lin_fit(Xz[m], y[m], w[m])
        say(f"    R in {Rs}: p = {pq[1]:.4f}, q = {-pq[2]:.4f} +- {math.sqrt(cq[2, 2] * max(1, chq)):.4f}, "
            f"chi2/dof {chq:.1f}")
    pzu, czu, chzu = _lin_fit(Xz, y, np.ones_like(y))
    vD, vR = np.var(np.log(D)), np.var(np.log(1 - Rv * Rv))
    say(f"    unweighted: p = {pzu[1]:.4f}, q = {-pzu[2]:.4f}; on this grid Var(ln D) = {vD:.3f}, "
        f"Var(ln(1 - R^2)) = {vR:.3f}, so a straight line in ln zeta has the slope "
        f"(p Var(ln D) + q Var(ln(1 - R^2))) / (Var(ln D) + Var(ln(1 - R^2))) = "
        f"{(pzu[1] * vD - pzu[2] * vR) / (vD + vR):.4f} (the unweighted joint lambda above: {pu[1]:.4f})")
    Xl = np.vstack([np.ones_like(y), np.log(zeta)]).T
    for Rs in [(0.45, 0.63, 0.77, 0.89), (0.63, 0.77, 0.89), (0.1, 0.45, 0.63, 0.77, 0.89)]:
        m = np.isin(Rv, Rs)
        pl, cl, chl = _lin_fit(Xl[m], y[m], w[m])
        say(f"    joint lambda over R in {Rs}: {pl[1]:.4f} +- {math.sqrt(cl[1, 1] * max(1, chl)):.4f} "
            f"(chi2/dof {chl:.1f})")
    say("(e) a2 over the grid per R (mean over the 15 (dV, T), their spread), against van Noije-Ernst:")
    for R in sorted(set(Rv)):
        a = [pp["a2"] for pp in pts if pp["R"] == R]
        say(f"    R = {R:.2f}: a2 = {np.mean(a):+.4f} ({min(a):+.4f} .. {max(a):+.4f}); van Noije-Ernst "
            f"{theory.sonine_a2_vne(R):+.4f}; Monte Carlo first Sonine with 5 degree rotation (rotate anyway): "
            f"{theory.sonine_mc(R, theta_max=math.radians(5), samples=400_000, chunks=5)['a2']:+.4f}")
    w_ = manifest_wall("grid")
    say(f"wall per run: mean {np.mean(list(w_.values())):.1f} s, max {np.max(list(w_.values())):.1f} s; "
        f"total {np.sum(list(w_.values())):.0f} s for {len(w_)} runs (2 at once)")
    with open(os.path.join(HERE, "results", "q3_grid.tsv"), "w") as f:
        f.write("# dV\tT\tR\tzeta\tT_g\tT_g_err(seeds)\tn_seeds\ta2\trate\tkicks_per_disk_collision\n")
        for pp in pts:
            f.write(f"{pp['dV']}\t{pp['T']}\t{pp['R']}\t{pp['zeta']:.6g}\t{pp['tg']:.6g}\t{pp['tg_err']:.3g}\t"
                    f"{pp['n']}\t{pp['a2']:.4f}\t{pp['rate']:.1f}\t{pp['kpc']:.0f}\n")


def section_kickperiod():
    say("# Q3: fixed dV^2/T = 0.01, the kick period T from 1e-4 to 0.1 (N = 1024)")
    for R in [0.1, 0.89]:
        say(f"R = {R}:")
        for T in [0.0001, 0.0003, 0.001, 0.003, 0.01, 0.03, 0.1]:
            runs = load("kickperiod", f"R{R}_T{T}_s*")
            if not runs:
                continue
            say(f"  T = {T:<7g} dV = {math.sqrt(0.01 * T):.4g}: T_g {fmt([r['T_g'] for r in runs], 4)}, "
                f"a2 {fmt([r['a2'] for r in runs], 2)}, kicks per disk collision "
                f"{np.mean([r['kicks_per_particle_collision'] for r in runs]):.1f}, Enskog T_g "
                f"{theory.tg_enskog(math.sqrt(0.01 * T), T, R):.4g}")


def _structure_blocks(N, R, drop):
    runs = load("structure", f"N{N}_R{R}_s*")
    if not runs:
        return None
    k = np.array(runs[0]["k"])
    blocks = {"S_rho": [], "S_v": []}
    per_seed = {"S_rho": [], "S_v": []}
    first_bin = []
    for r in runs:
        segs = int(r["segments"])
        first_bin.append([r[f"seg{s}_S_rho_raw"][0] for s in range(segs)])
        for q in ["S_rho", "S_v"]:
            b = [np.array(r[f"seg{s}_{q}_raw"]) for s in range(drop, segs)]
            blocks[q] += b
            per_seed[q].append(np.mean(b, 0))
    out = {"k": k, "sigma": runs[0]["sigma"], "runs": runs, "first_bin": np.array(first_bin),
           "wall": np.mean([r["wall"] for r in runs])}
    for q in ["S_rho", "S_v"]:
        B = np.array(blocks[q])
        out[q] = B.mean(0)
        out[q + "_err"] = B.std(0, ddof=1) / math.sqrt(len(B))
        P = np.array(per_seed[q])
        out[q + "_seed_err"] = P.std(0, ddof=1) / math.sqrt(len(P)) if len(P) > 1 else np.full(len(k), np.nan)
        out[q + "_nblocks"] = len(B)
    return out


def section_q5():
    say("# Q5, Fig. 8: structure factors at phi = 0.16; R = 0.1 against the elastic baseline, N = 1024, 4096, 16384")
    say("campaign structure: R = 0.1 runs of 400 time units after 50 / 100 / 200 (N = 1024 / 4096 / 16384) in 8 "
        "segments, seeds 4 / 3 / 2; elastic (R = 1, undriven) 200 units in 2 segments, 2 seeds; errors from the "
        "blocks (segment x seed) after the dropped transient, checked against the seeds' spread")
    fits = {}
    for N, drop in [(1024, 1), (4096, 2), (16384, 3)]:
        inel = _structure_blocks(N, "0.1", drop)
        el = _structure_blocks(N, "1", 0)
        if inel is None or el is None:
            continue
        k, sig = inel["k"], inel["sigma"]
        say(f"\nN = {N}: sigma = {sig:.5g} L, k sigma from {k[0] * sig:.4f} to {k[-1] * sig:.3f}; wall per R = 0.1 "
            f"run {inel['wall']:.0f} s, per elastic run {el['wall']:.0f} s")
        fb = inel["first_bin"].mean(0)
        say("  S_rho_raw at the smallest k per segment (mean over seeds): " + ", ".join(f"{x:.3f}" for x in fb)
            + f" (segments 0..{drop - 1} dropped)")
        for q in ["S_rho", "S_v"]:
            ratio = np.nanmedian(inel[q + "_seed_err"] / inel[q + "_err"])
            say(f"  {q}: seed error / block error, median over k: {ratio:.2f} ({inel[q + '_nblocks']} blocks)")
        Srho = inel["S_rho"] - el["S_rho"]
        Srho_e = np.hypot(inel["S_rho_err"], el["S_rho_err"])
        Sv = inel["S_v"] - el["S_v"]
        Sv_e = np.hypot(inel["S_v_err"], el["S_v_err"])
        say("  k sigma, S_rho (baseline subtracted), S_v (baseline subtracted), first 8 bins: " + "; ".join(
            f"{k[i] * sig:.3f}: {Srho[i]:.3g}, {Sv[i]:.3g}" for i in range(min(8, len(k)))))
        rows = [("paper k in [2 pi, 100] / L", 2 * math.pi - 1e-9, 100)]
        for a, b in [(0.022, 0.09), (0.045, 0.18), (0.09, 0.35), (0.18, 0.7), (0.35, 1.4)]:
            rows.append((f"k sigma in [{a}, {b}]", a / sig, b / sig))
        for lab, lo, hi in rows:
            if lo < k[0] * 0.99 and not lab.startswith("paper"):
                continue
            b1 = wfit(k, Srho, Srho_e, lo, hi)
            b2 = wfit(k, Sv, Sv_e, lo, hi)
            fits[(N, lab)] = (b1, b2)
            say(f"  {lab:28s}: beta1 = {b1[0]:.3f} +- {b1[1]:.3f} (chi2/dof {b1[2]:.1f}, {b1[3]} bins); "
                f"beta2 = {b2[0]:.3f} +- {b2[1]:.3f} (chi2/dof {b2[2]:.1f}, {b2[3]} bins)")
        # per-seed paper-range fits, for the seed-to-seed spread
        b1s, b2s = [], []
        for r in inel["runs"]:
            segs = int(r["segments"])
            sr = np.mean([r[f"seg{s}_S_rho_raw"] for s in range(drop, segs)], 0) - el["S_rho"]
            sv = np.mean([r[f"seg{s}_S_v_raw"] for s in range(drop, segs)], 0) - el["S_v"]
            b1s.append(wfit(k, sr, Srho_e * math.sqrt(len(inel["runs"])), 2 * math.pi - 1e-9, 100)[0])
            b2s.append(wfit(k, sv, Sv_e * math.sqrt(len(inel["runs"])), 2 * math.pi - 1e-9, 100)[0])
        say(f"  per-seed fits over the paper's range: beta1 {', '.join(f'{x:.3f}' for x in b1s)}; "
            f"beta2 {', '.join(f'{x:.3f}' for x in b2s)}")
        # local exponents -d ln S / d ln k from neighbouring bin pairs (smoothed over 3 bins)
        lk = np.log(k)
        for q, S in [("S_rho", Srho), ("S_v", Sv)]:
            good = S > 0
            loc = []
            for i in range(0, len(k) - 4, 4):
                m = good[i:i + 5]
                if m.sum() >= 4:
                    loc.append((k[i + 2] * sig, -np.polyfit(lk[i:i + 5][m], np.log(S[i:i + 5][m]), 1)[0]))
            say(f"  local exponent of {q} (5-bin windows) at k sigma: " + ", ".join(f"{a:.3f}: {b:.2f}" for a, b in loc))
        # Fig. 8: the elastic S_rho = -s0 + s1 k^2
        for lo, hi in [(2 * math.pi, 100), (2 * math.pi, 314)]:
            m = (k >= lo - 1e-9) & (k <= hi)
            X = np.vstack([-np.ones(m.sum()), k[m] ** 2]).T
            ww = 1 / el["S_rho_err"][m] ** 2
            p, cov, ch = _lin_fit(X, el["S_rho"][m], ww)
            sc = math.sqrt(max(1, ch))
            say(f"  elastic S_rho = -s0 + s1 k^2 over k in [{lo:.3g}, {min(hi, k[m][-1]):.4g}]: s0 = {p[0]:.4f} +- "
                f"{math.sqrt(cov[0, 0]) * sc:.4f}, s1 = {p[1]:.4g} +- {math.sqrt(cov[1, 1]) * sc:.2g} "
                f"(s1 / sigma^2 = {p[1] / sig ** 2:.4f}), chi2/dof {ch:.2f}")
        say(f"  Henderson: s0 = 1 - S(0) = {1 - theory.s0_henderson(0.16):.4f}; (paper, N = 4096: s0 = 0.55, "
            f"s1 = 1.35e-6)")


def _first_zero(r, c, rmin=0.5):
    """First r > rmin where c changes sign from + to - (linear interpolation)."""
    r, c = np.asarray(r), np.asarray(c)
    for i in range(len(r) - 1):
        if r[i] > rmin and c[i] > 0 and c[i + 1] <= 0:
            return r[i] + (r[i + 1] - r[i]) * c[i] / (c[i] - c[i + 1])
    return float("nan")


def section_fig7():
    say("# Fig. 7: zero crossings of C_rhorho and C_perp (R = 0.4, phi = 0.16)")
    say("campaign correl: 300 time units after 30 (N = 1024) or 60 (N = 4096), samples every 0.5")
    for tag in ["N1024_cell5", "N4096_cell5", "N1024_cell3", "N1024_cell8"]:
        runs = load("correl", tag + "_s*")
        if not runs:
            continue
        zr = [_first_zero(r["r"], r["C_rhorho"]) for r in runs]
        zp = [_first_zero(r["r"], r["C_perp"]) for r in runs]
        zpar = [_first_zero(r["r"], r["C_par"]) for r in runs]
        L = runs[0]["L_over_sigma"]
        say(f"{tag}: L = {L:.1f} sigma, cell {runs[0]['cell_size']:.2f} sigma, {len(runs)} seeds: C_rhorho crosses "
            f"zero at {fmt(zr, 3)} sigma ({np.nanmean(zr) / L:.3f} L); C_perp at {fmt(zp, 3)} sigma "
            f"({np.nanmean(zp) / L:.3f} L); C_par at {fmt(zpar, 3)} sigma; wall {np.mean([r['wall'] for r in runs]):.0f} s")
        ee = np.mean([np.max(np.abs(np.array(r["C_ee"])[1:])) / r["C_ee"][0] for r in runs])
        say(f"    max |C_ee(r > 0)| / C_ee(0) = {ee:.3f}")


def section_fig5():
    say("# Fig. 5: a2 and the kurtosis at R = 0.6 (campaign fig5: 200 + 400 collisions per disk, 4 seeds)")
    s = theory.sonine_mc(0.6, samples=1_000_000, chunks=10)
    sr = {p: theory.sonine_mc(0.6, theta_max=math.radians(5), policy=p, samples=1_000_000, chunks=10)
          for p in ["anyway", "resample"]}
    say(f"first Sonine, white noise, d = 2: van Noije-Ernst a2 = {theory.sonine_a2_vne(0.6):.4f}; our Monte Carlo of "
        f"the same: {s['a2']:.4f} +- {s['a2_err']:.4f}; with the 5 degree rotation (rotate anyway, repeats not "
        f"followed) {sr['anyway']['a2']:.4f} +- {sr['anyway']['a2_err']:.4f}, (resample) "
        f"{sr['resample']['a2']:.4f} +- {sr['resample']['a2_err']:.4f}; kurtosis = 3 (1 + a2) for isotropic 2D")
    for tag in ["N4096", "N1024", "N256", "N4096_off", "N4096_resample", "N4096_phi0.05"]:
        runs = load("fig5", tag + "_s*")
        if not runs:
            continue
        say(f"{tag:16s} T_g {fmt([r['T_g'] for r in runs], 4)}, a2 {fmt([r['a2'] for r in runs], 3)}, kurtosis "
            f"{fmt([r['kurtosis'] for r in runs], 4)}; one run's own error of a2 {np.mean([r['a2_error'] for r in runs]):.2g};"
            f" wall {np.mean([r['wall'] for r in runs]):.0f} s")
    for R in [0.1, 0.89]:
        ss = theory.sonine_mc(R, theta_max=math.radians(5), samples=1_000_000, chunks=10)
        say(f"R = {R}: van Noije-Ernst {theory.sonine_a2_vne(R):+.4f}, Monte Carlo with rotation {ss['a2']:+.4f} "
            f"+- {ss['a2_err']:.4f}")


def _periodogram(x, dt):
    """The library's one-segment Welch estimate (Hann, mean removed, one-sided, sum S df = variance)."""
    x = np.asarray(x, float)
    m = len(x)
    w = 0.5 - 0.5 * np.cos(2 * math.pi * np.arange(m) / m)
    F = np.fft.rfft((x - x.mean()) * w)
    P = 2 * dt * np.abs(F[1:m // 2 + 1]) ** 2 / (w * w).sum()
    if m % 2 == 0:
        P[-1] /= 2
    return np.arange(1, m // 2 + 1) / (m * dt), P


def _slope(f, S, lo, hi):
    m = (f >= lo) & (f <= hi) & (S > 0)
    return np.polyfit(np.log(f[m]), np.log(S[m]), 1)[0] if m.sum() >= 3 else float("nan")


def _com_walk_spectrum(N, dV, T, relax, record, dt, realisations=200, seed=7):
    """Expected periodogram of the centre-of-mass displacement X(t) under GG_COM_FREE, by
    simulating the walk exactly as the model makes it: every kick adds to V the mean of N
    uniform [-dV, dV] increments (variance dV^2 / (3 N) per component), V is constant between
    kicks, the record starts after `relax` (V accumulated since t = 0) and is sampled every dt."""
    rng = np.random.default_rng(seed)
    k_rel = int(round(relax / T))
    k_rec = int(round(record / T))
    per = int(round(dt / T))
    acc = None
    sd = dV / math.sqrt(3 * N)
    for _ in range(realisations):
        V0 = rng.normal(0, sd * math.sqrt(k_rel))
        dVk = rng.normal(0, sd, k_rec)
        V = V0 + np.cumsum(dVk)
        X = np.concatenate([[0.0], np.cumsum(V * T)])[::per]
        f, P = _periodogram(X, dt)
        acc = P if acc is None else acc + P
    return f, acc / realisations


def section_q4():
    say("# Q4: Fig. 11, tracer spectra and the centre-of-mass walk (N = 1024, phi = 0.16, dV = 0.001, T = 0.002)")
    say("campaign tracers: 64 tracers, record after 20 time units of warm-up: R = 0.1, 200 units sampled every "
        "0.01; R = 0.8, 640 units every 0.032; centre of mass subtracted or free; seeds 1-4")
    N, dV, T = 1024, 0.001, 0.002
    q = dV * dV / (3 * N * T)
    say(f"COM velocity walk (GG_COM_FREE): <dV_x^2> = dV^2 / (3 N) per kick, D_V = dV^2/(3 N T) = {q:.4g} per unit "
        f"time per component; the stationary part of X = int V has S_X(f) = 2 D_V / (2 pi f)^4 (one-sided), "
        f"and X picks up V(t0) t with <V(t0)^2> = D_V t0 (t0 = time since the start)")
    for R, rec, dt in [(0.1, 200, 0.01), (0.8, 640, 0.032)]:
        for com in ["subtract", "free"]:
            runs = load("tracers", f"R{R}_{com}_s*")
            if not runs:
                continue
            f = np.array(runs[0]["frequency"])
            S = np.mean([r["S"] for r in runs], 0)
            Sc = np.mean([r["S_com"] for r in runs], 0)
            cpp = np.mean([r["collisions_per_particle_C_over_N"] for r in runs])
            say(f"\nR = {R}, COM {com} ({len(runs)} seeds): record {rec} time units = {cpp:.0f} collisions per disk "
                f"(C/N; {2 * cpp:.0f} as 2C/N); rate {np.mean([r['rate'] for r in runs]):.0f}; wall "
                f"{np.mean([r['wall'] for r in runs]):.0f} s")
            say(f"  library slopes (automatic ranges {runs[0]['fit_range_low']}, {runs[0]['fit_range_high']}): S low "
                f"{fmt([r['slope_low'] for r in runs], 3)}, high {fmt([r['slope_high'] for r in runs], 3)}; S_com low "
                f"{fmt([r['slope_low_com'] for r in runs], 3)}, high {fmt([r['slope_high_com'] for r in runs], 3)}")
            # local slopes of the tracer's own spectrum over decades
            for lo, hi in [(f[1], 10 * f[1]), (0.1, 1), (1, 10), (10, f[-1] / 2)]:
                say(f"  slope of S_com over f in [{lo:.3g}, {hi:.3g}]: {_slope(f, Sc, lo, hi):.2f}; of S: "
                    f"{_slope(f, S, lo, hi):.2f}")
            if com == "free":
                X = [np.array(r["x_comdisp"]) for r in runs] + [np.array(r["y_comdisp"]) for r in runs]
                fx, Px = zip(*[_periodogram(x, dt) for x in X])
                Px = np.mean(Px, 0)
                fs, Ps = _com_walk_spectrum(N, dV, T, 20, rec, dt, realisations=100)
                V0 = np.array([r["V_com_start"] for r in runs]).ravel()
                say(f"  V_com at the record's start: rms {np.sqrt(np.mean(V0 ** 2)):.3g} (walk: "
                    f"{math.sqrt(q * 20):.3g})")
                for fv in [fx[0][0], 10 * fx[0][0], 0.1, 1.0, 8.33]:
                    i = np.argmin(abs(fx[0] - fv))
                    j = np.argmin(abs(f - fv))
                    say(f"  f = {fx[0][i]:.4g}: measured S_X {Px[i]:.3g}; simulated walk {Ps[i]:.3g}; stationary "
                        f"formula {2 * q / (2 * math.pi * fx[0][i]) ** 4:.3g}; tracer S_com {Sc[j]:.3g}; ratio S_X / "
                        f"S_com {Px[i] / Sc[j]:.2g}")
                ratio = Px / np.interp(fx[0], f, Sc)
                cross = fx[0][np.argmax(ratio < 1)] if (ratio < 1).any() and ratio[0] > 1 else float("nan")
                say(f"  S_X exceeds S_com below f = {cross:.3g} (nan: nowhere in the record)")
                # What COM noise would be needed for S_X = S_com at the paper's crossover 60 T?
                fc = 1 / (60 * T)
                need = np.interp(fc, f, Sc) / (2 * q / (2 * math.pi * fc) ** 4)
                say(f"  for the walk to reach the tracer's own spectrum at the paper's crossover f = 1/(60 T) = "
                    f"{fc:.3g}, D_V would have to be {need:.3g} times larger (N {need:.3g} times smaller, N = "
                    f"{N / need:.3g})")
            # wrapped coordinates: what a periodic coordinate left unwrapped would give
            xs = [np.mod(np.array(r[f"x_com_{p}"]), 1.0) for r in runs for p in range(16)]
            fw, Pw = zip(*[_periodogram(x, dt) for x in xs])
            Pw = np.mean(Pw, 0)
            say(f"  wrapped (mod L) coordinates, 16 tracers x {len(runs)} seeds: slopes over [{fw[0][1]:.3g}, "
                f"{10 * fw[0][1]:.3g}] {_slope(fw[0], Pw, fw[0][1], 10 * fw[0][1]):.2f}, [0.1, 1] "
                f"{_slope(fw[0], Pw, 0.1, 1):.2f}, [1, 10] {_slope(fw[0], Pw, 1, 10):.2f}, [10, {fw[0][-1] / 2:.3g}] "
                f"{_slope(fw[0], Pw, 10, fw[0][-1] / 2):.2f}")
            lag = np.array(runs[0]["lag"])
            msd = np.mean([r["msd_com"] for r in runs], 0)
            loc = []
            for L in [0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100]:
                i = np.argmin(abs(lag - L))
                if 0 < i < len(lag) - 1:
                    loc.append(f"{lag[i]:.3g}: {np.log(msd[i + 1] / msd[i - 1]) / np.log(lag[i + 1] / lag[i - 1]):.2f}")
            say("  local MSD_com exponent at lags " + ", ".join(loc))


def section_fig4b():
    say("# Fig. 4(b): alpha (20480-place windows, full range) against R, with and without repeats")
    say("campaigns fig2 (R = 0.1 .. 0.5, 30 + 100, 4 seeds), mu (R = 0.3, 0.6, 30 + 400, 4 seeds), "
        "policy_r08 (R = 0.8, m = 2, 30 + 200, 4 seeds)")
    rows = [("fig2", f"{{p}}_R{R}_s*", R) for R in [0.1, 0.2, 0.3, 0.4, 0.5]]
    rows += [("mu", f"R{R}_{{p}}_s*", R) for R in [0.3, 0.6]] + [("policy_r08", "{p}_s*", 0.8)]
    for camp, pat, R in rows:
        line = []
        for p in ["anyway", "resample"]:
            runs = load(camp, pat.format(p=p))
            if not runs:
                continue
            a = [np.mean(r["all_alpha_windows"]) for r in runs if r["all_alpha_windows"]]
            b = [np.mean(r["norep_alpha_windows"]) for r in runs if r["norep_alpha_windows"]]
            line.append(f"{p}: {fmt(a, 3)}" + (f", without repeats {fmt(b, 3)}" if p == "anyway" else ""))
        say(f"R = {R} ({camp}): " + "; ".join(line))


SECTIONS = {k[len("section_"):]: v for k, v in list(globals().items()) if k.startswith("section_")}


def main():
    names = sys.argv[1:] or list(SECTIONS)
    os.makedirs(os.path.join(HERE, "results"), exist_ok=True)
    for n in names:
        OUT.seek(0)
        OUT.truncate()
        SECTIONS[n]()
        with open(os.path.join(HERE, "results", n + ".txt"), "w") as f:
            f.write(OUT.getvalue())
        print()


if __name__ == "__main__":
    main()
