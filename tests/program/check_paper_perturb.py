#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The --quick bands have teeth: the quick plan run with the model perturbed
(a copy of the installed plan with the sweeps edited), each band checked
against the full run's bands (bands.json; without --perturbed the report
refuses them, being of another configuration), and for each perturbation the
bands physics says must move required to FAIL and those it says cannot move
required to pass (the others are printed, not required). Then the same
judgement with the bands made wide, and narrow, must find a violation: the
test can fail.

    check_paper_perturb.py GRANULARGAS SHARE WORKDIR [NAME ...]

SHARE is the program's share/granulargas (its paper/ plan with bands.json,
its python/ package). Why each band must or cannot move:

- amplitude, dV 0.001 -> 0.0015 (not in Fig. 6's grid, where dV is the
  variable, nor the undriven elastic baseline): T_g ~ (dV^2/T)^(2/3) and
  every rate ~ sqrt(T_g), so E_inf (as T_g) and gamma must move (x 1.72 and
  x 1.31); in the white-noise limit (T = 0.002 is a hundredth of a mean free
  time) the steady state at another dV is the same gas on another time scale,
  so the dimensionless numbers (a2, gamma / Enskog at the measured T_g, the
  low-f alpha of the places) cannot move. Not those set by the slowest pairs
  at R = 0.1 (the repeat fraction, alpha with and without the repeats, mu: a
  pair rotated back into its partner, P(dE) fitted down to 1e-5 of the mean
  dE): a pair leaves a collision at R v_n, a few kicks' dV, and dV over the
  thermal speed is a second dimensionless number (it grows as dV^(1/3)).
  Measured in per-seed standard deviations, dV x 1.5 moved mu by -14.5,
  alpha with the repeats by -5.1, without by -4.0, the repeat fraction by
  -3.0 (the mass, which can move nothing, moved them by 1.7 at most).
- restitution, R -> R + 0.05 in every campaign with a fixed R (not the grid,
  where R is the variable, nor the elastic baseline): E_inf (R = 0.8 -> 0.85)
  rises by about a fifth, and at R = 0.15 a rotation turns far fewer pairs
  back into each other than at R = 0.1, so the repeat fraction and gamma must
  move.
- rotation, 5 -> 10 degrees (not the elastic baseline, which has none): a
  wider rotation turns more pairs inward, so the repeat fraction must move
  (gamma moves too, by -6 %, inside its band of +-8 % for one seed).
- policy, rotate_anyway -> resample (not the elastic baseline): resample
  makes no immediate repeats, so the repeat fraction (to 0), gamma and alpha
  with the repeats (to the value without them) must move.
- mass, m = 2 -> 4 (everywhere, the elastic baseline too): the kicks are
  velocity increments and the disks equal, so no velocity changes: every
  steady number (E_inf as T_g, the rates, the exponents, s0) cannot move. The
  starts are energies (initial.kT), so the relaxation from them (b', the first
  7 units' gamma) may.
- poisson, periodic kicks -> kicks at Poisson times of the same mean spacing
  T (not the elastic baseline): the same energy input per unit time, and in
  the white-noise limit the same steady state, so no steady number can move
  (a band once failed on this noise: beta1 at 1.752 against 1.75), except
  those set by the slowest pairs and so by the single kicks' timing (see
  amplitude; measured: mu -11.4, the repeat fraction -3.5, alpha without the
  repeats +3.9 per-seed standard deviations).

