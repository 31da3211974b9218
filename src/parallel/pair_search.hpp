// SPDX-License-Identifier: GPL-3.0-or-later
// The pairs of disks whose gap (nearest-image distance less the radii) is
// at most a limit, found in cells of side >= the largest diameter plus the
// limit: the candidates of parallel/window_groups.hpp, and a neighbour list
// standing in for the engine's near list (parallel/seeded_groups.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "parallel/window_groups.hpp"

namespace gg::parallel {

// A pair (i < j) and its gap.
struct Candidate {
    int32_t i, j;
    double gap;
};

struct Search {
    std::vector<Candidate> pairs;  // in no particular order
    double limit = -1.0;           // every pair with gap <= limit is in `pairs`
    bool whole = false;            // no search could be made (kAllPairsMaxDisks): one group
};

double largest_diameter(const WindowDisks& d);
Search search_pairs(const WindowDisks& d, double limit, PairSearch how);

// Each disk's neighbours (CSR: adj[start[i] .. start[i + 1])): every pair
// with gap <= coverage. coverage -1 when the search gave up (Search::whole).
// A view of such lists held elsewhere (the engine's near list): start has
// n + 1 entries.
struct NeighbourView {
    const int32_t* start = nullptr;
    const int32_t* adj = nullptr;
    double coverage = -1.0;
};
struct NeighbourList {
    std::vector<int32_t> start, adj;
    double coverage = -1.0;
    NeighbourView view() const { return NeighbourView{start.data(), adj.data(), coverage}; }
};
NeighbourList neighbours_within(const WindowDisks& d, double coverage);

}  // namespace gg::parallel
