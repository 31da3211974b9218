// SPDX-License-Identifier: GPL-3.0-or-later
#include "parallel/window_groups.hpp"

#include <algorithm>
#include <cmath>

#include "collision/contact_time.hpp"
#include "parallel/active_set.hpp"
#include "parallel/pair_search.hpp"
#include "parallel/union_find.hpp"

namespace gg::parallel {
namespace {

size_t at(int32_t i) { return static_cast<size_t>(i); }

// Groups numbered in order of their lowest disk.
void label(UnionFind& uf, int32_t n, std::vector<int32_t>& group_of, std::vector<int32_t>& size) {
    std::vector<int32_t> of_root(at(n), -1);
    group_of.assign(at(n), 0);
    size.clear();
    for (int32_t i = 0; i < n; ++i) {
        int32_t& g = of_root[at(uf.find(i))];
        if (g < 0) {
            g = static_cast<int32_t>(size.size());
            size.push_back(0);
        }
        group_of[at(i)] = g;
        ++size[at(g)];
    }
}

// One pass: joins every candidate in different groups that may touch and
// drops the candidates whose disks are then in one group. True if it joined any.
bool join_pass(const WindowDisks& d, const ActiveSet& a, double tau, UnionFind& uf, std::vector<Candidate>& pairs) {
    bool joined = false;
    for (const Candidate& c : pairs)
        if (uf.find(c.i) != uf.find(c.j) && may_touch(d, a.of(d, c.i), a.of(d, c.j), c.i, c.j, c.gap, tau))
            joined |= uf.unite(c.i, c.j);
    pairs.erase(std::remove_if(pairs.begin(), pairs.end(), [&](const Candidate& c) { return uf.find(c.i) == uf.find(c.j); }),
                pairs.end());
    return joined;
}

}  // namespace

int32_t WindowGroups::largest() const {
    int32_t m = 0;
    for (int32_t s : group_size) m = std::max(m, s);
    return m;
}

double pair_gap(const WindowDisks& d, int32_t i, int32_t j) {
    return std::sqrt(norm2(nearest_difference(d, i, j))) - (d.a(i) + d.a(j));
}

DiskBound disk_bound(const WindowDisks& d, int32_t i, int32_t count, const Vec& V, double e_int, double e_lab) {
    DiskBound b;
    if (count == 1) {  // a lone disk keeps its velocity
        b.s = std::sqrt(norm2(d.vel(i)));
        b.centre_velocity = d.vel(i);
        return b;
    }
    b.alone = false;
    b.w = std::sqrt(2.0 * e_int / d.m(i));
    b.s = std::min(std::sqrt(norm2(V)) + b.w, std::sqrt(2.0 * e_lab / d.m(i)));
    b.centre_velocity = V;
    return b;
}

std::vector<DiskBound> group_bounds(const WindowDisks& d, const std::vector<int32_t>& group_of, int32_t groups) {
    UnionFind uf(d.n);
    std::vector<int32_t> first(at(groups), -1);
    ActiveSet a;
    a.reset(d.n);
    for (int32_t i = 0; i < d.n; ++i) {
        int32_t& f = first[at(group_of[at(i)])];
        if (f < 0) f = i;
        uf.unite(f, i);
        a.add(i);
    }
    a.update_bounds(d, uf);
    std::vector<DiskBound> b(at(d.n));
    for (int32_t i = 0; i < d.n; ++i) b[at(i)] = a.of(d, i);
    return b;
}

double pair_reach(const DiskBound& bi, const DiskBound& bj, double sigma_ij, double tau) {
    const double relative = std::sqrt(norm2(bi.centre_velocity - bj.centre_velocity));
    const double bij = std::min(relative + bi.w + bj.w, bi.s + bj.s);
    return tau * (bij + kReachSlack * (bi.s + bj.s)) + kReachSlack * sigma_ij;
}

bool may_touch(const WindowDisks& d, const DiskBound& bi, const DiskBound& bj, int32_t i, int32_t j, double gap,
               double tau) {
    const double sigma = d.a(i) + d.a(j);
    if (!(gap <= pair_reach(bi, bj, sigma, tau))) return false;
    if (!bi.alone || !bj.alone) return true;
    const double grown = sigma * (1.0 + kReachSlack);
    return contact_time(nearest_difference(d, i, j), d.vel(i), d.vel(j), grown * grown) <= tau * (1.0 + kReachSlack);
}

WindowGroups form_window_groups(const WindowDisks& d, double tau, PairSearch how) {
    WindowGroups out;
    UnionFind uf(d.n);
    ActiveSet a;
    a.reset(d.n);
    double lone_fastest = 0.0;
    for (int32_t i = 0; i < d.n; ++i) lone_fastest = std::max(lone_fastest, norm2(d.vel(i)));
    lone_fastest = std::sqrt(lone_fastest);
    const double diameter = largest_diameter(d);
    Search s;
    for (;;) {
        const double need = tau * 2.0 * std::max(a.fastest(), lone_fastest) * (1.0 + kReachSlack) + kReachSlack * diameter;
        if (!(need <= s.limit)) {
            // Some headroom, so that a few joins do not force a new search.
            s = search_pairs(d, 1.5 * need, how);
            ++out.searches;
            out.candidate_pairs = static_cast<int64_t>(s.pairs.size());
            if (s.whole) {
                for (int32_t i = 1; i < d.n; ++i) uf.unite(0, i);
                out.whole = true;
                break;
            }
            for (const Candidate& c : s.pairs) {
                a.add(c.i);
                a.add(c.j);
            }
            a.update_bounds(d, uf);
        }
        ++out.passes;
        if (!join_pass(d, a, tau, uf, s.pairs)) break;
        a.update_bounds(d, uf);
    }
    label(uf, d.n, out.group_of, out.group_size);
    return out;
}

}  // namespace gg::parallel
