/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _POSIX_C_SOURCE 200809L
/* Measurements in bounded memory. The energy and collision-rate series
   stored every sample: at the smallest interval (2e-9 for the paper's
   system) about 7 GB per time unit, and running out of memory came back as
   GG_ERR_CALLBACK_FAILED ("sample observer returned -1") with the
   measurement unusable. Now every kind that stores samples keeps at most
   `capacity` of them (these two average neighbours in pairs when full, so
   the series still covers the whole run), and running out of memory is
   GG_ERR_OUT_OF_MEMORY naming the measurement, which keeps what it had.
   Part of the hostile suite (support/hostile.h): 0.1.0 functions only, so
   that it also runs against the 0.1.0 library, where each test failed. */
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "granulargas/measure.h"
#include "support/hostile.h"

static gg_measure* attach(gg_sim* sim, int32_t kind, double interval, int64_t capacity) {
    gg_measure_def d;
    assert_gg_ok(gg_measure_def_default(&d, kind, sizeof d));
    d.interval = interval;
    d.capacity = capacity;
    gg_measure* m = NULL;
    assert_gg_ok(gg_measure_create(sim, &d, &m));
    return m;
}

static int64_t result_length(const gg_measure* m, const char* name) {
    int64_t len = -1;
    const gg_status st = gg_measure_get(m, name, NULL, 0, &len);
    assert_true(st == GG_OK || st == GG_ERR_ARRAY_LENGTH);
    return len;
}

static double* result(const gg_measure* m, const char* name, int64_t* len) {
    *len = result_length(m, name);
    double* v = test_malloc(sizeof(double) * (size_t)(*len > 0 ? *len : 1));
    assert_gg_ok(gg_measure_get(m, name, v, *len, len));
    return v;
}

/* A user's own record of the same samples: time and energy per disk. */
typedef struct {
    double t[4096], e[4096];
    int64_t n, disks;
    double mass;
} own_series;

static int32_t record_energy(void* user, const gg_sim* sim, const gg_sample_event* ev) {
    own_series* o = (own_series*)user;
    double v[128];
    if (o->n >= 4096 || gg_sim_get_velocities(sim, GG_FRAME_COM, v, 2 * o->disks) != GG_OK) return 2;
    double sum = 0;
    for (int64_t k = 0; k < 2 * o->disks; ++k) sum += v[k] * v[k];
    o->t[o->n] = ev->time;
    o->e[o->n] = 0.5 * o->mass * sum / (double)o->disks;
    ++o->n;
    return GG_CONTINUE;
}

/* 2000 samples into 64 points: the series covers the whole run at an even,
   coarser spacing, each point the mean of as many consecutive samples (a
   user's observer of the same samples agrees), the estimates still come
   out. */
static void test_series_have_a_capacity(void** state) {
    (void)state;
    watchdog("test_series_have_a_capacity", 60);
    gg_config c = test_config();
    c.n_particles = 64;
    gg_sim* sim = create_sim(&c);
    gg_measure* energy = attach(sim, GG_MEASURE_ENERGY, 1e-3, 64);
    gg_measure* rate = attach(sim, GG_MEASURE_COLLISION_RATE, 1e-3, 64);
    own_series* own = test_calloc(1, sizeof *own);
    own->disks = 64;
    own->mass = c.mass;
    gg_observer_def od;
    assert_gg_ok(gg_observer_def_default(&od, sizeof od));
    od.user_data = own;
    od.sample_interval = 1e-3;
    gg_observer_id id;
    assert_gg_ok(gg_sim_observe_samples(sim, &od, record_energy, &id));
    assert_gg_ok(gg_sim_advance_time(sim, 2.0));
    const gg_measure* both[] = {energy, rate};
    for (int k = 0; k < 2; ++k) {
        int64_t n = 0;
        double* t = result(both[k], "time", &n);
        print_message("%s: %lld points from %lld samples, t = %.4f .. %.4f\n", k ? "collision rate" : "energy",
                      (long long)n, (long long)own->n, t[0], t[n - 1]);
        assert_true(n >= 32 && n <= 64);
        assert_true(t[0] < 0.05 && t[n - 1] > 1.9);
        for (int64_t i = 2; i < n; ++i) assert_true(fabs((t[i] - t[i - 1]) - (t[1] - t[0])) < 1e-9);
        test_free(t);
    }
    int64_t n = 0;
    double* e = result(energy, "energy", &n);
    const int64_t stride = own->n / n; /* the rest (fewer than a stride) waits */
    assert_true(stride >= 2 && n * stride <= own->n && own->n - n * stride < stride);
    for (int64_t i = 0; i < n; ++i) {
        double sum = 0;
        for (int64_t j = i * stride; j < (i + 1) * stride; ++j) sum += own->e[j];
        assert_true(fabs(e[i] - sum / (double)stride) <= 1e-12 * e[i]);
    }
    test_free(e);
    test_free(own);
    double mean = NAN, gamma = NAN;
    assert_gg_ok(gg_measure_get_scalar(energy, "mean", &mean));
    assert_gg_ok(gg_measure_get_scalar(rate, "rate", &gamma));
    const gg_stats s = read_stats(sim);
    print_message("mean energy %.4g, rate %.4g (collisions / time %.4g)\n", mean, gamma, (double)s.collisions / s.time);
    assert_true(isfinite(mean) && mean > 0.0);
    assert_true(fabs(gamma - (double)s.collisions / s.time) < 0.2 * gamma);
    /* A capacity too small to keep `blocks` points after a merge is refused. */
    gg_measure_def d;
    assert_gg_ok(gg_measure_def_default(&d, GG_MEASURE_ENERGY, sizeof d));
    d.capacity = 2 * d.blocks - 1;
    gg_measure* bad = NULL;
    assert_int_equal(gg_measure_create(sim, &d, &bad), GG_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(gg_last_error(), "capacity"));
    assert_gg_ok(gg_measure_destroy(energy));
    assert_gg_ok(gg_measure_destroy(rate));
    assert_gg_ok(gg_sim_destroy(sim));
    watchdog_off();
}

