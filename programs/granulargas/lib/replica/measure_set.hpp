// SPDX-License-Identifier: GPL-3.0-or-later
// The replica's measurements: created when the phase they record begins
// (start and stop relative to the run's start; an interval given in
// collisions per disk converted with the collision rate so far), those of
// the burn-in alone read and destroyed when it ends, the rest at the end.
#pragma once

#include <cstdint>
#include <vector>

#include "granulargas/measure.h"
#include "replica/position.hpp"
#include "replica/results.hpp"
#include "scene/scene.hpp"

namespace ggp {

class MeasureSet {
public:
    explicit MeasureSet(const Scene& scene) : sc_(scene) {}
    ~MeasureSet();
    MeasureSet(const MeasureSet&) = delete;
    MeasureSet& operator=(const MeasureSet&) = delete;

    // Creates the measurements that begin with phase p on sim; t0 is the
    // run's start, `since` the counters from it to now.
    void attach(gg_sim* sim, Phase p, double t0, const Counters& since, int64_t n0);
    // Detaches, reads and destroys those that record during the burn-in only.
    std::vector<MeasureResult> finish_burn_in();
    // Reads and destroys the rest; with the burn-in's, in scene order.
    std::vector<MeasureResult> finish(const std::vector<MeasureResult>& burn_in);

private:
    struct Active {
        size_t spec;
        gg_measure* m;
    };
    const Scene& sc_;
    std::vector<Active> active_;
};

// A measurement interval in time: `interval` itself, or, for
// interval_unit = "collisions", that many collisions per disk at the
// mean collision rate of the run so far (collisions and time since t0).
double interval_in_time(const MeasureSpec& spec, int64_t n_particles, int64_t collisions, double time);

}  // namespace ggp
