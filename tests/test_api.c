/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The C interface as a contract: versions, defaults, and a clear status and
   message for every kind of bad input, with nothing half-built left behind. */
#include <stdlib.h>
#include <string.h>

#include "granulargas/measure.h"
#include "support/test_support.h"

static void test_version_pair(void** state) {
    (void)state;
    assert_int_equal(gg_version(), GG_VERSION_NUMBER);
    assert_string_equal(gg_version_string(), GG_VERSION_STRING);
    assert_int_equal(GG_VERSION_NUMBER,
                     GG_VERSION_MAJOR * 10000 + GG_VERSION_MINOR * 100 + GG_VERSION_PATCH);
}

/* Released values never change: status codes, enum values and the layout
   of every public struct are part of the ABI (docs/abi.md). abidiff checks
   the layouts reachable from functions; this also pins enum constants. */
static void test_released_values_are_pinned(void** state) {
    (void)state;
    const int32_t statuses[] = {GG_OK, GG_STOPPED, GG_ERR_NULL_POINTER, GG_ERR_STRUCT_SIZE,
                                GG_ERR_NOT_FINITE, GG_ERR_OUT_OF_RANGE, GG_ERR_INVALID_ARGUMENT,
                                GG_ERR_ARRAY_LENGTH, GG_ERR_OVERLAP, GG_ERR_OUTSIDE_BOX,
                                GG_ERR_PLACEMENT_FAILED, GG_ERR_OUT_OF_MEMORY, GG_ERR_IN_CALLBACK,
                                GG_ERR_NOT_FOUND, GG_ERR_CALLBACK_FAILED, GG_ERR_INTERNAL,
                                GG_ERR_NO_EVENTS, GG_ERR_COLLAPSE, GG_ERR_CHECKPOINT, GG_ERR_IO,
                                GG_ERR_NOT_ENOUGH_DATA, GG_ERR_FIT_FAILED, GG_ERR_BUSY};
    for (int32_t k = 0; k < (int32_t)(sizeof statuses / sizeof statuses[0]); ++k)
        assert_int_equal(statuses[k], k);
    assert_int_equal(GG_ROTATION_ROTATE_ANYWAY, 0);
    assert_int_equal(GG_ROTATION_RESAMPLE, 1);
    assert_int_equal(GG_ROTATION_SKIP, 2);
    assert_int_equal(GG_DRIVE_NONE, 0);
    assert_int_equal(GG_DRIVE_PERIODIC, 1);
    assert_int_equal(GG_DRIVE_POISSON, 2);
    assert_int_equal(GG_KICK_UNIFORM, 0);
    assert_int_equal(GG_KICK_GAUSSIAN, 1);
    assert_int_equal(GG_COM_SUBTRACT, 0);
    assert_int_equal(GG_COM_FREE, 1);
    assert_int_equal(GG_INIT_RANDOM, 0);
    assert_int_equal(GG_INIT_SQUARE_LATTICE, 1);
    assert_int_equal(GG_INIT_HEX_LATTICE, 2);
    assert_int_equal(GG_INIT_MAXWELL, 0);
    assert_int_equal(GG_INIT_AT_REST, 1);
    assert_int_equal(GG_FRAME_LAB, 0);
    assert_int_equal(GG_FRAME_COM, 1);
    assert_int_equal(GG_CONTINUE, 0);
    assert_int_equal(GG_STOP, 1);
    /* Version 0.1 layouts (x86_64 and every LP64 platform). */
    /* 0.3: tangential_restitution .. inertia appended to 0.1's 128; 0.4: boundary_x .. vibration_phase,
       then threads, then shear_rate, then wall_tangential_restitution */
    assert_int_equal(sizeof(gg_config), 256);
    assert_int_equal(offsetof(gg_config, wall_tangential_restitution), 248);
    assert_int_equal(offsetof(gg_config, threads), 232);
    assert_int_equal(offsetof(gg_config, shear_rate), 240);
    assert_int_equal(offsetof(gg_config, boundary_x), 160);
    assert_int_equal(offsetof(gg_config, gravity_y), 192);
    assert_int_equal(offsetof(gg_config, vibrating_wall), 200);
    assert_int_equal(offsetof(gg_config, vibration_phase), 224);
    assert_int_equal(offsetof(gg_config, tc_time), 120);
    assert_int_equal(offsetof(gg_config, tangential_restitution), 128);
    assert_int_equal(offsetof(gg_config, restitution_law), 136);
    assert_int_equal(offsetof(gg_config, viscoelastic_delta), 144);
    assert_int_equal(offsetof(gg_config, inertia), 152);
    assert_int_equal(offsetof(gg_config, n_particles), 8);
    assert_int_equal(offsetof(gg_config, rotation_policy), 64);
    assert_int_equal(offsetof(gg_config, kick_distribution), 88);
    assert_int_equal(offsetof(gg_config, seed), 112);
    /* 0.2: repeat_collisions appended to 0.1's 112; 0.3: rotational_energy; 0.4: wall_collisions .. potential_energy */
    assert_int_equal(sizeof(gg_stats), 168);
    assert_int_equal(offsetof(gg_stats, energy_injected_walls), 144);
    assert_int_equal(offsetof(gg_stats, rotational_energy), 120);
    assert_int_equal(offsetof(gg_stats, kinetic_energy), 64);
    assert_int_equal(offsetof(gg_stats, roundoff_contacts), 104);
    assert_int_equal(offsetof(gg_stats, repeat_collisions), 112);
    assert_int_equal(sizeof(gg_observer_def), 40);
    assert_int_equal(sizeof(gg_collision_event), 56);
    assert_int_equal(sizeof(gg_kick_event), 24);
    assert_int_equal(sizeof(gg_sample_event), 16);
    /* Version 0.2 additions. */
    assert_int_equal(GG_COLLISION_REPEAT, 1);
    assert_int_equal(GG_COLLISION_LEAVES_APPROACHING, 2);
    assert_int_equal(GG_COLLISION_TC_ELASTIC, 4);
    assert_int_equal(GG_COLLISION_ANGLE_REDRAWN, 8);
    assert_int_equal(sizeof(gg_collision_detail), 168);
    assert_int_equal(offsetof(gg_collision_detail, event), 0);
    assert_int_equal(offsetof(gg_collision_detail, vi_before), 56);
    assert_int_equal(offsetof(gg_collision_detail, normal), 120);
    assert_int_equal(offsetof(gg_collision_detail, tangential_speed), 136);
    assert_int_equal(offsetof(gg_collision_detail, flags), 160);
    assert_int_equal(sizeof(gg_collision_model), 64); /* 0.3: tangential_restitution .. viscoelastic_delta */
    assert_int_equal(offsetof(gg_collision_model, rotation_policy), 24);
    assert_int_equal(offsetof(gg_collision_model, tc_time), 32);
    assert_int_equal(offsetof(gg_collision_model, tangential_restitution), 40);
    assert_int_equal(offsetof(gg_collision_model, restitution_law), 48);
    assert_int_equal(offsetof(gg_collision_model, viscoelastic_delta), 56);
    /* 0.3 */
    assert_int_equal(sizeof(gg_mixture), 64);
    assert_int_equal(offsetof(gg_mixture, counts), 8);
    assert_int_equal(offsetof(gg_mixture, species), 56);
    assert_int_equal(sizeof(gg_species_info), 48);
    assert_int_equal(offsetof(gg_species_info, kick_amplitude), 40);
    assert_int_equal(sizeof(gg_impact), 120);
    assert_int_equal(offsetof(gg_impact, normal_speed), 40);
    assert_int_equal(offsetof(gg_impact, wj), 112);
    assert_int_equal(sizeof(gg_collision_record), 224);
    assert_int_equal(offsetof(gg_collision_record, species_i), 168);
    assert_int_equal(offsetof(gg_collision_record, species_j), 172);
    assert_int_equal(offsetof(gg_collision_record, wi_before), 176);
    assert_int_equal(offsetof(gg_collision_record, wj_before), 184);
    assert_int_equal(offsetof(gg_collision_record, wi_after), 192);
    assert_int_equal(offsetof(gg_collision_record, wj_after), 200);
    assert_int_equal(offsetof(gg_collision_record, tangential_restitution), 208);
    assert_int_equal(offsetof(gg_collision_record, contact_tangential_speed), 216);
    /* Measurements (granulargas/measure.h). */
    assert_int_equal(GG_MEASURE_ENERGY, 1);
    assert_int_equal(GG_MEASURE_COLLISION_RATE, 2);
    assert_int_equal(GG_MEASURE_SNAPSHOTS, 3);
    assert_int_equal(GG_MEASURE_DISSIPATION_PLACES, 4);
    assert_int_equal(GG_MEASURE_VELOCITY, 5);
    assert_int_equal(GG_MEASURE_CORRELATIONS, 6);
    assert_int_equal(GG_MEASURE_STRUCTURE, 7);
    assert_int_equal(GG_MEASURE_DISSIPATED_ENERGY, 8);
    assert_int_equal(GG_MEASURE_TRACERS, 9);
    assert_int_equal(GG_MEASURE_REPEATS, 10);
    assert_int_equal(GG_MEASURE_PLACE_WINDOWS, 11);
    assert_int_equal(GG_WINDOW_HANN, 0);
    assert_int_equal(GG_WINDOW_RECTANGULAR, 1);
    assert_int_equal(sizeof(gg_measure_def), 160);
    assert_int_equal(offsetof(gg_measure_def, frame), 32);
    assert_int_equal(offsetof(gg_measure_def, particles), 96);
    assert_int_equal(offsetof(gg_measure_def, fit2_max), 136);
    assert_int_equal(offsetof(gg_measure_def, repeat_window), 144);
    assert_int_equal(offsetof(gg_measure_def, axis), 152);
    assert_int_equal(sizeof(gg_fit), 88);
    assert_int_equal(offsetof(gg_fit, chi2_dof), 72);
}

