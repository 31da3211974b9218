/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The measurement interface as a contract (life cycle, bad input, names,
   detached feeding) and the first two kinds, energy (Fig. 1) and collision
   rate (Fig. 2), against known answers, against the engine's own counters,
   and against a user's observer that recomputes them from the raw stream. */
#include <stdlib.h>
#include <string.h>

#include "support/measure_support.h"

static void test_defaults_and_bad_definitions(void** state) {
    (void)state;
    gg_measure_def d;
    assert_int_equal(gg_measure_def_default(NULL, GG_MEASURE_ENERGY, sizeof d), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_measure_def_default(&d, GG_MEASURE_ENERGY, sizeof d - 4), GG_ERR_STRUCT_SIZE);
    assert_int_equal(gg_measure_def_default(&d, 0, sizeof d), GG_ERR_OUT_OF_RANGE);
    assert_int_equal(gg_measure_def_default(&d, 1000, sizeof d), GG_ERR_OUT_OF_RANGE);
    for (int32_t k = GG_MEASURE_ENERGY; k <= GG_MEASURE_PLACE_WINDOWS; ++k) {
        assert_gg_ok(gg_measure_def_default(&d, k, sizeof d));
        assert_int_equal(d.kind, k);
        assert_int_equal(d.struct_size, sizeof d);
        assert_true(isnan(d.start) && isinf(d.stop) && d.blocks >= 2);
    }

    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_until(sim, 1.0));
    gg_measure* m = NULL;
    int n = 0;
#define CASE(body, status)                                   \
    do {                                                     \
        d = def_of(GG_MEASURE_ENERGY);                       \
        body;                                                \
        assert_int_equal(gg_measure_create(sim, &d, &m), status); \
        assert_null(m);                                      \
        assert_true(strlen(gg_last_error()) > 10);           \
        ++n;                                                 \
    } while (0)
    CASE(d.interval = 0, GG_ERR_OUT_OF_RANGE);
    CASE(d.interval = INFINITY, GG_ERR_NOT_FINITE);
    CASE(d.start = 0.5, GG_ERR_OUT_OF_RANGE); /* in the past */
    CASE((d.start = 3, d.stop = 2), GG_ERR_OUT_OF_RANGE);
    CASE(d.stop = NAN, GG_ERR_NOT_FINITE);
    CASE(d.blocks = 1, GG_ERR_OUT_OF_RANGE);
    CASE(d.frame = 7, GG_ERR_OUT_OF_RANGE);
    CASE((d.fit_min = 2, d.fit_max = 1), GG_ERR_INVALID_ARGUMENT);
    CASE(d.struct_size = 8, GG_ERR_STRUCT_SIZE);
    CASE(d.kind = 99, GG_ERR_OUT_OF_RANGE);
