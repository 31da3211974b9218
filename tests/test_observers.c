/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Observers: what they receive, batched or not, and what they may do. */
#include <stdlib.h>
#include <string.h>

#include "support/test_support.h"
#include "granulargas/measure.h"

static gg_config scene(void) {
    gg_config c = test_config();
    c.n_particles = 256;
    c.restitution = 0.5;
    c.mass = 1.5;
    return c;
}

typedef struct {
    gg_collision_event* events;
    int64_t count, capacity, calls;
} collision_store;

static int32_t store_collisions(void* user, const gg_sim* sim, const gg_collision_event* ev,
                                int64_t n) {
    (void)sim;
    collision_store* s = (collision_store*)user;
    for (int64_t k = 0; k < n && s->count < s->capacity; ++k) s->events[s->count++] = ev[k];
    s->calls++;
    return GG_CONTINUE;
}

static gg_observer_id observe(gg_sim* sim, void* user, int64_t batch, gg_collision_callback cb) {
    gg_observer_def def;
    gg_observer_id id = 0;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.user_data = user;
    def.batch_size = batch;
    assert_gg_ok(gg_sim_observe_collisions(sim, &def, cb, &id));
    assert_true(id > 0);
    return id;
}

/* Per-event and batched delivery carry the same events, and the events are
   consistent with the physics and with the simulation's own totals. */
static void test_batched_equals_per_event(void** state) {
    (void)state;
    const gg_config c = scene();
    gg_sim* a = create_sim(&c);
    gg_sim* b = create_sim(&c);
    collision_store sa = {test_calloc(40000, sizeof(gg_collision_event)), 0, 40000, 0};
    collision_store sb = {test_calloc(40000, sizeof(gg_collision_event)), 0, 40000, 0};
    observe(a, &sa, 1, store_collisions);
    observe(b, &sb, 1000, store_collisions);
    assert_gg_ok(gg_sim_advance_until(a, 20.0));
    assert_gg_ok(gg_sim_advance_until(b, 20.0));
    const gg_stats st = read_stats(a);
    assert_true(st.collisions > 2000 && st.collisions < 40000);
    assert_int_equal(sa.count, st.collisions);
    assert_int_equal(sb.count, st.collisions);
    assert_int_equal(sa.calls, st.collisions);
    assert_true(sb.calls <= st.collisions / 1000 + 1);
    assert_memory_equal(sa.events, sb.events, sizeof(gg_collision_event) * (size_t)sa.count);

    double total = 0.0, t_prev = 0.0;
    for (int64_t k = 0; k < sa.count; ++k) {
        const gg_collision_event* e = &sa.events[k];
        assert_true(e->time >= t_prev && e->time <= 20.0);
        t_prev = e->time;
        assert_true(e->i != e->j && e->i >= 0 && e->j >= 0 && e->i < 256 && e->j < 256);
        assert_true(e->x >= 0.0 && e->x < 1.0 && e->y >= 0.0 && e->y < 1.0);
        assert_true(e->normal_speed > 0.0);
        assert_rel_close(e->energy_dissipated,
                         0.25 * c.mass * (1.0 - c.restitution * c.restitution) * e->normal_speed *
                             e->normal_speed,
                         1e-14);
        total += e->energy_dissipated;
    }
    /* A custom measurement from the raw stream agrees with the built-in total. */
    assert_rel_close(total, st.energy_dissipated, 1e-12);
    test_free(sa.events);
    test_free(sb.events);
    assert_gg_ok(gg_sim_destroy(a));
    assert_gg_ok(gg_sim_destroy(b));
}

/* The contact point is the midpoint of the pair at the collision, read back
   through the interface from inside the callback. */
static int32_t check_midpoint(void* user, const gg_sim* sim, const gg_collision_event* ev,
                              int64_t n) {
    assert_int_equal(n, 1);
    double xy[512];
    assert_gg_ok(gg_sim_get_positions(sim, xy, 512));
    assert_true(read_stats(sim).time == ev->time);
    double d[2], mid[2];
    for (int k = 0; k < 2; ++k) {
        d[k] = xy[2 * ev->j + k] - xy[2 * ev->i + k];
        d[k] -= round(d[k]); /* minimum image, L = 1 */
        mid[k] = xy[2 * ev->i + k] + 0.5 * d[k];
        mid[k] -= floor(mid[k]);
    }
    const double dx = fabs(mid[0] - ev->x), dy = fabs(mid[1] - ev->y);
    assert_true(fmin(dx, 1.0 - dx) < 1e-12 && fmin(dy, 1.0 - dy) < 1e-12);
    assert_rel_close(hypot(d[0], d[1]), sim_diameter(sim), 1e-9);
    ++*(int*)user;
    return GG_CONTINUE;
}

