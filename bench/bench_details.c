/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * What a custom measurement at collisions costs (not a test): the mean
 * tangential relative speed at collision, in the paper's Fig. 1 regime
 * (N = 1024, phi = 0.16, R = 0.8, dV = 0.001, T = 0.002, m = 2), measured
 *   detailed: from gg_collision_detail records in batches of 1024 (0.2);
 *   full:     the way 0.1 allowed, a basic observer with batch_size = 1
 *             reading all positions and velocities at every collision
 *             (normal from the positions, relative velocity after the
 *             collision: the one before is gone by then);
 *   range:    batch_size = 1 and gg_sim_get_disks for the pair only (0.2);
 * against the bare run and an empty basic observer in batches of 1024.
 * Each case is the best of `repeats` rounds, the cases interleaved in each
 * round (same seed, so the same events). One tab-separated line per case.
 *
 * Usage: gg_bench_details [--n N] [--span T] [--repeats K] [--case C]
 *        (defaults 1024, 20, 5, all; C in 0..4 runs that case once, for
 *        valgrind --tool=callgrind)
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "granulargas/granulargas.h"

#include "bench_support.h"

enum { BARE, EMPTY_BASIC, DETAILED, FULL_READ, RANGE_READ, CASES };
static const char* const kNames[CASES] = {"bare", "empty basic observer, batch 1024",
                                          "detailed records, batch 1024",
                                          "batch 1 + full state read (0.1)",
                                          "batch 1 + gg_sim_get_disks of the pair"};

typedef struct {
    double sum;     /* of |tangential speed| */
    int64_t count;
    double* xy;     /* 2 N, for the full read */
    double* v;
    int64_t n;
} tally;

static int32_t empty(void* u, const gg_sim* s, const gg_collision_event* e, int64_t n) {
    (void)u, (void)s, (void)e, (void)n;
    return GG_CONTINUE;
}

static int32_t from_details(void* user, const gg_sim* s, const gg_collision_detail* d, int64_t n) {
    (void)s;
    tally* t = user;
    for (int64_t k = 0; k < n; ++k) t->sum += fabs(d[k].tangential_speed);
    t->count += n;
    return GG_CONTINUE;
}

static double min_image(double d, double L) { return d - L * floor(d / L + 0.5); }

/* |t . (v_i - v_j)| with n from the positions, t = (-n_y, n_x). */
static double tangential(const double* ri, const double* rj, const double* vi, const double* vj) {
    double n[2] = {min_image(rj[0] - ri[0], 1.0), min_image(rj[1] - ri[1], 1.0)};
    const double len = hypot(n[0], n[1]);
    return fabs((-n[1] * (vi[0] - vj[0]) + n[0] * (vi[1] - vj[1])) / len);
}

static int32_t from_full_state(void* user, const gg_sim* s, const gg_collision_event* e, int64_t n) {
    tally* t = user;
    for (int64_t k = 0; k < n; ++k) {
        if (gg_sim_get_positions(s, t->xy, 2 * t->n) != GG_OK ||
            gg_sim_get_velocities(s, GG_FRAME_LAB, t->v, 2 * t->n) != GG_OK)
            return -1;
        const int64_t i = e[k].i, j = e[k].j;
        t->sum += tangential(&t->xy[2 * i], &t->xy[2 * j], &t->v[2 * i], &t->v[2 * j]);
    }
    t->count += n;
    return GG_CONTINUE;
}

static int32_t from_range(void* user, const gg_sim* s, const gg_collision_event* e, int64_t n) {
    tally* t = user;
    for (int64_t k = 0; k < n; ++k) {
        double xy[2][2], v[2][2];
        if (gg_sim_get_disks(s, e[k].i, 1, GG_FRAME_LAB, xy[0], v[0], 2) != GG_OK ||
            gg_sim_get_disks(s, e[k].j, 1, GG_FRAME_LAB, xy[1], v[1], 2) != GG_OK)
            return -1;
        t->sum += tangential(xy[0], xy[1], v[0], v[1]);
    }
    t->count += n;
    return GG_CONTINUE;
}

