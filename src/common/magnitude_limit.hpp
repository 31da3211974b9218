// SPDX-License-Identifier: GPL-3.0-or-later
// The one rule of GG_MAGNITUDE_LIMIT (include/granulargas/granulargas.h):
// what every entry point accepts (gg_sim_create, gg_sim_set_velocities,
// gg_sim_set_angular_velocities, the checkpoint loader) and what the engine
// keeps every state within (engine/speed_guard.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "granulargas/granulargas.h"

namespace gg {

// The largest velocity component of a disk of mass m, one of n in a box of
// side L: m n v^2 and (v L)^2 stay at most GG_MAGNITUDE_LIMIT.
inline double speed_limit(double mass, int64_t n, double box_length) {
    return std::min(std::sqrt(GG_MAGNITUDE_LIMIT / (mass * static_cast<double>(n))),
                    std::sqrt(GG_MAGNITUDE_LIMIT) / box_length);
}

// Whether a spin w of a disk of moment of inertia I (= q m a^2), one of n,
// keeps I w^2 n at most GG_MAGNITUDE_LIMIT (false for NaN).
inline bool spin_within_limit(double moment, double w, int64_t n) {
    return moment * w * w * static_cast<double>(n) <= GG_MAGNITUDE_LIMIT;
}

}  // namespace gg
