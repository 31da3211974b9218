# SPDX-License-Identifier: GPL-3.0-or-later
"""Figures of a granulargas run or sweep folder, drawn with matplotlib.

Usage: python3 -m granulargas_analysis.plot run DIR      one PNG per measurement in DIR/figures
       python3 -m granulargas_analysis.plot sweep DIR    the sweep's fits in DIR/figures

granulargas runs this after a run (docs/program_outputs.md, "Figures"); it can also
be rerun by hand, with share/granulargas/python on PYTHONPATH. Prints
"wrote PATH" per figure. Exit status 3 when matplotlib is missing (the run
itself never depends on it).
"""
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except Exception as e:  # the program reports this line and carries on
    print(f"matplotlib is not available ({e}); Debian: apt-get install python3-matplotlib")
    sys.exit(3)

from .tables import by_replica, read_table  # noqa: E402


def label(name, units):
    u = units.get(name, "")
    return f"{name} [{u}]" if u and u != "1" else name


def lines(ax, path, x, ys, logx=False, logy=False, max_replicas=8):
    cols, units = read_table(path)
    for k, c in by_replica(cols):
        if k >= max_replicas:
            break
        for y in ys:
            ax.plot(c[x], c[y], lw=0.8, label=f"{y}, replica {k}" if len(ys) > 1 else f"replica {k}")
    ax.set_xlabel(label(x, units))
    ax.set_ylabel(label(ys[0], units) if len(ys) == 1 else ", ".join(ys))
    if logx:
        ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")
    ax.legend(fontsize=7)


def positive(values):
    return [v if isinstance(v, float) and v > 0 else math.nan for v in values]


def draw_energy(ax, dir_, name, summary, mass):
    lines(ax, os.path.join(dir_, name + ".csv"), "time", ["energy"])
    s = summary.get(name + ".mean")
    if s and s["mean"] is not None:
        ax.axhline(s["mean"], color="k", lw=1, ls="--", label="mean")
    return f", E = (1/2) m v^2 per disk, m = {mass:g}"


def draw_collision_rate(ax, dir_, name, summary, mass):
    lines(ax, os.path.join(dir_, name + ".csv"), "time", ["count"])


# From this many disks on, snapshots are drawn as density fields.
DENSITY_FIELD_DISKS = 2000


def draw_snapshots(ax, dir_, name, summary, mass):
    cols, units = read_table(os.path.join(dir_, name + ".csv"))
    snaps = sorted({s for r, s in zip(cols["replica"], cols["snapshot"]) if r == 0})
    pick = {s: [i for i, (r, t) in enumerate(zip(cols["replica"], cols["snapshot"])) if r == 0 and t == s]
            for s in snaps}
    if len(snaps) >= 2 and len(pick[snaps[-1]]) >= DENSITY_FIELD_DISKS:
        return draw_density_fields(ax, dir_, name, cols, snaps, pick)
    idx = pick[snaps[-1]]
    ax.scatter([cols["x"][i] for i in idx], [cols["y"][i] for i in idx], s=2)
    ax.set_aspect("equal")
    ax.set_xlabel(label("x", units))
    ax.set_ylabel(label("y", units))
    return ", last snapshot of replica 0"


