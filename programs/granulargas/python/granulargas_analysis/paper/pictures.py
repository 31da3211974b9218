# SPDX-License-Identifier: GPL-3.0-or-later
"""Fig. 3's pictures: a configuration with its velocities (R = 0.2, Fig. 3(a))
and the places of 20480 collisions (R = 0.1, Fig. 3(b)), beside the elastic,
undriven gas the paper compares with (R = 1), with the index of dispersion of
exactly those 20480 places on 7 x 7 cells."""
import numpy as np

from ..stats import pm
from .context import plt

PLACES = 20480  # the paper's Fig. 3(b): 20 collisions per disk at N = 1024


def dispersion(x, y, M):
    """var(n)/mean(n) of the counts of the places on M x M cells of the unit box (M^2 - 1 degrees of freedom)."""
    n, _, _ = np.histogram2d(np.mod(x, 1.0), np.mod(y, 1.0), bins=M, range=[[0, 1], [0, 1]])
    return float(n.var(ddof=1) / n.mean())


def places(r):
    return np.asarray(r["x"])[:PLACES], np.asarray(r["y"])[:PLACES]


def figure(ctx, snap, hot, cold):
    p = plt()
    f, axs = p.subplots(1, 3, figsize=(13, 4.4))
    x, y, vx, vy = (np.asarray(snap[k]) for k in ("snap_x", "snap_y", "snap_vx", "snap_vy"))
    axs[0].plot(x, y, ".", ms=2, color="0.4")
    axs[0].quiver(x, y, vx, vy, angles="xy", scale_units="xy", scale=np.sqrt(np.mean(vx * vx + vy * vy)) / 0.03,
                  width=0.0025)  # an rms velocity is an arrow of 0.03 L
    axs[0].set_title(f"Fig. 3(a): R = {snap['R']:g}, N = {snap['N']}, seed {snap['seed']}")
    for ax, r, what in [(axs[1], hot, "Fig. 3(b)"), (axs[2], cold, "elastic, undriven")]:
        if r is None:
            continue
        px, py = places(r)
        ax.plot(px, py, ".", ms=0.6, color="k")
        ax.set_title(f"{what}: {len(px)} places, R = {r['R']:g}, seed {r['seed']}")
    for ax in axs:
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        ax.set_aspect("equal")
        ax.set_xticks([0, 0.5, 1])
        ax.set_yticks([0, 0.5, 1])
    return ctx.save(f, "fig3")


def fig3(ctx):
    by_R = {R: ctx.runs("fig3", R=R) for R in (0.1, 0.2, 1.0)}
    hot, cold = by_R[0.1], by_R[1.0]
    if not hot:
        if ctx.quick:  # the quick plan does not run it
            return
        raise RuntimeError("no fig3 runs")
    M = int(hot[0]["cells"])
    dh = [dispersion(*places(r), M) for r in hot]
    dc = [dispersion(*places(r), M) for r in cold]
    span = [np.asarray(r["place_t"])[PLACES - 1] - np.asarray(r["place_t"])[0] for r in hot]
    disk = [r["disk_disp"] for r in hot]
    ctx.row(f"Fig. 3(b): index of dispersion of the {PLACES} places of Fig. 3(b) on {M} x {M} cells, R = 0.1 against "
            "the elastic, undriven gas", "clustered at R = 0.1; no clustering at R = 1 (qualitative)",
            f"R = 0.1: {pm(dh, 3)}; R = 1: {pm(dc, 3)}; the R = 0.1 disks' own {pm(disk, 2)}",
            "1 for independent uniform places", f"{PLACES} places ({np.mean(span):.1f} time units at R = 0.1)",
            f"R = 0.1 clustered ({np.mean(dh) / np.mean(dc):.0f} times the elastic gas's); R = 1: "
            + ctx.verdict("Fig. 3: dispersion of the elastic gas's places against independent places", dc, 1.0,
                          rel=0.0, why="independent uniform places read 1 exactly") +
            ": far weaker, but not absent")
    paras = [f"Fig. 3(a) is one configuration at R = 0.2 with its velocities (centre-of-mass frame) after a burn-in of "
             f"{by_R[0.2][0]['relax']:g} time units." if by_R[0.2] else "No R = 0.2 configuration in this output.",
             f"Fig. 3(b) plots the contact points of the first {PLACES} collisions after the burn-in (rotating anyway, "
             f"the immediate repeats included, as the paper's 20480 points would be): {np.mean(span):.1f} time units "
             f"at R = 0.1. Their index of dispersion on {M} x {M} cells is {pm(dh, 3)}, against 1 for independent "
             f"uniform places and {pm(disk, 2)} for the disks themselves; the elastic, undriven gas (R = 1, no "
             f"rotation, the paper's comparison) gives {pm(dc, 3)} over the same number of places. The paper says "
             "the clustering does not exist at R = 1; it is {:.0f} times weaker there, but the elastic gas's places "
             "are not independent either: a pair that has just collided, and its neighbours, collide again nearby "
             "within a window (FINDINGS §1 has 5.5).".format(np.mean(dh) / np.mean(dc))]
    snap = (by_R[0.2] or hot)[0]
    fig = None if ctx.quick else figure(ctx, snap, hot[0], cold[0] if cold else None)
    ctx.text("Fig. 3: a configuration and the places of dissipation", paras, fig,
             "Paper (Fig. 3): (a) a configuration with velocities, N = 1024, R = 0.2; (b) the middle points of the "
             "colliding pairs over 20 collisions per disk (20480 points), R = 0.1, clustered; no clustering at R = 1.")
