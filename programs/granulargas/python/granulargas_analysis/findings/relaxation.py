# SPDX-License-Identifier: GPL-3.0-or-later
"""Findings §7, §8: Fig. 1's relaxation rate b' against the start and the fit
window (q7), and the errors of the steady energy (q8). The exponential fits
to a seed-mean curve and the mean-field equation are scipy's (the library's
relaxation fit is per run, GG_MEASURE_ENERGY, and is shown beside them)."""
import math

import numpy as np

from .. import theory
from ..stats import mean_err
from .common import N0, PHI, Section, fmt, mean_cpu  # noqa: F401

STARTS = [1.652e-3, 0.768e-3, 0.8e-3, 1.3e-3, 3e-3, 6e-3]
WINDOWS = [(0, 5), (0, 10), (0, 20), (0, 40), (1, 20), (2, 20)]


def exp_fit(t, E, lo, hi, sigma=None, e_inf=None):
    """E = E_inf + A exp(-b (t - lo)) on lo <= t <= hi (scipy): [E_inf, A, b]."""
    from scipy.optimize import curve_fit
    m = (t >= lo) & (t <= hi)
    tt = t[m] - lo
    if sigma is not None:
        sigma = np.maximum(sigma, 1e-6)[m]  # E(0) is exact: no infinite weight
    if e_inf is None:
        p, _ = curve_fit(lambda x, Ei, a, b: Ei + a * np.exp(-b * x), tt, E[m], p0=[1.2e-3, E[m][0] - 1.2e-3, 0.5],
                         sigma=sigma, maxfev=20000)
        return p
    p, _ = curve_fit(lambda x, a, b: e_inf + a * np.exp(-b * x), tt, E[m], p0=[E[m][0] - e_inf, 0.5], sigma=sigma,
                     maxfev=20000)
    return [e_inf, p[0], p[1]]


def ode(E0, K, I, t):
    """dE/dt = I - K E^(3/2) from E0, at the times t (scipy)."""
    from scipy.integrate import solve_ivp
    s = solve_ivp(lambda _, e: I - K * np.abs(e) ** 1.5, (0, t[-1]), [E0], t_eval=t, rtol=1e-10, atol=1e-14)
    return s.y[0]


def steady_series(runs):
    return [np.array(r["energy"])[np.array(r["time"]) >= 40] for r in runs]


def theory_lines(s, Einf):
    I = theory.input_rate_v2(0.001, 0.002, N0)  # = dE/dt per particle for m = 2
    R = 0.8
    K_E = 0.5 * (1 - R * R) * N0 * theory.sigma_of(N0, PHI) * theory.g_henderson(PHI) * math.sqrt(2 * math.pi)
    t_E = theory.tg_enskog(0.001, 0.002, R)
    s.say(f"input rate dE/dt per particle (m = 2) = (2 dV^2 / 3T)(1 - 1/N) = {I:.5g}")
    s.say(f"kinetic theory, linearised: b' = (3/2) I / E_inf = {1.5 * I / Einf:.4f} (measured E_inf), "
          f"{1.5 * I / 1.21e-3:.4f} (paper's E_inf)")
    s.say(f"Enskog version: dE/dt = I - K_E E^(3/2), K_E = (1/2)(1 - R^2) n sigma g sqrt(2 pi) = {K_E:.4f}; "
          f"b' = (3/2) K_E E^(1/2) = {1.5 * K_E * math.sqrt(Einf):.4f} at the measured E_inf, "
          f"{1.5 * K_E * math.sqrt(t_E):.4f} at Enskog's own E_inf = {t_E:.5g}")
    return I, K_E


def window_line(s, t, Em, Ee, Es, lo, hi, odes):
    try:
        pm = exp_fit(t, Em, lo, hi, Ee)
        pf = exp_fit(t, Em, lo, hi, Ee, e_inf=1.21e-3)
        po, pe = (exp_fit(t, o, lo, hi) for o in odes)
        per = []
        for e in Es:
            try:
                per.append(exp_fit(t, e, lo, hi)[2])
            except RuntimeError:
                pass
        s.say(f"  window [{lo}, {hi}]: seed-mean curve b' = {pm[2]:.3f} (E_inf {pm[0]:.4g}, A {pm[1]:.3g}); "
              f"per seed {fmt(per, 3)}; E_inf held at 1.21e-3: b' = {pf[2]:.3f}; mean-field ODE "
              f"(K from the measured steady state) {po[2]:.3f}; Enskog ODE {pe[2]:.3f}")
    except RuntimeError as ex:
        s.say(f"  window [{lo}, {hi}]: fit failed ({ex})")


def start_lines(s, E0, runs, Einf, I, K_E):
    t = np.array(runs[0]["time"])
    Es = np.array([r["energy"] for r in runs])
    Em, Ee = Es.mean(0), Es.std(0, ddof=1) / math.sqrt(len(runs))
    s.say(f"\nE0 = {E0:g} ({len(runs)} seeds; A = E0 - E_inf = {E0 - Einf:+.3g}):")
    s.say("  seed-mean E(t) x 1e3 at t = 0, 0.5, 1, 2, 5, 10, 20, 30, 40: " + ", ".join(
        f"{Em[np.argmin(abs(t - x))] * 1e3:.4f}" for x in [0, 0.5, 1, 2, 5, 10, 20, 30, 40]))
    lib = np.array([r["fit_tau"] for r in runs], float)
    s.say("  library fit (per seed) b' = 1/tau, window [0, t_fit]: " + "; ".join(
        f"t_fit {w:g}: {fmt(1 / lib[:, k], 3)}" for k, w in enumerate(runs[0]["fit_windows"]) if w >= 5)
        + " (a seed whose fit does not describe its data has none: GG_MEASURE_ENERGY's rule)")
    odes = (ode(E0, I / Einf ** 1.5, I, t), ode(E0, K_E, I, t))
    for lo, hi in WINDOWS:
        window_line(s, t, Em, Ee, Es, lo, hi, odes)


