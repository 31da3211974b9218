// SPDX-License-Identifier: GPL-3.0-or-later
// The engine part of a checkpoint of format 5: the fields of a SavedState
// (engine/saved_state.hpp) in the order of the payload, listed once for
// both directions (A = ArchiveWriter or ArchiveSizer with a const S, or
// ArchiveReader; checkpoint/archive.hpp). A vector is its length (uint64)
// and its elements; a bool one byte.
#pragma once

#include <cstddef>

#include "engine/saved_state.hpp"

namespace gg {

template <class A, class S>
void saved_state_fields(A& a, S& s) {
    a.field(s.time);
    a.field(s.next_kick);
    a.field(s.epoch);
    a.field(s.motion);
    a.field(s.id);
    a.field(s.separated_from);
    a.field(s.last_collision);
    a.field(s.events);
    a.field(s.cells);
    a.field(s.approaching_partner);
    a.field(s.next_renumber);
    a.field(s.renumbered_at_kick);
    a.field(s.counters);
    a.field(s.repeat_collisions);
    a.field(s.injected);
    a.field(s.dissipated);
    a.field(s.initial_energy);
    a.field(s.collapse_time);
    a.field(s.collapse_count);
    for (auto& g : s.streams) a.field(g);
    a.field(s.listed);
    a.field(s.near);
}

// The fewest payload bytes one disk takes in format 5: its motion, id,
// separated partner and pending event (cells, last collision times and
// repeat partners not counted). Checked before an engine of N disks is
// allocated.
inline constexpr size_t kSavedBytesPerDisk = sizeof(Motion) + 2 * sizeof(int32_t) + sizeof(SavedEvent);

}  // namespace gg
