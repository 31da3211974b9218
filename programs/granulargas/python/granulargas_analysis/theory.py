# SPDX-License-Identifier: GPL-3.0-or-later
"""Kinetic theory used by the report and the findings (hard disks, d = 2).

Conventions: L = 1, N disks, area fraction phi, n = N / L^2,
sigma = sqrt(4 phi / (pi N)); T_g = <v^2> (mass-free, the paper's granular
temperature); an energy per particle is E = (m/2) T_g (the paper's m = 2
makes E = T_g).

- Henderson's contact value and equation of state for hard disks,
  D. Henderson, Mol. Phys. 30, 971 (1975): Z = (1 + phi^2/8) / (1 - phi)^2,
  g(sigma) = (Z - 1) / (2 phi) = (1 - 7 phi / 16) / (1 - phi)^2, and the
  compressibility S(0) = 1 / (d(phi Z)/dphi).
- Enskog collision frequency per disk (Chapman-Cowling's hard-sphere result
  in two dimensions: rate = n g sigma * 2 <|g|>, with <|g|> = sqrt(pi kT/m)):
  omega_E = 2 n sigma g(sigma) sqrt(pi kT / m) = n sigma g(sigma) sqrt(2 pi T_g);
  the whole system's rate is gamma = N omega / 2.
- Energy balance with uniform kicks on [-dV, dV] every T and the centre of
  mass removed: d<v^2>/dt from kicks = (2 dV^2 / (3 T)) (1 - 1/N); the
  collisional loss per disk in the Enskog approximation is
  (omega_E / 2)(1 - R^2) T_g, from <(n.g)^2> = 2 T_g over colliding pairs.
  Setting them equal: T_g^(3/2) = 4 dV^2 (1 - 1/N) / (3 T (1 - R^2) n sigma g sqrt(2 pi)).
- Sonine corrections: first Sonine approximation f = f_M (1 + a2 S2(v^2/T_g)),
  S2(x) = x^2/2 - 2x + 1 in two dimensions. The coefficients by which a2
  changes the collision frequency and the loss are computed here by Monte
  Carlo over collision pairs (sonine_mc), as is a2 itself for white-noise
  driving (the steady fourth-moment balance), with or without the
  Deltour-Barrat rotation; sonine_a2_vne is van Noije and Ernst's closed
  form (Granular Matter 1, 57 (1998)) that the Monte Carlo checks.
"""
import math

import numpy as np


def sigma_of(N, phi):
    return math.sqrt(4 * phi / (math.pi * N))


def g_henderson(phi):
    return (1 - 7 * phi / 16) / (1 - phi) ** 2


def s0_henderson(phi):
    """Compressibility S(0) = kT dn/dp from Henderson's equation of state."""
    d = (1 + 3 * phi ** 2 / 8) / (1 - phi) ** 2 + 2 * phi * (1 + phi ** 2 / 8) / (1 - phi) ** 3
    return 1 / d


def omega_enskog(N, phi, T_g):
    """Collisions per disk per unit time (each collision counts for both disks)."""
    n = N
    return n * sigma_of(N, phi) * g_henderson(phi) * math.sqrt(2 * math.pi * T_g)


def gamma_enskog(N, phi, T_g):
    """Collisions of the whole system per unit time."""
    return N * omega_enskog(N, phi, T_g) / 2


def input_rate_v2(dV, T, N):
    """d<v^2>/dt per disk from the kicks, centre of mass removed."""
    return 2 * dV ** 2 / (3 * T) * (1 - 1 / N)


def tg_enskog(dV, T, R, N=1024, phi=0.16, loss_factor=1.0):
    """T_g from the energy balance with the Enskog frequency (loss_factor
    multiplies the Maxwellian loss, e.g. 1 + c_loss a2)."""
    n = N
    k = 0.5 * (1 - R ** 2) * n * sigma_of(N, phi) * g_henderson(phi) * math.sqrt(2 * math.pi) * loss_factor
    return (input_rate_v2(dV, T, N) / k) ** (2 / 3)


def sonine_a2_vne(alpha, d=2):
    """van Noije and Ernst, white-noise heating, first Sonine approximation."""
    return 16 * (1 - alpha) * (1 - 2 * alpha ** 2) / (
        73 + 56 * d - 24 * d * alpha - 105 * alpha + 30 * (1 - alpha) * alpha ** 2)


def _s2(x):
    return 0.5 * x * x - 2 * x + 1


