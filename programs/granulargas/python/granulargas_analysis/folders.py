# SPDX-License-Identifier: GPL-3.0-or-later
"""Run and sweep folders of the granulargas program as Python objects.

    runs = load_sweep("paper/grid")          # every run of a sweep folder
    r = runs[0]
    r.params["system.restitution"], r.seed   # where the run sits in the sweep
    r.scalar("velocity.T_g")                 # a scalar result (results.json)
    r.column("velocity", "v2_counts")        # a column of a table (NAME.csv, replica 0)
    r.column("windows_all", "window_alpha", "windows")   # NAME_windows.csv
    r.burn_in, r.duration, r.config["n_particles"]

The tables are read by their headers (tables.read_table) when first asked for.
"""
import json
import math
import os
import tomllib

import numpy as np

from .tables import read_table


class Run:
    """One run of a sweep (a run folder of one replica with its record)."""

    def __init__(self, sweep_dir, record):
        self.id = record["id"]
        self.dir = os.path.join(sweep_dir, "runs", self.id)
        self.params = record.get("params", {})
        self.seed = record["seed"]
        self.status = record["status"]
        self.config = record["config"]
        self.counters = record["counters"]
        self.scalars = record.get("scalars", {})
        self._tables = {}
        self._scene = None

    def scalar(self, key):
        v = self.scalars.get(key)
        return float("nan") if v is None else float(v)

    def table(self, measure, suffix=""):
        """The columns of NAME.csv (or NAME_SUFFIX.csv), replica 0's rows, as numpy arrays."""
        name = measure + ("_" + suffix if suffix else "") + ".csv"
        if name not in self._tables:
            cols, _ = read_table(os.path.join(self.dir, name))
            self._tables[name] = {k: np.asarray(v, float) for k, v in cols.items() if k != "replica"}
        return self._tables[name]

    def column(self, measure, col, suffix=""):
        return self.table(measure, suffix)[col]

    @property
    def scene(self):
        """The run's resolved scene (scene.toml)."""
        if self._scene is None:
            with open(os.path.join(self.dir, "scene.toml"), "rb") as f:
                self._scene = tomllib.load(f)
        return self._scene

    @property
    def burn_in(self):
        return float(self.scene["run"]["burn_in"])

    @property
    def duration(self):
        return float(self.scene["run"]["duration"])

    def __repr__(self):
        return f"<Run {self.dir} seed {self.seed} {self.params}>"


def load_sweep(path, finished=True):
    """The runs of a sweep folder, in their order (finished ones only, unless finished=False)."""
    with open(os.path.join(path, "results.json")) as f:
        records = json.load(f)["runs"]
    return [Run(path, r) for r in records if not finished or r["status"] == "finished"]


def select(runs, **params):
    """The runs whose parameters have the given values (keys with dots written as __:
    select(runs, system__restitution=0.1))."""
    want = {k.replace("__", "."): v for k, v in params.items()}
    return [r for r in runs if all(k in r.params and math.isclose(float(r.params[k]), float(v)) if
                                   isinstance(v, (int, float)) else r.params.get(k) == v for k, v in want.items())]
