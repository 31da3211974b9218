# SPDX-License-Identifier: GPL-3.0-or-later
"""The report of `granulargas paper`: every figure's rows, the --quick bands
(derived by the full run, checked by --quick: bands.py), the table printed,
and with --doc the document and its figures."""
import json
import os
import sys

from . import (bands as qbands, collision_counts, correlations, cutoff, elastic, pictures, places, rates, relaxation,
               robustness, structure, structure_r, temperature, tracers, trajectory, velocity_correlations)
from .context import Ctx
from .document import write_doc

FIGURES = [relaxation.fig1, rates.fig2, collision_counts.fig2a, pictures.fig3, places.fig3_4, temperature.fig5,
           temperature.fig6, correlations.fig7, velocity_correlations.fig7bc, structure.fig8_9, elastic.fig8,
           structure_r.fig9c, places.fig10, cutoff.fig10a, tracers.fig11, trajectory.fig11a, robustness.robust]


def quick_bands(ctx, bands_file, perturbed):
    """--quick: each checked number against its band; the exit status (0, 1 stale bands, 5 outside)."""
    if not os.path.exists(bands_file):
        print(f"{bands_file}: no bands (the full run writes them)", file=sys.stderr)
        return 1
    with open(bands_file) as f:
        res = qbands.judge(ctx, json.load(f), perturbed)
    print(f"\n--quick bands ({bands_file}; ok/FAIL, sanity check or test):")
    for r in res:
        print(qbands.line(r))
    with open(os.path.join(ctx.dir, "quick_bands.json"), "w") as f:
        json.dump([{k: v for k, v in r.items() if k != "band"} for r in res], f, indent=1)
    stale = [r for r in res if r.get("problem")]
    if stale:
        print(f"{len(stale)} band(s) not of these runs' configuration: " + "; ".join(r["problem"] for r in stale),
              file=sys.stderr)
        return 1
    bad = [r for r in res if not r["ok"]]
    if bad:
        print(f"{len(bad)} headline number(s) outside their bands", file=sys.stderr)
        return 5
    return 0


def full_bands(ctx, d, doc, plan):
    """The full run: the --quick bands from its own runs, into d/bands.json (and beside the document)."""
    quick_plan = os.path.join(os.path.dirname(os.path.abspath(plan)), "quick.toml")
    if not os.path.exists(quick_plan):
        return None
    try:
        b = qbands.derive(d, FIGURES, quick_plan)
    except RuntimeError as e:
        print(f"no --quick bands: {e}", file=sys.stderr)
        return None
    if b is None:
        print("no --quick bands: this plan does not run every quick campaign's configuration", file=sys.stderr)
        return None
    for path in [os.path.join(d, "bands.json")] + ([os.path.join(ctx.figdir, "bands.json")] if doc else []):
        qbands.write(b, path)
    print(f"\n--quick bands derived ({len(b['bands'])}): " + ", ".join(
        f"{x['quantity']} [{x['lo']:.4g}, {x['hi']:.4g}] {x['kind']}" for x in b["bands"]))
    return b


def report(d, quick, doc, input_hash, plan, bands_file=None, perturbed=False):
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
    ctx.bands = None if quick or failed else full_bands(ctx, d, doc, plan)
    if doc:
        write_doc(ctx, doc, input_hash, record)
    if failed:
        return 1
    if quick:
        return quick_bands(ctx, bands_file or os.path.join(os.path.dirname(os.path.abspath(plan)), "bands.json"),
                           perturbed)
    return 0
