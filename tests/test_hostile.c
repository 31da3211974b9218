/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _DEFAULT_SOURCE /* mknod, makedev */
#define _POSIX_C_SOURCE 200809L
/* The C interface used as a hostile or careless host would use it: every
   such use ends in bounded time with a clear status, and a handle that has
   reported a failure can be brought back by giving it a new state.

   Only functions of the 0.1.0 interface are called here, so that this
   program also runs against the 0.1.0 library (LD_LIBRARY_PATH), where each
   of these tests failed: a hang (the watchdog), a refusal that never came,
   or a file that was replaced. */
#include <errno.h>
#include <float.h>
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <time.h>
#include <unistd.h>

#include "granulargas/measure.h"
#include "support/test_support.h"

/* Stats read with 0.1.0's struct_size, so that this program reads them from
   the 0.1.0 library too. */
static gg_stats stats_0_1(const gg_sim* sim) {
    gg_stats s;
    memset(&s, 0, sizeof s);
    s.struct_size = offsetof(gg_stats, repeat_collisions);
    assert_gg_ok(gg_sim_get_stats(sim, &s));
    return s;
}
#define read_stats stats_0_1

/* ---- a watchdog: a call that does not return in time fails the test ---- */

static const char* g_watched = "";

static void on_alarm(int sig) {
    (void)sig;
    static const char msg[] = "watchdog: a call did not return within its time bound in ";
    ssize_t w = write(2, msg, sizeof msg - 1);
    w = write(2, g_watched, strlen(g_watched));
    w = write(2, "\n", 1);
    (void)w;
    _exit(1);
}

/* Seconds, scaled up under valgrind (its preload library is in LD_PRELOAD)
   and under the sanitizers' slower code. */
static void watchdog(const char* what, unsigned seconds) {
    const char* preload = getenv("LD_PRELOAD");
    if (preload && strstr(preload, "vgpreload")) seconds *= 40;
    g_watched = what;
    signal(SIGALRM, on_alarm);
    alarm(seconds);
}

static void watchdog_off(void) { alarm(0); }

static double seconds_since(const struct timespec* t0) {
    struct timespec t1;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    return (double)(t1.tv_sec - t0->tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0->tv_nsec);
}

/* A small deterministic generator for the tests' own velocities. */
static double uniform(uint64_t* s) {
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) * (1.0 / 9007199254740992.0);
}

/* ---- 1. inelastic collapse: the handle reports it, and can be recovered ---- */

/* The case was N = 1000 at phi = 0.5 (collapse at t = 1.0255 after
   4.55e6 collisions, the same behaviour); this one collapses at t = 0.666
   after 1.26e6, cheaper under valgrind. */
static gg_config collapsing_config(void) {
    gg_config c = test_config();
    c.n_particles = 100;
    c.area_fraction = 0.7;
    c.init_positions = GG_INIT_HEX_LATTICE;
    c.restitution = 0.0;
    c.rotation_max = 0.0;
    c.drive = GG_DRIVE_NONE;
    return c;
}

/* The collapse is run once; each test starts from a checkpoint of it,
   which keeps the collapsed state as it keeps everything. */
static unsigned char* g_collapsed = NULL;
static int64_t g_collapsed_size = 0;

static gg_sim* collapsed_sim(void) {
    if (!g_collapsed) {
        const gg_config c = collapsing_config();
        gg_sim* sim = create_sim(&c);
        assert_int_equal(gg_sim_advance_time(sim, 2.0), GG_ERR_COLLAPSE);
        assert_gg_ok(gg_sim_checkpoint_size(sim, &g_collapsed_size));
        g_collapsed = malloc((size_t)g_collapsed_size);
        assert_non_null(g_collapsed);
        assert_gg_ok(gg_sim_save_buffer(sim, g_collapsed, g_collapsed_size, NULL));
        assert_gg_ok(gg_sim_destroy(sim));
    }
    gg_sim* sim = NULL;
    assert_gg_ok(gg_sim_load_buffer(g_collapsed, g_collapsed_size, &sim));
    /* Documented: the handle stays collapsed, with zero progress, until its
       state changes. */
    const gg_stats before = read_stats(sim);
    assert_int_equal(gg_sim_advance_time(sim, 0.0), GG_ERR_COLLAPSE);
    assert_int_equal(gg_sim_advance_time(sim, 1.0), GG_ERR_COLLAPSE);
    assert_int_equal(read_stats(sim).collisions, before.collisions);
    assert_gg_ok(gg_sim_validate(sim, NULL));
    return sim;
}

