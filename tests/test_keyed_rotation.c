/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Keyed rotation draws (gg_config::rotation_draws = GG_ROTATION_DRAWS_KEYED):
   the default and a 0.1.0-size configuration keep the stream, and so does a
   format-9 checkpoint; a keyed run is reproducible, the same cut into calls
   and through a checkpoint; its angles are uniform on (-theta_max,
   theta_max), resampling still accepts only separating angles, and the
   paper's Fig. 1 gas has the same steady energy as with the stream. (That
   the draw is keyed by ids, time and velocities, not by slots or the order
   of events: tests/internal/test_keyed_draws.cpp.) */
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <string.h>

#include "support/snapshot.h"


/* The paper's system at small R, where inward rotations are common. */
static gg_config keyed_scene(int32_t policy, uint64_t seed) {
    gg_config c = test_config();
    c.n_particles = 256;
    c.restitution = 0.1;
    c.rotation_policy = policy;
    c.rotation_draws = GG_ROTATION_DRAWS_KEYED;
    c.seed = seed;
    return c;
}

static void test_default_is_the_stream(void** state) {
    (void)state;
    gg_config c = test_config();
    assert_int_equal(c.rotation_draws, GG_ROTATION_DRAWS_STREAM);
    /* A caller of the 0.1.0 layout (128 bytes): the rest are the defaults. */
    gg_config small;
    memset(&small, 0, sizeof small);
    assert_gg_ok(gg_config_default(&small, 128));
    gg_sim* old = NULL;
    assert_gg_ok(gg_sim_create(&small, &old));
    gg_config back = test_config();
    back.rotation_draws = -7;
    assert_gg_ok(gg_sim_get_config(old, &back));
    assert_int_equal(back.rotation_draws, GG_ROTATION_DRAWS_STREAM);
    /* ... and runs the default's trajectory. */
    gg_sim* now = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(old, 0.5));
    assert_gg_ok(gg_sim_advance_time(now, 0.5));
    assert_same_trajectory(old, now);
    /* Keyed is another trajectory of the same seed. */
    c.rotation_draws = GG_ROTATION_DRAWS_KEYED;
    gg_sim* keyed = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(keyed, 0.5));
    assert_gg_ok(gg_sim_get_config(keyed, &back));
    assert_int_equal(back.rotation_draws, GG_ROTATION_DRAWS_KEYED);
    const gg_stats a = read_stats(now), b = read_stats(keyed);
    assert_true(a.collisions != b.collisions || a.kinetic_energy != b.kinetic_energy);
    assert_gg_ok(gg_sim_destroy(old));
    assert_gg_ok(gg_sim_destroy(now));
    assert_gg_ok(gg_sim_destroy(keyed));
}

static uint64_t fnv1a(const void* p, size_t n, uint64_t h) {
    const unsigned char* b = (const unsigned char*)p;
    for (size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 0x100000001b3ULL;
    return h;
}

/* A checkpoint of format 9, the last before rotation_draws, written by the
   library of bd1e03e (tests/data/make_checkpoint_format_9.c, which printed
   the numbers): the paper's gas at R = 0.1 loads with the stream's draws,
   is saved again in format 10, and continues from t = 1 to 2 as its writer
   did, bit for bit. */
static void test_reads_format_9(void** state) {
    (void)state;
    gg_sim* sim = NULL;
    assert_gg_ok(gg_sim_create_from_file(GG_TEST_DATA_DIR "/checkpoint_format_9_rotating.ggckpt", &sim));
    gg_config c = test_config();
    c.rotation_draws = -1;
    assert_gg_ok(gg_sim_get_config(sim, &c));
    assert_int_equal(c.rotation_draws, GG_ROTATION_DRAWS_STREAM);
    gg_sim* copy = checkpoint_copy(sim); /* format 10 */
    assert_gg_ok(gg_sim_advance_until(sim, 2.0));
    assert_gg_ok(gg_sim_advance_until(copy, 2.0));
    assert_same_trajectory(sim, copy);
    double a[512];
    uint64_t h = 0xcbf29ce484222325ULL;
    assert_gg_ok(gg_sim_get_positions(sim, a, 512));
    h = fnv1a(a, sizeof a, h);
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, a, 512));
    h = fnv1a(a, sizeof a, h);
    const gg_stats s = read_stats(sim);
    assert_int_equal(s.collisions, 644);
    assert_int_equal(s.kicks, 1000);
    assert_true(h == 0x18a534ecbdc9d037ULL);
    gg_sim_destroy(sim);
    gg_sim_destroy(copy);
}

static void test_refused(void** state) {
    (void)state;
    gg_config c = test_config();
    const int32_t bad[] = {2, -1, INT32_MAX, INT32_MIN};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
        c.rotation_draws = bad[k];
        assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "rotation_draws");
    }
}

/* Same seed, same keyed run; cut into calls, through a checkpoint half way,
   the run made in one go; and a live change of the collision model keeps
   the keyed draws. Every policy, the smooth and the general (rough) rule. */
