/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Mixtures: creation and every bound refused by name, dense placement, the
 * species getters, checkpoints, and the physics of an elastic binary
 * (equipartition, Enskog's collision rates per pair); the bounds of magnitude
 * are test_mixture_limits.c's. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "granulargas/measure.h"
#include "support/test_support.h"
#include "theory/kinetic_theory.h"

typedef struct binary_arrays {
    int64_t counts[2];
    double d[2], m[2], q[2], dv[2], r[4];
    gg_mixture mix;
} binary_arrays;

/* A 1 : 1.4 binary, masses 1 : 4, half of each. */
static void binary_of(binary_arrays* b, int64_t n) {
    b->counts[0] = n / 2;
    b->counts[1] = n - n / 2;
    b->d[0] = 1.0;
    b->d[1] = 1.4;
    b->m[0] = 1.0;
    b->m[1] = 4.0;
    b->q[0] = 0.5;
    b->q[1] = 0.4;
    b->dv[0] = 0.001;
    b->dv[1] = 0.0005;
    b->r[0] = 0.9;
    b->r[1] = b->r[2] = 0.8;
    b->r[3] = 0.7;
    assert_gg_ok(gg_mixture_default(&b->mix, sizeof b->mix));
    b->mix.species_count = 2;
    b->mix.counts = b->counts;
    b->mix.diameters = b->d;
    b->mix.masses = b->m;
}

/* Each bad field is refused with its status and its name, and no handle. */
static void refused(const gg_config* c, const gg_mixture* m, gg_status want, const char* field) {
    gg_sim* sim = (gg_sim*)&sim;
    const gg_status st = gg_sim_create_mixture(c, m, &sim);
    if (st != want || strcmp(gg_last_error_field(), field) != 0)
        fail_msg("want %s naming %s, got %s naming \"%s\": %s", gg_status_string(want), field, gg_status_string(st),
                 gg_last_error_field(), gg_last_error());
    assert_null(sim);
}

static void test_bounds_refused_by_name(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 100;
    binary_arrays b;
    binary_of(&b, 100);
    const double nan = NAN, inf = INFINITY;
    gg_mixture m = b.mix;
    m.species_count = 0;
    refused(&c, &m, GG_ERR_OUT_OF_RANGE, "species_count");
    m.species_count = GG_MAX_SPECIES + 1;
    refused(&c, &m, GG_ERR_OUT_OF_RANGE, "species_count");
    m = b.mix;
    m.counts = NULL;
    refused(&c, &m, GG_ERR_NULL_POINTER, "counts");
    int32_t per_disk[100] = {0};
    m.species = per_disk;
    assert_gg_ok(gg_sim_destroy(create_mixture(&c, &m)));
    per_disk[7] = 2;
    refused(&c, &m, GG_ERR_OUT_OF_RANGE, "species");
    m.counts = b.counts;
    refused(&c, &m, GG_ERR_INVALID_ARGUMENT, "species");
    m = b.mix;
    b.counts[0] = 49;
    refused(&c, &m, GG_ERR_INVALID_ARGUMENT, "counts");
    b.counts[0] = -1;
    refused(&c, &m, GG_ERR_OUT_OF_RANGE, "counts");
    b.counts[0] = 50;
    const struct {
        double* at;
        double value;
        gg_status want;
        const char* field;
    } values[] = {{&b.d[1], 0.0, GG_ERR_OUT_OF_RANGE, "diameters"}, {&b.d[1], -1.0, GG_ERR_OUT_OF_RANGE, "diameters"},
                  {&b.d[1], nan, GG_ERR_NOT_FINITE, "diameters"},   {&b.d[0], inf, GG_ERR_NOT_FINITE, "diameters"},
                  {&b.m[1], 0.0, GG_ERR_OUT_OF_RANGE, "masses"},    {&b.m[1], nan, GG_ERR_NOT_FINITE, "masses"},
                  {&b.m[1], 1e300, GG_ERR_OUT_OF_RANGE, "masses"}};
    for (size_t k = 0; k < sizeof values / sizeof values[0]; ++k) {
        const double keep = *values[k].at;
        *values[k].at = values[k].value;
        refused(&c, &b.mix, values[k].want, values[k].field);
        *values[k].at = keep;
    }
    /* Diameters given: the largest must stay below half the box, and the
       disks must fit (the field named is the one the caller set). */
    gg_config given = c;
    given.area_fraction = 0.0;
    given.diameter = 0.05;
    b.d[1] = 20.0;
    refused(&given, &b.mix, GG_ERR_OUT_OF_RANGE, "diameter");
    b.d[1] = 1.4;
    given.diameter = 0.2;
    refused(&given, &b.mix, GG_ERR_OUT_OF_RANGE, "diameter");
    m = b.mix;
    m.inertia = b.q;
    b.q[1] = 0.0;
    refused(&c, &m, GG_ERR_OUT_OF_RANGE, "inertia");
    b.q[1] = 1.5;
    refused(&c, &m, GG_ERR_OUT_OF_RANGE, "inertia");
    b.q[1] = 0.4;
    m.kick_amplitudes = b.dv;
    b.dv[1] = -1.0;
    refused(&c, &m, GG_ERR_OUT_OF_RANGE, "kick_amplitudes");
    b.dv[1] = 1e200;
    refused(&c, &m, GG_ERR_OUT_OF_RANGE, "kick_amplitudes");
    b.dv[1] = 0.0005;
    m.restitution = b.r;
    b.r[1] = 0.5;  /* asymmetric */
    refused(&c, &m, GG_ERR_INVALID_ARGUMENT, "restitution");
    b.r[1] = b.r[2] = 1.5;
    refused(&c, &m, GG_ERR_OUT_OF_RANGE, "restitution");
    b.r[1] = b.r[2] = inf;
    refused(&c, &m, GG_ERR_NOT_FINITE, "restitution");
    b.r[1] = b.r[2] = nan;  /* NaN: the pair follows the configuration */
    gg_sim* sim = create_mixture(&c, &m);
    double r = 0;
    assert_gg_ok(gg_sim_get_pair_restitution(sim, 0, 1, &r));
    assert_true(r == c.restitution);
    assert_gg_ok(gg_sim_get_pair_restitution(sim, 1, 1, &r));
    assert_true(r == 0.7);
    assert_int_equal(gg_sim_set_pair_restitution(sim, 0, 1, 1.2), GG_ERR_OUT_OF_RANGE);
    assert_string_equal(gg_last_error_field(), "restitution");
    assert_int_equal(gg_sim_set_pair_restitution(sim, 0, 2, 0.5), GG_ERR_OUT_OF_RANGE);
    assert_string_equal(gg_last_error_field(), "b");
    assert_gg_ok(gg_sim_set_pair_restitution(sim, 1, 0, 0.3));
    assert_gg_ok(gg_sim_get_pair_restitution(sim, 0, 1, &r));
    assert_true(r == 0.3);
    assert_gg_ok(gg_sim_destroy(sim));
    assert_int_equal(gg_sim_create_mixture(&c, NULL, &sim), GG_ERR_NULL_POINTER);
    m = b.mix;
    m.struct_size = 24;
    refused(&c, &m, GG_ERR_STRUCT_SIZE, "struct_size");
}

/* The new fields of gg_config and gg_collision_model, at create and at set. */
static void test_model_bounds_refused_by_name(void** state) {
    (void)state;
    const struct {
        double beta, delta, q;
        int32_t law, reserved;
        const char* field;
        gg_status want;
    } bad[] = {{-1.5, 0, 0.5, 0, 0, "tangential_restitution", GG_ERR_OUT_OF_RANGE},
               {1.01, 0, 0.5, 0, 0, "tangential_restitution", GG_ERR_OUT_OF_RANGE},
               {NAN, 0, 0.5, 0, 0, "tangential_restitution", GG_ERR_NOT_FINITE},
               {-1, -0.1, 0.5, 1, 0, "viscoelastic_delta", GG_ERR_OUT_OF_RANGE},
               {-1, INFINITY, 0.5, 1, 0, "viscoelastic_delta", GG_ERR_NOT_FINITE},
               {-1, 0, 0.5, 3, 0, "restitution_law", GG_ERR_OUT_OF_RANGE},
               {-1, 0, 0.5, -1, 0, "restitution_law", GG_ERR_OUT_OF_RANGE},
               {-1, 0, 0.0, 0, 0, "inertia", GG_ERR_OUT_OF_RANGE},
               {-1, 0, 1.5, 0, 0, "inertia", GG_ERR_OUT_OF_RANGE},
               {-1, 0, 0.5, 0, 1, "reserved1", GG_ERR_INVALID_ARGUMENT}};
    gg_config ok = test_config();
    ok.n_particles = 64;
    gg_sim* sim = create_sim(&ok);
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
        gg_config c = ok;
        c.tangential_restitution = bad[k].beta;
        c.viscoelastic_delta = bad[k].delta;
        c.inertia = bad[k].q;
        c.restitution_law = bad[k].law;
        c.reserved1 = bad[k].reserved;
        gg_sim* s = (gg_sim*)&s;
        assert_int_equal(gg_sim_create(&c, &s), bad[k].want);
        assert_string_equal(gg_last_error_field(), bad[k].field);
        assert_null(s);
        if (!strcmp(bad[k].field, "inertia") || !strcmp(bad[k].field, "reserved1")) continue;
        gg_collision_model m;
        assert_gg_ok(gg_collision_model_default(&m, sizeof m));
        m.tangential_restitution = bad[k].beta;
        m.viscoelastic_delta = bad[k].delta;
        m.restitution_law = bad[k].law;
        assert_int_equal(gg_sim_set_collision_model(sim, &m), bad[k].want);
        assert_string_equal(gg_last_error_field(), bad[k].field);
    }
    gg_collision_model m;
    assert_gg_ok(gg_collision_model_default(&m, sizeof m));
    m.reserved2 = 1;
    assert_int_equal(gg_sim_set_collision_model(sim, &m), GG_ERR_INVALID_ARGUMENT);
    assert_string_equal(gg_last_error_field(), "reserved2");
    /* The model of 0.2's size still works and means smooth, constant restitution. */
    assert_gg_ok(gg_collision_model_default(&m, 40));
    assert_gg_ok(gg_sim_set_collision_model(sim, &m));
    gg_collision_model back;
    assert_gg_ok(gg_collision_model_default(&back, sizeof back));
    assert_gg_ok(gg_sim_get_collision_model(sim, &back));
    assert_true(back.tangential_restitution == -1.0 && back.restitution_law == GG_RESTITUTION_CONSTANT);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* Random addition cannot place a bidisperse 1 : 1.4 gas at phi = 0.7; the
 * compression does, with no pair overlapping. */
static void test_dense_placement(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 1000;
    c.area_fraction = 0.7;
    c.drive = GG_DRIVE_NONE;
    binary_arrays b;
    binary_of(&b, 1000);
    gg_sim* sim = (gg_sim*)&sim;
    assert_int_equal(gg_sim_create_mixture(&c, &b.mix, &sim), GG_ERR_PLACEMENT_FAILED);
    assert_non_null(strstr(gg_last_error(), "GG_INIT_COMPRESSED"));
    c.init_positions = GG_INIT_COMPRESSED;
    sim = create_mixture(&c, &b.mix);
    double worst = 1.0;
    assert_gg_ok(gg_sim_validate(sim, &worst));
    assert_true(worst == 0.0);
    gg_config back = test_config();
    assert_gg_ok(gg_sim_get_config(sim, &back));
    assert_true(fabs(back.area_fraction - 0.7) < 1e-12);
    assert_gg_ok(gg_sim_advance_collisions(sim, 20000));
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));
    /* One species, past random addition's reach. */
    c.area_fraction = 0.75;
    sim = create_sim(&c);
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_species_getters(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 10;
    c.area_fraction = 0.0;
    c.diameter = 0.01;
    c.mass = 2.0;
    binary_arrays b;
    binary_of(&b, 10);
    b.mix.kick_amplitudes = b.dv;
    b.mix.inertia = b.q;
    gg_sim* sim = create_mixture(&c, &b.mix);
    int32_t count = 0, sp[10];
    assert_gg_ok(gg_sim_get_species_count(sim, &count));
    assert_int_equal(count, 2);
    assert_int_equal(gg_sim_get_species(sim, sp, 9), GG_ERR_ARRAY_LENGTH);
    assert_gg_ok(gg_sim_get_species(sim, sp, 10));
    for (int k = 0; k < 10; ++k) assert_int_equal(sp[k], k < 5 ? 0 : 1);
    gg_species_info info;
    assert_gg_ok(gg_species_info_init(&info, sizeof info));
    assert_gg_ok(gg_sim_get_species_info(sim, 1, &info));
    assert_true(info.count == 5 && fabs(info.diameter - 0.014) < 1e-15 && info.mass == 8.0 && info.inertia == 0.4 &&
                info.kick_amplitude == 0.0005);
    assert_int_equal(gg_sim_get_species_info(sim, 2, &info), GG_ERR_OUT_OF_RANGE);
    gg_config back = test_config();
    assert_gg_ok(gg_sim_get_config(sim, &back));
    assert_true(back.diameter == 0.01 && back.mass == 2.0);
    assert_gg_ok(gg_sim_destroy(sim));
    /* A gas of one kind: one species. */
    sim = create_sim(&c);
    assert_gg_ok(gg_sim_get_species_count(sim, &count));
    assert_int_equal(count, 1);
    assert_gg_ok(gg_sim_get_species_info(sim, 0, &info));
    assert_true(info.count == 10 && info.diameter == 0.01 && info.mass == 2.0 && info.inertia == 0.5);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* A driven rough mixture saved and loaded continues bit for bit. */
static void test_checkpoint_bitwise(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 400;
    c.area_fraction = 0.3;
    c.tangential_restitution = 0.3;
    binary_arrays b;
    binary_of(&b, 400);
    b.mix.kick_amplitudes = b.dv;
    b.mix.restitution = b.r;
    b.mix.inertia = b.q;
    gg_sim* a = create_mixture(&c, &b.mix);
    assert_gg_ok(gg_sim_advance_time(a, 1.0));
    int64_t size = 0;
    assert_gg_ok(gg_sim_checkpoint_size(a, &size));
    unsigned char* buf = malloc((size_t)size);
    assert_gg_ok(gg_sim_save_buffer(a, buf, size, NULL));
    assert_int_equal(buf[8], 10);
    gg_sim* r = NULL;
    assert_gg_ok(gg_sim_create_from_buffer(buf, size, &r));
    unsigned char* again = malloc((size_t)size);
    assert_gg_ok(gg_sim_save_buffer(r, again, size, NULL));
    assert_memory_equal(buf, again, (size_t)size);
    assert_gg_ok(gg_sim_advance_time(a, 2.0));
    assert_gg_ok(gg_sim_advance_time(r, 2.0));
    double xa[800], xr[800], wa[400], wr[400];
    assert_gg_ok(gg_sim_get_velocities(a, GG_FRAME_LAB, xa, 800));
    assert_gg_ok(gg_sim_get_velocities(r, GG_FRAME_LAB, xr, 800));
    assert_memory_equal(xa, xr, sizeof xa);
    assert_gg_ok(gg_sim_get_angular_velocities(a, wa, 400));
    assert_gg_ok(gg_sim_get_angular_velocities(r, wr, 400));
    assert_memory_equal(wa, wr, sizeof wa);
    assert_true(read_stats(a).collisions == read_stats(r).collisions && read_stats(a).collisions > 100);
    free(buf);
    free(again);
    assert_gg_ok(gg_sim_destroy(a));
    assert_gg_ok(gg_sim_destroy(r));
}

/* Elastic binary (masses 1 : 4, species 1 started 4x hotter): after
 * relaxation T_1 / T_0 = 1, and the collision rates per pair are Enskog's
 * with Jenkins and Mancini's contact values; phi = 0.1, 4 x 2000 disks.
 * Tolerances: 3 errors over the seeds, and 2 % (Enskog at phi = 0.1). */
static void test_elastic_equipartition_and_rates(void** state) {
    (void)state;
    enum { seeds = 4 };
    double ratio[seeds], nu[3][seeds];
    for (int s = 0; s < seeds; ++s) {
        gg_config c = elastic_config(2000, 0.1, 40 + (uint64_t)s);
        c.init_kT = 1e-3;
        binary_arrays b;
        binary_of(&b, 2000);
        gg_sim* sim = create_mixture(&c, &b.mix);
        double v[4000];
        int32_t sp[2000];
        assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, v, 4000));
        assert_gg_ok(gg_sim_get_species(sim, sp, 2000));
        for (int k = 0; k < 4000; ++k) v[k] *= sp[k / 2] ? 2.0 : 1.0;
        assert_gg_ok(gg_sim_set_velocities(sim, v, 4000));
        gg_measure_def d;
        assert_gg_ok(gg_measure_def_default(&d, GG_MEASURE_SPECIES, sizeof d));
        d.interval = 0.5;
        d.fit_min = 10.0;
        gg_measure* m = NULL;
        assert_gg_ok(gg_measure_create(sim, &d, &m));
        assert_gg_ok(gg_sim_advance_time(sim, 40.0));
        double r[2], T[2], rate[4];
        int64_t len;
        assert_gg_ok(gg_measure_get(m, "T_ratio", r, 2, &len));
        assert_gg_ok(gg_measure_get(m, "T_mean", T, 2, &len));
        assert_gg_ok(gg_measure_get(m, "collision_rate", rate, 4, &len));
        kt_mixture x = {0};
        x.s = 2;
        for (int k = 0; k < 2; ++k) {
            gg_species_info info;
            assert_gg_ok(gg_species_info_init(&info, sizeof info));
            assert_gg_ok(gg_sim_get_species_info(sim, k, &info));
            x.n[k] = (double)info.count;
            x.sigma[k] = info.diameter;
            x.m[k] = info.mass;
        }
        kt_mixture_chi(&x);
        ratio[s] = r[1];
        nu[0][s] = rate[0] / kt_rate(&x, T, 0, 0);
        nu[1][s] = rate[1] / kt_rate(&x, T, 0, 1);
        nu[2][s] = rate[3] / kt_rate(&x, T, 1, 1);
        assert_gg_ok(gg_measure_destroy(m));
        assert_gg_ok(gg_sim_destroy(sim));
    }
    const double* all[4] = {ratio, nu[0], nu[1], nu[2]};
    for (int q = 0; q < 4; ++q) {
        double mean = 0, ss = 0;
        for (int s = 0; s < seeds; ++s) mean += all[q][s] / seeds;
        for (int s = 0; s < seeds; ++s) ss += (all[q][s] - mean) * (all[q][s] - mean);
        const double err = sqrt(ss / (seeds - 1) / seeds);
        print_message("quantity %d: %.4f +- %.4f (1 expected)\n", q, mean, err);
        /* Equipartition is exact: 3 errors; the rates may also be off by Enskog's 2 %. */
        assert_true(fabs(mean - 1.0) < (q == 0 ? 3.0 * err : fmax(3.0 * err, 0.02)));
    }
}

