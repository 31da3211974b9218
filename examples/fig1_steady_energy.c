/*
 * The main job: the system of Peng & Ohta's Fig. 1 (N = 1024, phi = 0.16,
 * R = 0.8, dV = 0.001, T = 0.002, m = 2) relaxing from a hot random start to
 * its steady state. Prints the energy per particle E(t) = (1/2) m <v^2>
 * (centre-of-mass frame) as it relaxes, then the steady value, averaged over
 * a long window with a block-averaging error, next to the paper's 1.21e-3.
 *
 * Usage: gg_fig1 [t_relax [t_average [seed]]]   (defaults 20, 200, 1)
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "granulargas/granulargas.h"

#define CHECK(call)                                                                  \
    do {                                                                             \
        gg_status st_ = (call);                                                      \
        if (st_ != GG_OK) {                                                          \
            fprintf(stderr, "%s failed: %s (%s)\n", #call, gg_status_string(st_),     \
                    gg_last_error());                                                \
            return 1;                                                                \
        }                                                                            \
    } while (0)

typedef struct {
    double sum, sum2;  /* of block means */
    double block_sum;
    long in_block, blocks, block_len;
} block_average;

static void block_add(block_average* b, double x) {
    b->block_sum += x;
    if (++b->in_block == b->block_len) {
        const double m = b->block_sum / (double)b->block_len;
        b->sum += m;
        b->sum2 += m * m;
        b->blocks++;
        b->block_sum = 0.0;
        b->in_block = 0;
    }
}

static double now_seconds(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double energy_per_particle(gg_sim* sim) {
    gg_stats s;
    s.struct_size = sizeof s;
    if (gg_sim_get_stats(sim, &s) != GG_OK) return NAN;
    return s.kinetic_energy_com / (double)s.n_particles;
}

int main(int argc, char** argv) {
    const double t_relax = argc > 1 ? atof(argv[1]) : 20.0;
    const double t_average = argc > 2 ? atof(argv[2]) : 200.0;
    const unsigned long long seed = argc > 3 ? strtoull(argv[3], NULL, 10) : 1ULL;

    gg_config cfg;
    CHECK(gg_config_default(&cfg, sizeof cfg));
    cfg.n_particles = 1024;
    cfg.area_fraction = 0.16;
    cfg.restitution = 0.8;
    cfg.kick_amplitude = 0.001;
    cfg.kick_period = 0.002;
    cfg.mass = 2.0;
    cfg.init_kT = 1.65e-3; /* the paper's E(0) = E(inf) + A */
    cfg.seed = seed;

    gg_sim* sim = NULL;
    CHECK(gg_sim_create(&cfg, &sim));
    printf("granulargas %s: Peng & Ohta Fig. 1 system, N = %lld, phi = %.2f, R = %.1f, "
           "dV = %g, T = %g, m = %g, seed %llu\n",
           gg_version_string(), (long long)cfg.n_particles, cfg.area_fraction, cfg.restitution,
           cfg.kick_amplitude, cfg.kick_period, cfg.mass, seed);

    printf("\n  relaxation   t      E(t) per particle\n");
    const double wall0 = now_seconds();
    for (int k = 0; k <= 20; ++k) {
        const double t = t_relax * k / 20.0;
        CHECK(gg_sim_advance_until(sim, t));
        const double e = energy_per_particle(sim);
        const int bar = (int)lround(e / 2.0e-3 * 50.0);
        printf("  %10.2f  %12.5e  %.*s\n", t, e, bar > 60 ? 60 : bar,
               "############################################################");
    }

    /* Steady state: sample every 0.05 time units, blocks of 5 time units
       (about twice the relaxation time, so block means are nearly independent). */
    gg_stats before;
    before.struct_size = sizeof before;
    CHECK(gg_sim_get_stats(sim, &before));
    block_average b = {0, 0, 0, 0, 0, 100};
    const double dt = 0.05;
    const double t0 = before.time;
    for (long k = 1; k * dt <= t_average + 1e-12; ++k) {
        CHECK(gg_sim_advance_until(sim, t0 + k * dt));
        block_add(&b, energy_per_particle(sim));
    }
    gg_stats after;
    after.struct_size = sizeof after;
    CHECK(gg_sim_get_stats(sim, &after));
    const double wall = now_seconds() - wall0;

    const double mean = b.sum / (double)b.blocks;
    const double var = (b.sum2 / (double)b.blocks - mean * mean) * (double)b.blocks /
                       (double)(b.blocks > 1 ? b.blocks - 1 : 1);
    const double err = sqrt(var / (double)b.blocks);
    const double rate = (double)(after.collisions - before.collisions) / (after.time - before.time);
    const double ekin = after.kinetic_energy;
    const double balance = after.initial_kinetic_energy + after.energy_injected -
                           after.energy_dissipated - ekin;

    printf("\n  steady energy per particle  E(inf) = %.4e +- %.1e   (paper: 1.21e-3, %+.1f%%)\n",
           mean, err, 100.0 * (mean / 1.21e-3 - 1.0));
    printf("  collision rate              gamma  = %.1f per unit time (%.2f per kick)\n", rate,
           rate * cfg.kick_period);
    printf("  energy balance              E0 + in - out - E = %.3e (of %.3e injected)\n",
           balance, after.energy_injected);
    printf("  run                         %lld collisions, %lld kicks in %.2f s of wall time\n",
           (long long)after.collisions, (long long)after.kicks, wall);

    double overlap = 0.0;
    CHECK(gg_sim_validate(sim, &overlap));
    printf("  state valid, worst overlap  %.2e of a diameter\n", overlap);
    CHECK(gg_sim_destroy(sim));
    return 0;
}
