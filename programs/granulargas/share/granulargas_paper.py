#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The plan and the analysis of `granulargas paper` (Peng & Ohta reproduced).

    granulargas_paper.py plan [--quick]          the jobs, one a line: NAME<TAB>CPU s<TAB>KIND key=value ...
    granulargas_paper.py report DIR [--quick] [--doc FILE]
    granulargas_paper.py input-hash [--doc FILE] the hash of the inputs; with --doc, compare with
                                                 the one FILE records (exit 1 if they differ)

`granulargas paper` runs `plan`, runs every job on all cores (one process
each, its CPU time from wait4) into DIR/runs/NAME.json with DIR/manifest.tsv,
then runs `report`. The physics behind every rule, band and verdict here is
investigations/FINDINGS.md (section numbers are quoted as FINDINGS §N).
Energies are per disk, E = (m/2) T_g, with m = 2 as in the paper.
"""
import argparse
import hashlib
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

MASS = 2.0  # the paper's m, passed to every job
E0_PAPER = 1.652e-3  # the paper's Fig. 1 start energy per disk (m = 2)
E0_BELOW = 0.768e-3  # the same distance below E_inf (FINDINGS §7)
GRID_DV = [0.001, 0.002, 0.003, 0.005, 0.008]
GRID_T = [0.0001, 0.0005, 0.001]
GRID_R = [0.10, 0.45, 0.63, 0.77, 0.89]
FIG2_R = [0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5]
FIG9C_R = [0.1, 0.3, 0.5, 0.7, 0.9]
COST_S4096 = 50
# CPU s of one N = 16384 structure run (200 + 400 time units, samples every 1) and of one elastic baseline
# (20 + 200), measured on this engine. FINDINGS §5 sampled N = 16384 every 2 time units to save CPU; every 1,
# as at the smaller N, fits the budget now.
COST_S16384, COST_E16384 = 220, 47


# Fig. 6's grid: the simulated time of a run of 200 collisions per disk, t = c_R (dV^2/T)^(-1/3), and the
# CPU cost per disk-kick and per collision, both fitted to the 150 grid runs of 100 + 100 collisions per
# disk (2.5 % rms in t; 23 % rms in the cost, most of it the machine's drift between seeds; the total
# within 1 %).
GRID_T200 = {0.10: 3.144, 0.45: 10.30, 0.63: 10.97, 0.77: 10.16, 0.89: 8.375}
GRID_S_PER_KICK, GRID_S_PER_COLLISION = 2.48e-8, 4.9e-6


def grid_cost(dV, T, R, cpp, N=1024):
    t = GRID_T200[R] * (dV * dV / T) ** (-1 / 3) * cpp / 200
    return GRID_S_PER_KICK * N * t / T + GRID_S_PER_COLLISION * cpp * N / 2


def _job(name, cost, kind, *args):
    return (name, cost, kind + " " + " ".join(str(a) for a in args))


def plan(quick):
    """The jobs, from the run plan of FINDINGS §10 (full) and its --quick table. Each job's cost, which
    orders the jobs (longest first), is CPU seconds (user + system) measured on this machine while it
    was shared (alone on the machine a job needs 0.5-0.8 of that), or for the Fig. 6 grid a fit to
    measured ones. Most were measured on an earlier, slower engine and sum to about 2160 s, where the
    last full run of those jobs took 677 CPU s; the N = 16384 structure runs (COST_S16384, COST_E16384)
    were measured on the present engine and bring the full plan to about 1210 CPU s. It runs
    Fig. 1's steady state over 500 time units (4 seeds), Fig. 5 at N = 4096 with 4 seeds, Fig. 6's
    75 systems at 150 + 150 collisions per disk (2 seeds), Fig. 7 at N = 1024 (4 seeds) and N = 4096 (2 seeds),
    Figs. 8-9 at R = 0.1 with N = 1024 (4 seeds), 4096 (3) and 16384 (2, 200 + 400 time units), each N
    with 2 elastic baselines, Fig. 9(c) at R = 0.1, 0.3, 0.5, 0.7, 0.9 with N = 1024 (4 seeds) and
    N = 4096 (2 seeds), and Fig. 11 at R = 0.1 (200 time units) and R = 0.8 (640, Fig. 11(c)) with the
    centre of mass free and subtracted (4 seeds each): FINDINGS §10's whole run plan, with 2 seeds at
    N = 16384 where it planned 1."""
    j = []
    m = f"m={MASS:g}"
    S = range(1, 1000)
    if quick:
        j.append(_job("fig1/steady_s1", 5, "relax", "R=0.8", m, "seed=1", "t_total=240", "fits=",
                      "t_steady=40", "blocks=16"))
        for e0, tag in [(E0_PAPER, "above"), (E0_BELOW, "below")]:
            for s in S[:8]:
                j.append(_job(f"fig1/{tag}_s{s}", 0.8, "relax", "R=0.8", m, f"seed={s}", f"init_kT={e0}",
                              "t_total=40", "fits=20", "t_steady=20", "blocks=16", "series=0"))
        for s in S[:2]:
            j.append(_job(f"policy/anyway_s{s}", 2.2, "policy", "R=0.1", m, "policy=anyway", f"seed={s}",
                          "relax=30", "measure=50", "rate_dt=1", "cap=1048576"))
        # 8 seeds, as the full run: one 7-unit transient's rate scatters by about 107 between seeds.
        for s in S[:8]:
            j.append(_job(f"transient/anyway_s{s}", 0.3, "policy", "R=0.1", m, f"init_kT={E0_PAPER}",
                          "policy=anyway", f"seed={s}", "relax=0", "measure=7", "rate_dt=1", "cap=1048576"))
        j.append(_job("r08/anyway_s1", 2.3, "policy", "R=0.8", m, "policy=anyway", "seed=1", "relax=30",
                      "measure=100", "rate_dt=1", "cap=1"))
        j.append(_job("fig5/N1024_s1", 6.3, "tg", "R=0.6", "N=1024", m, "seed=1", "relax_cpp=200",
                      "measure_cpp=400", "sample_cpp=0.5"))
        for R in GRID_R:
            j.append(_job(f"grid/dV0.002_T0.0005_R{R}_s1", 2.5, "tg", "dV=0.002", "T=0.0005", f"R={R}", m,
                          "seed=1", "relax_cpp=150", "measure_cpp=150", "sample_cpp=0.5"))
        j.append(_job("grid/dV0.008_T0.0005_R0.89_s1", 1.5, "tg", "dV=0.008", "T=0.0005", "R=0.89", m,
                      "seed=1", "relax_cpp=150", "measure_cpp=150", "sample_cpp=0.5"))
        for s in S[:2]:
            j.append(_job(f"correl/N1024_cell5_s{s}", 2.0, "correl", "N=1024", "R=0.4", m, f"seed={s}",
                          "relax=30", "measure=100", "cell=5"))
        # The full run's length: S_rho at the smallest k still grows after 100 time units, so a
        # shorter record gives a smaller beta1 (1.40 after 50 + 250 against 1.54 after 50 + 400).
        j.append(_job("structure/N1024_R0.1_s1", 10, "structure", "N=1024", "R=0.1", m, "seed=1", "relax=50",
                      "measure=400", "segments=8", "interval=1"))
        j.append(_job("structure/N1024_R1_s101", 0.4, "structure", "N=1024", "R=1", m, "seed=101", "relax=20",
                      "measure=200", "segments=2", "interval=1"))
        j.append(_job("tracers/R0.1_free_s1", 5.2, "tracers", "R=0.1", "com=free", m, "seed=1", "relax=20",
                      "record=200", "interval=0.01", "keep=16"))
        return j
    # Fig. 1: relaxation from above and below E_inf, and the steady state.
    for e0, tag in [(E0_PAPER, "above"), (E0_BELOW, "below")]:
        for s in S[:16]:
            j.append(_job(f"fig1/{tag}_s{s}", 0.8, "relax", "R=0.8", m, f"seed={s}", f"init_kT={e0}",
                          "t_total=40", "fits=20", "t_steady=20", "blocks=16", "series=1"))
    for s in S[:4]:
        j.append(_job(f"fig1/steady_s{s}", 10, "relax", "R=0.8", m, f"seed={s}", "t_total=540", "fits=",
                      "t_steady=40", "blocks=16"))
    # Fig. 2: the rate against R per policy (and Fig. 4(b) from the same runs).
    for R in FIG2_R:
        for s in S[:4]:
            j.append(_job(f"fig2/anyway_R{R}_s{s}", 2.5, "policy", f"R={R}", m, "policy=anyway", f"seed={s}",
                          "relax=30", "measure=100", "rate_dt=1", "cap=1"))
    for R in [0.1, 0.3, 0.5]:
        for s in S[:2]:
            j.append(_job(f"fig2/resample_R{R}_s{s}", 2.5, "policy", f"R={R}", m, "policy=resample",
                          f"seed={s}", "relax=30", "measure=100", "rate_dt=1", "cap=1"))
    # Figs. 3, 4, 10 at R = 0.1 per policy, and the transient after a random start.
    for p, n in [("anyway", 8), ("resample", 4), ("skip", 2)]:
        for s in S[:n]:
            j.append(_job(f"policy/{p}_s{s}", 5.9, "policy", "R=0.1", m, f"policy={p}", f"seed={s}",
                          "relax=30", "measure=200", "rate_dt=1", "cap=1048576"))
    for s in S[:8]:
        j.append(_job(f"transient/anyway_s{s}", 0.3, "policy", "R=0.1", m, f"init_kT={E0_PAPER}",
                      "policy=anyway", f"seed={s}", "relax=0", "measure=7", "rate_dt=1", "cap=1048576"))
    # Fig. 10 at larger R.
    for R in [0.3, 0.6]:
        for s in S[:4]:
            j.append(_job(f"mu/R{R}_s{s}", 2.7, "policy", f"R={R}", m, "policy=anyway", f"seed={s}",
                          "relax=30", "measure=100", "rate_dt=1", "cap=1"))
    # R = 0.8 against Enskog.
    for s in S[:2]:
        j.append(_job(f"r08/anyway_s{s}", 5, "policy", "R=0.8", m, "policy=anyway", f"seed={s}", "relax=30",
                      "measure=200", "rate_dt=1", "cap=1"))
    # Fig. 5.
    for N, n, cost in [(4096, 4, 19.7), (1024, 2, 6.3), (256, 2, 1.6)]:
        for s in S[:n]:
            j.append(_job(f"fig5/N{N}_s{s}", cost, "tg", "R=0.6", f"N={N}", m, f"seed={s}", "relax_cpp=200",
                          "measure_cpp=400", "sample_cpp=0.5"))
    # Fig. 6: the 75 systems, and the kick period at fixed dV^2/T.
    for dV in GRID_DV:
        for T in GRID_T:
            for R in GRID_R:
                cost = grid_cost(dV, T, R, 300)
                for s in S[:2]:
                    j.append(_job(f"grid/dV{dV}_T{T}_R{R}_s{s}", round(cost, 2), "tg", f"dV={dV}", f"T={T}",
                                  f"R={R}", m, f"seed={s}", "relax_cpp=150", "measure_cpp=150",
                                  "sample_cpp=0.5"))
    for R in [0.1, 0.89]:
        for T in [0.0001, 0.01, 0.1]:
            dV = (0.01 * T) ** 0.5
            j.append(_job(f"kickperiod/R{R}_T{T}_s1", 3, "tg", f"dV={dV:.10g}", f"T={T}", f"R={R}", m, "seed=1",
                          "relax_cpp=150", "measure_cpp=150", "sample_cpp=0.5"))
    # Fig. 7.
    for N, n, relax, cost in [(1024, 4, 30, 5.7), (4096, 2, 60, 33.7)]:
        for s in S[:n]:
            j.append(_job(f"correl/N{N}_cell5_s{s}", cost, "correl", f"N={N}", "R=0.4", m, f"seed={s}",
                          f"relax={relax}", "measure=300", "cell=5"))
    # Figs. 8, 9. N = 16384 relaxes for 200 time units (its slowest modes, k = 2 pi / L, take longest to
    # grow; FINDINGS §5), and its cost is the one measured on this engine.
    for N, relax, n, cost, ecost in [(1024, 50, 4, 10, 0.4), (4096, 100, 3, 60, 4.3),
                                     (16384, 200, 2, COST_S16384, COST_E16384)]:
        for s in S[:n]:
            j.append(_job(f"structure/N{N}_R0.1_s{s}", cost, "structure", f"N={N}", "R=0.1", m, f"seed={s}",
                          f"relax={relax}", "measure=400", "segments=8", "interval=1"))
        for s in S[:2]:
            j.append(_job(f"structure/N{N}_R1_s{100 + s}", ecost, "structure", f"N={N}", "R=1", m,
                          f"seed={100 + s}", "relax=20", "measure=200", "segments=2", "interval=1"))
    # Fig. 9(c): the exponents against R (R = 0.1 is above), the same run lengths and baselines.
    for N, relax, n, cost in [(1024, 50, 4, 8), (4096, 100, 2, COST_S4096)]:
        for R in FIG9C_R[1:]:
            for s in S[:n]:
                j.append(_job(f"structure/N{N}_R{R}_s{s}", cost, "structure", f"N={N}", f"R={R}", m, f"seed={s}",
                              f"relax={relax}", "measure=400", "segments=8", "interval=1"))
    # Fig. 11.
    for R, record, interval, cost in [(0.1, 200, 0.01, 5.5), (0.8, 640, 0.032, 14)]:
        for com in ["free", "subtract"]:
            for s in S[:4]:
                j.append(_job(f"tracers/R{R}_{com}_s{s}", cost, "tracers", f"R={R}", f"com={com}", m,
                              f"seed={s}", "relax=20", f"record={record}", f"interval={interval}", "keep=16"))
    return j


def plan_text(quick):
    return "".join(f"{n}\t{c:g}\t{a}\n" for n, c, a in plan(quick))


def input_hash(exe=None):
    """sha256 over what determines the runs and the report: the full plan (every
    job's arguments and seeds), the job programs' sources, this script and
    its analysis and theory modules, and the program's and library's
    versions (`granulargas --version`)."""
    h = hashlib.sha256()
    h.update(plan_text(False).encode())
    src = os.path.join(HERE, "..", "paper")
    for d in [src]:
        if os.path.isdir(d):
            for f in sorted(os.listdir(d)):
                if f.startswith("job_"):
                    h.update(f.encode())
                    h.update(open(os.path.join(d, f), "rb").read())
    for f in ["granulargas_paper.py", "granulargas_paper_report.py", "granulargas_paper_theory.py"]:
        h.update(open(os.path.join(HERE, f), "rb").read())
    exe = exe or os.environ.get("GRANULARGAS_EXE")
    if exe:
        h.update(subprocess.run([exe, "--version"], capture_output=True, text=True, check=True).stdout.encode())
    return h.hexdigest()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("plan")
    p.add_argument("--quick", action="store_true")
    r = sub.add_parser("report")
    r.add_argument("dir")
    r.add_argument("--quick", action="store_true")
    r.add_argument("--doc")
    h = sub.add_parser("input-hash")
    h.add_argument("--doc")
    h.add_argument("--exe", help="the granulargas program, for its and the library's version")
    a = ap.parse_args()
    if a.cmd == "plan":
        sys.stdout.write(plan_text(a.quick))
        return 0
    if a.cmd == "input-hash":
        ours = input_hash(a.exe)
        if not a.doc:
            print(ours)
            return 0
        import re
        text = open(a.doc).read()
        mm = re.search(r"input hash `([0-9a-f]{64})`", text)
        if not mm:
            print(f"{a.doc}: no input hash recorded", file=sys.stderr)
            return 1
        if mm.group(1) != ours:
            print(f"{a.doc} records input hash {mm.group(1)}, the inputs now hash to {ours}: "
                  "rerun `granulargas paper --doc docs/reproduction.md`", file=sys.stderr)
            return 1
        print(f"{a.doc}: input hash {ours} matches")
        return 0
    import granulargas_paper_report
    return granulargas_paper_report.report(a.dir, a.quick, a.doc, input_hash())


if __name__ == "__main__":
    sys.exit(main())
