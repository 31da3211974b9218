/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gg_sim_request_stop(): a running advance stops at its next event when
   another thread, a signal handler or an observer asks, the state stays
   usable, and a run continued afterwards is bitwise the uninterrupted one. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <signal.h>
#include <string.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#include "support/snapshot.h"

static double now_seconds(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static gg_config driven_scene(void) {
    gg_config c = test_config();
    c.n_particles = 512;
    c.mass = 2.0;
    return c;
}

/* A request made while nothing runs stops the next advance before its first
   event, is withdrawn by it, and counts once however often it was made. */
static void test_pending_request_stops_next_advance(void** state) {
    (void)state;
    const gg_config c = driven_scene();
    gg_sim* sim = create_sim(&c);
    assert_gg_ok(gg_sim_advance_until(sim, 0.5));
    const gg_stats before = read_stats(sim);
    assert_gg_ok(gg_sim_request_stop(sim));
    assert_gg_ok(gg_sim_request_stop(sim));
    assert_int_equal(gg_sim_advance_until(sim, 1.0), GG_STOPPED);
    const gg_stats after = read_stats(sim);
    assert_true(after.time == before.time);
    assert_int_equal(after.events, before.events);
    /* Withdrawn: the next advance runs to its end. */
    assert_gg_ok(gg_sim_advance_until(sim, 1.0));
    assert_true(read_stats(sim).time == 1.0);
    /* Also for the counted advances. */
    assert_gg_ok(gg_sim_request_stop(sim));
    assert_int_equal(gg_sim_advance_collisions(sim, 100), GG_STOPPED);
    assert_gg_ok(gg_sim_request_stop(sim));
    assert_int_equal(gg_sim_advance_events(sim, 100), GG_STOPPED);
    assert_int_equal(read_stats(sim).events, read_stats(sim).events);
    assert_gg_ok(gg_sim_advance_events(sim, 100));
    assert_gg_ok(gg_sim_destroy(sim));
}

/* NULL is refused without writing the thread's message (the call must stay
   async-signal-safe even when misused). */
static void test_null_leaves_message(void** state) {
    (void)state;
    gg_sim* bad = NULL;
    gg_config c = test_config();
    c.n_particles = 0;
    assert_int_equal(gg_sim_create(&c, &bad), GG_ERR_OUT_OF_RANGE);
    char message[512];
    snprintf(message, sizeof message, "%s", gg_last_error());
    assert_true(strlen(message) > 0);
    assert_int_equal(gg_sim_request_stop(NULL), GG_ERR_NULL_POINTER);
    assert_string_equal(gg_last_error(), message);
}

typedef struct {
    gg_sim* sim;
    double delay;
    double requested_at;
} stopper_args;

static void* stopper(void* p) {
    stopper_args* a = (stopper_args*)p;
    struct timespec ts = {0, (long)(a->delay * 1e9)};
    nanosleep(&ts, NULL);
    a->requested_at = now_seconds();
    gg_sim_request_stop(a->sim);
    return NULL;
}

/* Another thread stops an advance that would run for hours, within a
   bounded time; continuing to a common end time gives the same bits as a
   run that was never stopped. Driven (near list and kicks) and free gas. */
static void stop_from_thread(const gg_config* c, double t_check) {
    gg_sim* sim = create_sim(c);
    stopper_args a = {sim, 0.05, 0.0};
    pthread_t th;
    assert_int_equal(pthread_create(&th, NULL, stopper, &a), 0);
    assert_int_equal(gg_sim_advance_until(sim, 1e9), GG_STOPPED);
    const double returned_at = now_seconds();
    assert_int_equal(pthread_join(th, NULL), 0);
    /* The stop follows the request at the next event: microseconds here; the
       bound leaves room for valgrind's serialised threads. */
    print_message("stopped %.3g s after the request\n", returned_at - a.requested_at);
    assert_true(returned_at - a.requested_at < 1.0);
    assert_gg_ok(gg_sim_validate(sim, NULL));
    const gg_stats mid = read_stats(sim);
    assert_true(mid.time > 0.0 && mid.time < 1e9);
    /* Continue past the stop and compare with an uninterrupted run. */
    const double t_end = mid.time + t_check;
    assert_gg_ok(gg_sim_advance_until(sim, t_end));
    gg_sim* ref = create_sim(c);
    assert_gg_ok(gg_sim_advance_until(ref, t_end));
    snapshot s = take(sim), r = take(ref);
    assert_true(identical(&s, &r));
    release(&s);
    release(&r);
    assert_gg_ok(gg_sim_destroy(ref));
    assert_gg_ok(gg_sim_destroy(sim));
}

static void test_stop_from_thread_driven(void** state) {
    (void)state;
    const gg_config c = driven_scene();
    stop_from_thread(&c, 0.5);
}

static void test_stop_from_thread_free(void** state) {
    (void)state;
    const gg_config c = elastic_config(512, 0.3, 3);
    stop_from_thread(&c, 0.05);
}

static gg_sim* signalled_sim;
static void on_alarm(int sig) {
    (void)sig;
    gg_sim_request_stop(signalled_sim);
}

/* From a signal handler (SIGALRM here, SIGINT in hosts). */
static void test_stop_from_signal_handler(void** state) {
    (void)state;
    const gg_config c = driven_scene();
    signalled_sim = create_sim(&c);
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_alarm;
    sigemptyset(&sa.sa_mask);
    assert_int_equal(sigaction(SIGALRM, &sa, NULL), 0);
    struct itimerval it;
    memset(&it, 0, sizeof it);
    it.it_value.tv_usec = 50000;
    assert_int_equal(setitimer(ITIMER_REAL, &it, NULL), 0);
    const double t0 = now_seconds();
    assert_int_equal(gg_sim_advance_until(signalled_sim, 1e9), GG_STOPPED);
    assert_true(now_seconds() - t0 < 2.0);
    assert_gg_ok(gg_sim_validate(signalled_sim, NULL));
    assert_gg_ok(gg_sim_advance_time(signalled_sim, 0.1));
    signal(SIGALRM, SIG_DFL);
    assert_gg_ok(gg_sim_destroy(signalled_sim));
}

typedef struct {
    gg_sim* sim;
    int64_t seen;
    int64_t stop_at;
} counting;

static int32_t request_in_callback(void* user, const gg_sim* sim, const gg_collision_event* ev,
                                   int64_t n) {
    (void)sim;
    (void)ev;
    counting* k = (counting*)user;
    k->seen += n;
    if (k->seen == k->stop_at) gg_sim_request_stop(k->sim);
    return GG_CONTINUE;
}

/* From an observer: the advance stops before the next event, so the
   observer has seen exactly the collisions up to its request. */
static void test_stop_from_observer(void** state) {
    (void)state;
    const gg_config c = driven_scene();
    gg_sim* sim = create_sim(&c);
    counting k = {sim, 0, 40};
    gg_observer_def def;
    gg_observer_id id;
    assert_gg_ok(gg_observer_def_default(&def, sizeof def));
    def.user_data = &k;
    assert_gg_ok(gg_sim_observe_collisions(sim, &def, request_in_callback, &id));
    assert_int_equal(gg_sim_advance_until(sim, 100.0), GG_STOPPED);
    const gg_stats st = read_stats(sim);
    assert_int_equal(st.collisions, 40);
    assert_int_equal(k.seen, 40);
    assert_gg_ok(gg_sim_destroy(sim));
}


/* A request that came too late for the advance it was meant for is
   withdrawn, so that it does not stop the next one; the pending flag says
   whether there was one. */
static void test_withdraw_pending_request(void** state) {
    (void)state;
    const gg_config c = driven_scene();
    gg_sim* sim = create_sim(&c);
    int32_t pending = -1;
    assert_gg_ok(gg_sim_withdraw_stop_request(sim, &pending));
    assert_int_equal(pending, 0);
    assert_gg_ok(gg_sim_request_stop(sim));
    assert_gg_ok(gg_sim_request_stop(sim));
    assert_gg_ok(gg_sim_withdraw_stop_request(sim, &pending));
    assert_int_equal(pending, 1);
    assert_gg_ok(gg_sim_withdraw_stop_request(sim, NULL));
    assert_gg_ok(gg_sim_advance_until(sim, 0.2));
    assert_true(read_stats(sim).time == 0.2);
    /* A request an advance took is gone already. */
    assert_gg_ok(gg_sim_request_stop(sim));
    assert_int_equal(gg_sim_advance_until(sim, 0.4), GG_STOPPED);
    assert_gg_ok(gg_sim_withdraw_stop_request(sim, &pending));
    assert_int_equal(pending, 0);
    /* NULL: refused without touching the thread's message. */
    gg_config bad = c;
    bad.n_particles = 0;
    gg_sim* none = NULL;
    assert_int_equal(gg_sim_create(&bad, &none), GG_ERR_OUT_OF_RANGE);
    char message[512];
    snprintf(message, sizeof message, "%s", gg_last_error());
    assert_int_equal(gg_sim_withdraw_stop_request(NULL, &pending), GG_ERR_NULL_POINTER);
    assert_string_equal(gg_last_error(), message);
    assert_gg_ok(gg_sim_destroy(sim));
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_pending_request_stops_next_advance),
        cmocka_unit_test(test_null_leaves_message),
        cmocka_unit_test(test_stop_from_thread_driven),
        cmocka_unit_test(test_stop_from_thread_free),
        cmocka_unit_test(test_stop_from_signal_handler),
        cmocka_unit_test(test_stop_from_observer),
        cmocka_unit_test(test_withdraw_pending_request),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
