/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The reference scenario that every binding reproduces, in C: the paper's
 * Fig. 1 system (N = 1024, phi = 0.16, R = 0.8, dV = 0.001, T = 0.002, m = 2
 * as in the paper) from seed 20261215, run for exactly 20000 collisions,
 * with
 *   - a collision observer of the host's own (batches of 64) that sums the
 *     energy dissipated per collision and histograms the normal relative
 *     speed on 40 bins of width 0.005 on [0, 0.2) (faster ones counted in
 *     an overflow bin), and
 *   - the built-in velocity measurement (GG_MEASURE_VELOCITY, sampled every
 *     0.05 time units, 16 blocks).
 *
 * It prints one "name value" line per number, values with 17 significant
 * digits, so that a binding's test can compare its own output line by line
 * (to 1e-12 relative; integers exactly). The order of the sums is the
 * order of the events, which every binding receives identically.
 *
 * Usage: gg_reference_scenario    (no arguments)
 */
#include <stdint.h>
#include <stdio.h>

#include "granulargas/granulargas.h"
#include "granulargas/measure.h"
#include "reference.h"

#define BINS 40
#define BIN_WIDTH 0.005

struct tally {
    int64_t collisions;
    double dissipated;           /* sum of energy_dissipated, event order */
    int64_t histogram[BINS + 1]; /* the last bin counts normal_speed >= BINS * BIN_WIDTH */
};

static int32_t on_collisions(void* user, const gg_sim* sim, const gg_collision_event* ev, int64_t n) {
    struct tally* t = user;
    (void)sim;
    for (int64_t k = 0; k < n; ++k) {
        t->collisions += 1;
        t->dissipated += ev[k].energy_dissipated;
        int64_t bin = (int64_t)(ev[k].normal_speed / BIN_WIDTH);
        if (bin > BINS) bin = BINS;
        t->histogram[bin] += 1;
    }
    return GG_CONTINUE;
}

int main(void) {
    gg_config cfg;
    CHECK(gg_config_default(&cfg, sizeof cfg));
    cfg.mass = 2.0;
    cfg.seed = 20261215;

    gg_sim* sim = NULL;
    CHECK(gg_sim_create(&cfg, &sim));

    struct tally t = {0};
    gg_observer_def def;
    CHECK(reference_observer_def(&def, &t));
    gg_observer_id id;
    CHECK(gg_sim_observe_collisions(sim, &def, on_collisions, &id));

    gg_measure_def md;
    CHECK(gg_measure_def_default(&md, GG_MEASURE_VELOCITY, sizeof md));
    md.interval = 0.05;
    gg_measure* velocity = NULL;
    CHECK(gg_measure_create(sim, &md, &velocity));

    CHECK(gg_sim_advance_collisions(sim, 20000));

    gg_stats s;
    s.struct_size = sizeof s;
    CHECK(gg_sim_get_stats(sim, &s));
    printf("time %.17g\n", s.time);
    printf("collisions %lld\n", (long long)s.collisions);
    printf("kicks %lld\n", (long long)s.kicks);
    printf("kinetic_energy_com %.17g\n", s.kinetic_energy_com);
    printf("energy_injected %.17g\n", s.energy_injected);
    printf("energy_dissipated %.17g\n", s.energy_dissipated);
    printf("observed_collisions %lld\n", (long long)t.collisions);
    printf("mean_dissipated_per_collision %.17g\n", t.dissipated / (double)t.collisions);
    for (int b = 0; b <= BINS; ++b) printf("normal_speed_hist_%d %lld\n", b, (long long)t.histogram[b]);
    static const char* const names[] = {"T_g", "T_g_error", "a2", "a2_error", "kurtosis", "kurtosis_error"};
    for (size_t k = 0; k < sizeof names / sizeof names[0]; ++k) {
        double value;
        CHECK(gg_measure_get_scalar(velocity, names[k], &value));
        printf("%s %.17g\n", names[k], value);
    }
    CHECK(gg_measure_destroy(velocity));
    CHECK(gg_sim_destroy(sim));
    return 0;
}
