# SPDX-License-Identifier: GPL-3.0-or-later
"""The findings' campaigns (docs/reproduction/findings/*.toml) seen through the
names of the quantities the sections use: the report's views
(paper/campaigns.py) and what the findings add to them, one table per base
scene of docs/reproduction/findings/scenes/."""
import csv
import os

import numpy as np

from ..folders import load_sweep
from ..paper import campaigns as pc
from ..paper.campaigns import View, col, scalar

POLICY_NAMES = {0: "anyway", 1: "resample", 2: "skip"}
DISPERSION_CELLS = ["", "_14", "_28"]  # cell_size 10, 5, 2.5 sigma: 7 x 7, 14 x 14, 28 x 28 cells
SNAPSHOTS = [2, 5, 10, 20, 50, 100, 200, 400]  # scenes/mu.toml
FIT_WINDOWS = [2, 5, 10, 15, 20, 30, 40]  # scenes/relaxation.toml
BLOCKS = [2, 4, 8, 16, 32, 64, 128, 256, 512]  # scenes/steady.toml


def policy_label(r):
    """anyway, resample, skip; off (no rotation) and offtc (no rotation, the TC model)."""
    c = r.config
    if c["rotation_max"] == 0:
        return "offtc" if c["tc_time"] > 0 else "off"
    return POLICY_NAMES[int(c["rotation_policy"])]


def common():
    t = pc.common()
    t.update({"policy": policy_label, "m": lambda r: r.config["mass"], "cpu": lambda r: r.cpu})
    return t


def rate_series():
    def rates(r):
        t, c = r.column("collision_rate", "time"), r.column("collision_rate", "count")
        return list(t[1:]), list(np.diff(c) / np.diff(t))
    return {"rate_t": lambda r: rates(r)[0], "rate_v": lambda r: rates(r)[1]}


def dispersion(windows):
    """The places' and the disks' index of dispersion on the three grids of cells."""
    return {f"{windows}_disp3": lambda r: [r.scalar(f"{windows}{c}.dispersion") for c in DISPERSION_CELLS],
            f"{windows}_disk3": lambda r: [r.scalar(f"{windows}{c}.disk_dispersion") for c in DISPERSION_CELLS]}


def policy():
    """policy, policy_n4096, policy_r08, transient, places_ref: scenes/policy.toml."""
    t = pc.policy()
    t.update(common())
    t.update(rate_series())
    t.update({"a2": scalar("velocity.a2"), "repeat_dE_fraction": scalar("repeats.repeat_dissipated_fraction"),
              "collisions": scalar("repeats.collisions"), "repeats": scalar("repeats.repeats"),
              "chain_hist": col("repeats", "chain_lengths", "chain_lengths"),
              "recoll_log10_dt": col("repeats", "recollision_log10_dt", "recollisions"),
              "recoll_counts": col("repeats", "recollision_counts", "recollisions"),
              "all_long_alpha": scalar("places_all.alpha"), "norep_long_alpha": scalar("places_norep.alpha"),
              "deall_cutoff": scalar("de_all.cutoff"), "deall_mu_error": scalar("de_all.mu_error")})
    t.update(dispersion("windows_all"))
    t.update(dispersion("windows_norep"))
    return t


def rates():
    """fig2: scenes/rates.toml."""
    t = common()
    t.update({"rate_all": scalar("repeats.rate"), "rate_norep": scalar("repeats.rate_without_repeats"),
              "T_g": scalar("velocity.T_g"), "all_alpha_windows": col("windows_all", "window_alpha", "windows"),
              "norep_alpha_windows": col("windows_norep", "window_alpha", "windows")})
    return t


def mu():
    """mu_R0.1, mu_R: scenes/mu.toml, P(dE) after each of SNAPSHOTS time units."""
    t = rates()
    for k, length in enumerate(SNAPSHOTS):
        m = f"de_{length}"
        t.update({f"snap{k}_dE": col(m, "dE"), f"snap{k}_counts": col(m, "counts"),
                  f"snap{k}_collisions": scalar(m + ".collisions"), f"snap{k}_mu": scalar(m + ".mu"),
                  f"snap{k}_total_dissipated": scalar(m + ".total_dissipated"),
                  f"snap{k}_total_injected": scalar(m + ".total_injected")})
    t["snap_t"] = lambda r: SNAPSHOTS
    return t


