/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Restitution laws: the viscoelastic series (its coefficients and limits,
 * and that collisions use it), and the host's law: what it is told, what it
 * may answer, and that a refused answer leaves the state as it was, so
 * that the run continues once the law is mended. */
#include <stdlib.h>
#include <string.h>

#include "support/test_support.h"

/* C1 = Gamma(3/5) sqrt(pi) / (2^(1/5) 5^(2/5) Gamma(21/10)) = 1.15344 and
 * C2 = (3/5) C1^2 (Brilliantov and Poeschel; values from memory, see
 * collision/restitution_law.hpp): read back from the law's small-delta
 * limit and its second order. The law is 1 at rest, decreasing, and holds
 * its minimum 7/12 beyond the series' turning point. */
static void test_viscoelastic_series(void** state) {
    (void)state;
    const double c1 = tgamma(0.6) * sqrt(GG_PI) / (pow(2.0, 0.2) * pow(5.0, 0.4) * tgamma(2.1));
    assert_true(fabs(c1 - 1.15344) < 5e-5);
    const double g = 0.3, delta = 1e-6, x = delta * pow(g, 0.2);
    const double e = gg_viscoelastic_restitution(g, delta);
    assert_true(fabs((1.0 - e) / x - c1) < 1e-5);
    const double x2 = 0.1, e2 = gg_viscoelastic_restitution(1.0, x2);
    assert_true(fabs(e2 - (1.0 - c1 * x2 + 0.6 * c1 * c1 * x2 * x2)) < 1e-15);
    assert_true(gg_viscoelastic_restitution(0.0, 0.5) == 1.0);
    assert_true(gg_viscoelastic_restitution(1.0, 0.0) == 1.0);
    double last = 1.0;
    for (double v = 1e-6; v < 1e6; v *= 2.0) {
        const double ev = gg_viscoelastic_restitution(v, 0.3);
        assert_true(ev <= last && ev >= 7.0 / 12.0 - 1e-15);
        last = ev;
    }
    assert_true(fabs(gg_viscoelastic_restitution(1e12, 1.0) - 7.0 / 12.0) < 1e-15);
    assert_true(isnan(gg_viscoelastic_restitution(-1.0, 0.1)) && isnan(gg_viscoelastic_restitution(1.0, NAN)));
}

typedef struct seen {
    int64_t count;
    double worst;
    double delta;
} seen;

static int32_t viscoelastic_records(void* user, const gg_sim* sim, const gg_collision_detail* ev, int64_t n) {
    seen* s = user;
    (void)sim;
    for (int64_t k = 0; k < n; ++k) {
        const double want = gg_viscoelastic_restitution(ev[k].event.normal_speed, s->delta);
        s->worst = fmax(s->worst, fabs(ev[k].restitution - want));
        ++s->count;
    }
    return GG_CONTINUE;
}

