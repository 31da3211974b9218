# SPDX-License-Identifier: GPL-3.0-or-later
"""The report of `granulargas paper`: every figure's rows, the --quick bands,
the table printed, and with --doc the document and its figures."""
import json
import os
import sys

from . import (collision_counts, correlations, cutoff, elastic, pictures, places, rates, relaxation, robustness,
               structure, structure_r, temperature, tracers, trajectory, velocity_correlations)
from .context import Ctx
from .document import write_doc

FIGURES = [relaxation.fig1, rates.fig2, collision_counts.fig2a, pictures.fig3, places.fig3_4, temperature.fig5,
           temperature.fig6, correlations.fig7, velocity_correlations.fig7bc, structure.fig8_9, elastic.fig8,
           structure_r.fig9c, places.fig10, cutoff.fig10a, tracers.fig11, trajectory.fig11a, robustness.robust]


def report(d, quick, doc, input_hash):
    ctx = Ctx(d, quick)
    if doc:
        ctx.figdir = os.path.splitext(doc)[0]
    failed = []
    for fn in FIGURES:
        try:
            fn(ctx)
        except Exception as e:  # a missing run: say which figure, keep the others
            failed.append(f"{fn.__name__}: {type(e).__name__}: {e}")
    with open(os.path.join(d, "paper.json")) as f:
        record = json.load(f)
    runs = sum(c["runs"] for c in record["campaigns"])
    cpu = sum(c["cpu_seconds"] for c in record["campaigns"])
    print("| quantity | paper | ours | kinetic theory | run length | verdict |")
    print("|---|---|---|---|---|---|")
    for r in ctx.rows:
        print("| " + " | ".join(r) + " |")
    marg = [v for v in ctx.verdicts if v.marginal]
    print(f"\n{len(ctx.verdicts)} verdicts, {len(marg)} marginal" + "".join(
        f"\n  marginal: {v.what}: {v.word()}, {v.q:.2f} of the threshold; {v.seeds_text()}" for v in marg))
    print(f"\n{runs} runs, {cpu:.0f} CPU s (user + system, each run's own thread)")
    for f in failed:
        print(f"analysis failed: {f}", file=sys.stderr)
    bad = [c for c in ctx.checks if not c[5]]
    if quick:
        print("\n--quick bands:")
        for what, v, lo, hi, basis, ok in ctx.checks:
            print(f"  {'ok  ' if ok else 'FAIL'} {what}: {v:.5g} in [{lo:.5g}, {hi:.5g}] ({basis})")
    if doc:
        write_doc(ctx, doc, input_hash, record)
    if failed:
        return 1
    if quick and bad:
        print(f"{len(bad)} headline number(s) outside their bands", file=sys.stderr)
        return 5
    return 0