def temperature():
    """grid, kickperiod, fig5: scenes/temperature.toml."""
    t = pc.temperature()
    t.update(common())
    t.update({"T_g_error": scalar("velocity.T_g_error"), "a2_error": scalar("velocity.a2_error"),
              "rate": scalar("collision_rate.rate"), "phi": lambda r: r.config["area_fraction"],
              "kicks_per_particle_collision":
                  lambda r: r.config["n_particles"] / (2 * r.scalar("collision_rate.rate") * r.config["kick_period"])})
    return t


def relaxation():
    """relax, relax_E0: scenes/relaxation.toml; steady: scenes/steady.toml."""
    t = common()
    t.update({"init_kT": lambda r: r.config["init_kT"], "time": col("energy", "time"),
              "energy": col("energy", "energy"), "fit_windows": lambda r: FIT_WINDOWS,
              "fit_tau": lambda r: [r.scalar(f"fit_{w}.tau") for w in FIT_WINDOWS],
              "steady_blocks": lambda r: BLOCKS,
              "steady_mean_error": lambda r: [r.scalar(f"blocks_{b}.mean_error") for b in BLOCKS]})
    return t


def correlations():
    t = pc.correlations()
    t.update(common())
    t.update({"C_par": col("correlations", "C_par"), "C_ee": col("correlations", "C_ee"),
              "cell_size": scalar("correlations.cell_size")})
    return t


def tracers():
    """tracers_R0.1, tracers_R0.8: scenes/tracers_R*.toml."""
    def first16(r):
        """Each of the 16 tracers' x_com series (first16.csv: a row per tracer and sample)."""
        t = r.table("first16")
        return [t["x_com"][t["tracer"] == p] for p in np.unique(t["tracer"])]

    def fit_range(k):
        return lambda r: [r.scalar(f"tracers.{k}_min"), r.scalar(f"tracers.{k}_max")]
    t = pc.tracers()
    t.update(common())
    t.update({"lag": col("tracers", "lag", "msd"), "msd_com": col("tracers", "msd_com", "msd"),
              "x_com_first16": first16, "fit_range_low": fit_range("fit_range_low"),
              "fit_range_high": fit_range("fit_range_high"),
              "rate": lambda r: r.column("collision_rate", "count")[-1] / r.duration})
    for k in ["slope_low", "slope_high", "slope_low_com", "slope_high_com"]:
        t[k] = scalar("tracers." + k)
    return t


def structure():
    t = pc.structure()
    t.update(common())
    return t


TABLES = {"policy": policy, "transient": policy, "places": policy, "fig2": rates, "mu": mu, "grid": temperature,
          "kickperiod": temperature, "fig5": temperature, "relax": relaxation, "steady": relaxation,
          "correl": correlations, "tracers": tracers, "structure": structure, "elastic": structure}


def cpu_seconds(path):
    """Each run's own CPU seconds (timing.csv of the sweep folder), by run id."""
    out = {}
    p = os.path.join(path, "timing.csv")
    if os.path.exists(p):
        with open(p) as f:
            for row in csv.DictReader(f):
                out[row["run"]] = float(row["cpu_seconds"])
    return out


def campaign_runs(folder, campaign, **params):
    """The finished runs of a findings campaign as views, those with the given values
    (policy="anyway", R=0.1, ...); [] when the plan did not run it."""
    path = os.path.join(folder, campaign)
    if not os.path.exists(os.path.join(path, "results.json")):
        return []
    table = TABLES[campaign.split("_")[0]]()
    cpu = cpu_seconds(path)
    runs = load_sweep(path)
    for r in runs:
        r.cpu = cpu.get(r.id, float("nan"))
    views = [View(r, table) for r in runs]
    return [v for v in views if all(pc.matches(v[k], want) for k, want in params.items())]
