# SPDX-License-Identifier: GPL-3.0-or-later
"""The runs of the plan's campaigns as the report reads them: each run of a
campaign's sweep folder (folders.Run) seen through the names of the
quantities the report uses, one table per kind of campaign below, so that
where each number comes from is in one place. Values are read when first
asked for."""
import os
from collections.abc import Mapping

import numpy as np

from ..folders import load_sweep


class View(Mapping):
    """A run seen through a table of name -> function(run)."""

    def __init__(self, run, table):
        self.run, self._table, self._cache = run, table, {}

    def __getitem__(self, key):
        if key not in self._cache:
            if key not in self._table:
                raise KeyError(key)
            self._cache[key] = self._table[key](self.run)
        return self._cache[key]

    def __iter__(self):
        return iter(self._table)

    def __len__(self):
        return len(self._table)


def col(measure, name, suffix=""):
    return lambda r: list(r.column(measure, name, suffix))


def scalar(key):
    return lambda r: r.scalar(key)


def common():
    return {"R": lambda r: r.config["restitution"], "N": lambda r: r.config["n_particles"],
            "seed": lambda r: r.seed, "measure": lambda r: r.duration, "relax": lambda r: r.burn_in,
            "sigma": lambda r: r.config["diameter"], "mass": lambda r: r.config["mass"]}


def relaxation():
    """fig1_above, fig1_below (the fit over [0, 20]), fig1_steady: scenes/relaxation.toml, steady.toml."""
    t = common()
    t.update({"fit_tau": lambda r: [r.scalar("relaxation.tau")], "t_steady": lambda r: r.burn_in,
              "t_total": lambda r: r.burn_in + r.duration, "time": col("energy", "time"),
              "energy": col("energy", "energy")})
    return t


def stream(prefix, places, windows, energy):
    """One collision stream (all, or without the immediate repeats) of scenes/policy.toml."""
    t = {f"{prefix}_alpha_windows": col(windows, "window_alpha", "windows"),
         f"{prefix}_disp": lambda r: [r.scalar(windows + ".dispersion")],
         f"{prefix}_disk_disp": lambda r: [r.scalar(windows + ".disk_dispersion")],
         f"{prefix}_long_logf": col(places, "log_frequency", "log_spectrum"),
         f"{prefix}_long_logP": col(places, "log_power", "log_spectrum"),
         f"{prefix}_long_logP_err": col(places, "log_power_error", "log_spectrum")}
    de = "deall" if prefix == "all" else "denorep"
    t.update({f"{de}_dE": col(energy, "dE"), f"{de}_counts": col(energy, "counts"),
              f"{de}_collisions": scalar(energy + ".collisions"),
              f"{de}_total_dissipated": scalar(energy + ".total_dissipated"), f"{de}_mu": scalar(energy + ".mu")})
    return t


def policy():
    """policy_*, fig2_*, r08, mu: scenes/policy.toml, rates.toml, dissipation.toml."""
    t = common()
    t.update({"rate_all": scalar("repeats.rate"), "rate_norep": scalar("repeats.rate_without_repeats"),
              "repeat_fraction": scalar("repeats.repeat_fraction"),
              "repeat_dissipated": scalar("repeats.repeat_dissipated_fraction"), "T_g": scalar("velocity.T_g")})
    t.update(stream("all", "places_all", "windows_all", "de_all"))
    t.update(stream("norep", "places_norep", "windows_norep", "de_norep"))
    t.update(balance("de_all"))
    t.update({"phi": lambda r: r.config["area_fraction"], "drive": lambda r: r.scene["drive"].get("kind", "periodic"),
              "dV": lambda r: r.config["kick_amplitude"], "T": lambda r: r.config["kick_period"],
              "count_t": col("collision_rate", "time"), "count_C": col("collision_rate", "count")})
    return t


def balance(energy):
    """Fig. 10(a)'s series and the totals behind the paper's cutoff Delta (scenes/policy.toml, dissipation.toml)."""
    return {"series_t": col(energy, "series_time", "series"), "series_dE": col(energy, "series_dE", "series"),
            "de_density": col(energy, "density"), "de_density_err": col(energy, "density_error"),
            "de_rate": scalar(energy + ".rate"), "de_input_rate": scalar(energy + ".input_rate"),
            "de_total_injected": scalar(energy + ".total_injected"), "de_cutoff": scalar(energy + ".cutoff")}


def transient():
    """transient: the collision count every time unit (scenes/transient.toml)."""
    def rates(r):
        t, c = r.column("collision_rate", "time"), r.column("collision_rate", "count")
        return list(t[1:]), list(np.diff(c) / np.diff(t))
    t = common()
    t.update({"rate_t": lambda r: rates(r)[0], "rate_v": lambda r: rates(r)[1]})
    return t


