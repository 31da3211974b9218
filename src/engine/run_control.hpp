// SPDX-License-Identifier: GPL-3.0-or-later
// The engine's counters, why a run returns, and the schedule constants of
// its bookkeeping (engine/engine.hpp).
#pragma once

#include <cstdint>

namespace gg {

struct Counters {
    int64_t collisions = 0;
    int64_t kicks = 0;
    int64_t cell_crossings = 0;
    int64_t stale_events = 0;
    int64_t roundoff_contacts = 0;  // predicted contacts found not approaching (no velocity change)
};

// Why a run returned.
// LawFailed: the host's restitution law refused a collision (law_failure()
// says why), which was then not processed; NoLaw: the law is the host's
// and none is set (nothing was processed); SpeedLimit: the next kick or
// collision would take a disk past the speed limit (limit_failure() says
// which; engine/speed_guard.cpp) and was not processed.
enum class RunResult {
    Done,
    Stopped,
    CallbackFailed,
    NoEvents,
    Collapse,
    NotFinite,
    Stalled,
    LawFailed,
    NoLaw,
    SpeedLimit
};

// A count of collisions (or of events without kicks) that nothing can bring
// any closer is given up (RunResult::NoEvents): exactly when every disk
// moves alike, else after the disks have moved, at their rms speed relative
// to the centre of mass, kQuietSpan L^2 / sigma without one collision (a
// pair whose relative orbit on the torus closes without a contact has
// covered it after about L^2 / sigma). Checked every kQuietCheck events
// (collisions and crossings, at least 8 N), on the test that schedules the
// renumbering (no cost per event). The same check finds a clock that has
// not moved over kQuietCheck crossings (RunResult::Stalled): a disk so
// fast that crossing a cell takes less than the clock's resolution.
inline constexpr double kQuietSpan = 100.0;
inline constexpr int64_t kQuietCheck = 65536;

// Storage order (engine/renumber.cpp): systems from this size on keep their
// disks in cell order, refreshed every kRenumberEvents x N collisions and
// crossings (free scenes) or every kRenumberKicks kicks (driven scenes).
inline constexpr int32_t kRenumberMinDisks = 16384;
inline constexpr int64_t kRenumberEvents = 8;
inline constexpr int64_t kRenumberKicks = 64;
// The epoch of the positions also moves when a disk has travelled this many
// box lengths along an axis since the last move (Engine::process_crossing).
inline constexpr double kEpochSpan = 16.0;

}  // namespace gg
