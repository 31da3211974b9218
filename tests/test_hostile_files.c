/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _DEFAULT_SOURCE /* mknod, makedev */
#define _POSIX_C_SOURCE 200809L
/* Hostile checkpoints and files: forged contents refused cheaply, devices,
   pipes and folders never read, links and special files never replaced.
   Part of the hostile suite (support/hostile.h): 0.1.0 functions only, so
   that it also runs against the 0.1.0 library, where each test failed. */
#include <errno.h>
#include <float.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <time.h>
#include <unistd.h>

#include "support/hostile.h"

/* ---- hostile checkpoints are refused cheaply ---- */

/* The format's checksum: FNV-1a 64 over header bytes 0..31, then the payload. */
static void reseal(unsigned char* p, size_t size) {
    uint64_t h = 0xcbf29ce484222325ULL;
    for (size_t k = 0; k < size; ++k)
        if (k < 32 || k >= 40) h = (h ^ p[k]) * 0x100000001b3ULL;
    memcpy(p + 32, &h, sizeof h);
}

static unsigned char* checkpoint_of(const gg_sim* sim, int64_t* size) {
    assert_gg_ok(gg_sim_checkpoint_size(sim, size));
    unsigned char* buf = test_malloc((size_t)*size);
    assert_gg_ok(gg_sim_save_buffer(sim, buf, *size, NULL));
    return buf;
}

/* Offsets in a checkpoint: a 40-byte header, then the payload's gg_config
   (docs/abi.md, its bytes up to the thread count, then shear_rate,
   wall_tangential_restitution, rotation_draws and 4 zero bytes), the
   mixture's six tables (each a count, all empty here), then the engine
   state, whose per-disk records begin after two clocks and a count:
   position, velocity, time. */
enum { kPayload = 40, kConfigN = kPayload + 8, kConfigDiameter = kPayload + 24, kState = kPayload + (int)offsetof(gg_config, threads) + 24 + 6 * 8,
       kFirstVelocity = kState + 16 + 8 + 16, kWriterVersion = 16 };