Under every perturbation the sanity bands (fixed by dimensional analysis, the
box, ballistic flight) cannot move, and those of campaigns the perturbation
leaves alone (s0; the grid's under amplitude and restitution) cannot either.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tomllib

E = "E_inf as T_g = 2 E_inf / m (R = 0.8)"
B_UP, B_DN = "b' from E_inf + A (library's fit, mean of runs)", "b' from E_inf - A (library's fit, mean of runs)"
G, G7, GE = "gamma(R = 0.1), steady", "gamma(R = 0.1), first 7 units", "gamma(R = 0.8) / Enskog"
REP, MU, A2 = "repeat fraction, R = 0.1", "mu, fitted on dE / mean dE in [1e-5, 1], R = 0.1", "a2, R = 0.6, N = 1024"
AW, AN, AL = "alpha with repeats", "alpha without repeats", "alpha low f without repeats"
TZ, P = "T_g/zeta^(2/3), R = 0.1 over R = 0.89", "p (T_g against dV^2/T) at R = 0.89"
CR, CP = "C_rhorho zero crossing (sigma)", "C_perp zero crossing (sigma)"
B1, S0 = "beta1 (paper's k range), N = 1024", "s0, elastic, N = 1024"
HF, SX = "S(f) slope at high f, R = 0.1", "S_X / S_com at f = 1"
SANITY = [P, CR, CP, HF]
SLOW = [REP, AW, AN, MU]  # set by the slowest pairs at R = 0.1, and so by the single kicks (see amplitude)
STEADY = [E, G, GE, REP, AW, AN, AL, MU, A2, TZ, B1, S0, SX]

NOT_ELASTIC = lambda c: c != "elastic_N1024"
NOT_GRID_ELASTIC = lambda c: c not in ("grid", "elastic_N1024")
# name: (key, new value from the campaign's own, which campaigns, must fail, cannot move)
PERTURBATIONS = {
    "amplitude": ("drive.amplitude", lambda v: v * 1.5, NOT_GRID_ELASTIC, [E, G], [AL, A2, GE, TZ, S0] + SANITY),
    "restitution": ("system.restitution", lambda v: round(v + 0.05, 6), NOT_GRID_ELASTIC, [E, G, REP],
                    [TZ, S0] + SANITY),
    "rotation": ("system.rotation_max_degrees", lambda v: 10.0, NOT_ELASTIC, [REP], [S0] + SANITY),
    "policy": ("system.rotation_policy", lambda v: "resample", NOT_ELASTIC, [G, REP, AW], [S0] + SANITY),
    "mass": ("system.mass", lambda v: 4.0, lambda c: True, [], STEADY + SANITY),
    "poisson": ("drive.kind", lambda v: "poisson", NOT_ELASTIC, [], [q for q in STEADY if q not in SLOW] + SANITY),
}
DEFAULTS = {"drive.amplitude": 0.001, "system.restitution": 0.8, "system.rotation_max_degrees": 5.0,
            "system.rotation_policy": "rotate_anyway", "system.mass": 2.0, "drive.kind": "periodic"}


def lookup(table, dotted):
    for k in dotted.split("."):
        if not isinstance(table, dict) or k not in table:
            return None
        table = table[k]
    return table


def toml_value(v):
    return json.dumps(v) if isinstance(v, str) else repr(float(v))


def set_key(sweep, key, fn):
    """Set key in the sweep's [scene] table to fn(the campaign's own value): the sweep's, else its base scene's,
    else the program's default."""
    text = open(sweep).read()
    t = tomllib.loads(text)
    with open(os.path.join(os.path.dirname(sweep), t["sweep"]["scene"]), "rb") as f:
        base = tomllib.load(f)
    for v in (lookup(t.get("scene", {}), key), lookup(base, key), DEFAULTS[key]):
        if v is not None:
            break
    line = f"{key} = {toml_value(fn(v))}"
    pat = re.compile(rf"^{re.escape(key)}\s*=.*$", re.M)
    if pat.search(text):
        text = pat.sub(line, text)
    elif "[scene]" in text:
        headers = re.findall(r"^\[+[^\]]+\]+", text, re.M)
        if headers[-1] != "[scene]":
            sys.exit(f"{sweep}: [scene] is not its last table")
        text = text.rstrip("\n") + "\n" + line + "\n"
    else:
        text = text.rstrip("\n") + "\n\n[scene]\n" + line + "\n"
    open(sweep, "w").write(text)
    return fn(v)


def perturbed_plan(share, dest, name):
    key, fn, which = PERTURBATIONS[name][:3]
    shutil.rmtree(dest, ignore_errors=True)
    shutil.copytree(os.path.join(share, "paper"), dest)
    plan = os.path.join(dest, "quick.toml")
    with open(plan, "rb") as f:
        camps = tomllib.load(f)["campaign"]
    done = {}
    for c in camps:
        if which(c["name"]):
            done[c["name"]] = set_key(os.path.join(dest, c["sweep"]), key, fn)
    return plan, done


def report(share, out, plan, bands=None):
    env = dict(os.environ, PYTHONPATH=os.path.join(share, "python"), PYTHONDONTWRITEBYTECODE="1")
    cmd = [sys.executable, "-m", "granulargas_analysis.paper", "report", out, "--plan", plan, "--quick", "--perturbed"]
    p = subprocess.run(cmd + (["--bands", bands] if bands else []), capture_output=True, text=True, env=env)
    if p.returncode not in (0, 5):
        sys.exit(f"the report of {out} exited {p.returncode}:\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    with open(os.path.join(out, "quick_bands.json")) as f:
        return {r["quantity"]: r for r in json.load(f)}


def violations(name, res):
    must_fail, cannot_move = PERTURBATIONS[name][3:]
    bad = [f"{name}: {q} must FAIL (physics moves it) but passed" for q in must_fail if res[q]["ok"]]
    bad += [f"{name}: {q} cannot move but FAILED" for q in cannot_move if not res[q]["ok"]]
    return bad


def scaled_bands(src, dest, factor):
    with open(src) as f:
        b = json.load(f)
    for x in b["bands"]:
        x["half_width"] *= factor
        x["lo"], x["hi"] = x["centre"] - x["half_width"], x["centre"] + x["half_width"]
    with open(dest, "w") as f:
        json.dump(b, f)
    return dest


def main():
    exe, share, work = sys.argv[1:4]
    names = sys.argv[4:] or list(PERTURBATIONS)
    os.makedirs(work, exist_ok=True)
    bad, results = [], {}
    for name in names:
        plan, done = perturbed_plan(share, os.path.join(work, f"perturb-{name}-plan"), name)
        out = os.path.join(work, f"perturb-{name}")
        shutil.rmtree(out, ignore_errors=True)
        p = subprocess.run([exe, "paper", "--plan", plan, "--quick", "-q", "--no-report", "-o", out],
                           capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"{name}: granulargas paper exited {p.returncode}: {p.stderr[-2000:]}")
        res = results[name] = report(share, out, plan)
        print(f"{name}: {PERTURBATIONS[name][0]} -> " + ", ".join(f"{c} {v}" for c, v in done.items()))
        must_fail, cannot_move = PERTURBATIONS[name][3:]
        for q, r in res.items():
            role = "must fail" if q in must_fail else "cannot move" if q in cannot_move else "free"
            print(f"  {'ok  ' if r['ok'] else 'FAIL'} {role:11s} {q}: {r['value']:.5g} in [{r['lo']:.5g}, "
                  f"{r['hi']:.5g}]")
        bad += violations(name, res)
    # The judgement can fail: with the bands 1e4 times wider a band that must move passes, 1e4 times narrower one
    # that cannot move fails.
    name = next((n for n in names if PERTURBATIONS[n][3]), None)
    bands = os.path.join(share, "paper", "bands.json")
    for factor, what in [(1e4, "wide"), (1e-4, "narrow")]:
        n = name if what == "wide" else names[0]
        if n is None:
            continue
        out = os.path.join(work, f"perturb-{n}")
        plan = os.path.join(work, f"perturb-{n}-plan", "quick.toml")
        res = report(share, out, plan, scaled_bands(bands, os.path.join(work, f"bands-{what}.json"), factor))
        if not violations(n, res):
            bad.append(f"with the bands made {what} the {n} judgement found nothing: the test cannot fail")
        else:
            print(f"bands made {what}: the {n} judgement fails, as it must ({len(violations(n, res))} violations)")
    # Without --perturbed the report refuses bands of another configuration than its runs'.
    env = dict(os.environ, PYTHONPATH=os.path.join(share, "python"), PYTHONDONTWRITEBYTECODE="1")
    n = names[0]
    p = subprocess.run([sys.executable, "-m", "granulargas_analysis.paper", "report", os.path.join(work, f"perturb-{n}"),
                        "--plan", os.path.join(work, f"perturb-{n}-plan", "quick.toml"), "--quick"],
                       capture_output=True, text=True, env=env)
    if p.returncode != 1 or "not the configuration the band came from" not in p.stderr:
        bad.append(f"the report of the {n} runs without --perturbed: exit {p.returncode}, {p.stderr[-500:]}")
    if bad:
        sys.exit("\n".join(bad))
    print("paper --quick perturbed: every band that must move fails, every band that cannot move passes")


if __name__ == "__main__":
    main()