#undef CASE
    assert_int_equal(n, 10);
    d = def_of(GG_MEASURE_ENERGY);
    assert_int_equal(gg_measure_create(NULL, &d, &m), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_measure_create(sim, NULL, &m), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_measure_create(sim, &d, NULL), GG_ERR_NULL_POINTER);
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_results_by_name(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    gg_measure_def d = def_of(GG_MEASURE_ENERGY);
    gg_measure* m = create_measure(sim, &d);

    int64_t count = 0;
    assert_gg_ok(gg_measure_result_count(m, &count));
    assert_true(count >= 3);
    int found_energy = 0, found_cost = 0;
    for (int64_t k = 0; k < count; ++k) {
        const char* name = gg_measure_result_name(m, k);
        assert_non_null(name);
        found_energy += strcmp(name, "energy") == 0;
        found_cost += strcmp(name, "callback_seconds") == 0;
    }
    assert_int_equal(found_energy, 1);
    assert_int_equal(found_cost, 1);
    assert_null(gg_measure_result_name(m, count));
    assert_null(gg_measure_result_name(m, -1));

    /* Nothing sampled yet but t = 0: a fit is not possible and says so. */
    double v;
    assert_int_equal(gg_measure_get_scalar(m, "tau", &v), GG_ERR_NOT_ENOUGH_DATA);
    assert_non_null(strstr(gg_last_error(), "tau"));
    assert_int_equal(gg_measure_get_scalar(m, "no such result", &v), GG_ERR_NOT_FOUND);

    assert_gg_ok(gg_sim_advance_until(sim, 1.0));
    int64_t len = 0;
    assert_gg_ok(gg_measure_get(m, "energy", NULL, 0, &len));
    assert_int_equal(len, 11); /* t = 0, 0.1, ..., 1.0 */
    double small[3];
    assert_int_equal(gg_measure_get(m, "energy", small, 3, &len), GG_ERR_ARRAY_LENGTH);
    assert_int_equal(len, 11);
    assert_int_equal(gg_measure_get_scalar(m, "energy", &v), GG_ERR_ARRAY_LENGTH);
    assert_true(get_scalar(m, "callback_seconds") >= 0);

    /* Detach: no more samples; reset: nothing left. */
    assert_gg_ok(gg_measure_detach(m));
    assert_gg_ok(gg_measure_detach(m));
    assert_gg_ok(gg_sim_advance_until(sim, 2.0));
    assert_gg_ok(gg_measure_get(m, "energy", NULL, 0, &len));
    assert_int_equal(len, 11);
    assert_gg_ok(gg_measure_reset(m));
    assert_gg_ok(gg_measure_get(m, "energy", NULL, 0, &len));
    assert_int_equal(len, 0);
    assert_gg_ok(gg_measure_destroy(m));

    /* A measurement outlives its simulation with its data. */
    assert_gg_ok(gg_measure_create(sim, &d, &m));
    assert_gg_ok(gg_sim_advance_until(sim, 2.5));
    assert_gg_ok(gg_sim_destroy(sim));
    assert_gg_ok(gg_measure_get(m, "energy", NULL, 0, &len));
    assert_int_equal(len, 6);
    assert_int_equal(gg_measure_feed_sample(m, 3.0, small, small, 2), GG_ERR_INVALID_ARGUMENT);
    assert_gg_ok(gg_measure_destroy(m));
    assert_gg_ok(gg_measure_destroy(NULL));
    assert_int_equal(gg_measure_detach(NULL), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_measure_reset(NULL), GG_ERR_NULL_POINTER);
}

/* Observers may read results but not create, reset or destroy. */
typedef struct {
    gg_measure* m;
    gg_status create, destroy, reset;
    int64_t len;
} in_callback_probe;

static int32_t probe_sample(void* user, const gg_sim* sim, const gg_sample_event* s) {
    (void)s;
    in_callback_probe* p = user;
    gg_measure_def d = def_of(GG_MEASURE_ENERGY);
    gg_measure* other = NULL;
    p->create = gg_measure_create((gg_sim*)sim, &d, &other);
    p->destroy = gg_measure_destroy(p->m);
    p->reset = gg_measure_reset(p->m);
    gg_measure_get(p->m, "energy", NULL, 0, &p->len);
    return GG_CONTINUE;
}

static void test_calls_from_callbacks(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 32;
    gg_sim* sim = create_sim(&c);
    in_callback_probe p = {0};
    gg_measure_def d = def_of(GG_MEASURE_ENERGY);
    assert_gg_ok(gg_measure_create(sim, &d, &p.m));
    gg_observer_def od;
    assert_gg_ok(gg_observer_def_default(&od, sizeof od));
    od.user_data = &p;
    od.sample_interval = 0.25;
    gg_observer_id id;
    assert_gg_ok(gg_sim_observe_samples(sim, &od, probe_sample, &id));
    assert_gg_ok(gg_sim_advance_until(sim, 0.5));
    assert_int_equal(p.create, GG_ERR_IN_CALLBACK);
    assert_int_equal(p.destroy, GG_ERR_IN_CALLBACK);
    assert_int_equal(p.reset, GG_ERR_IN_CALLBACK);
    assert_int_equal(p.len, 6); /* the energy observer was registered first */
    assert_gg_ok(gg_measure_destroy(p.m));
    assert_gg_ok(gg_sim_destroy(sim));
}

/* Known answer: E(t) = E_inf + A exp(-t / tau) exactly, fed as samples in
   which every disk has the speed that gives that energy. The fit must find
   the parameters to round-off (tolerance 1e-9 relative: the data carry
   errors of a few ulps from the square root). */
