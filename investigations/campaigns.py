#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The runs behind investigations/FINDINGS.md, as named campaigns.

    /usr/bin/python3 campaigns.py CAMPAIGN [--jobs 2]

runs every job of CAMPAIGN that has no output yet (runs/CAMPAIGN/NAME.json),
under `nice -n 10`, at most --jobs at a time, and appends each job's name, wall
time, command line and CPU time (user + system, of that job alone) to
runs/CAMPAIGN/manifest.tsv. The programs are built by
`make` in this directory. A job's JSON holds its full configuration.
"""
import argparse
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
GRANULARGAS = os.environ.get("GRANULARGAS_EXE",
                             os.path.join(HERE, "..", "build", "programs", "granulargas", "granulargas"))

POLICIES = ["anyway", "resample", "skip", "off"]


def c_policy():
    """Q1, Q2: R = 0.1 per rotation policy, 8 seeds, 30 + 200 time units."""
    jobs = []
    for p in POLICIES:
        for s in range(1, 9):
            jobs.append((f"{p}_s{s}", ["inv_policy", "R=0.1", f"policy={p}", f"seed={s}",
                                       "relax=30", "measure=200", "rate_dt=1", "cap=1048576"]))
    for s in range(1, 9):  # rotation off with the TC model
        jobs.append((f"offtc_s{s}", ["inv_policy", "R=0.1", "policy=off", "tc=1e-4", f"seed={s}",
                                     "relax=30", "measure=200", "rate_dt=1", "cap=1048576"]))
    return jobs


def c_policy_n4096():
    """Q1 against N: N = 4096, 4 seeds, 30 + 50 time units."""
    return [(f"{p}_s{s}", ["inv_policy", "N=4096", "R=0.1", f"policy={p}", f"seed={s}",
                           "relax=30", "measure=50", "rate_dt=1", "cap=1048576"])
            for p in ["anyway", "resample", "skip"] for s in range(1, 5)]


def c_policy_r08():
    """Q2: R = 0.8 per policy (the Fig. 1 system, m = 2), 4 seeds."""
    return [(f"{p}_s{s}", ["inv_policy", "R=0.8", "m=2", f"policy={p}", f"seed={s}",
                           "relax=30", "measure=200", "rate_dt=1", "cap=1048576"])
            for p in POLICIES for s in range(1, 5)]


def c_fig2():
    """Fig. 2: rate against R = 0.1 .. 0.5 per policy, 4 seeds, 30 + 100 time units."""
    jobs = []
    for p in ["anyway", "resample", "skip"]:
        for R in [0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5]:
            for s in range(1, 5):
                jobs.append((f"{p}_R{R}_s{s}", ["inv_policy", f"R={R}", f"policy={p}", f"seed={s}",
                                                "relax=30", "measure=100", "rate_dt=1", "cap=1"]))
    return jobs


GRID_DV = [0.001, 0.002, 0.003, 0.005, 0.008]
GRID_T = [0.0001, 0.0005, 0.001]
GRID_R = [0.10, 0.45, 0.63, 0.77, 0.89]


def c_grid():
    """Q3 (Fig. 6): the paper's 75 systems, N = 1024, 3 seeds, 200 + 300 collisions per disk."""
    return [(f"dV{dV}_T{T}_R{R}_s{s}", ["inv_tg", f"dV={dV}", f"T={T}", f"R={R}", f"seed={s}",
                                         "relax_cpp=200", "measure_cpp=300", "sample_cpp=0.5"])
            for dV in GRID_DV for T in GRID_T for R in GRID_R for s in range(1, 4)]


def c_kickperiod():
    """Q3: fixed dV^2/T = 0.01, kick period T from 1e-4 to 0.1, R = 0.1 and 0.89, 3 seeds."""
    jobs = []
    for R in [0.1, 0.89]:
        for T in [0.0001, 0.0003, 0.001, 0.003, 0.01, 0.03, 0.1]:
            dV = (0.01 * T) ** 0.5
            for s in range(1, 4):
                jobs.append((f"R{R}_T{T}_s{s}", ["inv_tg", f"dV={dV:.10g}", f"T={T}", f"R={R}", f"seed={s}",
                                                 "relax_cpp=200", "measure_cpp=300", "sample_cpp=0.5"]))
    return jobs


