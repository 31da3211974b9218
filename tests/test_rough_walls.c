/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rough walls (gg_config::wall_tangential_restitution, beta_w; docs/walls.md
   "Rough walls"): beta_w is refused by name outside [-1, 1]; a single disk
   leaves each of the four walls with the velocity and spin of the rule (and
   its wall event says so, also to a host of the 88-byte record); the energy
   balance closes to round-off at rough walls, fixed and vibrating; elastic
   smooth disks spun up by perfectly rough walls reach equipartition between
   their translational and rotational temperatures; a checkpoint continues
   bit for bit, one of format 8 loads with smooth walls; and beta_w = -1 is
   the smooth wall of before, bit for bit. */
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

static gg_config box_config(int64_t n, double phi, uint64_t seed) {
    return walled_elastic_config(n, phi, seed, 1, 1);
}

static double total_energy(const gg_stats* s) {
    return s->kinetic_energy + s->rotational_energy + s->potential_energy;
}

/* injected - dissipated = the change of E_kin + E_rot + U, to tol of the
   scale (the injected energy, or the initial energy of an undriven gas). */
static void assert_balance_with_spins(const gg_stats* s, double e0, double scale, double tol) {
    const double balance = s->energy_injected - s->energy_dissipated - (total_energy(s) - e0);
    if (!(fabs(balance) <= tol * scale)) fail_msg("energy balance off by %.3e of %.3e", balance, scale);
}

/* Non-finite and out-of-range values are refused by name; -1 is the
   default, also for a caller of the shorter gg_config of before (248). */
static void test_refused_by_name(void** state) {
    (void)state;
    gg_config c = box_config(100, 0.1, 1);
    assert_true(c.wall_tangential_restitution == -1.0);
    const double not_finite[] = {NAN, INFINITY, -INFINITY};
    for (int k = 0; k < 3; ++k) {
        c.wall_tangential_restitution = not_finite[k];
        assert_create_refused(&c, GG_ERR_NOT_FINITE, "wall_tangential_restitution");
    }
    const double outside[] = {-1.0000000000000002, 1.0000000000000002, 2.0, -7.5};
    for (int k = 0; k < 4; ++k) {
        c.wall_tangential_restitution = outside[k];
        assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "wall_tangential_restitution");
    }
    const double inside[] = {-1.0, -0.3, 0.0, 1.0};
    for (int k = 0; k < 4; ++k) {
        c.wall_tangential_restitution = inside[k];
        gg_sim* sim = create_sim(&c);
        gg_config back;
        back.struct_size = sizeof back;
        assert_gg_ok(gg_sim_get_config(sim, &back));
        assert_true(back.wall_tangential_restitution == inside[k]);
        gg_sim_destroy(sim);
    }
    /* 248 bytes, the bytes after them not the library's to read. */
    gg_config old;
    memset(&old, 0xff, sizeof old);
    assert_gg_ok(gg_config_default(&old, 248));
    assert_int_equal(old.struct_size, 248);
    old.boundary_y = GG_BOUNDARY_WALLS;
    gg_sim* sim = create_sim(&old);
    gg_config back;
    back.struct_size = sizeof back;
    assert_gg_ok(gg_sim_get_config(sim, &back));
    assert_true(back.wall_tangential_restitution == -1.0);
    gg_sim_destroy(sim);
}

/* Every wall event, as registered with the full record and with 0.4's 88 bytes. */
typedef struct {
    gg_wall_event full[8];
    unsigned char short_records[8][88];
    int64_t full_count, short_count;
} WallLog;

static int32_t log_full(void* user, const gg_sim* sim, const gg_wall_event* ev, int64_t n) {
    (void)sim;
    WallLog* log = user;
    for (int64_t k = 0; k < n && log->full_count < 8; ++k) log->full[log->full_count++] = ev[k];
    return GG_CONTINUE;
}

static int32_t log_short(void* user, const gg_sim* sim, const gg_wall_event* ev, int64_t n) {
    (void)sim;
    WallLog* log = user;
    const unsigned char* bytes = (const unsigned char*)ev;
    for (int64_t k = 0; k < n && log->short_count < 8; ++k)
        memcpy(log->short_records[log->short_count++], bytes + 88 * k, 88);
    return GG_CONTINUE;
}