def temperature():
    """fig5*, grid, kickperiod: scenes/temperature.toml (lengths in collisions per disk)."""
    def edges(r):
        lo, hi = r.column("velocity", "v2_low"), r.column("velocity", "v2_high")
        return list(lo) + [hi[-1]]
    t = common()
    t.update({"T_g": scalar("velocity.T_g"), "a2": scalar("velocity.a2"), "kurtosis": scalar("velocity.kurtosis"),
              "v2_edges": edges, "v2_counts": col("velocity", "count"), "dV": lambda r: r.config["kick_amplitude"],
              "T": lambda r: r.config["kick_period"],
              "relax_cpp": lambda r: 2 * r.burn_in / r.config["n_particles"],
              "measure_cpp": lambda r: 2 * r.duration / r.config["n_particles"]})
    return t


def correlations():
    """correl_*: scenes/correlations.toml."""
    t = common()
    t.update({"r": col("correlations", "r"), "C_rhorho": col("correlations", "C_rhorho"),
              "C_perp": col("correlations", "C_perp"), "C_par": col("correlations", "C_par"),
              "C_ee": col("correlations", "C_ee"), "C_ee_err": col("correlations", "C_ee_error"),
              "C_par_err": col("correlations", "C_par_error"), "cell": scalar("correlations.cell_size"),
              "L_over_sigma": lambda r: r.config["box_length"] / r.config["diameter"]})
    return t


def structure():
    """structure_*, elastic_*: 8 (elastic: 2) segments seg0, seg1, ... (scenes/structure_*.toml)."""
    t = common()
    t.update({"k": col("seg0", "k"), "segments": lambda r: len(r.scene["measure"])})
    for s in range(8):
        t[f"seg{s}_S_rho_raw"] = col(f"seg{s}", "S_rho_raw")
        t[f"seg{s}_S_v_raw"] = col(f"seg{s}", "S_v_raw")
    return t


def tracers():
    """tracers_*: scenes/tracers.toml, tracers_slow.toml."""
    t = common()
    t.update({"frequency": col("tracers", "frequency", "spectrum"), "S": col("tracers", "S", "spectrum"),
              "S_com": col("tracers", "S_com", "spectrum"), "x_comdisp": col("tracers", "com_x", "com"),
              "y_comdisp": col("tracers", "com_y", "com"), "record": lambda r: r.duration,
              "interval": lambda r: next(m["interval"] for m in r.scene["measure"] if m["kind"] == "tracers"),
              "com": lambda r: r.scene["drive"]["com"],
              "traj_t": col("trajectory", "time"), "traj_x": col("trajectory", "x"),
              "traj_y": col("trajectory", "y"),
              "collisions_per_particle_C_over_N":
                  lambda r: r.column("collision_rate", "count")[-1] / r.config["n_particles"]})
    return t


def pictures():
    """fig3: the places of 20480 collisions, one snapshot, the places' dispersion (scenes/pictures.toml)."""
    t = common()
    t.update({"x": col("places", "x"), "y": col("places", "y"), "place_t": col("places", "time"),
              "snap_x": col("snapshot", "x"), "snap_y": col("snapshot", "y"), "snap_vx": col("snapshot", "vx"),
              "snap_vy": col("snapshot", "vy"), "disp": scalar("windows.dispersion"),
              "disk_disp": scalar("windows.disk_dispersion"), "windows": scalar("windows.windows"),
              "cells": scalar("windows.cells"), "drive": lambda r: r.scene["drive"].get("kind", "periodic")})
    return t


KINDS = {"fig1": relaxation, "policy": policy, "fig2": policy, "fig2a": policy, "r08": policy, "mu": policy,
         "transient": transient, "fig5": temperature, "grid": temperature, "kickperiod": temperature,
         "correl": correlations, "structure": structure, "elastic": structure, "tracers": tracers,
         "fig3": pictures, "robust": policy}
CAMPAIGNS = {"robust_structure": structure}  # a campaign whose table is not its name's first word's


def view_table(campaign):
    return CAMPAIGNS.get(campaign, KINDS[campaign.split("_")[0]])()


def matches(value, want):
    if isinstance(want, (int, float)) and not isinstance(want, bool):
        return abs(float(value) - float(want)) <= 1e-12 * max(1.0, abs(float(want)))
    return value == want


def campaign_runs(folder, campaign, **params):
    """The finished runs of a campaign (a sweep folder under the paper's folder) as views, those
    whose view has the given values only (R=0.1, N=1024, com="free", ...); [] when the plan
    did not run it."""
    path = os.path.join(folder, campaign)
    if not os.path.exists(os.path.join(path, "results.json")):
        return []
    table = view_table(campaign)
    views = [View(r, table) for r in load_sweep(path)]
    return [v for v in views if all(matches(v[k], want) for k, want in params.items())]
