/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The C side of the bindings' cost per event (bench/bindings_cost.py runs it
 * interleaved with bindings/rust/bench/observer_cost.rs and
 * bindings/python/bench/observer_cost.py, which do exactly the same): the
 * paper's Fig. 1 system (N = 1024, m = 2, seed 1) relaxed for 2 time units,
 * then COLLISIONS collisions with one collision observer that sums
 * energy_dissipated, delivered BATCH events per call ("bare": no observer).
 * Prints the process CPU seconds of the measured advance call and the
 * collisions, tab-separated.
 *
 * Usage: gg_bench_binding_cost bare|BATCH COLLISIONS
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "granulargas/granulargas.h"

static int32_t sum_dissipated(void* user, const gg_sim* sim, const gg_collision_event* ev, int64_t n) {
    double* total = user;
    (void)sim;
    for (int64_t k = 0; k < n; ++k) *total += ev[k].energy_dissipated;
    return GG_CONTINUE;
}

static double cpu_seconds(void) {
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char** argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: %s bare|BATCH COLLISIONS\n", argv[0]);
        return 2;
    }
    const int bare = strcmp(argv[1], "bare") == 0;
    const long long batch = bare ? 0 : atoll(argv[1]);
    const long long collisions = atoll(argv[2]);
    gg_config cfg;
    gg_config_default(&cfg, sizeof cfg);
    cfg.mass = 2.0;
    gg_sim* sim = NULL;
    if (gg_sim_create(&cfg, &sim) != GG_OK || gg_sim_advance_time(sim, 2.0) != GG_OK) {
        fprintf(stderr, "%s\n", gg_last_error());
        return 1;
    }
    double total = 0.0;
    if (!bare) {
        gg_observer_def def;
        gg_observer_def_default(&def, sizeof def);
        def.user_data = &total;
        def.batch_size = batch;
        gg_observer_id id;
        if (gg_sim_observe_collisions(sim, &def, sum_dissipated, &id) != GG_OK) {
            fprintf(stderr, "%s\n", gg_last_error());
            return 1;
        }
    }
    const double t0 = cpu_seconds();
    if (gg_sim_advance_collisions(sim, collisions) != GG_OK) {
        fprintf(stderr, "%s\n", gg_last_error());
        return 1;
    }
    const double t1 = cpu_seconds();
    printf("%.9f\t%lld\t%.17g\n", t1 - t0, collisions, total);
    gg_sim_destroy(sim);
    return 0;
}
