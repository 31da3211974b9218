# SPDX-License-Identifier: GPL-3.0-or-later
"""The analysis of bench/peers/sweep.py's results: every number of the
table, the figure and the section of docs/performance.md comes from here.
Run through `sweep.py --stage report`."""
import math
import os
import re
import subprocess

import numpy as np
from scipy.optimize import curve_fit

import peers_runs as pr
import sweep

FIG_DIR = os.path.join(pr.HERE, "..", "..", "docs", "figures")
BEGIN, END = "<!-- bench/peers: begin -->", "<!-- bench/peers: end -->"
S_A = 20          # steps per contact of sweep A


def mean_err(values):
    v = np.asarray(values, float)
    return v.mean(), v.std(ddof=1) / math.sqrt(len(v))


def group(rows, *keys):
    out = {}
    for r in rows:
        out.setdefault(tuple(r["k_" + k] for k in keys), []).append(r)
    return out


class EnergyOfR:
    """granulargas's exact E(R): ln E quadratic in R - 0.8, weighted fit
    through the references (errors over replicas, scaled up by chi^2/dof
    when it exceeds 1)."""

    def __init__(self, gg_rows):
        ref = group([r for r in gg_rows if r["k_kind"] == "reference"], "R")
        self.points = []
        for (R,), rows in sorted(ref.items()):
            E, err = mean_err([r["E_cv"] for r in rows])
            self.points.append((R, E, err, len(rows)))
        R, E, err, _ = map(np.array, zip(*self.points))
        x, y, s = R - 0.8, np.log(E), err / E
        X = np.stack([np.ones_like(x), x, x * x], axis=1)
        W = 1.0 / s ** 2
        C = np.linalg.inv(X.T @ (X * W[:, None]))
        self.c = C @ (X.T @ (W * y))
        self.chi2 = float(np.sum(W * (y - X @ self.c) ** 2))
        self.dof = len(x) - 3
        self.C = C * max(1.0, self.chi2 / self.dof)

    def __call__(self, R):
        """(E, relative error) at restitution R."""
        v = np.array([1.0, R - 0.8, (R - 0.8) ** 2])
        return math.exp(v @ self.c), math.sqrt(v @ self.C @ v)

    def slope(self):
        return self.c[1]     # d ln E / dR at 0.8


def pair_table(pair_rows):
    t = {}
    for r in pair_rows:
        t[(r["k_tc"], round(r["k_tc"] / r["k_dt"]), r["k_mode"])] = r
    return t


def lammps_rows(lmp_rows, pairs, eofr):
    """One row per LAMMPS setting, deviations against granulargas's E(R) at
    R = 0.8 (nominal), at the head-on restitution the DEM realises, and at
    the energy-equivalent restitution of gas-like impacts."""
    out = []
    E08, e08 = eofr(0.8)
    for (tc, k), rows in group(lmp_rows, "tc", "k").items():
        s = round(tc * k / pr.T)
        head, gas = pairs[(tc, s, "head-on")], pairs[(tc, s, "gas")]
        E, err = mean_err([r["E_cv"] for r in rows])
        Ep, errp = mean_err([r["E"] for r in rows])
        row = {"tc": tc, "k": k, "dt": pr.T / k, "s": s, "n": len(rows),
               "time": sum(r["k_span"] for r in rows), "E": E, "err": err / E,
               "err_plain": errp / Ep, "e_head": head["e_rms"], "e_head_sd": head["e_sd"],
               "e_gas": gas["e_energy"], "duration": gas["duration"],
               "cpu": float(np.median([r["cpu"] / r["sim_time"] for r in rows])),
               "cpu_total": sum(r["cpu"] for r in rows)}
        row["a2"], row["a2_err"] = mean_err([r["a2"] for r in rows])
        pairs_m, pairs_e = mean_err([r["pairs"] for r in rows])
        row["rate"], row["rate_err"] = pairs_m / gas["duration"], pairs_e / gas["duration"]
        row["in_contact"] = 2.0 * pairs_m / pr.N
        for name, R in (("nom", 0.8), ("real", head["e_rms"]), ("bin", gas["e_energy"])):
            Eg, eg = eofr(R)
            row["d_" + name] = E / Eg - 1.0
            row["s_" + name] = math.hypot(err / E, eg)
        row["d_R"] = eofr(head["e_rms"])[0] / E08 - 1.0          # step -> restitution
        row["d_obl"] = eofr(gas["e_energy"])[0] / eofr(head["e_rms"])[0] - 1.0
        out.append(row)
    return sorted(out, key=lambda r: (-r["tc"], r["k"]))


def fit_power(rows, key):
    """d = A tc^p over sweep A (weighted by the statistical errors), and
    d = A tc with p = 1; returns both with chi^2."""
    a = [r for r in rows if r["s"] == S_A]
    tc = np.array([r["tc"] for r in a])
    d = np.array([r["d_" + key] for r in a])
    s = np.array([r["s_" + key] for r in a])
    popt, pcov = curve_fit(lambda x, A, p: A * x ** p, tc, d, p0=(d[0] / tc[0], 1.0), sigma=s,
                           absolute_sigma=True)
    chi2 = float(np.sum(((d - popt[0] * tc ** popt[1]) / s) ** 2))
    A1 = float(np.sum(d * tc / s ** 2) / np.sum(tc ** 2 / s ** 2))
    A1e = float(1.0 / math.sqrt(np.sum(tc ** 2 / s ** 2)))
    chi1 = float(np.sum(((d - A1 * tc) / s) ** 2))
    return {"A": popt[0], "p": popt[1], "cov": pcov, "chi2": chi2, "dof": len(tc) - 2,
            "A1": A1, "A1_err": A1e, "chi2_1": chi1, "dof_1": len(tc) - 1}