def c_relax():
    """Q7: Fig. 1 relaxation from E0 (m = 2), 32 seeds at the paper's E0 = 1.652e-3, 16 at others."""
    jobs = [(f"E0.001652_s{s}", ["inv_relax", f"seed={s}", "init_kT=1.652e-3", "t_total=40",
                                 "fits=2,5,10,15,20,30,40", "t_steady=20", "blocks=16"])
            for s in range(1, 33)]
    for e0 in [0.0008, 0.000768, 0.0013, 0.003, 0.006]:
        jobs += [(f"E{e0}_s{s}", ["inv_relax", f"seed={s}", f"init_kT={e0}", "t_total=40",
                                  "fits=2,5,10,15,20,30,40", "t_steady=20", "blocks=16"])
                 for s in range(1, 17)]
    return jobs


def c_steady():
    """Q8: the Fig. 1 system's steady energy, 8 seeds x 2000 time units after 40."""
    return [(f"s{s}", ["inv_relax", f"seed={s}", "t_total=2040", "fits=", "t_steady=40",
                       "blocks=2,4,8,16,32,64,128,256,512"]) for s in range(1, 9)]


def c_structure():
    """Q5, Fig. 8: structure factors at R = 0.1 and R = 1 (elastic) for N = 1024, 4096, 16384."""
    jobs = []
    for N, relax, seeds, interval in [(1024, 50, 4, 1), (4096, 100, 3, 1), (16384, 200, 2, 2)]:
        for s in range(1, seeds + 1):
            jobs.append((f"N{N}_R0.1_s{s}", ["inv_structure", f"N={N}", "R=0.1", f"seed={s}",
                                              f"relax={relax}", "measure=400", "segments=8",
                                              f"interval={interval}"]))
        for s in range(1, 3):
            jobs.append((f"N{N}_R1_s{s}", ["inv_structure", f"N={N}", "R=1", f"seed={100 + s}",
                                            "relax=20", "measure=200", "segments=2",
                                            f"interval={interval}"]))
    return jobs


def c_tracers():
    """Q4 (Fig. 11): tracers at R = 0.1 and 0.8, centre of mass subtracted or free, 4 seeds,
    a record of 512 N collisions (C/N = 512) or more."""
    jobs = []
    for R, record, interval in [(0.1, 200, 0.01), (0.8, 640, 0.032)]:
        for com in ["subtract", "free"]:
            for s in range(1, 5):
                jobs.append((f"R{R}_{com}_s{s}", ["inv_tracers", f"R={R}", f"com={com}", f"seed={s}",
                                                   "relax=20", f"record={record}",
                                                   f"interval={interval}", "keep=16"]))
    return jobs


def c_correl():
    """Fig. 7: R = 0.4 correlations, N = 1024 (4 seeds) and 4096 (2 seeds), cells of 5 sigma;
    N = 1024 with cells of 3 and 8 sigma (2 seeds)."""
    jobs = [(f"N1024_cell5_s{s}", ["inv_correl", "N=1024", "R=0.4", f"seed={s}", "relax=30",
                                   "measure=300", "cell=5"]) for s in range(1, 5)]
    jobs += [(f"N4096_cell5_s{s}", ["inv_correl", "N=4096", "R=0.4", f"seed={s}", "relax=60",
                                    "measure=300", "cell=5"]) for s in range(1, 3)]
    jobs += [(f"N1024_cell{c}_s{s}", ["inv_correl", "N=1024", "R=0.4", f"seed={s}", "relax=30",
                                      "measure=300", f"cell={c}"]) for c in [3, 8] for s in range(1, 3)]
    return jobs


def c_mu():
    """Q6 (Fig. 10): P(dE) snapshots against run length, R = 0.1 (8 seeds), 0.3 and 0.6 (4 seeds)."""
    jobs = []
    for R, seeds in [(0.1, 8), (0.3, 4), (0.6, 4)]:
        for p in ["anyway", "resample"]:
            for s in range(1, seeds + 1):
                jobs.append((f"R{R}_{p}_s{s}", ["inv_policy", f"R={R}", f"policy={p}", f"seed={s}",
                                                 "relax=30", "measure=400", "rate_dt=1", "cap=1",
                                                 "snaps=2,5,10,20,50,100,200,400"]))
    return jobs


