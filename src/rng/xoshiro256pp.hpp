// SPDX-License-Identifier: GPL-3.0-or-later
// xoshiro256++ 1.0 (Blackman & Vigna, public domain reference algorithm,
// https://prng.di.unimi.it/) with SplitMix64 seeding and jump() for
// independent streams.
//
// Written here rather than taken from GSL because the engine needs (a) a
// generator inlined into the per-kick loop over all disks (GSL calls through
// a function pointer), (b) 2^128-spaced independent streams via jump(), and
// (c) a 32-byte state that a checkpoint can store verbatim. The conversions
// to doubles below are ours so that results do not depend on the C++
// library's <random> distributions, whose algorithms are unspecified.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "common/inline.hpp"

namespace gg {

// One step of xoshiro256++ on the state words s0 .. s3, its output into
// `result`: the reference algorithm, written once for one generator (W =
// uint64_t, Xoshiro256pp and XoshiroLanes) and for several side by side (W
// a vector of words: the kick pass, engine/kick_pass.cpp), so that every
// lane of every version gives the bits of the reference. (Results are
// written through references: a vector returned by value would change the
// calling convention between the kick pass's versions.)
template <class W>
GG_ALWAYS_INLINE void xoshiro256pp_step(W& s0, W& s1, W& s2, W& s3, W& result) {
    const W sum = s0 + s3;
    result = ((sum << 23) | (sum >> 41)) + s0;
    const W t = s1 << 17;
    s2 ^= s0;
    s3 ^= s1;
    s1 ^= s2;
    s0 ^= s3;
    s2 ^= t;
    s3 = (s3 << 45) | (s3 >> 19);
}

// The kicks' uniform number in [-1, 1) from an output r (of words W, into
// doubles D): 52 random bits, by the exponent: (r >> 12) as the mantissa of
// a number in [2, 4), minus 3, which is exact and needs no integer-to-double
// conversion (which SSE2 and AVX2 have only for one lane at a time). `two`
// is kTwoBits and `three` 3.0 in every lane (given, so that a loop holds
// them in registers).
inline constexpr uint64_t kTwoBits = 0x4000000000000000;  // 2.0: exponent 1, mantissa 0
template <class D, class W>
GG_ALWAYS_INLINE void symmetric_by_exponent(const W& r, const W& two, const D& three, D& x) {
    const W bits = (r >> 12) | two;
    std::memcpy(&x, &bits, sizeof x);
    x -= three;
}

class Xoshiro256pp {
public:
    Xoshiro256pp() = default;

    // Seeds the four words from SplitMix64(seed), which never yields the
    // all-zero state.
    explicit Xoshiro256pp(uint64_t seed) {
        uint64_t z = seed;
        for (auto& w : s_) w = splitmix64(z);
    }

    uint64_t next() {
        uint64_t r;
        xoshiro256pp_step(s_[0], s_[1], s_[2], s_[3], r);
        return r;
    }

    // Uniform in [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

    // Uniform in (-1, 1) exclusive of both ends' exact values except -1 may
    // appear with probability 2^-53; symmetric enough for kicks.
    double symmetric() { return 2.0 * uniform() - 1.0; }

    // Standard normal by the Marsaglia polar method (deterministic on a
    // given libm build).
    double normal() {
        if (has_spare_) {
            has_spare_ = false;
            return spare_;
        }
        double u, v, s;
        do {
            u = symmetric();
            v = symmetric();
            s = u * u + v * v;
        } while (s >= 1.0 || s == 0.0);
        const double f = std::sqrt(-2.0 * std::log(s) / s);
        spare_ = v * f;
        has_spare_ = true;
        return u * f;
    }

    // Exponential with mean 1.
    double exponential() { return -std::log1p(-uniform()); }

    // Advances the state by 2^128 steps: calling it k times on a copy gives
    // the k-th of 2^128 non-overlapping streams.
    void jump() {
        static constexpr uint64_t kJump[] = {0x180ec6d33cfd0aba, 0xd5a61266f0c9392c,
                                             0xa9582618e03fc9aa, 0x39abdc4529b1661c};
        uint64_t t[4] = {0, 0, 0, 0};
        for (uint64_t word : kJump) {
            for (int b = 0; b < 64; ++b) {
                if (word & (uint64_t{1} << b)) {
                    for (int k = 0; k < 4; ++k) t[k] ^= s_[k];
                }
                next();
            }
        }
        for (int k = 0; k < 4; ++k) s_[k] = t[k];
        has_spare_ = false;
    }

