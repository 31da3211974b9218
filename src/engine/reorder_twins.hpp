// SPDX-License-Identifier: GPL-3.0-or-later
// What a renumbering (engine/renumber.cpp, Engine::reorder) gathers each
// per-disk array into before swapping it in. The split renumbering keeps
// them from one renumbering to the next (fresh ones would be faulted in
// page by page each time); the serial one makes them afresh.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/motion.hpp"
#include "engine/pending_event.hpp"
#include "geometry/cell_grid.hpp"

namespace gg {

struct ReorderTwins {
    std::vector<Motion> motion;
    std::vector<PendingEvent> pending;
    std::vector<int32_t> ints;
    std::vector<double> reals;
    std::vector<CellGrid::Coord> coords;  // the cells in the new order
};

}  // namespace gg