static void random_velocities(double* v, int64_t n, uint64_t seed) {
    for (int64_t k = 0; k < 2 * n; ++k) v[k] = 0.05 * (2.0 * uniform(&seed) - 1.0);
}

/* New velocities end the collapse: the run moves on (before, the handle
   refused with no progress). The disks still touch, and at R = 0 without
   rotation random velocities can drive a cluster into a new collapse at the
   same instant (the N = 1000 case did, after 191 445 collisions);
   here the new collisions resolve within the count and time flows. */
static void test_collapse_then_new_velocities(void** state) {
    (void)state;
    watchdog("test_collapse_then_new_velocities", 60);
    gg_sim* sim = collapsed_sim();
    const gg_stats before = read_stats(sim);
    double* v = test_malloc(sizeof(double) * 200);
    random_velocities(v, 100, 7);
    assert_gg_ok(gg_sim_set_velocities(sim, v, 200));
    assert_gg_ok(gg_sim_advance_time(sim, 0.01));
    const gg_stats after = read_stats(sim);
    print_message("after new velocities: %lld more collisions, t = %.6f\n",
                  (long long)(after.collisions - before.collisions), after.time);
    assert_true(after.collisions > before.collisions && after.time > before.time);
    /* At rest, nothing collapses: time flows again. */
    for (int k = 0; k < 200; ++k) v[k] = 0.0;
    assert_gg_ok(gg_sim_set_velocities(sim, v, 200));
    assert_gg_ok(gg_sim_advance_time(sim, 0.01));
    assert_true(read_stats(sim).time > before.time);
    test_free(v);
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

static void test_collapse_then_new_positions(void** state) {
    (void)state;
    watchdog("test_collapse_then_new_positions", 60);
    gg_sim* sim = collapsed_sim();
    const gg_stats before = read_stats(sim);
    /* A square lattice of 10 x 10 sites fits phi = 0.7: the spacing 0.1
       exceeds sigma = 0.0944. Disk 1 is moved against disk 0 (within the
       overlap tolerance) and the two approach, so that the first collision
       of the new state falls on the collapsed instant itself. */
    gg_config c;
    c.struct_size = sizeof c;
    assert_gg_ok(gg_sim_get_config(sim, &c));
    double* xy = test_malloc(sizeof(double) * 200);
    for (int64_t i = 0; i < 100; ++i) {
        xy[2 * i] = (0.5 + (double)(i % 10)) / 10.0;
        xy[2 * i + 1] = (0.5 + (double)(i / 10)) / 10.0;
    }
    xy[2] = xy[0] + c.diameter * (1.0 - 1e-12);
    assert_gg_ok(gg_sim_set_positions(sim, xy, 200));
    double* v = test_malloc(sizeof(double) * 200);
    random_velocities(v, 100, 11);
    v[0] = 0.01;
    v[2] = -0.01;
    v[1] = v[3] = 0.0;
    assert_gg_ok(gg_sim_set_velocities(sim, v, 200));
    assert_gg_ok(gg_sim_advance_time(sim, 0.5));
    assert_true(read_stats(sim).collisions > before.collisions);
    test_free(v);
    test_free(xy);
    assert_gg_ok(gg_sim_destroy(sim));
    free(g_collapsed);
    g_collapsed = NULL;
    watchdog_off();
}

/* ---- 2. counts that can never be reached end with GG_ERR_NO_EVENTS ---- */

static gg_sim* two_disks(double vx0, double vy0, double vx1, double vy1, double y1) {
    gg_config c = test_config();
    c.n_particles = 2;
    c.area_fraction = 0.0;
    c.diameter = 0.05;
    c.drive = GG_DRIVE_NONE;
    c.init_positions = GG_INIT_SQUARE_LATTICE;
    gg_sim* sim = create_sim(&c);
    const double xy[4] = {0.25, 0.25, 0.75, y1};
    const double v[4] = {vx0, vy0, vx1, vy1};
    assert_gg_ok(gg_sim_set_positions(sim, xy, 4));
    assert_gg_ok(gg_sim_set_velocities(sim, v, 4));
    return sim;
}

static void test_no_relative_motion(void** state) {
    (void)state;
    watchdog("test_no_relative_motion", 10);
    /* Both disks move alike: only cell crossings can ever happen. */
    gg_sim* sim = two_disks(0.3, 0.1, 0.3, 0.1, 0.25);
    assert_int_equal(gg_sim_advance_collisions(sim, 1), GG_ERR_NO_EVENTS);
    assert_non_null(strstr(gg_sim_last_error(sim), "collision"));
    assert_int_equal(gg_sim_advance_events(sim, 1), GG_ERR_NO_EVENTS);
    assert_int_equal(read_stats(sim).collisions, 0);
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));

    /* One disk alone, moving. */
    gg_config c = test_config();
    c.n_particles = 1;
    c.drive = GG_DRIVE_NONE;
    sim = create_sim(&c);
    const double v[2] = {0.7, -0.2};
    assert_gg_ok(gg_sim_set_velocities(sim, v, 2));
    assert_int_equal(gg_sim_advance_collisions(sim, 3), GG_ERR_NO_EVENTS);
    assert_gg_ok(gg_sim_destroy(sim));

    /* Kicks that change nothing (dV = 0) of disks at rest: only kicks come. */
    c = test_config();
    c.n_particles = 64;
    c.kick_amplitude = 0.0;
    c.init_velocities = GG_INIT_AT_REST;
    sim = create_sim(&c);
    assert_int_equal(gg_sim_advance_collisions(sim, 1), GG_ERR_NO_EVENTS);
    assert_gg_ok(gg_sim_advance_events(sim, 10)); /* kicks are events */
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

