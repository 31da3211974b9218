/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _POSIX_C_SOURCE 200809L
/* Values at and beyond every bound: configurations and velocities that
   would overflow, reserved fields, sample intervals too small to end, and
   the messages of refused calls.
   Part of the hostile suite (support/hostile.h): 0.1.0 functions only, so
   that it also runs against the 0.1.0 library, where each test failed. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "support/hostile.h"

#include "granulargas/measure.h"

/* ---- values that would overflow are refused ---- */

static void test_overflowing_configs(void** state) {
    (void)state;
    watchdog("test_overflowing_configs", 10);
    const double huge[] = {1e300, DBL_MAX, 1e160};
    for (size_t k = 0; k < sizeof huge / sizeof huge[0]; ++k) {
        gg_config c = test_config();
        c.n_particles = 64;
        c.kick_amplitude = huge[k];
        gg_sim* sim = (gg_sim*)&c;
        assert_int_equal(gg_sim_create(&c, &sim), GG_ERR_OUT_OF_RANGE);
        assert_null(sim);
        assert_non_null(strstr(gg_last_error(), "kick_amplitude"));
    }
    gg_config c = test_config();
    c.n_particles = 64;
    c.mass = DBL_MAX;
    gg_sim* sim = NULL;
    assert_int_equal(gg_sim_create(&c, &sim), GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_last_error(), "mass"));
    c = test_config();
    c.n_particles = 64;
    c.init_kT = 1e300;
    assert_int_equal(gg_sim_create(&c, &sim), GG_ERR_OUT_OF_RANGE);
    assert_null(sim);
    watchdog_off();
}

static void test_overflowing_velocities(void** state) {
    (void)state;
    watchdog("test_overflowing_velocities", 10);
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    double v[128], before[128], after[128];
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, before, 128));
    memcpy(v, before, sizeof v);
    v[3] = 1e300;
    assert_int_equal(gg_sim_set_velocities(sim, v, 128), GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_sim_last_error(sim), "disk 1"));
    v[3] = -1e200;
    assert_int_equal(gg_sim_set_velocities(sim, v, 128), GG_ERR_OUT_OF_RANGE);
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, after, 128));
    assert_memory_equal(before, after, sizeof before);
    assert_gg_ok(gg_sim_advance_events(sim, 3));
    const gg_stats s = read_stats(sim);
    assert_true(isfinite(s.kinetic_energy) && isfinite(s.energy_injected));
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

/* ---- a kick period too small to ever finish an advance ---- */

/* T = 5e-324 or 1e-12 was accepted, and gg_sim_advance_time(sim, 1) then
   never returned (10^12 kicks of O(N) each). The bound is relative to the
   system's time scale sigma / u, u = max(dV, sqrt(2 kT / m)):
   GG_MIN_KICK_PERIOD_FRACTION (1e-7, spelled out: 0.1.0's header has no
   such name) of it. */
/* What a run reaches, a checkpoint reads: dV may be as large as the speed
   limit itself, and kicks accumulate (the centre of mass's removal adds to
   them at once). A gas of 16 disks kicked at its limit would pass it within
   a few kicks; the advance stops before the kick that would, with
   GG_ERR_OUT_OF_RANGE naming the limit, and the state it stops in saves,
   loads and stops again there. The library once ran on past the limit and
   wrote checkpoints it then refused to load. */
static void test_kicks_stop_at_the_speed_limit(void** state) {
    (void)state;
    watchdog("test_kicks_stop_at_the_speed_limit", 20);
    const int64_t n = 16;
    gg_config c = test_config();
    c.n_particles = n;
    c.box_length = 1.0;
    c.area_fraction = 0.05;
    c.restitution = 1.0;   /* elastic: a driven gas that only heats up */
    c.init_velocities = GG_INIT_AT_REST;
    /* The limit of m N v^2 (mass 1, N = 16), below that of (v L)^2. */
    const double vmax = sqrt(GG_MAGNITUDE_LIMIT / (double)n);
    c.kick_amplitude = vmax;
    c.kick_period = 1e-3 / vmax;
    gg_sim* sim = create_sim(&c);
    gg_status st = GG_OK;
    for (int k = 0; k < 1000 && st == GG_OK; ++k) st = gg_sim_advance_events(sim, 1);
    assert_int_equal(st, GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_sim_last_error(sim), "GG_MAGNITUDE_LIMIT"));
    assert_non_null(strstr(gg_sim_last_error(sim), "kick"));
    double v[32];
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, v, 32));
    for (int k = 0; k < 32; ++k) assert_true(fabs(v[k]) <= vmax);
    const gg_stats s = read_stats(sim);
    assert_true(isfinite(s.kinetic_energy) && isfinite(s.energy_injected));
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_round_trip_stops_again(sim);
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

