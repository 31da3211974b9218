/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The vibrating wall (gg_config::vibrating_wall; docs/walls.md): no disk
   is ever behind it, also at high frequency and small amplitude; at A = 0
   it is the fixed wall bit for bit; the work it does closes the energy
   balance; a checkpoint continues bit for bit; and what cannot be
   simulated is refused by name. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "granulargas/granulargas.h"
#include "support/walls_support.h"

/* An elastic gas in a channel whose floor (y = 0) vibrates, under gravity. */
static gg_config bed_config(double A, double omega, uint64_t seed) {
    gg_config c = elastic_config(100, 0.1, seed);
    c.boundary_y = GG_BOUNDARY_WALLS;
    c.gravity_y = -1.0;
    c.vibrating_wall = GG_WALL_Y_LOW;
    c.vibration_amplitude = A;
    c.vibration_frequency = omega;
    c.vibration_phase = 0.3;
    return c;
}

/* The stress test: omega = 2000 (a period of 3e-3, against a flight time
   of about a second), A = 1e-4 (a two-hundredth of a diameter). After every
   one of 2 x 10^4 collisions and at 10 samples per wall period, no centre
   is closer than its radius to the wall, less round-off (1e-12), and
   gg_sim_validate finds every disk clear of it; the wall did work. */
static void test_no_disk_behind_a_fast_wall(void** state) {
    (void)state;
    const gg_config c = bed_config(1e-4, 2000.0, 3);
    assert_no_disk_behind_the_floor(&c, sin, "fast wall");
}

/* A = 0 (at any frequency) is the fixed wall: the same trajectory, bit for
   bit, as without a vibrating wall. */
static void test_zero_amplitude_is_the_fixed_wall(void** state) {
    (void)state;
    gg_config c = bed_config(0.0, 50.0, 9);
    gg_sim* moving = create_sim(&c);
    c.vibrating_wall = GG_WALL_NONE;
    gg_sim* fixed = create_sim(&c);
    assert_gg_ok(gg_sim_advance_collisions(moving, 20000));
    assert_gg_ok(gg_sim_advance_collisions(fixed, 20000));
    assert_true(read_stats(moving).wall_collisions > 100);
    assert_same_trajectory(moving, fixed);
    gg_sim_destroy(moving);
    gg_sim_destroy(fixed);
}

/* A vibrated bed (inelastic disks R = 0.9 and walls e_w = 0.8, no kicks,
   A omega = 0.5): the change of E_kin + m g z equals the wall's work less
   the dissipation (disks and walls) to 1e-9 of the work, and the wall's
   work is what energy_injected counts. */
static void test_energy_balance_vibrated_bed(void** state) {
    (void)state;
    assert_bed_energy_balance(bed_config(0.005, 100.0, 4));
}

/* A checkpoint of a vibrated bed continues bit for bit. */
static void test_checkpoint_round_trip(void** state) {
    (void)state;
    gg_config c = bed_config(0.005, 100.0, 5);
    c.restitution = 0.9;
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(sim, 1.3));
    gg_sim* copy = checkpoint_copy(sim);
    assert_gg_ok(gg_sim_advance_time(sim, 1.0));
    assert_gg_ok(gg_sim_advance_time(copy, 1.0));
    assert_true(read_stats(sim).energy_injected_walls > 0.0);
    assert_same_trajectory(sim, copy);
    gg_sim_destroy(sim);
    gg_sim_destroy(copy);
}

static void test_refused(void** state) {
    (void)state;
    gg_config c = bed_config(1e-3, 10.0, 1);
    c.vibrating_wall = GG_WALL_X_LOW;  /* x is periodic */
    assert_create_refused(&c, GG_ERR_INVALID_ARGUMENT, "vibrating_wall");
    c = bed_config(1e-3, 10.0, 1);
    c.vibrating_wall = 5;
    assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "vibrating_wall");
    c = bed_config(0.3, 10.0, 1);
    assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "vibration_amplitude");
    c = bed_config(-1e-3, 10.0, 1);
    assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "vibration_amplitude");
    c = bed_config(1e-3, 1e300, 1);
    assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "vibration_frequency");
    /* A omega = 1e9 is a speed the limit allows, but 1.6e11 periods per
       unit time are beyond GG_MIN_KICK_PERIOD_FRACTION of the time scale
       (fuzz_config: omega = 1.7e98 ran for ever); a standing wall may have
       any omega. */
    c = bed_config(1e-3, 1e12, 1);
    assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "vibration_frequency");
    assert_non_null(strstr(gg_last_error(), "GG_MIN_KICK_PERIOD_FRACTION"));
    c = bed_config(0.0, 1e12, 1);
    gg_sim* standing = NULL;
    assert_int_equal(gg_sim_create(&c, &standing), GG_OK);
    gg_sim_destroy(standing);
    c = bed_config(1e-3, 1e6, 1);
    assert_int_equal(gg_sim_create(&c, &standing), GG_OK);
    gg_sim_destroy(standing);
    c = bed_config(1e-3, INFINITY, 1);
    assert_create_refused(&c, GG_ERR_NOT_FINITE, "vibration_frequency");
    c = bed_config(1e-3, 10.0, 1);
    c.vibration_phase = NAN;
    assert_create_refused(&c, GG_ERR_NOT_FINITE, "vibration_phase");
    c = bed_config(1e-3, 10.0, 1);
    c.vibration_path = 2;
    assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "vibration_path");
    c.vibration_path = -1;
    assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "vibration_path");
}

/* Positions set where the wall is now are refused; just above it they are
   not. */
static void test_positions_in_the_wall_refused(void** state) {
    (void)state;
    gg_config c = bed_config(0.05, 10.0, 1);
    c.n_particles = 1;
    c.area_fraction = 0.0;
    c.diameter = 0.1;
    c.vibration_phase = 0.5 * GG_PI;  /* the wall at 2 A = 0.1 at t = 0 */
    gg_sim* sim = create_sim(&c);
    const double inside[2] = {0.5, 0.12};
    assert_int_equal(gg_sim_set_positions(sim, inside, 2), GG_ERR_OVERLAP);
    const double above[2] = {0.5, 0.151};
    assert_gg_ok(gg_sim_set_positions(sim, above, 2));
    gg_sim_destroy(sim);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_no_disk_behind_a_fast_wall),
        cmocka_unit_test(test_zero_amplitude_is_the_fixed_wall),
        cmocka_unit_test(test_energy_balance_vibrated_bed),
        cmocka_unit_test(test_checkpoint_round_trip),
        cmocka_unit_test(test_refused),
        cmocka_unit_test(test_positions_in_the_wall_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
