/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Same configuration and seed, same run, bit for bit, however the run is cut
   into calls and whoever watches it; another seed, another run; and no
   order of the engine's data structures decides a tie. */
#include <stdlib.h>
#include <string.h>

#include "support/snapshot.h"

static gg_config scene(uint64_t seed) {
    gg_config c = test_config();
    c.n_particles = 512;
    c.restitution = 0.3;
    c.seed = seed;
    return c;
}

static int32_t count_samples(void* user, const gg_sim* sim, const gg_sample_event* ev) {
    (void)ev;
    double xy[1024];
    assert_gg_ok(gg_sim_get_positions(sim, xy, 1024)); /* reading must not perturb */
    ++*(int*)user;
    return GG_CONTINUE;
}

static void test_same_seed_same_run(void** state) {
    (void)state;
    const gg_config c = scene(42);
    gg_sim* a = create_sim(&c);
    gg_sim* b = create_sim(&c);
    assert_gg_ok(gg_sim_advance_until(a, 4.0));
    assert_gg_ok(gg_sim_advance_until(b, 4.0));
    snapshot sa = take(a), sb = take(b);
    assert_true(sa.stats.collisions > 1000);
    assert_true(identical(&sa, &sb));
    release(&sa);
    release(&sb);
    assert_gg_ok(gg_sim_destroy(a));
    assert_gg_ok(gg_sim_destroy(b));
}

static void test_cutting_and_watching_change_nothing(void** state) {
    (void)state;
    const gg_config c = scene(43);
    gg_sim* whole = create_sim(&c);
    assert_gg_ok(gg_sim_advance_until(whole, 4.0));

    gg_sim* cut = create_sim(&c);
    int samples = 0;
    gg_observer_def def;
    gg_observer_id id;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.user_data = &samples;
    def.sample_interval = 0.0137;
    assert_gg_ok(gg_sim_observe_samples(cut, &def, count_samples, &id));
    assert_gg_ok(gg_sim_advance_collisions(cut, 200));
    assert_gg_ok(gg_sim_advance_until(cut, 1.0)); /* exactly at a kick */
    assert_gg_ok(gg_sim_advance_events(cut, 333));
    double xy[1024];
    assert_gg_ok(gg_sim_get_positions(cut, xy, 1024));
    assert_gg_ok(gg_sim_validate(cut, NULL));
    for (int k = 0; k < 50; ++k) assert_gg_ok(gg_sim_advance_time(cut, 0.0123));
    assert_gg_ok(gg_sim_advance_until(cut, 4.0));

    snapshot sw = take(whole), sc = take(cut);
    assert_true(identical(&sw, &sc));
    assert_int_equal(samples, (int)floor(4.0 / 0.0137) + 1);
    release(&sw);
    release(&sc);
    assert_gg_ok(gg_sim_destroy(whole));
    assert_gg_ok(gg_sim_destroy(cut));
}

static void test_other_seed_other_run(void** state) {
    (void)state;
    const gg_config c1 = scene(1), c2 = scene(2);
    gg_sim* a = create_sim(&c1);
    gg_sim* b = create_sim(&c2);
    snapshot s0a = take(a), s0b = take(b);
    int same_place = 0;
    for (int k = 0; k < 1024; ++k) same_place += s0a.xy[k] == s0b.xy[k];
    assert_int_equal(same_place, 0);
    assert_gg_ok(gg_sim_advance_until(a, 2.0));
    assert_gg_ok(gg_sim_advance_until(b, 2.0));
    snapshot sa = take(a), sb = take(b);
    assert_true(sa.stats.collisions != sb.stats.collisions ||
                sa.stats.energy_injected != sb.stats.energy_injected);
    release(&s0a);
    release(&s0b);
    release(&sa);
    release(&sb);
    assert_gg_ok(gg_sim_destroy(a));
    assert_gg_ok(gg_sim_destroy(b));
}

/* A disk whose earliest contact is with two partners at exactly the same
   time collides first with the one of lower index, whichever the cells
   list first: disk 0 at rest between two disks coming at it head on, at
   mirrored distances and speeds (exact in binary), each arrangement, the
   one on the right in the next cell. The collision is elastic and central,
   so the partner it was stops. */
static void test_a_tie_goes_to_the_lower_index(void** state) {
    (void)state;
    for (int left = 1; left <= 2; ++left) {
        gg_config c = test_config();
        c.n_particles = 3;
        c.area_fraction = 0.0;
        c.diameter = 0.05;
        c.drive = GG_DRIVE_NONE;
        c.restitution = 1.0;
        c.rotation_max = 0.0;
        gg_sim* sim = create_sim(&c);
        const int right = 3 - left;
        double xy[6] = {0.625, 0.5, 0.0, 0.5, 0.0, 0.5}, v[6] = {0.0};
        xy[2 * left] = 0.5625;
        xy[2 * right] = 0.6875;
        v[2 * left] = 0.125;
        v[2 * right] = -0.125;
        assert_gg_ok(gg_sim_set_positions(sim, xy, 6));
        assert_gg_ok(gg_sim_set_velocities(sim, v, 6));
        assert_gg_ok(gg_sim_advance_collisions(sim, 1));
        assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, v, 6));
        assert_true(v[2] == 0.0 && v[3] == 0.0); /* disk 1 stopped */
        assert_true(v[4] != 0.0);                /* disk 2 still comes */
        assert_gg_ok(gg_sim_destroy(sim));
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_same_seed_same_run),
        cmocka_unit_test(test_cutting_and_watching_change_nothing),
        cmocka_unit_test(test_other_seed_other_run),
        cmocka_unit_test(test_a_tie_goes_to_the_lower_index),
    };
    return cmocka_run_group_tests_name("reproducibility", tests, NULL, NULL);
}
