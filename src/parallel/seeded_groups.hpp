// SPDX-License-Identifier: GPL-3.0-or-later
// The groups of one window formed from what the engine already knows at a
// kick, at a cost that grows with the disks that collide, not with N
// (docs/parallel.md): the pairs predicted to meet in free flight before the
// next kick (the seeds) and a neighbour list holding every pair within a
// known gap (the engine's near list). A disk in no seed is alone and moves
// freely until some contact between groups, and two such disks do not meet
// in free flight (else they were seeds), so only pairs with a joined disk
// need testing: the same fixed point as form_window_groups, from the
// seeds' partition, over the joined disks' neighbours. The partition is
// the same as form_window_groups' (tests/internal/test_window_groups.cpp).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "parallel/active_set.hpp"
#include "parallel/pair_search.hpp"
#include "parallel/union_find.hpp"
#include "parallel/window_groups.hpp"

namespace gg::parallel {

// The groups of two or more disks; every other disk is alone.
struct SparseGroups {
    std::vector<int32_t> members;  // group after group, each in disk order; groups in order of their lowest disk
    std::vector<int32_t> start;    // group g: members[start[g] .. start[g + 1])
    int32_t passes = 0;
    double fastest = 0.0;  // the largest speed bound s_i of a grouped disk (0 if none)
    // False if a reach could pass the neighbour list's coverage: then the
    // groups are not known to be valid (form_window_groups, or the window
    // run serially).
    bool covered = true;
    int32_t groups() const { return static_cast<int32_t>(start.size()) - 1; }
    int32_t largest() const;
};

using Seed = std::pair<int32_t, int32_t>;

// The seeds a neighbour list gives: its pairs that meet in free flight
// within tau (with the slack of may_touch), what the engine's predictions
// at a kick find.
std::vector<Seed> free_flight_seeds(const WindowDisks& d, double tau, const NeighbourList& near);

class SeededGrouper {
public:
    // seeds: at least every pair of disks that may meet in free flight
    // within tau (free_flight_seeds); near: every pair with gap <= its
    // coverage; fastest: at least every disk's speed.
    SparseGroups form(const WindowDisks& d, double tau, const std::vector<Seed>& seeds, const NeighbourView& near,
                      double fastest);
    SparseGroups form(const WindowDisks& d, double tau, const std::vector<Seed>& seeds, const NeighbourList& near,
                      double fastest) {
        return form(d, tau, seeds, near.view(), fastest);
    }

private:
    bool join_pass(const WindowDisks& d, double tau, const NeighbourView& near, double fastest);
    void mark_dirty();
    void prefetch_disk(const WindowDisks& d, int32_t i) const;
    void prefetch_seeds(const WindowDisks& d, const std::vector<Seed>& seeds, const NeighbourView& near) const;
    void prefetch_partners(const WindowDisks& d, const NeighbourView& near) const;
    SparseGroups collect();

    UnionFind uf_{0};
    ActiveSet active_;
    // Per disk (all -1 or 0 between formations): a root's group label in
    // collect; whether a disk's group, or a root's, changed in the last pass.
    std::vector<int32_t> label_;
    std::vector<uint8_t> dirty_disk_, dirty_root_;
    // Scratch: the members a pass visits, the disks it joined others to,
    // each member's group and the groups' fill positions in collect.
    std::vector<int32_t> members_, joins_, group_, fill_;
};

}  // namespace gg::parallel