/* A collision can take a disk past the limit too: two equal disks, each
   with components 0.9 of it, (a, a) and (-a, a), meeting along (1, 1) leave
   one at rest and the other at (0, 2a). The advance stops before it, and
   the state saves and loads. */
static void test_collision_stops_at_the_speed_limit(void** state) {
    (void)state;
    watchdog("test_collision_stops_at_the_speed_limit", 20);
    gg_config c = test_config();
    c.n_particles = 2;
    c.box_length = 1.0;
    c.area_fraction = 0.05;
    c.restitution = 1.0;
    c.rotation_max = 0.0;
    c.drive = GG_DRIVE_NONE;
    c.init_velocities = GG_INIT_AT_REST;
    gg_sim* sim = create_sim(&c);
    const double sigma = sim_diameter(sim);
    const double a = 0.9 * sqrt(GG_MAGNITUDE_LIMIT / 2.0);
    /* In contact along (1, 1) / sqrt 2 after closing a gap of 0.01 along x
       at the relative speed 2a. */
    const double x[4] = {0.3, 0.3, 0.3 + sigma / sqrt(2.0) + 0.01, 0.3 + sigma / sqrt(2.0)};
    const double v[4] = {a, a, -a, a};
    assert_gg_ok(gg_sim_set_positions(sim, x, 4));
    assert_gg_ok(gg_sim_set_velocities(sim, v, 4));
    assert_int_equal(gg_sim_advance_time(sim, 0.02 / a), GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_sim_last_error(sim), "collision of disks"));
    assert_non_null(strstr(gg_sim_last_error(sim), "GG_MAGNITUDE_LIMIT"));
    double after[4];
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, after, 4));
    assert_memory_equal(v, after, sizeof v);
    assert_int_equal(read_stats(sim).collisions, 0);
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_round_trip_stops_again(sim);
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

