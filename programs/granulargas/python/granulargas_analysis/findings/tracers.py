# SPDX-License-Identifier: GPL-3.0-or-later
"""Findings §4 (q4): Fig. 11's tracer spectra against the centre-of-mass walk
the model makes when the centre of mass is left free."""
import math

import numpy as np

from ..stats import periodogram, slope
from .common import Section, fmt, mean_cpu  # noqa: F401

N, DV, T = 1024, 0.001, 0.002
Q = DV * DV / (3 * N * T)  # D_V, per unit time per component


def com_walk_spectrum(relax, record, dt, realisations=200, seed=7):
    """Expected periodogram of the centre-of-mass displacement X(t) under GG_COM_FREE, by
    simulating the walk exactly as the model makes it: every kick adds to V the mean of N
    uniform [-dV, dV] increments (variance dV^2 / (3 N) per component), V is constant between
    kicks, the record starts after `relax` (V accumulated since t = 0) and is sampled every dt."""
    rng = np.random.default_rng(seed)
    k_rel, k_rec, per = int(round(relax / T)), int(round(record / T)), int(round(dt / T))
    acc = None
    sd = DV / math.sqrt(3 * N)
    for _ in range(realisations):
        V = rng.normal(0, sd * math.sqrt(k_rel)) + np.cumsum(rng.normal(0, sd, k_rec))
        X = np.concatenate([[0.0], np.cumsum(V * T)])[::per]
        f, P = periodogram(X, dt)
        acc = P if acc is None else acc + P
    return f, acc / realisations


def free_lines(s, runs, f, Sc, rec, dt):
    """The measured centre-of-mass walk against the simulated one and the formula."""
    X = [np.array(r["x_comdisp"]) for r in runs] + [np.array(r["y_comdisp"]) for r in runs]
    fx, Px = zip(*[periodogram(x, dt) for x in X])
    Px = np.mean(Px, 0)
    _, Ps = com_walk_spectrum(20, rec, dt, realisations=100)
    s.say(f"  V_com at the record's start: not measured (the walk predicts an rms of {math.sqrt(Q * 20):.3g})")
    for fv in [fx[0][0], 10 * fx[0][0], 0.1, 1.0, 8.33]:
        i, j = np.argmin(abs(fx[0] - fv)), np.argmin(abs(f - fv))
        s.say(f"  f = {fx[0][i]:.4g}: measured S_X {Px[i]:.3g}; simulated walk {Ps[i]:.3g}; stationary "
              f"formula {2 * Q / (2 * math.pi * fx[0][i]) ** 4:.3g}; tracer S_com {Sc[j]:.3g}; ratio S_X / "
              f"S_com {Px[i] / Sc[j]:.2g}")
    ratio = Px / np.interp(fx[0], f, Sc)
    cross = fx[0][np.argmax(ratio < 1)] if (ratio < 1).any() and ratio[0] > 1 else float("nan")
    s.say(f"  S_X exceeds S_com below f = {cross:.3g} (nan: nowhere in the record)")
    fc = 1 / (60 * T)  # what COM noise would make S_X = S_com at the paper's crossover 60 T?
    need = np.interp(fc, f, Sc) / (2 * Q / (2 * math.pi * fc) ** 4)
    s.say(f"  for the walk to reach the tracer's own spectrum at the paper's crossover f = 1/(60 T) = "
          f"{fc:.3g}, D_V would have to be {need:.3g} times larger (N {need:.3g} times smaller, N = {N / need:.3g})")


def wrapped_lines(s, runs, dt):
    """What a periodic coordinate left unwrapped would give (16 tracers per run)."""
    xs = [np.mod(np.array(x), 1.0) for r in runs for x in r["x_com_first16"]]
    fw, Pw = zip(*[periodogram(x, dt) for x in xs])
    fw, Pw = fw[0], np.mean(Pw, 0)
    s.say(f"  wrapped (mod L) coordinates, 16 tracers x {len(runs)} seeds: slopes over [{fw[1]:.3g}, "
          f"{10 * fw[1]:.3g}] {slope(fw, Pw, fw[1], 10 * fw[1]):.2f}, [0.1, 1] {slope(fw, Pw, 0.1, 1):.2f}, "
          f"[1, 10] {slope(fw, Pw, 1, 10):.2f}, [10, {fw[-1] / 2:.3g}] {slope(fw, Pw, 10, fw[-1] / 2):.2f}")


def msd_lines(s, runs):
    lag = np.array(runs[0]["lag"])
    msd = np.mean([r["msd_com"] for r in runs], 0)
    loc = []
    for L in [0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100]:
        i = np.argmin(abs(lag - L))
        if 0 < i < len(lag) - 1:
            loc.append(f"{lag[i]:.3g}: {np.log(msd[i + 1] / msd[i - 1]) / np.log(lag[i + 1] / lag[i - 1]):.2f}")
    s.say("  local MSD_com exponent at lags " + ", ".join(loc))


def q4(s):
    s.say("# Q4: Fig. 11, tracer spectra and the centre-of-mass walk (N = 1024, phi = 0.16, dV = 0.001, T = 0.002)")
    s.say("campaigns tracers_R0.1, tracers_R0.8: 64 tracers, record after 20 time units of warm-up: R = 0.1, 200 "
          "units sampled every 0.01; R = 0.8, 640 units every 0.032; centre of mass subtracted or free; seeds 1-4")
    s.say(f"COM velocity walk (GG_COM_FREE): <dV_x^2> = dV^2 / (3 N) per kick, D_V = dV^2/(3 N T) = {Q:.4g} per unit "
          f"time per component; the stationary part of X = int V has S_X(f) = 2 D_V / (2 pi f)^4 (one-sided), "
          f"and X picks up V(t0) t with <V(t0)^2> = D_V t0 (t0 = time since the start)")
    for R, rec, dt in [(0.1, 200, 0.01), (0.8, 640, 0.032)]:
        for com in ["subtract", "free"]:
            runs = s.runs(f"tracers_R{R}", com=com)
            if not runs:
                continue
            f = np.array(runs[0]["frequency"])
            S, Sc = np.mean([r["S"] for r in runs], 0), np.mean([r["S_com"] for r in runs], 0)
            cpp = np.mean([r["collisions_per_particle_C_over_N"] for r in runs])
            s.say(f"\nR = {R}, COM {com} ({len(runs)} seeds): record {rec} time units = {cpp:.0f} collisions per disk "
                  f"(C/N; {2 * cpp:.0f} as 2C/N); rate {np.mean([r['rate'] for r in runs]):.0f}; CPU "
                  f"{mean_cpu(runs):.0f} s")
            s.say(f"  library slopes (automatic ranges {runs[0]['fit_range_low']}, {runs[0]['fit_range_high']}): S low "
                  f"{fmt([r['slope_low'] for r in runs], 3)}, high {fmt([r['slope_high'] for r in runs], 3)}; S_com low "
                  f"{fmt([r['slope_low_com'] for r in runs], 3)}, high {fmt([r['slope_high_com'] for r in runs], 3)}")
            for lo, hi in [(f[1], 10 * f[1]), (0.1, 1), (1, 10), (10, f[-1] / 2)]:
                s.say(f"  slope of S_com over f in [{lo:.3g}, {hi:.3g}]: {slope(f, Sc, lo, hi):.2f}; of S: "
                      f"{slope(f, S, lo, hi):.2f}")
            if com == "free":
                free_lines(s, runs, f, Sc, rec, dt)
            wrapped_lines(s, runs, dt)
            msd_lines(s, runs)
