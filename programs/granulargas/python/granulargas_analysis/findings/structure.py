# SPDX-License-Identifier: GPL-3.0-or-later
"""Findings §5, §9: the structure factors of Figs. 8 and 9 against N and the
k range (q5), and Fig. 7's zero crossings of the correlations (fig7)."""
import math

import numpy as np

from .. import theory
from ..paper.correlations import first_zero
from ..stats import lin_fit, wfit
from .common import Section, fmt, mean_cpu  # noqa: F401

PAPER_K = (2 * math.pi - 1e-9, 100)  # the paper's k range, 1 / L


def structure_blocks(s, campaign, drop):
    """S_rho and S_v averaged over the blocks (segment x seed) after the first `drop`
    segments, with the blocks' and the seeds' errors."""
    runs = s.runs(campaign)
    if not runs:
        return None
    k = np.array(runs[0]["k"])
    blocks, per_seed = {"S_rho": [], "S_v": []}, {"S_rho": [], "S_v": []}
    first_bin = []
    for r in runs:
        segs = int(r["segments"])
        first_bin.append([r[f"seg{g}_S_rho_raw"][0] for g in range(segs)])
        for q in ["S_rho", "S_v"]:
            b = [np.array(r[f"seg{g}_{q}_raw"]) for g in range(drop, segs)]
            blocks[q] += b
            per_seed[q].append(np.mean(b, 0))
    out = {"k": k, "sigma": runs[0]["sigma"], "runs": runs, "first_bin": np.array(first_bin), "cpu": mean_cpu(runs)}
    for q in ["S_rho", "S_v"]:
        B, P = np.array(blocks[q]), np.array(per_seed[q])
        out[q] = B.mean(0)
        out[q + "_err"] = B.std(0, ddof=1) / math.sqrt(len(B))
        out[q + "_seed_err"] = P.std(0, ddof=1) / math.sqrt(len(P)) if len(P) > 1 else np.full(len(k), np.nan)
        out[q + "_nblocks"] = len(B)
    return out


def range_fits(s, k, sig, Srho, Srho_e, Sv, Sv_e):
    rows = [("paper k in [2 pi, 100] / L",) + PAPER_K]
    for a, b in [(0.022, 0.09), (0.045, 0.18), (0.09, 0.35), (0.18, 0.7), (0.35, 1.4)]:
        rows.append((f"k sigma in [{a}, {b}]", a / sig, b / sig))
    for lab, lo, hi in rows:
        if lo < k[0] * 0.99 and not lab.startswith("paper"):
            continue
        b1, b2 = wfit(k, Srho, Srho_e, lo, hi), wfit(k, Sv, Sv_e, lo, hi)
        s.say(f"  {lab:28s}: beta1 = {b1[0]:.3f} +- {b1[1]:.3f} (chi2/dof {b1[2]:.1f}, {b1[3]} bins); "
              f"beta2 = {b2[0]:.3f} +- {b2[1]:.3f} (chi2/dof {b2[2]:.1f}, {b2[3]} bins)")


def seed_fits(s, inel, el, drop, Srho_e, Sv_e):
    """Each seed's fit over the paper's range, for the seed-to-seed spread."""
    k, n = inel["k"], len(inel["runs"])
    b1s, b2s = [], []
    for r in inel["runs"]:
        segs = int(r["segments"])
        sr = np.mean([r[f"seg{g}_S_rho_raw"] for g in range(drop, segs)], 0) - el["S_rho"]
        sv = np.mean([r[f"seg{g}_S_v_raw"] for g in range(drop, segs)], 0) - el["S_v"]
        b1s.append(wfit(k, sr, Srho_e * math.sqrt(n), *PAPER_K)[0])
        b2s.append(wfit(k, sv, Sv_e * math.sqrt(n), *PAPER_K)[0])
    s.say(f"  per-seed fits over the paper's range: beta1 {', '.join(f'{x:.3f}' for x in b1s)}; "
          f"beta2 {', '.join(f'{x:.3f}' for x in b2s)}")


def local_exponents(s, k, sig, Srho, Sv):
    """-d ln S / d ln k over windows of 5 bins."""
    lk = np.log(k)
    for q, S in [("S_rho", Srho), ("S_v", Sv)]:
        good = S > 0
        loc = []
        for i in range(0, len(k) - 4, 4):
            m = good[i:i + 5]
            if m.sum() >= 4:
                loc.append((k[i + 2] * sig, -np.polyfit(lk[i:i + 5][m], np.log(S[i:i + 5][m]), 1)[0]))
        s.say(f"  local exponent of {q} (5-bin windows) at k sigma: " + ", ".join(f"{a:.3f}: {b:.2f}" for a, b in loc))


