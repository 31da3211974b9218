/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The functions added in 0.2: init functions of output structs, checkpoint
   constructors, result names with a status, reading a range of disks, and
   changing the collision model of a live simulation. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "granulargas/measure.h"
#include "support/test_support.h"

static void test_init_functions(void** state) {
    (void)state;
    gg_stats s;
    memset(&s, 0x5a, sizeof s);
    assert_gg_ok(gg_stats_init(&s, sizeof s));
    assert_int_equal(s.struct_size, sizeof s);
    assert_int_equal(s.collisions, 0);
    assert_int_equal(s.repeat_collisions, 0);
    /* 0.1's size: only its bytes are written. */
    memset(&s, 0x5a, sizeof s);
    assert_gg_ok(gg_stats_init(&s, 112));
    assert_int_equal(s.struct_size, 112);
    const unsigned char* tail = (const unsigned char*)&s + 112;
    for (size_t k = 0; k < sizeof s - 112; ++k) assert_int_equal(tail[k], 0x5a);
    assert_int_equal(gg_stats_init(&s, 116), GG_ERR_STRUCT_SIZE);
    assert_non_null(strstr(gg_last_error(), "112, 120"));
    assert_int_equal(gg_stats_init(NULL, sizeof s), GG_ERR_NULL_POINTER);

    gg_fit f;
    memset(&f, 0x5a, sizeof f);
    assert_gg_ok(gg_fit_init(&f, sizeof f));
    assert_int_equal(f.struct_size, sizeof f);
    assert_int_equal(f.n_params, 0);
    assert_int_equal(gg_fit_init(&f, 12), GG_ERR_STRUCT_SIZE);

    gg_collision_model m;
    assert_gg_ok(gg_collision_model_default(&m, sizeof m));
    gg_config c = test_config();
    assert_true(m.restitution == c.restitution && m.rotation_max == c.rotation_max &&
                m.rotation_policy == c.rotation_policy && m.tc_time == c.tc_time);
    assert_int_equal(gg_collision_model_default(&m, 8), GG_ERR_STRUCT_SIZE);

    /* Output structs read with the size gg_stats had in 0.1. */
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(sim, 0.1));
    memset(&s, 0x5a, sizeof s);
    s.struct_size = 112;
    assert_gg_ok(gg_sim_get_stats(sim, &s));
    for (size_t k = 0; k < sizeof s - 112; ++k) assert_int_equal(tail[k], 0x5a);
    assert_true(s.kicks > 0);
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_constructors_and_aliases(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 128;
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(sim, 0.5));
    int64_t size;
    assert_gg_ok(gg_sim_checkpoint_size(sim, &size));
    unsigned char* buf = test_malloc((size_t)size);
    assert_gg_ok(gg_sim_save_buffer(sim, buf, size, NULL));
    gg_sim *a = NULL, *b = NULL;
    assert_gg_ok(gg_sim_create_from_buffer(buf, size, &a));
    assert_gg_ok(gg_sim_load_buffer(buf, size, &b));
    const gg_stats sa = read_stats(a), sb = read_stats(b);
    assert_memory_equal(&sa, &sb, sizeof sa);
    assert_gg_ok(gg_sim_destroy(a));
    assert_int_equal(gg_sim_create_from_buffer(buf, size - 1, &a), GG_ERR_CHECKPOINT);
    assert_null(a);
    assert_gg_ok(gg_sim_destroy(b));

    char path[] = "/tmp/gg_contract_XXXXXX";
    const int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    assert_gg_ok(gg_sim_save_file(sim, path));
    assert_gg_ok(gg_sim_create_from_file(path, &a));
    assert_gg_ok(gg_sim_load_file(path, &b));
    const gg_stats fa = read_stats(a), fb = read_stats(b);
    assert_memory_equal(&fa, &fb, sizeof fa);
    assert_memory_equal(&fa, &sa, sizeof fa);
    assert_gg_ok(gg_sim_destroy(a));
    assert_int_equal(gg_sim_create_from_file(NULL, &a), GG_ERR_NULL_POINTER);
    assert_null(a);
    assert_int_equal(gg_sim_create_from_file("/nonexistent/x", &a), GG_ERR_IO);
    remove(path);
    test_free(buf);
    assert_gg_ok(gg_sim_destroy(b));
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_result_names_with_status(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    gg_measure_def d;
    assert_gg_ok(gg_measure_def_default(&d, GG_MEASURE_ENERGY, sizeof d));
    gg_measure* m = NULL;
    assert_gg_ok(gg_measure_create(sim, &d, &m));
    int64_t n = 0;
    assert_gg_ok(gg_measure_result_count(m, &n));
    for (int64_t k = 0; k < n; ++k) {
        const char* name = NULL;
        assert_gg_ok(gg_measure_get_result_name(m, k, &name));
        assert_string_equal(name, gg_measure_result_name(m, k));
    }
    const char* name = "x";
    assert_int_equal(gg_measure_get_result_name(m, n, &name), GG_ERR_OUT_OF_RANGE);
    assert_null(name);
    assert_non_null(strstr(gg_last_error(), "index"));
    assert_int_equal(gg_measure_get_result_name(m, -1, &name), GG_ERR_OUT_OF_RANGE);
    assert_int_equal(gg_measure_get_result_name(m, 0, NULL), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_measure_get_result_name(NULL, 0, &name), GG_ERR_NULL_POINTER);
    /* An unknown result name is GG_ERR_NOT_FOUND, and its string says so. */
    double x;
    assert_int_equal(gg_measure_get_scalar(m, "no such result", &x), GG_ERR_NOT_FOUND);
    assert_non_null(strstr(gg_status_string(GG_ERR_NOT_FOUND), "result"));
    assert_gg_ok(gg_measure_destroy(m));
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_reading_a_range_of_disks(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 100;
    c.com_policy = GG_COM_FREE;
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(sim, 0.3));
    double xy[200], v[200], vc[200], rx[40], rv[40];
    assert_gg_ok(gg_sim_get_positions(sim, xy, 200));
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, v, 200));
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_COM, vc, 200));
    assert_gg_ok(gg_sim_get_disks(sim, 30, 20, GG_FRAME_LAB, rx, rv, 40));
    assert_memory_equal(rx, xy + 60, sizeof rx);
    assert_memory_equal(rv, v + 60, sizeof rv);
    assert_gg_ok(gg_sim_get_disks(sim, 80, 20, GG_FRAME_COM, NULL, rv, 40));
    assert_memory_equal(rv, vc + 160, sizeof rv);
    assert_gg_ok(gg_sim_get_disks(sim, 100, 0, GG_FRAME_LAB, rx, NULL, 0));
    assert_int_equal(gg_sim_get_disks(sim, 90, 11, GG_FRAME_LAB, rx, rv, 22), GG_ERR_OUT_OF_RANGE);
    assert_int_equal(gg_sim_get_disks(sim, -1, 2, GG_FRAME_LAB, rx, rv, 4), GG_ERR_OUT_OF_RANGE);
    assert_int_equal(gg_sim_get_disks(sim, 0, 2, 7, rx, rv, 4), GG_ERR_OUT_OF_RANGE);
    assert_int_equal(gg_sim_get_disks(sim, 0, 2, GG_FRAME_LAB, rx, rv, 3), GG_ERR_ARRAY_LENGTH);
    assert_int_equal(gg_sim_get_disks(sim, 0, 2, GG_FRAME_LAB, NULL, NULL, 4), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_get_disks(NULL, 0, 2, GG_FRAME_LAB, rx, rv, 4), GG_ERR_NULL_POINTER);
    assert_gg_ok(gg_sim_destroy(sim));
}