/* Wall seconds for `span` time units of case `what`; *t receives the tally. */
static double run(int what, int64_t n, double span, tally* t, int64_t* collisions) {
    gg_config c;
    gg_config_default(&c, sizeof c);
    c.n_particles = n;
    c.mass = 2.0;
    c.init_kT = 1.2e-3;
    gg_sim* sim = NULL;
    if (gg_sim_create(&c, &sim) != GG_OK) exit(1);
    gg_sim_advance_time(sim, 2.0);
    gg_observer_def od;
    gg_observer_def_default(&od, sizeof od);
    od.user_data = t;
    gg_observer_id id;
    gg_status st = GG_OK;
    switch (what) {
        case EMPTY_BASIC:
            od.batch_size = 1024;
            st = gg_sim_observe_collisions(sim, &od, empty, &id);
            break;
        case DETAILED:
            od.batch_size = 1024;
            st = gg_sim_observe_collision_details(sim, &od, from_details, &id);
            break;
        case FULL_READ:
            st = gg_sim_observe_collisions(sim, &od, from_full_state, &id);
            break;
        case RANGE_READ:
            st = gg_sim_observe_collisions(sim, &od, from_range, &id);
            break;
        default:
            break;
    }
    if (st != GG_OK) exit(1);
    const int64_t before = stats(sim).collisions;
    const double t0 = now_seconds();
    if (gg_sim_advance_time(sim, span) != GG_OK) {
        fprintf(stderr, "%s\n", gg_last_error());
        exit(1);
    }
    const double wall = now_seconds() - t0;
    *collisions = stats(sim).collisions - before;
    gg_sim_destroy(sim);
    return wall;
}

int main(int argc, char** argv) {
    int64_t n = 1024;
    double span = 20.0;
    int repeats = 5, only = -1;
    for (int k = 1; k + 1 < argc; k += 2) {
        if (!strcmp(argv[k], "--n")) n = atoll(argv[k + 1]);
        if (!strcmp(argv[k], "--span")) span = atof(argv[k + 1]);
        if (!strcmp(argv[k], "--repeats")) repeats = atoi(argv[k + 1]);
        if (!strcmp(argv[k], "--case")) only = atoi(argv[k + 1]);
    }
    double best[CASES];
    tally tallies[CASES];
    int64_t collisions[CASES];
    for (int w = 0; w < CASES; ++w) best[w] = INFINITY;
    double* xy = malloc(sizeof(double) * 2 * (size_t)n);
    double* v = malloc(sizeof(double) * 2 * (size_t)n);
    for (int r = 0; r < (only >= 0 ? 1 : repeats); ++r)
        for (int w = 0; w < CASES; ++w) {
            if (only >= 0 && w != only) continue;
            tally t = {0.0, 0, xy, v, n};
            const double wall = run(w, n, span, &t, &collisions[w]);
            if (wall < best[w]) best[w] = wall;
            tallies[w] = t;
        }
    printf("# granulargas %s, tangential speeds at collision, Fig. 1 regime, N = %lld, %g time units, "
           "best of %d\n# case\twall_s\tcollisions\tns_per_collision\tvs_bare\tmean_|tangential|\n",
           gg_version_string(), (long long)n, span, only >= 0 ? 1 : repeats);
    for (int w = 0; w < CASES; ++w) {
        if (only >= 0 && w != only) continue;
        const double mean = tallies[w].count ? tallies[w].sum / (double)tallies[w].count : NAN;
        printf("%s\t%.4f\t%lld\t%.0f\t%.2f\t%.6g\n", kNames[w], best[w], (long long)collisions[w],
               1e9 * best[w] / (double)collisions[w], only >= 0 ? NAN : best[w] / best[BARE], mean);
    }
    free(xy);
    free(v);
    return 0;
}