/* One disk (diameter a = 0.05 radius, m = 2, q = 0.4, spin 3) meets each of
   the four walls of the unit box at normal speed 0.5 and tangential speed
   0.25, e_w = 0.7, beta_w = 0.3. With n the unit vector from the disk to the
   wall and t = (-n_y, n_x), the contact point moves at g = v_t + a w; the
   wall's tangential impulse J = (1 + beta_w) g m q / (1 + q) leaves
     v_n' = -e_w v_n,  v_t' = v_t - J / m,  w' = w - J / (q m a),
   (g' = -beta_w g, and the angular momentum about the contact point,
   q m a^2 w - m a v_t, kept: both checked too), losing
   m (1 - e_w^2) v_n^2 / 2 + (m q / (1 + q)) (1 - beta_w^2) g^2 / 2. To 1e-14
   of the values (a few operations each). The wall event reports the same,
   and a host registered with 88 bytes gets the first 88 of each record. */
static void test_single_disk_at_each_wall(void** state) {
    (void)state;
    const double a = 0.05, m = 2.0, q = 0.4, e_w = 0.7, beta = 0.3, w0 = 3.0;
    const double n_of[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};  /* GG_WALL_X_LOW .. GG_WALL_Y_HIGH */
    for (int wall = 0; wall < 4; ++wall) {
        gg_config c = box_config(1, 0.0, 3);
        c.mass = m;
        c.inertia = q;
        c.wall_restitution = e_w;
        c.wall_tangential_restitution = beta;
        const double* n = n_of[wall];
        const double t[2] = {-n[1], n[0]};
        const double vn = 0.5, vt = 0.25;
        const double r0[2] = {0.5, 0.5}, v0[2] = {vn * n[0] + vt * t[0], vn * n[1] + vt * t[1]};
        gg_sim* sim = lone_disk(c, 2.0 * a, r0, v0);
        assert_gg_ok(gg_sim_set_angular_velocities(sim, &w0, 1));
        WallLog log;
        memset(&log, 0, sizeof log);
        gg_observer_def def;
        assert_gg_ok(gg_observer_def_default(&def, sizeof def));
        def.user_data = &log;
        def.batch_size = 1;
        gg_observer_id id;
        assert_gg_ok(gg_sim_observe_wall_collisions(sim, &def, sizeof(gg_wall_event), log_full, &id));
        assert_gg_ok(gg_sim_observe_wall_collisions(sim, &def, 88, log_short, &id));
        const gg_stats s0 = read_stats(sim);
        assert_gg_ok(gg_sim_advance_until(sim, 1.0));  /* the contact at 0.9, no other */
        double v[2], w;
        assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, v, 2));
        assert_gg_ok(gg_sim_get_angular_velocities(sim, &w, 1));
        const gg_stats s = read_stats(sim);
        assert_int_equal(s.wall_collisions, 1);

        const double g = vt + a * w0;
        const double J = (1.0 + beta) * g * m * q / (1.0 + q);
        const double vt_after = vt - J / m, w_after = w0 - J / (q * m * a);
        const double vn_after = -e_w * vn;
        const double lost = 0.5 * m * (1.0 - e_w * e_w) * vn * vn + 0.5 * (m * q / (1.0 + q)) * (1.0 - beta * beta) * g * g;
        const double got_vn = v[0] * n[0] + v[1] * n[1], got_vt = v[0] * t[0] + v[1] * t[1];
        print_message("wall %d: v_t %.17g -> %.17g, w %.17g -> %.17g, lost %.17g\n", wall + 1, vt, got_vt, w0, w, lost);
        assert_true(fabs(got_vn - vn_after) <= 1e-14);
        assert_true(fabs(got_vt - vt_after) <= 1e-14);
        assert_true(fabs(w - w_after) <= 1e-14 * fabs(w0));
        assert_true(fabs((got_vt + a * w) + beta * g) <= 1e-14);
        assert_true(fabs((q * a * w - got_vt) - (q * a * w0 - vt)) <= 1e-14);
        assert_rel_close(s.energy_dissipated_walls, lost, 1e-14);
        assert_rel_close(total_energy(&s0) - total_energy(&s), lost, 1e-13);

        assert_int_equal(log.full_count, 1);
        assert_int_equal(log.short_count, 1);
        const gg_wall_event* ev = &log.full[0];
        assert_int_equal(ev->wall, wall + 1);
        assert_true(ev->tangential_velocity_before == vt && ev->spin_before == w0);
        assert_true(ev->tangential_velocity_after == got_vt && ev->spin_after == w);
        assert_true(ev->tangential_restitution == beta);
        assert_true(ev->energy_dissipated == s.energy_dissipated_walls);
        assert_memory_equal(log.short_records[0], ev, 88);
        gg_sim_destroy(sim);
    }
}

