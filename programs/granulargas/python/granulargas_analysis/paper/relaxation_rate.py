# SPDX-License-Identifier: GPL-3.0-or-later
"""Fig. 1's b' as the paper could have measured it: one run, E(t) fitted by
E_inf + A exp(-b' t) with all three free, over a window the paper does not
state. Here: the distribution of single-run fits from either start, the
estimator (mean or median of single-run fits, or one fit of the seed-mean
curve) and the window, each stated, and the verdicts that follow."""
import numpy as np

from ..stats import mean_err, relaxation_fit
from .context import PAPER

WINDOWS = [(0.0, 10.0), (0.0, 20.0), (0.0, 40.0)]
MAIN = (0.0, 20.0)  # the library's fit in scenes/relaxation.toml
STARTS = {"above": "E0 = E_inf + A = 1.652e-3 (the caption's)", "below": "E0 = E_inf - A = 0.768e-3"}


def single_fits(runs, lo, hi):
    return [relaxation_fit(r["time"], r["energy"], lo, hi)[2] for r in runs]


def mean_curve_fit(runs, lo, hi):
    t = np.array(runs[0]["time"])
    return relaxation_fit(t, np.mean([r["energy"] for r in runs], 0), lo, hi)[2]


def spread(v):
    """'median m, 16-84 % [a, b], range [lo, hi]' of single-run values."""
    q = np.percentile(v, [16, 50, 84])
    return f"median {q[1]:.3f}, 16-84 % [{q[0]:.3f}, {q[2]:.3f}], range [{min(v):.3f}, {max(v):.3f}]"


def analyse(ctx):
    """Per start: the single-run fits per window, the mean-curve fits, the library's own fits."""
    out = {}
    for tag in STARTS:
        runs = ctx.runs(f"fig1_{tag}")
        if not runs:
            continue
        lib = [1 / r["fit_tau"][0] for r in runs if r["fit_tau"] and r["fit_tau"][0]]
        win = {w: single_fits(runs, *w) for w in WINDOWS}
        curve = {w: mean_curve_fit(runs, *w) for w in WINDOWS}
        agree = max(abs(a / b - 1) for a, b in zip(win[MAIN], lib)) if len(lib) == len(runs) else float("nan")
        out[tag] = dict(lib=lib, win=win, curve=curve, agree=agree, n=len(runs))
    return out


def verdicts(ctx, res):
    """The verdicts on b': each start's single runs against 0.38 (could one run give it?) and their mean; and
    the paper's claim that tau does not depend on the initial state."""
    parts = []
    for tag, r in res.items():
        v = r["win"][MAIN]
        one = ctx.verdict(f"b', one run from {tag}, window [0, 20]", v, PAPER["b"], single=True)
        mean = ctx.verdict(f"b', mean of single-run fits from {tag}, window [0, 20]", v, PAPER["b"])
        parts.append(f"from {tag}: a single run {one}; the mean of {r['n']} {mean}")
    if len(res) == 2:
        d = np.array(res["above"]["win"][MAIN]) - np.mean(res["below"]["win"][MAIN])
        parts.append("tau independent of the start (the text): " +
                     ctx.verdict("b' from above minus b' from below", list(d), 0.0, printed="0", rel=0.0,
                                 why="the paper's claim: tau does not depend on the initial state"))
    return "; ".join(parts)


def row_and_text(ctx, b_lin, b_ens):
    """The summary row and the paragraph on b'."""
    res = analyse(ctx)
    if not res:
        return None
    verdict = verdicts(ctx, res)
    ours = "; ".join(f"from {STARTS[t]}: single runs {spread(r['win'][MAIN])}, mean {mean_err(r['win'][MAIN])[0]:.3f} "
                     f"+- {mean_err(r['win'][MAIN])[1]:.2g} ({r['n']})" for t, r in res.items())
    ctx.row("b', relaxation rate of E(t): single-run fits of E_inf + A exp(-b' t), all three free, on t in [0, 20]",
            "0.38 (one run from E_inf + A, window not stated; tau = 2.63 in the text)", ours,
            f"{b_lin:.3f} (linearised energy balance), {b_ens:.3f} (Enskog)", "40 time units per run", verdict)
    win = "; ".join(f"from {t}: " + ", ".join(
        f"[{a:g}, {b:g}]: median {np.median(r['win'][(a, b)]):.3f}, mean curve {r['curve'][(a, b)]:.3f}"
        for a, b in WINDOWS) for t, r in res.items())
    agree = max(r["agree"] for r in res.values())
    return (f"b' as the paper could have measured it: one run, fitted by E_inf + A exp(-b' t) with E_inf, A and b' "
            f"free, over a window the paper does not state. The estimator here is each run's own fit (numpy least "
            f"squares; on [0, 20] it reproduces the library's fit of each run within {agree * 100:.2g} %), and the "
            f"verdicts compare the paper's 0.38 both with one run's spread (could a single run give it?) and with "
            f"the mean of the runs. The verdicts: {verdict}. On t in [0, 20] the single runs give " +
            "; ".join(f"from {STARTS[t]}: {spread(r['win'][MAIN])}" for t, r in res.items()) +
            f". The window and the estimator move b': {win}. " + order_text(res, b_lin))


def order_text(res, b_lin):
    """What the two starts say against each other and against 0.38, from the medians per window."""
    if len(res) < 2:
        return ""
    med = {t: [np.median(r["win"][w]) for w in WINDOWS] for t, r in res.items()}
    a, b = med["above"], med["below"]
    faster = all(x > y for x, y in zip(a, b))
    above = ("faster than 0.38 on every window" if all(x > PAPER["b"] for x in a) else
             "faster than 0.38 on some windows, not all" if any(x > PAPER["b"] for x in a) else
             "no faster than 0.38 on any window")
    return (f"The paper's own start (the caption's E(0) = E_inf + A) relaxes {above} (medians of single runs); "
            + ("a start as far below relaxes slower on every window, so tau depends on the initial state, against "
               "the text: the nonlinear E^(3/2) loss relaxes a hot start faster than a cold one, and the linearised "
               f"energy balance ({b_lin:.3f}) lies between the two" if faster else
               "the start below is not slower on every window") + " (FINDINGS §7 has longer windows).")
