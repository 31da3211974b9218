/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _POSIX_C_SOURCE 200809L
/* One handle, two threads: the second is refused with GG_ERR_BUSY, and the
   handle is free again once the owner's call has returned.
   Part of the hostile suite (support/hostile.h): 0.1.0 functions only, so
   that it also runs against the 0.1.0 library, where each test failed. */
#include <pthread.h>
#include <stdlib.h>
#include <time.h>

#include "support/hostile.h"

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
        cmocka_unit_test(test_second_thread_is_refused),
    };
    return run_hostile_group("hostile_threads", tests);
}