static void test_contact_point(void** state) {
    (void)state;
    const gg_config c = scene();
    gg_sim* sim = create_sim(&c);
    int seen = 0;
    observe(sim, &seen, 1, check_midpoint);
    assert_gg_ok(gg_sim_advance_collisions(sim, 500));
    assert_int_equal(seen, 500);
    assert_gg_ok(gg_sim_destroy(sim));
}

typedef struct {
    int64_t seen, stop_after;
} stopper;

static int32_t stop_at(void* user, const gg_sim* sim, const gg_collision_event* ev, int64_t n) {
    (void)sim;
    (void)ev;
    stopper* s = (stopper*)user;
    s->seen += n;
    return s->seen >= s->stop_after ? GG_STOP : GG_CONTINUE;
}

/* A stop request ends the call at that collision; resuming is the same run. */
static void test_stop_and_resume(void** state) {
    (void)state;
    const gg_config c = scene();
    gg_sim* ref = create_sim(&c);
    assert_gg_ok(gg_sim_advance_until(ref, 3.0));
    gg_sim* sim = create_sim(&c);
    stopper s = {0, 100};
    const gg_observer_id id = observe(sim, &s, 1, stop_at);
    assert_int_equal(gg_sim_advance_until(sim, 3.0), GG_STOPPED);
    assert_int_equal(read_stats(sim).collisions, 100);
    assert_true(read_stats(sim).time < 3.0);
    assert_gg_ok(gg_sim_remove_observer(sim, id));
    assert_int_equal(gg_sim_remove_observer(sim, id), GG_ERR_NOT_FOUND);
    assert_gg_ok(gg_sim_advance_until(sim, 3.0));
    const gg_stats a = read_stats(ref), b = read_stats(sim);
    assert_memory_equal(&a, &b, sizeof a);

    /* Batched: the stop comes when the batch is delivered. */
    stopper sb = {0, 1};
    observe(sim, &sb, 64, stop_at);
    assert_int_equal(gg_sim_advance_until(sim, 100.0), GG_STOPPED);
    assert_int_equal(sb.seen, 64);
    assert_int_equal(read_stats(sim).collisions, b.collisions + 64);
    assert_gg_ok(gg_sim_destroy(ref));
    assert_gg_ok(gg_sim_destroy(sim));
}

typedef struct {
    gg_sim* sim;
    gg_observer_id self;
    int seen;
} remover;

static int32_t remove_self_after_ten(void* user, const gg_sim* sim, const gg_collision_event* ev,
                                     int64_t n) {
    (void)sim;
    (void)ev;
    remover* r = (remover*)user;
    r->seen += (int)n;
    if (r->seen == 10) assert_gg_ok(gg_sim_remove_observer(r->sim, r->self));
    return GG_CONTINUE;
}

