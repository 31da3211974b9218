// SPDX-License-Identifier: GPL-3.0-or-later
#include "parallel/seeded_groups.hpp"

#include "common/prefetch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace gg::parallel {
namespace {

size_t at(int32_t i) { return static_cast<size_t>(i); }

}  // namespace

int32_t SparseGroups::largest() const {
    int32_t m = 0;
    for (size_t g = 0; g + 1 < start.size(); ++g) m = std::max(m, start[g + 1] - start[g]);
    return m;
}

std::vector<Seed> free_flight_seeds(const WindowDisks& d, double tau, const NeighbourList& near) {
    std::vector<Seed> seeds;
    const DiskBound lone;  // may_touch tests two lone disks by free flight only
    for (int32_t i = 0; i < d.n; ++i) {
        for (int32_t k = near.start[at(i)]; k < near.start[at(i + 1)]; ++k) {
            const int32_t j = near.adj[at(k)];
            if (j > i && may_touch(d, lone, lone, i, j, -1.0, tau)) seeds.emplace_back(i, j);
        }
    }
    return seeds;
}

int32_t SeededGrouper::local(int32_t i) {
    int32_t& k = local_[at(i)];
    if (k < 0) {
        k = static_cast<int32_t>(disk_.size());
        disk_.push_back(i);
        parent_.push_back(k);
        dirty_.push_back(1);  // new: its pairs are tested in the next pass
    }
    return k;
}

int32_t SeededGrouper::find(int32_t k) {
    while (parent_[at(k)] != k) {
        int32_t& p = parent_[at(k)];
        p = parent_[at(p)];  // halving
        k = p;
    }
    return k;
}

// Joins by the lower local index as root (the groups do not depend on it).
bool SeededGrouper::unite(int32_t a, int32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (b < a) std::swap(a, b);
    parent_[at(b)] = a;
    return true;
}

DiskBound SeededGrouper::bound_of(const WindowDisks& d, int32_t i) const {
    const int32_t k = local_[at(i)];
    if (k >= 0 && at(k) < bounded_) return bound_[at(k)];
    DiskBound b;
    b.s = std::sqrt(norm2(d.vel(i)));
    b.centre_velocity = d.vel(i);
    return b;
}

// Every member's bounds under the present groups (parallel/window_groups.hpp,
// disk_bound); a group's sums in the order its disks came.
void SeededGrouper::update_bounds(const WindowDisks& d) {
    const size_t m = disk_.size();
    mass_.assign(m, 0.0);
    e_int_.assign(m, 0.0);
    e_lab_.assign(m, 0.0);
    momentum_.assign(m, Vec{});
    count_.assign(m, 0);
    for (size_t k = 0; k < m; ++k) {
        const int32_t i = disk_[k];
        const size_t r = at(find(static_cast<int32_t>(k)));
        mass_[r] += d.m(i);
        momentum_[r] += d.m(i) * d.vel(i);
        ++count_[r];
    }
    for (size_t k = 0; k < m; ++k) {
        const int32_t i = disk_[k];
        const size_t r = at(find(static_cast<int32_t>(k)));
        const Vec V = momentum_[r] * (1.0 / mass_[r]);
        const double rot = count_[r] > 1 ? d.erot(i) : 0.0;
        e_int_[r] += 0.5 * d.m(i) * norm2(d.vel(i) - V) + rot;  // a sum of squares, never a difference
        e_lab_[r] += 0.5 * d.m(i) * norm2(d.vel(i)) + rot;
    }
    bound_.resize(m);
    for (size_t k = 0; k < m; ++k) {
        const size_t r = at(find(static_cast<int32_t>(k)));
        bound_[k] = disk_bound(d, disk_[k], count_[r], momentum_[r] * (1.0 / mass_[r]), e_int_[r], e_lab_[r]);
    }
    bounded_ = m;
}

