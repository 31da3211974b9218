// SPDX-License-Identifier: GPL-3.0-or-later
// The cell grid's neighbour walks against each other: the fixed-count walk
// for_each_in_cells<NX, NY> (the fast path of for_each_neighbour and
// for_each_in_layer, the walks the engine calls) must visit exactly the
// disks, images and order of the general for_each_in_block, from every
// cell of grids with and without wrapping, with one layer (K = 1) and with
// several (boxes under three diameters).
// Both walks are also checked against a brute-force list of the cells'
// contents. Internal unit test: the grid is not part of the C API.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
extern "C" {  // Debian's cmocka.h has no C++ guard
#include <cmocka.h>
}

#include <algorithm>
#include <tuple>
#include <vector>

#include "geometry/cell_grid.hpp"
#include "rng/xoshiro256pp.hpp"

namespace {

using Visit = std::tuple<int32_t, double, double>;  // disk, image shift x, y
using Visits = std::vector<Visit>;

struct Scene {
    gg::CellGrid grid;
    std::vector<gg::Vec> r;
};

// n disks of diameter sigma at uniform random positions (overlaps do not
// matter to the grid), filed in a box of side L.
Scene random_scene(double L, double sigma, int32_t n, uint64_t seed) {
    Scene s{gg::CellGrid(L, sigma, n), {}};
    gg::Xoshiro256pp rng(seed);
    for (int32_t i = 0; i < n; ++i) {
        gg::Vec p;
        p[0] = L * rng.uniform();
        p[1] = L * rng.uniform();
        s.r.push_back(p);
        s.grid.insert(i, s.grid.coord_of(p));
    }
    return s;
}

template <class Walk>
Visits record(Walk&& walk) {
    Visits v;
    walk([&](int32_t j, const gg::Vec& shift) { v.emplace_back(j, shift[0], shift[1]); });
    return v;
}

// What any walk over offsets [x0, x1] x [y0, y1] from c must visit, in
// order: row by row, cell by cell, each cell's disks in list order.
Visits expected(const Scene& s, const gg::CellGrid::Coord& c, int32_t x0, int32_t x1, int32_t y0,
                int32_t y1, double L) {
    const int32_t m = s.grid.cells_per_side();
    Visits v;
    for (int32_t oy = y0; oy <= y1; ++oy) {
        for (int32_t ox = x0; ox <= x1; ++ox) {
            int32_t cx = c[0] + ox, cy = c[1] + oy;
            double sx = 0.0, sy = 0.0;
            while (cx < 0) cx += m, sx -= L;
            while (cx >= m) cx -= m, sx += L;
            while (cy < 0) cy += m, sy -= L;
            while (cy >= m) cy -= m, sy += L;
            // The cell's disks, in list order: walk the whole block of that
            // single cell through the general walk of a one-cell block.
            const gg::CellGrid::Coord cc{cx, cy};
            Visits cell = record([&](auto&& f) { s.grid.for_each_in_block(cc, 0, 0, 0, 0, f); });
            // Its membership against brute force.
            std::vector<int32_t> members;
            for (size_t i = 0; i < s.r.size(); ++i)
                if (s.grid.coord(static_cast<int32_t>(i)) == cc) members.push_back(static_cast<int32_t>(i));
            std::vector<int32_t> listed;
            for (const Visit& e : cell) listed.push_back(std::get<0>(e));
            std::sort(listed.begin(), listed.end());
            assert_true(listed == members);
            for (const Visit& e : cell) v.emplace_back(std::get<0>(e), sx, sy);
        }
    }
    return v;
}

// Every cell of the scene: the fixed-count walks of the engine's three
// shapes (the block, and the layers for steps -1 and +1 on each axis)
// against the general walk and against the expected order.
void check_all_cells(const Scene& s, double L) {
    const int32_t m = s.grid.cells_per_side();
    const int32_t k = s.grid.layers();
    int64_t visits = 0;
    for (int32_t cy = 0; cy < m; ++cy) {
        for (int32_t cx = 0; cx < m; ++cx) {
            const gg::CellGrid::Coord c{cx, cy};
            const Visits block = record([&](auto&& f) { s.grid.for_each_in_block(c, -k, k, -k, k, f); });
            assert_true(block == expected(s, c, -k, k, -k, k, L));
            visits += static_cast<int64_t>(block.size());
            // The walks the engine calls, whichever path they take inside.
            assert_true(block == record([&](auto&& f) { s.grid.for_each_neighbour(c, f); }));
            for (int32_t step : {-1, 1}) {
                const int32_t o = step * k;
                assert_true(record([&](auto&& f) { s.grid.for_each_in_layer(c, 0, step, f); }) ==
                            expected(s, c, o, o, -k, k, L));
                assert_true(record([&](auto&& f) { s.grid.for_each_in_layer(c, 1, step, f); }) ==
                            expected(s, c, -k, k, o, o, L));
            }
            if (k != 1) continue;  // the fixed-count shapes are for one layer
            const Visits full = record([&](auto&& f) { s.grid.for_each_in_cells<3, 3>(c, -1, -1, f); });
            assert_true(full == block);
            for (int32_t step : {-1, 1}) {
                const Visits layer_x = record([&](auto&& f) { s.grid.for_each_in_cells<1, 3>(c, step, -1, f); });
                assert_true(layer_x == record([&](auto&& f) { s.grid.for_each_in_block(c, step, step, -1, 1, f); }));
                assert_true(layer_x == expected(s, c, step, step, -1, 1, L));
                const Visits layer_y = record([&](auto&& f) { s.grid.for_each_in_cells<3, 1>(c, -1, step, f); });
                assert_true(layer_y == record([&](auto&& f) { s.grid.for_each_in_block(c, -1, 1, step, step, f); }));
                assert_true(layer_y == expected(s, c, -1, 1, step, step, L));
            }
        }
    }
    // Each disk appears in (2K + 1)^2 blocks, once per image.
    assert_int_equal(visits, static_cast<int64_t>(s.r.size()) * (2 * k + 1) * (2 * k + 1));
}

void test_walks_agree_dilute(void** state) {
    (void)state;
    // 0.5 disks per cell on average: empty cells, single disks, short lists.
    const Scene s = random_scene(40.0, 1.0, 800, 1);
    assert_int_equal(s.grid.layers(), 1);
    check_all_cells(s, 40.0);
}

void test_walks_agree_crowded(void** state) {
    (void)state;
    // Several disks per cell, so lists longer than any unrolled depth.
    const Scene s = random_scene(12.0, 1.0, 700, 2);
    assert_int_equal(s.grid.layers(), 1);
    check_all_cells(s, 12.0);
}

void test_walks_agree_small_box(void** state) {
    (void)state;
    // Three cells a side: every block wraps, and each disk is seen under
    // several images.
    const Scene s = random_scene(3.5, 1.0, 9, 3);
    assert_int_equal(s.grid.cells_per_side(), 3);
    check_all_cells(s, 3.5);
}

void test_walks_agree_several_layers(void** state) {
    (void)state;
    // A box under three diameters: cells smaller than a disk, K > 1, the
    // general walk only.
    const Scene s = random_scene(2.5, 1.0, 4, 4);
    assert_true(s.grid.layers() > 1);
    check_all_cells(s, 2.5);
}

// file_sorted in pieces (the renumbering on threads) against clear() and
// insert in order: every cell's list and every disk's coordinates, for
// disks sorted by cell, the pieces split inside cells and at their edges;
// the heads cleared over ranges of cells, of a grid filed before (stale).
void test_file_sorted_is_insert(void** state) {
    (void)state;
    for (const double L : {40.0, 12.0, 3.5}) {
        Scene s = random_scene(L, 1.0, L > 10.0 ? 700 : 9, 5);
        std::vector<gg::CellGrid::Coord> coords;
        for (const gg::Vec& p : s.r) coords.push_back(s.grid.coord_of(p));
        std::stable_sort(coords.begin(), coords.end(),
                         [&](const auto& a, const auto& b) { return s.grid.flat(a) < s.grid.flat(b); });
        const int32_t n = static_cast<int32_t>(coords.size());
        gg::CellGrid inserted = s.grid;
        inserted.clear();
        for (int32_t k = 0; k < n; ++k) inserted.insert(k, coords[static_cast<size_t>(k)]);
        const int32_t m = s.grid.cells_per_side();
        for (const int pieces : {1, 2, 3, 7}) {
            gg::CellGrid filed = s.grid;  // its lists those of the unsorted filing
            for (int p = 0; p < pieces; ++p) filed.clear_heads(int64_t{m} * m * p / pieces, int64_t{m} * m * (p + 1) / pieces);
            for (int p = 0; p < pieces; ++p)
                filed.file_sorted(n * p / pieces, n * (p + 1) / pieces, coords.data());
            for (int32_t k = 0; k < n; ++k) assert_true(filed.coord(k) == inserted.coord(k));
            for (int32_t cy = 0; cy < m; ++cy)
                for (int32_t cx = 0; cx < m; ++cx) {
                    const gg::CellGrid::Coord c{cx, cy};
                    assert_true(record([&](auto&& f) { filed.for_each_in_block(c, 0, 0, 0, 0, f); }) ==
                                record([&](auto&& f) { inserted.for_each_in_block(c, 0, 0, 0, 0, f); }));
                }
        }
    }
}

}  // namespace

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_walks_agree_dilute),
        cmocka_unit_test(test_walks_agree_crowded),
        cmocka_unit_test(test_walks_agree_small_box),
        cmocka_unit_test(test_walks_agree_several_layers),
        cmocka_unit_test(test_file_sorted_is_insert),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
