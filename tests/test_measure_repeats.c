/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Immediate same-pair repeats (GG_MEASURE_REPEATS and the repeat_window
   option of every kind that takes collisions), the windowed places of
   Figs. 3 and 4 (GG_MEASURE_PLACE_WINDOWS), the centre-of-mass walk of the
   tracers kind, and the rule that a relaxation fit which does not describe
   its data is no number. Known answers are fed to detached measurements;
   real runs are checked against the engine's own count of repeats and
   against the test's own detector in a user observer. */
#include <stdlib.h>
#include <string.h>

#include "support/measure_support.h"

static gg_measure* detached_with(const gg_config* c, const gg_measure_def* d) {
    gg_measure* m = NULL;
    assert_gg_ok(gg_measure_create_detached(c, d, &m));
    return m;
}

static gg_collision_event collision(double t, int64_t i, int64_t j, double de) {
    gg_collision_event e;
    memset(&e, 0, sizeof e);
    e.time = t;
    e.i = i;
    e.j = j;
    e.x = 0.25;
    e.y = 0.75;
    e.normal_speed = 1;
    e.energy_dissipated = de;
    return e;
}

/* The stream every known-answer test uses: 7 collisions, 2 immediate repeats.
     t = 1          0-1                 new pair
     t = 1 + 1e-12  0-1  repeat         (dt 1e-12)
     t = 1 + 2e-12  0-1  repeat         (a chain of 2)
     t = 2          0-1                 same pair, dt ~ 1: a recollision, not a repeat
     t = 2.5        2-3                 new pair
     t = 3          0-2                 new partners
     t = 3 + 2e-3   0-2                 same pair, dt 2e-3: a recollision */
static const int64_t kStreamLength = 7;
static void stream(gg_collision_event* ev) {
    ev[0] = collision(1.0, 0, 1, 1.0);
    ev[1] = collision(1.0 + 1e-12, 1, 0, 2.0);
    ev[2] = collision(1.0 + 2e-12, 0, 1, 3.0);
    ev[3] = collision(2.0, 0, 1, 1.0);
    ev[4] = collision(2.5, 2, 3, 1.0);
    ev[5] = collision(3.0, 0, 2, 1.0);
    ev[6] = collision(3.0 + 2e-3, 2, 0, 1.0);
}

static gg_config small_config(void) {
    gg_config c = test_config();
    c.n_particles = 16;
    c.area_fraction = 0.1;
    return c;
}

static void feed_stream(gg_measure* m) {
    gg_collision_event ev[7];
    stream(ev);
    assert_gg_ok(gg_measure_feed_collisions(m, ev, kStreamLength));
}

static void feed_empty_sample(gg_measure* m, const gg_config* c, double t) {
    const int64_t n2 = 2 * c->n_particles;
    double* xy = (double*)test_calloc((size_t)n2, sizeof(double));
    double* v = (double*)test_calloc((size_t)n2, sizeof(double));
    for (int64_t k = 0; k < n2; ++k) xy[k] = 0.5;
    assert_gg_ok(gg_measure_feed_sample(m, t, xy, v, n2));
    test_free(xy);
    test_free(v);
}

static void test_repeats_known_answer(void** state) {
    (void)state;
    const gg_config c = small_config();
    gg_measure_def d = def_of(GG_MEASURE_REPEATS);
    assert_true(d.repeat_window == 1e-9);
    gg_measure* m = detached_with(&c, &d);
    feed_empty_sample(m, &c, 0.5);
    feed_stream(m);
    feed_empty_sample(m, &c, 4.5);
    assert_true(get_scalar(m, "collisions") == 7);
    assert_true(get_scalar(m, "repeats") == 2);
    assert_true(get_scalar(m, "repeat_fraction") == 2.0 / 7.0);
    assert_true(get_scalar(m, "repeat_dissipated_fraction") == 5.0 / 10.0);
    assert_true(get_scalar(m, "rate") == 7.0 / 4.0);
    assert_true(get_scalar(m, "rate_without_repeats") == 5.0 / 4.0);
    /* Five collisions are not repeats: the first is followed by 2 repeats,
       the four others by none. */
    int64_t n;
    double* chains = get_array(m, "chain_lengths", &n);
    assert_int_equal(n, 65);
    assert_true(chains[0] == 4 && chains[2] == 1);
    double total = 0;
    for (int64_t k = 0; k < n; ++k) total += chains[k];
    assert_true(total == 5);
    test_free(chains);
    /* Recollisions: dt = 1 - 2e-12 (decade 10^-1) and 2e-3 (decade 10^-3). */
    int64_t ne;
    double* edges = get_array(m, "recollision_log10_dt", &ne);
    double* counts = get_array(m, "recollision_counts", &n);
    assert_int_equal(ne, n);
    double all = 0;
    for (int64_t k = 0; k < n; ++k) {
        all += counts[k];
        if (edges[k] == -1 || edges[k] == -3) assert_true(counts[k] == 1);
    }
    assert_true(all == 2);
    test_free(edges);
    test_free(counts);
    gg_measure_destroy(m);
}

