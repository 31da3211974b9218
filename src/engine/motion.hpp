// SPDX-License-Identifier: GPL-3.0-or-later
// One disk's motion record: its position at the epoch (engine/engine.hpp,
// "Positions from a shared epoch") and its velocity. 32 bytes aligned to 32,
// so that a neighbour visited in a prediction costs exactly one cache line
// (the neighbour loop is most of the run time at large N).
#pragma once

#include "geometry/vec.hpp"

namespace gg {

struct alignas(32) Motion {
    Vec r;  // position at the epoch (not wrapped into the box)
    Vec v;
};
static_assert(sizeof(Motion) == 32, "one half cache line per disk");
static_assert(sizeof(Vec) == 2 * sizeof(double), "r then v, nothing between");

}  // namespace gg
