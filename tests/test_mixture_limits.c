/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Mixtures at the bounds of magnitude: each disk's speed bounded with its
 * own mass, kicks and collisions that would pass the bound stop the
 * advance (the state saved and loaded again), and the heaviest pairs
 * collide without overflow. */
#include <math.h>
#include <string.h>

#include "support/test_support.h"

/* `c` for four disks at rest, undriven, at area fraction 0.05. */
static gg_config four_at_rest(gg_config c) {
    c.n_particles = 4;
    c.area_fraction = 0.05;
    c.drive = GG_DRIVE_NONE;
    c.init_velocities = GG_INIT_AT_REST;
    return c;
}

/* Four disks at rest, undriven, two of mass 1 and two of `heavy`: the
 * mixtures at the mass bounds. `c` may carry other settings. */
static gg_sim* two_and_two(gg_config c, double heavy) {
    c = four_at_rest(c);
    int64_t counts[2] = {2, 2};
    const double m[2] = {1.0, heavy};
    gg_mixture mix = binary_mixture(counts, NULL, m);
    return create_mixture(&c, &mix);
}

/* Each disk's speed is bounded by GG_MAGNITUDE_LIMIT with its own mass: a
 * light disk may move faster than a heavy one may. Set, saved and loaded
 * (the fuzzer found a mixture whose checkpoint was refused: the bound was
 * taken with the heaviest species' mass). */
static void test_speed_limits_per_species(void** state) {
    (void)state;
    gg_sim* sim = two_and_two(test_config(), 1e270);
    /* 1e133: m N v^2 = 4e266 for the light disks, 4e536 for the heavy. */
    double v[8] = {1e133, 0, -1e133, 0, 0, 0, 0, 0};
    assert_gg_ok(gg_sim_set_velocities(sim, v, 8));
    v[4] = 1e133;
    assert_int_equal(gg_sim_set_velocities(sim, v, 8), GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_last_error(), "disk 2"));
    int64_t size = 0;
    assert_gg_ok(gg_sim_checkpoint_size(sim, &size));
    unsigned char* buf = malloc((size_t)size);
    assert_gg_ok(gg_sim_save_buffer(sim, buf, size, NULL));
    gg_sim* loaded = NULL;
    assert_gg_ok(gg_sim_create_from_buffer(buf, size, &loaded));
    free(buf);
    assert_gg_ok(gg_sim_destroy(loaded));
    assert_gg_ok(gg_sim_destroy(sim));
}

/* fuzz_mixture: 36 disks, a species of mass 2 kicked at 1.09e139, just
 * within its limit sqrt(GG_MAGNITUDE_LIMIT / (m N)) = 1.18e139: the kicks
 * added up past it and the run wrote a checkpoint the loader refused. The
 * advance now stops before the kick that would pass a species' limit, and
 * what it stops at saves and loads. */
static void test_mixture_kicks_stop_at_the_speed_limit(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 36;
    c.box_length = 1.0;
    c.area_fraction = 0.05;
    c.init_velocities = GG_INIT_AT_REST;
    int64_t counts[2] = {18, 18};
    const double m[2] = {1.0, 2.0};
    const double limit[2] = {sqrt(GG_MAGNITUDE_LIMIT / 36.0), sqrt(GG_MAGNITUDE_LIMIT / 72.0)};
    const double dv[2] = {0.5 * limit[0], 1.09e139};
    c.kick_period = 1e-3 / dv[1];
    gg_mixture mix = binary_mixture(counts, NULL, m);
    mix.kick_amplitudes = dv;
    gg_sim* sim = create_mixture(&c, &mix);
    gg_status st = GG_OK;
    for (int k = 0; k < 1000 && st == GG_OK; ++k) st = gg_sim_advance_events(sim, 1);
    assert_int_equal(st, GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_sim_last_error(sim), "GG_MAGNITUDE_LIMIT"));
    double v[72];
    int32_t species[36];
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, v, 72));
    assert_gg_ok(gg_sim_get_species(sim, species, 36));
    for (int k = 0; k < 72; ++k) assert_true(fabs(v[k]) <= limit[species[k / 2]]);
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_round_trip_stops_again(sim);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* The general collision rule's refusal: two species of equal mass, their
 * spins kept (set to 0), the TC model on, meet as in test_hostile_values'
 * collision at the limit: the collision that would leave one disk at twice
 * a component of 0.9 of the limit is not made, velocities, spins and the
 * collision count stay, and the state saves and loads. */