/* Every kind that takes collisions leaves the repeats out with
   repeat_window > 0, and keeps them with the default 0 (and with a 0.2
   caller's struct, which has no such field). */
static void test_repeat_window_option(void** state) {
    (void)state;
    const gg_config c = small_config();
    gg_measure_def d = def_of(GG_MEASURE_DISSIPATED_ENERGY);
    assert_true(d.repeat_window == 0);
    gg_measure* all = detached_with(&c, &d);
    d.repeat_window = 1e-9;
    gg_measure* left_out = detached_with(&c, &d);
    gg_measure_def old = def_of(GG_MEASURE_DISSIPATED_ENERGY);
    old.repeat_window = 1e-9; /* beyond a 0.2 struct: not read */
    old.struct_size = 144;
    gg_measure* old_size = detached_with(&c, &old);
    feed_stream(all);
    feed_stream(left_out);
    feed_stream(old_size);
    assert_true(get_scalar(all, "collisions") == 7);
    assert_true(get_scalar(left_out, "collisions") == 5);
    assert_true(get_scalar(left_out, "total_dissipated") == 5);
    assert_true(get_scalar(old_size, "collisions") == 7);
    gg_measure_destroy(all);
    gg_measure_destroy(left_out);
    gg_measure_destroy(old_size);

    d = def_of(GG_MEASURE_COLLISION_RATE);
    d.repeat_window = 1e-9;
    d.blocks = 2;
    gg_measure* rate = detached_with(&c, &d);
    feed_empty_sample(rate, &c, 0.5);
    feed_stream(rate);
    feed_empty_sample(rate, &c, 4.5);
    int64_t n;
    double* count = get_array(rate, "count", &n);
    assert_int_equal(n, 2);
    assert_true(count[1] == 5);
    test_free(count);
    gg_measure_destroy(rate);

    /* A disk index outside [0, N) in fed data is never a repeat. */
    d = def_of(GG_MEASURE_DISSIPATED_ENERGY);
    d.repeat_window = 1.0;
    gg_measure* odd = detached_with(&c, &d);
    gg_collision_event ev[2] = {collision(1, 0, 99, 1), collision(1, 0, 99, 1)};
    assert_gg_ok(gg_measure_feed_collisions(odd, ev, 2));
    assert_true(get_scalar(odd, "collisions") == 2);
    gg_measure_destroy(odd);
}

static void test_repeat_window_refused(void** state) {
    (void)state;
    const gg_config c = small_config();
    gg_measure_def d = def_of(GG_MEASURE_DISSIPATION_PLACES);
    gg_measure* m = NULL;
    d.repeat_window = -1;
    assert_int_equal(gg_measure_create_detached(&c, &d, &m), GG_ERR_OUT_OF_RANGE);
    assert_string_equal(gg_last_error_field(), "repeat_window");
    d.repeat_window = NAN;
    assert_int_equal(gg_measure_create_detached(&c, &d, &m), GG_ERR_NOT_FINITE);
    assert_string_equal(gg_last_error_field(), "repeat_window");
    d = def_of(GG_MEASURE_REPEATS);
    d.repeat_window = 0;
    assert_int_equal(gg_measure_create_detached(&c, &d, &m), GG_ERR_OUT_OF_RANGE);
    assert_string_equal(gg_last_error_field(), "repeat_window");
    assert_null(m);
}