    // The whole state, as a checkpoint keeps it (engine/saved_state.hpp):
    // the four words and a normal number drawn but not yet returned (0 when
    // there is none: a spare already returned is no part of the state).
    struct State {
        uint64_t s[4];
        double spare;
        uint8_t has_spare;  // 0 or 1
        uint8_t padding[7];
    };
    State state() const {
        State st{{s_[0], s_[1], s_[2], s_[3]}, has_spare_ ? spare_ : 0.0, static_cast<uint8_t>(has_spare_ ? 1 : 0), {}};
        return st;
    }
    // The caller checks the state first (valid_state).
    void set_state(const State& st) {
        for (int k = 0; k < 4; ++k) s_[k] = st.s[k];
        spare_ = st.spare;
        has_spare_ = st.has_spare == 1;
    }
    // A state the generator can be in: not all four words zero (a fixed
    // point), a spare only when flagged and then finite, padding zero.
    static bool valid_state(const State& st) {
        bool padding = true;
        for (const uint8_t b : st.padding) padding = padding && b == 0;
        return (st.s[0] | st.s[1] | st.s[2] | st.s[3]) != 0 && st.has_spare <= 1 && padding &&
               (st.has_spare ? std::isfinite(st.spare) : st.spare == 0.0);
    }

    friend class XoshiroLanes;
private:
    static uint64_t splitmix64(uint64_t& x) {
        uint64_t z = (x += 0x9e3779b97f4a7c15);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9;
        z = (z ^ (z >> 27)) * 0x94d049bb133111eb;
        return z ^ (z >> 31);
    }

    uint64_t s_[4] = {0, 0, 0, 0};
    double spare_ = 0.0;
    bool has_spare_ = false;
};

// The kicks draw from kKickLanes streams at once: disk slot k takes its
// increment from lane k mod kKickLanes (lane 0 is `kicks`, the others
// `kick_lanes`), so that the kick loop runs that many generators side by
// side instead of waiting on one generator's chain of state updates.
inline constexpr int kKickLanes = 4;

// kKickLanes generators stepped together, for the kicks: the same states,
// in each lane, as that lane's Xoshiro256pp stepped on its own, word w of
// every lane side by side (words()[w]), where a vector loop steps them at
// once (engine/kick_pass.cpp). Their doubles are made with 52 bits
// (symmetric_by_exponent).
class XoshiroLanes {
public:
    explicit XoshiroLanes(Xoshiro256pp* const (&g)[kKickLanes]) {
        for (int l = 0; l < kKickLanes; ++l)
            for (int w = 0; w < 4; ++w) s_[w][l] = g[l]->s_[w];
    }
    void store(Xoshiro256pp* const (&g)[kKickLanes]) const {
        for (int l = 0; l < kKickLanes; ++l)
            for (int w = 0; w < 4; ++w) g[l]->s_[w] = s_[w][l];
    }
    // Uniform in [-1, 1) from lane l, one step.
    double symmetric(int l) {
        uint64_t r;
        xoshiro256pp_step(s_[0][l], s_[1][l], s_[2][l], s_[3][l], r);
        double x;
        symmetric_by_exponent(r, kTwoBits, 3.0, x);
        return x;
    }
    uint64_t (&words())[4][kKickLanes] { return s_; }

private:
    alignas(32) uint64_t s_[4][kKickLanes];
};

// The named, independent streams of one simulation. Each purpose has its own
// stream so that, for example, switching the rotation policy leaves the kick
// noise unchanged.
struct RandomStreams {
    Xoshiro256pp placement;  // initial positions
    Xoshiro256pp velocities; // initial velocities
    Xoshiro256pp kicks;      // velocity increments, lane 0
    Xoshiro256pp kick_times; // Poisson kick spacing
    Xoshiro256pp rotation;   // Deltour-Barrat angles
    Xoshiro256pp kick_lanes[kKickLanes - 1];  // velocity increments, lanes 1 ..

    explicit RandomStreams(uint64_t seed) {
        Xoshiro256pp base(seed);
        Xoshiro256pp* all[] = {&placement, &velocities, &kicks, &kick_times, &rotation};
        for (Xoshiro256pp* s : all) {
            *s = base;
            base.jump();
        }
        // After the named streams, so that those stay what they were.
        for (Xoshiro256pp& s : kick_lanes) {
            s = base;
            base.jump();
        }
    }
};

}  // namespace gg
