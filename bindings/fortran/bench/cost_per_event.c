/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * cost_per_event.f90 in C, for comparison (not a test): the same runs, the
 * same summing observer, the same output columns.
 * Usage: gg_c_bench_observer [COLLISIONS [REPEATS [BATCH]]]   (50000 5)
 */
#define _POSIX_C_SOURCE 199309L
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "granulargas/granulargas.h"

static int32_t summing(void* user, const gg_sim* sim, const gg_collision_event* ev, int64_t n) {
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

static double run(int64_t batch, int64_t collisions) {
    gg_config c;
    gg_sim* sim = NULL;
    if (gg_config_default(&c, sizeof c) != GG_OK) exit(1);
    c.mass = 2.0;
    if (gg_sim_create(&c, &sim) != GG_OK || gg_sim_advance_time(sim, 2.0) != GG_OK) exit(1);
    double total = 0.0;
    if (batch > 0) {
        gg_observer_def od;
        gg_observer_id id;
        gg_observer_def_default(&od, sizeof od);
        od.user_data = &total;
        od.batch_size = batch;
        if (gg_sim_observe_collisions(sim, &od, summing, &id) != GG_OK) exit(1);
    }
    const double t0 = cpu_seconds();
    if (gg_sim_advance_collisions(sim, collisions) != GG_OK) exit(1);
    const double t1 = cpu_seconds();
    if (batch > 0 && !(total > 0)) exit(1);
    gg_sim_destroy(sim);
    return 1e9 * (t1 - t0) / (double)collisions;
}

static int by_value(const void* a, const void* b) {
    const double x = *(const double*)a, y = *(const double*)b;
    return (x > y) - (x < y);
}
static double median(double* x, int n) {
    qsort(x, (size_t)n, sizeof *x, by_value);
    return 0.5 * (x[(n - 1) / 2] + x[n / 2]);
}

int main(int argc, char** argv) {
    enum { CASES = 4, MAX_REPEATS = 101 };
    static const int64_t batch[CASES] = {0, 1, 64, 1024};
    int64_t collisions = argc > 1 ? atoll(argv[1]) : 50000;
    int repeats = argc > 2 ? atoi(argv[2]) : 5;
    if (collisions < 1 || repeats < 1 || repeats > MAX_REPEATS) return 2;
    if (argc > 3) { /* one case only, for callgrind */
        for (int r = 0; r < repeats; ++r)
            printf("c batch %lld ns/collision %.2f\n", atoll(argv[3]), run(atoll(argv[3]), collisions));
        return 0;
    }
    static double ns[CASES][MAX_REPEATS];
    for (int r = 0; r < repeats; ++r)
        for (int k = 0; k < CASES; ++k) ns[k][r] = run(batch[k], collisions);
    double med[CASES], lo[CASES];
    for (int k = 0; k < CASES; ++k) {
        med[k] = median(ns[k], repeats);
        lo[k] = ns[k][0];
    }
    printf("language\tbatch\tns_per_collision_median\tmin\textra_over_bare_ns\n");
    for (int k = 0; k < CASES; ++k)
        printf("c\t%lld\t%.2f\t%.2f\t%.2f\n", (long long)batch[k], med[k], lo[k], med[k] - med[0]);
    return 0;
}
