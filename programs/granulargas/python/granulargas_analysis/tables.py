# SPDX-License-Identifier: GPL-3.0-or-later
"""The CSV tables of a run folder, read by their headers: a column's name is
its header without the " [unit]" suffix."""
import csv
import math


def read_table(path):
    """Columns of a CSV by bare name (the ' [unit]' suffix removed), and units."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head = rows[0]
    names = [h.split(" [")[0] for h in head]
    units = {n: (h.split(" [", 1)[1][:-1] if " [" in h else "") for n, h in zip(names, head)}
    cols = {n: [] for n in names}
    for r in rows[1:]:
        for n, v in zip(names, r):
            try:
                cols[n].append(float(v) if v != "" else math.nan)
            except ValueError:
                cols[n].append(v)
    return cols, units


def by_replica(cols):
    """(replica, columns of its rows) for each replica of a table."""
    reps = sorted(set(int(r) for r in cols["replica"]))
    for k in reps:
        idx = [i for i, r in enumerate(cols["replica"]) if int(r) == k]
        yield k, {n: [v[i] for i in idx] for n, v in cols.items()}