static void test_kick_period_too_small(void** state) {
    (void)state;
    watchdog("test_kick_period_too_small", 30);
    const double fraction = 1e-7;
    const int32_t drives[] = {GG_DRIVE_PERIODIC, GG_DRIVE_POISSON};
    for (size_t d = 0; d < 2; ++d) {
        gg_config c = test_config();
        c.n_particles = 64;
        c.drive = drives[d];
        const double tiny[] = {5e-324, 1e-300, 1e-12};
        for (size_t k = 0; k < sizeof tiny / sizeof tiny[0]; ++k) {
            c.kick_period = tiny[k];
            gg_sim* sim = (gg_sim*)&c;
            assert_int_equal(gg_sim_create(&c, &sim), GG_ERR_OUT_OF_RANGE);
            assert_null(sim);
            assert_non_null(strstr(gg_last_error(), "kick_period"));
        }
        /* At the bound the call is long but ends: sigma / u with u the
           thermal speed sqrt(2 kT / m) (kT = 0.5, m = 1: u = 1). */
        c.kick_period = 1.0;
        gg_sim* sim = create_sim(&c);
        gg_config got;
        got.struct_size = sizeof got;
        assert_gg_ok(gg_sim_get_config(sim, &got));
        assert_gg_ok(gg_sim_destroy(sim));
        const double tau = got.diameter / sqrt(2.0 * c.init_kT / c.mass);
        c.kick_period = fraction * tau * (1.0 + 1e-9);
        sim = create_sim(&c);
        assert_gg_ok(gg_sim_advance_events(sim, 3 * 64));
        assert_gg_ok(gg_sim_destroy(sim));
        c.kick_period = fraction * tau * (1.0 - 1e-9);
        assert_int_equal(gg_sim_create(&c, &sim), GG_ERR_OUT_OF_RANGE);
        /* Disks at rest: the speed scale is the kick amplitude alone. */
        c.init_velocities = GG_INIT_AT_REST;
        c.kick_amplitude = 1e-3;
        c.kick_period = fraction * got.diameter / 1e-3 * (1.0 - 1e-9);
        assert_int_equal(gg_sim_create(&c, &sim), GG_ERR_OUT_OF_RANGE);
        c.kick_period = fraction * got.diameter / 1e-3 * (1.0 + 1e-9);
        sim = create_sim(&c);
        assert_gg_ok(gg_sim_destroy(sim));
    }
    /* Without drive the period is not read. */
    gg_config c = test_config();
    c.n_particles = 64;
    c.drive = GG_DRIVE_NONE;
    c.kick_period = 5e-324;
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

/* ---- smaller ones ---- */

static int32_t ignore_kicks(void* user, const gg_sim* sim, const gg_kick_event* ev, int64_t n) {
    (void)user;
    (void)sim;
    (void)ev;
    (void)n;
    return GG_CONTINUE;
}

static int32_t ignore_sample(void* user, const gg_sim* sim, const gg_sample_event* s) {
    (void)user;
    (void)sim;
    (void)s;
    return GG_CONTINUE;
}

static void test_reserved_field_must_be_zero(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    gg_observer_def def;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.reserved0 = 5;
    gg_observer_id id = 0;
    assert_int_equal(gg_sim_observe_kicks(sim, &def, ignore_kicks, &id), GG_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(gg_sim_last_error(sim), "reserved0"));
    assert_int_equal(id, 0);
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_tiny_sample_intervals(void** state) {
    (void)state;
    watchdog("test_tiny_sample_intervals", 10);
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    gg_observer_def def;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.sample_interval = 1e-300;
    gg_observer_id id = 0;
    assert_int_equal(gg_sim_observe_samples(sim, &def, ignore_sample, &id), GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_sim_last_error(sim), "sample_interval"));
    gg_measure_def md;
    assert_gg_ok(gg_measure_def_default(&md, GG_MEASURE_ENERGY, sizeof md));
    md.interval = 1e-300;
    gg_measure* m = NULL;
    assert_int_equal(gg_measure_create(sim, &md, &m), GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_last_error(), "interval"));
    assert_null(m);
    /* The run is unaffected. */
    assert_gg_ok(gg_sim_advance_time(sim, 0.01));
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

static void test_measure_destroy_keeps_last_error(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    gg_measure_def md;
    assert_gg_ok(gg_measure_def_default(&md, GG_MEASURE_DISSIPATED_ENERGY, sizeof md));
    gg_measure* m = NULL;
    assert_gg_ok(gg_measure_create(sim, &md, &m));
    /* A careless host removes an observer id it does not own. */
    for (gg_observer_id id = 1; id <= 3; ++id) gg_sim_remove_observer(sim, id);
    assert_int_equal(gg_sim_advance_time(sim, -1.0), GG_ERR_OUT_OF_RANGE);
    char before[256];
    snprintf(before, sizeof before, "%s", gg_last_error());
    assert_gg_ok(gg_measure_destroy(m));
    assert_string_equal(gg_last_error(), before);
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_not_found_names_what(void** state) {
    (void)state;
    const char* s = gg_status_string(GG_ERR_NOT_FOUND);
    assert_non_null(strstr(s, "observer"));
    assert_non_null(strstr(s, "result"));
}

/* Documented: a single disk with its momentum removed is at rest. */
static void test_single_disk_maxwell_is_at_rest(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 1;
    c.init_kT = 0.5;
    gg_sim* sim = create_sim(&c);
    const gg_stats s = read_stats(sim);
    assert_true(s.initial_kinetic_energy == 0.0 && s.kinetic_energy == 0.0);
    assert_gg_ok(gg_sim_destroy(sim));
}


int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_overflowing_configs),
        cmocka_unit_test(test_overflowing_velocities),
        cmocka_unit_test(test_kicks_stop_at_the_speed_limit),
        cmocka_unit_test(test_collision_stops_at_the_speed_limit),
        cmocka_unit_test(test_kick_period_too_small),
        cmocka_unit_test(test_reserved_field_must_be_zero),
        cmocka_unit_test(test_tiny_sample_intervals),
        cmocka_unit_test(test_measure_destroy_keeps_last_error),
        cmocka_unit_test(test_not_found_names_what),
        cmocka_unit_test(test_single_disk_maxwell_is_at_rest),
    };
    return run_hostile_group("hostile_values", tests);
}