static void test_status_strings_are_distinct(void** state) {
    (void)state;
    for (gg_status a = GG_OK; a <= GG_ERR_BUSY; ++a) {
        assert_string_not_equal(gg_status_string(a), "unknown status");
        for (gg_status b = GG_OK; b < a; ++b)
            assert_string_not_equal(gg_status_string(a), gg_status_string(b));
    }
    assert_string_equal(gg_status_string(-1), "unknown status");
    assert_string_equal(gg_status_string(GG_ERR_BUSY + 1), "unknown status");
}

static void test_config_default(void** state) {
    (void)state;
    gg_config c;
    assert_int_equal(gg_config_default(&c, sizeof c), GG_OK);
    assert_int_equal(c.struct_size, sizeof(gg_config));
    assert_int_equal(c.n_particles, 1024);
    assert_true(c.area_fraction == 0.16 && c.diameter == 0.0);
    assert_true(c.restitution == 0.8 && c.kick_period == 0.002 && c.kick_amplitude == 0.001);
    assert_true(fabs(c.rotation_max - 5.0 * GG_PI / 180.0) < 1e-15);
    assert_int_equal(gg_config_default(&c, sizeof c - 4), GG_ERR_STRUCT_SIZE);
    assert_non_null(strstr(gg_last_error(), "struct_size"));
    assert_int_equal(gg_config_default(NULL, sizeof c), GG_ERR_NULL_POINTER);
}

