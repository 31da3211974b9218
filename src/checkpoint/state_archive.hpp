// SPDX-License-Identifier: GPL-3.0-or-later
// What a checkpoint stores of a simulation: every field that determines the
// future of the run, each listed once in the order of the payload, for both
// directions (A = ArchiveWriter or ArchiveSizer with a const Self, or
// ArchiveReader). Each class lists its fields here and names this struct
// its friend.
//
// Stored as the engine keeps them: the clock, the next kick and the epoch
// once; per disk (in slot order) its motion record, id, separated partner,
// pending event (with its collision counter) and, with the TC model only,
// its last collision time; the counters, energy sums, collapse watch and
// random streams; the cell lists. What derives from these is rebuilt on
// load: slot_of_ (the inverse of id_of_) and the event calendar (the pending
// events before the next kick, at their times). The calendar's layout
// changes only its cost, never the order of events, so a loaded simulation
// continues bit for bit.
#pragma once

#include <cstdint>
#include <string>

#include "engine/engine.hpp"

namespace gg {

struct StateArchive {
    template <class A, class Self>
    static void engine(A& a, Self& e) {
        a.field(e.now_);
        a.field(e.next_kick_);
        a.field(e.epoch_);
        a.field(e.motion_);
        a.field(e.id_of_);
        a.field(e.separated_from_);
        a.field(e.last_collision_);
        a.field(e.pending_);
        a.field(e.next_renumber_);
        a.field(e.counters_);
        sum(a, e.injected_);
        sum(a, e.dissipated_);
        a.field(e.initial_energy_);
        a.field(e.last_collision_time_);
        a.field(e.same_time_collisions_);
        generator(a, e.rng_.placement);
        generator(a, e.rng_.velocities);
        generator(a, e.rng_.kicks);
        generator(a, e.rng_.kick_times);
        generator(a, e.rng_.rotation);
        a.field(e.grid_.head_);
        a.field(e.grid_.next_);
        a.field(e.grid_.coord_);
    }

    // Format 3 on: the immediate repeats (docs/model.md), after engine(): the
    // count, and per slot the partner its last collision left approaching
    // (none stored when the scene keeps none). A format 2 checkpoint has
    // neither: the count starts at 0, and no pair is left approaching.
    template <class A, class Self>
    static void repeats(A& a, Self& e) {
        a.field(e.repeat_collisions_);
        a.field(e.approaching_partner_);
    }

    // Format 4 on, after repeats(): the kick lanes beyond the first
    // (rng/xoshiro256pp.hpp), the storage-order schedule and the near list
    // (engine/engine.hpp): whether the engine is listed, its skin, the motion
    // bounds and the pairs (each disk's partners derive from them). A format 3
    // checkpoint has none of them: its lanes start where the seed puts
    // them, it is not listed (its cells are current), and its next kick
    // builds a list.
    template <class A, class Self>
    static void kick_state(A& a, Self& e) {
        for (auto& g : e.rng_.kick_lanes) generator(a, g);
        a.field(e.renumbered_at_kick_);
        a.field(e.near_.in_use_);
        a.field(e.near_.bounds_.skin);
        a.field(e.near_.bounds_.reach);
        a.field(e.near_.since_);
        a.field(e.near_.bounds_.speed2);
        a.field(e.near_.cap2_);
        a.field(e.near_.pairs_);
    }

    // The fewest payload bytes the engine state of one disk takes (its
    // records in engine(): motion, id, separated partner, pending event, cell
    // link and cell; last-collision times and the cells' heads not
    // counted). Checked before an engine of N disks is allocated.
    static size_t min_bytes_per_disk();

    // After reading into an engine made from the checkpoint's configuration:
    // "" if the state is one the engine could have produced (sizes, index
    // ranges, list structure, clocks, finiteness, disks in their cells, no
    // overlaps), with the derived structures rebuilt; else what is wrong.
    // Guards against crafted or damaged checkpoints.
    static std::string complete_load(Engine& e);

private:
    template <class A, class Self>
    static void sum(A& a, Self& s) {
        a.field(s.sum_);
        a.field(s.comp_);
    }
    template <class A, class Self>
    static void generator(A& a, Self& g) {
        for (auto& w : g.s_) a.field(w);
        a.field(g.spare_);
        a.field(g.has_spare_);
    }
};

}  // namespace gg
