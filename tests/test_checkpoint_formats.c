/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checkpoints written by earlier versions (tests/data): format 1 (0.1.0) is
   refused by name; formats 2 and 3 (0.2.0) load and continue as one run;
   formats 4, 6 and 7 load, continue exactly as their writer did, and are
   saved again in the current format as the same state. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/checkpoint_support.h"

/* A checkpoint of format 1, written by 0.1.0 (tests/data/make_checkpoint_0_1_0.c):
   this library no longer reads that layout, and says so. */
static void test_refuses_what_0_1_0_wrote(void** state) {
    (void)state;
    const char* path = GG_TEST_DATA_DIR "/checkpoint_0_1_0.ggckpt";
    FILE* f = fopen(path, "rb");
    assert_non_null(f);
    unsigned char header[40];
    assert_int_equal(fread(header, 1, sizeof header, f), sizeof header);
    fclose(f);
    uint32_t version, writer;
    memcpy(&version, header + 8, 4);
    memcpy(&writer, header + 16, 4);
    assert_int_equal(version, 1);
    assert_int_equal(writer, 100);
    gg_sim* sim = (gg_sim*)header;
    assert_int_equal(gg_sim_create_from_file(path, &sim), GG_ERR_CHECKPOINT);
    assert_null(sim);
    assert_non_null(strstr(gg_last_error(), "format version 1"));
}


/* A checkpoint of format 3, written by 0.2.0 (tests/data/make_checkpoint_0_2_0.c),
   and the same cut to format 2 (the engine state alone, without the
   immediate repeats). Both load, at the state and counts they were saved
   with, and continue as one run: the repeats are only counted, so the
   format-2 copy collides exactly as the format-3 one and counts fewer
   repeats. (They do not continue as 0.2.0 did: the kick lanes beyond the
   first, which format 3 does not hold, start where the seed puts them.) */
static void test_reads_formats_2_and_3(void** state) {
    (void)state;
    int64_t size;
    unsigned char* buf = read_file(GG_TEST_DATA_DIR "/checkpoint_0_2_0.ggckpt", &size);
    uint32_t version;
    memcpy(&version, buf + 8, 4);
    assert_int_equal(version, 3);
    gg_sim* a = NULL;
    assert_gg_ok(gg_sim_create_from_buffer(buf, size, &a));
    gg_stats sa = read_stats(a);
    assert_int_equal(sa.collisions, 232);
    assert_int_equal(sa.repeat_collisions, 61);
    assert_int_equal(sa.kicks, 500);
    /* The repeats: an int64 count, then an array (uint64 length, int32 each). */
    const size_t tail = 8 + 8 + 4 * 256;
    const uint64_t payload = (uint64_t)size - 40 - tail;
    buf[8] = 2;
    memcpy(buf + 24, &payload, sizeof payload);
    const uint64_t h = checksum(buf, (size_t)size - tail);
    memcpy(buf + 32, &h, sizeof h);
    gg_sim* b = NULL;
    assert_gg_ok(gg_sim_create_from_buffer(buf, size - (int64_t)tail, &b));
    assert_int_equal(read_stats(b).repeat_collisions, 0);
    assert_gg_ok(gg_sim_advance_until(a, 2.0));
    assert_gg_ok(gg_sim_advance_until(b, 2.0));
    sa = read_stats(a);
    const gg_stats sb = read_stats(b);
    assert_true(sa.collisions > 2 * 232);
    assert_int_equal(sa.collisions, sb.collisions);
    assert_true(sa.kinetic_energy == sb.kinetic_energy);
    assert_true(sb.repeat_collisions > 0 && sb.repeat_collisions < sa.repeat_collisions);
    const double miss = sa.initial_kinetic_energy + sa.energy_injected - sa.energy_dissipated - sa.kinetic_energy;
    assert_true(fabs(miss) <= 1e-12 * (sa.initial_kinetic_energy + sa.energy_injected));
    double overlap = 1.0;
    assert_gg_ok(gg_sim_validate(a, &overlap));
    assert_true(overlap < 1e-9);
    test_free(buf);
    assert_gg_ok(gg_sim_destroy(b));
    assert_gg_ok(gg_sim_destroy(a));
}


/* Checkpoints of format 4, written by the library before format 5 (commit
   a528146, tests/data/make_checkpoints_format_4.c), and what that library
   did next with each: the counters and a hash of the state after it. Each
   loads, continues exactly so, and is saved again in format 5, which
   loads as the same state. */
