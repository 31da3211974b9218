# SPDX-License-Identifier: GPL-3.0-or-later
"""The outputs of bench/peers/report.py: the data file, the figure and the
section of docs/performance.md. Numbers only ever come from the context
report.py computed."""
import json
import math
import os
import types

import numpy as np

import peers_runs as pr
import sweep


def Context(**kw):
    ctx = types.SimpleNamespace(**kw)
    ref = [r for r in ctx.gg_rows if r["k_kind"] == "reference" and r["k_R"] == 0.8]
    ctx.gg = {"n": len(ref), "time": sum(r["k_span"] for r in ref),
              "cpu": float(np.median([r["cpu"] / r["sim_time"] for r in ref]))}
    for key in ("E_cv", "a2", "rate"):
        v = np.array([r[key] for r in ref])
        ctx.gg[key] = (v.mean(), v.std(ddof=1) / math.sqrt(len(v)))
    plain = np.array([r["E"] for r in ref])
    ctx.gg["err_plain"] = plain.std(ddof=1) / math.sqrt(len(plain)) / plain.mean()
    return ctx


def pct(x, digits=2):
    return f"{100.0 * x:+.{digits}f} %"


def pm_pct(x, s, digits=2):
    return f"{100.0 * x:+.{digits}f} ± {100.0 * s:.{digits}f} %"


def write_data(ctx, path):
    cols = ["tc", "dt", "s", "n", "time", "E", "err", "err_plain", "e_head", "e_gas", "d_nom",
            "s_nom", "d_real", "s_real", "d_bin", "s_bin", "d_R", "d_obl", "rate", "rate_err",
            "a2", "a2_err", "in_contact", "cpu"]
    with open(path, "w") as f:
        f.write("# bench/peers/sweep.py: soft-sphere DEM (LAMMPS gran/hooke) against "
                "granulargas, Fig. 1 system, rotation off, m = 2.\n"
                "# tc, dt: contact duration, time step (time units); s = tc/dt; n replicas of "
                "`time` (total time units measured); E: kinetic energy per disk (1/2) m <v^2>, "
                "m = 2; err: its relative error over replicas (control variate; err_plain: plain "
                "mean); e_head: head-on restitution realised (rms over impact phases); e_gas: "
                "energy-equivalent restitution of gas-like impacts; d_nom, d_real, d_bin: "
                "E / E_granulargas(R) - 1 at R = 0.8, e_head, e_gas, with s_*: their errors; "
                "d_R, d_obl: the parts from e_head and e_gas; rate: collisions per unit time, "
                "whole system (mean number of touching pairs over the mean contact duration); in_contact: fraction of "
                "disks touching at a kick; cpu: CPU s per simulated time unit (median)\n")
        f.write("\t".join(cols) + "\n")
        for r in ctx.rows:
            f.write("\t".join(f"{r[c]:.6g}" for c in cols) + "\n")
        g = ctx.gg
        f.write(f"# granulargas R = 0.8: E = {g['E_cv'][0]:.7e} +- {g['E_cv'][1]:.1e}, rate = "
                f"{g['rate'][0]:.2f} +- {g['rate'][1]:.2f}, a2 = {g['a2'][0]:.5f} +- "
                f"{g['a2'][1]:.5f}, cpu = {g['cpu']:.5f} s per time unit, {g['n']} replicas\n")


def _points(ax, rows, key, xkey="tc", **kw):
    """|d| on log axes; a deviation within 2 sigma of zero as an upper limit."""
    x = np.array([r[xkey] for r in rows])
    d = np.array([r["d_" + key] for r in rows])
    s = np.array([r["s_" + key] for r in rows])
    sig = np.abs(d) > 2 * s
    label = kw.pop("label")
    ax.errorbar(x[sig], 100 * np.abs(d[sig]), yerr=100 * s[sig], fmt=kw.pop("fmt"), label=label,
                capsize=2, **kw)
    if np.any(~sig):
        ax.errorbar(x[~sig], 100 * (np.abs(d[~sig]) + 2 * s[~sig]), yerr=0.3 * 100 *
                    (np.abs(d[~sig]) + 2 * s[~sig]), uplims=True, fmt="none", **kw)