static void test_remove_self(void** state) {
    (void)state;
    const gg_config c = scene();
    gg_sim* sim = create_sim(&c);
    remover r = {sim, 0, 0};
    r.self = observe(sim, &r, 1, remove_self_after_ten);
    collision_store other = {test_calloc(100, sizeof(gg_collision_event)), 0, 100, 0};
    observe(sim, &other, 1, store_collisions); /* still served after the removal */
    assert_gg_ok(gg_sim_advance_collisions(sim, 50));
    assert_int_equal(r.seen, 10);
    assert_int_equal(other.count, 50);
    assert_int_equal(gg_sim_remove_observer(sim, r.self), GG_ERR_NOT_FOUND);
    test_free(other.events);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* From a callback the simulation is read-only, and every refusal is clean. */
static int32_t misbehave(void* user, const gg_sim* csim, const gg_collision_event* ev, int64_t n) {
    (void)ev;
    (void)n;
    gg_sim* sim = *(gg_sim**)user;
    double v[512];
    gg_observer_def def;
    gg_observer_id id;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    assert_gg_ok(gg_sim_get_velocities(csim, GG_FRAME_COM, v, 512));
    assert_gg_ok(gg_sim_validate(csim, NULL));
    assert_int_equal(gg_sim_advance_time(sim, 1.0), GG_ERR_IN_CALLBACK);
    /* The message names the function called, not the one it uses inside. */
    assert_non_null(strstr(gg_sim_last_error(sim), "gg_sim_advance_time may not"));
    assert_null(strstr(gg_sim_last_error(sim), "advance_until"));
    assert_int_equal(gg_sim_advance_collisions(sim, 1), GG_ERR_IN_CALLBACK);
    assert_int_equal(gg_sim_advance_events(sim, 1), GG_ERR_IN_CALLBACK);
    assert_int_equal(gg_sim_set_velocities(sim, v, 512), GG_ERR_IN_CALLBACK);
    assert_int_equal(gg_sim_observe_collisions(sim, &def, misbehave, &id), GG_ERR_IN_CALLBACK);
    assert_int_equal(gg_sim_destroy(sim), GG_ERR_IN_CALLBACK);
    assert_non_null(strstr(gg_sim_last_error(sim), "gg_sim_destroy"));
    return GG_STOP;
}

static void test_forbidden_calls(void** state) {
    (void)state;
    const gg_config c = scene();
    gg_sim* sim = create_sim(&c);
    observe(sim, &sim, 1, misbehave);
    assert_int_equal(gg_sim_advance_until(sim, 5.0), GG_STOPPED);
    assert_int_equal(read_stats(sim).collisions, 1);
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));
}

static int32_t fail_with_seven(void* user, const gg_sim* sim, const gg_kick_event* ev, int64_t n) {
    (void)user;
    (void)sim;
    (void)ev;
    (void)n;
    return 7;
}

static void test_failing_callback(void** state) {
    (void)state;
    const gg_config c = scene();
    gg_sim* sim = create_sim(&c);
    gg_observer_def def;
    gg_observer_id id;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    assert_gg_ok(gg_sim_observe_kicks(sim, &def, fail_with_seven, &id));
    assert_int_equal(gg_sim_advance_until(sim, 1.0), GG_ERR_CALLBACK_FAILED);
    assert_non_null(strstr(gg_sim_last_error(sim), "returned 7"));
    assert_int_equal(read_stats(sim).kicks, 1);
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));
}

typedef struct {
    int count;
    double first, last;
    int ok;
} sample_log;

static int32_t log_sample(void* user, const gg_sim* sim, const gg_sample_event* ev) {
    sample_log* s = (sample_log*)user;
    const gg_stats st = read_stats(sim);
    if (st.time != ev->time || ev->index != s->count) s->ok = 0;
    if (s->count == 0) s->first = ev->time;
    s->last = ev->time;
    s->count++;
    return GG_CONTINUE;
}

static void test_samples(void** state) {
    (void)state;
    const gg_config c = scene();
    gg_sim* sim = create_sim(&c);
    sample_log s = {0, 0, 0, 1};
    gg_observer_def def;
    gg_observer_id id;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.user_data = &s;
    def.sample_interval = 0.1;
    def.sample_start = 0.5;
    assert_gg_ok(gg_sim_observe_samples(sim, &def, log_sample, &id));
    def.batch_size = 4;
    assert_int_equal(gg_sim_observe_samples(sim, &def, log_sample, &id), GG_ERR_OUT_OF_RANGE);
    def.batch_size = 1;
    def.sample_interval = 0.0;
    assert_int_equal(gg_sim_observe_samples(sim, &def, log_sample, &id), GG_ERR_OUT_OF_RANGE);
    def.sample_interval = 0.1;
    def.sample_start = -1.0;
    assert_int_equal(gg_sim_observe_samples(sim, &def, log_sample, &id), GG_ERR_OUT_OF_RANGE);
    def.struct_size = 8;
    assert_int_equal(gg_sim_observe_samples(sim, &def, log_sample, &id), GG_ERR_STRUCT_SIZE);
    assert_int_equal(gg_sim_observe_samples(sim, NULL, log_sample, &id), GG_ERR_NULL_POINTER);

    assert_gg_ok(gg_sim_advance_until(sim, 2.5));
    assert_true(s.ok);
    assert_int_equal(s.count, 21); /* 0.5, 0.6, ..., 2.5 */
    assert_true(s.first == 0.5);
    assert_rel_close(s.last, 2.5, 1e-15);
    assert_gg_ok(gg_sim_destroy(sim));
}