/* A driven gas of rough inelastic disks (e = 0.9, beta = 0.2) in a closed
   box of inelastic rough walls (e_w = 0.8, beta_w = 0.5): the kicks' energy
   is what disks and walls dissipated plus the change of E_kin + E_rot, to
   1e-9 of the injected energy (compensated sums; the energies summed afresh
   at each read). The walls' share is checked to be a part that matters. */
static void test_energy_balance_driven(void** state) {
    (void)state;
    gg_config c = walled_driven_config(300, 1, 0.8);
    c.restitution = 0.9;
    c.tangential_restitution = 0.2;
    c.wall_tangential_restitution = 0.5;
    gg_sim* sim = create_sim(&c);
    const gg_stats s0 = read_stats(sim);
    assert_gg_ok(gg_sim_advance_time(sim, 10.0));
    const gg_stats s = read_stats(sim);
    assert_true(s.wall_collisions > 100 && s.energy_dissipated_walls > 1e-3 * s.energy_dissipated);
    assert_balance_with_spins(&s, total_energy(&s0), s.energy_injected, 1e-9);
    gg_sim_destroy(sim);
}

/* Smooth inelastic disks under gravity in a closed box whose floor
   vibrates, the walls rough (beta_w = 0.5): the floor's work is what disks
   and walls dissipated plus the change of E_kin + E_rot + U, to 1e-9 of
   the work; the spins take a share of the energy only the walls can give. */
static void test_energy_balance_vibrating(void** state) {
    (void)state;
    gg_config c = box_config(100, 0.1, 4);
    c.restitution = 0.9;
    c.wall_restitution = 0.8;
    c.wall_elastic_speed = 0.05;
    c.gravity_y = -1.0;
    c.vibrating_wall = GG_WALL_Y_LOW;
    c.vibration_amplitude = 0.005;
    c.vibration_frequency = 100.0;
    c.wall_tangential_restitution = 0.5;
    gg_sim* sim = create_sim(&c);
    const double zero[100] = {0};
    assert_gg_ok(gg_sim_set_angular_velocities(sim, zero, 100));
    const gg_stats s0 = read_stats(sim);
    assert_gg_ok(gg_sim_advance_time(sim, 10.0));
    const gg_stats s = read_stats(sim);
    assert_true(s.wall_collisions > 500 && s.energy_injected_walls > 0.0);
    assert_true(s.rotational_energy > 0.01 * s.kinetic_energy);
    assert_balance_with_spins(&s, total_energy(&s0), s.energy_injected, 1e-9);
    gg_sim_destroy(sim);
}

/* Equipartition. Elastic smooth disks (e = 1, beta = -1) in a closed box of
   elastic, perfectly rough walls (e_w = 1, beta_w = +1), spins set to 0:
   only the walls turn translational energy into rotational and back, and
   they conserve energy (checked, 1e-12). Equilibrium gives each degree of
   freedom kT / 2: T_rot = <I w^2> over T_tr = <m v^2> / 2 is 1. Measured
   after 2 x 10^4 collisions (about 25 wall contacts a disk), as the mean
   of 200 samples evenly in time, about 10^3 collisions apart, for 4 seeds; the mean ratio must be
   within 4 standard errors of the seeds' scatter of 1 and within 0.03 (the
   wall does the work: with beta_w = -1 the ratio stays 0).
   GG_TEST_QUICK (support/quick.h): 2 seeds of 20 samples after 2000
   collisions, energy conservation still checked; the ratio (statistics)
   is printed, not compared. */
