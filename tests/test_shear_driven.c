/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Drives on a Lees-Edwards box and the thermostat (docs/shear.md,
   "Driven"): kicks on a sheared box keep the gas at rest in the frame of
   the imposed flow (the mean peculiar velocity removed, not the lab mean),
   close the energy balance and miss no pair; GG_DRIVE_THERMOSTAT sets the
   peculiar temperature to init_kT at every t = k T, sheared or not, its
   energy in energy_injected; both continue from a checkpoint bit for bit;
   gg_sim_set_positions refuses a pair that overlaps only through the
   sliding image. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "granulargas/granulargas.h"
#include "support/test_support.h"

/* N disks at phi in the unit box, restitution R, sheared at gamma, driven
   by `drive` of period T (kicks of amplitude 0.3, uniform). */
static gg_config driven_sheared(int64_t n, double phi, double R, double gamma, int32_t drive, uint64_t seed) {
    gg_config c = elastic_config(n, phi, seed);
    c.restitution = R;
    c.shear_rate = gamma;
    c.drive = drive;
    c.kick_period = 0.05;
    c.kick_amplitude = 0.3;
    c.init_kT = 0.5;
    return c;
}

/* The mean peculiar velocity, sum (v - u(y)) / N with u_x = gamma (y - 1/2)
   (unit box, unit masses), and the peculiar temperature. */
static void peculiar(const gg_sim* sim, double gamma, double mean[2], double* temperature) {
    const gg_stats s = read_stats(sim);
    const size_t n = 2 * (size_t)s.n_particles;
    double* r = malloc(sizeof(double) * n);
    double* v = malloc(sizeof(double) * n);
    assert_gg_ok(gg_sim_get_positions(sim, r, (int64_t)n));
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, v, (int64_t)n));
    double m[2] = {0.0, 0.0}, t = 0.0;
    for (size_t i = 0; i < n / 2; ++i) {
        v[2 * i] -= gamma * (r[2 * i + 1] - 0.5);
        m[0] += v[2 * i], m[1] += v[2 * i + 1];
    }
    m[0] /= (double)(n / 2), m[1] /= (double)(n / 2);
    for (size_t i = 0; i < n / 2; ++i)
        t += 0.5 * ((v[2 * i] - m[0]) * (v[2 * i] - m[0]) + (v[2 * i + 1] - m[1]) * (v[2 * i + 1] - m[1]));
    mean[0] = m[0], mean[1] = m[1];
    *temperature = t / (double)(n / 2);
    free(r);
    free(v);
}

static void test_refusals(void** state) {
    (void)state;
    gg_config c = driven_sheared(100, 0.1, 1.0, 0.0, GG_DRIVE_THERMOSTAT, 1);
    c.init_kT = 0.0;
    assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "init_kT");
    c.shear_rate = 1.0;
    assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "init_kT");
    c.init_kT = -1.0;
    assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "init_kT");
    c.drive = 4;
    c.init_kT = 0.5;
    assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "drive");
    /* A drive on a sheared box is a scene now, of both kinds of kicks. */
    for (int32_t d = GG_DRIVE_PERIODIC; d <= GG_DRIVE_THERMOSTAT; ++d) {
        c = driven_sheared(100, 0.1, 0.9, 1.0, d, 1);
        gg_sim* sim = create_sim(&c);
        assert_gg_ok(gg_sim_advance_time(sim, 0.3));
        gg_config back;
        back.struct_size = sizeof back;
        assert_gg_ok(gg_sim_get_config(sim, &back));
        assert_int_equal(back.drive, d);
        assert_true(back.shear_rate == 1.0);
        gg_sim_destroy(sim);
    }
}

/* N = 500, phi = 0.25, R = 0.8, gamma_dot = 2, kicks every 0.05 (about a
   collision per disk between kicks), 400 kicks: right after every kick the
   mean peculiar velocity is 0 to round-off (the lab mean after a kick is
   gamma_dot (<y> - 1/2), about 0.026 here: removing it instead would fail
   by 10^10), no two disks overlap after each of the first 100, and the
   energy balance with the kicks' and the boundary's work closes to 1e-11 of
   the energy turned over. */
