#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Two builds' gg_bench_threads, run alternately, and the table of their medians.

    threads_ab.py run --runs K --out RAW.txt A_BUILD B_BUILD -- BENCH_ARGS...
    threads_ab.py table RAW.txt

`run` calls A_BUILD/bench/gg_bench_threads and B_BUILD/bench/gg_bench_threads
with BENCH_ARGS (one N) in the order A B, B A, A B, ... K times each, so
that a drift of the machine hits both alike, and writes every printed line
to RAW.txt, each run headed "== A run k" or "== B run k"; then prints the
table. `table` prints the table of a RAW.txt written so: for each build the
median and range over its runs of the period's wall time on one thread and
on two (the library's own choice of mode: the tuner), their ratio, the
phases of the block whose every pass split on two threads, and the ratio
by the CPU critical path (as on dedicated cores). The documents' A/B tables
are this output, pasted with the raw file committed beside them.
"""
import argparse
import re
import statistics
import subprocess
import sys

# The phases of the blocks split on one thread and on two (on one, the
# window's events are in "rest": the serial loop's, with what else a period
# does; on two, its events by groups are formed and run apart).
PHASES_ONE = ["kick", "mean", "predictions' scan", "list builds", "rest", "total"]
PHASES_MANY = ["kick", "sums", "mean", "predictions' scan", "list builds", "forming", "events", "rest", "total"]


def parse(text):
    """{build: [run, ...]}, each run a dict of the values it printed."""
    runs = {}
    for block in re.split(r"^== ", text, flags=re.M)[1:]:
        build = block.split()[0]
        r = {}
        m = re.search(r"wall ns/disk/period: 1 thread ([\d.]+), (\d+) threads ([\d.]+): speed-up ([\d.]+)", block)
        if not m:
            continue
        r["one"], r["many"], r["speed-up"] = float(m.group(1)), float(m.group(3)), float(m.group(4))
        m = re.search(r"on dedicated cores .*?speed-up ([\d.]+)", block)
        r["dedicated"] = float(m.group(1)) if m else float("nan")
        m = re.search(r"the tuner's trials on \d+ threads: (\d+), (\d+) of them choosing the split \((\d+)", block)
        if m:
            r["trials"] = tuple(int(x) for x in m.groups())
        for line in block.splitlines():
            m = re.match(r"\s*split on (\d+) threads?\s*, wall ns/disk/period: (.*)", line)
            if not m:
                continue
            key = "split1" if m.group(1) == "1" else "split"
            body = m.group(2).replace("groups: forming", "forming").replace("; events and the rest", ", rest").replace("; total", ", total")
            vals = {}
            for part in body.split(","):
                mm = re.match(r"(.+?) ([\d.]+)$", part.strip())
                # The first of a name: the scan's merge, not the groups'.
                if mm and mm.group(1) not in vals:
                    vals[mm.group(1)] = float(mm.group(2))
            r[key] = vals
        runs.setdefault(build, []).append(r)
    return runs


def spread(values):
    values = [v for v in values if v == v]
    if not values:
        return "-"
    return f"{statistics.median(values):.2f} ({min(values):.2f}-{max(values):.2f})"


def table(text):
    runs = parse(text)
    builds = sorted(runs)
    out = ["| | " + " | ".join(f"{b} ({len(runs[b])} runs)" for b in builds) + " |",
           "|---|" + "---|" * len(builds)]

    def row(name, get):
        out.append(f"| {name} | " + " | ".join(spread([get(r) for r in runs[b]]) for b in builds) + " |")

    row("1 thread", lambda r: r["one"])
    row("2 threads, the tuner's choice", lambda r: r["many"])
    row("speed-up", lambda r: r["speed-up"])
    row("speed-up by the CPU critical path", lambda r: r["dedicated"])
    for p in PHASES_ONE:
        row(f"split on 1 thread: {p}", lambda r, p=p: r.get("split1", {}).get(p, float("nan")))
    for p in PHASES_MANY:
        row(f"split on 2 threads: {p}", lambda r, p=p: r.get("split", {}).get(p, float("nan")))
    trials = {b: [r["trials"] for r in runs[b] if "trials" in r] for b in builds}
    out.append("| the tuner's trials: chose the split (with the groups) of all | " + " | ".join(
        f"{sum(t[1] for t in trials[b])} ({sum(t[2] for t in trials[b])}) of {sum(t[0] for t in trials[b])}"
        for b in builds) + " |")
    return "\n".join(out)


def run(argv):
    """Runs the two builds alternately; returns the printed lines, headed."""
    sep = argv.index("--") if "--" in argv else len(argv)
    parser = argparse.ArgumentParser(prog="threads_ab.py run")
    parser.add_argument("--runs", type=int, required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("a")
    parser.add_argument("b")
    opts = parser.parse_args(argv[:sep])
    args = argv[sep + 1:]
    text = ""
    for r in range(opts.runs):
        for name in ("AB" if r % 2 == 0 else "BA"):
            build = opts.a if name == "A" else opts.b
            done = subprocess.run([f"{build}/bench/gg_bench_threads", *args], capture_output=True, text=True,
                                  check=True)
            text += f"== {name} run {r + 1} ({build})\n" + done.stdout
    with open(opts.out, "w") as f:
        f.write(text)
    return text


def main():
    if len(sys.argv) >= 3 and sys.argv[1] == "table":
        print(table(open(sys.argv[2]).read()))
    elif len(sys.argv) >= 2 and sys.argv[1] == "run":
        print(table(run(sys.argv[2:])))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
