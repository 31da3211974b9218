// SPDX-License-Identifier: GPL-3.0-or-later
// Disjoint sets over 0 .. n-1 (union by size, path halving), for the groups
// of one window (parallel/window_groups.hpp). Written here rather than taken
// from a library: the only one at hand (Boost's disjoint_sets) would be a new
// dependency for thirty lines. The partition it ends with depends only on
// which sets were joined, never on the order of the joins.
#pragma once

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace gg::parallel {

class UnionFind {
public:
    explicit UnionFind(int32_t n) : parent_(static_cast<size_t>(n)), size_(static_cast<size_t>(n), 1) {
        std::iota(parent_.begin(), parent_.end(), 0);
    }
    int32_t find(int32_t a) {
        while (parent_[static_cast<size_t>(a)] != a) {
            int32_t& p = parent_[static_cast<size_t>(a)];
            p = parent_[static_cast<size_t>(p)];  // halving: point to the grandparent
            a = p;
        }
        return a;
    }
    // Disks in a's set.
    int32_t size_of(int32_t a) { return size_[static_cast<size_t>(find(a))]; }
    // Joins the sets of a and b; false if they were one already.
    bool unite(int32_t a, int32_t b) {
        a = find(a);
        b = find(b);
        if (a == b) return false;
        if (size_[static_cast<size_t>(a)] < size_[static_cast<size_t>(b)]) std::swap(a, b);
        parent_[static_cast<size_t>(b)] = a;
        size_[static_cast<size_t>(a)] += size_[static_cast<size_t>(b)];
        return true;
    }

    // Makes each of `disks` a set of its own again; O(disks.size()). Only
    // valid when no other element was joined to them.
    void reset(const std::vector<int32_t>& disks) {
        for (int32_t i : disks) {
            parent_[static_cast<size_t>(i)] = i;
            size_[static_cast<size_t>(i)] = 1;
        }
    }
    int32_t elements() const { return static_cast<int32_t>(parent_.size()); }

private:
    std::vector<int32_t> parent_;
    std::vector<int32_t> size_;
};

}  // namespace gg::parallel
