#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""`granulargas paper --quick` from an empty folder: every run of the quick
plan's sweeps, the report checking each headline number against the band the
full run derived (bands.json; exit 5 if one is outside), the document and its
figures; then the same command again, which finds every run done and only
writes the report.

    check_paper_quick.py GRANULARGAS WORKDIR
"""
import json
import os
import shutil
import subprocess
import sys

exe, work = sys.argv[1], sys.argv[2]
out = os.path.join(work, "paper-quick")
shutil.rmtree(out, ignore_errors=True)
os.makedirs(work, exist_ok=True)
doc = os.path.join(out, "reproduction.md")
p = subprocess.run([exe, "paper", "--quick", "-q", "-o", out, "--doc", doc], capture_output=True, text=True)
sys.stdout.write(p.stdout)
sys.stderr.write(p.stderr)
if p.returncode != 0:
    sys.exit(f"granulargas paper --quick exited {p.returncode}")
bands = [l for l in p.stdout.splitlines() if l.startswith("  ok ") or l.startswith("  FAIL ")]
if len(bands) < 15 or any(l.startswith("  FAIL") for l in bands):
    sys.exit(f"expected at least 15 bands, all ok; got {len(bands)}")
# Each band is the full run's (bands.json), of these runs' configuration, and says whether it tests physics.
judged = json.load(open(os.path.join(out, "quick_bands.json")))
kinds = [r["kind"] for r in judged]
if len(judged) != len(bands) or any("lo" not in r or r.get("problem") for r in judged) or \
        kinds.count("sanity") < 4 or kinds.count("test") < 12:
    sys.exit(f"quick_bands.json: {judged}")
text = open(doc).read()
for piece in ["| quantity | paper | ours |", "alpha", "m = 2", "input hash `"]:
    if piece not in text:
        sys.exit(f"{doc} lacks {piece!r}")
# Each campaign is a sweep folder with the outputs of `granulargas sweep`.
record = json.load(open(os.path.join(out, "paper.json")))
for c in record["campaigns"]:
    for f in ["results.csv", "results.json", "fits.json", "sweep.json", "timing.csv"]:
        if not os.path.exists(os.path.join(out, c["name"], f)):
            sys.exit(f"campaign {c['name']} has no {f}")
    if c["finished"] != c["runs"] or not c["cpu_seconds"] > 0:
        sys.exit(f"campaign {c['name']}: {c}")
# Again: every run is kept, only the report is written (no new session).
p = subprocess.run([exe, "paper", "--quick", "-q", "-o", out], capture_output=True, text=True)
again = json.load(open(os.path.join(out, "paper.json")))
if p.returncode != 0 or len(again["sessions"]) != len(record["sessions"]):
    sys.exit(f"the second run: exit {p.returncode}, sessions {again['sessions']}: {p.stderr}")
print("paper --quick: ok")
