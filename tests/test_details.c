/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Detailed collision records (gg_sim_observe_collision_details): what they
   carry agrees with the basic record, with the state before and after each
   collision and with the collision rule; immediate repeats are counted in
   gg_stats exactly as they are flagged. */
#include <stdlib.h>
#include <string.h>

#include "support/test_support.h"

typedef struct {
    gg_collision_detail* d;
    int64_t count, capacity;
} detail_store;

static int32_t store_details(void* user, const gg_sim* sim, const gg_collision_detail* ev, int64_t n) {
    (void)sim;
    detail_store* s = (detail_store*)user;
    for (int64_t k = 0; k < n && s->count < s->capacity; ++k) s->d[s->count++] = ev[k];
    return GG_CONTINUE;
}

typedef struct {
    gg_collision_event* e;
    int64_t count, capacity;
} event_store;

static int32_t store_events(void* user, const gg_sim* sim, const gg_collision_event* ev, int64_t n) {
    (void)sim;
    event_store* s = (event_store*)user;
    for (int64_t k = 0; k < n && s->count < s->capacity; ++k) s->e[s->count++] = ev[k];
    return GG_CONTINUE;
}

static gg_observer_id observe_details(gg_sim* sim, detail_store* s, int64_t batch) {
    gg_observer_def def;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.user_data = s;
    def.batch_size = batch;
    gg_observer_id id = 0;
    assert_gg_ok(gg_sim_observe_collision_details(sim, &def, store_details, &id));
    return id;
}

/* The paper's system at small R, where rotate-anyway repeats are common. */
static gg_config repeat_scene(int32_t policy) {
    gg_config c = test_config();
    c.n_particles = 256;
    c.restitution = 0.1;
    c.rotation_policy = policy;
    c.seed = 9;
    return c;
}

/* Basic and detailed observers, mixed and batched differently, see the same
   collisions; the detailed record starts with the basic one, byte for byte. */
static void test_detail_begins_with_the_basic_record(void** state) {
    (void)state;
    const gg_config c = repeat_scene(GG_ROTATION_ROTATE_ANYWAY);
    gg_sim* sim = create_sim(&c);
    event_store basic = {test_calloc(60000, sizeof(gg_collision_event)), 0, 60000};
    detail_store one = {test_calloc(60000, sizeof(gg_collision_detail)), 0, 60000};
    detail_store many = {test_calloc(60000, sizeof(gg_collision_detail)), 0, 60000};
    observe_details(sim, &one, 1);
    gg_observer_def def;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.user_data = &basic;
    def.batch_size = 77;
    gg_observer_id id;
    assert_gg_ok(gg_sim_observe_collisions(sim, &def, store_events, &id));
    observe_details(sim, &many, 1000);
    assert_gg_ok(gg_sim_advance_time(sim, 10.0));
    const gg_stats s = read_stats(sim);
    assert_true(s.collisions > 1000 && s.collisions < 60000);
    assert_int_equal(basic.count, s.collisions);
    assert_int_equal(one.count, s.collisions);
    assert_memory_equal(one.d, many.d, sizeof(gg_collision_detail) * (size_t)one.count);
    for (int64_t k = 0; k < one.count; ++k) {
        assert_memory_equal(&one.d[k].event, &basic.e[k], sizeof(gg_collision_event));
        assert_int_equal(one.d[k].reserved0, 0);
    }
    test_free(basic.e);
    test_free(one.d);
    test_free(many.d);
    assert_gg_ok(gg_sim_destroy(sim));
}

static double min_image(double d) { return d - floor(d + 0.5); } /* L = 1 */

/* Step one collision at a time: the record's "before" velocities are the
   state read before the step, its "after" velocities the state after it,
   its normal the one the positions at the collision give, and the numbers
   follow from the collision rule. */
