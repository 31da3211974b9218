# SPDX-License-Identifier: GPL-3.0-or-later
"""Statistics shared by the report and the findings.

Every "+-" is the standard error of the mean over independent runs (seeds)
unless a line says otherwise. Power-law fits are the library's own
(gg_fit_power_law through the granulargas binding: weighted least squares of
log y on log x with weights from the given errors), with the error scaled by
sqrt(chi^2/dof) when that exceeds 1; the collision-rate form of Fig. 2 is
gg_fit_collision_rate. Fits the library has no function for (several
regressors) are numpy least squares here.
"""
import math

import numpy as np


def binding():
    """The granulargas binding (imported when a fit needs it: the figures of a run do not)."""
    import granulargas
    return granulargas


def mean_err(v):
    """(mean, its standard error, n) over the finite values of v; error NaN for one value."""
    v = np.asarray([x for x in v if x is not None and np.isfinite(x)], float)
    if len(v) == 0:
        return float("nan"), float("nan"), 0
    if len(v) == 1:
        return float(v[0]), float("nan"), 1
    return float(v.mean()), float(v.std(ddof=1) / math.sqrt(len(v))), len(v)


def pm(v, digits=3, scale=1.0):
    """'mean +- error (n)' of a list of values, or of a (mean, error, n) tuple."""
    m, e, n = mean_err(np.asarray(v, float) * scale) if not isinstance(v, tuple) else v
    if not np.isfinite(e):
        return f"{m:.{digits}g} (1 run, no error)"
    return f"{m:.{digits}g} +- {e:.2g} ({n})"