static void check_cut_and_checkpoint(const gg_config* c) {
    gg_sim* whole = create_sim(c);
    gg_sim* twin = create_sim(c);
    gg_sim* cut = create_sim(c);
    assert_gg_ok(gg_sim_advance_time(whole, 3.0));
    assert_gg_ok(gg_sim_advance_time(twin, 3.0));
    assert_same_trajectory(whole, twin);
    assert_gg_ok(gg_sim_advance_time(cut, 0.7));
    assert_gg_ok(gg_sim_advance_events(cut, 1234));
    gg_sim* resumed = checkpoint_copy(cut);
    gg_config back = test_config();
    assert_gg_ok(gg_sim_get_config(resumed, &back));
    assert_int_equal(back.rotation_draws, GG_ROTATION_DRAWS_KEYED);
    assert_gg_ok(gg_sim_advance_until(resumed, 3.0));
    assert_gg_ok(gg_sim_advance_until(cut, 3.0));
    assert_same_trajectory(whole, resumed);
    assert_same_trajectory(whole, cut);
    gg_collision_model m;
    assert_gg_ok(gg_collision_model_default(&m, sizeof m));
    assert_gg_ok(gg_sim_get_collision_model(whole, &m));
    m.rotation_max = 0.2;
    assert_gg_ok(gg_sim_set_collision_model(whole, &m));
    assert_gg_ok(gg_sim_get_config(whole, &back));
    assert_int_equal(back.rotation_draws, GG_ROTATION_DRAWS_KEYED);
    assert_gg_ok(gg_sim_destroy(whole));
    assert_gg_ok(gg_sim_destroy(twin));
    assert_gg_ok(gg_sim_destroy(cut));
    assert_gg_ok(gg_sim_destroy(resumed));
}

static void test_reproducible_cut_and_checkpoint(void** state) {
    (void)state;
    const int32_t policies[] = {GG_ROTATION_ROTATE_ANYWAY, GG_ROTATION_RESAMPLE, GG_ROTATION_SKIP};
    for (int k = 0; k < 3; ++k) {
        gg_config c = keyed_scene(policies[k], 21 + (uint64_t)k);
        check_cut_and_checkpoint(&c);
        c.tangential_restitution = 0.5; /* rough disks: the general rule */
        check_cut_and_checkpoint(&c);
    }
}

typedef struct {
    int64_t bins[20];
    int64_t count, redrawn, approaching, outside, inward;
    double tmax;
} angle_tally;

static int32_t tally_angles(void* user, const gg_sim* sim, const gg_collision_detail* d, int64_t n) {
    (void)sim;
    angle_tally* t = (angle_tally*)user;
    for (int64_t k = 0; k < n; ++k) {
        const double a = d[k].rotation_angle;
        if (!(a > -t->tmax && a < t->tmax)) {
            ++t->outside;
            continue;
        }
        const int b = (int)floor((a + t->tmax) / (2.0 * t->tmax) * 20.0);
        ++t->bins[b < 0 ? 0 : b > 19 ? 19 : b];
        ++t->count;
        if (d[k].flags & GG_COLLISION_ANGLE_REDRAWN) ++t->redrawn;
        if (d[k].flags & GG_COLLISION_LEAVES_APPROACHING) ++t->approaching;
        /* Separating after the collision: n . (v_i' - v_j') <= 0 (to round-off). */
        const double gx = d[k].vi_after[0] - d[k].vj_after[0], gy = d[k].vi_after[1] - d[k].vj_after[1];
        if (d[k].normal[0] * gx + d[k].normal[1] * gy > 1e-12 * hypot(gx, gy)) ++t->inward;
    }
    return GG_CONTINUE;
}

static angle_tally run_tally(const gg_config* c, double duration) {
    gg_sim* sim = create_sim(c);
    angle_tally t;
    memset(&t, 0, sizeof t);
    t.tmax = c->rotation_max;
    gg_observer_def def;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.user_data = &t;
    def.batch_size = 256;
    gg_observer_id id = 0;
    assert_gg_ok(gg_sim_observe_collision_details(sim, &def, tally_angles, &id));
    assert_gg_ok(gg_sim_advance_time(sim, duration));
    assert_gg_ok(gg_sim_destroy(sim));
    return t;
}

/* Pearson's chi-square of the 20 bins against the uniform law. */
static double chi_square(const angle_tally* t) {
    const double expected = (double)t->count / 20.0;
    double chi2 = 0.0;
    for (int b = 0; b < 20; ++b) chi2 += pow((double)t->bins[b] - expected, 2) / expected;
    return chi2;
}

/* Rotate anyway keeps every first draw: the recorded angles are uniform on
   (-theta_max, theta_max), keyed as with the stream (the control).
   Chi-square over 20 equal bins, 19 degrees of freedom: refused above 43.8,
   the 0.999 quantile (p < 0.001). Some angles leave the pair approaching
   (the policy's repeats), none is redrawn; the share that does is the
   stream's within 2 points (about 29 % at R = 0.1, docs/model.md). */