static int32_t try_model_change(void* user, const gg_sim* sim, const gg_sample_event* s) {
    (void)s;
    gg_collision_model m;
    assert_gg_ok(gg_collision_model_default(&m, sizeof m));
    *(gg_status*)user = gg_sim_set_collision_model((gg_sim*)sim, &m);
    return GG_CONTINUE;
}

static void test_collision_model_of_a_live_simulation(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 256;
    c.restitution = 0.5;
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(sim, 1.0));
    gg_collision_model m;
    m.struct_size = sizeof m;
    assert_gg_ok(gg_sim_get_collision_model(sim, &m));
    assert_true(m.restitution == 0.5 && m.rotation_max == c.rotation_max && m.tc_time == 0.0);

    /* Refused values leave the model as it was. */
    gg_collision_model bad = m;
    bad.restitution = 1.5;
    assert_int_equal(gg_sim_set_collision_model(sim, &bad), GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_sim_last_error(sim), "model->restitution"));
    bad = m;
    bad.rotation_policy = 9;
    assert_int_equal(gg_sim_set_collision_model(sim, &bad), GG_ERR_OUT_OF_RANGE);
    bad = m;
    bad.tc_time = strtod("nan", NULL);
    assert_int_equal(gg_sim_set_collision_model(sim, &bad), GG_ERR_NOT_FINITE);
    bad = m;
    bad.reserved1 = 1;
    assert_int_equal(gg_sim_set_collision_model(sim, &bad), GG_ERR_INVALID_ARGUMENT);
    bad = m;
    bad.struct_size = 24;
    assert_int_equal(gg_sim_set_collision_model(sim, &bad), GG_ERR_STRUCT_SIZE);
    gg_collision_model back;
    back.struct_size = sizeof back;
    assert_gg_ok(gg_sim_get_collision_model(sim, &back));
    assert_memory_equal(&back, &m, sizeof m);

    /* Elastic from now on: the dissipated total stops growing, the
       configuration and checkpoints say R = 1. */
    m.restitution = 1.0;
    assert_gg_ok(gg_sim_set_collision_model(sim, &m));
    const gg_stats before = read_stats(sim);
    assert_gg_ok(gg_sim_advance_time(sim, 1.0));
    const gg_stats after = read_stats(sim);
    assert_true(after.collisions > before.collisions);
    assert_true(after.energy_dissipated == before.energy_dissipated);
    gg_config now;
    now.struct_size = sizeof now;
    assert_gg_ok(gg_sim_get_config(sim, &now));
    assert_true(now.restitution == 1.0);
    int64_t size;
    assert_gg_ok(gg_sim_checkpoint_size(sim, &size));
    unsigned char* buf = test_malloc((size_t)size);
    assert_gg_ok(gg_sim_save_buffer(sim, buf, size, NULL));
    gg_sim* copy = NULL;
    assert_gg_ok(gg_sim_create_from_buffer(buf, size, &copy));
    test_free(buf);
    assert_gg_ok(gg_sim_advance_time(sim, 0.5));
    assert_gg_ok(gg_sim_advance_time(copy, 0.5));
    const gg_stats s1 = read_stats(sim), s2 = read_stats(copy);
    assert_memory_equal(&s1, &s2, sizeof s1);
    assert_gg_ok(gg_sim_destroy(copy));

    /* Not from a callback. */
    gg_status inside = GG_OK;
    gg_observer_def def;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.user_data = &inside;
    gg_observer_id id;
    assert_gg_ok(gg_sim_observe_samples(sim, &def, try_model_change, &id));
    assert_gg_ok(gg_sim_advance_time(sim, 0.05));
    assert_int_equal(inside, GG_ERR_IN_CALLBACK);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* Switching the rotation policy mid-run, with pairs left approaching at the
   switch: repeats stop under "skip" and come back under "rotate anyway". */
