/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The steady state of the driven gas over independent seeds (not a test):
 * mean energy per disk, collision rate and a2 of the Fig. 1 system
 * (N = 1024, phi = 0.16, dV = 0.001, T = 0.002, m = 2) at restitution R,
 * each seed's run a transient of WARM time units and then SPAN measured.
 * Prints each seed's numbers and the mean over seeds with its standard
 * error (from the spread between seeds, not from blocks of one run), so
 * that two builds can be compared within their errors
 * (bench/stats_check.sh).
 *
 * Usage: gg_stats_check R SEEDS [WARM SPAN [FIRST]]
 *   (defaults 20 40 1: seeds FIRST .. FIRST + SEEDS - 1)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "granulargas/granulargas.h"
#include "granulargas/measure.h"

static gg_measure* attach(gg_sim* sim, int32_t kind) {
    gg_measure_def d;
    gg_measure_def_default(&d, kind, sizeof d);
    gg_measure* m = NULL;
    if (gg_measure_create(sim, &d, &m) != GG_OK) {
        fprintf(stderr, "kind %d: %s\n", kind, gg_last_error());
        exit(1);
    }
    return m;
}

static double get(const gg_measure* m, const char* name) {
    double v = NAN;
    gg_measure_get_scalar(m, name, &v);
    return v;
}

int main(int argc, char** argv) {
    if (argc != 3 && argc != 5 && argc != 6) {
        fprintf(stderr, "usage: %s R SEEDS [WARM SPAN [FIRST]]\n", argv[0]);
        return 2;
    }
    const double R = atof(argv[1]);
    const int seeds = atoi(argv[2]);
    const double warm = argc >= 5 ? atof(argv[3]) : 20.0, span = argc >= 5 ? atof(argv[4]) : 40.0;
    const int first = argc == 6 ? atoi(argv[5]) : 1;
    const char* names[3] = {"E", "gamma", "a2"};
    double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
    printf("# granulargas %s, Fig. 1 system, m = 2, R = %g, seeds %d to %d, %g + %g time units\n",
           gg_version_string(), R, first, first + seeds - 1, warm, span);
    printf("seed\tE\tgamma\ta2\n");
    for (int s = first; s < first + seeds; ++s) {
        gg_config c;
        gg_config_default(&c, sizeof c);
        c.mass = 2.0;
        c.init_kT = 1.2e-3;
        c.restitution = R;
        c.seed = (uint64_t)s;
        gg_sim* sim = NULL;
        if (gg_sim_create(&c, &sim) != GG_OK) {
            fprintf(stderr, "gg_sim_create: %s\n", gg_last_error());
            return 1;
        }
        gg_sim_advance_until(sim, warm);
        gg_measure* energy = attach(sim, GG_MEASURE_ENERGY);
        gg_measure* rate = attach(sim, GG_MEASURE_COLLISION_RATE);
        gg_measure* velocity = attach(sim, GG_MEASURE_VELOCITY);
        gg_sim_advance_until(sim, warm + span);
        const double x[3] = {get(energy, "mean"), get(rate, "rate"), get(velocity, "a2")};
        printf("%d\t%.6e\t%.2f\t%+.5f\n", s, x[0], x[1], x[2]);
        for (int k = 0; k < 3; ++k) {
            sum[k] += x[k];
            sum2[k] += x[k] * x[k];
        }
        gg_measure_destroy(energy);
        gg_measure_destroy(rate);
        gg_measure_destroy(velocity);
        gg_sim_destroy(sim);
    }
    for (int k = 0; k < 3; ++k) {
        const double mean = sum[k] / seeds;
        const double var = seeds > 1 ? (sum2[k] - seeds * mean * mean) / (seeds - 1) : NAN;
        printf("mean\t%s\t%.6g\t%.2g\n", names[k], mean, sqrt(fmax(var, 0.0) / seeds));
    }
    return 0;
}
