# SPDX-License-Identifier: GPL-3.0-or-later
"""The text of the section "Against soft-sphere DEM (LAMMPS)" of
docs/performance.md, every number from bench/peers/report.py's context."""
import math

import numpy as np

import peers_runs as pr
import report_doc as rd
import sweep


def e3(x, err):
    """Energy and error in units of 1e-3."""
    return f"{1e3 * x:.4f} ± {1e3 * err:.4f}"


def main_table(ctx):
    lines = ["| tc | dt | tc/dt | e realised, head-on (sd over phases) | replicas x time | "
             "E (10^-3), m = 2 | vs exact at R = 0.8 (nominal) | vs exact at realised e | "
             "collisions per time unit | a2 | disks touching at a kick | CPU s per time unit |",
             "|" + "---|" * 12]
    for r in ctx.rows:
        lines.append(
            f"| {r['tc']:g} | {r['dt']:.4g} | {r['s']} | {r['e_head']:.5f} ({r['e_head_sd']:.4f}) "
            f"| {r['n']} x {r['time'] / r['n']:g} | {e3(r['E'], r['E'] * r['err'])} | "
            f"{rd.pm_pct(r['d_nom'], r['s_nom'])} | {rd.pm_pct(r['d_real'], r['s_real'])} | "
            f"{r['rate']:.1f} ± {r['rate_err']:.1f} | {r['a2']:+.4f} ± {r['a2_err']:.4f} | "
            f"{100 * r['in_contact']:.2f} % | {r['cpu']:.4f} |")
    g = ctx.gg
    lines.append(
        f"| granulargas (exact) | - | - | 0.8 | {g['n']} x {g['time'] / g['n']:g} | "
        f"{e3(*g['E_cv'])} | 0 | 0 | {g['rate'][0]:.1f} ± {g['rate'][1]:.1f} | "
        f"{g['a2'][0]:+.4f} ± {g['a2'][1]:.4f} | 0 | {g['cpu']:.4f} |")
    return "\n".join(lines)


def decomposition_table(ctx):
    lines = ["| tc | tc/dt | e head-on | e gas impacts | total, vs R = 0.8 | from e head-on "
             "(the step) | from oblique impacts (binary contact duration) | the rest: vs exact "
             "at the gas-impact e | energy in the springs (share of E) | the rest less the "
             "springs' share |", "|" + "---|" * 10]
    for r in ctx.rows:
        if "spring" in r:
            sp = (f"{100 * r['spring']:.3f} ± {100 * r['spring_err']:.3f} % | "
                  f"{rd.pm_pct(r['d_rest'], r['s_bin'])}")
        else:
            sp = "- | -"
        lines.append(f"| {r['tc']:g} | {r['s']} | {r['e_head']:.5f} | {r['e_gas']:.5f} | "
                     f"{rd.pm_pct(r['d_nom'], r['s_nom'])} | {rd.pct(r['d_R'])} | "
                     f"{rd.pct(r['d_obl'])} | {rd.pm_pct(r['d_bin'], r['s_bin'])} | {sp} |")
    return "\n".join(lines)