static void test_detail_agrees_with_the_state(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 128;
    c.restitution = 0.3;
    c.drive = GG_DRIVE_NONE; /* no kick may change a velocity between two reads */
    c.init_kT = 0.5;
    c.seed = 4;
    gg_sim* sim = create_sim(&c);
    detail_store s = {test_calloc(1, sizeof(gg_collision_detail)), 0, 1};
    observe_details(sim, &s, 1);
    double before[256], after[2][2], xy[2][2];
    double worst_normal = 0.0;
    int rotated_inward = 0;
    for (int step = 0; step < 3000; ++step) {
        assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, before, 256));
        s.count = 0;
        assert_gg_ok(gg_sim_advance_collisions(sim, 1));
        assert_int_equal(s.count, 1);
        const gg_collision_detail* d = &s.d[0];
        const int64_t i = d->event.i, j = d->event.j;
        assert_memory_equal(d->vi_before, &before[2 * i], 2 * sizeof(double));
        assert_memory_equal(d->vj_before, &before[2 * j], 2 * sizeof(double));
        assert_gg_ok(gg_sim_get_disks(sim, i, 1, GG_FRAME_LAB, xy[0], after[0], 2));
        assert_gg_ok(gg_sim_get_disks(sim, j, 1, GG_FRAME_LAB, xy[1], after[1], 2));
        assert_memory_equal(d->vi_after, after[0], 2 * sizeof(double));
        assert_memory_equal(d->vj_after, after[1], 2 * sizeof(double));
        /* The normal from the positions at the collision (the run stopped there). */
        double n[2] = {min_image(xy[1][0] - xy[0][0]), min_image(xy[1][1] - xy[0][1])};
        const double len = hypot(n[0], n[1]);
        n[0] /= len;
        n[1] /= len;
        worst_normal = fmax(worst_normal, hypot(n[0] - d->normal[0], n[1] - d->normal[1]));
        assert_true(fabs(hypot(d->normal[0], d->normal[1]) - 1.0) < 1e-15);
        const double g[2] = {d->vi_before[0] - d->vj_before[0], d->vi_before[1] - d->vj_before[1]};
        const double gn = d->normal[0] * g[0] + d->normal[1] * g[1];
        const double gt = -d->normal[1] * g[0] + d->normal[0] * g[1];
        assert_rel_close(d->event.normal_speed, gn, 1e-14);
        assert_rel_close(d->tangential_speed, gt, 1e-14);
        assert_true(d->restitution == 0.3 && fabs(d->rotation_angle) < c.rotation_max);
        /* The rule: g' = rot(angle) (g - (1 + R) gn n), momentum kept. */
        const double p[2] = {g[0] - 1.3 * gn * d->normal[0], g[1] - 1.3 * gn * d->normal[1]};
        const double ca = cos(d->rotation_angle), sa = sin(d->rotation_angle);
        const double gp[2] = {d->vi_after[0] - d->vj_after[0], d->vi_after[1] - d->vj_after[1]};
        const double scale = hypot(g[0], g[1]);
        assert_true(fabs(gp[0] - (ca * p[0] - sa * p[1])) < 1e-13 * scale);
        assert_true(fabs(gp[1] - (sa * p[0] + ca * p[1])) < 1e-13 * scale);
        /* Momentum, to round-off in the velocities themselves. */
        const double speeds = hypot(d->vi_before[0], d->vi_before[1]) + hypot(d->vj_before[0], d->vj_before[1]);
        for (int k = 0; k < 2; ++k)
            assert_true(fabs(d->vi_after[k] + d->vj_after[k] - d->vi_before[k] - d->vj_before[k]) <
                        4e-16 * speeds);
        const int inward = d->normal[0] * gp[0] + d->normal[1] * gp[1] > 0.0;
        assert_int_equal(inward, (d->flags & GG_COLLISION_LEAVES_APPROACHING) != 0);
        rotated_inward += inward;
    }
    print_message("3000 stepped collisions: largest normal difference %.2e, %d rotated inward\n",
                  worst_normal, rotated_inward);
    assert_true(worst_normal < 1e-9);
    test_free(s.d);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* Repeats: flagged exactly when the pair's previous collision (for both
   disks, with no kick since) left it approaching; counted in gg_stats as
   flagged; at the same time and place as that collision. */