static void test_disks_in_separate_lanes(void** state) {
    (void)state;
    watchdog("test_disks_in_separate_lanes", 30);
    /* Different speeds along x, 0.5 apart in y: the pair passes by for ever.
       Found by the bounded rule, not exactly. */
    gg_sim* sim = two_disks(0.3, 0.0, -0.1, 0.0, 0.75);
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    assert_int_equal(gg_sim_advance_collisions(sim, 1), GG_ERR_NO_EVENTS);
    print_message("two disks in separate lanes: GG_ERR_NO_EVENTS at t = %g after %.3f s (%s)\n",
                  read_stats(sim).time, seconds_since(&t0), gg_sim_last_error(sim));
    assert_int_equal(read_stats(sim).collisions, 0);
    /* The run can go on from where it gave up. */
    assert_gg_ok(gg_sim_advance_time(sim, 1.0));
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

/* Disks so fast that crossing a cell takes less than the clock's resolution
   (1e20 box lengths per time unit at t = 1): the clock cannot advance, and
   the run says so instead of crossing cells at one instant for ever. */
static void test_clock_that_cannot_advance(void** state) {
    (void)state;
    watchdog("test_clock_that_cannot_advance", 10);
    gg_sim* sim = two_disks(0.1, 0.0, 0.1, 0.0, 0.75);
    assert_gg_ok(gg_sim_advance_time(sim, 1.0));
    const double v[4] = {1e20, 3e19, 1e20, 3e19};
    assert_gg_ok(gg_sim_set_velocities(sim, v, 4));
    assert_int_equal(gg_sim_advance_time(sim, 1.0), GG_ERR_COLLAPSE);
    assert_non_null(strstr(gg_sim_last_error(sim), "clock"));
    assert_gg_ok(gg_sim_validate(sim, NULL));
    /* Slower again, it runs. */
    const double w[4] = {0.1, 0.0, -0.1, 0.0};
    assert_gg_ok(gg_sim_set_velocities(sim, w, 4));
    assert_gg_ok(gg_sim_advance_time(sim, 1.0));
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

/* ---- 3. values that would overflow are refused ---- */

static void test_overflowing_configs(void** state) {
    (void)state;
    watchdog("test_overflowing_configs", 10);
    const double huge[] = {1e300, DBL_MAX, 1e160};
    for (size_t k = 0; k < sizeof huge / sizeof huge[0]; ++k) {
        gg_config c = test_config();
        c.n_particles = 64;
        c.kick_amplitude = huge[k];
        gg_sim* sim = (gg_sim*)&c;
        assert_int_equal(gg_sim_create(&c, &sim), GG_ERR_OUT_OF_RANGE);
        assert_null(sim);
        assert_non_null(strstr(gg_last_error(), "kick_amplitude"));
    }
    gg_config c = test_config();
    c.n_particles = 64;
    c.mass = DBL_MAX;
    gg_sim* sim = NULL;
    assert_int_equal(gg_sim_create(&c, &sim), GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_last_error(), "mass"));
    c = test_config();
    c.n_particles = 64;
    c.init_kT = 1e300;
    assert_int_equal(gg_sim_create(&c, &sim), GG_ERR_OUT_OF_RANGE);
    assert_null(sim);
    watchdog_off();
}

static void test_overflowing_velocities(void** state) {
    (void)state;
    watchdog("test_overflowing_velocities", 10);
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    double v[128], before[128], after[128];
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, before, 128));
    memcpy(v, before, sizeof v);
    v[3] = 1e300;
    assert_int_equal(gg_sim_set_velocities(sim, v, 128), GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_sim_last_error(sim), "disk 1"));
    v[3] = -1e200;
    assert_int_equal(gg_sim_set_velocities(sim, v, 128), GG_ERR_OUT_OF_RANGE);
    assert_gg_ok(gg_sim_get_velocities(sim, GG_FRAME_LAB, after, 128));
    assert_memory_equal(before, after, sizeof before);
    assert_gg_ok(gg_sim_advance_events(sim, 3));
    const gg_stats s = read_stats(sim);
    assert_true(isfinite(s.kinetic_energy) && isfinite(s.energy_injected));
    assert_gg_ok(gg_sim_validate(sim, NULL));
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

