// SPDX-License-Identifier: GPL-3.0-or-later
// The groups of one window (parallel/window_groups.hpp) on configurations
// made by hand (lone disks, chains, a cradle only the energy bound joins,
// pairs across the box's edges and corner) and, on random ones, against an
// independent check: no pair of disks in different groups can close its gap
// under the groups' own bounds, and the cell search gives the partition
// every-pair search gives. Internal unit test: no engine involved.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
extern "C" {  // Debian's cmocka.h has no C++ guard
#include <cmocka.h>
}

#include <algorithm>
#include <cmath>
#include <vector>

#include "collision/contact_time.hpp"
#include "parallel/pair_search.hpp"
#include "parallel/seeded_groups.hpp"
#include "parallel/window_groups.hpp"
#include "rng/xoshiro256pp.hpp"

namespace {

using gg::Vec;
using gg::parallel::PairSearch;
using gg::parallel::WindowDisks;
using gg::parallel::WindowGroups;

Vec vec(double x, double y) {
    Vec a;
    a[0] = x;
    a[1] = y;
    return a;
}

struct Scene {
    std::vector<Vec> r, v;
    std::vector<double> mass, radius, erot;
    double L = 1.0, a = 0.01;
    WindowDisks disks() const {
        WindowDisks d;
        d.n = static_cast<int32_t>(r.size());
        d.box_length = L;
        d.r = r.data();
        d.v = v.data();
        d.uniform_radius = a;
        if (!mass.empty()) d.mass = mass.data();
        if (!radius.empty()) d.radius = radius.data();
        if (!erot.empty()) d.rotational_energy = erot.data();
        return d;
    }
    void add(double x, double y, double vx, double vy) {
        r.push_back(vec(x, y));
        v.push_back(vec(vx, vy));
    }
};

bool together(const WindowGroups& g, int32_t i, int32_t j) { return g.group_of[i] == g.group_of[j]; }

// Slow disks far apart: every disk alone, found in one pass.
void lone_disks_stay_alone(void**) {
    Scene s;
    for (int k = 0; k < 4; ++k) s.add(0.1 + 0.2 * k, 0.5, 0.01 * (k % 2 ? 1 : -1), 0.0);
    const WindowGroups g = gg::parallel::form_window_groups(s.disks(), 0.1);
    assert_int_equal(g.groups(), 4);
    assert_int_equal(g.largest(), 1);
    assert_int_equal(g.passes, 1);
}

// A row of disks whose neighbours close in on each other: one group; the
// same row with the window too short for any gap: all alone.
void a_chain_is_one_group(void**) {
    Scene s;
    const double gap = 0.004;
    for (int k = 0; k < 6; ++k) s.add(0.2 + k * (2 * s.a + gap), 0.5, k % 2 ? -0.05 : 0.05, 0.0);
    WindowGroups g = gg::parallel::form_window_groups(s.disks(), 0.05);  // 0.1 x 0.05 > gap
    assert_int_equal(g.groups(), 1);
    g = gg::parallel::form_window_groups(s.disks(), 0.01);  // 0.1 x 0.01 < gap
    assert_int_equal(g.groups(), 6);
}

// Two lone disks within each other's reach join only if they meet in free
// flight: apart when they separate, together when they approach.
void lone_pairs_join_only_if_they_meet(void**) {
    Scene s;
    s.add(0.5, 0.5, -0.1, 0.0);
    s.add(0.5 + 2 * s.a + 0.001, 0.5, 0.1, 0.0);
    assert_int_equal(gg::parallel::form_window_groups(s.disks(), 0.02).groups(), 2);
    s.v[0][0] = 0.1;
    s.v[1][0] = -0.1;
    assert_int_equal(gg::parallel::form_window_groups(s.disks(), 0.02).groups(), 1);
    s.v[1][0] = 0.1;  // the same velocity: never meet
    assert_int_equal(gg::parallel::form_window_groups(s.disks(), 0.02).groups(), 2);
}

// Newton's cradle: A runs at B, B and C at rest, D further on. Alone, B and C
// cannot meet; after A hits B, B can carry A's speed: the energy bound of
// {A, B} makes B reach 1 x tau, and C joins in the second pass. D, beyond
// reach of every bound, stays alone.
void the_cradle_needs_the_energy_bound(void**) {
    Scene s;
    const double d = 2 * s.a, tau = 0.1;
    s.add(0.2, 0.5, 1.0, 0.0);                      // A
    s.add(0.2 + d + 0.03, 0.5, 0.0, 0.0);           // B: A's gap 0.03 < tau
    s.add(0.2 + 2 * d + 0.03 + 0.06, 0.5, 0.0, 0.0);  // C: B's gap 0.06 < tau, but B at rest
    s.add(0.2 + 3 * d + 0.03 + 0.06 + 0.2, 0.5, 0.0, 0.0);  // D: 0.2 > every reach
    const WindowGroups g = gg::parallel::form_window_groups(s.disks(), tau);
    assert_true(together(g, 0, 1));
    assert_true(together(g, 1, 2));
    assert_false(together(g, 2, 3));
    assert_int_equal(g.groups(), 2);
    assert_int_equal(g.passes, 3);  // joins A B, then C, then nothing
}

// Pairs across the box's edges and its corner, each closable only through
// the periodic image; the same pairs moved into the middle, apart, are not.
void pairs_join_across_the_box_edges(void**) {
    Scene s;
    s.L = 2.0;
    s.add(0.012, 1.0, -0.1, 0.0);  // 0 and 1 across x = 0: gap 0.002
    s.add(1.990, 1.0, 0.1, 0.0);
    s.add(1.0, 1.990, 0.0, 0.1);  // 2 and 3 across y = L: gap 0.002
    s.add(1.0, 0.012, 0.0, -0.1);
    s.add(0.008, 0.008, -0.1, -0.1);  // 4 and 5 across the corner: gap 0.0012
    s.add(1.993, 1.993, 0.1, 0.1);
    for (PairSearch how : {PairSearch::Cells, PairSearch::AllPairs}) {
        const WindowGroups g = gg::parallel::form_window_groups(s.disks(), 0.02, how);
        assert_int_equal(g.groups(), 3);
        assert_true(together(g, 0, 1));
        assert_true(together(g, 2, 3));
        assert_true(together(g, 4, 5));
    }
    for (Vec& r : s.r) r = vec(std::fmod(r[0] + 1.0, 2.0), std::fmod(r[1] + 1.0, 2.0));
    s.r[1][0] = 1.6;  // apart, so that the shifted pairs are far from each other
    s.r[3][1] = 1.6;
    s.r[5] = vec(1.6, 0.4);
    const WindowGroups g = gg::parallel::form_window_groups(s.disks(), 0.02);
    assert_int_equal(g.groups(), 6);
}

// A random scene: n disks in a box of side L, speeds up to vmax, some of
// them much faster (so that chains and new searches happen), optionally a
// binary mixture with spins.
Scene random_scene(uint64_t seed, int n, double L, double a, double vmax, bool mixture) {
    Scene s;
    s.L = L;
    s.a = a;
    gg::Xoshiro256pp g(seed);
    for (int k = 0; k < n; ++k) {
        const double boost = g.uniform() < 0.02 ? 10.0 : 1.0;
        s.add(L * g.uniform(), L * g.uniform(), boost * vmax * g.symmetric(), boost * vmax * g.symmetric());
        if (mixture) {
            const bool big = g.uniform() < 0.5;
            s.mass.push_back(big ? 1.96 : 1.0);
            s.radius.push_back(big ? 1.4 * a : a);
            s.erot.push_back(0.5 * vmax * vmax * g.uniform());
        }
    }
    return s;
}

// The defining property, checked pair by pair over all n^2 / 2 pairs with
// the bounds recomputed from the partition itself: two lone disks do not
// meet in free flight, any other pair in two groups has a gap beyond its reach.
void assert_valid(const Scene& s, const WindowGroups& g, double tau) {
    const WindowDisks d = s.disks();
    const std::vector<gg::parallel::DiskBound> b = gg::parallel::group_bounds(d, g.group_of, g.groups());
    for (int32_t i = 0; i < d.n; ++i) {
        for (int32_t j = i + 1; j < d.n; ++j) {
            if (together(g, i, j)) continue;
            const double sigma = d.a(i) + d.a(j);
            if (b[i].alone && b[j].alone)
                assert_true(gg::contact_time(gg::parallel::nearest_difference(d, i, j), d.v[i], d.v[j], sigma * sigma) > tau);
            else
                assert_true(gg::parallel::pair_gap(d, i, j) > gg::parallel::pair_reach(b[i], b[j], sigma, tau));
        }
    }
    int64_t total = 0;
    for (int32_t size : g.group_size) total += size;
    assert_int_equal(total, d.n);
}

// The energy bound itself, on one group's disks: |v_i| <= s_i, and
// |v_i - V| <= w_i, with V the mass-weighted mean.
void assert_bounds_hold(const Scene& s, const WindowGroups& g) {
    const WindowDisks d = s.disks();
    const std::vector<gg::parallel::DiskBound> b = gg::parallel::group_bounds(d, g.group_of, g.groups());
    for (int32_t i = 0; i < d.n; ++i) {
        assert_true(std::sqrt(norm2(d.v[i])) <= b[i].s * (1 + 1e-12));
        assert_true(std::sqrt(norm2(d.v[i] - b[i].centre_velocity)) <= b[i].w * (1 + 1e-12));
    }
}

// The groups of two or more disks of a full partition, each in disk order.
std::vector<std::vector<int32_t>> multi_groups(const WindowGroups& g) {
    std::vector<std::vector<int32_t>> out(g.group_size.size());
    for (size_t i = 0; i < g.group_of.size(); ++i) out[static_cast<size_t>(g.group_of[i])].push_back(static_cast<int32_t>(i));
    out.erase(std::remove_if(out.begin(), out.end(), [](const std::vector<int32_t>& m) { return m.size() < 2; }), out.end());
    return out;
}
std::vector<std::vector<int32_t>> multi_groups(const gg::parallel::SparseGroups& g) {
    std::vector<std::vector<int32_t>> out;
    for (int32_t k = 0; k < g.groups(); ++k)
        out.emplace_back(g.members.begin() + g.start[k], g.members.begin() + g.start[k + 1]);
    return out;
}

// Seeded from free flight over a neighbour list, the groups are the full
// formation's; with too short a list the grouper says it is not covered.
void assert_seeded_alike(const Scene& s, const WindowGroups& full, double tau, gg::parallel::SeededGrouper& grouper) {
    const WindowDisks d = s.disks();
    double fastest = 0.0;
    for (const Vec& v : s.v) fastest = std::max(fastest, std::sqrt(norm2(v)));
    const gg::parallel::NeighbourList near = gg::parallel::neighbours_within(d, 8.0 * fastest * tau + 1e-3 * s.a);
    const gg::parallel::SparseGroups g =
        grouper.form(d, tau, gg::parallel::free_flight_seeds(d, tau, near), near, fastest);
    assert_true(g.covered);  // a group faster than 7 x the fastest disk: not expected here
    assert_true(multi_groups(g) == multi_groups(full));
    const gg::parallel::NeighbourList short_list = gg::parallel::neighbours_within(d, fastest * tau);
    if (full.largest() > 1)
        assert_false(grouper.form(d, tau, gg::parallel::free_flight_seeds(d, tau, short_list), short_list, fastest).covered);
}

void random_scenes_against_every_pair(void**) {
    gg::parallel::SeededGrouper grouper;  // reused: each window empties it
    int multi_pass = 0, re_searched = 0, joined = 0;
    for (uint64_t seed = 1; seed <= 24; ++seed) {
        const bool mixture = seed % 3 == 0;
        const int n = 200 + 40 * static_cast<int>(seed);
        const double phi = seed % 2 ? 0.16 : 0.4;
        const double L = 1.0, a = std::sqrt(phi / (gg::kPi * n)) * L;
        const Scene s = random_scene(seed, n, L, a, 0.05, mixture);
        const double tau = (seed % 4 + 1) * 0.02 * a / 0.05;  // 0.02 .. 0.08 radii per vmax
        const WindowGroups cells = gg::parallel::form_window_groups(s.disks(), tau);
        const WindowGroups every = gg::parallel::form_window_groups(s.disks(), tau, PairSearch::AllPairs);
        assert_true(cells.group_of == every.group_of);
        assert_false(cells.whole);
        assert_valid(s, cells, tau);
        assert_bounds_hold(s, cells);
        assert_seeded_alike(s, cells, tau, grouper);
        multi_pass += cells.passes > 2;
        re_searched += cells.searches > 1;
        joined += cells.groups() < n;
    }
    // The cases the fixed point exists for were met.
    assert_true(multi_pass > 0);
    assert_true(re_searched > 0);
    assert_true(joined > 0);
}

// A reach of a third of the box: a small system tests every pair, a large
// one is one group by kAllPairsMaxDisks (always valid).
void a_long_window_makes_one_group(void**) {
    Scene small = random_scene(7, 100, 1.0, 0.01, 0.05, false);
    WindowGroups g = gg::parallel::form_window_groups(small.disks(), 5.0);
    assert_false(g.whole);
    assert_int_equal(g.groups(), 1);
    Scene large = random_scene(8, gg::parallel::kAllPairsMaxDisks + 1, 1.0, 0.001, 0.05, false);
    g = gg::parallel::form_window_groups(large.disks(), 5.0);
    assert_true(g.whole);
    assert_int_equal(g.groups(), 1);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(lone_disks_stay_alone),
        cmocka_unit_test(a_chain_is_one_group),
        cmocka_unit_test(lone_pairs_join_only_if_they_meet),
        cmocka_unit_test(the_cradle_needs_the_energy_bound),
        cmocka_unit_test(pairs_join_across_the_box_edges),
        cmocka_unit_test(random_scenes_against_every_pair),
        cmocka_unit_test(a_long_window_makes_one_group),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
