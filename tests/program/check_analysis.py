#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The analysis package's statistics (granulargas_analysis.stats) take their
fits from the library through the binding: they must give what the direct
numpy computations they replaced gave (the report's old weighted log-log
least squares and Gauss-Newton fit of eq. (8)), to round-off, on data with a
known answer, and refuse what the library refuses as NaN. The findings'
analysis (granulargas_analysis.findings), which shares them, imports.

    PYTHONPATH=SHARE/python check_analysis.py
"""
import math
import sys

import numpy as np

from granulargas_analysis import stats


def numpy_wfit(x, y, e):
    lx, ly, w = np.log(x), np.log(y), (y / e) ** 2
    A = np.vstack([np.ones_like(lx), lx]).T
    cov = np.linalg.inv(A.T @ (A * w[:, None]))
    p = cov @ (A.T @ (w * ly))
    chi2 = float(((ly - A @ p) ** 2 * w).sum() / (len(x) - 2))
    return -p[1], math.sqrt(cov[1, 1] * max(1.0, chi2)), chi2


def gauss_newton(R, g, e, p0=(505.045, 130.064, 0.635)):
    p, x, w = np.array(p0, float), np.asarray(R) ** 2, 1 / np.asarray(e) ** 2
    for _ in range(200):
        f = p[0] + p[1] * x ** -p[2]
        J = np.vstack([np.ones_like(x), x ** -p[2], -p[1] * x ** -p[2] * np.log(x)]).T
        step = np.linalg.solve(J.T @ (J * w[:, None]), J.T @ (w * (g - f)))
        p = p + step
        if np.max(np.abs(step / p)) < 1e-12:
            break
    f = p[0] + p[1] * x ** -p[2]
    return p, float((((g - f) / e) ** 2).sum() / (len(x) - 3))


failures = []
rng = np.random.default_rng(3)
x = np.logspace(-2, 1, 40)
e = 0.05 * x ** -1.3 * (1 + rng.random(40))
y = 2.0 * x ** -1.3 * np.exp(0.05 * rng.standard_normal(40))
a, ae, chi2, n = stats.wfit(x, y, e)
b, be, bchi2 = numpy_wfit(x, y, e)
for name, u, v in [("alpha", a, b), ("error", ae, be), ("chi2/dof", chi2, bchi2)]:
    if not abs(u - v) <= 1e-9 * abs(v):
        failures.append(f"wfit {name}: library {u!r}, numpy {v!r}")
s = stats.slope(x, y, 0.1, 5)
m = (x >= 0.1) & (x <= 5)
if not abs(s - np.polyfit(np.log(x[m]), np.log(y[m]), 1)[0]) <= 1e-9:
    failures.append(f"slope {s}")
if not math.isnan(stats.wfit(x[:2], y[:2], e[:2])[0]):
    failures.append("two points gave a fit")
R = np.array([0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5])
g = 505 + 130 * R ** (-2 * 0.635) * (1 + 0.01 * rng.standard_normal(len(R)))
ge = 0.01 * g
p, c2 = stats.collision_rate_fit(R, g, ge)
q, d2 = gauss_newton(R, g, ge)
if not (np.allclose(p, q, rtol=1e-6) and abs(c2 - d2) <= 1e-6 * d2):
    failures.append(f"eq. (8): library {p}, {c2}; Gauss-Newton {q}, {d2}")
# The relaxation fit recovers a known E_inf + A exp(-b t) from a noisy series.
t = np.arange(0, 40.0001, 0.05)
E = 1.2e-3 + 4.4e-4 * np.exp(-0.5 * t) + 1e-6 * rng.standard_normal(len(t))
Ei, A, b = stats.relaxation_fit(t, E, 0, 20)
if not (abs(b / 0.5 - 1) < 0.02 and abs(Ei / 1.2e-3 - 1) < 1e-3 and abs(A / 4.4e-4 - 1) < 0.02):
    failures.append(f"relaxation fit: E_inf {Ei}, A {A}, b {b} (wanted 1.2e-3, 4.4e-4, 0.5)")
# The verdict rule (verdicts.py): the rounding allowance, the threshold, the marginal band, the seeds.
from granulargas_analysis import verdicts  # noqa: E402

if abs(verdicts.rounding("1.21e-3") - 0.005 / 1.21) > 1e-12 or abs(verdicts.rounding("2438") - 0.5 / 2438) > 1e-15:
    failures.append("verdicts: rounding of the printed value")
v = verdicts.Verdict("x", [1.0, 1.2, 0.8, 1.1], 1.0, rel=0.0, why="test")
if not (v.agrees and not v.marginal and v.short().startswith("agrees")):
    failures.append(f"verdicts: a value on its reference: {v.short()}")
e = np.std([1.0, 1.2, 0.8, 1.1], ddof=1) / 2
w = verdicts.Verdict("x", [1.0, 1.2, 0.8, 1.1], 1.025 - 2 * e, rel=0.0, why="test")  # 1.0 of the threshold
if not (w.marginal and abs(w.q - 1) < 1e-9 and w.decide and w.decide > 4 and "marginal" in w.short()):
    failures.append(f"verdicts: a deviation at the threshold is marginal with seeds to decide: {w.short()}")
far = verdicts.Verdict("x", [1.0, 1.2, 0.8, 1.1], 3.0, rel=0.0, why="test")
if far.agrees or far.marginal:
    failures.append(f"verdicts: a deviation of many errors: {far.short()}")
# The findings' sections share these statistics: every module imports, and each section is named.
# The --quick bands' k: Student's t quantiles at two-sided P = 1e-4 (scipy.stats.t.ppf(1 - 5e-5, dof)).
for dof, want in [(1, 6366.197671315), (3, 28.000129986), (15, 5.239088212), (31, 4.460989139), (159, 3.991572473)]:
    if abs(stats.t_quantile(1e-4, dof) / want - 1) > 1e-8:
        failures.append(f"stats.t_quantile(1e-4, {dof}) = {stats.t_quantile(1e-4, dof)}, not {want}")
if abs(stats.t_two_sided(1.959963985, 10 ** 7) - 0.05) > 1e-6:
    failures.append("stats.t_two_sided: not the normal limit")

from granulargas_analysis.findings import report  # noqa: E402

if sorted(report.SECTIONS) != sorted(report.TITLES):
    failures.append(f"findings: sections {sorted(report.SECTIONS)} against titles {sorted(report.TITLES)}")
if failures:
    sys.exit("\n".join(failures))
print(f"analysis fits: ok (alpha {a:.6f} +- {ae:.2g}; eq. (8) c = {p[2]:.6f})")
