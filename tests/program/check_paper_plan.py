#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The plans of `granulargas paper` read and checked without running
(--check: every sweep expanded, every scene checked by the library), so that
the sanitizer and Debug builds read them too; a bad plan is refused with
exit status 2 and a message naming the file, line and key.

    check_paper_plan.py GRANULARGAS SOURCE_DIR

The findings' plan (docs/reproduction/findings/plan.toml, whose report is
granulargas_analysis.findings) is read and checked the same way.
"""
import os
import subprocess
import sys
import tempfile

exe, source = sys.argv[1], sys.argv[2]
findings = os.path.join(source, "docs", "reproduction", "findings", "plan.toml")
for args, campaigns, runs, report in [([], 35, 1260, "granulargas_analysis.paper"),
                                      (["--quick"], 12, 38, "granulargas_analysis.paper"),
                                      (["--plan", findings], 26, 688, "granulargas_analysis.findings")]:
    p = subprocess.run([exe, "paper", "--check"] + args, capture_output=True, text=True, timeout=120)
    last = p.stdout.strip().splitlines()[-1] if p.stdout.strip() else ""
    if p.returncode != 0 or not last.startswith(f"{campaigns} campaigns, {runs} runs") or \
            not last.endswith(f"report: {report}"):
        sys.exit(f"paper --check {args}: exit {p.returncode}, {last!r}, {p.stderr}")
work = tempfile.mkdtemp()
bad = {
    "[[campaign]]\nname = \"a/b\"\nsweep = \"x.toml\"\n": "plan.toml:2:8: campaign[0].name",
    "[[campaign]]\nname = \"a\"\n": "plan.toml:1:1: campaign[0]: a campaign needs name and sweep",
    "[[campaign]]\nname = \"a\"\nsweep = \"missing.toml\"\n": "missing.toml: no such file",
    "[[campaign]]\nname = \"a\"\nsweep = \"s.toml\"\ncost = -1\n": "plan.toml:4:8: campaign[0].cost",
    "[[campaign]]\nname = \"a\"\nsweep = \"s.toml\"\n[[campaign]]\nname = \"a\"\nsweep = \"s.toml\"\n":
        "campaign[1].name: \"a\" is used twice",
    "[other]\n": "plan.toml:1:2: other: unknown key",
    "report = \"os; rm\"\n[[campaign]]\nname = \"a\"\nsweep = \"s.toml\"\n":
        "plan.toml:1:10: report: \"os; rm\" is not a Python module name",
    "report = \"granulargas_analysis.\"\n[[campaign]]\nname = \"a\"\nsweep = \"s.toml\"\n":
        "report: \"granulargas_analysis.\" is not a Python module name",
}
with open(os.path.join(work, "s.toml"), "w") as f:
    f.write("[sweep]\nseeds = [1]\n[scene]\nrun.duration = 1.0\n")
for text, want in bad.items():
    with open(os.path.join(work, "plan.toml"), "w") as f:
        f.write(text)
    p = subprocess.run([exe, "paper", "--check", "--plan", os.path.join(work, "plan.toml")],
                       capture_output=True, text=True, timeout=60)
    if p.returncode != 2 or want not in p.stderr:
        sys.exit(f"plan {text!r}: exit {p.returncode}, {p.stderr!r} (wanted {want!r})")
print("paper plans: ok")
