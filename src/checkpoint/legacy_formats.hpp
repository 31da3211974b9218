// SPDX-License-Identifier: GPL-3.0-or-later
// Checkpoint formats 2 to 4, which stored the engine's members as it kept
// them (0.2 and the builds up to format 5), read into a SavedState
// (engine/saved_state.hpp). Format 4 added, to format 3, the kick lanes
// beyond the first, the storage order's schedule and the near list; format
// 3, to format 2, the immediate repeats.
//
// What is dropped: the cell lists and the near list's pairs (rebuilt on
// load), the near list's last kick (the epoch, while a list is in use) and
// speed cap (derived), each disk's collision counter (its predictions keep
// how often their partner collided since). What an older format lacks:
// format 3 and 2, the kick lanes beyond the first (they start where the
// seed puts them, so such a checkpoint continues reproducibly but not as
// its writer continued it), no near list in use, the storage order's kick
// schedule at 0; format 2, the repeats (none counted, no pair left
// approaching).
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/failure.hpp"
#include "engine/engine.hpp"
#include "engine/saved_state.hpp"

namespace gg {

// The fewest payload bytes one disk takes in formats 2 to 4.
inline constexpr size_t kLegacyBytesPerDisk = 84;

// Reads the engine part of a checkpoint of `version` (2 to 4), of a scene
// with parameters p, into s; fails when it is truncated or too long.
Failure read_legacy_state(const unsigned char* data, size_t size, uint32_t version, const EngineParams& p,
                          SavedState& s);

}  // namespace gg