def power_law(x, y, e=None):
    """The library's fit y = c x^p (gg_fit_power_law) on the points with x, y > 0 (and e > 0):
    (c, p, error of p, chi2/dof, n). The error of a weighted fit is scaled by sqrt(chi2/dof)
    when that exceeds 1 (an unweighted fit's already comes from the scatter). NaNs with fewer
    than 3 points."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    m = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    if e is not None:
        e = np.asarray(e, float)
        m &= np.isfinite(e) & (e > 0)
    n = int(m.sum())
    if n < 3:
        return float("nan"), float("nan"), float("nan"), float("nan"), n
    gg = binding()
    try:
        f = gg.fit_power_law(x[m], y[m], None if e is None else e[m])
    except gg.GranularGasError:
        return float("nan"), float("nan"), float("nan"), float("nan"), n
    err = f.errors[1] * (math.sqrt(max(1.0, f.chi2_dof)) if e is not None else 1.0)
    return float(f.params[0]), float(f.params[1]), float(err), float(f.chi2_dof), n


def wfit(x, y, e, lo=-np.inf, hi=np.inf):
    """Weighted power-law fit y ~ x^-a on lo <= x <= hi: (a, error, chi2/dof, n)."""
    x, y, e = (np.asarray(v, float) for v in (x, y, e))
    m = (x >= lo) & (x <= hi)
    c, p, err, chi2, n = power_law(x[m], y[m], e[m])
    return -p, err, chi2, n


def slope(f, S, lo, hi):
    """The unweighted log-log slope of S(f) on lo <= f <= hi (the library's fit), NaN with
    fewer than 3 points."""
    f, S = np.asarray(f, float), np.asarray(S, float)
    m = (f >= lo) & (f <= hi)
    return power_law(f[m], S[m])[1]


def lin_fit(X, y, w):
    """Weighted linear least squares y ~ X p: (p, covariance, chi2/dof)."""
    X, y, w = np.asarray(X, float), np.asarray(y, float), np.asarray(w, float)
    cov = np.linalg.inv(X.T @ (X * w[:, None]))
    p = cov @ (X.T @ (w * y))
    chi2 = float(((y - X @ p) ** 2 * w).sum() / max(1, len(y) - X.shape[1]))
    return p, cov, chi2


def collision_rate_fit(R, gamma, err):
    """The library's fit of the paper's eq. (8), gamma = gamma0 + gamma1 / (1 - eps)^c with
    eps = 1 - R^2 (gg_fit_collision_rate), weighted by err: ([gamma0, gamma1, c], chi2/dof)."""
    R = np.asarray(R, float)
    f = binding().fit_collision_rate(1 - R * R, np.asarray(gamma, float), np.asarray(err, float))
    return np.asarray(f.params), float(f.chi2_dof)


def periodogram(x, dt):
    """Hann-windowed periodogram of x (spacing dt), mean removed, DC dropped: (f, P), one-sided,
    sum P df = variance."""
    x = np.asarray(x, float)
    m = len(x)
    w = 0.5 - 0.5 * np.cos(2 * math.pi * np.arange(m) / m)
    F = np.fft.rfft((x - x.mean()) * w)
    P = 2 * dt * np.abs(F[1:m // 2 + 1]) ** 2 / (w * w).sum()
    return np.arange(1, m // 2 + 1) / (m * dt), P


def relaxation_fit(t, E, lo=0.0, hi=np.inf):
    """Least-squares fit E = E_inf + A exp(-b t) on lo <= t <= hi (the paper's eq. (7)): (E_inf, A, b).
    For each b the best (E_inf, A) is linear; b minimises the residual, on a log grid then by golden
    section. (The library fits the same form inside its energy measurement; the binding does not
    expose that fit for a series.)"""
    t, E = np.asarray(t, float), np.asarray(E, float)
    m = (t >= lo) & (t <= hi) & np.isfinite(E)
    t, E = t[m], E[m]

    def resid(b):
        X = np.vstack([np.ones_like(t), np.exp(-b * t)]).T
        p, res, *_ = np.linalg.lstsq(X, E, rcond=None)
        return float(((X @ p - E) ** 2).sum()), p

    grid = np.logspace(-2, 1.5, 141)
    i = int(np.argmin([resid(b)[0] for b in grid]))
    a, c = math.log(grid[max(i - 1, 0)]), math.log(grid[min(i + 1, len(grid) - 1)])
    g = (math.sqrt(5) - 1) / 2
    for _ in range(60):
        x1, x2 = c - g * (c - a), a + g * (c - a)
        if resid(math.exp(x1))[0] < resid(math.exp(x2))[0]:
            c = x2
        else:
            a = x1
    b = math.exp(0.5 * (a + c))
    p = resid(b)[1]
    return float(p[0]), float(p[1]), b


def _betacf(a, b, x):
    """The continued fraction of the incomplete beta function (modified Lentz)."""
    tiny, qab, qap, qam = 1e-300, a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 400):
        for num in (m * (b - m) * x / ((qam + 2 * m) * (a + 2 * m)),
                    -(a + m) * (qab + m) * x / ((a + 2 * m) * (qap + 2 * m))):
            d = 1.0 + num * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + num / c
            c = c if abs(c) > tiny else tiny
            h *= d * c
        if abs(d * c - 1.0) < 1e-15:
            break
    return h


def betainc(a, b, x):
    """The regularised incomplete beta function I_x(a, b), 0 <= x <= 1."""
    if x <= 0.0 or x >= 1.0:
        return 0.0 if x <= 0.0 else 1.0
    ln = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)
    if x < (a + 1.0) / (a + b + 2.0):
        return math.exp(ln) * _betacf(a, b, x) / a
    return 1.0 - math.exp(ln) * _betacf(b, a, 1.0 - x) / b


def t_two_sided(k, dof):
    """P(|t| > k) for Student's t with dof degrees of freedom."""
    return betainc(0.5 * dof, 0.5, dof / (dof + k * k))


def t_quantile(p, dof):
    """The k with P(|t| > k) = p for Student's t with dof degrees of freedom (bisection)."""
    lo, hi = 0.0, 1.0
    while t_two_sided(hi, dof) > p:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if t_two_sided(mid, dof) > p else (lo, mid)
    return 0.5 * (lo + hi)