def draw_density_fields(ax, dir_, name, cols, snaps, pick):
    """Up to four snapshots of replica 0, first to last, as the number of
    disks per cell over its mean (cells of about 4 disks on average), each
    titled with its time and the index of dispersion var(n)/<n> of the
    counts (1 for an ideal gas; it grows as clusters form)."""
    import numpy as np

    with open(os.path.join(dir_, "run.json")) as f:
        L = json.load(f)["scene"]["system"].get("box_length", 1.0)
    chosen = [snaps[round(k * (len(snaps) - 1) / 3)] for k in range(4)] if len(snaps) >= 4 else snaps
    chosen = sorted(set(chosen))
    fig = ax.figure
    ax.remove()
    fig.set_size_inches(2.6 * len(chosen) + 1.0, 3.1)
    axes = fig.subplots(1, len(chosen), squeeze=False)[0]
    fig.subplots_adjust(left=0.02, right=0.88, bottom=0.03, top=0.82, wspace=0.06)
    bins = max(8, min(96, int(math.sqrt(len(pick[chosen[0]]) / 4))))
    for a, s in zip(axes, chosen):
        idx = pick[s]
        h, _, _ = np.histogram2d([cols["x"][i] for i in idx], [cols["y"][i] for i in idx], bins=bins,
                                 range=[[0, L], [0, L]])
        mean = h.mean()
        im = a.imshow(h.T / mean, origin="lower", extent=(0, L, 0, L), cmap="magma", vmin=0, vmax=4)
        a.set_title(f"t = {cols['time'][idx[0]]:.3g}, var(n)/<n> = {h.var() / mean:.3g}", fontsize=8)
        a.set_xticks([])
        a.set_yticks([])
    fig.colorbar(im, ax=list(axes), fraction=0.03, pad=0.02, label="n / <n>")
    fig.suptitle(f"{name} (snapshots): density field of replica 0, {bins} x {bins} cells", fontsize=9)
    return None


def draw_dissipation_places(ax, dir_, name, summary, mass):
    path = os.path.join(dir_, name + "_log_spectrum.csv")
    if os.path.exists(path):
        lines(ax, path, "log_frequency", ["log_power"], logx=True, logy=True)
        s = summary.get(name + ".alpha")
        return f", alpha = {s['mean']:.3g}" if s and s["mean"] is not None else ""
    cols, units = read_table(os.path.join(dir_, name + ".csv"))
    ax.scatter(cols["x"], cols["y"], s=0.3)
    ax.set_aspect("equal")


def draw_velocity(ax, dir_, name, summary, mass):
    cols, units = read_table(os.path.join(dir_, name + ".csv"))
    for k, c in by_replica(cols):
        if k >= 8:
            break
        mid = [(a + b) / 2 for a, b in zip(c["v2_low"], c["v2_high"])]
        ax.semilogy(mid, positive(c["count"]), ".", ms=3, label=f"replica {k}")
    ax.set_xlabel("v^2 [" + units.get("v2_low", "") + "]")
    ax.set_ylabel("count")
    ax.legend(fontsize=7)


def draw_correlations(ax, dir_, name, summary, mass):
    cols, units = read_table(os.path.join(dir_, name + ".csv"))
    for y in ("C_rhorho", "C_par", "C_perp"):
        c = dict(next(by_replica(cols))[1])
        ax.plot(c["r"], c[y], label=y + " (replica 0)")
    ax.set_xlabel(label("r", units))
    ax.legend(fontsize=7)


def draw_structure(ax, dir_, name, summary, mass):
    cols, units = read_table(os.path.join(dir_, name + ".csv"))
    c = next(by_replica(cols))[1]
    ax.loglog(c["k"], positive(c["S_rho"]), ".", label="S_rho")
    ax2 = ax.twinx()
    ax2.loglog(c["k"], positive(c["S_v"]), "r.", label="S_v")
    ax.set_xlabel(label("k", units))
    ax.set_ylabel("S_rho")
    ax2.set_ylabel("S_v [" + units.get("S_v", "") + "]")


def draw_dissipated_energy(ax, dir_, name, summary, mass):
    cols, units = read_table(os.path.join(dir_, name + ".csv"))
    for k, c in by_replica(cols):
        if k >= 8:
            break
        ax.loglog(c["dE"], positive(c["density"]), ".", ms=3, label=f"replica {k}")
    ax.set_xlabel(label("dE", units))
    ax.set_ylabel(label("density", units))
    ax.legend(fontsize=7)


def draw_tracers(ax, dir_, name, summary, mass):
    path = os.path.join(dir_, name + "_msd.csv")
    if os.path.exists(path):
        lines(ax, path, "lag", ["msd"], logx=True, logy=True)


