# SPDX-License-Identifier: GPL-3.0-or-later
"""A rough estimate, run by hand (/usr/bin/python3 driven_a2_estimate.py M A2_LIGHT A2_HEAVY [R_FROM R_TO]): how far
the measured a2 of each species moves the Gaussian theory of the driven binary with equal kick
amplitudes (equal sizes, m0 = 1, m1 = M, R = 0.9, energy input P1 / P0 = M). Monte Carlo of the
collision integral, the first-Sonine factor (1 + a2 S2) on each species, linear in a2; prints L1 / L0
against r = T1 / T0, the theory's ratio being where it equals M. Noisy (the light species' loss is
a near-cancellation): docs/mixtures.md quotes it as "1 to 2 %" for M = 10, a2 = 0.025 and 0.003."""
import numpy as np, sys
M, alpha = float(sys.argv[1]), 0.9
a20, a21 = float(sys.argv[2]), float(sys.argv[3])
rng = np.random.default_rng(5)
S2 = lambda x: x*x/2 - 2*x + 1
def pair(mi, Ti, mj, Tj, n=2_000_000):
    vi = rng.normal(0, np.sqrt(Ti/mi), (n, 2)); vj = rng.normal(0, np.sqrt(Tj/mj), (n, 2))
    th = rng.uniform(0, 2*np.pi, n); e = np.stack([np.cos(th), np.sin(th)], 1)
    gn = ((vi - vj)*e).sum(1); w = np.where(gn > 0, gn, 0)
    j = (1 + alpha)*mi*mj/(mi + mj)*gn
    vip = vi - (j/mi)[:, None]*e
    dE = 0.5*mi*((vip**2).sum(1) - (vi**2).sum(1))
    si = S2(mi*(vi**2).sum(1)/(2*Ti)); sj = S2(mj*(vj**2).sum(1)/(2*Tj))
    return np.mean(w*dE), np.mean(w*dE*si), np.mean(w*dE*sj)
def losses(r):
    T = (1.0, r); m = (1.0, M); parts = {}
    for i in (0, 1):
        for j in (0, 1):
            parts[i, j] = np.mean([pair(m[i], T[i], m[j], T[j]) for _ in range(4)], 0)
    def L(a2):
        return [-sum(parts[i, j][0] + a2[i]*parts[i, j][1] + a2[j]*parts[i, j][2] for j in (0, 1)) for i in (0, 1)]
    return L
lo, hi = (float(sys.argv[4]), float(sys.argv[5])) if len(sys.argv) > 5 else (1.84, 1.92)
for r in np.linspace(lo, hi, 5):
    Lf = losses(r); g = Lf((0, 0)); s = Lf((a20, a21))
    print(f"r {r:.3f}: L1/L0 Gaussian {g[1]/g[0]:.4f}, with a2 {s[1]/s[0]:.4f}  (target {M})")
