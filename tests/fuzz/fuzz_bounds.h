/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared by the fuzz targets: keep each unit of work bounded. The engine's
   cost is legitimately proportional to N, to the kicks and to the distance
   travelled over the cell size; scenes where one unit would need millions of
   those (disks crossing the box a million times per kick, 1e-300 kick
   periods) are valid but unboundedly slow, so they are not run here. */
#ifndef GG_FUZZ_BOUNDS_H
#define GG_FUZZ_BOUNDS_H

#include <math.h>
#include <string.h>

#include "granulargas/granulargas.h"

/* Units run only scenes up to this many disks: creation and every kick are
   O(N). run_bounded's velocity buffer is sized by it. */
#define GG_FUZZ_MAX_DISKS 512

/* A unit stops after this many collisions, through a collision observer
   that asks to stop. A dense inelastic gas without rotation (R = 0.001,
   phi = 0.53, N = 128 to 272) collides 0.8e6 to 6e6 times within the time
   span below, 99 % of them in zero-time sequences that resolve themselves
   before the engine's collapse limit (1e5 in a row at one time); one unit
   then took 3 to 10 s in the instrumented build (CI saw a libFuzzer
   timeout). No check between time slices bounds that, since one slice can
   hold the whole build-up, and no event count bounds the cell crossings (a
   fast disk in a dilute gas crosses cells for ever between collisions),
   which the time span does. So every fuzzed run has an observer attached;
   runs without one take the same event loop, which skips the delivery,
   and are run by the test suite. */
#define GG_FUZZ_COLLISION_BUDGET 150000

static int32_t gg_fuzz_stop_after_budget(void* user, const gg_sim* sim,
                                         const gg_collision_event* events, int64_t count) {
    (void)sim;
    (void)events;
    int64_t* seen = (int64_t*)user;
    *seen += count;
    return *seen >= GG_FUZZ_COLLISION_BUDGET ? GG_STOP : GG_CONTINUE;
}

/* The same through detailed records, which must agree with themselves: the
   embedded basic record's normal speed is n . (v_i - v_j) before. */
static inline int32_t gg_fuzz_stop_after_budget_detailed(void* user, const gg_sim* sim,
                                                  const gg_collision_detail* d, int64_t count) {
    (void)sim;
    for (int64_t k = 0; k < count; ++k) {
        const double gn = d[k].normal[0] * (d[k].vi_before[0] - d[k].vj_before[0]) +
                          d[k].normal[1] * (d[k].vi_before[1] - d[k].vj_before[1]);
        if (!(fabs(gn - d[k].event.normal_speed) <= 1e-9 * fabs(gn) + 1e-300)) __builtin_trap();
        if (d[k].event.i == d[k].event.j || d[k].reserved0 != 0) __builtin_trap();
    }
    int64_t* seen = (int64_t*)user;
    *seen += count;
    return *seen >= GG_FUZZ_COLLISION_BUDGET ? GG_STOP : GG_CONTINUE;
}

/* A scene whose restitution law is the host's (GG_RESTITUTION_HOST) needs a
   function to run; unless the target sets its own (gg_fuzz_own_law), this
   one answers 0.5 and keeps the tangential restitution. */
static int gg_fuzz_own_law = 0;
static inline int32_t gg_fuzz_half(void* user, const gg_impact* impact, double* e, double* beta) {
    (void)user;
    (void)beta;
    if (!(impact->normal_speed > 0.0)) __builtin_trap();
    *e = 0.5;
    return GG_CONTINUE;
}

/* Advances the simulation over about 5% of the time a typical disk needs to
   cross the box, if that is a bounded amount of work, or until the
   collision budget is spent. Returns the status (GG_OK also when the budget
   stopped the run or the run was skipped). */
