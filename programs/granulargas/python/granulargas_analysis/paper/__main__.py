# SPDX-License-Identifier: GPL-3.0-or-later
"""python3 -m granulargas_analysis.paper report | input-hash (see the package's docstring)."""
import argparse
import re
import sys

from . import __doc__ as DOC
from .plan import input_hash


def check_hash(doc, ours, how="granulargas paper --doc docs/reproduction.md"):
    text = open(doc).read()
    m = re.search(r"input hash `([0-9a-f]{64})`", text)
    if not m:
        print(f"{doc}: no input hash recorded", file=sys.stderr)
        return 1
    if m.group(1) != ours:
        print(f"{doc} records input hash {m.group(1)}, the inputs now hash to {ours}: "
              f"rerun `{how}`", file=sys.stderr)
        return 1
    print(f"{doc}: input hash {ours} matches")
    return 0


def main():
    ap = argparse.ArgumentParser(description=DOC.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("report")
    r.add_argument("dir")
    r.add_argument("--plan", required=True)
    r.add_argument("--quick", action="store_true")
    r.add_argument("--doc")
    r.add_argument("--exe", help="the granulargas program, for its and the library's version")
    r.add_argument("--bands", help="--quick: the bands (default: bands.json beside the plan)")
    r.add_argument("--perturbed", action="store_true",
                   help="--quick: the runs are deliberately not the bands' configuration (the perturbation test)")
    h = sub.add_parser("input-hash")
    h.add_argument("--plan", required=True)
    h.add_argument("--doc")
    h.add_argument("--exe", help="the granulargas program, for its and the library's version")
    a = ap.parse_args()
    if a.cmd == "input-hash":
        ours = input_hash(a.plan, a.exe)
        if not a.doc:
            print(ours)
            return 0
        return check_hash(a.doc, ours)
    from .report import report
    return report(a.dir, a.quick, a.doc, input_hash(a.plan, a.exe), a.plan, a.bands, a.perturbed)


if __name__ == "__main__":
    sys.exit(main())
