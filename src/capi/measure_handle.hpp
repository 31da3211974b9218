// SPDX-License-Identifier: GPL-3.0-or-later
// The object behind the opaque gg_measure handle.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "common/failure.hpp"
#include "engine/engine.hpp"
#include "measure/measurement.hpp"
#include "measure/repeat_filter.hpp"

struct gg_measure {
    std::unique_ptr<gg::measure::Measurement> impl;
    std::vector<std::string> names;  // the kind's result names, then "callback_seconds"
    gg_sim* sim = nullptr;  // null once detached (or the simulation destroyed)
    gg_observer_id collisions_id = 0, kicks_id = 0, samples_id = 0;
    double start = 0, stop = 0;  // recording window, resolved at creation
    // Results are computed on demand and cached until new data arrive.
    mutable gg::measure::ResultSet cache;
    mutable bool cache_valid = false;
    std::vector<double> xy, v;    // scratch for one sample (2 N each)
    std::vector<double> w;        // and its spins (N), for kinds that read them
    bool fed = false;             // created detached: takes gg_measure_feed_* input
    // Attached: ran out of memory at some event; records nothing more (its
    // data so far stay readable), the advance failed with GG_ERR_OUT_OF_MEMORY.
    bool full = false;
    gg::EngineParams params;      // detached: the system fed samples must fit (speed limit)
    // Wall time spent in this measurement's callbacks ("callback_seconds").
    std::chrono::steady_clock::duration callback_time{};
    // def.repeat_window > 0: the collisions delivered leave out the
    // immediate repeats (measure/repeat_filter.hpp); kept is the scratch.
    std::unique_ptr<gg::measure::RepeatDetector> repeats;
    std::vector<gg_collision_event> kept;
};

namespace gg {

// How a measurement observes a simulation (capi/measure_observers.cpp).
// Registers the observers m's kind needs on sim, samples every `interval`
// from m->start; on failure m is detached again and the failure says why.
Failure attach_measure(gg_measure* m, gg_sim* sim, double interval);
// Removes m's observers from its simulation, if it still has one.
void detach_measure(gg_measure* m);
// Called by gg_sim_destroy for each measurement still attached: its
// observers die with the simulation, it keeps its data.
void orphan_measure(gg_measure* m);

// What m's observers deliver, also used to feed a detached measurement:
// events in time order, kept inside [start, stop]. GG_CONTINUE, or another
// value when the measurement could not take them (memory exhausted).
int32_t deliver_collisions(gg_measure* m, const gg_collision_event* ev, int64_t n);
int32_t deliver_kicks(gg_measure* m, const gg_kick_event* ev, int64_t n);
// One sample of the state at `time` (2 N values each, velocities in the
// kind's frame); the caller has checked the window.
void deliver_sample(gg_measure* m, double time, const double* xy, const double* v);

}  // namespace gg
