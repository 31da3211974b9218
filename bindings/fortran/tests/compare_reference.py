#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Run the C reference scenario and a binding's, compare their "name value"
lines: the same names in the same order, integers equal, reals within 1e-12
relative. Reports how many reals agree bitwise (17 significant digits
round-trip a double, so equal parsed values are equal bits).
Usage: compare_reference.py C_PROGRAM BINDING_PROGRAM [ARGS...]"""
import subprocess
import sys


def run(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return [line.split() for line in out.splitlines() if line.strip()]


def main():
    ref, got = run([sys.argv[1]]), run(sys.argv[2:])
    if len(ref) < 50 or [r[0] for r in ref] != [g[0] for g in got]:
        print("names differ:\n C:", [r[0] for r in ref], "\n binding:", [g[0] for g in got])
        return 1
    bad = bitwise = reals = 0
    for (name, a), (_, b) in zip(ref, got):
        if a.lstrip("-").isdigit() and b.lstrip("-").isdigit():
            if int(a) != int(b):
                print(f"{name}: C {a}, binding {b}")
                bad += 1
            continue
        x, y = float(a), float(b)
        reals += 1
        bitwise += x == y
        if not abs(x - y) <= 1e-12 * max(abs(x), abs(y)):
            print(f"{name}: C {a}, binding {b}, relative {abs(x - y) / max(abs(x), abs(y)):.3g}")
            bad += 1
    print(f"{len(ref)} lines: {len(ref) - reals} integers equal, {reals} reals "
          f"({bitwise} bitwise equal), {bad} beyond 1e-12")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
