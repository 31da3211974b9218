# SPDX-License-Identifier: GPL-3.0-or-later
"""Findings §3, §9: Fig. 6's T_g over the paper's 75 systems (q3, with the
grid's table q3_grid.tsv), the kick period at fixed dV^2/T (kickperiod), and
Fig. 5's a2 and kurtosis (fig5)."""
import math

import numpy as np

from .. import theory
from ..stats import lin_fit
from .common import Section, fmt, mean_cpu  # noqa: F401

GRID_DV = [0.001, 0.002, 0.003, 0.005, 0.008]
GRID_T = [0.0001, 0.0005, 0.001]
GRID_R = [0.10, 0.45, 0.63, 0.77, 0.89]


def grid_points(s):
    pts = []
    for dV in GRID_DV:
        for T in GRID_T:
            for R in GRID_R:
                runs = s.runs("grid", dV=dV, T=T, R=R)
                if not runs:
                    continue
                tg = [r["T_g"] for r in runs]
                pts.append(dict(dV=dV, T=T, R=R, D=dV * dV / T, zeta=dV * dV / T / (1 - R * R),
                                tg=np.mean(tg), tg_err=np.std(tg, ddof=1) / math.sqrt(len(tg)), n=len(tg),
                                tg_block=np.mean([r["T_g_error"] for r in runs]),
                                a2=np.mean([r["a2"] for r in runs]),
                                rate=np.mean([r["rate"] for r in runs]),
                                kpc=np.mean([r["kicks_per_particle_collision"] for r in runs]),
                                cpu=mean_cpu(runs)))
    return pts


def err(cov, i, chi2):
    return math.sqrt(cov[i, i] * max(1, chi2))


def joint_fit(s, y, w, zeta):
    X = np.vstack([np.ones_like(y), np.log(zeta)]).T
    p, cov, chi2 = lin_fit(X, y, w)
    s.say(f"(a) T_g = c0 zeta^lambda over all points, weighted: lambda = {p[1]:.4f} +- {err(cov, 1, chi2):.4f} "
          f"(error scaled by sqrt(chi2/dof)), c0 = {math.exp(p[0]):.4g}, chi2/dof = {chi2:.1f}")
    pu, covu, chu = lin_fit(X, y, np.ones_like(y))
    s.say(f"    unweighted: lambda = {pu[1]:.4f} +- {math.sqrt(covu[1, 1] * chu):.4f}, c0 = {math.exp(pu[0]):.4g}; "
          f"rms residual {math.sqrt(chu * (len(y) - 2) / len(y)) * 100:.1f} % (paper: lambda = 0.65 +- 0.01, "
          f"c0 = 4.97e-3)")
    s.say(f"    our fit at the Fig. 1 system (zeta = 1.389e-3): T_g = {math.exp(p[0]) * 1.389e-3 ** p[1]:.4g}; "
          f"the paper's c0, lambda give {4.97e-3 * 1.389e-3 ** 0.65:.3g}, its Fig. 1 gives 1.21e-3")
    return pu


def per_r_fits(s, y, w, D, Rv, Tv):
    s.say("(b) per R, T_g = c_R (dV^2/T)^p: the dimensional-analysis exponent is 2/3 in the white-noise limit")
    for R in sorted(set(Rv)):
        m = Rv == R
        pr, cr, chr_ = lin_fit(np.vstack([np.ones(m.sum()), np.log(D[m])]).T, y[m], w[m])
        pt, ct, cht = lin_fit(np.vstack([np.ones(m.sum()), np.log(D[m]), np.log(Tv[m])]).T, y[m], w[m])
        s.say(f"    R = {R:.2f}: p = {pr[1]:.4f} +- {err(cr, 1, chr_):.4f} (chi2/dof {chr_:.2f}); "
              f"with a kick-period term T_g ~ D^p T^q: p = {pt[1]:.4f}, q = {pt[2]:+.4f} +- "
              f"{err(ct, 2, cht):.4f} (chi2/dof {cht:.2f})")