static void test_keyed_angles_are_uniform(void** state) {
    (void)state;
    double approaching[2];
    for (int32_t draws = 0; draws < 2; ++draws) {
        gg_config c = keyed_scene(GG_ROTATION_ROTATE_ANYWAY, 5);
        c.n_particles = 1024;
        c.rotation_draws = draws;
        const angle_tally t = run_tally(&c, 20.0);
        const double chi2 = chi_square(&t);
        approaching[draws] = (double)t.approaching / (double)t.count;
        print_message("%s, rotate anyway: %lld angles, chi2 = %.1f (19 dof; refused above %.1f), %.1f %% leave "
                      "approaching\n",
                      draws ? "keyed" : "stream", (long long)t.count, chi2, gsl_cdf_chisq_Qinv(1e-3, 19),
                      100.0 * approaching[draws]);
        assert_true(t.count > 20000);
        assert_int_equal(t.outside, 0);
        assert_int_equal(t.redrawn, 0);
        assert_true(t.approaching > 0);
        assert_true(chi2 < gsl_cdf_chisq_Qinv(1e-3, 19));
    }
    assert_true(fabs(approaching[1] - approaching[0]) < 0.02);
}

/* Resample under keyed draws: every accepted angle separates the pair (no
   collision leaves it approaching, no repeat), and some were redrawn, as
   with the stream. Skip: the inward draws become 0. */
static void test_keyed_resample_separates(void** state) {
    (void)state;
    const int32_t draws[] = {GG_ROTATION_DRAWS_STREAM, GG_ROTATION_DRAWS_KEYED};
    for (int k = 0; k < 2; ++k) {
        gg_config c = keyed_scene(GG_ROTATION_RESAMPLE, 6);
        c.n_particles = 1024;
        c.rotation_draws = draws[k];
        const angle_tally t = run_tally(&c, 20.0);
        print_message("%s, resample: %lld angles, %lld redrawn, %lld inward\n", k ? "keyed" : "stream",
                      (long long)t.count, (long long)t.redrawn, (long long)t.inward);
        assert_true(t.count > 10000);
        assert_int_equal(t.outside, 0);
        assert_int_equal(t.approaching, 0);
        assert_int_equal(t.inward, 0);
        assert_true(t.redrawn > t.count / 100);
        c.rotation_policy = GG_ROTATION_SKIP;
        const angle_tally s = run_tally(&c, 2.0);
        assert_int_equal(s.approaching, 0);
        assert_int_equal(s.inward, 0);
        assert_true(s.redrawn > 0);
    }
}

/* The paper's Fig. 1 system (N = 1024, phi = 0.16, R = 0.8, T = 0.002,
   dV = 0.001, the paper's m = 2): the steady kinetic energy per disk,
   each run's mean over 20 time units after a warm-up of 10 (about four
   relaxation times), 6 independent seeds with each draw; the two means
   agree within 3 standard errors of their difference (the errors from the
   scatter between seeds). */
static double steady_energy(int32_t draws, uint64_t seed) {
    gg_config c = test_config();
    c.mass = 2.0;
    c.init_kT = 1.65e-3; /* the paper's E(0) = E_inf + A */
    c.rotation_draws = draws;
    c.seed = seed;
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_until(sim, 10.0));
    double acc = 0.0;
    for (int k = 1; k <= 400; ++k) {
        assert_gg_ok(gg_sim_advance_until(sim, 10.0 + 0.05 * k));
        const gg_stats s = read_stats(sim);
        acc += s.kinetic_energy_com / (double)s.n_particles;
    }
    assert_gg_ok(gg_sim_destroy(sim));
    return acc / 400.0;
}

static void test_keyed_gas_is_the_same_gas(void** state) {
    (void)state;
    double e[2][6], mean[2], se[2];
    for (int d = 0; d < 2; ++d) {
        for (int r = 0; r < 6; ++r) e[d][r] = steady_energy(d, 300 + 10 * (uint64_t)d + (uint64_t)r);
        mean[d] = gsl_stats_mean(e[d], 1, 6);
        se[d] = gsl_stats_sd_m(e[d], 1, 6, mean[d]) / sqrt(6.0);
    }
    const double diff = mean[1] - mean[0], err = hypot(se[0], se[1]);
    print_message("steady E per disk (m = 2): stream %.4e +- %.1e, keyed %.4e +- %.1e; difference %+.1e = %+.2f sigma\n",
                  mean[0], se[0], mean[1], se[1], diff, diff / err);
    assert_true(fabs(diff) < 3.0 * err);
    /* Both near the paper's 1.21e-3 (its own test: test_driven, 5 %). */
    for (int d = 0; d < 2; ++d) assert_true(fabs(mean[d] / 1.21e-3 - 1.0) < 0.1);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_is_the_stream),
        cmocka_unit_test(test_refused),
        cmocka_unit_test(test_reads_format_9),
        cmocka_unit_test(test_reproducible_cut_and_checkpoint),
        cmocka_unit_test(test_keyed_angles_are_uniform),
        cmocka_unit_test(test_keyed_resample_separates),
        cmocka_unit_test(test_keyed_gas_is_the_same_gas),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
