/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _POSIX_C_SOURCE 200809L
/* The C interface used as a hostile or careless host would use it: every
   such use ends in bounded time with a clear status, and a handle that has
   reported a failure can be brought back by giving it a new state. Here:
   dynamics that cannot go on (inelastic collapse, counts never reached, a
   clock that cannot advance).
   Part of the hostile suite (support/hostile.h): 0.1.0 functions only, so
   that it also runs against the 0.1.0 library, where each test failed. */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "support/hostile.h"

/* ---- inelastic collapse: the handle reports it, and can be recovered ---- */

/* The case was N = 1000 at phi = 0.5 (collapse at t = 1.0255 after
   4.55e6 collisions, the same behaviour); this one collapses at t = 0.666
   after 1.26e6, cheaper under valgrind. */
static gg_config collapsing_config(void) {
    gg_config c = test_config();
    c.n_particles = 100;
    c.area_fraction = 0.7;
    c.init_positions = GG_INIT_HEX_LATTICE;
    c.restitution = 0.0;
    c.rotation_max = 0.0;
    c.drive = GG_DRIVE_NONE;
    return c;
}

/* The collapse is run once; each test starts from a checkpoint of it,
   which keeps the collapsed state as it keeps everything. */
static unsigned char* g_collapsed = NULL;
static int64_t g_collapsed_size = 0;

static gg_sim* collapsed_sim(void) {
    if (!g_collapsed) {
        const gg_config c = collapsing_config();
        gg_sim* sim = create_sim(&c);
        assert_int_equal(gg_sim_advance_time(sim, 2.0), GG_ERR_COLLAPSE);
        assert_gg_ok(gg_sim_checkpoint_size(sim, &g_collapsed_size));
        g_collapsed = malloc((size_t)g_collapsed_size);
        assert_non_null(g_collapsed);
        assert_gg_ok(gg_sim_save_buffer(sim, g_collapsed, g_collapsed_size, NULL));
        assert_gg_ok(gg_sim_destroy(sim));
    }
    gg_sim* sim = NULL;
    assert_gg_ok(gg_sim_load_buffer(g_collapsed, g_collapsed_size, &sim));
    /* Documented: the handle stays collapsed, with zero progress, until its
       state changes. */
    const gg_stats before = read_stats(sim);
    assert_int_equal(gg_sim_advance_time(sim, 0.0), GG_ERR_COLLAPSE);
    assert_int_equal(gg_sim_advance_time(sim, 1.0), GG_ERR_COLLAPSE);
    assert_int_equal(read_stats(sim).collisions, before.collisions);
    assert_gg_ok(gg_sim_validate(sim, NULL));
    return sim;
}

static void random_velocities(double* v, int64_t n, uint64_t seed) {
    for (int64_t k = 0; k < 2 * n; ++k) v[k] = 0.05 * (2.0 * uniform(&seed) - 1.0);
}

/* New velocities end the collapse: the run moves on (before, the handle
   refused with no progress). The disks still touch, and at R = 0 without
   rotation random velocities can drive a cluster into a new collapse at the
   same instant (the N = 1000 case did, after 191 445 collisions);
   here the new collisions resolve within the count and time flows. */
