/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The floor under the cost of a kick: what no exact simulation of the
   driven gas can skip at every kick, written as a plain C loop. Per disk:
   its position advanced over the period and wrapped into the box, two
   uniform increments from xoshiro256++ on the engine's stream design (four
   lanes, disk k drawing from lane k mod 4, doubles made by the exponent),
   the new velocity, the energy gained, the velocity sum; then a second pass
   subtracting the mean velocity. No collisions, no prediction; the lanes
   on vectors, the rest as the compiler vectorises it. gg_bench divides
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

/* Four lanes stepped together, as the engine's kick pass steps them
   (engine/kick_pass.cpp): word w of the four lanes in one 256-bit vector
   (GCC and Clang vector types, two 128-bit halves where the target has no
   AVX2; lane by lane elsewhere). */
typedef struct {
    uint64_t s[4][4]; /* [word][lane] */
} floor_lanes;

#if defined(__GNUC__)
typedef uint64_t floor_u4 __attribute__((vector_size(32)));
typedef double floor_d4 __attribute__((vector_size(32)));
typedef struct {
    floor_u4 w[4];
} floor_state;
static inline __attribute__((always_inline)) void floor_draw4(floor_state* st, double out[4]) {
    floor_u4* s = st->w;
    const floor_u4 sum = s[0] + s[3];
    const floor_u4 r = ((sum << 23) | (sum >> 41)) + s[0];
    const floor_u4 t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = (s[3] << 45) | (s[3] >> 19);
    const floor_u4 two = {0x4000000000000000u, 0x4000000000000000u, 0x4000000000000000u, 0x4000000000000000u};
    const floor_u4 bits = (r >> 12) | two;
    floor_d4 x;
    memcpy(&x, &bits, sizeof x);
    x -= (floor_d4){3.0, 3.0, 3.0, 3.0};
    memcpy(out, &x, sizeof x);
}
#else
typedef floor_lanes floor_state;
static inline void floor_draw4(floor_state* g, double out[4]) {
    for (int l = 0; l < 4; ++l) {
        floor_rng one = {{g->s[0][l], g->s[1][l], g->s[2][l], g->s[3][l]}};
        out[l] = floor_symmetric(&one);
        for (int w = 0; w < 4; ++w) g->s[w][l] = one.s[w];
    }
}
#endif

/* `reps` kicks of the floor's loop over n disks (a multiple of 4); returns
   the energy gained. Compiled for the baseline and for AVX2: like the
   engine's kick pass, the floor runs the version the processor has. */
static inline __attribute__((always_inline)) double floor_kicks(double* x, double* y, double* vx, double* vy,
                                                                int64_t n, double period, floor_lanes* g,
                                                                int reps) {
    const double dv = 0.001;
    double gained = 0.0;
    floor_state st; /* the lanes held locally, where the stores into the disks cannot alias them */
    memcpy(&st, g, sizeof st);
    for (int rep = 0; rep < reps; ++rep) {
        double sx = 0.0, sy = 0.0, gain = 0.0;
        for (int64_t i = 0; i < n; i += 4) {
            double ax[4], ay[4];
            floor_draw4(&st, ax);
            floor_draw4(&st, ay);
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
    memcpy(g, &st, sizeof st);
    return gained;
}

static double floor_kicks_baseline(double* x, double* y, double* vx, double* vy, int64_t n, double period,
                                   floor_lanes* g, int reps) {
    return floor_kicks(x, y, vx, vy, n, period, g, reps);
}

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
__attribute__((target("avx2"))) static double floor_kicks_avx2(double* x, double* y, double* vx, double* vy,
                                                               int64_t n, double period, floor_lanes* g,
                                                               int reps) {
    return floor_kicks(x, y, vx, vy, n, period, g, reps);
}
#define FLOOR_KICKS (__builtin_cpu_supports("avx2") ? floor_kicks_avx2 : floor_kicks_baseline)
#else
#define FLOOR_KICKS floor_kicks_baseline
#endif

/* ns per disk per kick of the floor loop for n disks (a multiple of 4),
   timed (by now_seconds(), so --cpu applies) over about `seconds`, best of
   three rounds. Positions are advanced, not wrapped: the engine wraps them
   only when it rebuilds its near list. The result of the arithmetic is kept
   so that the compiler cannot drop it. */
static double kick_floor_ns(int64_t n, double period, double seconds) {
    n -= n % 4;
    double* x = malloc((size_t)n * 4 * sizeof(double));
    if (!x) exit(1);
    double *y = x + n, *vx = x + 2 * n, *vy = x + 3 * n;
    floor_rng seed = {{0x9e3779b97f4a7c15u, 0xbf58476d1ce4e5b9u, 0x94d049bb133111ebu, 1u}};
    floor_lanes g;
    for (int w = 0; w < 4; ++w)
        for (int l = 0; l < 4; ++l) g.s[w][l] = floor_next(&seed);
    for (int64_t i = 0; i < n; ++i) {
        x[i] = 0.5 * (floor_symmetric(&seed) + 1.0);
        y[i] = 0.5 * (floor_symmetric(&seed) + 1.0);
        vx[i] = 0.05 * floor_symmetric(&seed);
        vy[i] = 0.05 * floor_symmetric(&seed);
    }
    double (*const kicks_of)(double*, double*, double*, double*, int64_t, double, floor_lanes*, int) = FLOOR_KICKS;
    double best = INFINITY, gained = 0.0;
    for (int round = 0; round < 3; ++round) {
        int64_t kicks = 0;
        const double t0 = now_seconds();
        double wall = 0.0;
        while (wall < seconds / 3) {
            gained += kicks_of(x, y, vx, vy, n, period, &g, 64);
            kicks += 64;
            wall = now_seconds() - t0;
        }
        best = fmin(best, 1e9 * wall / ((double)kicks * (double)n));
    }
    if (!isfinite(gained)) best = NAN;
    free(x);
    return best;
}

#endif
