// SPDX-License-Identifier: GPL-3.0-or-later
#include "parallel/seeded_groups.hpp"

#include "common/prefetch.hpp"

#include <algorithm>
#include <cmath>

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

// Tests the neighbours of every joined disk; true if it joined any. A
// neighbour whose gap exceeds what i and the fastest disk could close
// (every s_j <= `fastest`) is turned away by the gap alone, before its group
// and bounds are looked up: most are (the reach is a few hundredths of a
// diameter in the paper's windows, the list's gaps up to its skin). A pair
// neither of whose groups changed in the last pass has the bounds it had
// there, where it was not joined: it is not tested again.
bool SeededGrouper::join_pass(const WindowDisks& d, double tau, const NeighbourView& near, double fastest) {
    members_ = active_.disks();  // a copy: joins add to it
    joins_.clear();
    for (int32_t i : members_) {
        const DiskBound bi = active_.of(d, i);
        if (bi.alone) continue;
        const bool dirty_i = dirty_disk_[at(i)] != 0;
        for (int32_t k = near.start[at(i)]; k < near.start[at(i + 1)]; ++k) {
            const int32_t j = near.adj[at(k)];
            if (!dirty_i && !dirty_disk_[at(j)]) continue;
            const double sigma = d.a(i) + d.a(j);
            const double within = sigma + tau * (bi.s + fastest) * (1.0 + kReachSlack) + kReachSlack * sigma;
            const double dist2 = norm2(nearest_difference(d, i, j));
            if (!(dist2 <= within * within * (1.0 + 1e-12))) continue;
            if (uf_.find(i) == uf_.find(j)) continue;
            if (!may_touch(d, bi, active_.of(d, j), i, j, std::sqrt(dist2) - sigma, tau)) continue;
            active_.add(j);
            if (uf_.unite(i, j)) joins_.push_back(i);
        }
    }
    return !joins_.empty();
}

// The formation touches a few disks scattered over arrays of N: their
// records are requested all at once, so that the misses overlap, in two
// rounds (what the seeds' disks' own entries say, then their partners').
void SeededGrouper::prefetch_disk(const WindowDisks& d, int32_t i) const {
    uf_.prefetch(i);
    active_.prefetch(i);
    gg::prefetch(&dirty_disk_[at(i)]);
    gg::prefetch(&d.pos(i));
}

void SeededGrouper::prefetch_seeds(const WindowDisks& d, const std::vector<Seed>& seeds, const NeighbourView& near) const {
    for (const Seed& s : seeds) {
        for (const int32_t i : {s.first, s.second}) {
            prefetch_disk(d, i);
            gg::prefetch(&label_[at(i)]);
            gg::prefetch(near.start + i);
        }
    }
}

void SeededGrouper::prefetch_partners(const WindowDisks& d, const NeighbourView& near) const {
    for (const int32_t i : active_.disks()) gg::prefetch(near.adj + near.start[at(i)]);
    for (const int32_t i : active_.disks())
        for (int32_t k = near.start[at(i)]; k < near.start[at(i + 1)]; ++k) prefetch_disk(d, near.adj[at(k)]);
}

// After a pass that joined: the disks of the groups it changed are the
// next pass's dirty ones.
void SeededGrouper::mark_dirty() {
    for (const int32_t i : members_) dirty_disk_[at(i)] = 0;
    for (const int32_t i : joins_) dirty_root_[at(uf_.find(i))] = 1;
    for (const int32_t i : active_.disks()) dirty_disk_[at(i)] = dirty_root_[at(uf_.find(i))];
    for (const int32_t i : joins_) dirty_root_[at(uf_.find(i))] = 0;
}

// The groups of the members, and the grouper emptied for the next window.
SparseGroups SeededGrouper::collect() {
    const std::vector<int32_t>& members = active_.disks();  // sorted by the last update_bounds
    SparseGroups out;
    group_.resize(members.size());
    int32_t groups = 0;  // numbered in order of their lowest disk
    for (size_t k = 0; k < members.size(); ++k) {
        int32_t& label = label_[at(uf_.find(members[k]))];
        if (label < 0) label = groups++;
        group_[k] = label;
    }
    out.start.assign(at(groups) + 1, 0);
    for (size_t k = 0; k < members.size(); ++k) ++out.start[at(group_[k] + 1)];
    for (size_t g = 1; g < out.start.size(); ++g) out.start[g] += out.start[g - 1];
    fill_.assign(out.start.begin(), out.start.end() - 1);
    out.members.resize(members.size());
    for (size_t k = 0; k < members.size(); ++k) out.members[at(fill_[at(group_[k])]++)] = members[k];
    for (const int32_t i : members) {
        label_[at(uf_.find(i))] = -1;
        dirty_disk_[at(i)] = 0;
    }
    uf_.reset(members);
    return out;
}

SparseGroups SeededGrouper::form(const WindowDisks& d, double tau, const std::vector<Seed>& seeds,
                                 const NeighbourView& near, double fastest) {
    if (uf_.elements() != d.n) {
        uf_ = UnionFind(d.n);
        label_.assign(at(d.n), -1);
        dirty_disk_.assign(at(d.n), 0);
        dirty_root_.assign(at(d.n), 0);
    }
    active_.reset(d.n);
    prefetch_seeds(d, seeds, near);
    for (const Seed& s : seeds) {
        active_.add(s.first);
        active_.add(s.second);
        uf_.unite(s.first, s.second);
        dirty_disk_[at(s.first)] = dirty_disk_[at(s.second)] = 1;  // the first pass tests every member
    }
    const double diameter = largest_diameter(d);
    int32_t passes = 0;
    bool covered = true;
    for (;;) {
        active_.update_bounds(d, uf_);
        if (passes == 0) prefetch_partners(d, near);
        const double grouped = active_.fastest();
        const double need = tau * (grouped + fastest) * (1.0 + kReachSlack) + kReachSlack * diameter;
        if (!(need <= near.coverage)) {
            covered = false;
            break;
        }
        ++passes;
        if (!join_pass(d, tau, near, std::max(grouped, fastest))) break;
        mark_dirty();
    }
    const double grouped_fastest = active_.fastest();
    SparseGroups out = collect();
    out.passes = passes;
    out.fastest = grouped_fastest;
    out.covered = covered;
    return out;
}

}  // namespace gg::parallel
