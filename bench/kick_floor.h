/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The floor under the cost of a kick: what no exact simulation of the
   driven gas can skip at every kick, written as a plain C loop. Per disk:
   its position advanced over the period and wrapped into the box, two
   uniform increments from xoshiro256++ on the engine's stream design (four
   lanes, disk k drawing from lane k mod 4, doubles made by the exponent),
   the new velocity, the energy gained, the velocity sum; then a second pass
   subtracting the mean velocity. No collisions, no prediction, no SIMD
   written out (the compiler may vectorise what it can). gg_bench divides
   the engine's cost per disk per kick by this one, at the same N, on the
   same core. */
#ifndef GG_KICK_FLOOR_H
#define GG_KICK_FLOOR_H

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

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

/* Uniform in [-1, 1), as the engine's kick lanes make it: (r >> 12) as the
   mantissa of a number in [2, 4), minus 3. */
static inline double floor_symmetric(floor_rng* g) {
    const uint64_t bits = (floor_next(g) >> 12) | 0x4000000000000000u;
    double x;
    memcpy(&x, &bits, sizeof x);
    return x - 3.0;
}

/* ns per disk per kick of the floor loop for n disks, timed (by
   now_seconds(), so --cpu applies) over about `seconds`, best of three
   rounds. The result of the arithmetic is kept so that the compiler cannot
   drop it. */
/* Four lanes stepped together, as the engine's XoshiroLanes steps them: word
   w of lanes 2h, 2h + 1 in one 128-bit vector (GCC and Clang vector types;
   lane by lane elsewhere). */
typedef struct {
    floor_rng lane[4];
} floor_lanes;

static inline void floor_draw4(floor_lanes* g, double out[4]) {
#if defined(__GNUC__)
    typedef uint64_t u2 __attribute__((vector_size(16)));
    typedef double d2 __attribute__((vector_size(16)));
    for (int h = 0; h < 2; ++h) {
        u2 s[4];
        for (int w = 0; w < 4; ++w) s[w] = (u2){g->lane[2 * h].s[w], g->lane[2 * h + 1].s[w]};
        const u2 sum = s[0] + s[3];
        const u2 r = ((sum << 23) | (sum >> 41)) + s[0];
        const u2 t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = (s[3] << 45) | (s[3] >> 19);
        for (int w = 0; w < 4; ++w) {
            g->lane[2 * h].s[w] = s[w][0];
            g->lane[2 * h + 1].s[w] = s[w][1];
        }
        const u2 bits = (r >> 12) | (u2){0x4000000000000000u, 0x4000000000000000u};
        d2 x;
        memcpy(&x, &bits, sizeof x);
        x -= (d2){3.0, 3.0};
        memcpy(out + 2 * h, &x, sizeof x);
    }
#else
    for (int l = 0; l < 4; ++l) out[l] = floor_symmetric(&g->lane[l]);
#endif
}

/* ns per disk per kick of the floor loop for n disks (a multiple of 4),
   timed (by now_seconds(), so --cpu applies) over about `seconds`, best of
   three rounds. Positions are advanced, not wrapped: the engine wraps them
   only when it rebuilds its near list. The result of the arithmetic is kept
   so that the compiler cannot drop it. */
static double kick_floor_ns(int64_t n, double period, double seconds) {
    const double dv = 0.001;
    n -= n % 4;
    double* x = malloc((size_t)n * 4 * sizeof(double));
    if (!x) exit(1);
    double *y = x + n, *vx = x + 2 * n, *vy = x + 3 * n;
    floor_lanes g = {{{{0x9e3779b97f4a7c15u, 0xbf58476d1ce4e5b9u, 0x94d049bb133111ebu, 1u}},
                      {{0x94d049bb133111ebu, 0x9e3779b97f4a7c15u, 2u, 0xbf58476d1ce4e5b9u}},
                      {{0xbf58476d1ce4e5b9u, 3u, 0x9e3779b97f4a7c15u, 0x94d049bb133111ebu}},
                      {{4u, 0x94d049bb133111ebu, 0xbf58476d1ce4e5b9u, 0x9e3779b97f4a7c15u}}}};
    for (int64_t i = 0; i < n; ++i) {
        x[i] = 0.5 * (floor_symmetric(&g.lane[0]) + 1.0);
        y[i] = 0.5 * (floor_symmetric(&g.lane[0]) + 1.0);
        vx[i] = 0.05 * floor_symmetric(&g.lane[0]);
        vy[i] = 0.05 * floor_symmetric(&g.lane[0]);
    }
    double best = INFINITY, gained = 0.0;
    for (int round = 0; round < 3; ++round) {
        int64_t kicks = 0;
        const double t0 = now_seconds();
        double wall = 0.0;
        while (wall < seconds / 3) {
            for (int rep = 0; rep < 64; ++rep, ++kicks) {
                double sx = 0.0, sy = 0.0, gain = 0.0;
                for (int64_t i = 0; i < n; i += 4) {
                    double ax[4], ay[4];
                    floor_draw4(&g, ax);
                    floor_draw4(&g, ay);
                    for (int l = 0; l < 4; ++l) {
                        const int64_t k = i + l;
                        const double a = dv * ax[l], b = dv * ay[l];
                        x[k] += vx[k] * period;
                        y[k] += vy[k] * period;
                        gain += vx[k] * a + vy[k] * b + 0.5 * (a * a + b * b);
                        vx[k] += a;
                        vy[k] += b;
                        sx += vx[k];
                        sy += vy[k];
                    }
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
