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

namespace gg {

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
        const uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
        const uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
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

    // The checkpoint (checkpoint/state_archive.hpp) writes and reads the state.
    friend struct StateArchive;
    friend class XoshiroLanes;

private:
    static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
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
// once (engine/kick_pass.cpp). Their doubles are made with 52 bits, by the
// exponent: (r >> 12) as the mantissa of a number in [2, 4), minus 3, which
// is exact and needs no integer-to-double conversion (which SSE2 and AVX2
// have only for one lane at a time).
class XoshiroLanes {
public:
    static constexpr uint64_t kTwo = 0x4000000000000000;  // 2.0: exponent 1, mantissa 0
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
        uint64_t &s0 = s_[0][l], &s1 = s_[1][l], &s2 = s_[2][l], &s3 = s_[3][l];
        const uint64_t r = rotl(s0 + s3, 23) + s0;
        const uint64_t t = s1 << 17;
        s2 ^= s0;
        s3 ^= s1;
        s1 ^= s2;
        s0 ^= s3;
        s2 ^= t;
        s3 = rotl(s3, 45);
        const uint64_t bits = (r >> 12) | kTwo;
        double x;
        std::memcpy(&x, &bits, sizeof x);
        return x - 3.0;
    }
    uint64_t (&words())[4][kKickLanes] { return s_; }

private:
    static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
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
