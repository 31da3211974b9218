// SPDX-License-Identifier: GPL-3.0-or-later
#include "parallel/pair_search.hpp"

#include <algorithm>
#include <cmath>

namespace gg::parallel {
namespace {

size_t at(int32_t i) { return static_cast<size_t>(i); }


void add_if_near(const WindowDisks& d, int32_t i, int32_t j, double limit, std::vector<Candidate>& out) {
    const double reach = d.a(i) + d.a(j) + limit;
    if (norm2(nearest_difference(d, i, j)) > reach * reach * (1.0 + 1e-12)) return;
    const double gap = pair_gap(d, i, j);
    if (gap <= limit) out.push_back(Candidate{std::min(i, j), std::max(i, j), gap});
}

void all_pairs(const WindowDisks& d, double limit, std::vector<Candidate>& out) {
    for (int32_t i = 0; i < d.n; ++i)
        for (int32_t j = i + 1; j < d.n; ++j) add_if_near(d, i, j, limit, out);
}

int32_t cell_index(double x, double scale, int32_t cells) {
    const auto c = static_cast<int32_t>(x * scale);
    return std::min(std::max(c, 0), cells - 1);
}

// The disks sorted by cell (counting sort), with their positions in that
// order, so that a cell's neighbours are read from contiguous memory.
struct Binned {
    std::vector<int32_t> start, disk;
    std::vector<Vec> r;
};
Binned bin(const WindowDisks& d, int32_t cells) {
    Binned b;
    const double scale = cells / d.box_length;
    std::vector<int32_t> cell_of(at(d.n));
    b.start.assign(at(cells * cells + 1), 0);
    for (int32_t i = 0; i < d.n; ++i) {
        const int32_t c = cell_index(d.pos(i)[0], scale, cells) + cells * cell_index(d.pos(i)[1], scale, cells);
        cell_of[at(i)] = c;
        ++b.start[at(c + 1)];
    }
    for (size_t c = 1; c < b.start.size(); ++c) b.start[c] += b.start[c - 1];
    std::vector<int32_t> fill(b.start.begin(), b.start.end() - 1);
    b.disk.resize(at(d.n));
    b.r.resize(at(d.n));
    for (int32_t i = 0; i < d.n; ++i) {
        const int32_t k = fill[at(cell_of[at(i)])]++;
        b.disk[at(k)] = i;
        b.r[at(k)] = d.pos(i);
    }
    return b;
}

// The pairs between binned entries [p0, p1) and [q0, q1) (q0 > p0 within
// one cell: then each pair once) closer than their radii plus `limit`.
void range_pairs(const WindowDisks& d, const Binned& b, int32_t p0, int32_t p1, int32_t q0, int32_t q1, bool same,
                 double limit, double cut2, std::vector<Candidate>& out) {
    const double L = d.box_length, half = 0.5 * L;
    for (int32_t p = p0; p < p1; ++p) {
        for (int32_t q = same ? p + 1 : q0; q < q1; ++q) {
            Vec dr = b.r[at(q)] - b.r[at(p)];
            for (int k = 0; k < kDim; ++k) dr[k] -= dr[k] > half ? L : (dr[k] < -half ? -L : 0.0);
            if (norm2(dr) > cut2) continue;
            const int32_t i = b.disk[at(p)], j = b.disk[at(q)];
            const double gap = std::sqrt(norm2(dr)) - (d.a(i) + d.a(j));
            if (gap <= limit) out.push_back(Candidate{std::min(i, j), std::max(i, j), gap});
        }
    }
}

// Cells of side >= diameter + limit, at least 3 per side: every pair within
// the limit sits in the same or adjacent cells, and no cell is its own
// neighbour across the box. Each pair of cells is visited once (half stencil).
void cell_pairs(const WindowDisks& d, int32_t cells, double limit, std::vector<Candidate>& out) {
    const Binned b = bin(d, cells);
    const double cut = largest_diameter(d) + limit, cut2 = cut * cut * (1.0 + 1e-12);
    static constexpr int kOffsets[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (int32_t cy = 0; cy < cells; ++cy) {
        for (int32_t cx = 0; cx < cells; ++cx) {
            const int32_t c = cx + cells * cy, p0 = b.start[at(c)], p1 = b.start[at(c + 1)];
            if (p0 == p1) continue;
            range_pairs(d, b, p0, p1, p0, p1, true, limit, cut2, out);
            for (const auto& o : kOffsets) {
                int32_t nx = cx + o[0], ny = cy + o[1];
                nx += nx < 0 ? cells : (nx >= cells ? -cells : 0);
                ny -= ny >= cells ? cells : 0;
                const int32_t e = nx + cells * ny;
                range_pairs(d, b, p0, p1, b.start[at(e)], b.start[at(e + 1)], false, limit, cut2, out);
            }
        }
    }
}

}  // namespace

double largest_diameter(const WindowDisks& d) {
    if (!d.radius) return 2.0 * d.uniform_radius;
    if (d.largest_radius > 0.0) return 2.0 * d.largest_radius;
    double a = 0.0;
    for (int32_t i = 0; i < d.n; ++i) a = std::max(a, d.radius[i]);
    return 2.0 * a;
}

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
    // About a cell per disk: beyond that, cells only cost memory.
    const double most = std::max(3.0, std::floor(std::sqrt(static_cast<double>(d.n))) + 1.0);
    cell_pairs(d, static_cast<int32_t>(std::min(per_side, most)), limit, s.pairs);
    return s;
}


NeighbourList neighbours_within(const WindowDisks& d, double coverage) {
    NeighbourList list;
    const Search s = search_pairs(d, coverage, PairSearch::Cells);
    list.start.assign(at(d.n + 1), 0);
    if (s.whole) return list;  // coverage stays -1: covers nothing
    list.coverage = coverage;
    for (const Candidate& c : s.pairs) {
        ++list.start[at(c.i + 1)];
        ++list.start[at(c.j + 1)];
    }
    for (size_t k = 1; k < list.start.size(); ++k) list.start[k] += list.start[k - 1];
    std::vector<int32_t> fill(list.start.begin(), list.start.end() - 1);
    list.adj.resize(2 * s.pairs.size());
    for (const Candidate& c : s.pairs) {
        list.adj[at(fill[at(c.i)]++)] = c.j;
        list.adj[at(fill[at(c.j)]++)] = c.i;
    }
    return list;
}

}  // namespace gg::parallel
