/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _POSIX_C_SOURCE 200809L
/* Checkpoints: a resumed run is the run that never stopped, bit for bit,
   a configuration goes through a checkpoint unchanged, and a damaged,
   truncated or foreign checkpoint is refused cleanly. The formats of
   earlier versions: test_checkpoint_formats.c. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "support/checkpoint_support.h"

/* Saved mid-run, resumed elsewhere: identical to the uninterrupted run. */
static void check_resume(gg_config c, int by_collisions) {
    gg_sim* a = create_sim(&c);
    if (by_collisions)
        assert_gg_ok(gg_sim_advance_collisions(a, 20001));
    else
        assert_gg_ok(gg_sim_advance_until(a, 2.0));
    int64_t size;
    unsigned char* buf = save(a, &size);
    gg_sim* b = NULL;
    assert_gg_ok(gg_sim_load_buffer(buf, size, &b));
    assert_true(same_state(a, b));
    /* A checkpoint of the loaded copy is byte for byte the same. */
    int64_t size2;
    unsigned char* buf2 = save(b, &size2);
    assert_int_equal(size, size2);
    assert_memory_equal(buf, buf2, (size_t)size);
    if (by_collisions) {
        assert_gg_ok(gg_sim_advance_collisions(a, 30000));
        assert_gg_ok(gg_sim_advance_collisions(b, 30000));
    } else {
        assert_gg_ok(gg_sim_advance_until(a, 5.0));
        assert_gg_ok(gg_sim_advance_until(b, 5.0));
    }
    assert_true(same_state(a, b));
    print_message("resumed after a %lld-byte checkpoint (%.0f bytes per disk): identical after "
                  "%lld collisions\n",
                  (long long)size, (double)size / (double)c.n_particles,
                  (long long)read_stats(a).collisions);
    test_free(buf);
    test_free(buf2);
    assert_gg_ok(gg_sim_destroy(a));
    assert_gg_ok(gg_sim_destroy(b));
}

static void test_resume_is_bitwise(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 512;
    c.restitution = 0.3;
    c.drive = GG_DRIVE_POISSON;
    c.kick_distribution = GG_KICK_GAUSSIAN; /* a Gaussian spare in the stream state */
    check_resume(c, 0);
    check_resume(elastic_config(1024, 0.3, 5), 1); /* a full calendar mid-run */
}

static void test_file_round_trip(void** state) {
    (void)state;
    char path[] = "/tmp/gg_checkpoint_XXXXXX";
    const int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    gg_config c = test_config();
    c.n_particles = 256;
    gg_sim* a = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(a, 1.0));
    assert_gg_ok(gg_sim_save_file(a, path));
    char tmp[64];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    assert_int_equal(access(tmp, F_OK), -1); /* renamed into place */
    gg_sim* b = NULL;
    assert_gg_ok(gg_sim_load_file(path, &b));
    assert_gg_ok(gg_sim_advance_time(a, 1.0));
    assert_gg_ok(gg_sim_advance_time(b, 1.0));
    assert_true(same_state(a, b));
    assert_gg_ok(gg_sim_destroy(b));
    assert_int_equal(gg_sim_load_file("/nonexistent/dir/ckpt", &b), GG_ERR_IO);
    assert_null(b);
    assert_non_null(strstr(gg_last_error(), "No such file"));
    assert_int_equal(gg_sim_save_file(a, "/nonexistent/dir/ckpt"), GG_ERR_IO);
    remove(path);
    assert_gg_ok(gg_sim_destroy(a));
}