static void test_energy_fit_of_an_exact_exponential(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 16;
    c.mass = 2.0;
    gg_measure_def d = def_of(GG_MEASURE_ENERGY);
    gg_measure* m = NULL;
    assert_gg_ok(gg_measure_create_detached(&c, &d, &m));
    const double e_inf = 1.21e-3, a = 4.42e-4, tau = 2.63;
    double xy[32], v[32];
    for (int k = 0; k < 32; ++k) xy[k] = 0.5;
    for (int s = 0; s < 200; ++s) {
        const double t = 0.1 * s;
        const double e = e_inf + a * exp(-t / tau);
        for (int k = 0; k < 32; ++k) v[k] = (k % 2) ? 0.0 : sqrt(2.0 * e / c.mass);
        assert_gg_ok(gg_measure_feed_sample(m, t, xy, v, 32));
    }
    assert_true(fabs(get_scalar(m, "E_inf") / e_inf - 1) < 1e-9);
    assert_true(fabs(get_scalar(m, "A") / a - 1) < 1e-9);
    assert_true(fabs(get_scalar(m, "tau") / tau - 1) < 1e-9);
    assert_true(get_scalar(m, "tau_error") < 1e-9 * tau);
    assert_true(get_scalar(m, "fit_residual_rms") < 1e-10 * e_inf);
    /* A sample outside the box is refused, length checked. */
    xy[3] = 1.0;
    assert_int_equal(gg_measure_feed_sample(m, 30.0, xy, v, 32), GG_ERR_OUTSIDE_BOX);
    assert_int_equal(gg_measure_feed_sample(m, 30.0, xy, v, 30), GG_ERR_ARRAY_LENGTH);
    gg_collision_event ev = {0};
    assert_gg_ok(gg_measure_feed_collisions(m, &ev, 1)); /* energy ignores collisions */
    assert_gg_ok(gg_measure_destroy(m));
}

/* Known answer: collisions at a steady rate lambda, sampled at unit
   intervals, give gamma = lambda exactly and zero block error. */
static void test_collision_rate_of_a_steady_stream(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 10;
    gg_measure_def d = def_of(GG_MEASURE_COLLISION_RATE);
    gg_measure* m = NULL;
    assert_gg_ok(gg_measure_create_detached(&c, &d, &m));
    double xy[20] = {0}, v[20] = {0};
    gg_collision_event ev[250];
    memset(ev, 0, sizeof ev);
    assert_gg_ok(gg_measure_feed_sample(m, 0.0, xy, v, 20));
    for (int s = 1; s <= 64; ++s) {
        for (int k = 0; k < 250; ++k) ev[k].time = (s - 1) + (k + 0.5) / 250.0;
        assert_gg_ok(gg_measure_feed_collisions(m, ev, 250));
        assert_gg_ok(gg_measure_feed_sample(m, (double)s, xy, v, 20));
    }
    assert_true(get_scalar(m, "rate") == 250.0);
    assert_true(get_scalar(m, "rate_error") == 0.0);
    assert_true(get_scalar(m, "rate_per_particle") == 50.0);
    int64_t n = 0;
    double* count = get_array(m, "count", &n);
    assert_int_equal(n, 65);
    assert_true(count[64] == 64 * 250.0);
    test_free(count);
    assert_gg_ok(gg_measure_destroy(m));
}

/* A user's observers recompute the built-in energy and collision count from
   the raw streams; agreement is bitwise (same frame, same summation order). */
typedef struct {
    const gg_config* c;
    double* energy;
    int n;
    double* v;
} user_energy;

static int32_t user_energy_sample(void* user, const gg_sim* sim, const gg_sample_event* s) {
    (void)s;
    user_energy* u = user;
    const int64_t len = 2 * u->c->n_particles;
    if (gg_sim_get_velocities(sim, GG_FRAME_COM, u->v, len) != GG_OK) return 2;
    double sum = 0;
    for (int64_t k = 0; k < len; ++k) sum += u->v[k] * u->v[k];
    u->energy[u->n++] = 0.5 * u->c->mass * sum / (double)u->c->n_particles;
    return GG_CONTINUE;
}

static int32_t user_count(void* user, const gg_sim* sim, const gg_collision_event* e, int64_t n) {
    (void)sim;
    (void)e;
    *(int64_t*)user += n;
    return GG_CONTINUE;
}

