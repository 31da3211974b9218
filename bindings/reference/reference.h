/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the reference scenarios (reference_scenario.c, reference_mixture.c)
 * share: CHECK of the example programs, and the definition of their host
 * observers. */
#ifndef GG_REFERENCE_H
#define GG_REFERENCE_H

#include "granulargas/granulargas.h"

/* CHECK(call): fail main() with the library's message. */
#include "../../examples/example_support.h"

/* The host observers' delivery: batches of 64 records, `user` passed back. */
static inline gg_status reference_observer_def(gg_observer_def* def, void* user) {
    const gg_status st = gg_observer_def_default(def, sizeof *def);
    def->user_data = user;
    def->batch_size = 64;
    return st;
}

#endif