static void test_kicks_keep_the_flow(void** state) {
    (void)state;
    const double gamma = 2.0;
    const gg_config c = driven_sheared(500, 0.25, 0.8, gamma, GG_DRIVE_PERIODIC, 41);
    gg_sim* sim = create_sim(&c);
    const double e0 = read_stats(sim).kinetic_energy;
    double worst_mean = 0.0, worst_overlap = 0.0;
    for (int k = 1; k <= 400; ++k) {
        assert_gg_ok(gg_sim_advance_until(sim, k * c.kick_period));
        assert_int_equal(read_stats(sim).kicks, k);
        double mean[2], t;
        peculiar(sim, gamma, mean, &t);
        worst_mean = fmax(worst_mean, fmax(fabs(mean[0]), fabs(mean[1])));
        if (k <= 100) {
            double overlap = 0.0;
            assert_gg_ok(gg_sim_validate(sim, &overlap));
            worst_overlap = fmax(worst_overlap, overlap);
        }
    }
    const gg_stats s = read_stats(sim);
    print_message("collisions %lld, injected %.4f (shear %.4f), dissipated %.4f, worst peculiar mean %.3e\n",
                  (long long)s.collisions, s.energy_injected, s.energy_injected_shear, s.energy_dissipated,
                  worst_mean);
    assert_true(s.collisions > 50000);
    if (!(worst_mean < 1e-12)) fail_msg("mean peculiar velocity %.3e after a kick", worst_mean);
    if (!(worst_overlap < 1e-9)) fail_msg("disks overlapped by %.3e", worst_overlap);
    assert_true(s.energy_injected_shear > 0.1 * e0 && s.energy_injected - s.energy_injected_shear > 0.1 * e0);
    const double balance = s.energy_injected - s.energy_dissipated - (s.kinetic_energy - e0);
    const double turnover = fabs(s.energy_injected) + s.energy_dissipated + e0;
    if (!(fabs(balance) <= 1e-11 * turnover)) fail_msg("balance off by %.3e of %.3e", balance, turnover);
    gg_sim_destroy(sim);
}

/* The thermostat (kT = 0.5, every 0.05) on N = 400, phi = 0.2: sheared
   (gamma_dot = 3, elastic: the boundary heats) and unsheared (R = 0.7: the
   collisions cool) for 200 periods: at every t = k T the peculiar
   temperature is kT to 1e-12; the thermostat's energy (either sign) closes
   the balance to 1e-11 of the turnover; and a checkpoint continues bit for
   bit. */
static void thermostat(double gamma, double R, uint64_t seed) {
    gg_config c = driven_sheared(400, 0.2, R, gamma, GG_DRIVE_THERMOSTAT, seed);
    gg_sim* sim = create_sim(&c);
    const double e0 = read_stats(sim).kinetic_energy;
    double worst = 0.0;
    for (int k = 1; k <= 200; ++k) {
        assert_gg_ok(gg_sim_advance_until(sim, k * c.kick_period));
        double mean[2], t;
        peculiar(sim, gamma, mean, &t);
        if (gamma > 0.0) {
            gg_shear_stress p;
            assert_gg_ok(gg_shear_stress_init(&p, sizeof p));
            assert_gg_ok(gg_sim_get_shear_stress(sim, &p));
            t = p.temperature;
        } else {
            t = read_stats(sim).kinetic_energy_com / 400.0;
        }
        worst = fmax(worst, fabs(t / c.init_kT - 1.0));
    }
    const gg_stats s = read_stats(sim);
    const double thermostat_work = s.energy_injected - s.energy_injected_shear;
    print_message("gamma %g R %g: thermostat %.4f, shear %.4f, dissipated %.4f, worst |T / kT - 1| %.2e\n", gamma, R,
                  thermostat_work, s.energy_injected_shear, s.energy_dissipated, worst);
    if (!(worst < 1e-12)) fail_msg("temperature off kT by %.3e after a rescaling", worst);
    /* Sheared elastic: the thermostat takes the viscous heating out;
       unsheared inelastic: it puts the dissipation back. */
    assert_true(gamma > 0.0 ? thermostat_work < -0.1 * e0 : thermostat_work > 0.1 * e0);
    const double balance = s.energy_injected - s.energy_dissipated - (s.kinetic_energy - e0);
    const double turnover = fabs(thermostat_work) + fabs(s.energy_injected_shear) + s.energy_dissipated + e0;
    if (!(fabs(balance) <= 1e-11 * turnover)) fail_msg("balance off by %.3e of %.3e", balance, turnover);
    gg_sim* copy = checkpoint_copy(sim);
    assert_gg_ok(gg_sim_advance_time(sim, 10.37));
    assert_gg_ok(gg_sim_advance_time(copy, 10.37));
    assert_same_trajectory(sim, copy);
    const gg_stats x = read_stats(sim), y = read_stats(copy);
    assert_true(x.energy_injected == y.energy_injected && x.kicks == y.kicks);
    gg_config back;
    back.struct_size = sizeof back;
    assert_gg_ok(gg_sim_get_config(copy, &back));
    assert_int_equal(back.drive, GG_DRIVE_THERMOSTAT);
    assert_true(back.init_kT == c.init_kT);
    gg_sim_destroy(copy);
    gg_sim_destroy(sim);
}

static void test_thermostat(void** state) {
    (void)state;
    thermostat(3.0, 1.0, 51);
    thermostat(0.0, 0.7, 52);
}