typedef struct {
    const char* what;
    void (*mutate)(gg_config*);
    gg_status expected;
    const char* message_part;
    const char* field; /* gg_last_error_field() */
} bad_case;

static double nan_value(void) { return strtod("nan", NULL); }

static void n_zero(gg_config* c) { c->n_particles = 0; }
static void n_negative(gg_config* c) { c->n_particles = -5; }
static void phi_negative(gg_config* c) { c->area_fraction = -0.1; }
static void phi_beyond_packing(gg_config* c) { c->area_fraction = 0.95; }
static void phi_nan(gg_config* c) { c->area_fraction = nan_value(); }
static void neither_size(gg_config* c) { c->area_fraction = 0.0; }
static void sizes_disagree(gg_config* c) { c->diameter = 0.5e-2; }
static void diameter_too_big(gg_config* c) {
    c->n_particles = 2;
    c->area_fraction = 0.0;
    c->diameter = 0.6;
}
static void r_negative(gg_config* c) { c->restitution = -0.1; }
static void r_above_one(gg_config* c) { c->restitution = 1.5; }
static void r_nan(gg_config* c) { c->restitution = nan_value(); }
static void period_zero(gg_config* c) { c->kick_period = 0.0; }
static void period_negative(gg_config* c) { c->kick_period = -1.0; }
static void period_poisson_zero(gg_config* c) {
    c->drive = GG_DRIVE_POISSON;
    c->kick_period = 0.0;
}
static void amplitude_negative(gg_config* c) { c->kick_amplitude = -1e-3; }
static void amplitude_inf(gg_config* c) { c->kick_amplitude = 1.0 / 0.0; }
static void length_inf(gg_config* c) { c->box_length = 1.0 / 0.0; }
static void length_zero(gg_config* c) { c->box_length = 0.0; }
static void mass_zero(gg_config* c) { c->mass = 0.0; }
static void mass_nan(gg_config* c) { c->mass = nan_value(); }
static void rotation_too_big(gg_config* c) { c->rotation_max = 4.0; }
static void rotation_nan(gg_config* c) { c->rotation_max = nan_value(); }
static void kt_negative(gg_config* c) { c->init_kT = -1.0; }
static void kt_nan(gg_config* c) { c->init_kT = nan_value(); }
static void tc_negative(gg_config* c) { c->tc_time = -1e-6; }
static void tc_nan(gg_config* c) { c->tc_time = nan_value(); }
static void bad_init(gg_config* c) { c->init_positions = 4; }
static void bad_drive(gg_config* c) { c->drive = 7; }
static void bad_policy(gg_config* c) { c->rotation_policy = -1; }
static void bad_com(gg_config* c) { c->com_policy = 2; }
static void bad_struct_size(gg_config* c) { c->struct_size = 12; }
static void reserved_set(gg_config* c) { c->reserved0 = 3; }
static void too_dense_for_random(gg_config* c) { c->area_fraction = 0.7; }
static void too_dense_for_lattice(gg_config* c) {
    c->area_fraction = 0.8;
    c->init_positions = GG_INIT_SQUARE_LATTICE;
}