static void test_policy_switch_mid_run(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 256;
    c.restitution = 0.1;
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(sim, 2.0));
    const int64_t r0 = read_stats(sim).repeat_collisions;
    assert_true(r0 > 0);
    gg_collision_model m;
    assert_gg_ok(gg_collision_model_default(&m, sizeof m));
    m.restitution = 0.1;
    for (int round = 0; round < 6; ++round) {
        /* Stop right after a collision, so that a pair may be approaching. */
        assert_gg_ok(gg_sim_advance_collisions(sim, 1 + round));
        m.rotation_policy = round % 2 ? GG_ROTATION_ROTATE_ANYWAY : GG_ROTATION_SKIP;
        assert_gg_ok(gg_sim_set_collision_model(sim, &m));
        const int64_t before = read_stats(sim).repeat_collisions;
        assert_gg_ok(gg_sim_advance_time(sim, 1.0));
        const int64_t added = read_stats(sim).repeat_collisions - before;
        if (m.rotation_policy == GG_ROTATION_SKIP)
            assert_int_equal(added, 0);
        else
            assert_true(added > 0);
    }
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));
}

/* Leaving an inelastic collapse by switching on the TC model, or the
   rotation, of the collapsed simulation itself. */
static void test_collapse_left_by_a_new_model(void** state) {
    (void)state;
    for (int way = 0; way < 2; ++way) {
        gg_config c = test_config(); /* collapses at t = 0.67 after 1.3e6 collisions */
        c.n_particles = 100;
        c.area_fraction = 0.7;
        c.init_positions = GG_INIT_HEX_LATTICE;
        c.restitution = 0.0;
        c.rotation_max = 0.0;
        c.drive = GG_DRIVE_NONE;
        gg_sim* sim = create_sim(&c);
        assert_int_equal(gg_sim_advance_time(sim, 2.0), GG_ERR_COLLAPSE);
        const gg_stats collapsed = read_stats(sim);
        gg_collision_model m;
        m.struct_size = sizeof m;
        assert_gg_ok(gg_sim_get_collision_model(sim, &m));
        if (way == 0)
            m.tc_time = 1e-6;
        else
            m.rotation_max = 0.1;
        assert_gg_ok(gg_sim_set_collision_model(sim, &m));
        const gg_status st = gg_sim_advance_time(sim, 0.05);
        const gg_stats after = read_stats(sim);
        print_message("collapse, then %s: %s, t %.6f -> %.6f, %lld more collisions\n",
                      way == 0 ? "the TC model" : "rotation", gg_status_string(st), collapsed.time,
                      after.time, (long long)(after.collisions - collapsed.collisions));
        assert_gg_ok(st);
        assert_true(after.time > collapsed.time && after.collisions > collapsed.collisions);
        assert_gg_ok(gg_sim_validate(sim, NULL));
        assert_gg_ok(gg_sim_destroy(sim));
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_functions),
        cmocka_unit_test(test_constructors_and_aliases),
        cmocka_unit_test(test_result_names_with_status),
        cmocka_unit_test(test_reading_a_range_of_disks),
        cmocka_unit_test(test_collision_model_of_a_live_simulation),
        cmocka_unit_test(test_policy_switch_mid_run),
        cmocka_unit_test(test_collapse_left_by_a_new_model),
    };
    return cmocka_run_group_tests_name("contract", tests, NULL, NULL);
}
