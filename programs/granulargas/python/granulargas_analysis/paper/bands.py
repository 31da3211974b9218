# SPDX-License-Identifier: GPL-3.0-or-later
"""The --quick bands, derived by the full run from its own runs and read by
--quick (bands.json).

Every band is on a number the quick analysis computes (ctx.check) as the mean
of n_q per-seed values, n_q the quick plan's seeds. The full plan runs each
quick campaign's configuration with n_f >= 16 seeds (SOURCES: the full
campaign that holds it); the full run analyses each of those seeds alone, as
the quick plan would analyse a plan of one seed, which gives n_f independent
per-seed values x_i of every checked number in the quick configuration
itself, nothing scaled from another run length or N. Then

    band = mean(x) +- k s sqrt(1/n_q + 1/n_f)

s the standard deviation of the x_i, k Student's t quantile with n_f - 1
degrees of freedom at two-sided P = 1e-4: the prediction interval of a mean
of n_q new seeds, so that an engine with the same physics and another random
stream falls outside with probability 1e-4 per band (for normal x_i; the
quick seeds are among the n_f, which makes it smaller). k is 5.24 for 16
seeds, 4.46 for 32, 3.99 for 160 (3.89 for infinitely many).

A band is a *sanity* check when its value is fixed by something other than
the model's physics (dimensional analysis, the box, ballistic flight): it
catches a broken pipeline, not wrong physics. The others are *tests*.

Each band records the configuration of the runs it came from (a hash of
each run's resolved scene without its name, seed and output); --quick
refuses a band whose runs are of another configuration or number of seeds,
unless told the runs are deliberately perturbed (the perturbation test).
"""
import hashlib
import json
import math
import os
import tomllib

import numpy as np

from ..stats import t_quantile
from .campaigns import campaign_runs, matches
from .context import Ctx

P_FAIL = 1e-4
RULE = ("Each --quick band is derived by the full run from its own runs: the full plan runs every quick campaign's "
        "configuration with n_f >= 16 seeds; each seed is analysed alone, exactly as --quick analyses its runs, "
        "which gives n_f per-seed values of every number --quick checks, in the quick configuration itself. The band "
        "is mean +- k s sqrt(1/n_q + 1/n_f), s their standard deviation, n_q the quick plan's seeds, and k Student's "
        "t quantile for n_f - 1 degrees of freedom at two-sided P = 1e-4 (5.24 for 16 seeds, 4.46 for 32, 3.99 for "
        "160): the prediction interval of a mean of n_q new seeds, so that a correct engine with another random "
        "stream fails a band with probability 1e-4 (for normally distributed per-seed values). A *sanity* band is on "
        "a value fixed by something other than the model's physics (dimensional analysis, the box, ballistic "
        "flight), and catches a broken pipeline, not wrong physics; the others are *tests*. Every band is in units a "
        "perturbation that cannot change the physics leaves alone (energies as T_g = 2E/m, independent of the mass "
        "under velocity kicks). The full run writes them to bands.json with the configuration (a hash of the runs' "
        "resolved scenes) and seeds they came from; --quick refuses a band whose runs are of another configuration.")

# Each quick campaign: the full plan's campaign that runs its configuration with more seeds, and the values
# that pick its runs out of that campaign.
SOURCES = {
    "fig1_steady": ("fig1_steady", {}), "fig1_above": ("fig1_above", {}), "fig1_below": ("fig1_below", {}),
    "transient": ("transient", {}), "policy_anyway": ("policy_anyway", {}), "r08": ("r08", {}),
    "fig5": ("fig5_small", {"N": 1024}), "grid": ("grid_quick", {}), "correl_N1024": ("correl_N1024", {}),
    "structure_N1024": ("structure_N1024", {"R": 0.1}), "elastic_N1024": ("elastic_N1024", {}),
    "tracers_R0.1": ("tracers_R0.1", {"com": "free"}),
}
MIN_SEEDS = 16
SCENE_SKIP = ("name", "seed", "output", "checkpoint")  # what differs between runs of one configuration