/* Kicks on a sheared box continue from a checkpoint bit for bit. */
static void test_kicks_checkpoint(void** state) {
    (void)state;
    const gg_config c = driven_sheared(300, 0.2, 0.9, 1.5, GG_DRIVE_POISSON, 61);
    gg_sim* a = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(a, 1.37));
    gg_sim* b = checkpoint_copy(a);
    assert_gg_ok(gg_sim_advance_time(a, 3.0));
    assert_gg_ok(gg_sim_advance_time(b, 3.0));
    assert_same_trajectory(a, b);
    assert_true(read_stats(a).kicks > 40);
    gg_sim_destroy(a);
    gg_sim_destroy(b);
}

/* Two disks (sigma = 1, L = 10) at t0 = 5.4 with gamma_dot = 0.05: the
   image above is shifted by delta = 2.7. A at (xa, 9.8) and B at
   (xa + 0.3 - 2.7, 0.2) mod L overlap only through B's shifted image
   (0.5 apart): refused, GG_ERR_OVERLAP. B at (xa, 0.2) instead is 0.4
   from A in the periodic box but 2.7 through the sliding boundary:
   accepted. xa = 5 and 0.2 (the image across x = 0 too). */
static void test_set_positions_sees_the_images(void** state) {
    (void)state;
    gg_config c = elastic_config(2, 0.0, 71);
    c.area_fraction = 0.0;
    c.diameter = 1.0;
    c.box_length = 10.0;
    c.shear_rate = 0.05;
    c.init_velocities = GG_INIT_AT_REST;
    const double xs[2] = {5.0, 0.2};
    for (int k = 0; k < 2; ++k) {
        gg_sim* sim = create_sim(&c);
        assert_gg_ok(gg_sim_advance_time(sim, 5.4));
        const double xa = xs[k];
        const double xb = fmod(xa + 0.3 - 2.7 + 10.0, 10.0);
        const double through_image[4] = {xa, 9.8, xb, 0.2};
        assert_int_equal(gg_sim_set_positions(sim, through_image, 4), GG_ERR_OVERLAP);
        const double swapped[4] = {xb, 0.2, xa, 9.8};
        assert_int_equal(gg_sim_set_positions(sim, swapped, 4), GG_ERR_OVERLAP);
        const double periodic_only[4] = {xa, 9.8, xa, 0.2};
        assert_gg_ok(gg_sim_set_positions(sim, periodic_only, 4));
        double overlap = 1.0;
        assert_gg_ok(gg_sim_validate(sim, &overlap));
        assert_true(overlap == 0.0);
        gg_sim_destroy(sim);
    }
    /* Unsheared, the same pair is the periodic box's overlap. */
    c.shear_rate = 0.0;
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(sim, 5.4));
    const double periodic_only[4] = {5.0, 9.8, 5.0, 0.2};
    assert_int_equal(gg_sim_set_positions(sim, periodic_only, 4), GG_ERR_OVERLAP);
    gg_sim_destroy(sim);
}

/* Many disks (N = 2000, phi = 0.25): a sheared gas's own positions
   are accepted at its offset (a wrong sign of the shift would find false
   overlaps across the boundary), and one disk moved onto another's image,
   clear of every disk within the box, is refused. */
static void test_set_positions_dense(void** state) {
    (void)state;
    gg_config c = driven_sheared(2000, 0.25, 0.9, 1.3, GG_DRIVE_NONE, 81);
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(sim, 0.37));
    double r[4000];
    assert_gg_ok(gg_sim_get_positions(sim, r, 4000));
    assert_gg_ok(gg_sim_set_positions(sim, r, 4000));
    gg_shear_stress p;
    assert_gg_ok(gg_shear_stress_init(&p, sizeof p));
    assert_gg_ok(gg_sim_get_shear_stress(sim, &p));
    /* A disk of the bottom row, and the first other disk whose move to a
       quarter diameter below its image above (shifted by the offset)
       leaves it clear of every disk within the box (x periodic, y not). */
    const double sigma = sim_diameter(sim);
    int placed = -1;
    for (int b = 0; b < 2000 && placed < 0; ++b) {
        if (r[2 * b + 1] > sigma) continue;
        double x = fmod(r[2 * b] + p.offset, 1.0);
        if (x < 0.0) x += 1.0;
        const double y = 1.0 + r[2 * b + 1] - 0.75 * sigma;
        const int k = b == 0 ? 1 : 0;
        int clear = y < 1.0;
        for (int j = 0; j < 2000 && clear; ++j) {
            if (j == k) continue;
            double dx = r[2 * j] - x;
            dx -= nearbyint(dx);
            const double dy = r[2 * j + 1] - y;
            clear = dx * dx + dy * dy >= sigma * sigma;
        }
        if (clear) {
            r[2 * k] = x;
            r[2 * k + 1] = y;
            placed = k;
        }
    }
    assert_true(placed >= 0);
    assert_int_equal(gg_sim_set_positions(sim, r, 4000), GG_ERR_OVERLAP);
    gg_sim_destroy(sim);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_kicks_keep_the_flow),
        cmocka_unit_test(test_thermostat),
        cmocka_unit_test(test_kicks_checkpoint),
        cmocka_unit_test(test_set_positions_sees_the_images),
        cmocka_unit_test(test_set_positions_dense),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
