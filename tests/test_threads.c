/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One simulation on several threads (gg_config::threads,
 * gg_sim_set_threads(); docs/parallel_threaded.md): large
 * driven systems run on 1, 2, 3 and 4 threads give the same state bit for
 * bit (every checkpoint byte: positions, velocities, spins, pending events,
 * random streams, counters, energies), in the scenes whose kicks split over
 * the threads (the Fig. 1 system with its box grown, rotation off or its
 * angles keyed (the windows' events then by groups, too), rough
 * disks, Poisson kicks, the centre of mass left free, the unit box) and in
 * those whose kicks stay serial (Gaussian kicks, a mixture, walls and
 * gravity); the thread count changed mid-run and after loading a
 * checkpoint; and the refusals. */
#include "support/test_support.h"
#include "support/wide_scene.h"

static gg_config wide(int64_t n) { return gg_wide_config(n, 11); }

/* The disks per thread from which a pass splits here (the library's own
   threshold, tuned for speed, is far above these systems;
   tests/support/split_threshold.cpp). */
void gg_test_split_threshold(int32_t disks_per_thread);
enum { kSplitAt = 8192 };

/* 10000 disks per thread at 4 threads: every pass splits (at least kSplitAt
   disks or kSplitAt / 2 listed pairs per thread; test_threads_engine checks
   it). GG_TEST_QUICK (support/quick.h): a tenth of the disks and of the
   threshold, the same passes split; every assertion kept. */
enum { kN = 40000, kPeriods = 60 };
static int64_t n_disks(void) { return gg_test_quick() ? kN / 10 : kN; }

/* A scene: its configuration, and a mixture or NULL. */
typedef struct {
    gg_config config;
    const gg_mixture* mixture;
} scene;

static gg_sim* create_scene(const scene* s, int32_t threads) {
    gg_config c = s->config;
    c.threads = threads;
    return s->mixture ? create_mixture(&c, s->mixture) : create_sim(&c);
}

/* The whole state, as a checkpoint holds it (the thread count is no part
   of it). */
static unsigned char* state_bytes(const gg_sim* sim, int64_t* size) {
    assert_gg_ok(gg_sim_checkpoint_size(sim, size));
    unsigned char* buf = malloc((size_t)*size);
    assert_non_null(buf);
    assert_gg_ok(gg_sim_save_buffer(sim, buf, *size, NULL));
    return buf;
}

static void assert_same_state(const gg_sim* a, const gg_sim* b, const char* what) {
    assert_same_trajectory(a, b);
    gg_stats x = read_stats(a), y = read_stats(b);
    if (memcmp(&x, &y, sizeof x) != 0) fail_msg("%s: stats differ", what);
    int64_t na = 0, nb = 0;
    unsigned char* sa = state_bytes(a, &na);
    unsigned char* sb = state_bytes(b, &nb);
    if (na != nb || memcmp(sa, sb, (size_t)na) != 0) fail_msg("%s: checkpoints differ", what);
    free(sa);
    free(sb);
}

/* The scene on 1, 2, 3 and 4 threads over kPeriods kick periods, compared
   after each third of them. */
static void assert_threads_agree(const scene* s, const char* what) {
    gg_sim* sims[4];
    for (int t = 0; t < 4; ++t) sims[t] = create_scene(s, t + 1);
    const double span = kPeriods * s->config.kick_period / 3.0;
    for (int step = 0; step < 3; ++step) {
        for (int t = 0; t < 4; ++t) assert_gg_ok(gg_sim_advance_time(sims[t], span));
        for (int t = 1; t < 4; ++t) assert_same_state(sims[0], sims[t], what);
    }
    const gg_stats st = read_stats(sims[0]);
    assert_true(st.kicks >= kPeriods / 2); /* Poisson kicks: about kPeriods */
    assert_true(st.collisions > 0);
    for (int t = 0; t < 4; ++t) gg_sim_destroy(sims[t]);
}

static void test_fig1_wide(void** state) {
    (void)state;
    const scene s = {wide(n_disks()), NULL};
    assert_threads_agree(&s, "Fig. 1, box grown");
}

/* An odd N: the last range holds the disks past the last group of four. */
static void test_rotation_off_odd_n(void** state) {
    (void)state;
    scene s = {wide(n_disks() + 3), NULL};
    s.config.rotation_max = 0.0;
    s.config.restitution = 0.5;
    assert_threads_agree(&s, "rotation off, R = 0.5, N odd");
}

/* The angles keyed by the collision: the windows' events run by groups. */
static void test_keyed_angles(void** state) {
    (void)state;
    scene s = {wide(n_disks()), NULL};
    s.config.rotation_draws = GG_ROTATION_DRAWS_KEYED;
    assert_threads_agree(&s, "Fig. 1, box grown, keyed angles");
}

static void test_rough(void** state) {
    (void)state;
    scene s = {wide(n_disks()), NULL};
    s.config.tangential_restitution = 0.5;
    assert_threads_agree(&s, "rough disks");
}

static void test_poisson_free_com(void** state) {
    (void)state;
    scene s = {wide(n_disks()), NULL};
    s.config.drive = GG_DRIVE_POISSON;
    s.config.com_policy = GG_COM_FREE;
    assert_threads_agree(&s, "Poisson kicks, centre of mass free");
}

static void test_unit_box(void** state) {
    (void)state;
    scene s = {wide(n_disks()), NULL};
    s.config.box_length = 1.0;
    assert_threads_agree(&s, "unit box");
}

/* Kicks that stay on one thread: Gaussian increments, a mixture, walls
   with gravity; the rest of the kick may still split. */
static void test_gaussian(void** state) {
    (void)state;
    scene s = {wide(n_disks()), NULL};
    s.config.kick_distribution = GG_KICK_GAUSSIAN;
    assert_threads_agree(&s, "Gaussian kicks");
}

static void test_mixture(void** state) {
    (void)state;
    const int64_t n = n_disks();
    const int64_t counts[2] = {n / 2, n - n / 2};
    const double d[2] = {1.0, 1.4}, m[2] = {1.0, 4.0}, dv[2] = {0.001, 0.0005};
    gg_mixture mix = binary_mixture(counts, d, m);
    mix.kick_amplitudes = dv;
    const scene s = {wide(n_disks()), &mix};
    assert_threads_agree(&s, "binary mixture");
}

static void test_walls_gravity(void** state) {
    (void)state;
    scene s = {wide(n_disks()), NULL};
    s.config.boundary_y = GG_BOUNDARY_WALLS;
    s.config.gravity_y = -0.004;
    s.config.wall_restitution = 0.9;
    s.config.wall_elastic_speed = 1e-4;
    assert_threads_agree(&s, "walls and gravity");
}

/* Walls on both axes, no gravity: listed (docs/walls.md), wall contacts at the kicks' wall pass. */
static void test_walls_listed(void** state) {
    (void)state;
    scene s = {wide(n_disks()), NULL};
    s.config.boundary_x = GG_BOUNDARY_WALLS;
    s.config.boundary_y = GG_BOUNDARY_WALLS;
    s.config.wall_restitution = 0.9;
    assert_threads_agree(&s, "walls, listed");
}

/* Changed mid-run (1 -> 3 -> 2), and after a checkpoint (which starts on
   one thread): the one-thread run's state throughout. */
static void test_set_threads_mid_run(void** state) {
    (void)state;
    const gg_config c = wide(n_disks());
    gg_sim* one = create_sim(&c);
    gg_sim* many = create_sim(&c);
    const double span = 30 * c.kick_period;
    assert_gg_ok(gg_sim_advance_time(one, span));
    assert_gg_ok(gg_sim_advance_time(many, span));
    assert_gg_ok(gg_sim_set_threads(many, 3));
    gg_config got;
    assert_gg_ok(gg_config_default(&got, sizeof got));
    assert_gg_ok(gg_sim_get_config(many, &got));
    assert_int_equal(got.threads, 3);
    assert_gg_ok(gg_sim_advance_time(one, span));
    assert_gg_ok(gg_sim_advance_time(many, span));
    assert_same_state(one, many, "after 1 -> 3");
    gg_sim* loaded = checkpoint_copy(many);
    assert_gg_ok(gg_sim_get_config(loaded, &got));
    assert_int_equal(got.threads, 1);
    assert_gg_ok(gg_sim_set_threads(loaded, 2));
    assert_gg_ok(gg_sim_set_threads(many, 2));
    assert_gg_ok(gg_sim_advance_time(one, span));
    assert_gg_ok(gg_sim_advance_time(many, span));
    assert_gg_ok(gg_sim_advance_time(loaded, span));
    assert_same_state(one, many, "after 3 -> 2");
    assert_same_state(one, loaded, "loaded, then 2");
    gg_sim_destroy(one);
    gg_sim_destroy(many);
    gg_sim_destroy(loaded);
}

static void test_refusals(void** state) {
    (void)state;
    gg_config c = test_config();
    assert_int_equal(c.threads, 1);
    const int32_t bad[] = {0, -1, INT32_MIN, GG_MAX_THREADS + 1, INT32_MAX};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
        c.threads = bad[k];
        assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "threads");
    }
    c.threads = 2;
    gg_sim* sim = create_sim(&c);
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
        assert_int_equal(gg_sim_set_threads(sim, bad[k]), GG_ERR_OUT_OF_RANGE);
        assert_string_equal(gg_last_error_field(), "threads");
    }
    gg_config got;
    assert_gg_ok(gg_config_default(&got, sizeof got));
    assert_gg_ok(gg_sim_get_config(sim, &got));
    assert_int_equal(got.threads, 2);  /* unchanged by the refusals */
    assert_int_equal(gg_sim_set_threads(NULL, 2), GG_ERR_NULL_POINTER);
    gg_sim_destroy(sim);
    /* A caller of the 232-byte layout gets one thread. */
    gg_config old = test_config();
    old.struct_size = 232;
    old.threads = 7;  /* beyond the caller's struct: never read */
    sim = create_sim(&old);
    assert_gg_ok(gg_sim_get_config(sim, &got));
    assert_int_equal(got.threads, 1);
    gg_sim_destroy(sim);
}

int main(void) {
    gg_test_split_threshold(gg_test_quick() ? kSplitAt / 10 : kSplitAt);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_fig1_wide),
        cmocka_unit_test(test_rotation_off_odd_n),
        cmocka_unit_test(test_keyed_angles),
        cmocka_unit_test(test_rough),
        cmocka_unit_test(test_poisson_free_com),
        cmocka_unit_test(test_unit_box),
        cmocka_unit_test(test_gaussian),
        cmocka_unit_test(test_mixture),
        cmocka_unit_test(test_walls_gravity),
        cmocka_unit_test(test_walls_listed),
        cmocka_unit_test(test_set_threads_mid_run),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