def elastic_fit(s, k, sig, el):
    """Fig. 8: the elastic S_rho = -s0 + s1 k^2."""
    for lo, hi in [(2 * math.pi, 100), (2 * math.pi, 314)]:
        m = (k >= lo - 1e-9) & (k <= hi)
        X = np.vstack([-np.ones(m.sum()), k[m] ** 2]).T
        p, cov, ch = lin_fit(X, el["S_rho"][m], 1 / el["S_rho_err"][m] ** 2)
        sc = math.sqrt(max(1, ch))
        s.say(f"  elastic S_rho = -s0 + s1 k^2 over k in [{lo:.3g}, {min(hi, k[m][-1]):.4g}]: s0 = {p[0]:.4f} +- "
              f"{math.sqrt(cov[0, 0]) * sc:.4f}, s1 = {p[1]:.4g} +- {math.sqrt(cov[1, 1]) * sc:.2g} "
              f"(s1 / sigma^2 = {p[1] / sig ** 2:.4f}), chi2/dof {ch:.2f}")
    s.say(f"  Henderson: s0 = 1 - S(0) = {1 - theory.s0_henderson(0.16):.4f}; (paper, N = 4096: s0 = 0.55, "
          f"s1 = 1.35e-6)")


def q5(s):
    s.say("# Q5, Fig. 8: structure factors at phi = 0.16; R = 0.1 against the elastic baseline, N = 1024, 4096, 16384")
    s.say("campaigns structure_N*: R = 0.1 runs of 400 time units after 50 / 100 / 200 (N = 1024 / 4096 / 16384) in "
          "8 segments, seeds 4 / 3 / 2; elastic_N* (R = 1, undriven) 200 units in 2 segments, 2 seeds; errors from "
          "the blocks (segment x seed) after the dropped transient, checked against the seeds' spread")
    for N, drop in [(1024, 1), (4096, 2), (16384, 3)]:
        inel, el = structure_blocks(s, f"structure_N{N}", drop), structure_blocks(s, f"elastic_N{N}", 0)
        if inel is None or el is None:
            continue
        k, sig = inel["k"], inel["sigma"]
        s.say(f"\nN = {N}: sigma = {sig:.5g} L, k sigma from {k[0] * sig:.4f} to {k[-1] * sig:.3f}; CPU per R = 0.1 "
              f"run {inel['cpu']:.0f} s, per elastic run {el['cpu']:.0f} s")
        s.say("  S_rho_raw at the smallest k per segment (mean over seeds): "
              + ", ".join(f"{x:.3f}" for x in inel["first_bin"].mean(0)) + f" (segments 0..{drop - 1} dropped)")
        for q in ["S_rho", "S_v"]:
            ratio = np.nanmedian(inel[q + "_seed_err"] / inel[q + "_err"])
            s.say(f"  {q}: seed error / block error, median over k: {ratio:.2f} ({inel[q + '_nblocks']} blocks)")
        Srho, Srho_e = inel["S_rho"] - el["S_rho"], np.hypot(inel["S_rho_err"], el["S_rho_err"])
        Sv, Sv_e = inel["S_v"] - el["S_v"], np.hypot(inel["S_v_err"], el["S_v_err"])
        s.say("  k sigma, S_rho (baseline subtracted), S_v (baseline subtracted), first 8 bins: " + "; ".join(
            f"{k[i] * sig:.3f}: {Srho[i]:.3g}, {Sv[i]:.3g}" for i in range(min(8, len(k)))))
        range_fits(s, k, sig, Srho, Srho_e, Sv, Sv_e)
        seed_fits(s, inel, el, drop, Srho_e, Sv_e)
        local_exponents(s, k, sig, Srho, Sv)
        elastic_fit(s, k, sig, el)


def fig7(s):
    s.say("# Fig. 7: zero crossings of C_rhorho and C_perp (R = 0.4, phi = 0.16)")
    s.say("campaigns correl_*: 300 time units after 30 (N = 1024) or 60 (N = 4096), samples every 0.5")
    for tag in ["N1024", "N4096", "cell3", "cell8"]:
        runs = s.runs("correl_" + tag)
        if not runs:
            continue
        zr = [first_zero(r["r"], r["C_rhorho"]) for r in runs]
        zp = [first_zero(r["r"], r["C_perp"]) for r in runs]
        zpar = [first_zero(r["r"], r["C_par"]) for r in runs]
        L = runs[0]["L_over_sigma"]
        s.say(f"{tag}: L = {L:.1f} sigma, cell {runs[0]['cell_size']:.2f} sigma, {len(runs)} seeds: C_rhorho crosses "
              f"zero at {fmt(zr, 3)} sigma ({np.nanmean(zr) / L:.3f} L); C_perp at {fmt(zp, 3)} sigma "
              f"({np.nanmean(zp) / L:.3f} L); C_par at {fmt(zpar, 3)} sigma; CPU {mean_cpu(runs):.0f} s")
        ee = np.mean([np.max(np.abs(np.array(r["C_ee"])[1:])) / r["C_ee"][0] for r in runs])
        s.say(f"    max |C_ee(r > 0)| / C_ee(0) = {ee:.3f}")