def c_fig5():
    """Fig. 5: a2 and kurtosis at R = 0.6 (N = 4096, the paper's; N = 1024, 256; rotation off;
    phi = 0.05), 4 seeds, 200 + 400 collisions per disk."""
    jobs = []
    for tag, extra in [("N4096", ["N=4096"]), ("N1024", ["N=1024"]), ("N256", ["N=256"]),
                       ("N4096_off", ["N=4096", "policy=off"]),
                       ("N4096_resample", ["N=4096", "policy=resample"]),
                       ("N4096_phi0.05", ["N=4096", "phi=0.05"])]:
        for s in range(1, 5):
            jobs.append((f"{tag}_s{s}", ["inv_tg", "R=0.6"] + extra + [f"seed={s}", "relax_cpp=200",
                                                                        "measure_cpp=400", "sample_cpp=0.5"]))
    return jobs


def c_transient():
    """Q2: R = 0.1 from a random start at the paper's Fig. 1 start energy (m = 2, E0 = 1.652e-3,
    T_g(0) = 1.652e-3), measured from t = 0: the rate and alpha of the first windows."""
    return [(f"{p}_s{s}", ["inv_policy", "R=0.1", "m=2", "init_kT=1.652e-3", f"policy={p}", f"seed={s}",
                           "relax=0", "measure=30", "rate_dt=1", "cap=1048576"])
            for p in ["anyway", "resample", "skip"] for s in range(1, 9)]


def c_places_ref():
    """Q1 (Fig. 3): the places' clustering statistic of the elastic gas (R = 1, undriven, T_g = 7e-4 as the
    R = 0.1 steady state), 4 seeds."""
    return [(f"R1_s{s}", ["inv_policy", "R=1", "init_kT=3.5e-4", f"seed={s}", "relax=10", "measure=200",
                          "rate_dt=1", "cap=1048576"]) for s in range(1, 5)]


CAMPAIGNS = {k[2:]: v for k, v in globals().items() if k.startswith("c_")}


def run(campaign, name, argv):
    out_dir = os.path.join(HERE, "runs", campaign)
    out = os.path.join(out_dir, name + ".json")
    if os.path.exists(out):
        return None
    # The job programs are the paper command's (programs/granulargas/paper);
    # the manifests name them as inv_KIND.
    cmd = ["nice", "-n", "10", GRANULARGAS, "paper-job", argv[0].removeprefix("inv_")] + argv[1:]
    t0 = time.time()
    with open(out + ".tmp", "w") as f, open(out + ".err", "w") as e:
        p = subprocess.Popen(cmd, stdout=f, stderr=e)
        _, status, usage = os.wait4(p.pid, 0)  # this child's own CPU time
        p.returncode = os.waitstatus_to_exitcode(status)
    wall = time.time() - t0
    cpu = usage.ru_utime + usage.ru_stime
    if p.returncode != 0:
        sys.stderr.write(f"{name}: exit {p.returncode}: {open(out + '.err').read()}\n")
        os.remove(out + ".tmp")
        return None
    os.remove(out + ".err")
    os.rename(out + ".tmp", out)
    with open(os.path.join(out_dir, "manifest.tsv"), "a") as m:
        m.write(f"{name}\t{wall:.2f}\t{' '.join(argv)}\t{cpu:.2f}\n")
    return wall


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("campaign", choices=sorted(CAMPAIGNS))
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    os.makedirs(os.path.join(HERE, "runs", a.campaign), exist_ok=True)
    jobs = CAMPAIGNS[a.campaign]()
    t0 = time.time()
    with ThreadPoolExecutor(a.jobs) as ex:
        walls = list(ex.map(lambda j: run(a.campaign, *j), jobs))
    done = [w for w in walls if w is not None]
    print(f"{a.campaign}: {len(done)} jobs run, {sum(done):.0f} s of job wall time, "
          f"{time.time() - t0:.0f} s elapsed")


if __name__ == "__main__":
    main()
