/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: any bytes as a checkpoint, loaded three times: as they
   are (the checksum refuses almost every mutation), with the checksum
   recomputed, so that mutations reach the payload's own checks, and with
   one of the state's times (the clock, the next kick, the epoch of the
   positions: the first three doubles after the configuration) replaced,
   the checksum recomputed, by a value the input's last byte picks (one of
   kTimes, or the 8 bytes before it as a double). Loading must either fail
   with a status (and no handle), cheaply whatever N the bytes claim, or give
   a simulation that validates and runs (observed through detailed records
   on every other input). */
#include <stddef.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_bounds.h"

/* The format's checksum: FNV-1a 64 over bytes 0..31, then the payload from 40. */
static uint64_t checksum(const uint8_t* p, size_t size) {
    uint64_t h = 0xcbf29ce484222325ULL;
    for (size_t k = 0; k < size; ++k)
        if (k < 32 || k >= 40) h = (h ^ p[k]) * 0x100000001b3ULL;
    return h;
}

static void load_and_run(const uint8_t* data, size_t size) {
    gg_sim* sim = NULL;
    if (gg_sim_create_from_buffer(data, (int64_t)size, &sim) != GG_OK) {
        if (sim || gg_last_error()[0] == '\0') __builtin_trap();
        return;
    }
    if (gg_sim_validate(sim, NULL) != GG_OK) __builtin_trap();
    const gg_status st = run_bounded_observed(sim, size % 2);
    if (!gg_fuzz_run_ended_well(sim, st)) __builtin_trap();
    gg_sim_destroy(sim);
}

/* The clock, the next kick and the epoch: after the 40-byte header and the
   128-byte configuration. */
enum { kTimes0 = 40 + 128, kTimeFields = 3 };

/* Times at every bound: none, negative, huge, not finite, and near the
   others (a kick period of the default configuration, 0.002, apart). */
static double forged_time(const uint8_t* data, size_t size, double now, double next) {
    const double kTimes[] = {0.0,       -0.0,          -1.0,           1e10,          DBL_MAX,        -DBL_MAX,
                             INFINITY,  -INFINITY,     NAN,            now,           next,           now + 0.002,
                             next - 0.002, now * (1.0 + 1e-15), nextafter(next, 0.0), 1e300};
    const uint8_t pick = data[size - 1];
    if (pick < sizeof kTimes / sizeof kTimes[0]) return kTimes[pick];
    double t;
    memcpy(&t, data + size - 9, sizeof t);
    return t;
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    load_and_run(data, size);
    if (size < 40) return 0;
    uint8_t* fixed = malloc(size);
    if (!fixed) return 0;
    memcpy(fixed, data, size);
    const uint64_t h = checksum(fixed, size);
    memcpy(fixed + 32, &h, sizeof h);
    load_and_run(fixed, size);
    if (size >= kTimes0 + 8 * kTimeFields + 9) {
        double now, next;
        memcpy(&now, fixed + kTimes0, sizeof now);
        memcpy(&next, fixed + kTimes0 + 8, sizeof next);
        const double t = forged_time(data, size, now, next);
        memcpy(fixed + kTimes0 + 8 * (data[size - 2] % kTimeFields), &t, sizeof t);
        const uint64_t h2 = checksum(fixed, size);
        memcpy(fixed + 32, &h2, sizeof h2);
        load_and_run(fixed, size);
    }
    free(fixed);
    return 0;
}