static void test_equipartition_at_rough_walls(void** state) {
    (void)state;
    enum { N = 200, SEEDS = 4, SAMPLES = 200, BURN_IN = 20000 };
    const int quick = gg_test_quick(), seeds = quick ? 2 : SEEDS, samples = quick ? SAMPLES / 10 : SAMPLES;
    const int64_t burn_in = quick ? BURN_IN / 10 : BURN_IN;
    double ratio[SEEDS] = {0.0}, mean = 0.0;
    for (int seed = 0; seed < seeds; ++seed) {
        gg_config c = box_config(N, 0.05, 100 + (uint64_t)seed);
        c.wall_tangential_restitution = 1.0;
        gg_sim* sim = create_sim(&c);
        double zero[N] = {0};
        assert_gg_ok(gg_sim_set_angular_velocities(sim, zero, N));
        const double e0 = read_stats(sim).kinetic_energy;
        assert_gg_ok(gg_sim_advance_collisions(sim, burn_in));
        /* Samples evenly in time: at collisions, whose rate grows with the
           translational energy, they would weigh it up (by about 1 / N). */
        const double dt = read_stats(sim).time * 1000.0 / (double)burn_in;
        double rot = 0.0, tr = 0.0;
        for (int k = 0; k < samples; ++k) {
            assert_gg_ok(gg_sim_advance_time(sim, dt));
            const gg_stats s = read_stats(sim);
            rot += s.rotational_energy;
            tr += s.kinetic_energy;
        }
        const gg_stats s = read_stats(sim);
        assert_rel_close(s.kinetic_energy + s.rotational_energy, e0, 1e-12);
        assert_true(s.energy_dissipated == 0.0);
        ratio[seed] = (2.0 * rot / N) / (tr / N);
        mean += ratio[seed] / seeds;
        gg_sim_destroy(sim);
    }
    double var = 0.0;
    for (int seed = 0; seed < seeds; ++seed) var += (ratio[seed] - mean) * (ratio[seed] - mean) / (seeds - 1);
    const double se = sqrt(var / seeds);
    print_message("T_rot / T_tr = %.4f +- %.4f (seeds %.4f %.4f %.4f %.4f)\n", mean, se, ratio[0], ratio[1], ratio[2],
                  ratio[3]);
    if (quick) return;
    assert_true(fabs(mean - 1.0) <= 4.0 * se + 1e-3);
    assert_true(fabs(mean - 1.0) <= 0.03);
}

/* A checkpoint of a driven scene between rough walls carries beta_w (format
   9) and continues bit for bit. */
static void test_checkpoint_continues(void** state) {
    (void)state;
    gg_config c = walled_driven_config(200, 1, 0.8);
    c.wall_tangential_restitution = 0.25;
    gg_sim *sim, *copy;
    gg_config back;
    walled_checkpoint_continues(&c, &sim, &copy, &back);
    assert_true(back.wall_tangential_restitution == 0.25);
    double w[2][200];
    assert_gg_ok(gg_sim_get_angular_velocities(sim, w[0], 200));
    assert_gg_ok(gg_sim_get_angular_velocities(copy, w[1], 200));
    assert_memory_equal(w[0], w[1], sizeof w[0]);
    gg_sim_destroy(sim);
    gg_sim_destroy(copy);
}

