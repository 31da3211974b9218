// SPDX-License-Identifier: GPL-3.0-or-later
// What the split kick (engine/engine_threads.cpp) records and passes on.
#pragma once

#include <cstdint>

namespace gg {

// Seconds spent in each phase of the split kicks since Engine::set_threads:
// the kick pass, its serial sums, the mean's removal, the predictions' pair
// scan, their serial merge, the calendar's filing, and the choice of the
// window (near list builds, renumbering); and the kicks and the scans split.
struct KickPhaseTimes {
    double kick = 0.0, sums = 0.0, mean = 0.0, scan = 0.0, merge = 0.0, filing = 0.0, list = 0.0;
    int64_t kicks = 0, scans = 0;
    // CPU seconds of the pool's runs (ThreadPool): their critical path, and
    // the calling thread's share of them.
    double critical_cpu = 0.0, caller_cpu = 0.0;
    // The pool's runs, and those that had to wake a sleeping worker.
    int64_t runs = 0, wakeups = 0;
    // The tuner's trials (engine/split_tuner.hpp), those that chose the
    // split, and those that chose it with the window's events by groups.
    int64_t trials = 0, trials_split = 0, trials_groups = 0;
    // The windows' events by groups (engine/engine_groups.cpp): seconds
    // forming the groups, running them on the pool, and merging their sums
    // (or undoing them); the windows run so, and those tried and then run
    // serially (the formation or its checks refused, or undone), by reason.
    double group_form = 0.0, group_events = 0.0, group_merge = 0.0;
    int64_t windows_grouped = 0, windows_refused = 0, windows_undone = 0;
    // The renumberings done over the pool (engine/renumber_split.cpp).
    int64_t renumbers_split = 0;
};

// A listed pair (lower slot first) that meets at tc, before the next kick.
struct PairMeeting {
    int32_t i, j;
    double tc;
};

}  // namespace gg