static const bad_case kBadCases[] = {
    {"N = 0", n_zero, GG_ERR_OUT_OF_RANGE, "n_particles", "n_particles"},
    {"N < 0", n_negative, GG_ERR_OUT_OF_RANGE, "n_particles", "n_particles"},
    {"phi < 0", phi_negative, GG_ERR_OUT_OF_RANGE, "area_fraction", "area_fraction"},
    {"phi beyond close packing", phi_beyond_packing, GG_ERR_OUT_OF_RANGE, "close packing", "area_fraction"},
    {"phi NaN", phi_nan, GG_ERR_NOT_FINITE, "area_fraction", "area_fraction"},
    {"neither diameter nor phi", neither_size, GG_ERR_INVALID_ARGUMENT, "diameter", "area_fraction"},
    {"diameter and phi disagree", sizes_disagree, GG_ERR_INVALID_ARGUMENT, "disagree", "area_fraction"},
    {"diameter above L/2", diameter_too_big, GG_ERR_OUT_OF_RANGE, "half the box", "diameter"},
    {"R < 0", r_negative, GG_ERR_OUT_OF_RANGE, "restitution", "restitution"},
    {"R > 1", r_above_one, GG_ERR_OUT_OF_RANGE, "restitution", "restitution"},
    {"R NaN", r_nan, GG_ERR_NOT_FINITE, "restitution", "restitution"},
    {"T = 0 with periodic kicks", period_zero, GG_ERR_OUT_OF_RANGE, "kick_period", "kick_period"},
    {"T < 0 with periodic kicks", period_negative, GG_ERR_OUT_OF_RANGE, "kick_period", "kick_period"},
    {"T = 0 with Poisson kicks", period_poisson_zero, GG_ERR_OUT_OF_RANGE, "kick_period", "kick_period"},
    {"dV < 0", amplitude_negative, GG_ERR_OUT_OF_RANGE, "kick_amplitude", "kick_amplitude"},
    {"dV infinite", amplitude_inf, GG_ERR_NOT_FINITE, "kick_amplitude", "kick_amplitude"},
    {"L infinite", length_inf, GG_ERR_NOT_FINITE, "box_length", "box_length"},
    {"L = 0", length_zero, GG_ERR_OUT_OF_RANGE, "box_length", "box_length"},
    {"m = 0", mass_zero, GG_ERR_OUT_OF_RANGE, "mass", "mass"},
    {"m NaN", mass_nan, GG_ERR_NOT_FINITE, "mass", "mass"},
    {"theta_max > pi", rotation_too_big, GG_ERR_OUT_OF_RANGE, "rotation_max", "rotation_max"},
    {"theta_max NaN", rotation_nan, GG_ERR_NOT_FINITE, "rotation_max", "rotation_max"},
    {"kT < 0", kt_negative, GG_ERR_OUT_OF_RANGE, "init_kT", "init_kT"},
    {"kT NaN", kt_nan, GG_ERR_NOT_FINITE, "init_kT", "init_kT"},
    {"tc < 0", tc_negative, GG_ERR_OUT_OF_RANGE, "tc_time", "tc_time"},
    {"tc NaN", tc_nan, GG_ERR_NOT_FINITE, "tc_time", "tc_time"},
    {"unknown initial positions", bad_init, GG_ERR_OUT_OF_RANGE, "init_positions", "init_positions"},
    {"unknown drive", bad_drive, GG_ERR_OUT_OF_RANGE, "drive", "drive"},
    {"unknown rotation policy", bad_policy, GG_ERR_OUT_OF_RANGE, "rotation_policy", "rotation_policy"},
    {"unknown centre-of-mass policy", bad_com, GG_ERR_OUT_OF_RANGE, "com_policy", "com_policy"},
    {"wrong struct_size", bad_struct_size, GG_ERR_STRUCT_SIZE, "struct_size", "struct_size"},
    {"reserved field set", reserved_set, GG_ERR_INVALID_ARGUMENT, "reserved0", "reserved0"},
    {"random placement beyond jamming", too_dense_for_random, GG_ERR_PLACEMENT_FAILED, "LATTICE", ""},
    {"lattice too dense", too_dense_for_lattice, GG_ERR_PLACEMENT_FAILED, "lattice", ""},
};