/* The measurements that weigh every disk with one mass refuse a mixture of
 * unequal masses; a mixture of equal masses is fine. */
static void test_one_mass_measurements_refuse_mixtures(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 100;
    binary_arrays b;
    binary_of(&b, 100);
    gg_sim* sim = create_mixture(&c, &b.mix);
    gg_measure_def d;
    assert_gg_ok(gg_measure_def_default(&d, GG_MEASURE_ENERGY, sizeof d));
    gg_measure* m = NULL;
    assert_int_equal(gg_measure_create(sim, &d, &m), GG_ERR_INVALID_ARGUMENT);
    assert_string_equal(gg_last_error_field(), "kind");
    assert_gg_ok(gg_sim_destroy(sim));
    b.m[1] = 1.0;
    sim = create_mixture(&c, &b.mix);
    assert_gg_ok(gg_measure_create(sim, &d, &m));
    assert_gg_ok(gg_measure_destroy(m));
    assert_gg_ok(gg_sim_destroy(sim));
}

/* A detached species measurement fed collisions of disks it does not have
 * (indices outside [0, N)) counts only those it has (fuzz_measure found it
 * reading out of bounds). */
static void test_species_measure_fed_foreign_disks(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 10;
    gg_measure_def d;
    assert_gg_ok(gg_measure_def_default(&d, GG_MEASURE_SPECIES, sizeof d));
    gg_measure* m = NULL;
    assert_gg_ok(gg_measure_create_detached(&c, &d, &m));
    const gg_collision_event ev[4] = {{0.1, -5, 2, 0.5, 0.5, 1.0, 0.0},
                                      {0.2, 3, 1000000000, 0.5, 0.5, 1.0, 0.0},
                                      {0.3, 3, 4, 0.5, 0.5, 1.0, 0.0},
                                      {0.4, INT64_MIN, INT64_MAX, 0.5, 0.5, 1.0, 0.0}};
    assert_gg_ok(gg_measure_feed_collisions(m, ev, 4));
    double xy[20] = {0}, v[20] = {0};
    for (int k = 0; k < 10; ++k) {
        xy[2 * k] = 0.05 + 0.1 * k;
        xy[2 * k + 1] = 0.5;
        v[2 * k] = k % 2 ? 0.01 : -0.01;
    }
    assert_gg_ok(gg_measure_feed_sample(m, 1.0, xy, v, 20));
    double rate = 0.0;
    int64_t len = 0;
    assert_gg_ok(gg_measure_get(m, "collision_rate", &rate, 1, &len));
    assert_true(fabs(rate - 2.0 / 10.0) < 1e-12);  /* one collision of two disks of ten, in one time unit */
    assert_gg_ok(gg_measure_destroy(m));
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bounds_refused_by_name),
        cmocka_unit_test(test_model_bounds_refused_by_name),
        cmocka_unit_test(test_dense_placement),
        cmocka_unit_test(test_species_getters),
        cmocka_unit_test(test_checkpoint_bitwise),
        cmocka_unit_test(test_elastic_equipartition_and_rates),
        cmocka_unit_test(test_one_mass_measurements_refuse_mixtures),
        cmocka_unit_test(test_species_measure_fed_foreign_disks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
