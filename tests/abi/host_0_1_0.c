/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A host compiled against the 0.1.0 headers (tests/abi/v0_1_0, and nothing
   else) and run against the library of this tree, without recompiling
   anything in between: every struct it passes has 0.1.0's size, and every
   struct the library writes for it must end where 0.1.0's ends. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "granulargas/measure.h"

#if GG_VERSION_NUMBER != 100
#error "this host must see the 0.1.0 headers"
#endif

#define assert_gg_ok(call)                                                                     \
    do {                                                                                       \
        gg_status st_ = (call);                                                                \
        if (st_ != GG_OK) fail_msg("%s -> %s: %s", #call, gg_status_string(st_), gg_last_error()); \
    } while (0)

/* A struct of 0.1.0 inside a larger buffer whose tail must stay untouched. */
enum { kGuard = 64, kCanary = 0xa5 };

static void fill_canary(unsigned char* p, size_t n) { memset(p, kCanary, n); }
static int canary_intact(const unsigned char* p, size_t n) {
    for (size_t k = 0; k < n; ++k)
        if (p[k] != kCanary) return 0;
    return 1;
}

static gg_sim* make_sim(void) {
    gg_config c;
    assert_gg_ok(gg_config_default(&c, sizeof c));
    assert_int_equal(c.struct_size, 128);
    c.n_particles = 256;
    c.restitution = 0.3;
    gg_sim* sim = NULL;
    assert_gg_ok(gg_sim_create(&c, &sim));
    return sim;
}

static void test_library_is_newer(void** state) {
    (void)state;
    print_message("0.1.0 host against library %s\n", gg_version_string());
    assert_true(gg_version() > GG_VERSION_NUMBER);
    assert_true(gg_version() / 10000 == GG_VERSION_MAJOR); /* same SONAME */
}

static void test_output_structs_end_where_they_did(void** state) {
    (void)state;
    gg_sim* sim = make_sim();
    assert_gg_ok(gg_sim_advance_time(sim, 1.0));

    unsigned char buf[sizeof(gg_stats) + kGuard];
    fill_canary(buf, sizeof buf);
    gg_stats* s = (gg_stats*)buf;
    s->struct_size = sizeof(gg_stats);
    assert_int_equal(sizeof(gg_stats), 112);
    assert_gg_ok(gg_sim_get_stats(sim, s));
    assert_true(canary_intact(buf + sizeof(gg_stats), kGuard));
    assert_int_equal(s->struct_size, sizeof(gg_stats));
    assert_true(s->collisions > 50 && s->kicks >= 499 && s->kicks <= 500);
    assert_int_equal(s->events, s->collisions + s->kicks);

    unsigned char cbuf[sizeof(gg_config) + kGuard];
    fill_canary(cbuf, sizeof cbuf);
    gg_config* c = (gg_config*)cbuf;
    c->struct_size = sizeof(gg_config);
    assert_gg_ok(gg_sim_get_config(sim, c));
    assert_true(canary_intact(cbuf + sizeof(gg_config), kGuard));
    assert_int_equal(c->n_particles, 256);

    /* A size no release had is refused, with the sizes that would do. */
    s->struct_size = sizeof(gg_stats) + 4;
    assert_int_equal(gg_sim_get_stats(sim, s), GG_ERR_STRUCT_SIZE);
    assert_non_null(strstr(gg_last_error(), "112"));
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_defaults_fill_only_the_callers_struct(void** state) {
    (void)state;
    unsigned char buf[sizeof(gg_measure_def) + kGuard];
    fill_canary(buf, sizeof buf);
    assert_gg_ok(gg_config_default((gg_config*)buf, sizeof(gg_config)));
    assert_true(canary_intact(buf + sizeof(gg_config), kGuard));
    fill_canary(buf, sizeof buf);
    assert_gg_ok(gg_observer_def_default((gg_observer_def*)buf, sizeof(gg_observer_def)));
    assert_true(canary_intact(buf + sizeof(gg_observer_def), kGuard));
    fill_canary(buf, sizeof buf);
    assert_gg_ok(gg_measure_def_default((gg_measure_def*)buf, GG_MEASURE_ENERGY, sizeof(gg_measure_def)));
    assert_true(canary_intact(buf + sizeof(gg_measure_def), kGuard));
}

typedef struct {
    double dissipated;
    int64_t count;
} tally;

static int32_t add_up(void* user, const gg_sim* sim, const gg_collision_event* ev, int64_t n) {
    (void)sim;
    tally* t = (tally*)user;
    for (int64_t k = 0; k < n; ++k) {
        if (!(ev[k].normal_speed > 0.0) || ev[k].i == ev[k].j) return 99;
        t->dissipated += ev[k].energy_dissipated;
    }
    t->count += n;
    return GG_CONTINUE;
}

/* Events arrive in 0.1.0's layout: a stride of 56 bytes, fields in place. */
static void test_events_keep_their_layout(void** state) {
    (void)state;
    assert_int_equal(sizeof(gg_collision_event), 56);
    gg_sim* sim = make_sim();
    gg_observer_def def;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    tally t = {0.0, 0};
    def.user_data = &t;
    def.batch_size = 333;
    gg_observer_id id;
    assert_gg_ok(gg_sim_observe_collisions(sim, &def, add_up, &id));
    assert_gg_ok(gg_sim_advance_time(sim, 2.0));
    gg_stats s;
    s.struct_size = sizeof s;
    assert_gg_ok(gg_sim_get_stats(sim, &s));
    assert_int_equal(t.count, s.collisions);
    assert_true(fabs(t.dissipated - s.energy_dissipated) <= 1e-12 * s.energy_dissipated);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* Checkpoints, measurements and fits through their 0.1.0 names and sizes. */
static void test_the_rest_of_the_interface(void** state) {
    (void)state;
    gg_sim* sim = make_sim();
    gg_measure_def md;
    assert_gg_ok(gg_measure_def_default(&md, GG_MEASURE_COLLISION_RATE, sizeof md));
    md.interval = 0.1;
    gg_measure* m = NULL;
    assert_gg_ok(gg_measure_create(sim, &md, &m));
    assert_gg_ok(gg_sim_advance_time(sim, 2.0));
    int64_t size = 0;
    assert_gg_ok(gg_sim_checkpoint_size(sim, &size));
    unsigned char* bytes = malloc((size_t)size);
    assert_non_null(bytes);
    assert_gg_ok(gg_sim_save_buffer(sim, bytes, size, NULL));
    gg_sim* copy = NULL;
    assert_gg_ok(gg_sim_load_buffer(bytes, size, &copy));
    free(bytes);
    assert_gg_ok(gg_sim_advance_time(sim, 1.0));
    assert_gg_ok(gg_sim_advance_time(copy, 1.0));
    gg_stats a, b;
    a.struct_size = b.struct_size = sizeof a;
    assert_gg_ok(gg_sim_get_stats(sim, &a));
    assert_gg_ok(gg_sim_get_stats(copy, &b));
    assert_memory_equal(&a, &b, sizeof a);
    double rate = 0.0;
    assert_gg_ok(gg_measure_get_scalar(m, "rate", &rate));
    assert_true(rate > 0.0);
    assert_non_null(gg_measure_result_name(m, 0));
    assert_gg_ok(gg_measure_destroy(m));

    const double x[] = {1, 2, 4, 8}, y[] = {3, 6.1, 11.9, 24.2};
    unsigned char fbuf[sizeof(gg_fit) + kGuard];
    fill_canary(fbuf, sizeof fbuf);
    gg_fit* fit = (gg_fit*)fbuf;
    fit->struct_size = sizeof(gg_fit);
    assert_gg_ok(gg_fit_power_law(x, y, NULL, 4, fit));
    assert_true(canary_intact(fbuf + sizeof(gg_fit), kGuard));
    assert_true(fabs(fit->params[1] - 1.0) < 0.05);

    /* Status values keep their meaning. */
    gg_config c;
    assert_gg_ok(gg_config_default(&c, sizeof c));
    c.n_particles = 1;
    c.drive = GG_DRIVE_NONE;
    gg_sim* lone = NULL;
    assert_gg_ok(gg_sim_create(&c, &lone));
    assert_int_equal(gg_sim_advance_collisions(lone, 1), GG_ERR_NO_EVENTS);
    assert_gg_ok(gg_sim_destroy(lone));
    assert_gg_ok(gg_sim_destroy(copy));
    assert_gg_ok(gg_sim_destroy(sim));
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_library_is_newer),
        cmocka_unit_test(test_output_structs_end_where_they_did),
        cmocka_unit_test(test_defaults_fill_only_the_callers_struct),
        cmocka_unit_test(test_events_keep_their_layout),
        cmocka_unit_test(test_the_rest_of_the_interface),
    };
    return cmocka_run_group_tests_name("host built against 0.1.0", tests, NULL, NULL);
}