static void test_bad_configs_are_refused(void** state) {
    (void)state;
    for (size_t k = 0; k < sizeof kBadCases / sizeof kBadCases[0]; ++k) {
        gg_config c = test_config();
        kBadCases[k].mutate(&c);
        gg_sim* sim = (gg_sim*)&c; /* must be reset to NULL on failure */
        const gg_status st = gg_sim_create(&c, &sim);
        if (st != kBadCases[k].expected)
            fail_msg("%s: got %s (%s), expected %s", kBadCases[k].what, gg_status_string(st),
                     gg_last_error(), gg_status_string(kBadCases[k].expected));
        assert_null(sim);
        if (!strstr(gg_last_error(), kBadCases[k].message_part))
            fail_msg("%s: message \"%s\" does not mention \"%s\"", kBadCases[k].what,
                     gg_last_error(), kBadCases[k].message_part);
        if (strcmp(gg_last_error_field(), kBadCases[k].field) != 0)
            fail_msg("%s: field \"%s\", expected \"%s\"", kBadCases[k].what, gg_last_error_field(),
                     kBadCases[k].field);
    }
}

/* gg_last_error_field() names the member of the caller's struct for every
   call that checks one (a collision model, a measurement's shared fields, a
   configuration given to a detached measurement), "" for a failure about
   none; a success leaves it as it was. */
static void test_last_error_field(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    gg_collision_model m;
    assert_gg_ok(gg_collision_model_default(&m, sizeof m));
    m.tc_time = -1.0;
    assert_int_equal(gg_sim_set_collision_model(sim, &m), GG_ERR_OUT_OF_RANGE);
    assert_string_equal(gg_last_error_field(), "tc_time");
    assert_non_null(strstr(gg_last_error(), "model->tc_time"));
    assert_gg_ok(gg_sim_advance_time(sim, 0.01)); /* a success changes nothing */
    assert_string_equal(gg_last_error_field(), "tc_time");
    assert_gg_ok(gg_collision_model_default(&m, sizeof m));
    m.reserved1 = 1;
    assert_int_equal(gg_sim_set_collision_model(sim, &m), GG_ERR_INVALID_ARGUMENT);
    assert_string_equal(gg_last_error_field(), "reserved1");
    assert_int_equal(gg_sim_set_collision_model(sim, NULL), GG_ERR_NULL_POINTER);
    assert_string_equal(gg_last_error_field(), "");
    m.struct_size = 3;
    assert_int_equal(gg_sim_set_collision_model(sim, &m), GG_ERR_STRUCT_SIZE);
    assert_string_equal(gg_last_error_field(), "struct_size");

    gg_measure_def d;
    assert_gg_ok(gg_measure_def_default(&d, GG_MEASURE_ENERGY, sizeof d));
    d.blocks = 1;
    gg_measure* meas = NULL;
    assert_int_equal(gg_measure_create(sim, &d, &meas), GG_ERR_OUT_OF_RANGE);
    assert_string_equal(gg_last_error_field(), "blocks");
    assert_gg_ok(gg_measure_def_default(&d, GG_MEASURE_ENERGY, sizeof d));
    gg_config bad = c;
    bad.kick_amplitude = -1.0;
    assert_int_equal(gg_measure_create_detached(&bad, &d, &meas), GG_ERR_OUT_OF_RANGE);
    assert_string_equal(gg_last_error_field(), "kick_amplitude");
    assert_null(meas);
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_acceptable_edge_configs(void** state) {
    (void)state;
    gg_config c = test_config();
    c.drive = GG_DRIVE_NONE;
    c.kick_period = 0.0; /* irrelevant without kicks */
    gg_sim* sim = create_sim(&c);
    gg_config back;
    back.struct_size = sizeof back;
    assert_gg_ok(gg_sim_get_config(sim, &back));
    assert_true(back.diameter > 0.0);
    assert_rel_close(back.area_fraction, 0.16, 1e-14);
    assert_rel_close(GG_PI * 1024 * back.diameter * back.diameter / 4.0, 0.16, 1e-14);
    gg_sim* again = create_sim(&back); /* both sizes given and consistent */
    assert_gg_ok(gg_sim_destroy(again));
    assert_gg_ok(gg_sim_destroy(sim));

    c = test_config();
    c.n_particles = 1024;
    c.area_fraction = 0.7;
    c.init_positions = GG_INIT_SQUARE_LATTICE;
    sim = create_sim(&c);
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));
    assert_gg_ok(gg_sim_destroy(NULL));
}

