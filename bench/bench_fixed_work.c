/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A fixed amount of work, for before/after comparisons under cachegrind or
 * callgrind (whose counts are deterministic, unlike wall time on a shared
 * machine) and for interleaved best-of-k timing of two builds.
 *
 * Usage:
 *   gg_bench_fixed elastic N PHI COLLISIONS
 *       free elastic gas (random start; square lattice for PHI > 0.45),
 *       2 N collisions of warm-up, then COLLISIONS timed ones
 *   gg_bench_fixed mixture|rough|general|host N PHI COLLISIONS
 *       the same for the variants of bench_support.h (beyond the paper)
 *   gg_bench_fixed driven N T SPAN [PHI]
 *       the Fig. 1 system with N disks and kick period T, SPAN time units
 *       (area fraction PHI, default 0.16; square lattice start for PHI > 0.45)
 * Prints one line: rates, counters, and the final time and kinetic energy
 * to 17 digits, so two builds can also be checked for identical results.
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "granulargas/granulargas.h"

#include "bench_support.h"

int main(int argc, char** argv) {
    int variant = -1;
    for (int v = PLAIN; v <= HOST; ++v)
        if (!strcmp(argv[1], kVariantNames[v])) variant = v;
    if ((argc != 5 && !(argc == 6 && !strcmp(argv[1], "driven"))) || (variant < 0 && strcmp(argv[1], "driven"))) {
        fprintf(stderr, "usage: %s elastic|mixture|rough|general|host N PHI COLLISIONS | driven N T SPAN [PHI]\n",
                argv[0]);
        return 2;
    }
    const int elastic = variant >= 0;
    const long long n = atoll(argv[2]);
    gg_config c;
    if (elastic) {
        c = elastic_gas(n, atof(argv[3]));
        c.init_kT = 0.5;
        if (c.area_fraction > 0.45) c.init_positions = GG_INIT_SQUARE_LATTICE;
    } else {
        gg_config_default(&c, sizeof c);
        c.n_particles = n;
        c.kick_period = atof(argv[3]);
        if (argc == 6) c.area_fraction = atof(argv[5]);
        if (c.area_fraction > 0.45) c.init_positions = GG_INIT_SQUARE_LATTICE;
    }
    gg_sim* sim = make_variant(&c, elastic ? (enum variant)variant : PLAIN);
    if (elastic) gg_sim_advance_collisions(sim, 2 * n);
    const gg_stats a = stats(sim);
    const double t0 = now_seconds();
    if (elastic)
        gg_sim_advance_collisions(sim, atoll(argv[4]));
    else
        gg_sim_advance_time(sim, atof(argv[4]));
    const double wall = now_seconds() - t0;
    const gg_stats b = stats(sim);
    const double coll = (double)(b.collisions - a.collisions);
    const double kicks = (double)(b.kicks - a.kicks);
    printf("%s N=%lld wall_s=%.3f ns_per_collision=%.1f ns_per_disk_per_kick=%.1f "
           "crossings_per_collision=%.3f stale_per_collision=%.3f time=%.17g kinetic_energy=%.17g\n",
           argv[1], n, wall, 1e9 * wall / coll, kicks > 0 ? 1e9 * wall / (kicks * (double)n) : 0.0,
           (double)(b.cell_crossings - a.cell_crossings) / coll,
           (double)(b.stale_events - a.stale_events) / coll, b.time, b.kinetic_energy);
    gg_sim_destroy(sim);
    return 0;
}