def draw_place_windows(ax, dir_, name, summary, mass):
    cols, units = read_table(os.path.join(dir_, name + "_windows.csv"))
    for k, c in by_replica(cols):
        if k >= 8:
            break
        ax.plot(c["window_time"], c["window_alpha"], ".-", ms=3, lw=0.6, label=f"replica {k}")
    ax.set_xlabel(label("window_time", units))
    ax.set_ylabel("alpha of the window")
    ax.legend(fontsize=7)


def draw_species(ax, dir_, name, summary, mass):
    """T and T_rot of each species against time, replica 0; logarithmic
    axes when the temperature changes tenfold (a cooling gas)."""
    cols, units = read_table(os.path.join(dir_, name + ".csv"))
    rows = [i for i, r in enumerate(cols["replica"]) if r == 0]
    temps = [cols["T"][i] for i in rows if cols["T"][i] > 0]
    for sp in sorted({cols["species"][i] for i in rows}):
        idx = [i for i in rows if cols["species"][i] == sp]
        t = [cols["time"][i] for i in idx]
        ax.plot(t, positive([cols["T"][i] for i in idx]), lw=0.8, label=f"T, species {sp:g}")
        rot = positive([cols["T_rot"][i] for i in idx])
        if any(not math.isnan(v) for v in rot):
            ax.plot(t, rot, lw=0.8, ls="--", label=f"T_rot, species {sp:g}")
    if temps and max(temps) > 10 * min(temps):
        ax.set_yscale("log")
        if min(cols["time"][i] for i in rows) > 0:
            ax.set_xscale("log")
    ax.set_xlabel(label("time", units))
    ax.set_ylabel(label("T", units))
    ax.legend(fontsize=7)
    return f", replica 0, masses in units of m = {mass:g}"


def draw_profile(ax, dir_, name, summary, mass):
    """A sheared scene's velocity profile u_x(y) against the imposed
    gamma_dot (y - L/2), with the least-squares slope of the replicas' mean;
    else the density against z (a bed's falling off with height)."""
    cols, units = read_table(os.path.join(dir_, name + ".csv"))
    with open(os.path.join(dir_, "run.json")) as f:
        scene = json.load(f)["scene"]
    gamma = scene.get("shear", {}).get("rate", 0.0)
    y, err = ("u_t", "u_t_error") if gamma > 0 else ("density", "density_error")
    mean = {}
    for k, c in by_replica(cols):
        z = [(a + b) / 2 for a, b in zip(c["z_low"], c["z_high"])]
        for zi, v in zip(z, c[y]):
            mean.setdefault(zi, []).append(v)
        if k < 8:
            ax.errorbar(z, c[y], yerr=c[err], fmt=".", ms=4, capsize=2, label=f"replica {k}")
    ax.set_xlabel(("y" if gamma > 0 else "z") + " [" + units.get("z_low", "") + "]")
    if gamma <= 0:
        ax.set_ylabel(label(y, units))
        ax.legend(fontsize=7)
        return ", density against height"
    L = scene["system"]["box_length"]
    zs = sorted(z for z in mean if all(not math.isnan(v) for v in mean[z]))
    us = [sum(mean[z]) / len(mean[z]) for z in zs]
    zm, um = sum(zs) / len(zs), sum(us) / len(us)
    slope = sum((z - zm) * (u - um) for z, u in zip(zs, us)) / sum((z - zm) ** 2 for z in zs)
    ax.plot([0, L], [-gamma * L / 2, gamma * L / 2], "k--", lw=1, label=f"gamma_dot (y - L/2), gamma_dot = {gamma:g}")
    ax.set_ylabel("u_x(y) [" + units.get("u_t", "") + "]")
    ax.legend(fontsize=7)
    return f": the velocity profile, slope {slope:.4g} (gamma_dot {gamma:g})"


