#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Run the C reference scenario and a binding's version of it and compare
their "name value" lines: the same names in the same order, integers
exactly, other numbers to a relative tolerance (default 1e-12). A floating
value that happens to be integral ("%.17g" prints 1.0 as "1") may be
spelled as a float by the binding ("1.0", "1e0"): where only one side is
an integer literal, the two must be equal in value, exactly. Prints how
many values agree bit for bit.

Usage: compare.py [--rtol R] -- C_COMMAND... -- BINDING_COMMAND...
"""
import subprocess
import sys


def run(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    lines = [line.split() for line in out.splitlines() if line.strip()]
    bad = [line for line in lines if len(line) != 2]
    if bad:
        sys.exit(f"{cmd[0]}: not a 'name value' line: {bad[0]}")
    return lines


def is_integer(word):
    return word.lstrip("-").isdigit()


def main(argv):
    rtol = 1e-12
    if argv[:1] == ["--rtol"]:
        rtol = float(argv[1])
        argv = argv[2:]
    if argv[:1] != ["--"] or argv[1:].count("--") != 1:
        sys.exit(__doc__)
    k = argv.index("--", 1)
    ref, got = run(argv[1:k]), run(argv[k + 1:])
    if [n for n, _ in ref] != [n for n, _ in got]:
        sys.exit(f"names differ:\n C: {[n for n, _ in ref]}\n binding: {[n for n, _ in got]}")
    failures, bitwise, worst = [], 0, 0.0
    for (name, a), (_, b) in zip(ref, got):
        if is_integer(a) and is_integer(b):
            ok = a == b
            rel = 0.0 if ok else float("inf")
        elif is_integer(a) or is_integer(b):
            ok = float(a) == float(b)
            rel = 0.0 if ok else float("inf")
        else:
            x, y = float(a), float(b)
            rel = abs(x - y) / max(abs(x), abs(y)) if x != y else 0.0
            ok = rel <= rtol
        bitwise += float(a) == float(b)
        worst = max(worst, rel)
        if not ok:
            failures.append(f"{name}: C {a}, binding {b} (relative {rel:.3g})")
    print(f"{len(ref)} values, {bitwise} identical bit for bit, largest relative difference {worst:.3g}")
    if failures:
        print("\n".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