/* Every collision of a viscoelastic gas has e(g) of its own impact speed. */
static void test_viscoelastic_collisions(void** state) {
    (void)state;
    gg_config c = elastic_config(300, 0.2, 3);
    c.restitution_law = GG_RESTITUTION_VISCOELASTIC;
    c.viscoelastic_delta = 0.2;
    gg_sim* sim = create_sim(&c);
    seen s = {0, 0.0, 0.2};
    gg_observer_def def;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.user_data = &s;
    def.batch_size = 100;
    gg_observer_id id;
    assert_gg_ok(gg_sim_observe_collision_details(sim, &def, viscoelastic_records, &id));
    assert_gg_ok(gg_sim_advance_collisions(sim, 5000));
    assert_true(s.count == 5000 && s.worst == 0.0);
    const gg_stats st = read_stats(sim);
    assert_true(st.energy_dissipated > 0.0);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* The host's law and what it is told. */
typedef struct host_law {
    double normal, tangential;  /* the answer */
    int32_t status;
    int64_t calls;
    const gg_sim* sim;
    gg_status inner;            /* what a mutating call made inside returned */
    double last_speed;
} host_law;

static int32_t law(void* user, const gg_impact* im, double* e, double* beta) {
    host_law* h = user;
    ++h->calls;
    assert_true(im->struct_size == sizeof(gg_impact) && im->normal_speed > 0.0 && im->i != im->j);
    h->last_speed = im->normal_speed;
    if (h->sim) h->inner = gg_sim_set_velocities((gg_sim*)h->sim, NULL, 0);
    *e = h->normal;
    *beta = h->tangential;
    return h->status;
}

static int32_t check_answer(void* user, const gg_sim* sim, const gg_collision_record* ev, int64_t n) {
    host_law* h = user;
    (void)sim;
    for (int64_t k = 0; k < n; ++k) {
        assert_true(ev[k].detail.restitution == h->normal && ev[k].tangential_restitution == h->tangential);
        assert_true(ev[k].detail.event.normal_speed == h->last_speed || n > 1);
    }
    return GG_CONTINUE;
}

static void test_host_law(void** state) {
    (void)state;
    gg_config c = elastic_config(200, 0.2, 4);
    c.tangential_restitution = 0.5;
    c.restitution_law = GG_RESTITUTION_HOST;
    gg_sim* sim = create_sim(&c);
    /* No law set: refused, naming the field, nothing done. */
    assert_int_equal(gg_sim_advance_collisions(sim, 10), GG_ERR_INVALID_ARGUMENT);
    assert_string_equal(gg_last_error_field(), "restitution_law");
    assert_true(read_stats(sim).collisions == 0);
    host_law h = {0.7, 0.2, GG_CONTINUE, 0, sim, GG_OK, 0.0};
    assert_gg_ok(gg_sim_set_restitution_callback(sim, law, &h));
    gg_observer_def def;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.user_data = &h;
    gg_observer_id id;
    assert_gg_ok(gg_sim_observe_collision_records(sim, &def, sizeof(gg_collision_record), check_answer, &id));
    assert_gg_ok(gg_sim_advance_collisions(sim, 1000));
    assert_true(h.calls >= 1000 && h.inner == GG_ERR_IN_CALLBACK);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* Answers outside the ranges, NaN and a failing status: the advance fails
 * with GG_ERR_CALLBACK_FAILED naming the value, the refused collision has
 * not happened, and once mended the run continues exactly as a run whose
 * law never failed. */
static void test_bad_answers_change_nothing(void** state) {
    (void)state;
    const struct {
        double normal, tangential;
        int32_t status;
        const char* words;
    } bad[] = {{NAN, 0.2, GG_CONTINUE, "nan"},    {1.5, 0.2, GG_CONTINUE, "not in [0, 1]"},
               {-0.1, 0.2, GG_CONTINUE, "[0, 1]"}, {0.7, 2.0, GG_CONTINUE, "[-1, 1]"},
               {0.7, NAN, GG_CONTINUE, "tangential"}, {0.7, 0.2, 7, "returned 7"}};
    gg_config c = elastic_config(200, 0.2, 5);
    c.tangential_restitution = 0.5;
    c.restitution_law = GG_RESTITUTION_HOST;
    gg_sim* twin = create_sim(&c);
    host_law good = {0.7, 0.2, GG_CONTINUE, 0, NULL, GG_OK, 0.0};
    assert_gg_ok(gg_sim_set_restitution_callback(twin, law, &good));
    gg_sim* sim = create_sim(&c);
    host_law h = good;
    assert_gg_ok(gg_sim_set_restitution_callback(sim, law, &h));
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
        assert_gg_ok(gg_sim_advance_collisions(sim, 300));
        const gg_stats before = read_stats(sim);
        double v0[400], v1[400], w0[200], w1[200];
        assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, v0, 400));
        assert_gg_ok(gg_sim_get_angular_velocities(sim, w0, 200));
        h.normal = bad[k].normal;
        h.tangential = bad[k].tangential;
        h.status = bad[k].status;
        assert_int_equal(gg_sim_advance_collisions(sim, 300), GG_ERR_CALLBACK_FAILED);
        char lower[512];
        snprintf(lower, sizeof lower, "%s", gg_sim_last_error(sim));
        for (char* p = lower; *p; ++p) *p = (char)(*p >= 'A' && *p <= 'Z' ? *p - 'A' + 'a' : *p);
        if (!strstr(lower, bad[k].words)) fail_msg("message \"%s\" lacks \"%s\"", gg_sim_last_error(sim), bad[k].words);
        const gg_stats after = read_stats(sim);
        assert_true(after.collisions == before.collisions);
        assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, v1, 400));
        assert_gg_ok(gg_sim_get_angular_velocities(sim, w1, 200));
        assert_memory_equal(v0, v1, sizeof v0);
        assert_memory_equal(w0, w1, sizeof w0);
        /* Refused again while the law is bad: not stuck, just refused. */
        assert_int_equal(gg_sim_advance_collisions(sim, 300), GG_ERR_CALLBACK_FAILED);
        h = good;
    }
    assert_gg_ok(gg_sim_advance_collisions(sim, 300));
    assert_gg_ok(gg_sim_advance_collisions(twin, 300 * (int64_t)(sizeof bad / sizeof bad[0] + 1)));
    assert_true(read_stats(sim).time == read_stats(twin).time);
    double a[400], b[400];
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, a, 400));
    assert_gg_ok(gg_sim_get_velocities(twin, GG_FRAME_LAB, b, 400));
    assert_memory_equal(a, b, sizeof a);
    /* Removing the law: an advance is refused again. */
    assert_gg_ok(gg_sim_set_restitution_callback(sim, NULL, NULL));
    assert_int_equal(gg_sim_advance_collisions(sim, 10), GG_ERR_INVALID_ARGUMENT);
    assert_gg_ok(gg_sim_destroy(sim));
    assert_gg_ok(gg_sim_destroy(twin));
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_viscoelastic_series),
        cmocka_unit_test(test_viscoelastic_collisions),
        cmocka_unit_test(test_host_law),
        cmocka_unit_test(test_bad_answers_change_nothing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
