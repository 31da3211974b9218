#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every job kind of `granulargas paper` on a tiny system: exit 0, one JSON
object with the keys the analysis reads, and physical values (so that the
sanitizer and Debug builds run the job code too; `paper_quick` runs the real
plan in the Release build). A bad argument must fail with a message.

    check_paper_jobs.py GRANULARGAS
"""
import json
import subprocess
import sys

exe = sys.argv[1]
small = ["N=64", "m=2"]
jobs = {
    "policy": (["R=0.1", "relax=1", "measure=2", "W=512", "cap=4096"],
               ["rate_all", "rate_norep", "repeat_fraction", "all_alpha_windows", "norep_long_logP", "deall_dE"]),
    "tg": (["R=0.6", "relax_cpp=5", "measure_cpp=10"], ["T_g", "a2", "kurtosis", "v2_edges"]),
    "relax": (["R=0.8", "t_total=4", "fits=2", "t_steady=2", "blocks=4"], ["fit_tau", "energy", "time"]),
    "structure": (["R=0.1", "relax=1", "measure=4", "segments=2"], ["k", "seg0_S_rho_raw", "seg1_S_v_raw"]),
    "tracers": (["R=0.1", "com=free", "relax=1", "record=4", "interval=0.02", "tracers=4", "keep=2"],
                ["frequency", "S_com", "x_comdisp"]),
    "correl": (["R=0.4", "relax=1", "measure=4", "cell=3"], ["r", "C_rhorho", "C_perp"]),
}
for kind, (args, keys) in jobs.items():
    p = subprocess.run([exe, "paper-job", kind] + small + args, capture_output=True, text=True, timeout=120)
    if p.returncode != 0:
        sys.exit(f"paper-job {kind} exited {p.returncode}: {p.stderr}")
    d = json.loads(p.stdout)
    missing = [k for k in keys if k not in d]
    if missing:
        sys.exit(f"paper-job {kind}: no {missing}")
    if d["m"] != 2 or d["N"] != 64:
        sys.exit(f"paper-job {kind}: arguments not applied (N = {d['N']}, m = {d['m']})")
tg = json.loads(subprocess.run([exe, "paper-job", "tg"] + small + jobs["tg"][0], capture_output=True,
                               text=True).stdout)
if not 0 < tg["T_g"] < 1:
    sys.exit(f"T_g = {tg['T_g']}")
pol = json.loads(subprocess.run([exe, "paper-job", "policy"] + small + jobs["policy"][0], capture_output=True,
                                text=True).stdout)
if not (0 < pol["repeat_fraction"] < 1 and pol["rate_norep"] < pol["rate_all"]):
    sys.exit(f"repeats: fraction {pol['repeat_fraction']}, rates {pol['rate_all']}, {pol['rate_norep']}")
for bad in [["tg", "N=-5"], ["nosuchkind"], []]:
    p = subprocess.run([exe, "paper-job"] + bad, capture_output=True, text=True, timeout=60)
    if p.returncode == 0 or not p.stderr.strip():
        sys.exit(f"paper-job {bad}: exit {p.returncode}, message {p.stderr!r}")
print("paper jobs: ok")