static void test_damage_is_refused(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 128;
    gg_sim* a = create_sim(&c);
    assert_gg_ok(gg_sim_advance_time(a, 0.5));
    int64_t size;
    unsigned char* buf = save(a, &size);
    unsigned char* bad = test_malloc((size_t)size);
    gg_sim* b = (gg_sim*)buf;

    /* Truncated at every length, from empty to one byte short. */
    for (int64_t n = 0; n < size; n += (n < 64 ? 1 : 97)) {
        assert_int_equal(gg_sim_load_buffer(buf, n, &b), GG_ERR_CHECKPOINT);
        assert_null(b);
    }
    assert_int_equal(gg_sim_load_buffer(buf, size - 1, &b), GG_ERR_CHECKPOINT);

    /* Any single damaged byte is caught (header fields or checksum). */
    for (int64_t k = 0; k < size; k += (k < 64 ? 1 : 53)) {
        memcpy(bad, buf, (size_t)size);
        bad[k] ^= 0x5a;
        assert_int_equal(gg_sim_load_buffer(bad, size, &b), GG_ERR_CHECKPOINT);
        assert_null(b);
    }

    /* Another format version, with a consistent checksum: unknown ones, 1
       (written by 0.1.0 and the development builds after it, no longer
       read), and 2 to 9, whose payloads are laid out otherwise. */
    const unsigned char versions[] = {11, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
    for (size_t k = 0; k < sizeof versions; ++k) {
        memcpy(bad, buf, (size_t)size);
        bad[8] = versions[k];
        const uint64_t hv = checksum(bad, (size_t)size);
        memcpy(bad + 32, &hv, sizeof hv);
        assert_int_equal(gg_sim_load_buffer(bad, size, &b), GG_ERR_CHECKPOINT);
        assert_null(b);
        if (versions[k] < 2 || versions[k] > 10) assert_non_null(strstr(gg_last_error(), "version"));
    }

    /* Crafted payloads (damage with a recomputed checksum): refused or, if
       the state happens to be possible, loaded and runnable; never a crash. */
    int refused = 0, loaded = 0;
    for (int64_t k = 40; k < size; k += 7) {
        memcpy(bad, buf, (size_t)size);
        bad[k] ^= 0xff;
        const uint64_t h = checksum(bad, (size_t)size);
        memcpy(bad + 32, &h, sizeof h);
        const gg_status st = gg_sim_load_buffer(bad, size, &b);
        if (st == GG_OK) {
            ++loaded;
            const gg_status run = gg_sim_advance_time(b, 0.05);
            assert_true(run == GG_OK || run == GG_ERR_COLLAPSE);
            assert_gg_ok(gg_sim_destroy(b));
        } else {
            ++refused;
            assert_null(b);
        }
    }
    print_message("crafted checkpoints: %d refused, %d loaded and ran\n", refused, loaded);
    assert_true(refused > 0);
    test_free(bad);
    test_free(buf);
    assert_gg_ok(gg_sim_destroy(a));
}


/* gg_sim_get_config's pair (both given) goes back into gg_sim_create
   (with the same mixture, if any), and the checkpoint holding it loads;
   the area fraction the copy reports is the original's to 1e-12. */
static void assert_config_round_trips(gg_sim* sim, const gg_mixture* mix) {
    gg_config back;
    back.struct_size = sizeof back;
    assert_gg_ok(gg_sim_get_config(sim, &back));
    gg_sim* again = mix ? create_mixture(&back, mix) : create_sim(&back);
    gg_config twice;
    twice.struct_size = sizeof twice;
    assert_gg_ok(gg_sim_get_config(again, &twice));
    assert_rel_close(twice.area_fraction, back.area_fraction, 1e-12);
    assert_rel_close(twice.diameter, back.diameter, 1e-12);
    int64_t size;
    unsigned char* buf = save(sim, &size);
    gg_sim* loaded = NULL;
    if (gg_sim_create_from_buffer(buf, size, &loaded) != GG_OK) fail_msg("refused: %s", gg_last_error());
    test_free(buf);
    assert_gg_ok(gg_sim_destroy(loaded));
    assert_gg_ok(gg_sim_destroy(again));
}

/* A diameter so small (1e-161 L) that its area fraction is subnormal: the
   configuration gg_sim_get_config returns (both given) is accepted again,
   by gg_sim_create and in a checkpoint. (Found by fuzz_mixture: the two
   disagreed by the subnormal's rounding and the checkpoint was refused.) */
static void test_subnormal_area_fraction_round_trip(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 20;
    c.diameter = 8.89103e-162;
    c.area_fraction = 0.0;
    c.drive = GG_DRIVE_NONE;
    c.init_kT = 0.0;
    gg_sim* sim = create_sim(&c);
    gg_config back;
    back.struct_size = sizeof back;
    assert_gg_ok(gg_sim_get_config(sim, &back));
    assert_true(back.area_fraction > 0.0 && back.area_fraction < 1e-300);
    assert_config_round_trips(sim, NULL);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* A normal area fraction (1.7e-307) in a box so small (L = 5e-5) that
   4 phi L^2 and the diameter's square (2e-315) are subnormal: the
   diameter derived from it, and the area fraction reported back, keep
   their bits, for one species and for a one-species mixture. (Found by
   fuzz_mixture: the reported fraction, from the squared diameter, was off
   by 5e-9 and the checkpoint was refused.) */
static void test_tiny_box_area_fraction_round_trip(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 9;
    c.box_length = 4.959970829077065e-05;
    c.area_fraction = 1.7246234576277966e-307;
    c.drive = GG_DRIVE_NONE;
    c.init_kT = 0.0;
    gg_sim* sim = create_sim(&c);
    assert_config_round_trips(sim, NULL);
    assert_gg_ok(gg_sim_destroy(sim));
    const double d[1] = {0.16};
    gg_mixture mix;
    assert_gg_ok(gg_mixture_default(&mix, sizeof mix));
    mix.species_count = 1;
    mix.diameters = d;
    const int64_t counts[1] = {9};
    mix.counts = counts;
    sim = create_mixture(&c, &mix);
    gg_config back;
    back.struct_size = sizeof back;
    assert_gg_ok(gg_sim_get_config(sim, &back));
    assert_rel_close(back.area_fraction, c.area_fraction, 1e-12);
    assert_config_round_trips(sim, &mix);
    assert_gg_ok(gg_sim_destroy(sim));
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_subnormal_area_fraction_round_trip),
        cmocka_unit_test(test_tiny_box_area_fraction_round_trip),
        cmocka_unit_test(test_resume_is_bitwise),
        cmocka_unit_test(test_file_round_trip),
        cmocka_unit_test(test_damage_is_refused),
    };
    return cmocka_run_group_tests_name("checkpoint", tests, NULL, NULL);
}