def zeta_ratio(s, pts, tg, te, zeta, Rv):
    s.say("(c) T_g / zeta^(2/3) (a function of zeta alone with the exponent 2/3 would make it one constant):")
    for R in sorted(set(Rv)):
        m = Rv == R
        ratio = tg[m] / zeta[m] ** (2 / 3)
        wm = 1 / (te[m] / zeta[m] ** (2 / 3)) ** 2
        mean = (ratio * wm).sum() / wm.sum()
        a2m = np.mean([pp["a2"] for pp, mm in zip(pts, m) if mm])
        sm = theory.sonine_mc(R, samples=400_000, chunks=5)
        scale = (1 / (1 - R * R)) ** (2 / 3)
        kt0 = theory.tg_enskog(1, 1, R) / scale
        kt_a2 = theory.tg_enskog(1, 1, R, loss_factor=1 + sm["c_loss"] * theory.sonine_a2_vne(R)) / scale
        kt_meas = theory.tg_enskog(1, 1, R, loss_factor=1 + sm["c_loss"] * a2m) / scale
        s.say(f"    R = {R:.2f}: {mean:.5f} (spread over the 15 (dV, T): {ratio.min():.5f} .. {ratio.max():.5f}); "
              f"Enskog {kt0:.5f}; with van Noije-Ernst a2 = {theory.sonine_a2_vne(R):+.3f}: {kt_a2:.5f}; with the "
              f"measured a2 = {a2m:+.3f}: {kt_meas:.5f}; measured / Enskog = {mean / kt0:.3f}")


def restitution_exponent(s, y, w, D, Rv, zeta, pu):
    Xz = np.vstack([np.ones_like(y), np.log(D), np.log(1 - Rv * Rv)]).T
    pz, cz, chz = lin_fit(Xz, y, w)
    s.say(f"(d) T_g = c D^p (1 - R^2)^-q over all points: p = {pz[1]:.4f} +- {err(cz, 1, chz):.4f}, "
          f"q = {-pz[2]:.4f} +- {err(cz, 2, chz):.4f}, chi2/dof {chz:.1f}")
    for Rs in [(0.45, 0.63, 0.77, 0.89), (0.1, 0.45)]:
        m = np.isin(Rv, Rs)
        pq, cq, chq = lin_fit(Xz[m], y[m], w[m])
        s.say(f"    R in {Rs}: p = {pq[1]:.4f}, q = {-pq[2]:.4f} +- {err(cq, 2, chq):.4f}, chi2/dof {chq:.1f}")
    pzu, _, _ = lin_fit(Xz, y, np.ones_like(y))
    vD, vR = np.var(np.log(D)), np.var(np.log(1 - Rv * Rv))
    s.say(f"    unweighted: p = {pzu[1]:.4f}, q = {-pzu[2]:.4f}; on this grid Var(ln D) = {vD:.3f}, "
          f"Var(ln(1 - R^2)) = {vR:.3f}, so a straight line in ln zeta has the slope "
          f"(p Var(ln D) + q Var(ln(1 - R^2))) / (Var(ln D) + Var(ln(1 - R^2))) = "
          f"{(pzu[1] * vD - pzu[2] * vR) / (vD + vR):.4f} (the unweighted joint lambda above: {pu[1]:.4f})")
    Xl = np.vstack([np.ones_like(y), np.log(zeta)]).T
    for Rs in [(0.45, 0.63, 0.77, 0.89), (0.63, 0.77, 0.89), (0.1, 0.45, 0.63, 0.77, 0.89)]:
        m = np.isin(Rv, Rs)
        pl, cl, chl = lin_fit(Xl[m], y[m], w[m])
        s.say(f"    joint lambda over R in {Rs}: {pl[1]:.4f} +- {err(cl, 1, chl):.4f} (chi2/dof {chl:.1f})")


def grid_table(pts):
    L = ["# dV\tT\tR\tzeta\tT_g\tT_g_err(seeds)\tn_seeds\ta2\trate\tkicks_per_disk_collision"]
    for pp in pts:
        L.append(f"{pp['dV']}\t{pp['T']}\t{pp['R']}\t{pp['zeta']:.6g}\t{pp['tg']:.6g}\t{pp['tg_err']:.3g}\t"
                 f"{pp['n']}\t{pp['a2']:.4f}\t{pp['rate']:.1f}\t{pp['kpc']:.0f}")
    return "\n".join(L) + "\n"


