// SPDX-License-Identifier: GPL-3.0-or-later
#include "parallel/seeded_groups.hpp"

#include <algorithm>
#include <unordered_map>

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

// Tests the neighbours of every joined disk; true if it joined any.
bool SeededGrouper::join_pass(const WindowDisks& d, double tau, const NeighbourList& near) {
    bool joined = false;
    const std::vector<int32_t> members = active_.disks();  // a copy: joins add to it
    for (int32_t i : members) {
        const DiskBound bi = active_.of(d, i);
        if (bi.alone) continue;
        for (int32_t k = near.start[at(i)]; k < near.start[at(i + 1)]; ++k) {
            const int32_t j = near.adj[at(k)];
            if (uf_.find(i) == uf_.find(j)) continue;
            if (!may_touch(d, bi, active_.of(d, j), i, j, pair_gap(d, i, j), tau)) continue;
            active_.add(j);
            joined |= uf_.unite(i, j);
        }
    }
    return joined;
}

// The groups of the members, and the grouper emptied for the next window.
SparseGroups SeededGrouper::collect() {
    const std::vector<int32_t>& members = active_.disks();  // sorted by the last update_bounds
    std::vector<int32_t> group(members.size());
    std::unordered_map<int32_t, int32_t> of_root;  // groups numbered in order of their lowest disk
    SparseGroups out;
    for (size_t k = 0; k < members.size(); ++k)
        group[k] = of_root.emplace(uf_.find(members[k]), static_cast<int32_t>(of_root.size())).first->second;
    out.start.assign(of_root.size() + 1, 0);
    for (int32_t g : group) ++out.start[at(g + 1)];
    for (size_t g = 1; g < out.start.size(); ++g) out.start[g] += out.start[g - 1];
    std::vector<int32_t> fill(out.start.begin(), out.start.end() - 1);
    out.members.resize(members.size());
    for (size_t k = 0; k < members.size(); ++k) out.members[at(fill[at(group[k])]++)] = members[k];
    uf_.reset(members);
    return out;
}

SparseGroups SeededGrouper::form(const WindowDisks& d, double tau, const std::vector<Seed>& seeds,
                                 const NeighbourList& near, double fastest) {
    if (uf_.elements() != d.n) uf_ = UnionFind(d.n);
    active_.reset(d.n);
    for (const Seed& s : seeds) {
        active_.add(s.first);
        active_.add(s.second);
        uf_.unite(s.first, s.second);
    }
    const double diameter = largest_diameter(d);
    int32_t passes = 0;
    bool covered = true;
    for (;;) {
        active_.update_bounds(d, uf_);
        const double need = tau * (active_.fastest() + fastest) * (1.0 + kReachSlack) + kReachSlack * diameter;
        if (!(need <= near.coverage)) {
            covered = false;
            break;
        }
        ++passes;
        if (!join_pass(d, tau, near)) break;
    }
    SparseGroups out = collect();
    out.passes = passes;
    out.covered = covered;
    return out;
}

}  // namespace gg::parallel
