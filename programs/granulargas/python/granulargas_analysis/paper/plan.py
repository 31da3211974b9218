# SPDX-License-Identifier: GPL-3.0-or-later
"""The plan of `granulargas paper` (share/granulargas/paper/plan.toml) and the
hash of the report's inputs: the plan, every sweep file it names and every
base scene those name, the same of the quick plan beside it (quick.toml: the
full run derives its bands) (by content and by their names relative to the plan's
folder, so that the source tree, a build tree and an installed program give
the same hash), the analysis that writes the report, and the program's and
library's versions."""
import hashlib
import os
import subprocess
import tomllib

ANALYSIS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The modules the report's numbers come from (not the figures of a run, not the findings).
REPORT_MODULES = ["stats.py", "theory.py", "folders.py", "tables.py", "verdicts.py", "paper"]


def load(path):
    with open(path, "rb") as f:
        return tomllib.load(f)["campaign"]


def input_files(plan_path):
    """(name relative to the plan's folder, absolute path) of the plan, its sweeps and their scenes."""
    root = os.path.dirname(os.path.abspath(plan_path))
    quick = os.path.join(root, "quick.toml")
    plans = [os.path.abspath(plan_path)] + ([quick] if os.path.exists(quick) and quick != os.path.abspath(plan_path)
                                            else [])
    files = list(plans)
    for c in [c for p in plans for c in load(p)]:
        sweep = os.path.normpath(os.path.join(root, c["sweep"]))
        files.append(sweep)
        with open(sweep, "rb") as f:
            scene = tomllib.load(f).get("sweep", {}).get("scene")
        if scene:
            files.append(os.path.normpath(os.path.join(os.path.dirname(sweep), scene)))
    seen, out = set(), []
    for f in files:
        if f not in seen:
            seen.add(f)
            out.append((os.path.relpath(f, root), f))
    return out


def analysis_files(modules):
    out = []
    for m in modules:
        p = os.path.join(ANALYSIS, m)
        if os.path.isdir(p):
            out += sorted(os.path.join(p, f) for f in os.listdir(p) if f.endswith(".py"))
        else:
            out.append(p)
    return out


def input_hash(plan_path, exe=None, modules=REPORT_MODULES):
    h = hashlib.sha256()
    for name, path in input_files(plan_path):
        h.update(name.encode())
        with open(path, "rb") as f:
            h.update(f.read())
    for path in analysis_files(modules):
        h.update(os.path.relpath(path, ANALYSIS).encode())
        with open(path, "rb") as f:
            h.update(f.read())
    exe = exe or os.environ.get("GRANULARGAS_EXE")
    if exe:
        h.update(subprocess.run([exe, "--version"], capture_output=True, text=True, check=True).stdout.encode())
    return h.hexdigest()
