// SPDX-License-Identifier: GPL-3.0-or-later
// The single-disk predictions that are templates (included by engine.cpp,
// where they are inlined into the event loop, and by the files of the
// whole-window predictions): a disk's whole block from the grid, its listed
// partners, the search for its earliest contact over any visit of
// neighbours, and a pair's meeting noted in both disks' predictions; and a
// collision's restitution (engine.cpp and engine_groups.cpp).
#pragma once

#include <limits>

#include "collision/contact_time.hpp"
#include "common/inline.hpp"
#include "engine/engine.hpp"

namespace gg {

// Finds disk i's earliest event after time t, searching its whole block.
template <bool Sized>
void Engine::predict(int32_t i, double t) {
    if (near_.in_use()) {
        predict_listed<Sized>(i, t);
        return;
    }
    Pending& ev = pending_[i];
    ev.collision_time = std::numeric_limits<double>::infinity();
    ev.partner = -1;
    earliest_crossing(i, t, ev);
    const CellGrid::Coord& c = grid_.coord(i);
    earliest_collision<Sized>(i, t, ev, [&](auto&& f) { grid_.for_each_neighbour(c, f); });
    file(i);
}

// Listed: disk i's earliest collision after time t with its listed
// partners (no cell crossings while listed; between walls its wall
// contact, as the grid would find it: engine_walls.cpp), each at the image
// nearest at the epoch, which is the one nearest now (both disks are
// within half a skin of where they were at the build).
template <bool Sized>
void Engine::predict_listed(int32_t i, double t) {
    Pending& ev = pending_[i];
    ev.collision_time = std::numeric_limits<double>::infinity();
    ev.partner = -1;
    if (walls_.bounded) listed_wall(i, t, ev);
    const int32_t* first = near_.partners_begin(i);
    const int32_t* last = near_.partners_end(i);
    const Vec ri = motion_[i].r;
    earliest_collision<Sized>(i, t, ev, [&](auto&& f) {
        for (const int32_t* p = first; p != last; ++p) f(*p, near_.nearest_shift(motion_[*p].r - ri));
    });
    touched_in_window_.push_back(i);
    file(i);
}

// Lowers ev's collision candidate to disk i's earliest contact after time t
// (and before the horizon) with the disks that `block` visits: block(f)
// calls f(j, shift) for each disk j (and periodic image) of some cells
// around i's own. Of contacts at exactly the same time the lower slot wins,
// so that the result does not depend on the order of the visit.
template <bool Sized, class Block>
GG_ALWAYS_INLINE void Engine::earliest_collision(int32_t i, double t, Pending& ev, Block&& block) const {
    // The earliest time taken so far, or the horizon; at most the largest
    // double, so that the neighbours that cannot meet (+inf) fail the first
    // test below also in free scenes, before any candidate is found.
    double best = std::min(std::min(ev.collision_time, next_kick_), std::numeric_limits<double>::max());
    const Vec& vi = motion_[i].v;
    const double dt = t - epoch_;
    const Vec ri = motion_[i].r + vi * dt;
    // Read once: the walk's stores into ev could alias it for the compiler.
    const int32_t separated = separated_from_[i];
    // A sheared block (engine_shear.cpp) also passes the x velocity of j's
    // sliding image; the others do not, and compile to the plain test.
    block([&](int32_t j, const Vec& shift, auto... image_vx) GG_ALWAYS_INLINE_LAMBDA {
        if (j == i) return;
        const Motion& other = motion_[j];
        const Vec dr = other.r + other.v * dt + shift - ri;
        double tc;
        if constexpr (sizeof...(image_vx) == 0) {
            tc = t + contact_time(dr, vi, other.v, contact2<Sized>(i, j));
        } else {
            Vec vj = other.v;
            vj[0] += (image_vx + ...);
            tc = t + contact_time(dr, vi, vj, contact2<Sized>(i, j));
        }
        if (!(tc <= best)) return;
        if (tc == best && !(j < ev.partner)) return;
        // A pair whose last event was with each other and left it separating
        // (as measured by the collision itself) cannot meet again while at
        // contact: round-off in n . g' ~ 0 (R = 0, grazing) must not make it
        // collide again at once.
        if constexpr (Sized) {
            if (j == separated && separated_from_[j] == i && norm2(dr) < contact2<true>(i, j) * (1.0 + 1e-8)) return;
        } else {
            if (j == separated && separated_from_[j] == i && norm2(dr) < contact_guard2_) return;
        }
        best = tc;
        ev.collision_time = best;
        ev.partner = j;
        ev.partner_counter = pending_[j].counter;
    });
}

// The pair's meeting at tc, before the horizon, in both disks' predictions.
GG_ALWAYS_INLINE void Engine::note_pair(int32_t i, int32_t j, double tc) {
    Pending& a = pending_[i];
    Pending& b = pending_[j];
    if (tc < a.collision_time || (tc == a.collision_time && j < a.partner)) {
        a.collision_time = tc;
        a.partner = j;
        a.partner_counter = b.counter;
    }
    if (tc < b.collision_time || (tc == b.collision_time && i < b.partner)) {
        b.collision_time = tc;
        b.partner = i;
        b.partner_counter = a.counter;
    }
    with_event_.push_back(i);
    with_event_.push_back(j);
}

// The restitution of a collision of i and j at time t. TC model: a disk
// that collided less than tc ago collides elastically (last_collision_ is
// empty in scenes without it).
GG_ALWAYS_INLINE double Engine::restitution_now(int32_t i, int32_t j, double t) {
    if (last_collision_.empty()) return rule_.restitution;
    const double tc = params_.model.tc_time;
    const bool recent = t - last_collision_[i] < tc || t - last_collision_[j] < tc;
    last_collision_[i] = last_collision_[j] = t;
    return recent ? 1.0 : rule_.restitution;
}

template <bool Sized, bool Shear>
GG_ALWAYS_INLINE void Engine::predict_any(int32_t i, double t) {
    if constexpr (Shear)
        predict_sheared<Sized>(i, t);
    else
        predict<Sized>(i, t);
}

}  // namespace gg
