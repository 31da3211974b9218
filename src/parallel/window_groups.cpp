// SPDX-License-Identifier: GPL-3.0-or-later
#include "parallel/window_groups.hpp"

#include <algorithm>
#include <cmath>

#include "parallel/union_find.hpp"

namespace gg::parallel {
namespace {

size_t at(int32_t i) { return static_cast<size_t>(i); }

// A pair that may have to join: its gap, found once (positions are fixed).
struct Candidate {
    int32_t i, j;
    double gap;
};

struct Search {
    std::vector<Candidate> pairs;
    double limit = -1.0;  // every pair with gap <= limit is in `pairs`
    bool whole = false;   // no search could be made: one group
};

// The largest diameter, and the largest reach any pair can have under b.
double largest_diameter(const WindowDisks& d) {
    if (!d.radius) return 2.0 * d.uniform_radius;
    double a = 0.0;
    for (int32_t i = 0; i < d.n; ++i) a = std::max(a, d.radius[i]);
    return 2.0 * a;
}
double reach_limit(const GroupBounds& b, double tau, double diameter) {
    double s = 0.0;
    for (double x : b.s) s = std::max(s, x);
    return tau * 2.0 * s * (1.0 + kReachSlack) + kReachSlack * diameter;
}

void add_if_near(const WindowDisks& d, int32_t i, int32_t j, double limit, std::vector<Candidate>& out) {
    const double gap = pair_gap(d, i, j);
    if (gap <= limit) out.push_back(Candidate{std::min(i, j), std::max(i, j), gap});
}

void all_pairs(const WindowDisks& d, double limit, std::vector<Candidate>& out) {
    for (int32_t i = 0; i < d.n; ++i)
        for (int32_t j = i + 1; j < d.n; ++j) add_if_near(d, i, j, limit, out);
}

int32_t cell_index(double x, double L, int32_t cells) {
    const auto c = static_cast<int32_t>(x / L * cells);
    return std::min(std::max(c, 0), cells - 1);
}

// Cells of side >= diameter + limit, at least 3 per side: every pair within
// the limit sits in the same or adjacent cells, and no cell is its own
// neighbour across the box. Each pair of cells is visited once (half stencil).
void cell_pairs(const WindowDisks& d, int32_t cells, double limit, std::vector<Candidate>& out) {
    const double L = d.box_length;
    std::vector<int32_t> start(at(cells * cells + 1), 0), cell_of(at(d.n)), sorted(at(d.n));
    for (int32_t i = 0; i < d.n; ++i) {
        const int32_t c = cell_index(d.r[i][0], L, cells) + cells * cell_index(d.r[i][1], L, cells);
        cell_of[at(i)] = c;
        ++start[at(c + 1)];
    }
    for (size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    std::vector<int32_t> fill(start.begin(), start.end() - 1);
    for (int32_t i = 0; i < d.n; ++i) sorted[at(fill[at(cell_of[at(i)])]++)] = i;
    static constexpr int kOffsets[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (int32_t cy = 0; cy < cells; ++cy) {
        for (int32_t cx = 0; cx < cells; ++cx) {
            const int32_t c = cx + cells * cy;
            for (int32_t p = start[at(c)]; p < start[at(c + 1)]; ++p) {
                for (int32_t q = p + 1; q < start[at(c + 1)]; ++q) add_if_near(d, sorted[at(p)], sorted[at(q)], limit, out);
                for (const auto& o : kOffsets) {
                    const int32_t nx = (cx + o[0] + cells) % cells, ny = (cy + o[1] + cells) % cells;
                    const int32_t e = nx + cells * ny;
                    for (int32_t q = start[at(e)]; q < start[at(e + 1)]; ++q)
                        add_if_near(d, sorted[at(p)], sorted[at(q)], limit, out);
                }
            }
        }
    }
}

// Every pair whose gap is at most `limit`, in no particular order: the joins
// of a pass do not depend on it.
Search search_pairs(const WindowDisks& d, double limit, PairSearch how) {
    Search s;
    s.limit = limit;
    const double cut = largest_diameter(d) + limit;
    const double per_side = std::floor(d.box_length / cut);
    if (how == PairSearch::AllPairs || !(per_side >= 3.0)) {
        if (how == PairSearch::AllPairs || d.n <= kAllPairsMaxDisks) all_pairs(d, limit, s.pairs);
        else s.whole = true;
        return s;
    }
    // At most ~4 cells per disk: beyond that, cells only cost memory.
    const double most = std::max(3.0, std::floor(std::sqrt(4.0 * d.n)) + 1.0);
    cell_pairs(d, static_cast<int32_t>(std::min(per_side, most)), limit, s.pairs);
    return s;
}

// Groups numbered in order of their lowest disk.
int32_t label(UnionFind& uf, int32_t n, std::vector<int32_t>& group_of, std::vector<int32_t>& size) {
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
    return static_cast<int32_t>(size.size());
}

// One pass: joins every candidate in different groups within its reach and
// drops the candidates whose disks are then in one group. True if it joined any.
bool join_pass(const WindowDisks& d, const GroupBounds& b, double tau, UnionFind& uf, std::vector<Candidate>& pairs) {
    bool joined = false;
    for (const Candidate& c : pairs)
        if (uf.find(c.i) != uf.find(c.j) && c.gap <= pair_reach(b, d, c.i, c.j, tau)) joined |= uf.unite(c.i, c.j);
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
    const double L = d.box_length, half = 0.5 * L;
    Vec dr = d.r[i] - d.r[j];
    for (int k = 0; k < kDim; ++k) {
        if (dr[k] > half) dr[k] -= L;
        else if (dr[k] < -half) dr[k] += L;
    }
    return std::sqrt(norm2(dr)) - (d.a(i) + d.a(j));
}

GroupBounds group_bounds(const WindowDisks& d, const std::vector<int32_t>& group_of, int32_t groups) {
    const size_t G = at(groups);
    std::vector<double> mass(G, 0.0), e_int(G, 0.0), e_lab(G, 0.0);
    std::vector<int32_t> count(G, 0);
    std::vector<Vec> momentum(G, Vec{});
    for (int32_t i = 0; i < d.n; ++i) {
        const size_t g = at(group_of[at(i)]);
        mass[g] += d.m(i);
        momentum[g] += d.m(i) * d.v[i];
        ++count[g];
    }
    std::vector<Vec> V(G);
    for (size_t g = 0; g < G; ++g) V[g] = momentum[g] * (1.0 / mass[g]);
    // Second pass about V: E_int as a sum of squares, never a difference.
    for (int32_t i = 0; i < d.n; ++i) {
        const size_t g = at(group_of[at(i)]);
        const double rot = count[g] > 1 ? d.erot(i) : 0.0;
        e_int[g] += 0.5 * d.m(i) * norm2(d.v[i] - V[g]) + rot;
        e_lab[g] += 0.5 * d.m(i) * norm2(d.v[i]) + rot;
    }
    GroupBounds b;
    b.w.resize(at(d.n));
    b.s.resize(at(d.n));
    b.centre_velocity.resize(at(d.n));
    for (int32_t i = 0; i < d.n; ++i) {
        const size_t g = at(group_of[at(i)]);
        if (count[g] == 1) {  // a lone disk keeps its velocity
            b.w[at(i)] = 0.0;
            b.s[at(i)] = std::sqrt(norm2(d.v[i]));
            b.centre_velocity[at(i)] = d.v[i];
            continue;
        }
        b.w[at(i)] = std::sqrt(2.0 * e_int[g] / d.m(i));
        b.s[at(i)] = std::min(std::sqrt(norm2(V[g])) + b.w[at(i)], std::sqrt(2.0 * e_lab[g] / d.m(i)));
        b.centre_velocity[at(i)] = V[g];
    }
    return b;
}

double pair_reach(const GroupBounds& b, const WindowDisks& d, int32_t i, int32_t j, double tau) {
    const double si = b.s[at(i)], sj = b.s[at(j)];
    const double relative = std::sqrt(norm2(b.centre_velocity[at(i)] - b.centre_velocity[at(j)]));
    const double bij = std::min(relative + b.w[at(i)] + b.w[at(j)], si + sj);
    return tau * (bij + kReachSlack * (si + sj)) + kReachSlack * (d.a(i) + d.a(j));
}

WindowGroups form_window_groups(const WindowDisks& d, double tau, PairSearch how) {
    WindowGroups out;
    UnionFind uf(d.n);
    int32_t groups = label(uf, d.n, out.group_of, out.group_size);
    GroupBounds b = group_bounds(d, out.group_of, groups);
    const double diameter = largest_diameter(d);
    Search s;
    for (;;) {
        const double need = reach_limit(b, tau, diameter);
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
        }
        ++out.passes;
        if (!join_pass(d, b, tau, uf, s.pairs)) break;
        groups = label(uf, d.n, out.group_of, out.group_size);
        b = group_bounds(d, out.group_of, groups);
    }
    label(uf, d.n, out.group_of, out.group_size);
    return out;
}

}  // namespace gg::parallel