static void test_repeats_counted_as_flagged(void** state) {
    (void)state;
    const gg_config c = repeat_scene(GG_ROTATION_ROTATE_ANYWAY);
    gg_sim* sim = create_sim(&c);
    const int64_t cap = 200000;
    detail_store s = {test_calloc((size_t)cap, sizeof(gg_collision_detail)), 0, cap};
    observe_details(sim, &s, 4096);
    int64_t kicks_before = 0;
    /* Kicks in between are seen through the kick counter: run kick by kick. */
    int64_t* last = test_calloc(256, sizeof(int64_t)); /* index + 1 of each disk's last collision */
    int64_t flagged = 0, expected = 0, leaves = 0;
    double worst_dt = 0.0, worst_dx = 0.0;
    for (int step = 0; step < 20000; ++step) {
        const int64_t first = s.count;
        assert_gg_ok(gg_sim_advance_events(sim, 1));
        const gg_stats st = read_stats(sim);
        const int kicked = st.kicks > kicks_before;
        kicks_before = st.kicks;
        for (int64_t k = first; k < s.count; ++k) {
            const gg_collision_detail* d = &s.d[k];
            const int64_t i = d->event.i, j = d->event.j;
            const int64_t pi = last[i] - 1, pj = last[j] - 1;
            const int repeat = pi >= 0 && pi == pj && (s.d[pi].flags & GG_COLLISION_LEAVES_APPROACHING);
            expected += repeat;
            flagged += (d->flags & GG_COLLISION_REPEAT) != 0;
            assert_int_equal(repeat, (d->flags & GG_COLLISION_REPEAT) != 0);
            if (repeat) {
                worst_dt = fmax(worst_dt, fabs(d->event.time - s.d[pi].event.time));
                worst_dx = fmax(worst_dx, hypot(min_image(d->event.x - s.d[pi].event.x),
                                                min_image(d->event.y - s.d[pi].event.y)));
            }
            leaves += (d->flags & GG_COLLISION_LEAVES_APPROACHING) != 0;
            last[i] = last[j] = k + 1;
        }
        if (kicked) memset(last, 0, 256 * sizeof(int64_t)); /* a kick changes every velocity */
    }
    const gg_stats st = read_stats(sim);
    assert_true(s.count < cap);
    assert_int_equal(s.count, st.collisions);
    assert_int_equal(flagged, st.repeat_collisions);
    assert_int_equal(flagged, expected);
    print_message("R = 0.1, rotate anyway: %lld collisions, %lld left the pair approaching, %lld "
                  "repeats (%.2f %%), |dt| <= %.1e, |dx| <= %.1e\n",
                  (long long)st.collisions, (long long)leaves, (long long)flagged,
                  100.0 * (double)flagged / (double)st.collisions, worst_dt, worst_dx);
    assert_true(flagged > 50); /* the test sees repeats at all */
    /* "At once": the pair is at contact and approaching, so only round-off in
       its contact time separates the two (grazing approaches are slow). */
    assert_true(worst_dt < 1e-6 * c.kick_period && worst_dx < 1e-9);
    /* A measurement that excludes them counts the rest. */
    int64_t without = 0;
    for (int64_t k = 0; k < s.count; ++k) without += !(s.d[k].flags & GG_COLLISION_REPEAT);
    assert_int_equal(without, st.collisions - st.repeat_collisions);
    test_free(last);
    test_free(s.d);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* The other policies never repeat, and say when they replaced an angle. */
static void test_policies_that_do_not_repeat(void** state) {
    (void)state;
    const int32_t policies[] = {GG_ROTATION_RESAMPLE, GG_ROTATION_SKIP};
    for (int p = 0; p < 2; ++p) {
        const gg_config c = repeat_scene(policies[p]);
        gg_sim* sim = create_sim(&c);
        detail_store s = {test_calloc(60000, sizeof(gg_collision_detail)), 0, 60000};
        observe_details(sim, &s, 1000);
        assert_gg_ok(gg_sim_advance_time(sim, 10.0));
        int64_t redrawn = 0;
        for (int64_t k = 0; k < s.count; ++k) {
            const gg_collision_detail* d = &s.d[k];
            assert_int_equal(d->flags & (GG_COLLISION_REPEAT | GG_COLLISION_LEAVES_APPROACHING), 0);
            if (d->flags & GG_COLLISION_ANGLE_REDRAWN) {
                ++redrawn;
                if (policies[p] == GG_ROTATION_SKIP) assert_true(d->rotation_angle == 0.0);
            }
            const double gp[2] = {d->vi_after[0] - d->vj_after[0], d->vi_after[1] - d->vj_after[1]};
            assert_true(d->normal[0] * gp[0] + d->normal[1] * gp[1] <= 0.0); /* separating */
        }
        assert_int_equal(read_stats(sim).repeat_collisions, 0);
        assert_true(redrawn > 0);
        test_free(s.d);
        assert_gg_ok(gg_sim_destroy(sim));
    }
}

/* The TC model's elastic collisions are marked and have R = 1. */
static void test_tc_model_flag(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 256;
    c.restitution = 0.1;
    c.tc_time = 1e-3;
    gg_sim* sim = create_sim(&c);
    detail_store s = {test_calloc(60000, sizeof(gg_collision_detail)), 0, 60000};
    observe_details(sim, &s, 1000);
    assert_gg_ok(gg_sim_advance_time(sim, 10.0));
    int64_t elastic = 0;
    for (int64_t k = 0; k < s.count; ++k) {
        const int tc = (s.d[k].flags & GG_COLLISION_TC_ELASTIC) != 0;
        assert_true(tc ? s.d[k].restitution == 1.0 && s.d[k].event.energy_dissipated == 0.0
                       : s.d[k].restitution == 0.1);
        elastic += tc;
    }
    print_message("TC model: %lld of %lld collisions elastic\n", (long long)elastic, (long long)s.count);
    assert_true(elastic > 0 && elastic < s.count);
    test_free(s.d);
    assert_gg_ok(gg_sim_destroy(sim));
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_detail_begins_with_the_basic_record),
        cmocka_unit_test(test_detail_agrees_with_the_state),
        cmocka_unit_test(test_repeats_counted_as_flagged),
        cmocka_unit_test(test_policies_that_do_not_repeat),
        cmocka_unit_test(test_tc_model_flag),
    };
    return cmocka_run_group_tests_name("details", tests, NULL, NULL);
}
