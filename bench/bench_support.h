/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared by the benchmark programs: a wall clock, the simulation's stats,
   and the free elastic gas they all time. */
#ifndef GG_BENCH_SUPPORT_H
#define GG_BENCH_SUPPORT_H

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "granulargas/granulargas.h"

/* Which clock now_seconds() reads: wall time (the default), or this
   process's CPU time, which leaves out the time other programs on a shared
   machine hold the core (not the cache they share). */
static int bench_cpu_clock = 0;

/* Monotonic wall time, or CPU time, in seconds (needs _POSIX_C_SOURCE >=
   199309L). */
static inline double now_seconds(void) {
    struct timespec ts;
    clock_gettime(bench_cpu_clock ? CLOCK_PROCESS_CPUTIME_ID : CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The simulation's counters and totals now. */
static inline gg_stats stats(const gg_sim* sim) {
    gg_stats s;
    s.struct_size = sizeof s;
    gg_sim_get_stats(sim, &s);
    return s;
}

/* N undriven elastic disks without rotation at area fraction phi. */
static inline gg_config elastic_gas(int64_t n, double phi) {
    gg_config c;
    gg_config_default(&c, sizeof c);
    c.n_particles = n;
    c.area_fraction = phi;
    c.restitution = 1.0;
    c.rotation_max = 0.0;
    c.drive = GG_DRIVE_NONE;
    return c;
}

/* What a case simulates beyond the paper's gas: the paper's own (PLAIN), a
   binary (diameters 1 : 1.4, masses 1 : 1.96, half each), rough disks
   (beta = 1 free, 0.5 driven), one species through gg_sim_create_mixture
   (GENERAL: the general event loop with the paper's physics), and GENERAL
   with a host restitution law that answers 1 (HOST). Against a build
   whose header lacks them (bench/compare.sh's before), only PLAIN. */
enum variant { PLAIN, MIXTURE, ROUGH, GENERAL, HOST };
static const char* const kVariantNames[] = {"elastic", "mixture", "rough", "general", "host"};

#ifdef GG_MAX_SPECIES

static inline int32_t answer_one(void* user, const gg_impact* impact, double* e, double* beta) {
    (void)user;
    (void)impact;
    (void)beta;
    *e = 1.0;
    return GG_CONTINUE;
}

static inline gg_sim* make_variant(gg_config* c, enum variant v) {
    gg_sim* sim = NULL;
    gg_status st;
    int64_t counts[2] = {c->n_particles / 2, c->n_particles - c->n_particles / 2};
    const double d[2] = {1.0, 1.4}, m[2] = {1.0, 1.96};
    gg_mixture mix;
    gg_mixture_default(&mix, sizeof mix);
    if (v == ROUGH) c->tangential_restitution = c->drive == GG_DRIVE_NONE ? 1.0 : 0.5;
    if (v == HOST) c->restitution_law = GG_RESTITUTION_HOST;
    if (v == MIXTURE) {
        mix.species_count = 2;
        mix.counts = counts;
        mix.diameters = d;
        mix.masses = m;
        if (c->init_positions != GG_INIT_RANDOM) c->init_positions = GG_INIT_COMPRESSED;
    } else {
        mix.counts = counts + 1;
        counts[1] = c->n_particles;
    }
    st = v == MIXTURE || v == GENERAL || v == HOST ? gg_sim_create_mixture(c, &mix, &sim) : gg_sim_create(c, &sim);
    if (st == GG_OK && v == HOST) st = gg_sim_set_restitution_callback(sim, answer_one, NULL);
    if (st != GG_OK) {
        fprintf(stderr, "gg_bench: %s\n", gg_last_error());
        exit(1);
    }
    return sim;
}
#else
static inline gg_sim* make_variant(gg_config* c, enum variant v) {
    gg_sim* sim = NULL;
    if (v != PLAIN || gg_sim_create(c, &sim) != GG_OK) {
        fprintf(stderr, "gg_bench: this library has no mixtures, or: %s\n", gg_last_error());
        exit(1);
    }
    return sim;
}
#endif

#endif
