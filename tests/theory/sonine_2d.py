# SPDX-License-Identifier: GPL-3.0-or-later
"""The first-Sonine homogeneous cooling state of 2D inelastic hard disks,
derived exactly (sympy), against the formulas of kinetic_theory.h:

- the collision frequency's factor (1 - a2/16) and the cooling rate's
  (1 + 3 a2/16), and (1 - R^2)/2 per collision of a disk;
- van Noije and Ernst's a2 in d = 2, 16 (1 - R)(1 - 2 R^2) / (57 - 25 R + 30 R^2 (1 - R)),
  from the stationary fourth moment of the scaled distribution, linear in a2;
- and, for the record, what the a2^2 terms (the nonlinear first Sonine
  order) and the third Sonine coefficient a3 change.

Scaled velocities c (Maxwellian pi^-1 exp(-c^2)), f = phi (1 + a2 S2(c^2)),
S2(x) = x^2/2 - 2x + 1, S3(x) = -x^3/6 + 3x^2/2 - 3x + 1 (d = 2). A pair
c1 = G + g/2, c2 = G - g/2 (G of variance 1/4, g of 1 per component), the
normal n along x, collisions weighted by Theta(g_x) g_x; c1' = c1 - (1 + R)/2 g_x n.

Run by CTest (sonine_2d); exits 1 when a formula differs.
"""
import sys

import sympy as sp

Gx, Gy, gx, gy, R, a2, a3 = sp.symbols("Gx Gy gx gy R a2 a3", real=True)
VARIANCE = {Gx: sp.Rational(1, 4), Gy: sp.Rational(1, 4), gx: 1, gy: 1}


def average(expr):
    """Gaussian average of a polynomial, gx over the half line gx > 0 only."""
    total = 0
    poly = sp.Poly(sp.expand(expr), *VARIANCE)
    for powers, coef in poly.terms():
        term = coef
        for var, k in zip(VARIANCE, powers):
            s2 = VARIANCE[var]
            if var == gx:  # int_0^inf x^k exp(-x^2 / 2) dx / sqrt(2 pi)
                term *= sp.Rational(1, 2) * (2 * s2) ** sp.Rational(k, 2) * sp.gamma(sp.Rational(k + 1, 2)) / sp.sqrt(sp.pi)
            elif k % 2:
                term = 0
            elif k:
                term *= sp.factorial2(k - 1) * s2 ** sp.Rational(k, 2)
        total += term
    return sp.expand(total)


c1 = (Gx + gx / 2, Gy + gy / 2)
c2 = (Gx - gx / 2, Gy - gy / 2)
x1 = c1[0] ** 2 + c1[1] ** 2
x2 = c2[0] ** 2 + c2[1] ** 2
x1_after = (c1[0] - (1 + R) / 2 * gx) ** 2 + c1[1] ** 2


def S2(x):
    return x**2 / 2 - 2 * x + 1


def S3(x):
    return -(x**3) / 6 + sp.Rational(3, 2) * x**2 - 3 * x + 1


def moments(weight):
    """Frequency, d<c1^2>, d<c1^4> per unit of the collision integral."""
    return [average(gx * f * weight) for f in (1, x1_after - x1, x1_after**2 - x1**2)]


failures = []


def check(what, got, want):
    ok = sp.simplify(got - want) == 0
    print(f"{'ok  ' if ok else 'FAIL'} {what}: {sp.factor(got)}")
    if not ok:
        failures.append(what)


freq, d2, d4 = moments(1 + a2 * (S2(x1) + S2(x2)))
f0, f1 = freq.coeff(a2, 0), freq.coeff(a2, 1)
e0, e1 = d2.coeff(a2, 0), d2.coeff(a2, 1)
q0, q1 = d4.coeff(a2, 0), d4.coeff(a2, 1)
check("frequency factor (1 - a2/16)", f1 / f0, sp.Rational(-1, 16))
check("cooling factor (1 + 3 a2/16)", e1 / e0, sp.Rational(3, 16))
check("cooling per collision of a disk, (1 - R^2)/2", -e0 / f0, (1 - R**2) / 2)
# <c^2> = 1, <c^4> = 2 (1 + a2); stationary <c^4>/<c^2>^2: d4 = 4 (1 + a2) d2, to first order in a2.
a2_linear = -(q0 - 4 * e0) / (q1 - 4 * e0 - 4 * e1)
check("a2, first Sonine (van Noije-Ernst, d = 2)", a2_linear,
      16 * (1 - R) * (1 - 2 * R**2) / (9 + 24 * 2 - R * (41 - 8 * 2) + 30 * (1 - R) * R**2))

freq3, d2_3, _ = moments(1 + a3 * (S3(x1) + S3(x2)))
print(f"a3: frequency factor {sp.simplify(freq3.coeff(a3, 1) / freq3.coeff(a3, 0))}, "
      f"cooling factor {sp.simplify(d2_3.coeff(a3, 1) / d2_3.coeff(a3, 0))}")

freq2, d2_2, d4_2 = moments(1 + a2 * (S2(x1) + S2(x2)) + a2**2 * S2(x1) * S2(x2))
for r in (0.9, 0.7, 0.5):
    lin = float(a2_linear.subs(R, r))
    roots = sp.Poly(sp.expand((d4_2 - 4 * (1 + a2) * d2_2).subs(R, r)), a2).nroots()
    full = min((complex(z).real for z in roots if abs(complex(z).imag) < 1e-12), key=lambda z: abs(z - lin))
    rate_lin = (1 - r * r) / 2 * (1 + 3 * lin / 16) / (1 - lin / 16)
    rate_full = float((-d2_2 / freq2).subs({R: r, a2: full}))
    print(f"R = {r}: a2 {lin:+.5f} linear, {full:+.5f} with the a2^2 terms; "
          f"cooling per collision {rate_lin:.5f} -> {rate_full:.5f} ({100 * (rate_full / rate_lin - 1):+.2f} %)")

print(f"{4 - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
