/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The second reference scenario that every binding reproduces, in C: a
 * driven binary mixture of rough disks. N = 512 (256 + 256), phi = 0.16,
 * diameters 1 : 1.4, masses 1 : 2 (m = 1), inertia q = 0.4 and 0.5,
 * kick amplitudes 0.001 and 0.0008 (T = 0.002), pair restitutions 0.9, 0.8
 * and 0.7 for the pairs 00, 01 and 11, tangential restitution beta = 0.5
 * from the start, no Deltour-Barrat rotation, from seed 20261224, run for
 * exactly 10000 collisions, with
 *   - a collision-record observer of the host's own (batches of 64,
 *     record_size sizeof(gg_collision_record)) that, per pair of species
 *     (a <= b), counts the collisions and sums the energy dissipated, and
 *     per ordered pair (a, b) sums the change of spin w_after - w_before of
 *     the disk of species a in its collisions with species b (both disks
 *     when a == b; disk i before disk j), and
 *   - the built-in species measurement (GG_MEASURE_SPECIES, sampled every
 *     0.05 time units): partial temperatures, rotational temperatures, their
 *     ratio, a2 and the collision rates per pair.
 *
 * It prints one "name value" line per number, values with 17 significant
 * digits (bindings/reference/compare.py compares them; see
 * reference_scenario.c). The sums follow the order of the records, which
 * every binding receives identically.
 *
 * Usage: gg_reference_mixture    (no arguments)
 */
#include <stdint.h>
#include <stdio.h>

#include "granulargas/granulargas.h"
#include "granulargas/measure.h"
#include "reference.h"

#define S 2

struct tally {
    int64_t collisions[S][S];   /* [a][b], a <= b: collisions of the pair */
    double dissipated[S][S];    /* [a][b], a <= b: energy dissipated, record order */
    double spin_change[S][S];   /* [a][b]: sum of w_after - w_before of the species-a disk */
};

static int32_t on_records(void* user, const gg_sim* sim, const gg_collision_record* rec, int64_t n) {
    struct tally* t = user;
    (void)sim;
    for (int64_t k = 0; k < n; ++k) {
        const int32_t a = rec[k].species_i, b = rec[k].species_j;
        const int32_t lo = a < b ? a : b, hi = a < b ? b : a;
        t->collisions[lo][hi] += 1;
        t->dissipated[lo][hi] += rec[k].detail.event.energy_dissipated;
        t->spin_change[a][b] += rec[k].wi_after - rec[k].wi_before;
        t->spin_change[b][a] += rec[k].wj_after - rec[k].wj_before;
    }
    return GG_CONTINUE;
}

/* Prints the species measurement's result `name` (at most S * S values) as
 * name_0, name_1, ... */
static int print_result(const gg_measure* m, const char* name) {
    double v[S * S];
    int64_t len = 0;
    CHECK(gg_measure_get(m, name, v, S * S, &len));
    for (int64_t k = 0; k < len; ++k) printf("%s_%lld %.17g\n", name, (long long)k, v[k]);
    return 0;
}

int main(void) {
    gg_config cfg;
    CHECK(gg_config_default(&cfg, sizeof cfg));
    cfg.n_particles = 512;
    cfg.rotation_max = 0.0;
    cfg.tangential_restitution = 0.5;
    cfg.seed = 20261224;

    const int64_t counts[S] = {256, 256};
    const double diameters[S] = {1.0, 1.4}, masses[S] = {1.0, 2.0}, inertia[S] = {0.4, 0.5};
    const double kicks[S] = {0.001, 0.0008};
    const double restitution[S * S] = {0.9, 0.8, 0.8, 0.7};
    gg_mixture mix;
    CHECK(gg_mixture_default(&mix, sizeof mix));
    mix.species_count = S;
    mix.counts = counts;
    mix.diameters = diameters;
    mix.masses = masses;
    mix.inertia = inertia;
    mix.kick_amplitudes = kicks;
    mix.restitution = restitution;

    gg_sim* sim = NULL;
    CHECK(gg_sim_create_mixture(&cfg, &mix, &sim));

    struct tally t = {0};
    gg_observer_def def;
    CHECK(reference_observer_def(&def, &t));
    gg_observer_id id;
    CHECK(gg_sim_observe_collision_records(sim, &def, sizeof(gg_collision_record), on_records, &id));

    gg_measure_def md;
    CHECK(gg_measure_def_default(&md, GG_MEASURE_SPECIES, sizeof md));
    md.interval = 0.05;
    gg_measure* species = NULL;
    CHECK(gg_measure_create(sim, &md, &species));

    CHECK(gg_sim_advance_collisions(sim, 10000));

    gg_stats s;
    CHECK(gg_stats_init(&s, sizeof s));
    CHECK(gg_sim_get_stats(sim, &s));
    printf("time %.17g\n", s.time);
    printf("collisions %lld\n", (long long)s.collisions);
    printf("kicks %lld\n", (long long)s.kicks);
    printf("kinetic_energy %.17g\n", s.kinetic_energy);
    printf("rotational_energy %.17g\n", s.rotational_energy);
    printf("energy_injected %.17g\n", s.energy_injected);
    printf("energy_dissipated %.17g\n", s.energy_dissipated);
    for (int a = 0; a < S; ++a)
        for (int b = a; b < S; ++b) {
            printf("collisions_%d%d %lld\n", a, b, (long long)t.collisions[a][b]);
            printf("dissipated_%d%d %.17g\n", a, b, t.dissipated[a][b]);
        }
    for (int a = 0; a < S; ++a)
        for (int b = 0; b < S; ++b) printf("spin_change_%d%d %.17g\n", a, b, t.spin_change[a][b]);
    static const char* const names[] = {"T_mean", "T_mean_error", "T_rot_mean", "T_rot_mean_error",
                                        "T_ratio", "a2", "collision_rate"};
    for (size_t k = 0; k < sizeof names / sizeof names[0]; ++k)
        if (print_result(species, names[k]) != 0) return 1;
    CHECK(gg_measure_destroy(species));
    CHECK(gg_sim_destroy(sim));
    return 0;
}