// Tests the neighbours of every joined disk; true if it joined any. A
// neighbour whose gap exceeds what i and the fastest disk could close
// (every s_j <= `fastest`) is turned away by the distance alone, before its
// group and bounds are looked up: most are (the reach is a few hundredths
// of a diameter in the paper's windows, the list's gaps up to its skin). A
// pair neither of whose groups changed in the last pass has the bounds it
// had there, where it was not joined: it is not tested again.
bool SeededGrouper::join_pass(const WindowDisks& d, double tau, const NeighbourView& near, double fastest) {
    joins_.clear();
    const size_t members = disk_.size();  // joins add to it
    for (size_t k = 0; k < members; ++k) {
        const int32_t i = disk_[k];
        const DiskBound bi = bound_[k];
        if (bi.alone) continue;
        const bool dirty_i = dirty_[k] != 0;
        for (int32_t q = near.start[at(i)]; q < near.start[at(i + 1)]; ++q) {
            const int32_t j = near.adj[at(q)];
            const int32_t lj = local_[at(j)];
            if (!dirty_i && !(lj >= 0 && dirty_[at(lj)])) continue;
            const double sigma = d.a(i) + d.a(j);
            const double within = sigma + tau * (bi.s + fastest) * (1.0 + kReachSlack) + kReachSlack * sigma;
            const double dist2 = norm2(nearest_difference(d, i, j));
            if (!(dist2 <= within * within * (1.0 + 1e-12))) continue;
            if (lj >= 0 && find(static_cast<int32_t>(k)) == find(lj)) continue;
            if (!may_touch(d, bi, bound_of(d, j), i, j, std::sqrt(dist2) - sigma, tau)) continue;
            if (unite(static_cast<int32_t>(k), local(j))) joins_.push_back(static_cast<int32_t>(k));
        }
    }
    return !joins_.empty();
}

// After a pass that joined: the members of the groups it changed are the
// next pass's dirty ones.
void SeededGrouper::mark_dirty() {
    std::vector<uint8_t>& root_dirty = dirty_;  // reused: cleared, then set at roots, then spread
    std::fill(root_dirty.begin(), root_dirty.end(), 0);
    for (const int32_t k : joins_) root_dirty[at(find(k))] = 1;
    for (size_t k = 0; k < disk_.size(); ++k)
        if (root_dirty[at(find(static_cast<int32_t>(k)))]) root_dirty[k] = 1;
}

// The groups of the members, each in disk order and numbered in order of
// its lowest disk, and the grouper emptied for the next window.
SparseGroups SeededGrouper::collect() {
    const size_t m = disk_.size();
    std::vector<std::pair<int32_t, int32_t>> by_group(m);  // (root's lowest disk, disk)
    std::vector<int32_t>& lowest = count_;                 // reused, per root
    lowest.assign(m, std::numeric_limits<int32_t>::max());
    for (size_t k = 0; k < m; ++k) {
        int32_t& low = lowest[at(find(static_cast<int32_t>(k)))];
        low = std::min(low, disk_[k]);
    }
    for (size_t k = 0; k < m; ++k) by_group[k] = {lowest[at(find(static_cast<int32_t>(k)))], disk_[k]};
    std::sort(by_group.begin(), by_group.end());
    SparseGroups out;
    out.members.resize(m);
    for (size_t k = 0; k < m; ++k) {
        if (k == 0 || by_group[k].first != by_group[k - 1].first) out.start.push_back(static_cast<int32_t>(k));
        out.members[k] = by_group[k].second;
    }
    out.start.push_back(static_cast<int32_t>(m));
    for (const int32_t i : disk_) local_[at(i)] = -1;
    disk_.clear();
    parent_.clear();
    dirty_.clear();
    bounded_ = 0;
    return out;
}

// The formation touches a few disks scattered over arrays of N: their
// entries are requested all at once, so that the misses overlap, in two
// rounds (the seeds' own, then their partners').
SparseGroups SeededGrouper::form(const WindowDisks& d, double tau, const std::vector<Seed>& seeds,
                                 const NeighbourView& near, double fastest) {
    if (local_.size() != at(d.n)) local_.assign(at(d.n), -1);
    for (const Seed& s : seeds) {
        for (const int32_t i : {s.first, s.second}) {
            gg::prefetch(&local_[at(i)]);
            gg::prefetch(&d.pos(i));
            gg::prefetch(near.start + i);
        }
    }
    for (const Seed& s : seeds) unite(local(s.first), local(s.second));
    for (const int32_t i : disk_) gg::prefetch(near.adj + near.start[at(i)]);
    for (const int32_t i : disk_) {
        for (int32_t q = near.start[at(i)]; q < near.start[at(i + 1)]; ++q) {
            gg::prefetch(&d.pos(near.adj[at(q)]));
            gg::prefetch(&local_[at(near.adj[at(q)])]);
        }
    }
    const double diameter = largest_diameter(d);
    int32_t passes = 0;
    bool covered = true;
    double grouped = 0.0;
    for (;;) {
        update_bounds(d);
        grouped = 0.0;
        for (const DiskBound& b : bound_) grouped = std::max(grouped, b.s);
        const double need = tau * (grouped + fastest) * (1.0 + kReachSlack) + kReachSlack * diameter;
        if (!(need <= near.coverage)) {
            covered = false;
            break;
        }
        ++passes;
        if (!join_pass(d, tau, near, std::max(grouped, fastest))) break;
        mark_dirty();
    }
    SparseGroups out = collect();
    out.passes = passes;
    out.fastest = grouped;
    out.covered = covered;
    return out;
}

}  // namespace gg::parallel