typedef struct {
    const char* name;
    long long collisions, kicks, crossings, stale, roundoff, repeats;
    double kinetic_energy;
    uint64_t state;
} Continuation;
static const Continuation kFormat4[] = {
    {"driven", 1318, 2000, 0, 2, 0, 365, 0x1.091e9f5ed96ffp-2, 0x806ac1caefdd806dULL},
    {"free", 50001, 0, 65224, 6514, 0, 0, 0x1.000000000000cp+6, 0xf94fd72c873bf28cULL},
    {"poisson", 1402, 178, 114, 115, 0, 0, 0x1.44ea13c5dd94cp-1, 0x59f3f9e6e59492f1ULL},
};

static uint64_t state_hash(const gg_sim* sim) {
    const int64_t len = 2 * read_stats(sim).n_particles;
    double* a = test_malloc(sizeof(double) * (size_t)len);
    uint64_t h = 0xcbf29ce484222325ULL;
    assert_gg_ok(gg_sim_get_positions(sim, a, len));
    for (size_t k = 0; k < sizeof(double) * (size_t)len; ++k) h = (h ^ ((unsigned char*)a)[k]) * 0x100000001b3ULL;
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, a, len));
    for (size_t k = 0; k < sizeof(double) * (size_t)len; ++k) h = (h ^ ((unsigned char*)a)[k]) * 0x100000001b3ULL;
    test_free(a);
    return h;
}

/* The continuation `c` of a checkpoint of `format`, reached. */
static void continues_as(const gg_sim* sim, const Continuation* c, int format) {
    const gg_stats s = read_stats(sim);
    print_message("%s: %lld collisions, %lld kicks after the format-%d checkpoint's continuation\n", c->name,
                  (long long)s.collisions, (long long)s.kicks, format);
    assert_int_equal(s.collisions, c->collisions);
    assert_int_equal(s.kicks, c->kicks);
    assert_int_equal(s.cell_crossings, c->crossings);
    assert_int_equal(s.stale_events, c->stale);
    assert_int_equal(s.roundoff_contacts, c->roundoff);
    assert_int_equal(s.repeat_collisions, c->repeats);
    assert_true(s.kinetic_energy == c->kinetic_energy);
    assert_true(state_hash(sim) == c->state);
}

static void test_reads_format_4_and_continues_as_its_writer(void** state) {
    (void)state;
    for (size_t k = 0; k < sizeof kFormat4 / sizeof kFormat4[0]; ++k) {
        char path[512];
        snprintf(path, sizeof path, GG_TEST_DATA_DIR "/checkpoint_format_4_%s.ggckpt", kFormat4[k].name);
        int64_t size;
        unsigned char* buf = read_file(path, &size);
        uint32_t version;
        memcpy(&version, buf + 8, 4);
        assert_int_equal(version, 4);
        gg_sim* sim = NULL;
        assert_gg_ok(gg_sim_create_from_buffer(buf, size, &sim));
        /* Saved again: format 10, the same state. */
        int64_t size5;
        unsigned char* buf5 = save(sim, &size5);
        memcpy(&version, buf5 + 8, 4);
        assert_int_equal(version, 10);
        gg_sim* again = NULL;
        assert_gg_ok(gg_sim_create_from_buffer(buf5, size5, &again));
        assert_true(same_state(sim, again));
        if (kFormat4[k].kicks > 0)
            assert_gg_ok(gg_sim_advance_until(sim, strcmp(kFormat4[k].name, "driven") == 0 ? 4.0 : 8.0));
        else
            assert_gg_ok(gg_sim_advance_collisions(sim, 30000));
        continues_as(sim, &kFormat4[k], 4);
        test_free(buf);
        test_free(buf5);
        assert_gg_ok(gg_sim_destroy(sim));
        assert_gg_ok(gg_sim_destroy(again));
    }
}

typedef void (*LoadedCheck)(const gg_config* c, int64_t size, int64_t size8);

/* The checkpoint of `format` named want->name (tests/data) loads, `check`
   sees its configuration and the sizes of the file and of its copy saved
   again (format 10), the copy holds the same state, and the loaded one
   continues to t_end as its writer did, bit for bit. */