def sonine_mc(R, theta_max=0.0, policy="anyway", samples=4_000_000, chunks=10, seed=1):
    """Monte Carlo over collision pairs of f_M (1 + a2 S2), linear in a2, T_g = 1.

    Returns a dict: a2 for white-noise driving (steady <v^4> balance),
    c_omega and c_loss with omega = omega_M (1 + c_omega a2) and
    loss = loss_M (1 + c_loss a2), each with a Monte Carlo standard error
    (from the scatter of the chunks). The rotation, when theta_max > 0,
    rotates the post-collision relative velocity by a uniform angle in
    (-theta_max, theta_max); `policy` says what happens when it points back
    into the partner ("anyway": kept; its repeat collisions are not
    followed, a first-order estimate; "resample": drawn from the separating
    part; "skip": unrotated)."""
    rng = np.random.default_rng(seed)
    out = {k: [] for k in ("a2", "c_omega", "c_loss")}
    for _ in range(chunks):
        v1 = rng.normal(0, math.sqrt(0.5), (samples, 2))
        v2 = rng.normal(0, math.sqrt(0.5), (samples, 2))
        ang = rng.uniform(0, 2 * math.pi, samples)
        nvec = np.stack([np.cos(ang), np.sin(ang)], axis=1)
        g = v1 - v2
        gn = (g * nvec).sum(1)
        w = np.where(gn > 0, gn, 0.0)  # collision kernel of hard disks
        s = _s2((v1 ** 2).sum(1)) + _s2((v2 ** 2).sum(1))
        gp = g - (1 + R) * gn[:, None] * nvec
        if theta_max > 0:
            th = rng.uniform(-theta_max, theta_max, samples)
            c, sn = np.cos(th), np.sin(th)
            gr = np.stack([c * gp[:, 0] - sn * gp[:, 1], sn * gp[:, 0] + c * gp[:, 1]], axis=1)
            inward = (gr * nvec).sum(1) > 0
            if policy == "skip":
                gr[inward] = gp[inward]
            elif policy == "resample":
                psi = np.arctan2(nvec[:, 0] * gp[:, 1] - nvec[:, 1] * gp[:, 0], (nvec * gp).sum(1))
                psi = np.where(psi < 0, psi + 2 * math.pi, psi)
                lo = np.maximum(-theta_max, 0.5 * math.pi - psi)
                hi = np.minimum(theta_max, 1.5 * math.pi - psi)
                t2 = lo + (hi - lo) * rng.uniform(0, 1, samples)
                c2, s2 = np.cos(t2), np.sin(t2)
                g2 = np.stack([c2 * gp[:, 0] - s2 * gp[:, 1], s2 * gp[:, 0] + c2 * gp[:, 1]], axis=1)
                gr[inward] = g2[inward]
            gp = gr
        cm = 0.5 * (v1 + v2)
        v1n, v2n = cm + 0.5 * gp, cm - 0.5 * gp
        d2 = (v1n ** 2).sum(1) + (v2n ** 2).sum(1) - (v1 ** 2).sum(1) - (v2 ** 2).sum(1)
        d4 = ((v1n ** 2).sum(1) ** 2 + (v2n ** 2).sum(1) ** 2
              - (v1 ** 2).sum(1) ** 2 - (v2 ** 2).sum(1) ** 2)
        A2, B2 = -(w * d2).mean(), -(w * d2 * s).mean()
        A4, B4 = -(w * d4).mean(), -(w * d4 * s).mean()
        W0, W1 = w.mean(), (w * s).mean()
        # Steady state of white-noise driving in d = 2: Lambda4 = 4 <v^2> Lambda2.
        out["a2"].append((4 * A2 - A4) / (B4 - 4 * B2))
        out["c_omega"].append(W1 / W0)
        out["c_loss"].append(B2 / A2)
    res = {}
    for k, v in out.items():
        v = np.array(v)
        res[k] = v.mean()
        res[k + "_err"] = v.std(ddof=1) / math.sqrt(len(v))
    return res


if __name__ == "__main__":
    phi, N = 0.16, 1024
    print(f"sigma(N=1024) = {sigma_of(N, phi):.6g}, g_H(0.16) = {g_henderson(phi):.5f}, "
          f"S(0)_H = {s0_henderson(phi):.4f} (s0 = 1 - S(0) = {1 - s0_henderson(phi):.4f})")
    for R in (0.1, 0.6, 0.89):
        print(f"R = {R}: a2 van Noije-Ernst {sonine_a2_vne(R):.4f}; MC smooth:", sonine_mc(R, samples=1_000_000))