/* ---- 4. hostile checkpoints are refused cheaply ---- */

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
   (docs/abi.md), then the engine state, whose per-disk records begin after
   two clocks and a count: position, velocity, time. */
enum { kPayload = 40, kConfigN = kPayload + 8, kConfigDiameter = kPayload + 24,
       kFirstVelocity = kPayload + 128 + 16 + 8 + 16, kWriterVersion = 16 };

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
enum { kClock = kPayload + 128, kNextKick = kClock + 8 };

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

static char g_dir[64];

static int setup_dir(void** state) {
    (void)state;
    strcpy(g_dir, "/tmp/gg_hostile_XXXXXX");
    return mkdtemp(g_dir) ? 0 : -1;
}

static int teardown_dir(void** state) {
    (void)state;
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    return system(cmd) == 0 ? 0 : -1;
}

static void path_in_dir(char* out, size_t size, const char* name) {
    snprintf(out, size, "%s/%s", g_dir, name);
}

static void test_loading_what_is_not_a_file(void** state) {
    (void)state;
    watchdog("test_loading_what_is_not_a_file", 5);
    gg_sim* sim = (gg_sim*)g_dir;
    /* An endless device, a pipe nobody writes to, a directory. */
    assert_int_equal(gg_sim_load_file("/dev/zero", &sim), GG_ERR_IO);
    assert_null(sim);
    assert_non_null(strstr(gg_last_error(), "regular file"));
    char fifo[96];
    path_in_dir(fifo, sizeof fifo, "pipe");
    assert_int_equal(mkfifo(fifo, 0600), 0);
    assert_int_equal(gg_sim_load_file(fifo, &sim), GG_ERR_IO);
    assert_null(sim);
    assert_int_equal(gg_sim_load_file(g_dir, &sim), GG_ERR_IO);
    assert_null(sim);
    remove(fifo);
    watchdog_off();
}