static void reads_and_continues(const Continuation* want, int format, double t_end, LoadedCheck check) {
    char path[512];
    snprintf(path, sizeof path, GG_TEST_DATA_DIR "/checkpoint_format_%d_%s.ggckpt", format, want->name);
    int64_t size, size8;
    unsigned char* buf = read_file(path, &size);
    uint32_t version;
    memcpy(&version, buf + 8, 4);
    assert_int_equal(version, format);
    gg_sim* sim = NULL;
    assert_gg_ok(gg_sim_create_from_buffer(buf, size, &sim));
    gg_config c;
    c.struct_size = sizeof c;
    assert_gg_ok(gg_sim_get_config(sim, &c));
    unsigned char* buf8 = save(sim, &size8);
    memcpy(&version, buf8 + 8, 4);
    assert_int_equal(version, 10);
    check(&c, size, size8);
    gg_sim* again = NULL;
    assert_gg_ok(gg_sim_create_from_buffer(buf8, size8, &again));
    assert_true(same_state(sim, again));
    assert_gg_ok(gg_sim_advance_until(sim, t_end));
    continues_as(sim, want, format);
    test_free(buf);
    test_free(buf8);
    assert_gg_ok(gg_sim_destroy(sim));
    assert_gg_ok(gg_sim_destroy(again));
}

/* Checkpoints of format 6, the last before walls and gravity, written by
   the library of 47d4355 (tests/data/make_checkpoints_format_6.c, which
   printed this table): each loads, is saved again in format 10 as the same
   state, and continues as its writer did, bit for bit. */
static const Continuation kFormat6[] = {
    {"driven", 1318, 2000, 0, 2, 0, 365, 0x1.091e9f5ed96ffp-2, 0x806ac1caefdd806dULL},
    {"rough", 247, 1500, 0, 0, 0, 0, 0x1.97256b7354de6p-4, 0xbef63b813ce887b3ULL},
};

static void loaded_periodic(const gg_config* c, int64_t size, int64_t size8) {
    (void)size, (void)size8;
    assert_true(c->boundary_x == GG_BOUNDARY_PERIODIC && c->boundary_y == GG_BOUNDARY_PERIODIC && c->gravity_y == 0.0);
    assert_true(c->wall_tangential_restitution == -1.0);
}

static void test_reads_format_6_and_continues_as_its_writer(void** state) {
    (void)state;
    reads_and_continues(&kFormat6[0], 6, 4.0, loaded_periodic);
    reads_and_continues(&kFormat6[1], 6, 3.0, loaded_periodic);
}

/* Checkpoints of format 7, the last before shear (walls, gravity, the
   vibrating wall; the first 232 bytes of gg_config, no thread count),
   written by the library of 7dd16cd (tests/data/make_checkpoints_format_7.c,
   which printed this table): each loads unsheared on one thread, is saved
   again in format 10 as the same state, and continues as its writer did,
   bit for bit. But the channel: its writer predicted driven scenes
   between walls from the cell grid alone, this library from the near list
   (docs/walls.md, "The algorithm"): the same collisions, stale events and
   repeats, 465 cell crossings instead of the writer's 915 (none in listed
   windows), and the state to round-off (kinetic energy 0x1.ab17d3d9a58a5p-3
   then, one unit in the last place off now; hash 0xf8766cec3fdda562 then):
   the row is this library's continuation. */
static const Continuation kFormat7[] = {
    {"bed", 6875, 0, 3172, 1567, 0, 10, 0x1.4cfc45ab56362p+5, 0x726fae33a8e1a67cULL},
    {"channel", 294, 1000, 465, 1, 0, 3, 0x1.ab17d3d9a58a4p-3, 0x46550ac002af5756ULL},
};

static void loaded_walled_unsheared(const gg_config* c, int64_t size, int64_t size8) {
    assert_int_equal(c->boundary_y, GG_BOUNDARY_WALLS);
    assert_int_equal(c->threads, 1);
    assert_true(c->shear_rate == 0.0 && c->wall_tangential_restitution == -1.0);  /* smooth walls */
    /* shear_rate, wall_tangential_restitution, rotation_draws and 4 zero
       bytes, then the state's shear fields (a time, a cell count, a
       compensated sum's two parts): the rest as format 7 laid it out */
    assert_int_equal(size8, size + 8 + 8 + 8 + 8 + 8 + 16);
}

static void test_reads_format_7_and_continues_as_its_writer(void** state) {
    (void)state;
    reads_and_continues(&kFormat7[0], 7, 3.0, loaded_walled_unsheared);
    reads_and_continues(&kFormat7[1], 7, 2.0, loaded_walled_unsheared);
}


int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reads_format_6_and_continues_as_its_writer),
        cmocka_unit_test(test_reads_format_7_and_continues_as_its_writer),
        cmocka_unit_test(test_refuses_what_0_1_0_wrote),
        cmocka_unit_test(test_reads_formats_2_and_3),
        cmocka_unit_test(test_reads_format_4_and_continues_as_its_writer),
    };
    return cmocka_run_group_tests_name("checkpoint_formats", tests, NULL, NULL);
}
