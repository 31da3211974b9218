// SPDX-License-Identifier: GPL-3.0-or-later
// The disks a group formation works on (parallel/window_groups.hpp): those
// that are or may be joined; every other disk is alone and keeps its
// velocity. Their bounds under a partition, with every sum over a group
// taken in disk order (the members are kept sorted), so that the result
// depends on the partition only, never on the order disks came in.
#pragma once

#include <cstdint>
#include <vector>

#include "parallel/union_find.hpp"
#include "parallel/window_groups.hpp"

namespace gg::parallel {

class ActiveSet {
public:
    // Empties the set for n disks: O(members) once sized.
    void reset(int32_t n);
    bool contains(int32_t i) const { return pos_[static_cast<size_t>(i)] >= 0; }
    // Adds i if absent (the bounds are stale until update_bounds).
    void add(int32_t i);
    const std::vector<int32_t>& disks() const { return disks_; }
    // Sorts the members and computes their bounds under uf's partition (each
    // member's group taken to lie within the set).
    void update_bounds(const WindowDisks& d, UnionFind& uf);
    // A disk's bounds: a member's as last computed, any other's alone.
    DiskBound of(const WindowDisks& d, int32_t i) const;
    // The largest s of the members as last computed.
    double fastest() const;

private:
    std::vector<int32_t> disks_;
    std::vector<int32_t> pos_;   // per disk: its index in disks_, or -1
    std::vector<DiskBound> bound_;
    std::vector<int32_t> slot_;  // per disk, scratch: the compact group of a root, or -1
};

}  // namespace gg::parallel