static void test_collapse_then_new_velocities(void** state) {
    (void)state;
    watchdog("test_collapse_then_new_velocities", 60);
    gg_sim* sim = collapsed_sim();
    const gg_stats before = read_stats(sim);
    double* v = test_malloc(sizeof(double) * 200);
    random_velocities(v, 100, 7);
    assert_gg_ok(gg_sim_set_velocities(sim, v, 200));
    assert_gg_ok(gg_sim_advance_time(sim, 0.01));
    const gg_stats after = read_stats(sim);
    print_message("after new velocities: %lld more collisions, t = %.6f\n",
                  (long long)(after.collisions - before.collisions), after.time);
    assert_true(after.collisions > before.collisions && after.time > before.time);
    /* At rest, nothing collapses: time flows again. */
    for (int k = 0; k < 200; ++k) v[k] = 0.0;
    assert_gg_ok(gg_sim_set_velocities(sim, v, 200));
    assert_gg_ok(gg_sim_advance_time(sim, 0.01));
    assert_true(read_stats(sim).time > before.time);
    test_free(v);
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

static void test_collapse_then_new_positions(void** state) {
    (void)state;
    watchdog("test_collapse_then_new_positions", 60);
    gg_sim* sim = collapsed_sim();
    const gg_stats before = read_stats(sim);
    /* A square lattice of 10 x 10 sites fits phi = 0.7: the spacing 0.1
       exceeds sigma = 0.0944. Disk 1 is moved against disk 0 (within the
       overlap tolerance) and the two approach, so that the first collision
       of the new state falls on the collapsed instant itself. */
    gg_config c;
    c.struct_size = sizeof c;
    assert_gg_ok(gg_sim_get_config(sim, &c));
    double* xy = test_malloc(sizeof(double) * 200);
    for (int64_t i = 0; i < 100; ++i) {
        xy[2 * i] = (0.5 + (double)(i % 10)) / 10.0;
        xy[2 * i + 1] = (0.5 + (double)(i / 10)) / 10.0;
    }
    xy[2] = xy[0] + c.diameter * (1.0 - 1e-12);
    assert_gg_ok(gg_sim_set_positions(sim, xy, 200));
    double* v = test_malloc(sizeof(double) * 200);
    random_velocities(v, 100, 11);
    v[0] = 0.01;
    v[2] = -0.01;
    v[1] = v[3] = 0.0;
    assert_gg_ok(gg_sim_set_velocities(sim, v, 200));
    assert_gg_ok(gg_sim_advance_time(sim, 0.5));
    assert_true(read_stats(sim).collisions > before.collisions);
    test_free(v);
    test_free(xy);
    assert_gg_ok(gg_sim_destroy(sim));
    free(g_collapsed);
    g_collapsed = NULL;
    watchdog_off();
}

/* ---- counts that can never be reached end with GG_ERR_NO_EVENTS ---- */

static gg_sim* two_disks(double vx0, double vy0, double vx1, double vy1, double y1) {
    gg_config c = test_config();
    c.n_particles = 2;
    c.area_fraction = 0.0;
    c.diameter = 0.05;
    c.drive = GG_DRIVE_NONE;
    c.init_positions = GG_INIT_SQUARE_LATTICE;
    gg_sim* sim = create_sim(&c);
    const double xy[4] = {0.25, 0.25, 0.75, y1};
    const double v[4] = {vx0, vy0, vx1, vy1};
    assert_gg_ok(gg_sim_set_positions(sim, xy, 4));
    assert_gg_ok(gg_sim_set_velocities(sim, v, 4));
    return sim;
}

static void test_no_relative_motion(void** state) {
    (void)state;
    watchdog("test_no_relative_motion", 10);
    /* Both disks move alike: only cell crossings can ever happen. */
    gg_sim* sim = two_disks(0.3, 0.1, 0.3, 0.1, 0.25);
    assert_int_equal(gg_sim_advance_collisions(sim, 1), GG_ERR_NO_EVENTS);
    assert_non_null(strstr(gg_sim_last_error(sim), "collision"));
    assert_int_equal(gg_sim_advance_events(sim, 1), GG_ERR_NO_EVENTS);
    assert_int_equal(read_stats(sim).collisions, 0);
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));

    /* One disk alone, moving. */
    gg_config c = test_config();
    c.n_particles = 1;
    c.drive = GG_DRIVE_NONE;
    sim = create_sim(&c);
    const double v[2] = {0.7, -0.2};
    assert_gg_ok(gg_sim_set_velocities(sim, v, 2));
    assert_int_equal(gg_sim_advance_collisions(sim, 3), GG_ERR_NO_EVENTS);
    assert_gg_ok(gg_sim_destroy(sim));

    /* Kicks that change nothing (dV = 0) of disks at rest: only kicks come. */
    c = test_config();
    c.n_particles = 64;
    c.kick_amplitude = 0.0;
    c.init_velocities = GG_INIT_AT_REST;
    sim = create_sim(&c);
    assert_int_equal(gg_sim_advance_collisions(sim, 1), GG_ERR_NO_EVENTS);
    assert_gg_ok(gg_sim_advance_events(sim, 10)); /* kicks are events */
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