static gg_status run_bounded_observed(gg_sim* sim, int detailed) {
    gg_config c;
    gg_stats s;
    c.struct_size = sizeof c;
    s.struct_size = sizeof s;
    if (gg_sim_get_config(sim, &c) != GG_OK || gg_sim_get_stats(sim, &s) != GG_OK) __builtin_trap();
    gg_collision_model model;
    if (gg_collision_model_default(&model, sizeof model) != GG_OK || gg_sim_get_collision_model(sim, &model) != GG_OK)
        __builtin_trap();
    if (model.restitution_law == GG_RESTITUTION_HOST && !gg_fuzz_own_law &&
        gg_sim_set_restitution_callback(sim, gg_fuzz_half, NULL) != GG_OK)
        __builtin_trap();
    if (s.n_particles > GG_FUZZ_MAX_DISKS || !(c.box_length >= 1e-6 && c.box_length <= 1e6)) return GG_OK;
    const double L = c.box_length;
    /* From the velocities, not from the kinetic energy: with a denormal
       mass (5e-324) m / 2 rounds to 0, the energy reads 0 while the disks
       move at 1e8 box lengths per unit time, and a span derived from the
       energy would let them cross cells 1e10 times. */
    double vel[2 * GG_FUZZ_MAX_DISKS];
    if (gg_sim_get_velocities(sim, GG_FRAME_LAB, vel, 2 * s.n_particles) != GG_OK) __builtin_trap();
    double v2 = 0.0;
    for (int64_t k = 0; k < 2 * s.n_particles; ++k) v2 += vel[k] * vel[k];
    double v = sqrt(v2 / (double)s.n_particles);
    if (c.drive != GG_DRIVE_NONE && c.kick_amplitude > v) v = c.kick_amplitude;
    /* A mixture's species have their own kick amplitudes: the fastest sets
       the span (one of 4e6 with the configuration's 1e-3 asked for a run
       of crossings beyond the time limit). */
    int32_t species = 0;
    if (gg_sim_get_species_count(sim, &species) != GG_OK) __builtin_trap();
    double d_max = 0.0;
    for (int32_t k = 0; k < species; ++k) {
        gg_species_info info;
        if (gg_species_info_init(&info, sizeof info) != GG_OK || gg_sim_get_species_info(sim, k, &info) != GG_OK)
            __builtin_trap();
        if (c.drive != GG_DRIVE_NONE && info.kick_amplitude > v) v = info.kick_amplitude;
        if (info.diameter > d_max) d_max = info.diameter;
    }
    if (!(v <= 1e3 * L)) return GG_OK;
    if (v < 1e-6 * L) v = 1e-6 * L;
    const double duration = 0.05 * L / v;
    if (c.drive != GG_DRIVE_NONE && !(c.kick_period >= duration / 2000.0)) return GG_OK;
    /* A moving wall costs a search step per period for a disk in its reach:
       no more than 2000 periods either. */
    if (c.vibrating_wall != GG_WALL_NONE && c.vibration_amplitude > 0.0 &&
        !(c.vibration_frequency * duration <= 2000.0 * 6.283185307179586))
        return GG_OK;
    /* The cells are sized for the largest pair, and every kick predicts each
       disk against the disks of its cell's neighbours: one large disk among
       many small ones puts the small ones in a few cells, O(N^2) per kick
       (fuzz_mixture: 420 disks of 6e-68 and one of 0.45, 2 x 2 cells, 559
       kicks took 21 s). Valid but slow: not run beyond 2e7 pair checks. */
    const double n = (double)s.n_particles, per_side = floor(L / d_max);
    const double near = fmin(n, 9.0 * n / fmax(1.0, per_side * per_side));
    if (c.drive != GG_DRIVE_NONE && !(duration / c.kick_period * n * near <= 2e7)) return GG_OK;
    /* Sheared: a shift event per cell width the images slide, about M of
       them per unit of strain gamma_dot t, and each crossing of the sliding
       boundary adds gamma_dot L to a speed: a strain beyond 100 is not run. */
    if (!(c.shear_rate * duration <= 100.0)) return GG_OK;
    int64_t seen = 0;
    gg_observer_def def;
    gg_observer_id budget;
    if (gg_observer_def_default(&def, sizeof def) != GG_OK) __builtin_trap();
    def.user_data = &seen;
    def.batch_size = 1000;
    if ((detailed ? gg_sim_observe_collision_details(sim, &def, gg_fuzz_stop_after_budget_detailed, &budget)
                  : gg_sim_observe_collisions(sim, &def, gg_fuzz_stop_after_budget, &budget)) != GG_OK)
        __builtin_trap();
    gg_status st = gg_sim_advance_time(sim, duration);
    if (st == GG_STOPPED && seen >= GG_FUZZ_COLLISION_BUDGET) st = GG_OK;
    if (gg_sim_remove_observer(sim, budget) != GG_OK) __builtin_trap();
    return st;
}

static inline gg_status run_bounded(gg_sim* sim) { return run_bounded_observed(sim, 0); }
/* How a bounded run may end: done, a count never reached, a collapse, or
   before a kick or collision that would pass the speed limit (the message
   names GG_MAGNITUDE_LIMIT). */
static inline int gg_fuzz_run_ended_well(const gg_sim* sim, gg_status st) {
    if (st == GG_ERR_OUT_OF_RANGE) return strstr(gg_sim_last_error(sim), "GG_MAGNITUDE_LIMIT") != NULL;
    return st == GG_OK || st == GG_ERR_NO_EVENTS || st == GG_ERR_COLLAPSE;
}

#endif