/* Every refusal of gg_sim_advance_time() names gg_sim_advance_time(). */
static void test_advance_time_messages_name_it(void** state) {
    (void)state;
    const gg_config c = scene();
    gg_sim* sim = create_sim(&c);
    const double bad[] = {-1.0, NAN, INFINITY};
    for (int k = 0; k < 3; ++k) {
        assert_int_not_equal(gg_sim_advance_time(sim, bad[k]), GG_OK);
        assert_ptr_equal(strstr(gg_sim_last_error(sim), "gg_sim_advance_time: duration"), gg_sim_last_error(sim));
        assert_ptr_equal(strstr(gg_last_error(), "gg_sim_advance_time: duration"), gg_last_error());
    }
    assert_gg_ok(gg_sim_destroy(sim));
}

/* The observers a measurement registers for itself are not the host's:
   gg_sim_remove_observer() refuses their ids, and the measurement's results
   are those of an untouched twin, bit for bit. */
static void test_measurement_observers_are_not_removable(void** state) {
    (void)state;
    const gg_config c = scene();
    gg_sim* sims[2] = {create_sim(&c), create_sim(&c)};
    gg_measure* m[2];
    gg_measure_def md;
    assert_gg_ok(gg_measure_def_default(&md, GG_MEASURE_COLLISION_RATE, sizeof md));
    for (int k = 0; k < 2; ++k) assert_gg_ok(gg_measure_create(sims[k], &md, &m[k]));
    /* The careless host removes ids it never received. */
    for (gg_observer_id id = 1; id <= 4; ++id) {
        assert_int_equal(gg_sim_remove_observer(sims[0], id), GG_ERR_NOT_FOUND);
        if (id <= 2) assert_non_null(strstr(gg_sim_last_error(sims[0]), "measurement"));
    }
    /* Its own observers stay removable. */
    collision_store store = {NULL, 0, 0, 0};
    const gg_observer_id own = observe(sims[0], &store, 8, store_collisions);
    assert_gg_ok(gg_sim_remove_observer(sims[0], own));
    double rate[2], count[2];
    for (int k = 0; k < 2; ++k) {
        assert_gg_ok(gg_sim_advance_until(sims[k], 3.0));
        assert_gg_ok(gg_measure_get_scalar(m[k], "rate", &rate[k]));
        int64_t n = 0;
        assert_gg_ok(gg_measure_get(m[k], "count", NULL, 0, &n));
        assert_true(n > 10);
        double* counts = test_calloc((size_t)n, sizeof(double));
        assert_gg_ok(gg_measure_get(m[k], "count", counts, n, &n));
        count[k] = counts[n - 1];
        test_free(counts);
    }
    assert_true(rate[0] == rate[1]);
    assert_true(count[0] == count[1]);
    /* Detaching removes them; the ids are then unknown, as any removed id. */
    assert_gg_ok(gg_measure_detach(m[0]));
    assert_int_equal(gg_sim_remove_observer(sims[0], 1), GG_ERR_NOT_FOUND);
    for (int k = 0; k < 2; ++k) {
        assert_gg_ok(gg_measure_destroy(m[k]));
        assert_gg_ok(gg_sim_destroy(sims[k]));
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_batched_equals_per_event),
        cmocka_unit_test(test_contact_point),
        cmocka_unit_test(test_stop_and_resume),
        cmocka_unit_test(test_remove_self),
        cmocka_unit_test(test_forbidden_calls),
        cmocka_unit_test(test_failing_callback),
        cmocka_unit_test(test_samples),
        cmocka_unit_test(test_advance_time_messages_name_it),
        cmocka_unit_test(test_measurement_observers_are_not_removable),
    };
    return cmocka_run_group_tests_name("observers", tests, NULL, NULL);
}
