// SPDX-License-Identifier: GPL-3.0-or-later
// Keyed draws: a generator that depends only on a key and on what names
// one collision (the two disks' ids, its time and their velocities before
// it), not on how many numbers were drawn before it. gg_config::rotation_draws = GG_ROTATION_DRAWS_KEYED
// takes the Deltour-Barrat angles from it, so that collisions of disjoint
// groups of disks can be processed in any order, on any thread, and give
// the same angles (docs/model.md, "Where the angles come from").
#pragma once

#include <cstdint>
#include <cstring>

#include "rng/xoshiro256pp.hpp"

namespace gg {

// SplitMix64's output function (Steele, Lea and Flood): a bijection of the
// 64-bit words whose every output bit depends on every input bit.
inline uint64_t mix64(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9;
    z = (z ^ (z >> 27)) * 0x94d049bb133111eb;
    return z ^ (z >> 31);
}

// The key of a seed's keyed rotation draws. The named streams
// (RandomStreams) start from SplitMix64's sequence from the seed itself and
// jump from there; the key hashes the seed offset by its own constant, so
// that it is none of their words.
inline uint64_t rotation_key(uint64_t seed) { return mix64(seed ^ 0x6b65796564726f74); }  // "keyedrot"

// The generator of one collision: seeded (Xoshiro256pp's SplitMix64
// seeding) by a chain of mix64 over the key, both ids (the lower first, so
// that the pair's order does not matter), the bits of t and those of the
// velocities v = (v_lo x, v_lo y, v_hi x, v_hi y) before the collision (the
// disk of the lower id first). The velocities tell apart the collisions of
// one pair at one time: an immediate repeat (docs/model.md) often follows at
// exactly the same t, and with the same angle again it can repeat for ever.
// Each link is a bijection of its input word, so distinct collisions of one
// key meet only by a 64-bit hash collision.
inline Xoshiro256pp keyed_stream(uint64_t key, int32_t id_lo, int32_t id_hi, double t, const double (&v)[4]) {
    uint64_t bits[5];
    std::memcpy(&bits[0], &t, sizeof(double));
    std::memcpy(&bits[1], v, sizeof v);
    const uint64_t ids = (static_cast<uint64_t>(static_cast<uint32_t>(id_lo)) << 32) | static_cast<uint32_t>(id_hi);
    uint64_t h = mix64(key + 0x9e3779b97f4a7c15);
    h = mix64(h ^ ids);
    for (const uint64_t b : bits) h = mix64(h ^ b);
    return Xoshiro256pp(h);
}

}  // namespace gg