/* The test's own detector of the stream, in a user observer. */
typedef struct {
    int64_t* partner;
    double* last;
    int64_t collisions, repeats;
} own_detector;

static int32_t count_repeats(void* user, const gg_sim* sim, const gg_collision_event* ev, int64_t n) {
    (void)sim;
    own_detector* o = (own_detector*)user;
    for (int64_t k = 0; k < n; ++k) {
        const int64_t i = ev[k].i, j = ev[k].j;
        if (o->partner[i] == j && o->partner[j] == i && ev[k].time - o->last[i] <= 1e-9) ++o->repeats;
        ++o->collisions;
        o->partner[i] = j;
        o->partner[j] = i;
        o->last[i] = o->last[j] = ev[k].time;
    }
    return GG_CONTINUE;
}

/* R = 0.1, rotating anyway: about 30 % of the collisions are immediate
   repeats. The kind counts what the test's own detector counts, to the
   collision; the engine's flag (gg_stats::repeat_collisions) agrees but for
   pairs whose first collision the measurement saw was already a repeat. */
static void test_repeats_in_a_run(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 256;
    c.restitution = 0.1;
    c.mass = 2;
    c.seed = 3;
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_until(sim, 10.0));
    const gg_stats s0 = read_stats(sim);
    gg_measure_def d = def_of(GG_MEASURE_REPEATS);
    gg_measure* rep = create_measure(sim, &d);
    d = def_of(GG_MEASURE_DISSIPATED_ENERGY);
    d.repeat_window = 1e-9;
    gg_measure* de = create_measure(sim, &d);
    own_detector o = {(int64_t*)test_malloc(sizeof(int64_t) * 256), (double*)test_malloc(sizeof(double) * 256), 0, 0};
    for (int k = 0; k < 256; ++k) {
        o.partner[k] = -1;
        o.last[k] = 0;
    }
    gg_observer_def od;
    assert_gg_ok(gg_observer_def_default(&od, sizeof od));
    od.user_data = &o;
    gg_observer_id id;
    assert_gg_ok(gg_sim_observe_collisions(sim, &od, count_repeats, &id));
    assert_gg_ok(gg_sim_advance_until(sim, 30.0));
    const gg_stats s1 = read_stats(sim);
    const double repeats = get_scalar(rep, "repeats"), collisions = get_scalar(rep, "collisions");
    const double engine = (double)(s1.repeat_collisions - s0.repeat_collisions);
    print_message("repeats: %.0f of %.0f collisions (the engine flagged %.0f); rate %.1f, without %.1f\n", repeats,
                  collisions, engine, get_scalar(rep, "rate"), get_scalar(rep, "rate_without_repeats"));
    assert_true(collisions == (double)(s1.collisions - s0.collisions));
    assert_true(repeats == (double)o.repeats && collisions == (double)o.collisions);
    assert_true(repeats > 0.2 * collisions && repeats < 0.4 * collisions);
    assert_true(repeats <= engine && engine - repeats <= 1e-3 * engine + 2);
    assert_true(get_scalar(de, "collisions") == collisions - repeats);
    assert_rel_close(get_scalar(rep, "rate"), collisions / 20.0, 1e-12);
    assert_rel_close(get_scalar(rep, "rate_without_repeats"), (collisions - repeats) / 20.0, 1e-12);
    gg_measure_destroy(rep);
    gg_measure_destroy(de);
    gg_sim_destroy(sim);
    test_free(o.partner);
    test_free(o.last);
}

/* Independent uniform places: each window's alpha near 0 and an index of
   dispersion near 1; a window's alpha is exactly what
   GG_MEASURE_DISSIPATION_PLACES gives for the same places. */