def relaxation(ctx):
    rows = [r for r in ctx.gg_rows if r["k_kind"] == "relaxation"]
    W = np.array([r["E_w"] for r in rows])
    spans = [(0, 10), (10, 20), (20, 50), (50, 100), (100, 200), (200, 300)]
    out = []
    for lo, hi in spans:
        v = W[:, lo // 10:hi // 10].mean(axis=1)
        out.append(f"{lo}-{hi}: {e3(v.mean(), v.std(ddof=1) / math.sqrt(len(v)))}")
    return len(rows), "; ".join(out)


def control_variate(ctx):
    """Pooled mean of the control variate (zero by construction) in units of
    its error, and the plain / CV error ratio, per code."""
    out = {}
    for name, rows in (("LAMMPS", ctx.lmp_rows), ("granulargas", [r for r in ctx.gg_rows
                                                                  if r["k_kind"] == "reference"])):
        y = np.array([r["y"] for r in rows])
        out[name] = y.mean() / (y.std(ddof=1) / math.sqrt(len(y)))
    ratio = np.median([r["err_plain"] / r["err"] for r in ctx.rows])
    return out, ratio


def cost_table(ctx):
    g = ctx.gg["cpu"]
    lines = ["| systematic error in E | measured: cheapest setting within it (at realised e; "
             "at R = 0.8) | extrapolated, realised e (tuned nominal), 20 steps per contact | "
             "extrapolated, nominal e = 0.8 | granulargas |", "|---|---|---|---|---|"]
    for eps, c in ctx.costs.items():
        def meas(r):
            if r is None:
                return "none measured"
            return f"tc = {r['tc']:g}, dt = {r['dt']:.3g}: {r['cpu']:.3f} s ({r['cpu'] / g:.0f}x)"
        re, no = c["realised"], c["nominal"]
        nom = ("not reachable for s >= 10" if no is None else
               f"tc = {no['tc']:.2g}, {no['s']} steps per contact (dt = T/{no['k']}): "
               f"{no['cost']:.3f} s ({no['cost'] / g:.0f}x)")
        lines.append(
            f"| {100 * eps:g} % | {meas(c['measured_real'])}; {meas(c['measured_nom'])} | "
            f"tc = {re['tc']:.2g} (dt = T/{re['k']}): {re['cost']:.3f} s "
            f"[{re['lo']:.3f}, {re['hi']:.3f}] ({re['cost'] / g:.0f}x) | {nom} | "
            f"{g:.4f} s, exact |")
    return "\n".join(lines)


def consistency(rows, key):
    """Weighted mean of the deviations and chi^2 about it."""
    d = np.array([r["d_" + key] for r in rows])
    s = np.array([r["s_" + key] for r in rows])
    w = 1.0 / s ** 2
    m = np.sum(w * d) / np.sum(w)
    return m, 1.0 / math.sqrt(np.sum(w)), float(np.sum(w * (d - m) ** 2)), len(d) - 1


def springs(ctx):
    rows = [r for r in ctx.rows if "spring" in r]
    if not rows:
        return "The springs' energy was not measured."
    n = rows[0]["spring_n"]
    parts = ", ".join(f"{100 * r['spring']:.2f} ± {100 * r['spring_err']:.2f} % at tc = "
                      f"{r['tc']:g}" for r in rows)
    return (f"The springs hold {parts} of E ({n} replicas of {sweep.SPRING[1]:g} time units "
            f"each, from the overlaps of the touching pairs at the samples): energy the kinetic "
            f"E does not count, so that of itself it makes E low by that much; what is left "
            f"after it (last column) is what the DEM's collisions do to the gas beyond an "
            f"isolated pair's restitution.")


def text(ctx):
    k = rd.kick_check(ctx)
    fr, fb = ctx.fits["real"], ctx.fits["bin"]
    sp = math.sqrt(fr["cov"][1, 1])
    nrel, rel = relaxation(ctx)
    cvz, cvr = control_variate(ctx)
    a, b = ctx.model
    eofr = ctx.eofr
    head = {int(s): e for s, e in ctx.curve}
    a_rows = [r for r in ctx.rows if r["s"] == 20]
    b_rows = sorted([r for r in ctx.rows if abs(r["tc"] - sweep.TC_B) < 1e-12],
                    key=lambda r: r["s"])
    per_replica = np.median([r["err"] * math.sqrt(r["n"]) for r in ctx.rows])
    total_cpu = sum(r["cpu_total"] for r in ctx.rows)
    bm, bs, bchi, bdof = consistency(b_rows, "real") if len(b_rows) > 1 else (0, 0, 0, 0)
    from scipy.stats import chi2
    pb = chi2.sf(bchi, bdof) if bdof > 0 else float("nan")
    b_verdict = (f"about their weighted mean {rd.pm_pct(bm, bs)}, chi^2 = {bchi:.1f} for {bdof} "
                 f"degrees of freedom (p = {pb:.2f}): " +
                 ("at this precision the step does nothing measurable beyond changing the "
                  "restitution" if pb > 0.05 else "the step does more than change the restitution"))
    if len(b_rows) < 2:
        b_verdict = "not measured"
    below = [int(c[0]) for i, c in enumerate(ctx.curve) if np.all(ctx.curve[i:, 1] < 0.8)]
    s_below = below[0] if below else "no"
    tc05 = (0.0005 / fr["A"]) ** (1.0 / fr["p"])
    t01 = (per_replica * math.sqrt(ctx.a.span) / 0.00025) ** 2
    cost01 = t01 * (a + b * math.ceil(20 * pr.T / tc05))
    p1 = abs(fr["p"] - 1.0) < 2 * sp
    order = (f"consistent with first order in tc" if p1 else
             f"{fr['p']:.2f}, not 1 within two standard errors")
    return f"""## Against soft-sphere DEM (LAMMPS)

Every number in this section is written by `bench/peers/sweep.py` (the
table, the figure `figures/dem_peers.svg` and its data
`figures/dem_peers.txt`; `--stage report` regenerates them from the runs
kept in `bench/peers/results/`). How to rerun: `bench/peers/README.md`.

**The comparison.** What a user would run instead of granulargas is a
soft-sphere DEM code. Both codes simulate Peng and Ohta's Fig. 1 system
with the Deltour-Barrat rotation off: N = 1024 disks, phi = 0.16, L = 1,
m = 2, R = 0.8, a kick every T = 0.002 that adds to each velocity component
a number uniform in [-dV, dV], dV = 0.001, and removes the centre-of-mass
velocity (granulargas: GG_KICK_UNIFORM, GG_COM_SUBTRACT). E is the kinetic
energy per disk, (1/2) m <v^2> with **m = 2**, sampled just before every
fifth kick. The DEM is {ctx.lammps} (Debian 12's `lammps` package), pair
`gran/hooke`: a linear spring-dashpot whose spring and damping give, for an
isolated pair in continuous time, contact duration tc and restitution 0.8;
no tangential force; velocity Verlet with step dt = T/k (the kicks land on
steps). The kick is the deck's `velocity ... set` with atom-style `random()`
variables and `velocity ... zero linear` between `run ... every k` chunks;
a check of the very deck with the contact force off ({k['kicks']} kicks,
{k['values']} components) finds the increments within ±{k['max_abs']:.3f} dV,
variance {k['variance_ratio']:.4f} of (1 - 1/N) dV^2/3, kurtosis
{k['kurtosis']:.3f} (uniform with the mean removed: {k['kurtosis_ref']:.3f}),
two-sample Kolmogorov-Smirnov p = {k['ks_p']:.2f} against numpy's uniform
kicks with the mean removed, correlations between successive kicks and
between x and y of {k['r_next']:+.4f} and {k['r_xy']:+.4f}, and the mean
velocity at most {k['com_max']:.1e} dV after a kick.

**Protocol.** From a random start E approaches its steady value slowly:
over {nrel} granulargas replicas the window means are (time units: E in
10^-3) {rel}. So every replica starts from the state granulargas reached
after {pr.RELAX:g} time units from its seed's random placement; both codes
then run {ctx.a.burn:g} time units of burn-in and measure (LAMMPS
{ctx.a.span:g} time units per replica, granulargas {sweep.GG_SPAN:g}).
Errors are the spread of independent replicas (different seeds), never of
blocks of one run. The estimator subtracts from the time average of E that
of a control variate y, the energy each kick injected less its exact mean
(N - 1) m dV^2 / 3, per disk, filtered with exp(-t / {pr.TAU_CV:g}): kicks do
not depend on the state before them, so y has mean zero whatever the
dynamics (its pooled mean is {cvz['LAMMPS']:+.1f} standard errors from
zero over the LAMMPS runs, {cvz['granulargas']:+.1f} over granulargas's),
and it takes out the part of E's fluctuation that the kicks' randomness
drove: errors {cvr:.2f} times smaller than the plain time average's.
The exact hard-disk value at any R near 0.8 comes from granulargas's
references at R = {", ".join(f"{p[0]:g}" for p in eofr.points)} ({", ".join(str(p[3]) for p in eofr.points)}
replicas), fitted as ln E quadratic in R (chi^2 = {eofr.chi2:.1f} for
{eofr.dof} degrees of freedom, the fit's errors scaled by sqrt(chi^2/dof)
when that exceeds 1; d ln E / dR = {eofr.slope():.2f} at 0.8, so
an error of 0.001 in the restitution moves E by {0.1 * eofr.slope():.2f} %).

**CPU time** is each process's own user + system time (wait4), LAMMPS
serial without accelerator suffix and granulargas {ctx.version} (Release),
one process at a time at nice 19, on this 2-core machine **shared with
three other engineers' builds and tests**: read the CPU times to 10-30 %.
They include the sampling both codes do, and for LAMMPS its start-up.
LAMMPS's cost fits a + b k per simulated time unit, a = {a:.4f} s (the
kick's input-script commands and the chunk's set-up: {1e6 * a * pr.T:.0f} us
per kick) and b = {b:.5f} s per step per kick period
({1e9 * b * pr.T / pr.N:.1f} ns per disk per step). The LAMMPS gas runs took
{total_cpu / 60:.0f} CPU minutes.

{main_table(ctx)}

E: mean over replicas, ± its standard error (statistical). "vs exact":
E / E_granulargas(R) - 1 with the error of both (statistical). "Realised
e": what the two-particle test measures for a head-on collision at that
step, rms over the phase of the step at which contact begins (it depends on
tc/dt only). Collisions per time unit of the whole system: for the DEM
the mean number of touching pairs over the mean contact duration of gas-like impacts (Little's
law). a2 = <v^4> / (2 <v^2>^2) - 1.

![Soft-sphere DEM against granulargas](figures/dem_peers.svg)

**What the deviation is made of.** The two-particle test (in.pair.lmp:
{next(iter(ctx.pairs.values()))["pairs"]} pairs far apart, each touching at a random
phase of the step) gives two restitutions. Head-on, e depends on tc/dt
only: {", ".join(f"{head[s]:.5f} at {s}" for s in (5, 10, 20, 40, 80, 320) if s in head)}
steps per contact, so that the nominal 0.8 is reached only as dt -> 0.
For impacts as the gas meets them (relative velocities and impact
parameters of the gas at E = {1e3 * pr.E_START:.2f}e-3), the energy lost equals
that of hard disks of restitution {", ".join(f"{r['e_gas']:.4f} (tc = {r['tc']:g})" for r in a_rows)}:
a frictionless soft oblique collision dissipates less, because the line of
centres turns while the disks overlap; this part grows with tc v / sigma.
The rest is what no pair test holds: several disks touching at once, kicks
landing during a contact (the column "disks touching at a kick"), the
spring's energy, which E (kinetic) does not count, and the changed
deflection. {springs(ctx)} Kicks landing mid-contact, contacts of three
disks and the deflection are not separated from each other here: their sum
is the last column.

{decomposition_table(ctx)}

**Systematic and statistical.** Each LAMMPS value has a statistical error
(the ± columns: {100 * per_replica:.2f} % per replica of {ctx.a.span:g} time
units, divided by the square root of the replicas) and a systematic one (the
deviation itself). At 20 steps per contact the deviation at the realised e
fits A tc^p (tc in time units) with A = {100 * fr['A']:.3g} %, p = {fr['p']:.2f} ± {sp:.2f}
(chi^2 = {fr['chi2']:.1f} for {fr['dof']} degrees of freedom), {order};
with p = 1, A = {100 * fr['A1']:.3g} ± {100 * fr['A1_err']:.2g} % per time unit
of tc (chi^2 = {fr['chi2_1']:.1f} for {fr['dof_1']}). After the oblique
impacts' restitution is also accounted for, the rest fits p =
{fb['p']:.2f} ± {math.sqrt(fb['cov'][1, 1]):.2f}. The step acts through the
head-on restitution (the column "from e head-on": {", ".join(f"{rd.pct(r['d_R'])} at {r['s']}" for r in b_rows)}
steps per contact at tc = {sweep.TC_B:g}); sweep B's deviations at the realised e,
{", ".join(f"{rd.pm_pct(r['d_real'], r['s_real'])} at {r['s']}" for r in b_rows)},
show what the step does beyond that: {b_verdict}. At the nominal e = 0.8 the
two errors have opposite signs here (the head-on e is below 0.8 from
{s_below} steps per contact on, up to the {int(ctx.curve[-1, 0])} measured, while the finite duration
raises E), so that the nominal column looks better than the realised one: a
cancellation of this system, not a property of the method. granulargas has no systematic error
of this kind (exact event-driven dynamics; its error is the statistical
±{100 * ctx.gg['E_cv'][1] / ctx.gg['E_cv'][0]:.3f} % of {ctx.gg['n']} replicas).

**The cost of 1 % and 0.1 %.** Measured: the cheapest setting of the sweep
whose |deviation| + 2 sigma is within the target. Extrapolated: tc from the
fit d = A tc^p at 20 steps per contact (the bracket is the 16-84 % range of
the fit's parameters), dt rounded down to T/k; with the nominal e = 0.8 the
head-on restitution error |d_R(s)| is added to A tc^p (no credit for their
opposite signs) and the cheapest steps per contact s >= 10 is taken, which
assumes the finite-tc error at s steps is that at 20 (sweep B tests it at
tc = {sweep.TC_B:g}). Cost from a + b k.

{cost_table(ctx)}

**Caveats.** The DEM's collision rate is an estimate (Little's law with
the pair test's contact duration), not a count. The largest part of the
finite-duration error at 20 steps per contact, the last column of the
second table, is not explained by an isolated pair or by the springs'
energy; kicks landing mid-contact, contacts of three or more disks and the
changed deflection are not separated from each other. For 0.1 % no setting
could be measured: showing a deviation to be below 0.1 % at two standard
errors where the fit expects 0.05 % (tc = {tc05:.2g}) takes a statistical error
of 0.025 %, that is {t01:.1e} time units of LAMMPS (one replica's error is
{100 * per_replica * math.sqrt(ctx.a.span):.1f} % over one time unit), {cost01:.1e} CPU s at that setting.

**Left alone.** Hertzian contacts (`gran/hertz/history`), LIGGGHTS, the
rotation on, LAMMPS on several cores (section 2 of issue 31), and a
compiled kick fix in place of the input-script commands (it would save part
of a).
"""