def q7(s):
    s.say("# Q7: Fig. 1 relaxation rate b' (R = 0.8, N = 1024, m = 2, E = T_g)")
    s.say("campaigns relax, relax_E0: random start with E0 = init_kT, 40 time units, E every 0.05; 32 seeds at the "
          "paper's E0 = E_inf + A = 1.652e-3, 16 seeds at 0.768e-3, 0.8e-3, 1.3e-3, 3e-3, 6e-3")
    st = s.runs("steady")
    e_inf = mean_err([s_.mean() for s_ in steady_series(st)]) if st else None
    if e_inf:
        s.say(f"steady E_inf (campaign steady, 8 x 2000 time units): {e_inf[0]:.5g} +- {e_inf[1]:.2g} (paper 1.21e-3)")
    Einf = e_inf[0] if e_inf else 1.2053e-3
    I, K_E = theory_lines(s, Einf)
    for E0 in STARTS:
        runs = s.runs("relax", init_kT=E0) or s.runs("relax_E0", init_kT=E0)
        if runs:
            start_lines(s, E0, runs, Einf, I, K_E)
    s.say(f"\nCPU per 40-time-unit run: {mean_cpu(s.runs('relax') + s.runs('relax_E0')):.2f} s")


def acf_tau(x, dt):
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


def block_lines(s, series, means, dt):
    s.say("block errors of one run (mean over the 8 seeds of each run's own block error) against block length:")
    for blen in [0.05, 0.5, 1, 2, 5, 10, 20, 50, 100, 250]:
        k = int(round(blen / dt))
        errs = []
        for x in series:
            nb = len(x) // k
            bm = x[: nb * k].reshape(nb, k).mean(1)
            errs.append(bm.std(ddof=1) / math.sqrt(nb))
        s.say(f"  block {blen:7.2f} time units ({len(series[0]) // k:6d} blocks): {np.mean(errs):.3g} "
              f"(ratio to the seed spread {np.mean(errs) / means.std(ddof=1):.2f})")
    for T_run in [50, 200]:
        k = 16 * (int(T_run / dt) // 16)
        sub = np.concatenate([x[: (len(x) // k) * k].reshape(-1, k) for x in series])
        sub_means = sub.mean(1)
        b16 = [row.reshape(16, -1).mean(1).std(ddof=1) / 4 for row in sub]
        s.say(f"runs of {T_run} time units ({len(sub)} pieces of the 8 runs): sd of their means "
              f"{sub_means.std(ddof=1):.3g}; their own 16-block error {np.mean(b16):.3g} (blocks of {T_run / 16:g}): "
              f"ratio {np.mean(b16) / sub_means.std(ddof=1):.2f}")


def q8(s):
    s.say("# Q8: errors of the steady energy of the Fig. 1 system (R = 0.8, N = 1024, m = 2)")
    s.say("campaign steady: 8 seeds, E every 0.05 for 2000 time units after 40")
    runs = s.runs("steady")
    dt = 0.05
    series = steady_series(runs)
    means = np.array([x.mean() for x in series])
    s.say(f"seed means x 1e3: {', '.join(f'{m * 1e3:.5f}' for m in means)}")
    s.say(f"grand mean {means.mean():.6g} +- {means.std(ddof=1) / math.sqrt(len(means)):.2g} (seeds); "
          f"spread of one 2000-unit run (sd of the seed means): {means.std(ddof=1):.3g}")
    taus = [acf_tau(x, dt)[0] for x in series]
    s.say(f"integrated autocorrelation time of E: {fmt(taus, 3)} time units; the ACF of seed 1 at lags 1, 2, 5, "
          f"10, 20 time units: " + ", ".join(f"{acf_tau(series[0], dt)[1][int(L / dt)]:.3f}" for L in [1, 2, 5, 10, 20]))
    sd1 = np.mean([x.std(ddof=1) for x in series])
    s.say(f"sd of E per sample {sd1:.3g} ({sd1 / means.mean() * 100:.2f} %); expected error of a run of length "
          f"T_run: sd sqrt(2 tau / T_run) = {sd1 * math.sqrt(2 * np.mean(taus) / 2000):.3g} for 2000 units")
    block_lines(s, series, means, dt)
    lib = np.array([r["steady_mean_error"] for r in runs])
    s.say("the library's mean_error (GG_MEASURE_ENERGY, `blocks` blocks over the 2000 units), mean over seeds: " +
          ", ".join(f"blocks {int(b)}: {lib[:, i].mean():.3g}" for i, b in enumerate(runs[0]["steady_blocks"])))
    s.say(f"CPU per 2040-unit run: {mean_cpu(runs):.1f} s")
    for camp, p, R in [("policy", "anyway", 0.1), ("policy", "resample", 0.1), ("policy_r08", "anyway", 0.8)]:
        taus = []
        for r in s.runs(camp, policy=p):
            t, v = np.array(r["rate_t"]), np.array(r["rate_v"])
            taus.append(acf_tau(v[t > 30], t[1] - t[0])[0])
        s.say(f"collision rate at R = {R} ({camp}, {p}; 1-unit samples over 200 units, {len(taus)} seeds): "
              f"tau_int = {fmt(taus, 2)} time units")