static void test_general_collision_stops_at_the_speed_limit(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 2;
    c.box_length = 1.0;
    c.area_fraction = 0.05;
    c.restitution = 0.9;
    c.rotation_max = 0.0;
    c.tc_time = 1e-300;
    c.drive = GG_DRIVE_NONE;
    c.init_velocities = GG_INIT_AT_REST;
    int64_t counts[2] = {1, 1};
    const double m[2] = {1.0, 1.0};
    gg_mixture mix = binary_mixture(counts, NULL, m);
    gg_sim* sim = create_mixture(&c, &mix);
    const double sigma = sim_diameter(sim);
    const double a = 0.9 * sqrt(GG_MAGNITUDE_LIMIT / 2.0);
    const double x[4] = {0.3, 0.3, 0.3 + sigma / sqrt(2.0) + 0.01, 0.3 + sigma / sqrt(2.0)};
    const double v[4] = {a, a, -a, a};
    const double w[2] = {0.0, 0.0};
    assert_gg_ok(gg_sim_set_positions(sim, x, 4));
    assert_gg_ok(gg_sim_set_velocities(sim, v, 4));
    assert_gg_ok(gg_sim_set_angular_velocities(sim, w, 2));
    assert_int_equal(gg_sim_advance_time(sim, 0.02 / a), GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_sim_last_error(sim), "collision of disks"));
    double after[4];
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, after, 4));
    assert_memory_equal(v, after, sizeof v);
    assert_int_equal(read_stats(sim).collisions, 0);
    assert_round_trip_stops_again(sim);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* Advances the four-disk `sim` by t, which must bring at least one
 * collision, and reads its velocities into v[8], each finite. */
static void advance_through_a_collision(gg_sim* sim, double t, double* v) {
    assert_gg_ok(gg_sim_advance_time(sim, t));
    gg_stats st;
    gg_stats_init(&st, sizeof st);
    assert_gg_ok(gg_sim_get_stats(sim, &st));
    assert_true(st.collisions >= 1);
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, v, 8));
    for (int k = 0; k < 8; ++k) assert_true(isfinite(v[k]));
}

/* Two disks of a species near the mass bound collide head on: their
 * masses' product overflows a double, the collision must not (fuzz_mixture:
 * a pair of 1.6e159 disks went NaN). */
static void test_heavy_pair_collides_finitely(void** state) {
    (void)state;
    gg_config c = test_config();
    c.restitution = 1.0;
    c.rotation_max = 0.0;
    c.tangential_restitution = 0.3;   /* rough: the general rule's every term */
    gg_sim* sim = two_and_two(c, 1e200);
    int32_t species[4];
    assert_gg_ok(gg_sim_get_species(sim, species, 4));
    int heavy[2], h = 0;
    for (int k = 0; k < 4; ++k)
        if (species[k] == 1) heavy[h++] = k;
    assert_int_equal(h, 2);
    double x[8], v[8] = {0};
    assert_gg_ok(gg_sim_get_positions(sim, x, 8));
    /* The heavy pair on one horizontal line, moving toward each other; the
     * light disks far away on another line, at rest. */
    const double y = 0.25, gap = 0.2;
    int light = 0;
    for (int k = 0; k < 4; ++k) {
        if (species[k] == 1) {
            x[2 * k] = k == heavy[0] ? 0.5 - gap / 2 : 0.5 + gap / 2;
            x[2 * k + 1] = y;
        } else {
            x[2 * k] = 0.25 + 0.5 * light++;
            x[2 * k + 1] = 0.75;
        }
    }
    assert_gg_ok(gg_sim_set_positions(sim, x, 8));
    v[2 * heavy[0]] = 1e-3;
    v[2 * heavy[1]] = -1e-3;
    assert_gg_ok(gg_sim_set_velocities(sim, v, 8));
    advance_through_a_collision(sim, 150.0, v);   /* they meet after < 100 */
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));
}

/* gg_sim_create_mixture refuses `mix` with GG_ERR_OUT_OF_RANGE, naming
 * `field`. */
static void assert_mixture_refused(const gg_config* c, const gg_mixture* mix, const char* field) {
    gg_sim* sim = NULL;
    assert_int_equal(gg_sim_create_mixture(c, mix, &sim), GG_ERR_OUT_OF_RANGE);
    assert_null(sim);
    assert_string_equal(gg_last_error_field(), field);
}

