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

#include "parallel/pair_search.hpp"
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

// The formation works on the disks it has joined so far, numbered in the
// order they came (local indices): their union-find, groups' sums and
// bounds live in short arrays, and the only per-disk array it touches is
// the map to local indices, so that each disk costs few cache misses (the
// disks are a few hundred scattered over arrays of 10^5 to 10^6).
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
    int32_t local(int32_t i);  // i's local index, added if new
    int32_t find(int32_t k);
    bool unite(int32_t a, int32_t b);
    DiskBound bound_of(const WindowDisks& d, int32_t i) const;  // a member's as last computed, else alone
    void update_bounds(const WindowDisks& d);
    bool join_pass(const WindowDisks& d, double tau, const NeighbourView& near, double fastest);
    void mark_dirty();
    SparseGroups collect();

    std::vector<int32_t> local_;  // per disk: its local index, or -1 (all -1 between formations)
    // Per local index: the disk, its union-find parent, whether its group
    // changed in the last pass, its bound as last computed (bounded_ of
    // them: the later ones joined since), and scratch for its root.
    std::vector<int32_t> disk_, parent_;
    std::vector<uint8_t> dirty_;
    std::vector<DiskBound> bound_;
    size_t bounded_ = 0;
    std::vector<double> mass_, e_int_, e_lab_;
    std::vector<Vec> momentum_;
    std::vector<int32_t> count_;
    std::vector<int32_t> joins_;  // the local indices a pass joined others to
};

}  // namespace gg::parallel