def q3(s):
    s.say("# Q3: Fig. 6, T_g over the paper's 75-system grid (N = 1024, phi = 0.16)")
    s.say("campaign grid: 3 seeds per system, 200 collisions per disk of warm-up, 300 measured, T_g = <v^2> sampled "
          "every 0.5 collisions per disk (mass-free: kicks add velocities, collisions change velocities only)")
    pts = grid_points(s)
    if not pts:
        return
    tg, te, zeta, D, Rv, Tv = (np.array([p[k] for p in pts]) for k in ("tg", "tg_err", "zeta", "D", "R", "T"))
    s.say(f"{len(pts)} systems; relative seed error of T_g: median {np.median(te / tg) * 100:.2f} %, max "
          f"{np.max(te / tg) * 100:.2f} %; the runs' own 16-block error / seed error: median "
          f"{np.median([p['tg_block'] / max(p['tg_err'] * math.sqrt(p['n']), 1e-30) for p in pts]):.2f} "
          f"(block error of one run against the seed sd)")
    s.say(f"kicks per disk between its collisions: {min(p['kpc'] for p in pts):.0f} .. {max(p['kpc'] for p in pts):.0f}")
    y, w = np.log(tg), (tg / te) ** 2
    pu = joint_fit(s, y, w, zeta)
    per_r_fits(s, y, w, D, Rv, Tv)
    zeta_ratio(s, pts, tg, te, zeta, Rv)
    restitution_exponent(s, y, w, D, Rv, zeta, pu)
    s.say("(e) a2 over the grid per R (mean over the 15 (dV, T), their spread), against van Noije-Ernst:")
    for R in sorted(set(Rv)):
        a = [pp["a2"] for pp in pts if pp["R"] == R]
        s.say(f"    R = {R:.2f}: a2 = {np.mean(a):+.4f} ({min(a):+.4f} .. {max(a):+.4f}); van Noije-Ernst "
              f"{theory.sonine_a2_vne(R):+.4f}; Monte Carlo first Sonine with 5 degree rotation (rotate anyway): "
              f"{theory.sonine_mc(R, theta_max=math.radians(5), samples=400_000, chunks=5)['a2']:+.4f}")
    cpu = [p["cpu"] * p["n"] for p in pts]
    s.say(f"CPU per run: mean {np.sum(cpu) / sum(p['n'] for p in pts):.2f} s, max {max(p['cpu'] for p in pts):.2f} s "
          f"(mean of a system's seeds); total {np.sum(cpu):.0f} s for {sum(p['n'] for p in pts)} runs")
    s.extra["q3_grid.tsv"] = grid_table(pts)


def kickperiod(s):
    s.say("# Q3: fixed dV^2/T = 0.01, the kick period T from 1e-4 to 0.1 (N = 1024)")
    for R in [0.1, 0.89]:
        s.say(f"R = {R}:")
        for T in [0.0001, 0.0003, 0.001, 0.003, 0.01, 0.03, 0.1]:
            runs = s.runs("kickperiod", R=R, T=T)
            if not runs:
                continue
            s.say(f"  T = {T:<7g} dV = {math.sqrt(0.01 * T):.4g}: T_g {fmt([r['T_g'] for r in runs], 4)}, "
                  f"a2 {fmt([r['a2'] for r in runs], 2)}, kicks per disk collision "
                  f"{np.mean([r['kicks_per_particle_collision'] for r in runs]):.1f}, Enskog T_g "
                  f"{theory.tg_enskog(math.sqrt(0.01 * T), T, R):.4g}")


FIG5 = [("N4096", dict(N=4096, policy="anyway", phi=0.16)), ("N1024", dict(N=1024)), ("N256", dict(N=256)),
        ("N4096_off", dict(N=4096, policy="off")), ("N4096_resample", dict(N=4096, policy="resample")),
        ("N4096_phi0.05", dict(N=4096, phi=0.05))]


def fig5(s):
    s.say("# Fig. 5: a2 and the kurtosis at R = 0.6 (campaign fig5: 200 + 400 collisions per disk, 4 seeds)")
    sm = theory.sonine_mc(0.6, samples=1_000_000, chunks=10)
    sr = {p: theory.sonine_mc(0.6, theta_max=math.radians(5), policy=p, samples=1_000_000, chunks=10)
          for p in ["anyway", "resample"]}
    s.say(f"first Sonine, white noise, d = 2: van Noije-Ernst a2 = {theory.sonine_a2_vne(0.6):.4f}; our Monte Carlo of "
          f"the same: {sm['a2']:.4f} +- {sm['a2_err']:.4f}; with the 5 degree rotation (rotate anyway, repeats not "
          f"followed) {sr['anyway']['a2']:.4f} +- {sr['anyway']['a2_err']:.4f}, (resample) "
          f"{sr['resample']['a2']:.4f} +- {sr['resample']['a2_err']:.4f}; kurtosis = 3 (1 + a2) for isotropic 2D")
    for tag, want in FIG5:
        runs = s.runs("fig5", **want)
        if not runs:
            continue
        s.say(f"{tag:16s} T_g {fmt([r['T_g'] for r in runs], 4)}, a2 {fmt([r['a2'] for r in runs], 3)}, kurtosis "
              f"{fmt([r['kurtosis'] for r in runs], 4)}; one run's own error of a2 "
              f"{np.mean([r['a2_error'] for r in runs]):.2g}; CPU {mean_cpu(runs):.1f} s")
    for R in [0.1, 0.89]:
        ss = theory.sonine_mc(R, theta_max=math.radians(5), samples=1_000_000, chunks=10)
        s.say(f"R = {R}: van Noije-Ernst {theory.sonine_a2_vne(R):+.4f}, Monte Carlo with rotation {ss['a2']:+.4f} "
              f"+- {ss['a2_err']:.4f}")