/* The rough rule divides by q m as by m, so q m has the mass's floor,
 * 1 / GG_MAGNITUDE_LIMIT (fuzz_mixture: q = 8e-320 of a species of mass
 * 4.7e-62 made q m = 0, a NaN spin, then NaN positions); and the smallest
 * species' diameter must square, as the largest's must. */
static void test_moment_and_diameter_floors(void** state) {
    (void)state;
    gg_config c = four_at_rest(test_config());
    int64_t counts[2] = {2, 2};
    const double light[2] = {1.0, 1e-270};
    double q[2] = {0.5, 1e-20};        /* q m = 1e-290 */
    gg_mixture mix = binary_mixture(counts, NULL, light);
    mix.inertia = q;
    assert_mixture_refused(&c, &mix, "inertia");
    assert_non_null(strstr(gg_last_error(), "mixture->inertia[1]"));
    q[1] = 1e-9;                        /* q m = 1e-279 */
    gg_sim* sim = create_mixture(&c, &mix);
    assert_gg_ok(gg_sim_destroy(sim));
    mix.inertia = NULL;                 /* config.inertia for each species */
    c.inertia = 1e-20;
    assert_mixture_refused(&c, &mix, "inertia");
    c.mass = 1e-270;                    /* one species: config.inertia x config.mass */
    assert_create_refused(&c, GG_ERR_OUT_OF_RANGE, "inertia");
    c.inertia = 1e-9;
    sim = NULL;
    assert_gg_ok(gg_sim_create(&c, &sim));
    assert_gg_ok(gg_sim_destroy(sim));
    c = four_at_rest(test_config());
    const double tiny[2] = {1.0, 1e-200};
    mix = binary_mixture(counts, tiny, NULL);
    assert_mixture_refused(&c, &mix, "diameters");
    assert_non_null(strstr(gg_last_error(), "smallest species' diameter"));
}

/* A rough collision of a disk of mass 1 with one of mass 1e-270, q = 1e-9
 * and radius 9e-48: q m a = 9e-327 is 0 in double precision, and J_t /
 * (q m a) was infinite. The spins come out finite, the small disk's
 * changed. */
static void test_tiny_rough_disk_spins_finitely(void** state) {
    (void)state;
    gg_config c = four_at_rest(test_config());
    c.restitution = 1.0;
    c.rotation_max = 0.0;
    c.tangential_restitution = 0.3;
    int64_t counts[2] = {2, 2};
    const double d[2] = {1.0, 1e-46}, m[2] = {1.0, 1e-270}, q[2] = {0.5, 1e-9};
    gg_mixture mix = binary_mixture(counts, d, m);
    mix.inertia = q;
    gg_sim* sim = create_mixture(&c, &mix);
    int32_t species[4];
    assert_gg_ok(gg_sim_get_species(sim, species, 4));
    int big = -1, small = -1, others[2], o = 0;
    for (int k = 0; k < 4; ++k) {
        if (species[k] == 0 && big < 0) big = k;
        else if (species[k] == 1 && small < 0) small = k;
        else others[o++] = k;
    }
    /* The pair on the line y = 1/4, the big disk spinning and moving toward
     * the small one at rest; the other two at rest on y = 3/4. */
    double x[8], v[8] = {0}, w[4] = {0};
    x[2 * big] = 0.3;
    x[2 * big + 1] = 0.25;
    x[2 * small] = 0.5;
    x[2 * small + 1] = 0.25;
    for (int k = 0; k < 2; ++k) {
        x[2 * others[k]] = 0.25 + 0.5 * k;
        x[2 * others[k] + 1] = 0.75;
    }
    assert_gg_ok(gg_sim_set_positions(sim, x, 8));
    v[2 * big] = 1e-3;
    w[big] = 1.0;
    assert_gg_ok(gg_sim_set_velocities(sim, v, 8));
    assert_gg_ok(gg_sim_set_angular_velocities(sim, w, 4));
    advance_through_a_collision(sim, 300.0, v);   /* they meet after < 200 */
    assert_gg_ok(gg_sim_get_angular_velocities(sim, w, 4));
    for (int k = 0; k < 4; ++k) assert_true(isfinite(w[k]));
    assert_true(w[small] != 0.0);
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_speed_limits_per_species),
        cmocka_unit_test(test_mixture_kicks_stop_at_the_speed_limit),
        cmocka_unit_test(test_general_collision_stops_at_the_speed_limit),
        cmocka_unit_test(test_heavy_pair_collides_finitely),
        cmocka_unit_test(test_moment_and_diameter_floors),
        cmocka_unit_test(test_tiny_rough_disk_spins_finitely),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
