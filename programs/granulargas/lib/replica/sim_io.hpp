// SPDX-License-Identifier: GPL-3.0-or-later
// The replica's simulation through the C API: checked calls, the handle
// and its signal registration, the counters, a measurement's results, the
// initial state and the state's bytes.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/interrupt.hpp"
#include "granulargas/measure.h"
#include "replica/results.hpp"
#include "scene/scene.hpp"

namespace ggp {

// A failure of the replica: its message goes into the result.
struct ReplicaFailure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Throws ReplicaFailure "WHAT: status: message" unless st is GG_OK.
void check(gg_status st, const std::string& what, const gg_sim* sim = nullptr);

// The simulation, stopped by a signal while `signals` registers it.
struct SimPtr {
    gg_sim* p = nullptr;
    StopOnSignal signals;  // registered while the driver advances p
    ~SimPtr() {
        signals.release();
        gg_sim_destroy(p);
    }
};

// The counters since a run that started at simulated time t0.
Counters read_counters(const gg_sim* sim, double t0);
// The effective configuration (the derived diameter filled in).
gg_config read_config(const gg_sim* sim);
// Every result of a measurement (only those spec.results lists, if any),
// read with the library's getters.
MeasureResult read_results(const gg_measure* m, const MeasureSpec& spec);
// The replica's initial state: the scene's checkpoint, or a new
// simulation with the seed and the initial file's positions/velocities.
gg_sim* create_initial(const Scene& sc, uint64_t seed);
// The state as checkpoint bytes (to compare a replay with its checkpoint).
std::vector<unsigned char> state_bytes(const gg_sim* sim);

}  // namespace ggp
