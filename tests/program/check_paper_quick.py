#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""`granulargas paper --quick` from an empty folder: every job runs, the
analysis checks each headline number against its band (exit 5 if one is
outside), and the report's figures and table are written.

    check_paper_quick.py GRANULARGAS WORKDIR
"""
import os
import shutil
import subprocess
import sys

exe, work = sys.argv[1], sys.argv[2]
out = os.path.join(work, "paper-quick")
shutil.rmtree(out, ignore_errors=True)  # a resumed folder would skip the runs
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
text = open(doc).read()
for piece in ["| quantity | paper | ours |", "alpha", "m = 2", "input hash `"]:
    if piece not in text:
        sys.exit(f"{doc} lacks {piece!r}")
# A job that fails must fail the command (exit 1), not be skipped.
p = subprocess.run([exe, "paper-job", "policy", "N=-5"], capture_output=True, text=True)
if p.returncode == 0:
    sys.exit("paper-job with N=-5 succeeded")
print("paper --quick: ok")