def cpu_model(rows):
    """CPU s per simulated time unit = a + b k (k steps per kick period)."""
    k = np.array([r["k"] for r in rows], float)
    c = np.array([r["cpu"] for r in rows])
    b, a = np.polyfit(k, c, 1)
    return a, b


def head_on_curve(pairs):
    """Head-on rms restitution against steps per contact (tc = TC_B)."""
    pts = sorted((s, r["e_rms"]) for (tc, s, mode), r in pairs.items()
                 if mode == "head-on" and abs(tc - sweep.TC_B) < 1e-12)
    return np.array(pts)


def cost_at(model, tc, s):
    """CPU s per time unit at contact duration tc and s steps per contact,
    the step rounded down to a divisor of T (k = ceil(s T / tc))."""
    a, b = model
    k = max(1, math.ceil(s * pr.T / tc - 1e-9))
    return a + b * k, k


def draws(fit, n=4000, seed=7):
    rng = np.random.default_rng(seed)
    return rng.multivariate_normal([fit["A"], fit["p"]], fit["cov"], n)


def cost_realised(fit, model, eps):
    """Extrapolated cost for systematic error eps with the restitution as
    realised (a user who tunes the nominal e): tc from d = A tc^p at
    S_A steps per contact; the 16-84 % range from the fit's covariance."""
    tc = (eps / fit["A"]) ** (1.0 / fit["p"])
    c, k = cost_at(model, tc, S_A)
    spread = []
    for A, p in draws(fit):
        if A > 0 and p > 0:
            spread.append(cost_at(model, (eps / A) ** (1.0 / p), S_A)[0])
    lo, hi = np.percentile(spread, [16, 84])
    return {"tc": tc, "k": k, "cost": c, "lo": lo, "hi": hi}


def cost_nominal(fit, model, eofr, curve, eps):
    """Extrapolated cost with the nominal e = 0.8: |d_R(s)| + A tc^p <= eps
    (no credit for the two cancelling), over steps per contact s >= 10 of
    the head-on curve; the cheapest."""
    E08 = eofr(0.8)[0]
    best = None
    for s, e in curve:
        if s < 10:
            continue
        left = eps - abs(eofr(e)[0] / E08 - 1.0)
        if left <= 0:
            continue
        tc = (left / fit["A"]) ** (1.0 / fit["p"])
        c, k = cost_at(model, tc, s)
        if best is None or c < best["cost"]:
            best = {"s": int(s), "tc": tc, "k": k, "cost": c, "d_R": eofr(e)[0] / E08 - 1.0}
    return best


def measured(rows, key, eps):
    """The cheapest measured setting whose |deviation| + 2 sigma <= eps."""
    ok = [r for r in rows if abs(r["d_" + key]) + 2.0 * r["s_" + key] <= eps]
    return min(ok, key=lambda r: r["cpu"]) if ok else None


def lammps_info():
    try:
        out = subprocess.run(["lmp", "-h"], capture_output=True, text=True).stdout
    except OSError:
        return "LAMMPS (version unknown)"
    m = re.search(r"Simulator - (.+)", out)
    return "LAMMPS " + (m.group(1).strip() if m else "(version unknown)")


def gg_version(build):
    path = os.path.join(build, "include", "granulargas", "version.h")
    with open(path) as f:
        m = re.search(r'GG_VERSION_STRING\s+"([^"]+)"', f.read())
    return m.group(1) if m else "unknown"


def add_spring(rows, spring_rows):
    """The springs' energy as a fraction of E, where measured; what of the
    rest it does not explain (E counts kinetic energy only)."""
    by = group(spring_rows, "tc", "k")
    for r in rows:
        sp = by.get((r["tc"], r["k"]))
        if not sp:
            continue
        r["spring"], r["spring_err"] = mean_err([x["spring"] / x["E"] for x in sp])
        r["spring_n"] = len(sp)
        r["d_rest"] = (1.0 + r["d_bin"]) * (1.0 + r["spring"]) - 1.0


def main(a, pairs_store, gg_store, lmp_store, spring_store):
    import report_doc
    pairs = pair_table(pairs_store.rows)
    eofr = EnergyOfR(gg_store.rows)
    rows = lammps_rows(lmp_store.rows, pairs, eofr)
    add_spring(rows, spring_store.rows)
    fits = {k: fit_power(rows, k) for k in ("real", "bin")}
    model = cpu_model(rows)
    curve = head_on_curve(pairs)
    costs = {}
    for eps in (0.01, 0.001):
        costs[eps] = {"realised": cost_realised(fits["real"], model, eps),
                      "nominal": cost_nominal(fits["real"], model, eofr, curve, eps),
                      "measured_real": measured(rows, "real", eps),
                      "measured_nom": measured(rows, "nom", eps)}
    ctx = report_doc.Context(a=a, pairs=pairs, eofr=eofr, rows=rows, fits=fits, model=model,
                             gg_rows=gg_store.rows, lmp_rows=lmp_store.rows, curve=curve,
                             spring_rows=spring_store.rows,
                             costs=costs, lammps=lammps_info(), version=gg_version(a.build))
    report_doc.write_data(ctx, os.path.join(FIG_DIR, "dem_peers.txt"))
    report_doc.figure(ctx, os.path.join(FIG_DIR, "dem_peers.svg"))
    text = report_doc.section(ctx)
    with open(os.path.join(pr.HERE, "results", "section.md"), "w") as f:
        f.write(text)
    report_doc.update_doc(a.doc, text, BEGIN, END)
    print(text)