static uint64_t fnv1a(const void* p, size_t n, uint64_t h) {
    const unsigned char* b = (const unsigned char*)p;
    for (size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 0x100000001b3ULL;
    return h;
}

/* The smooth walls of before, bit for bit: a bed of rough disks (e = 0.9,
   beta = 0.2, two species) in a closed box under gravity whose floor
   vibrates, walls inelastic (e_w = 0.8) and smooth by default, run to
   t = 3; the FNV-1a 64 of its positions, velocities and spins and its
   counters are those main printed at 9ad607e, before rough walls (this
   function, built against that library). */
static void test_smooth_walls_as_before(void** state) {
    (void)state;
    gg_config c = box_config(200, 0.2, 8);
    c.restitution = 0.9;
    c.tangential_restitution = 0.2;
    c.wall_restitution = 0.8;
    c.wall_elastic_speed = 0.01;
    c.gravity_y = -0.5;
    c.vibrating_wall = GG_WALL_Y_LOW;
    c.vibration_amplitude = 0.004;
    c.vibration_frequency = 60.0;
    const int64_t counts[2] = {120, 80};
    const double d[2] = {1.0, 1.3}, m[2] = {1.0, 2.0};
    gg_mixture mix = binary_mixture(counts, d, m);
    gg_sim* sim = create_mixture(&c, &mix);
    assert_gg_ok(gg_sim_advance_time(sim, 3.0));
    double a[400];
    uint64_t h = 0xcbf29ce484222325ULL;
    assert_gg_ok(gg_sim_get_positions(sim, a, 400));
    h = fnv1a(a, sizeof a, h);
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, a, 400));
    h = fnv1a(a, sizeof a, h);
    assert_gg_ok(gg_sim_get_angular_velocities(sim, a, 200));
    h = fnv1a(a, 200 * sizeof a[0], h);
    const gg_stats s = read_stats(sim);
    print_message("collisions %lld, wall collisions %lld, state %016llx\n", (long long)s.collisions,
                  (long long)s.wall_collisions, (unsigned long long)h);
    assert_int_equal(s.collisions, 9436);
    assert_int_equal(s.wall_collisions, 1087);
    assert_true(h == 0xd934c7c86d6f3d0dULL);
    gg_sim_destroy(sim);
}

/* A checkpoint of format 8, the last before rough walls, written by the
   library of 9ad607e (tests/data/make_checkpoint_format_8.c, which printed
   the numbers): a bed of rough disks between smooth walls loads with
   beta_w = -1, is saved again in format 10, and continues from t = 1 to 2
   as its writer did, bit for bit (spins included). */
static void test_reads_format_8(void** state) {
    (void)state;
    gg_sim* sim = NULL;
    assert_gg_ok(gg_sim_create_from_file(GG_TEST_DATA_DIR "/checkpoint_format_8_rough_bed.ggckpt", &sim));
    gg_config c;
    c.struct_size = sizeof c;
    assert_gg_ok(gg_sim_get_config(sim, &c));
    assert_true(c.wall_tangential_restitution == -1.0 && c.boundary_y == GG_BOUNDARY_WALLS);
    gg_sim* copy = checkpoint_copy(sim);  /* format 10 */
    assert_gg_ok(gg_sim_advance_until(sim, 2.0));
    assert_gg_ok(gg_sim_advance_until(copy, 2.0));
    assert_same_trajectory(sim, copy);
    double a[300];
    uint64_t h = 0xcbf29ce484222325ULL;
    assert_gg_ok(gg_sim_get_positions(sim, a, 300));
    h = fnv1a(a, sizeof a, h);
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, a, 300));
    h = fnv1a(a, sizeof a, h);
    assert_gg_ok(gg_sim_get_angular_velocities(sim, a, 150));
    h = fnv1a(a, 150 * sizeof a[0], h);
    const gg_stats s = read_stats(sim);
    assert_int_equal(s.collisions, 2238);
    assert_int_equal(s.wall_collisions, 417);
    assert_true(h == 0x9a56e42eda35861aULL);
    gg_sim_destroy(sim);
    gg_sim_destroy(copy);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_refused_by_name),
        cmocka_unit_test(test_single_disk_at_each_wall),
        cmocka_unit_test(test_energy_balance_driven),
        cmocka_unit_test(test_energy_balance_vibrating),
        cmocka_unit_test(test_equipartition_at_rough_walls),
        cmocka_unit_test(test_checkpoint_continues),
        cmocka_unit_test(test_smooth_walls_as_before),
        cmocka_unit_test(test_reads_format_8),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