static void test_disks_in_separate_lanes(void** state) {
    (void)state;
    watchdog("test_disks_in_separate_lanes", 30);
    /* Different speeds along x, 0.5 apart in y: the pair passes by for ever.
       Found by the bounded rule, not exactly. */
    gg_sim* sim = two_disks(0.3, 0.0, -0.1, 0.0, 0.75);
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    assert_int_equal(gg_sim_advance_collisions(sim, 1), GG_ERR_NO_EVENTS);
    print_message("two disks in separate lanes: GG_ERR_NO_EVENTS at t = %g after %.3f s (%s)\n",
                  read_stats(sim).time, seconds_since(&t0), gg_sim_last_error(sim));
    assert_int_equal(read_stats(sim).collisions, 0);
    /* The run can go on from where it gave up. */
    assert_gg_ok(gg_sim_advance_time(sim, 1.0));
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

/* Disks so fast that crossing a cell takes less than the clock's resolution
   (1e20 box lengths per time unit at t = 1): the clock cannot advance, and
   the run says so instead of crossing cells at one instant for ever. */
static void test_clock_that_cannot_advance(void** state) {
    (void)state;
    watchdog("test_clock_that_cannot_advance", 10);
    gg_sim* sim = two_disks(0.1, 0.0, 0.1, 0.0, 0.75);
    assert_gg_ok(gg_sim_advance_time(sim, 1.0));
    const double v[4] = {1e20, 3e19, 1e20, 3e19};
    assert_gg_ok(gg_sim_set_velocities(sim, v, 4));
    assert_int_equal(gg_sim_advance_time(sim, 1.0), GG_ERR_COLLAPSE);
    assert_non_null(strstr(gg_sim_last_error(sim), "clock"));
    assert_gg_ok(gg_sim_validate(sim, NULL));
    /* Slower again, it runs. */
    const double w[4] = {0.1, 0.0, -0.1, 0.0};
    assert_gg_ok(gg_sim_set_velocities(sim, w, 4));
    assert_gg_ok(gg_sim_advance_time(sim, 1.0));
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}


/* Kicks that make disks at rest so fast that moving one cell takes less
   than the clock's resolution, in a gas that collides: the collisions pile
   up at one instant and the run ends as a collapse, with every disk filed
   where it is (found by fuzz_mixture: a disk 155 box lengths outside its
   cell failed validate). It is then a state one can go on from. */
static void test_collapse_of_disks_too_fast_for_the_clock(void** state) {
    (void)state;
    watchdog("test_collapse_of_disks_too_fast_for_the_clock", 30);
    gg_config c;
    assert_gg_ok(gg_config_default(&c, sizeof c));   /* the paper's gas, driven */
    c.n_particles = 36;
    c.mass = 1.56e159;
    c.init_kT = 0.0;
    c.kick_amplitude = 2.4e21;
    gg_sim* sim = NULL;
    assert_gg_ok(gg_sim_create(&c, &sim));
    assert_int_equal(gg_sim_advance_time(sim, 1.0), GG_ERR_COLLAPSE);
    assert_gg_ok(gg_sim_validate(sim, NULL));
    /* At rest again, it runs until the next kick makes them as fast. */
    double* v = calloc(72, sizeof *v);
    assert_gg_ok(gg_sim_set_velocities(sim, v, 72));
    free(v);
    assert_gg_ok(gg_sim_advance_time(sim, 0.001));
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_collapse_then_new_velocities),
        cmocka_unit_test(test_collapse_then_new_positions),
        cmocka_unit_test(test_no_relative_motion),
        cmocka_unit_test(test_disks_in_separate_lanes),
        cmocka_unit_test(test_clock_that_cannot_advance),
        cmocka_unit_test(test_collapse_of_disks_too_fast_for_the_clock),
    };
    return run_hostile_group("hostile", tests);
}