static void test_null_arguments(void** state) {
    (void)state;
    gg_config c = test_config();
    gg_stats s;
    double buf[4];
    assert_int_equal(gg_sim_create(NULL, NULL), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_create(&c, NULL), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_advance_until(NULL, 1.0), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_advance_time(NULL, 1.0), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_advance_collisions(NULL, 1), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_advance_events(NULL, 1), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_get_stats(NULL, &s), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_get_positions(NULL, buf, 4), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_get_velocities(NULL, GG_FRAME_LAB, buf, 4), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_set_positions(NULL, buf, 4), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_set_velocities(NULL, buf, 4), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_validate(NULL, NULL), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_get_config(NULL, &c), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_remove_observer(NULL, 1), GG_ERR_NULL_POINTER);
    assert_string_equal(gg_sim_last_error(NULL), "invalid handle");

    gg_sim* sim = create_sim(&c);
    assert_int_equal(gg_sim_get_stats(sim, NULL), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_get_positions(sim, NULL, 2048), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_get_velocities(sim, GG_FRAME_COM, NULL, 2048), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_set_positions(sim, NULL, 2048), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_set_velocities(sim, NULL, 2048), GG_ERR_NULL_POINTER);
    assert_int_equal(gg_sim_get_config(sim, NULL), GG_ERR_NULL_POINTER);
    assert_non_null(strstr(gg_sim_last_error(sim), "gg_sim_get_config"));
    s.struct_size = 3;
    assert_int_equal(gg_sim_get_stats(sim, &s), GG_ERR_STRUCT_SIZE);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* Bad arrays get their own status and leave the simulation as it was. */
static void test_bad_arrays(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 16;
    c.area_fraction = 0.0;
    c.diameter = 0.1;
    gg_sim* sim = create_sim(&c);
    double before[32], after[32], xy[32], v[32];
    assert_gg_ok(gg_sim_get_positions(sim, before, 32));
    assert_int_equal(gg_sim_get_positions(sim, xy, 31), GG_ERR_ARRAY_LENGTH);
    assert_int_equal(gg_sim_get_velocities(sim, 5, v, 32), GG_ERR_OUT_OF_RANGE);

    for (int i = 0; i < 16; ++i) { /* a valid square lattice, spacing 0.25 */
        xy[2 * i] = 0.125 + 0.25 * (i % 4);
        xy[2 * i + 1] = 0.125 + 0.25 * (i / 4);
    }
    assert_int_equal(gg_sim_set_positions(sim, xy, 30), GG_ERR_ARRAY_LENGTH);
    xy[5] = nan_value();
    assert_int_equal(gg_sim_set_positions(sim, xy, 32), GG_ERR_NOT_FINITE);
    assert_non_null(strstr(gg_sim_last_error(sim), "disk 2"));
    xy[5] = 1.0; /* y = L is outside [0, L) */
    assert_int_equal(gg_sim_set_positions(sim, xy, 32), GG_ERR_OUTSIDE_BOX);
    xy[5] = -0.01;
    assert_int_equal(gg_sim_set_positions(sim, xy, 32), GG_ERR_OUTSIDE_BOX);
    xy[5] = 0.125;
    xy[2] = 0.125 + 0.0999; /* disk 1 overlaps disk 0 */
    assert_int_equal(gg_sim_set_positions(sim, xy, 32), GG_ERR_OVERLAP);
    assert_non_null(strstr(gg_sim_last_error(sim), "disks 0 and 1"));
    xy[2] = 0.999; /* overlaps disk 3 at x = 0.875 + 0.1 only through the periodic image of 0 */
    xy[0] = 0.05;
    assert_int_equal(gg_sim_set_positions(sim, xy, 32), GG_ERR_OVERLAP);
    assert_gg_ok(gg_sim_get_positions(sim, after, 32));
    assert_memory_equal(before, after, sizeof before);

    xy[0] = 0.125;
    xy[2] = 0.375;
    assert_gg_ok(gg_sim_set_positions(sim, xy, 32));
    assert_gg_ok(gg_sim_get_positions(sim, after, 32));
    assert_memory_equal(xy, after, sizeof xy);

    for (int k = 0; k < 32; ++k) v[k] = 0.1 * (k % 3 - 1);
    v[7] = 1.0 / 0.0;
    assert_int_equal(gg_sim_set_velocities(sim, v, 32), GG_ERR_NOT_FINITE);
    v[7] = 0.0;
    assert_gg_ok(gg_sim_set_velocities(sim, v, 32));
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, after, 32));
    assert_memory_equal(v, after, sizeof v);

    assert_int_equal(gg_sim_advance_until(sim, -1.0), GG_ERR_OUT_OF_RANGE);
    assert_int_equal(gg_sim_advance_until(sim, nan_value()), GG_ERR_NOT_FINITE);
    assert_int_equal(gg_sim_advance_time(sim, -1.0), GG_ERR_OUT_OF_RANGE);
    assert_int_equal(gg_sim_advance_collisions(sim, -1), GG_ERR_OUT_OF_RANGE);
    assert_int_equal(gg_sim_advance_events(sim, -1), GG_ERR_OUT_OF_RANGE);
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_centre_of_mass_frame(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 64;
    c.com_policy = GG_COM_FREE;
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(sim, 1.0));
    double lab[128], com[128];
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, lab, 128));
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_COM, com, 128));
    double mean[2] = {0, 0}, rest[2] = {0, 0};
    for (int i = 0; i < 64; ++i)
        for (int d = 0; d < 2; ++d) {
            mean[d] += lab[2 * i + d] / 64.0;
            rest[d] += com[2 * i + d];
        }
    /* Free centre of mass: 500 kicks of 64 disks move it by ~ dV sqrt(500/3/64). */
    assert_true(hypot(mean[0], mean[1]) > 1e-5);
    assert_true(fabs(rest[0]) < 1e-15 && fabs(rest[1]) < 1e-15);
    const gg_stats s = read_stats(sim);
    assert_rel_close(s.kinetic_energy - s.kinetic_energy_com,
                     0.5 * c.mass * 64 * (mean[0] * mean[0] + mean[1] * mean[1]), 1e-9);
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_no_events_left(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 1;
    c.drive = GG_DRIVE_NONE;
    gg_sim* sim = create_sim(&c);
    assert_int_equal(gg_sim_advance_collisions(sim, 1), GG_ERR_NO_EVENTS);
    assert_int_equal(gg_sim_advance_events(sim, 1), GG_ERR_NO_EVENTS);
    assert_gg_ok(gg_sim_advance_until(sim, 5.0)); /* time still flows */
    assert_true(read_stats(sim).time == 5.0);
    assert_gg_ok(gg_sim_destroy(sim));
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_version_pair),
        cmocka_unit_test(test_released_values_are_pinned),
        cmocka_unit_test(test_status_strings_are_distinct),
        cmocka_unit_test(test_config_default),
        cmocka_unit_test(test_bad_configs_are_refused),
        cmocka_unit_test(test_last_error_field),
        cmocka_unit_test(test_acceptable_edge_configs),
        cmocka_unit_test(test_null_arguments),
        cmocka_unit_test(test_bad_arrays),
        cmocka_unit_test(test_centre_of_mass_frame),
        cmocka_unit_test(test_no_events_left),
    };
    return cmocka_run_group_tests_name("api", tests, NULL, NULL);
}