static void test_place_windows_uniform(void** state) {
    (void)state;
    gg_config c = test_config(); /* N = 1024, phi = 0.16: 7 x 7 cells of 10 sigma */
    gg_measure_def d = def_of(GG_MEASURE_PLACE_WINDOWS);
    assert_int_equal(d.capacity, 20480);
    gg_measure* w = detached_with(&c, &d);
    gg_measure_def one = def_of(GG_MEASURE_DISSIPATION_PLACES);
    one.capacity = d.capacity;
    gg_measure* first = detached_with(&c, &one);
    const int64_t windows = 32, n = windows * d.capacity + 100;
    gg_collision_event* ev = (gg_collision_event*)test_calloc((size_t)n, sizeof *ev);
    test_rng r = {11};
    for (int64_t k = 0; k < n; ++k) {
        ev[k] = collision((double)k * 1e-3, 0, 1, 1.0);
        ev[k].x = rng_uniform01(&r);
        ev[k].y = rng_uniform01(&r);
    }
    assert_gg_ok(gg_measure_feed_collisions(w, ev, n));
    assert_gg_ok(gg_measure_feed_collisions(first, ev, d.capacity));
    test_free(ev);
    assert_true(get_scalar(w, "windows") == (double)windows);
    assert_true(get_scalar(w, "cells") == 7);
    int64_t nw;
    double* alpha = get_array(w, "window_alpha", &nw);
    assert_int_equal(nw, windows);
    assert_true(alpha[0] == get_scalar(first, "alpha"));
    test_free(alpha);
    const double a = get_scalar(w, "alpha"), ae = get_scalar(w, "alpha_error");
    const double disp = get_scalar(w, "dispersion"), de = get_scalar(w, "dispersion_error");
    print_message("uniform places: alpha = %.4f +- %.4f, dispersion = %.3f +- %.3f over %lld windows\n", a, ae, disp,
                  de, (long long)windows);
    assert_true(fabs(a) < 4 * ae + 0.01);
    /* The index of a multinomial over 49 cells has mean 1 and sd sqrt(2/48). */
    assert_true(fabs(disp - 1) < 4 * sqrt(2.0 / 48.0) / sqrt((double)windows));
    gg_measure_destroy(w);
    gg_measure_destroy(first);
}

/* Known indices: every place in one cell, and disks on a lattice with the
   same count in every cell (index 0). */
static void test_place_windows_clustered(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 196;
    gg_measure_def d = def_of(GG_MEASURE_PLACE_WINDOWS);
    d.capacity = 4096;
    d.cell_size = 4.2; /* sigma = 0.0322 here: floor(1 / (4.2 sigma)) = 7 cells */
    gg_measure* m = detached_with(&c, &d);
    assert_true(get_scalar(m, "cells") == 7);
    gg_collision_event* ev = (gg_collision_event*)test_calloc(4096, sizeof *ev);
    for (int k = 0; k < 4096; ++k) {
        ev[k] = collision(k, 0, 1, 1.0);
        ev[k].x = 0.01;
        ev[k].y = 0.99;
    }
    assert_gg_ok(gg_measure_feed_collisions(m, ev, 4096));
    test_free(ev);
    const double cells = 49, mean = 4096 / cells;
    const double var = ((4096 - mean) * (4096 - mean) + (cells - 1) * mean * mean) / (cells - 1);
    assert_rel_close(get_scalar(m, "dispersion"), var / mean, 1e-12);
    /* 14 x 14 lattice: 4 disks in each of the 7 x 7 cells. */
    double xy[392], v[392];
    for (int i = 0; i < 14; ++i)
        for (int j = 0; j < 14; ++j) {
            xy[2 * (14 * i + j)] = (i + 0.5) / 14;
            xy[2 * (14 * i + j) + 1] = (j + 0.5) / 14;
        }
    memset(v, 0, sizeof v);
    assert_gg_ok(gg_measure_feed_sample(m, 0, xy, v, 392));
    assert_true(get_scalar(m, "disk_dispersion") == 0);
    gg_measure_destroy(m);
}

static void test_place_windows_refused(void** state) {
    (void)state;
    const gg_config c = test_config();
    gg_measure_def d = def_of(GG_MEASURE_PLACE_WINDOWS);
    gg_measure* m = NULL;
    d.cell_size = 1000; /* one cell: no spread to speak of */
    assert_int_equal(gg_measure_create_detached(&c, &d, &m), GG_ERR_OUT_OF_RANGE);
    assert_string_equal(gg_last_error_field(), "cell_size");
    d = def_of(GG_MEASURE_PLACE_WINDOWS);
    d.capacity = d.segment_length - 1;
    assert_int_equal(gg_measure_create_detached(&c, &d, &m), GG_ERR_OUT_OF_RANGE);
    assert_string_equal(gg_last_error_field(), "capacity");
    assert_null(m);
}