/* ---- 5. saving never replaces a link or a device ---- */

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

/* ---- smaller ones ---- */

static int32_t ignore_kicks(void* user, const gg_sim* sim, const gg_kick_event* ev, int64_t n) {
    (void)user;
    (void)sim;
    (void)ev;
    (void)n;
    return GG_CONTINUE;
}

static int32_t ignore_sample(void* user, const gg_sim* sim, const gg_sample_event* s) {
    (void)user;
    (void)sim;
    (void)s;
    return GG_CONTINUE;
}

static void test_reserved_field_must_be_zero(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    gg_observer_def def;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.reserved0 = 5;
    gg_observer_id id = 0;
    assert_int_equal(gg_sim_observe_kicks(sim, &def, ignore_kicks, &id), GG_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(gg_sim_last_error(sim), "reserved0"));
    assert_int_equal(id, 0);
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_tiny_sample_intervals(void** state) {
    (void)state;
    watchdog("test_tiny_sample_intervals", 10);
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    gg_observer_def def;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.sample_interval = 1e-300;
    gg_observer_id id = 0;
    assert_int_equal(gg_sim_observe_samples(sim, &def, ignore_sample, &id), GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_sim_last_error(sim), "sample_interval"));
    gg_measure_def md;
    assert_gg_ok(gg_measure_def_default(&md, GG_MEASURE_ENERGY, sizeof md));
    md.interval = 1e-300;
    gg_measure* m = NULL;
    assert_int_equal(gg_measure_create(sim, &md, &m), GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_last_error(), "interval"));
    assert_null(m);
    /* The run is unaffected. */
    assert_gg_ok(gg_sim_advance_time(sim, 0.01));
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

