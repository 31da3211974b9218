/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the hostile suite (tests/test_hostile*.c) shares: a watchdog that
   fails a test whose call does not return in time, stats read at 0.1.0's
   size, a temporary folder per test, a small generator. Only functions of
   the 0.1.0 interface are used, so that these programs also run against the
   0.1.0 library (LD_LIBRARY_PATH), where each of their tests failed: a hang
   (the watchdog), a refusal that never came, or a file that was replaced.
   Include after the system headers (it needs unistd.h, signal.h, time.h). */
#ifndef GG_HOSTILE_H
#define GG_HOSTILE_H

#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "support/test_support.h"

/* Stats read with 0.1.0's struct_size, so that this program reads them from
   the 0.1.0 library too. */
static inline gg_stats stats_0_1(const gg_sim* sim) {
    gg_stats s;
    memset(&s, 0, sizeof s);
    s.struct_size = offsetof(gg_stats, repeat_collisions);
    assert_gg_ok(gg_sim_get_stats(sim, &s));
    return s;
}
#define read_stats stats_0_1

/* ---- a watchdog: a call that does not return in time fails the test ---- */

static inline const char** watched_call(void) {
    static const char* what = "";
    return &what;
}

static inline void on_watchdog_alarm(int sig) {
    (void)sig;
    static const char msg[] = "watchdog: a call did not return within its time bound in ";
    const char* what = *watched_call();
    ssize_t w = write(2, msg, sizeof msg - 1);
    w = write(2, what, strlen(what));
    w = write(2, "\n", 1);
    (void)w;
    _exit(1);
}

/* True under valgrind (its preload library is in LD_PRELOAD). */
static inline int under_valgrind(void) {
    const char* preload = getenv("LD_PRELOAD");
    return preload && strstr(preload, "vgpreload");
}

/* Seconds, scaled up under valgrind and under the sanitizers' slower code. */
static inline void watchdog(const char* what, unsigned seconds) {
    if (under_valgrind()) seconds *= 40;
    *watched_call() = what;
    signal(SIGALRM, on_watchdog_alarm);
    alarm(seconds);
}

static inline void watchdog_off(void) { alarm(0); }

static inline double seconds_since(const struct timespec* t0) {
    struct timespec t1;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    return (double)(t1.tv_sec - t0->tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0->tv_nsec);
}

/* A small deterministic generator for the tests' own velocities. */
static inline double uniform(uint64_t* s) {
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) * (1.0 / 9007199254740992.0);
}

/* ---- a temporary folder per test (setup and teardown for cmocka) ---- */

static inline char* test_dir(void) {
    static char dir[64];
    return dir;
}

static inline int setup_dir(void** state) {
    (void)state;
    strcpy(test_dir(), "/tmp/gg_hostile_XXXXXX");
    return mkdtemp(test_dir()) ? 0 : -1;
}

static inline int teardown_dir(void** state) {
    (void)state;
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", test_dir());
    return system(cmd) == 0 ? 0 : -1;
}

static inline void path_in_dir(char* out, size_t size, const char* name) {
    snprintf(out, size, "%s/%s", test_dir(), name);
}

/* Runs the group; one test alone (the watchdog ends the whole program):
   GG_TEST_FILTER=name. */
#define run_hostile_group(name, tests)                                                  \
    (getenv("GG_TEST_FILTER") ? cmocka_set_test_filter(getenv("GG_TEST_FILTER")) : (void)0, \
     cmocka_run_group_tests_name(name, tests, NULL, NULL))

#endif
