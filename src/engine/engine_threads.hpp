// SPDX-License-Identifier: GPL-3.0-or-later
// What a simulation with a pool of threads keeps (engine_threads.cpp, the
// split kick; engine_groups.cpp, the window's events by groups).
#pragma once

#include <chrono>
#include <memory>
#include <vector>

#include "engine/engine.hpp"
#include "engine/group_window.hpp"
#include "engine/reorder_twins.hpp"
#include "engine/split_tuner.hpp"
#include "parallel/split_sort.hpp"
#include "parallel/thread_pool.hpp"
#include "rng/xoshiro_jump.hpp"

namespace gg {

struct Engine::Threads {
    Threads(int32_t n, bool split);  // engine_threads.cpp
    ThreadPool pool;
    int32_t min_disks;           // disks per task at which a pass may split (0: always)
    bool tuned;                  // above min_disks, split where SplitTuner says
    SplitTuner tuner;
    bool split_now = false;      // the passes of this kick split
    bool groups_now = false;     // and its window's events may run by groups
    bool timing = false;         // the period the last kick opened is being timed for the tuner
    std::chrono::steady_clock::time_point kick_start;
    int32_t chunk_n = -1;        // the disk count `jump` was formed for
    int32_t chunk = 0;           // disks per range: a multiple of kKickLanes
    std::unique_ptr<XoshiroJump> jump;  // chunk / 2 steps: one range of every lane
    std::vector<double> terms;   // gains of the ranges after the first
    std::vector<double> fastest;  // per range
    std::vector<std::vector<PairMeeting>> hits;  // per range of pairs
    PhaseTimes times;
    GroupWindow groups;  // engine_groups.cpp
    // The split renumbering's arrays (renumber_split.cpp), kept: fresh ones
    // would be faulted in page by page at every renumbering.
    struct Renumbering {
        std::vector<int32_t> key, start, old_of, new_of;
        std::vector<CellGrid::Coord> coord;  // each old slot's cell
        split_sort::Spans spans;
        ReorderTwins twins;
    } renumbering;
};

}  // namespace gg
