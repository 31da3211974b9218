/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The simulations behind docs/kinetic_theory.md (kinetic_theory.c): making
 * a gas, reading its temperatures per species, and the statistics over
 * seeds. */
#ifndef GG_THEORY_RUNS_H
#define GG_THEORY_RUNS_H

#include <stdint.h>

#include "granulargas/granulargas.h"

#define RUN_MAX_SPECIES 8

/* Mean and standard error of the mean over n independent values. */
typedef struct estimate {
    double mean, error;
    int n;
} estimate;
estimate estimate_of(const double* x, int n);

/* Fails the program (with the library's message) unless status is GG_OK. */
void run_check(gg_status status, const char* what);

/* A two-species gas: N disks, half of each (species 1 the second half),
 * diameters d1 (relative to species 0's 1), masses m1 (to species 0's 1),
 * kick amplitudes (absolute; 0: the configuration's), one restitution for
 * every pair. */
typedef struct binary {
    int64_t n;
    double phi, d1, m1, alpha;
    double dv0, dv1;
} binary;
gg_sim* make_binary(const binary* b, gg_config* c);

/* The state per species: temperatures T = m <|v - V|^2> / 2 (V the centre
 * of mass), T_rot = I <w^2>, a2 = <v^4> / (2 <v^2>^2) - 1. */
typedef struct species_state {
    int s;
    double T[RUN_MAX_SPECIES], T_rot[RUN_MAX_SPECIES], a2[RUN_MAX_SPECIES];
} species_state;
species_state state_of(const gg_sim* sim);

/* Collisions per disk so far (2 C / N) and the time. */
double collisions_per_disk(const gg_sim* sim);
double time_of(const gg_sim* sim);
double total_energy(const gg_sim* sim);  /* kinetic, rotational included */

/* A free gas of n disks at area fraction phi (no drive, no rotation),
 * restitution alpha, seed. */
gg_config free_config(int64_t n, double phi, double alpha, uint64_t seed);

/* The theory's picture (kinetic_theory.h) of a simulation's species, in
 * its box of side 1, every pair of restitution alpha, Jenkins-Mancini's
 * contact values. */
struct kt_mixture;
void theory_of(const gg_sim* sim, double alpha, struct kt_mixture* x);

/* Multiplies every velocity of species s by f. */
void scale_species(gg_sim* sim, int s, double f);

/* Least squares of y = a + b x over n points; b's standard error in *err. */
double slope_of(const double* x, const double* y, int n, double* err);

#endif