DRAW = {"energy": draw_energy, "collision_rate": draw_collision_rate, "snapshots": draw_snapshots,
        "dissipation_places": draw_dissipation_places, "velocity": draw_velocity,
        "correlations": draw_correlations, "structure": draw_structure,
        "dissipated_energy": draw_dissipated_energy, "tracers": draw_tracers,
        "place_windows": draw_place_windows, "species": draw_species, "profile": draw_profile}


def plot_measure(dir_, name, kind, files, summary, mass):
    if kind not in DRAW:
        return None
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    title = f"{name} ({kind})" + (DRAW[kind](ax, dir_, name, summary, mass) or "")
    if ax in fig.axes:  # a drawing that makes its own panels titles them itself
        ax.set_title(title, fontsize=9)
        fig.tight_layout()
    os.makedirs(os.path.join(dir_, "figures"), exist_ok=True)
    out = os.path.join("figures", name + ".png")
    fig.savefig(os.path.join(dir_, out), dpi=110)
    plt.close(fig)
    return out


def plot_run(dir_):
    with open(os.path.join(dir_, "run.json")) as f:
        run = json.load(f)
    mass = run["scene"]["system"]["mass"]
    summary = run.get("summary", {})
    for name, m in run.get("measurements", {}).items():
        if not m.get("files"):
            continue
        try:
            out = plot_measure(dir_, name, m["kind"], m["files"], summary, mass)
        except Exception as e:  # one bad figure does not stop the others
            print(f"figure of {name} failed: {e}", file=sys.stderr)
            continue
        if out:
            print("wrote " + os.path.join(dir_, out))


def draw_collision_rate_fit(ax, fit):
    x = [d["eps"] for d in fit["data"]]
    y = [d["gamma"] for d in fit["data"]]
    e = [d["error"] or 0 for d in fit["data"]]
    ax.errorbar(x, y, yerr=e, fmt="o", label="runs")
    r = fit.get("result")
    if r:
        p = r["params"]
        xs = [i / 200 * max(x) for i in range(201)]
        ax.plot(xs, [p["gamma0"] + p["gamma1"] / (1 - v) ** p["c"] for v in xs],
                label=f"gamma0 + gamma1/(1-eps)^c, c = {p['c']:.3g}")
    ax.set_xlabel("eps = 1 - R^2")
    ax.set_ylabel("gamma [1/time]")


def draw_temperature_fit(ax, fit):
    x = [d["zeta"] for d in fit["data"]]
    y = [d["T_g"] for d in fit["data"]]
    e = [d["error"] or 0 for d in fit["data"]]
    ax.errorbar(x, y, yerr=e, fmt="o", ms=3, label="runs")
    r = fit.get("result")
    if r:
        p = r["params"]
        xs = sorted(x)
        ax.plot(xs, [p["c0"] * v ** p["lambda"] for v in xs], label=f"c0 zeta^lambda, lambda = {p['lambda']:.3g}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("zeta = (dV^2/T) / (1 - R^2) [length^2/time^3]")
    ax.set_ylabel("T_g = <v^2> [length^2/time^2]")


def plot_sweep(dir_):
    with open(os.path.join(dir_, "fits.json")) as f:
        fits = json.load(f)
    os.makedirs(os.path.join(dir_, "figures"), exist_ok=True)
    for n, fit in enumerate(fits):
        if "data" not in fit or not fit["data"]:
            continue
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        group = ", ".join(f"{k} = {v}" for k, v in fit.get("group", {}).items())
        (draw_collision_rate_fit if fit["fit"] == "collision_rate" else draw_temperature_fit)(ax, fit)
        ax.set_title(f"{fit['fit']} ({fit['measurement']}) {group}", fontsize=9)
        ax.legend(fontsize=7)
        fig.tight_layout()
        out = os.path.join("figures", f"fit_{n}_{fit['fit']}.png")
        fig.savefig(os.path.join(dir_, out), dpi=110)
        plt.close(fig)
        print("wrote " + os.path.join(dir_, out))


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("run", "sweep"):
        print(__doc__)
        return 2
    (plot_run if sys.argv[1] == "run" else plot_sweep)(sys.argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main())