/* In a child whose address space is limited to 256 MB more than it uses: a
   collision-rate series of the largest capacity (2^30 points, 16 GiB) at the
   smallest interval runs out.
   Exit status: 0 as documented, 2 + the failing check otherwise. */
static int run_out_of_memory(void) {
    gg_config c = test_config();
    c.n_particles = 16;
    gg_sim* sim = NULL;
    if (gg_sim_create(&c, &sim) != GG_OK) return 2;
    gg_measure_def d;
    gg_measure_def_default(&d, GG_MEASURE_COLLISION_RATE, sizeof d);
    d.interval = 1e-6 * c.kick_period; /* GG_MIN_SAMPLE_FRACTION of T */
    d.capacity = (int64_t)1 << 30;
    gg_measure* m = NULL;
    if (gg_measure_create(sim, &d, &m) != GG_OK) return 3;
    long pages = 0, vm = 0;
    FILE* f = fopen("/proc/self/statm", "r");
    if (!f || fscanf(f, "%ld %ld", &vm, &pages) != 2) return 4;
    fclose(f);
    struct rlimit rl;
    if (getrlimit(RLIMIT_AS, &rl) != 0) return 5;
    const rlim_t unlimited = rl.rlim_cur;
    rl.rlim_cur = (rlim_t)vm * (rlim_t)sysconf(_SC_PAGESIZE) + ((rlim_t)256 << 20);
    if (setrlimit(RLIMIT_AS, &rl) != 0) return 5;
    const gg_status st = gg_sim_advance_time(sim, 10.0);
    fprintf(stderr, "advance: %s: %s\n", gg_status_string(st), gg_sim_last_error(sim));
    if (st != GG_ERR_OUT_OF_MEMORY) return 6;
    if (!strstr(gg_sim_last_error(sim), "collision rate measurement")) return 7;
    /* Still usable once memory is there again (computing the results needs
       some): its results so far are there, and it records no more. */
    rl.rlim_cur = unlimited;
    if (setrlimit(RLIMIT_AS, &rl) != 0) return 5;
    int64_t len = 0;
    if (gg_measure_get(m, "time", NULL, 0, &len) != GG_OK || len < 1000) return 8;
    double rate = NAN;
    if (gg_measure_get_scalar(m, "rate", &rate) != GG_OK || !isfinite(rate)) return 9;
    if (gg_sim_advance_time(sim, 1e-3) != GG_OK) return 10;
    int64_t after = 0;
    gg_measure_get(m, "time", NULL, 0, &after);
    if (after != len) return 11;
    fprintf(stderr, "%lld samples kept; collision rate %.4g\n", (long long)len, rate);
    gg_measure_destroy(m);
    gg_sim_destroy(sim);
    return 0;
}

static void test_out_of_memory_names_the_measurement(void** state) {
    (void)state;
#if defined(__SANITIZE_ADDRESS__)
    skip(); /* the sanitizer's shadow memory does not fit an address-space limit */
#endif
    if (under_valgrind()) skip(); /* valgrind keeps its own memory accounting */
    watchdog("test_out_of_memory_names_the_measurement", 120);
    fflush(NULL);
    const pid_t child = fork();
    assert_true(child >= 0);
    if (child == 0) _exit(run_out_of_memory());
    int status = 0;
    assert_int_equal(waitpid(child, &status, 0), child);
    assert_true(WIFEXITED(status));
    print_message("child exit status %d (0: as documented)\n", WEXITSTATUS(status));
    assert_int_equal(WEXITSTATUS(status), 0);
    watchdog_off();
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_series_have_a_capacity),
        cmocka_unit_test(test_out_of_memory_names_the_measurement),
    };
    return run_hostile_group("hostile_measure", tests);
}