/* Every disk moves by the same step per sample: the centre of mass walks
   the same way, across the periodic boundary (unwrapped). */
static void test_tracers_com_walk(void** state) {
    (void)state;
    gg_config c = small_config();
    gg_measure_def d = def_of(GG_MEASURE_TRACERS);
    d.particle_count = 4;
    gg_measure* m = detached_with(&c, &d);
    const int64_t n = c.n_particles, steps = 64;
    double* xy = (double*)test_malloc(sizeof(double) * 2 * (size_t)n);
    double* v = (double*)test_calloc(2 * (size_t)n, sizeof(double));
    for (int64_t s = 0; s < steps; ++s) {
        for (int64_t i = 0; i < n; ++i) {
            xy[2 * i] = fmod(0.05 * (double)i + 0.03 * (double)s, 1.0);
            xy[2 * i + 1] = fmod(0.5 - 0.01 * (double)s + 1.0, 1.0);
        }
        assert_gg_ok(gg_measure_feed_sample(m, 0.01 * (double)s, xy, v, 2 * n));
    }
    int64_t nx, ny, nt;
    double* cx = get_array(m, "com_x", &nx);
    double* cy = get_array(m, "com_y", &ny);
    double* x = get_array(m, "x", &nt);
    double* xc = get_array(m, "x_com", &nt);
    assert_int_equal(nx, steps);
    assert_int_equal(ny, steps);
    for (int64_t s = 0; s < steps; ++s) {
        assert_true(fabs(cx[s] - 0.03 * (double)s) < 1e-12);
        assert_true(fabs(cy[s] + 0.01 * (double)s) < 1e-12);
        assert_true(fabs(x[s] - xc[s] - cx[s]) < 1e-12); /* tracer 0's row */
    }
    test_free(cx);
    test_free(cy);
    test_free(x);
    test_free(xc);
    test_free(xy);
    test_free(v);
    gg_measure_destroy(m);
}

/* A flat energy (a steady state with noise) has no relaxation to fit: the
   fit's results are no numbers but GG_ERR_FIT_FAILED saying why; the mean
   is still there. */
static void test_flat_energy_is_no_relaxation(void** state) {
    (void)state;
    gg_config c = small_config();
    c.mass = 2;
    gg_measure_def d = def_of(GG_MEASURE_ENERGY);
    gg_measure* m = detached_with(&c, &d);
    const int64_t n2 = 2 * c.n_particles;
    double* xy = (double*)test_malloc(sizeof(double) * (size_t)n2);
    double* v = (double*)test_malloc(sizeof(double) * (size_t)n2);
    for (int64_t k = 0; k < n2; ++k) xy[k] = 0.5;
    test_rng r = {5};
    for (int s = 0; s < 2000; ++s) {
        for (int64_t k = 0; k < n2; k += 2) rng_normal_pair(&r, &v[k], &v[k + 1]);
        for (int64_t k = 0; k < n2; ++k) v[k] *= 0.03;
        assert_gg_ok(gg_measure_feed_sample(m, 0.05 * s, xy, v, n2));
    }
    double x;
    const char* names[] = {"E_inf", "A", "tau", "tau_error", "fit_residual_rms"};
    for (size_t k = 0; k < sizeof names / sizeof names[0]; ++k) {
        assert_int_equal(gg_measure_get_scalar(m, names[k], &x), GG_ERR_FIT_FAILED);
        assert_non_null(strstr(gg_last_error(), "does not describe the data"));
    }
    assert_true(get_scalar(m, "mean") > 0);
    test_free(xy);
    test_free(v);
    gg_measure_destroy(m);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_repeats_known_answer),    cmocka_unit_test(test_repeat_window_option),
        cmocka_unit_test(test_repeat_window_refused),   cmocka_unit_test(test_repeats_in_a_run),
        cmocka_unit_test(test_place_windows_uniform),   cmocka_unit_test(test_place_windows_clustered),
        cmocka_unit_test(test_place_windows_refused),   cmocka_unit_test(test_tracers_com_walk),
        cmocka_unit_test(test_flat_energy_is_no_relaxation),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
