/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A host program built against an installed granulargas: runs a short
   driven simulation with a built-in measurement (which uses GSL and FFTW
   inside the library) and checks its energy balance. Exit 0 on success. */
#include <granulargas/granulargas.h>
#include <granulargas/measure.h>
#include <math.h>
#include <stdio.h>

int main(void) {
    if (gg_version() != GG_VERSION_NUMBER) {
        fprintf(stderr, "headers %s, library %s\n", GG_VERSION_STRING, gg_version_string());
        return 1;
    }
    gg_config c;
    gg_sim* sim = NULL;
    gg_config_default(&c, sizeof c);
    c.n_particles = 256;
    /* Started 50 times hotter than its steady state, so that the energy
       relaxes over the record and its fit describes it (from the default
       start the library reports no relaxation). */
    c.init_kT = 0.05;
    gg_measure_def d;
    gg_measure* energy = NULL;
    gg_measure_def_default(&d, GG_MEASURE_ENERGY, sizeof d);
    d.interval = 0.02;
    if (gg_sim_create(&c, &sim) != GG_OK || gg_measure_create(sim, &d, &energy) != GG_OK ||
        gg_sim_advance_time(sim, 2.0) != GG_OK) {
        fprintf(stderr, "run failed: %s\n", gg_last_error());
        return 1;
    }
    gg_stats s;
    s.struct_size = sizeof s;
    gg_sim_get_stats(sim, &s);
    const double miss = s.initial_kinetic_energy + s.energy_injected - s.energy_dissipated - s.kinetic_energy;
    double tau = NAN;
    const gg_status fit = gg_measure_get_scalar(energy, "tau", &tau);
    printf("granulargas %s: %lld collisions, %lld kicks, balance %.1e, relaxation time %.3g\n",
           gg_version_string(), (long long)s.collisions, (long long)s.kicks, miss, tau);
    gg_measure_destroy(energy);
    gg_sim_destroy(sim);
    return s.collisions > 0 && s.kicks == 1000 && fabs(miss) < 1e-12 && fit == GG_OK && tau > 0 ? 0 : 1;
}
