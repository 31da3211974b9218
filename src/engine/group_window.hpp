// SPDX-License-Identifier: GPL-3.0-or-later
// What a window run by independent groups keeps (engine_groups.cpp): the
// groups, each task's tally of what its groups' events did to shared sums,
// and the grouped disks' records as they were at the kick, to undo the
// window if it must run serially after all.
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "engine/motion.hpp"
#include "engine/pending_event.hpp"
#include "engine/run_control.hpp"
#include "parallel/seeded_groups.hpp"

namespace gg {

class Engine;

// One event a group's task processed: its time and the disk it fired at
// (the calendar's order is by both), and the energy a collision dissipated.
struct GroupEvent {
    double t;
    int32_t slot;
    bool collided;  // a collision (else a stale event or a resting contact)
    double energy;
};

// What one task's groups did to the engine's shared state, applied after
// the window in the serial order (engine_groups.cpp, merge_groups).
struct GroupTally {
    std::vector<GroupEvent> events;
    std::vector<int32_t> touched;      // for touched_in_window_
    std::vector<int32_t> approaching;  // for approaching_set_
    int64_t stale = 0, roundoff = 0, repeats = 0;
    double speed2 = 0.0;   // the largest squared speed a collision gave
    bool anomaly = false;  // something the groups' bounds exclude happened: undo
    void clear() {
        events.clear();
        touched.clear();
        approaching.clear();
        stale = roundoff = repeats = 0;
        speed2 = 0.0;
        anomaly = false;
    }
};

struct GroupWindow {
    parallel::SeededGrouper grouper;
    std::vector<parallel::Seed> seeds;
    parallel::SparseGroups groups;
    std::vector<int32_t> group_of;  // per slot: its group in this window, or -1 (alone)
    std::vector<GroupTally> tallies;  // per task
    std::atomic<int32_t> next{0};     // the next group a task takes
    std::vector<GroupEvent> merged;
    // The grouped disks' records at the kick, in members' order.
    std::vector<Motion> motion;
    std::vector<PendingEvent> pending;
    std::vector<int32_t> separated, approaching;
    std::vector<double> last_collision;
};

// A listed window's events by groups, for an engine with a pool
// (engine_groups.cpp): made at each kick whose predictions left the
// calendar unfiled.
class GroupedWindow {
public:
    explicit GroupedWindow(Engine& e) : e_(e) {}
    // A scene whose listed windows may run by groups.
    static bool scene(const Engine& e);
    // After the kick's predictions (its result r, the observers' control):
    // the window by groups, or the calendar filed for the serial loop.
    void after_listed_kick(double t_end, int64_t collision_target, int64_t event_target, RunResult r,
                           Control control);

private:
    bool may_run(double t_end, int64_t collision_target, int64_t event_target) const;
    bool run();
    void save_grouped();
    void restore_grouped();
    void run_group(int32_t k, GroupTally& tally);
    void group_collision(int32_t i, double t, int32_t k, GroupTally& tally);
    void group_predict(int32_t i, double t, int32_t k, GroupTally& tally);
    bool merge_groups();

    Engine& e_;
};

}  // namespace gg
