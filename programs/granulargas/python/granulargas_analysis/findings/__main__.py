# SPDX-License-Identifier: GPL-3.0-or-later
"""python3 -m granulargas_analysis.findings report | input-hash (see the package's docstring)."""
import argparse
import sys

from ..paper.__main__ import check_hash
from ..paper.plan import REPORT_MODULES, input_hash
from . import __doc__ as DOC

MODULES = REPORT_MODULES + ["findings"]


def main():
    ap = argparse.ArgumentParser(description=DOC.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("report", help="the sections' numbers from the runs in DIR")
    r.add_argument("dir")
    r.add_argument("--plan", required=True)
    r.add_argument("--doc", help="write results.md (the index) and each section beside it, in its stem as a folder")
    r.add_argument("--section", action="append", help="only these sections (q1, q7, ...)")
    r.add_argument("--quick", action="store_true", help="(ignored: the findings have no short plan)")
    r.add_argument("--exe", help="the granulargas program, for its and the library's version")
    h = sub.add_parser("input-hash")
    h.add_argument("--plan", required=True)
    h.add_argument("--doc")
    h.add_argument("--exe")
    a = ap.parse_args()
    ours = input_hash(a.plan, a.exe, MODULES)
    if a.cmd == "input-hash":
        if not a.doc:
            print(ours)
            return 0
        return check_hash(a.doc, ours, f"granulargas paper --plan {a.plan} -o findings --doc {a.doc}")
    from .report import report
    return report(a.dir, a.section, a.doc, ours, a.plan)


if __name__ == "__main__":
    sys.exit(main())
