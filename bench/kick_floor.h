/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The floor under the cost of a kick: what no exact simulation of the
   driven gas can skip at every kick, written as a plain C loop. Per disk:
   its position advanced over the period and wrapped into the box, two
   uniform increments from one xoshiro256++ stream (the engine's generator
   and conversion), the new velocity, the energy gained, the velocity sum;
   then a second pass subtracting the mean velocity. No collisions, no
   prediction, no SIMD. gg_bench divides the engine's cost per disk per kick
   by this one, at the same N, on the same core. */
#ifndef GG_KICK_FLOOR_H
#define GG_KICK_FLOOR_H

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "bench_support.h"

typedef struct {
    uint64_t s[4];
} floor_rng;

static inline uint64_t floor_rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

static inline uint64_t floor_next(floor_rng* g) {
    uint64_t* s = g->s;
    const uint64_t result = floor_rotl(s[0] + s[3], 23) + s[0];
    const uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = floor_rotl(s[3], 45);
    return result;
}

/* Uniform in (-1, 1), as the engine's Xoshiro256pp::symmetric(). */
static inline double floor_symmetric(floor_rng* g) {
    return 2.0 * ((double)(floor_next(g) >> 11) * 0x1.0p-53) - 1.0;
}

/* ns per disk per kick of the floor loop for n disks, timed (by
   now_seconds(), so --cpu applies) over about `seconds`, best of three
   rounds. The result of the arithmetic is kept so that the compiler cannot
   drop it. */
static double kick_floor_ns(int64_t n, double period, double seconds) {
    const double L = 1.0, dv = 0.001;
    double* x = malloc((size_t)n * 4 * sizeof(double));
    if (!x) exit(1);
    double *y = x + n, *vx = x + 2 * n, *vy = x + 3 * n;
    floor_rng g = {{0x9e3779b97f4a7c15u, 0xbf58476d1ce4e5b9u, 0x94d049bb133111ebu, 1u}};
    for (int64_t i = 0; i < n; ++i) {
        x[i] = 0.5 * (floor_symmetric(&g) + 1.0);
        y[i] = 0.5 * (floor_symmetric(&g) + 1.0);
        vx[i] = 0.05 * floor_symmetric(&g);
        vy[i] = 0.05 * floor_symmetric(&g);
    }
    double best = INFINITY, gained = 0.0;
    for (int round = 0; round < 3; ++round) {
        int64_t kicks = 0;
        const double t0 = now_seconds();
        double wall = 0.0;
        while (wall < seconds / 3) {
            for (int rep = 0; rep < 64; ++rep, ++kicks) {
                double sx = 0.0, sy = 0.0, gain = 0.0;
                for (int64_t i = 0; i < n; ++i) {
                    double px = x[i] + vx[i] * period, py = y[i] + vy[i] * period;
                    px -= L * floor(px / L);
                    py -= L * floor(py / L);
                    x[i] = px;
                    y[i] = py;
                    const double ax = dv * floor_symmetric(&g), ay = dv * floor_symmetric(&g);
                    gain += vx[i] * ax + vy[i] * ay + 0.5 * (ax * ax + ay * ay);
                    vx[i] += ax;
                    vy[i] += ay;
                    sx += vx[i];
                    sy += vy[i];
                }
                const double mx = sx / (double)n, my = sy / (double)n;
                for (int64_t i = 0; i < n; ++i) {
                    vx[i] -= mx;
                    vy[i] -= my;
                }
                gained += gain;
            }
            wall = now_seconds() - t0;
        }
        best = fmin(best, 1e9 * wall / ((double)kicks * (double)n));
    }
    if (!isfinite(gained)) best = NAN;
    free(x);
    return best;
}

#endif
