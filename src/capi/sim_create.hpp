// SPDX-License-Identifier: GPL-3.0-or-later
// Building a simulation from a widened configuration and, for a mixture,
// a widened gg_mixture (capi/sim_create.cpp).
#pragma once

#include <memory>

#include "capi/sim_handle.hpp"
#include "engine/boundary.hpp"
#include "init/initial_state.hpp"

namespace gg {

// Where the disks' centres may lie at time t: a radius from each wall, and
// clear of where the vibrating wall is then.
inline WallBand wall_band(const Boundary& b, double t) {
    WallBand w;
    for (int k = 0; k < kDim; ++k) {
        w.walled[static_cast<size_t>(k)] = b.walled(k);
        w.low[static_cast<size_t>(k)] = b.offset(k, -1, t);
        w.high[static_cast<size_t>(k)] = b.offset(k, 1, t);
    }
    return w;
}

Failure build_sim(const gg_config& c, const gg_mixture* mixture, std::unique_ptr<gg_sim>& out);

}  // namespace gg