static void test_user_observer_agrees_exactly(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 256;
    c.mass = 2.0;
    c.seed = 7;
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_until(sim, 0.35));
    gg_measure_def d = def_of(GG_MEASURE_ENERGY);
    d.interval = 0.05;
    gg_measure* energy = create_measure(sim, &d);
    d = def_of(GG_MEASURE_COLLISION_RATE);
    d.interval = 0.05;
    gg_measure* rate = create_measure(sim, &d);

    user_energy u = {&c, calloc(200, sizeof(double)), 0, calloc(512, sizeof(double))};
    int64_t collisions = 0;
    gg_observer_def od;
    assert_gg_ok(gg_observer_def_default(&od, sizeof od));
    od.user_data = &u;
    od.sample_interval = 0.05;
    gg_observer_id id;
    assert_gg_ok(gg_sim_observe_samples(sim, &od, user_energy_sample, &id));
    od.user_data = &collisions;
    assert_gg_ok(gg_sim_observe_collisions(sim, &od, user_count, &id));
    assert_gg_ok(gg_sim_advance_until(sim, 5.35));

    int64_t n = 0;
    double* e = get_array(energy, "energy", &n);
    assert_int_equal(n, u.n);
    assert_int_equal(n, 101);
    for (int64_t k = 0; k < n; ++k) assert_true(e[k] == u.energy[k]);
    double* count = get_array(rate, "count", &n);
    assert_true(count[n - 1] == (double)collisions);
    assert_true(collisions > 300); /* about 580 */
    test_free(e);
    test_free(count);
    free(u.energy);
    free(u.v);
    assert_gg_ok(gg_measure_destroy(energy));
    assert_gg_ok(gg_measure_destroy(rate));
    assert_gg_ok(gg_sim_destroy(sim));
}

/* Physics, the paper's Fig. 1 system (N = 1024, phi = 0.16, R = 0.8,
   dV = 0.001, T = 0.002, m = 2): the steady energy per particle is
   1.2009e-3 +- 2.7e-6 (test_driven, six independent runs); the paper has
   1.21e-3. One run of 40 time units after 10 of transient must agree with
   that to 4 % (about 3 of its own block errors, which are optimistic for
   the slow fluctuations test_driven documents), and its rate error must be
   below 2 % of the rate. */
static void test_fig1_steady_energy_and_rate(void** state) {
    (void)state;
    gg_config c = test_config();
    c.mass = 2.0;
    c.seed = 11;
    gg_sim* sim = create_sim(&c);
    gg_measure_def d = def_of(GG_MEASURE_ENERGY);
    d.fit_min = 10.0;
    gg_measure* energy = create_measure(sim, &d);
    d = def_of(GG_MEASURE_COLLISION_RATE);
    d.start = 10.0;
    gg_measure* rate = create_measure(sim, &d);
    gg_stats st = {.struct_size = sizeof st};
    assert_gg_ok(gg_sim_advance_until(sim, 10.0));
    assert_gg_ok(gg_sim_get_stats(sim, &st));
    const int64_t before = st.collisions;
    assert_gg_ok(gg_sim_advance_until(sim, 50.0));
    assert_gg_ok(gg_sim_get_stats(sim, &st));

    const double mean = get_scalar(energy, "mean");
    assert_true(fabs(mean / 1.2009e-3 - 1) < 0.04);
    assert_true(get_scalar(energy, "mean_error") < 0.02 * mean);
    /* The count at the last sample (t = 50) is the engine's own count. */
    int64_t n = 0;
    double* count = get_array(rate, "count", &n);
    assert_int_equal(n, 401);
    assert_true(count[n - 1] == (double)(st.collisions - before));
    const double gamma = get_scalar(rate, "rate");
    assert_true(fabs(gamma * 40.0 / (double)(st.collisions - before) - 1) < 1e-12);
    assert_true(get_scalar(rate, "rate_error") < 0.02 * gamma);
    test_free(count);
    assert_gg_ok(gg_measure_destroy(energy));
    assert_gg_ok(gg_measure_destroy(rate));
    assert_gg_ok(gg_sim_destroy(sim));
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults_and_bad_definitions),
        cmocka_unit_test(test_results_by_name),
        cmocka_unit_test(test_calls_from_callbacks),
        cmocka_unit_test(test_energy_fit_of_an_exact_exponential),
        cmocka_unit_test(test_collision_rate_of_a_steady_stream),
        cmocka_unit_test(test_user_observer_agrees_exactly),
        cmocka_unit_test(test_fig1_steady_energy_and_rate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