static void test_checkpoint_claiming_many_disks(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    int64_t size;
    unsigned char* buf = checkpoint_of(sim, &size);
    const int64_t n = 100000000;
    memcpy(buf + kConfigN, &n, sizeof n);
    const double zero = 0.0; /* the diameter follows from the area fraction */
    memcpy(buf + kConfigDiameter, &zero, sizeof zero);
    reseal(buf, (size_t)size);
    watchdog("test_checkpoint_claiming_many_disks", 5);
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    gg_sim* loaded = (gg_sim*)buf;
    assert_int_equal(gg_sim_load_buffer(buf, size, &loaded), GG_ERR_CHECKPOINT);
    assert_null(loaded);
    print_message("checkpoint of %lld bytes claiming N = 10^8: refused in %.4f s (%s)\n",
                  (long long)size, seconds_since(&t0), gg_last_error());
    watchdog_off();
    test_free(buf);
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_checkpoint_with_overflowing_velocity(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    int64_t size;
    unsigned char* buf = checkpoint_of(sim, &size);
    const double huge = 1e300;
    memcpy(buf + kFirstVelocity, &huge, sizeof huge);
    reseal(buf, (size_t)size);
    gg_sim* loaded = NULL;
    assert_int_equal(gg_sim_load_buffer(buf, size, &loaded), GG_ERR_CHECKPOINT);
    assert_null(loaded);
    test_free(buf);
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_checkpoint_of_another_major_version(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    int64_t size;
    unsigned char* buf = checkpoint_of(sim, &size);
    const uint32_t versions[] = {990000, 10100, 0};
    for (size_t k = 0; k < sizeof versions / sizeof versions[0]; ++k) {
        memcpy(buf + kWriterVersion, &versions[k], sizeof versions[k]);
        reseal(buf, (size_t)size);
        gg_sim* loaded = NULL;
        assert_int_equal(gg_sim_load_buffer(buf, size, &loaded), GG_ERR_CHECKPOINT);
        assert_null(loaded);
        assert_non_null(strstr(gg_last_error(), "version"));
    }
    test_free(buf);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* Times a run cannot reach, written into a checkpoint of each drive with
   its checksum recomputed: the next kick far away (1e10, DBL_MAX), beyond
   the bound of a Poisson drive, or off the periodic drive's grid of kicks;
   the clock and the next kick together, at a time no number of kicks
   reaches. Each is refused naming what is wrong, and the checkpoint as it
   was still loads. (Issue 26: 1e10 and DBL_MAX as the next kick were
   accepted; a Poisson run then returned GG_OK at t = 1.8e308.) */
enum { kClock = kState, kNextKick = kClock + 8 };

static void forge_time(const unsigned char* buf, int64_t size, int at, double t, double t2, int both) {
    unsigned char* bad = test_malloc((size_t)size);
    memcpy(bad, buf, (size_t)size);
    memcpy(bad + at, &t, sizeof t);
    if (both) memcpy(bad + kNextKick, &t2, sizeof t2);
    reseal(bad, (size_t)size);
    gg_sim* loaded = (gg_sim*)bad;
    assert_int_equal(gg_sim_load_buffer(bad, size, &loaded), GG_ERR_CHECKPOINT);
    assert_null(loaded);
    print_message("forged time %g: %s\n", t, gg_last_error());
    test_free(bad);
}

static void test_checkpoint_with_forged_times(void** state) {
    (void)state;
    for (int poisson = 0; poisson <= 1; ++poisson) {
        gg_config c = test_config();
        c.n_particles = 64;
        c.drive = poisson ? GG_DRIVE_POISSON : GG_DRIVE_PERIODIC;
        gg_sim* sim = create_sim(&c);
        assert_gg_ok(gg_sim_advance_time(sim, 0.5 + 0.37 * c.kick_period));
        int64_t size;
        unsigned char* buf = checkpoint_of(sim, &size);
        double now, next;
        memcpy(&now, buf + kClock, sizeof now);
        memcpy(&next, buf + kNextKick, sizeof next);
        assert_true(now == read_stats(sim).time && next > now);
        forge_time(buf, size, kNextKick, 1e10, 0.0, 0);
        forge_time(buf, size, kNextKick, DBL_MAX, 0.0, 0);
        forge_time(buf, size, kNextKick, poisson ? now + 100.0 * c.kick_period : next - 0.25 * c.kick_period, 0.0, 0);
        forge_time(buf, size, kClock, 1e300, 1e300, 1);
        gg_sim* loaded = NULL;
        assert_gg_ok(gg_sim_load_buffer(buf, size, &loaded));
        assert_gg_ok(gg_sim_advance_time(loaded, 0.1));
        assert_gg_ok(gg_sim_destroy(loaded));
        test_free(buf);
        assert_gg_ok(gg_sim_destroy(sim));
    }
}

static void test_loading_what_is_not_a_file(void** state) {
    (void)state;
    watchdog("test_loading_what_is_not_a_file", 5);
    gg_sim* sim = (gg_sim*)test_dir();
    /* An endless device, a pipe nobody writes to, a directory. */
    assert_int_equal(gg_sim_load_file("/dev/zero", &sim), GG_ERR_IO);
    assert_null(sim);
    assert_non_null(strstr(gg_last_error(), "regular file"));
    char fifo[96];
    path_in_dir(fifo, sizeof fifo, "pipe");
    assert_int_equal(mkfifo(fifo, 0600), 0);
    assert_int_equal(gg_sim_load_file(fifo, &sim), GG_ERR_IO);
    assert_null(sim);
    assert_int_equal(gg_sim_load_file(test_dir(), &sim), GG_ERR_IO);
    assert_null(sim);
    remove(fifo);
    watchdog_off();
}

/* ---- saving never replaces a link or a device ---- */

static int is_checkpoint_file(const char* path) {
    gg_sim* sim = NULL;
    const gg_status st = gg_sim_load_file(path, &sim);
    if (sim) gg_sim_destroy(sim);
    return st == GG_OK;
}

static void test_saving_through_a_link(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    char target[96], link[96];
    path_in_dir(target, sizeof target, "target.ckpt");
    path_in_dir(link, sizeof link, "link.ckpt");
    assert_int_equal(symlink("target.ckpt", link), 0); /* relative, as users write them */
    assert_gg_ok(gg_sim_save_file(sim, link));
    struct stat st;
    assert_int_equal(lstat(link, &st), 0);
    assert_true(S_ISLNK(st.st_mode)); /* the link stays a link */
    assert_true(is_checkpoint_file(target));
    assert_true(is_checkpoint_file(link));
    /* Saving again through the link replaces the target's content. */
    assert_gg_ok(gg_sim_advance_time(sim, 0.1));
    assert_gg_ok(gg_sim_save_file(sim, link));
    assert_int_equal(lstat(link, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    gg_sim* back = NULL;
    assert_gg_ok(gg_sim_load_file(target, &back));
    assert_true(read_stats(back).time == read_stats(sim).time);
    assert_gg_ok(gg_sim_destroy(back));
    /* A dangling link is refused, and stays. */
    char dangling[96];
    path_in_dir(dangling, sizeof dangling, "dangling.ckpt");
    assert_int_equal(symlink("nowhere/x.ckpt", dangling), 0);
    assert_int_equal(gg_sim_save_file(sim, dangling), GG_ERR_IO);
    assert_int_equal(lstat(dangling, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    remove(link);
    remove(dangling);
    remove(target);
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_saving_onto_a_special_file(void** state) {
    (void)state;
    watchdog("test_saving_onto_a_special_file", 5);
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    char fifo[96], link[96];
    path_in_dir(fifo, sizeof fifo, "pipe.ckpt");
    path_in_dir(link, sizeof link, "to_pipe.ckpt");
    assert_int_equal(mkfifo(fifo, 0600), 0);
    assert_int_equal(symlink("pipe.ckpt", link), 0);
    assert_int_equal(gg_sim_save_file(sim, fifo), GG_ERR_IO);
    assert_non_null(strstr(gg_sim_last_error(sim), "regular file"));
    assert_int_equal(gg_sim_save_file(sim, link), GG_ERR_IO);
    struct stat st;
    assert_int_equal(lstat(fifo, &st), 0);
    assert_true(S_ISFIFO(st.st_mode)); /* never replaced */
    /* A device node of our own (as root only: mknod needs the privilege). */
    char device[96];
    path_in_dir(device, sizeof device, "null.ckpt");
    if (mknod(device, S_IFCHR | 0600, makedev(1, 3)) == 0) {
        assert_int_equal(gg_sim_save_file(sim, device), GG_ERR_IO);
        assert_int_equal(lstat(device, &st), 0);
        assert_true(S_ISCHR(st.st_mode));
        remove(device);
    } else {
        print_message("not root: the device case is skipped\n");
    }
    remove(link);
    remove(fifo);
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_checkpoint_claiming_many_disks),
        cmocka_unit_test(test_checkpoint_with_overflowing_velocity),
        cmocka_unit_test(test_checkpoint_of_another_major_version),
        cmocka_unit_test(test_checkpoint_with_forged_times),
        cmocka_unit_test_setup_teardown(test_loading_what_is_not_a_file, setup_dir, teardown_dir),
        cmocka_unit_test_setup_teardown(test_saving_through_a_link, setup_dir, teardown_dir),
        cmocka_unit_test_setup_teardown(test_saving_onto_a_special_file, setup_dir, teardown_dir),
    };
    return run_hostile_group("hostile_files", tests);
}