def _error_axes(ax, xlabel, title):
    """Labels of a panel of |deviation| in %, with the 1 % and 0.1 % lines."""
    for eps in (1.0, 0.1):
        ax.axhline(eps, color="grey", lw=0.5, ls=":")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("|E_DEM / E_exact - 1| (%)")
    ax.set_title(title)


def _panel_restitution(ax, ctx):
    c = ctx.curve
    ax.semilogx(c[:, 0], c[:, 1], "o-", ms=3, label="head-on (rms over impact phase)")
    ax.axhline(0.8, color="k", lw=0.6)
    ax.set_xlabel("steps per contact tc / dt")
    ax.set_ylabel("restitution realised by gran/hooke (nominal 0.8)")
    ax.set_title("(a) two-particle test")
    ax.legend(fontsize=8)


def _panel_tc(ax, ctx, a):
    _points(ax, a, "real", fmt="o", color="C0", label="vs granulargas at the head-on e realised")
    _points(ax, a, "nom", fmt="s", color="C1", mfc="none", label="vs granulargas at R = 0.8")
    _points(ax, a, "bin", fmt="^", color="C2", label="vs granulargas at the gas-impact e")
    f = ctx.fits["real"]
    x = np.geomspace(3e-4, 0.05, 50)
    ax.loglog(x, 100 * f["A"] * x ** f["p"], "C0--", lw=0.8,
              label=f"fit: {100 * f['A']:.3g} % x tc^{f['p']:.2f}")
    _error_axes(ax, "contact duration tc (time units; 20 steps per contact)",
                "(b) systematic error in E")
    ax.legend(fontsize=7)


def _panel_cost(ax, ctx, a):
    b = [r for r in ctx.rows if abs(r["tc"] - sweep.TC_B) < 1e-12 and r["s"] != 20]
    for rows, name, cr, cn in ((a, "A: tc at 20 steps", "C0", "C1"),
                               (b, "B: steps at tc = 0.01", "C3", "C4")):
        if rows:
            _points(ax, rows, "real", "cpu", fmt="o", color=cr,
                    label=f"vs exact at realised e, {name}")
            _points(ax, rows, "nom", "cpu", fmt="s", color=cn, mfc="none",
                    label=f"vs exact at R = 0.8, {name}")
    f = ctx.fits["real"]
    tcs = np.geomspace(2e-4, 0.04, 60)
    ax.loglog([ctx.model[0] + ctx.model[1] * 20 * pr.T / t for t in tcs],
              100 * f["A"] * tcs ** f["p"], "C0--", lw=0.8, label="fit, extrapolated")
    ax.axvline(ctx.gg["cpu"], color="k", lw=1.0)
    ax.text(ctx.gg["cpu"] * 1.1, 2.0, "granulargas:\nexact (no systematic\nerror)", fontsize=8)
    _error_axes(ax, "CPU s per simulated time unit (shared machine)", "(c) error against cost")
    ax.legend(fontsize=6.5)


def figure(ctx, path):
    import matplotlib
    matplotlib.use("Agg")
    matplotlib.rcParams["svg.hashsalt"] = "dem_peers"  # the same file for the same numbers
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.3))
    a = [r for r in ctx.rows if r["s"] == 20]
    _panel_restitution(ax[0], ctx)
    _panel_tc(ax[1], ctx, a)
    _panel_cost(ax[2], ctx, a)
    fig.tight_layout()
    fig.savefig(path, metadata={"Date": None})
    fig.savefig(os.path.join(ctx.a.work, "dem_peers.png"), dpi=80)
    plt.close(fig)


def update_doc(path, text, begin, end):
    """Replace the block between the markers, or append it at the end."""
    with open(path) as f:
        doc = f.read()
    block = f"{begin}\n{text.rstrip()}\n{end}\n"
    if begin in doc and end in doc:
        i, j = doc.index(begin), doc.index(end) + len(end)
        doc = doc[:i] + block.rstrip("\n") + doc[j:]
    else:
        doc = doc.rstrip("\n") + "\n\n" + block
    with open(path, "w") as f:
        f.write(doc)


def section(ctx):
    import report_text
    return report_text.text(ctx)


def kick_check(ctx):
    with open(os.path.join(ctx.a.results, "kick_check.json")) as f:
        return json.load(f)