static void test_measure_destroy_keeps_last_error(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    gg_measure_def md;
    assert_gg_ok(gg_measure_def_default(&md, GG_MEASURE_DISSIPATED_ENERGY, sizeof md));
    gg_measure* m = NULL;
    assert_gg_ok(gg_measure_create(sim, &md, &m));
    /* A careless host removes an observer id it does not own. */
    for (gg_observer_id id = 1; id <= 3; ++id) gg_sim_remove_observer(sim, id);
    assert_int_equal(gg_sim_advance_time(sim, -1.0), GG_ERR_OUT_OF_RANGE);
    char before[256];
    snprintf(before, sizeof before, "%s", gg_last_error());
    assert_gg_ok(gg_measure_destroy(m));
    assert_string_equal(gg_last_error(), before);
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_not_found_names_what(void** state) {
    (void)state;
    const char* s = gg_status_string(GG_ERR_NOT_FOUND);
    assert_non_null(strstr(s, "observer"));
    assert_non_null(strstr(s, "result"));
}

/* Documented: a single disk with its momentum removed is at rest. */
static void test_single_disk_maxwell_is_at_rest(void** state) {
    (void)state;
    gg_config c = test_config();
    c.n_particles = 1;
    c.init_kT = 0.5;
    gg_sim* sim = create_sim(&c);
    const gg_stats s = read_stats(sim);
    assert_true(s.initial_kinetic_energy == 0.0 && s.kinetic_energy == 0.0);
    assert_gg_ok(gg_sim_destroy(sim));
}

/* ---- one handle, two threads ---- */

typedef struct {
    gg_sim* sim;
    volatile int inside;   /* the owner is inside a callback of an advance */
    volatile int tried;    /* the intruder has made its call */
    gg_status intruder_status;
} sharing;

static int32_t hold_the_handle(void* user, const gg_sim* sim, const gg_sample_event* s) {
    (void)sim;
    sharing* sh = (sharing*)user;
    if (s->index != 1) return GG_CONTINUE;
    __atomic_store_n(&sh->inside, 1, __ATOMIC_SEQ_CST);
    while (!__atomic_load_n(&sh->tried, __ATOMIC_SEQ_CST)) {
        const struct timespec pause = {0, 1000000};
        nanosleep(&pause, NULL);
    }
    return GG_CONTINUE;
}

static void* intruder(void* arg) {
    sharing* sh = (sharing*)arg;
    while (!__atomic_load_n(&sh->inside, __ATOMIC_SEQ_CST)) {
        const struct timespec pause = {0, 1000000};
        nanosleep(&pause, NULL);
    }
    gg_stats s;
    s.struct_size = offsetof(gg_stats, repeat_collisions); /* 0.1.0's size, read by both */
    sh->intruder_status = gg_sim_get_stats(sh->sim, &s);
    __atomic_store_n(&sh->tried, 1, __ATOMIC_SEQ_CST);
    return NULL;
}

static void test_second_thread_is_refused(void** state) {
    (void)state;
    watchdog("test_second_thread_is_refused", 20);
    gg_config c = test_config();
    c.n_particles = 256;
    sharing sh = {NULL, 0, 0, GG_OK};
    sh.sim = create_sim(&c);
    gg_observer_def def;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.user_data = &sh;
    def.sample_interval = 0.01;
    gg_observer_id id;
    assert_gg_ok(gg_sim_observe_samples(sh.sim, &def, hold_the_handle, &id));
    pthread_t other;
    assert_int_equal(pthread_create(&other, NULL, intruder, &sh), 0);
    assert_gg_ok(gg_sim_advance_time(sh.sim, 0.05));
    assert_int_equal(pthread_join(other, NULL), 0);
    /* GG_ERR_BUSY (22): the handle is in use by another thread. */
    assert_int_equal(sh.intruder_status, 22);
    assert_true(read_stats(sh.sim).time == 0.05);
    /* Free again once the owner's call has returned. */
    assert_gg_ok(gg_sim_advance_time(sh.sim, 0.01));
    assert_gg_ok(gg_sim_destroy(sh.sim));
    watchdog_off();
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_collapse_then_new_velocities),
        cmocka_unit_test(test_collapse_then_new_positions),
        cmocka_unit_test(test_no_relative_motion),
        cmocka_unit_test(test_disks_in_separate_lanes),
        cmocka_unit_test(test_clock_that_cannot_advance),
        cmocka_unit_test(test_overflowing_configs),
        cmocka_unit_test(test_overflowing_velocities),
        cmocka_unit_test(test_checkpoint_claiming_many_disks),
        cmocka_unit_test(test_checkpoint_with_overflowing_velocity),
        cmocka_unit_test(test_checkpoint_of_another_major_version),
        cmocka_unit_test(test_checkpoint_with_forged_times),
        cmocka_unit_test_setup_teardown(test_loading_what_is_not_a_file, setup_dir, teardown_dir),
        cmocka_unit_test_setup_teardown(test_saving_through_a_link, setup_dir, teardown_dir),
        cmocka_unit_test_setup_teardown(test_saving_onto_a_special_file, setup_dir, teardown_dir),
        cmocka_unit_test(test_reserved_field_must_be_zero),
        cmocka_unit_test(test_tiny_sample_intervals),
        cmocka_unit_test(test_measure_destroy_keeps_last_error),
        cmocka_unit_test(test_not_found_names_what),
        cmocka_unit_test(test_single_disk_maxwell_is_at_rest),
        cmocka_unit_test(test_second_thread_is_refused),
    };
    /* One test alone (the watchdog ends the whole program): GG_TEST_FILTER=name. */
    if (getenv("GG_TEST_FILTER")) cmocka_set_test_filter(getenv("GG_TEST_FILTER"));
    return cmocka_run_group_tests_name("hostile", tests, NULL, NULL);
}