def scene_key(view):
    """The configuration of a run: a hash of its resolved scene without its name, seed and output."""
    s = {k: v for k, v in view.run.scene.items() if k not in SCENE_SKIP}
    return hashlib.sha256(json.dumps(s, sort_keys=True).encode()).hexdigest()[:16]


def quick_seeds(quick_plan):
    """Each campaign of the quick plan: its sweep's seeds."""
    with open(quick_plan, "rb") as f:
        plan = tomllib.load(f)["campaign"]
    out = {}
    for c in plan:
        with open(os.path.join(os.path.dirname(os.path.abspath(quick_plan)), c["sweep"]), "rb") as f:
            out[c["name"]] = list(tomllib.load(f)["sweep"]["seeds"])
    return out


class Pool:
    """A source campaign's runs of one quick configuration, by seed."""

    def __init__(self, d, source, params):
        self.source, self.params = source, params
        self.by_seed = {}
        for v in campaign_runs(d, source, **params):
            self.by_seed.setdefault(int(v["seed"]), []).append(v)
        self.seeds = sorted(self.by_seed)
        self.keys = sorted({scene_key(v) for vs in self.by_seed.values() for v in vs})


class Replica(Ctx):
    """The quick analysis of one seed of every source: the runs of quick campaign c are the i-th seed's of its
    source (the (i mod n)-th where the source has fewer, whose checks are then not kept)."""

    def __init__(self, d, pools, i):
        super().__init__(d, True)
        self.pools, self.i = pools, i

    def runs(self, campaign, **params):
        p = self.pools.get(campaign)
        if p is None or not p.seeds:
            return []
        return [v for v in p.by_seed[p.seeds[self.i % len(p.seeds)]]
                if all(matches(v[k], w) for k, w in params.items())]


def per_seed_values(d, figures, pools):
    """Each checked number: its per-seed values over the seeds every campaign it reads has, and its check."""
    values, checks, need = {}, {}, {}
    for i in range(max(len(p.seeds) for p in pools.values())):
        rep = Replica(d, pools, i)
        for fn in figures:
            if i and need.get(fn, 0) <= i:
                continue
            start = len(rep.checks)
            fn(rep)  # a failure here is the quick analysis failing on one seed: no band is derived
            for c in rep.checks[start:]:
                n_f = min(len(pools[x].seeds) for x in c["campaigns"])
                if i == 0:
                    need[fn] = max(need.get(fn, 0), n_f)
                    checks[c["what"]] = c
                if i < n_f:
                    values.setdefault(c["what"], []).append(float(c["value"]))
    return values, checks


def band(what, x, check, pools, quick):
    x = np.asarray(x, float)
    camps = check["campaigns"]
    n_q = {len(quick[c]) for c in camps}
    if len(n_q) != 1:
        raise RuntimeError(f"bands: {what} reads campaigns of different seed counts {n_q}")
    n_q, n_f = n_q.pop(), len(x)
    if n_f < MIN_SEEDS or not np.all(np.isfinite(x)):
        raise RuntimeError(f"bands: {what} has {n_f} finite per-seed values (at least {MIN_SEEDS} needed)")
    m, s = float(x.mean()), float(x.std(ddof=1))
    k = t_quantile(P_FAIL, n_f - 1)
    hw = k * s * math.sqrt(1 / n_q + 1 / n_f)
    # The quick plan's seeds are the first n_q of every source here: with the same engine it gives this value.
    first = all(quick[c] == pools[c].seeds[:n_q] for c in camps)
    return {"quantity": what, "kind": "sanity" if check["sanity"] else "test", "sanity": check["sanity"] or "",
            "centre": m, "half_width": hw, "lo": m - hw, "hi": m + hw, "k": k, "P": P_FAIL, "sd_per_seed": s,
            "n_full": n_f, "n_quick": n_q, "quick_value": float(x[:n_q].mean()) if first else None,
            "rule": "mean +- k s sqrt(1/n_q + 1/n_f), k = Student t quantile (n_f - 1 dof, two-sided P)",
            "campaigns": {c: {"source": pools[c].source, "select": pools[c].params, "seeds": pools[c].seeds[:n_f],
                              "configurations": pools[c].keys} for c in camps}}


