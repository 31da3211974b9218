/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the reference scenarios (reference_scenario.c, reference_mixture.c)
 * share: failing calls reported and main() ended, and the observer
 * definition of their host observers. */
#ifndef GG_REFERENCE_H
#define GG_REFERENCE_H

#include <stdio.h>

#include "granulargas/granulargas.h"

/* Runs a call; on failure prints it with the library's message and
 * returns 1 from the calling function. */
#define CHECK(call)                                                                       \
    do {                                                                                  \
        gg_status st_ = (call);                                                           \
        if (st_ != GG_OK) {                                                               \
            fprintf(stderr, "%s: %s (%s)\n", #call, gg_status_string(st_), gg_last_error()); \
            return 1;                                                                     \
        }                                                                                 \
    } while (0)

/* The host observers' delivery: batches of 64 records, `user` passed back. */
static inline gg_status reference_observer_def(gg_observer_def* def, void* user) {
    const gg_status st = gg_observer_def_default(def, sizeof *def);
    def->user_data = user;
    def->batch_size = 64;
    return st;
}

#endif