def derive(d, figures, quick_plan):
    """The bands from a full run's folder d (None when d lacks a source campaign: not the full plan)."""
    quick = quick_seeds(quick_plan)
    pools = {c: Pool(d, *SOURCES[c]) for c in quick if c in SOURCES}
    if set(pools) != set(quick) or not all(p.seeds for p in pools.values()):
        return None
    values, checks = per_seed_values(d, figures, pools)
    return {"rule": RULE, "P": P_FAIL, "quick_plan": os.path.basename(quick_plan),
            "bands": [band(w, values[w], checks[w], pools, quick) for w in checks]}


def write(bands, path):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        json.dump(bands, f, indent=1)
        f.write("\n")


def judge(ctx, bands, perturbed=False):
    """Each check of a --quick run against its band: dicts with ok, and problem when the band is missing or of
    another configuration or number of seeds (not a problem when perturbed: the configuration then differs on
    purpose)."""
    by = {b["quantity"]: b for b in bands["bands"]}
    out = []
    for c in ctx.checks:
        b = by.get(c["what"])
        r = {"quantity": c["what"], "value": float(c["value"]), "kind": "sanity" if c["sanity"] else "test"}
        if b is None:
            r.update(ok=False, problem="no band in bands.json: rerun the full plan")
            out.append(r)
            continue
        r.update(lo=b["lo"], hi=b["hi"], ok=bool(np.isfinite(r["value"]) and b["lo"] <= r["value"] <= b["hi"]),
                 band=b, quick_value=b.get("quick_value"))
        for camp in c["campaigns"]:
            runs = ctx.runs(camp)
            keys = sorted({scene_key(v) for v in runs})
            src = b["campaigns"].get(camp, {})
            if len(runs) and len({int(v["seed"]) for v in runs}) != b["n_quick"]:
                r["problem"] = f"{camp} has {len({int(v['seed']) for v in runs})} seeds, the band {b['n_quick']}"
            elif keys != src.get("configurations") and not perturbed:
                r["problem"] = (f"{camp}'s runs are not the configuration the band came from ({src.get('source')} "
                                "of the full plan): regenerate the bands with the full run")
        out.append(r)
    return out


def line(r):
    head = f"  {'ok  ' if r['ok'] else 'FAIL'} {r['kind']:6s} {r['quantity']}: {r['value']:.5g}"
    if "lo" not in r:
        return head + f" ({r['problem']})"
    b = r["band"]
    src = ", ".join(f"{v['source']} x {len(v['seeds'])}" for v in b["campaigns"].values())
    s = (f"{head} in [{r['lo']:.5g}, {r['hi']:.5g}] ({b['centre']:.5g} +- {b['k']:.2f} x {b['sd_per_seed']:.2g} x "
         f"sqrt(1/{b['n_quick']} + 1/{b['n_full']}); {src})")
    qv = r.get("quick_value")
    if qv is not None and not math.isclose(qv, r["value"], rel_tol=1e-9, abs_tol=1e-300):
        s += f" [the full run's engine gave {qv:.5g} for these seeds]"
    if r.get("problem"):
        s += f" [{r['problem']}]"
    return s


def table(bands):
    """The document's table of the bands."""
    rows = ["| quantity | kind | band | centre | per-seed sd | k | seeds (full / quick) | from |",
            "|---|---|---|---|---|---|---|---|"]
    for b in bands["bands"]:
        src = ", ".join(f"{v['source']}" + (" (" + ", ".join(f"{k} = {w}" for k, w in v["select"].items()) + ")"
                                            if v["select"] else "") for v in b["campaigns"].values())
        kind = "sanity: " + b["sanity"] if b["kind"] == "sanity" else "test"
        rows.append(f"| {b['quantity']} | {kind} | [{b['lo']:.5g}, {b['hi']:.5g}] | {b['centre']:.5g} | "
                    f"{b['sd_per_seed']:.3g} | {b['k']:.2f} | {b['n_full']} / {b['n_quick']} | {src} |")
    return "\n".join(rows)
