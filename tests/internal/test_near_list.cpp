// SPDX-License-Identifier: GPL-3.0-or-later
// The near list changes how the engine finds collisions, never which: a
// driven gas run listed (the kicks test only the near list's pairs, windows
// predict from it) and the same gas predicted from the cell grid alone
// collide alike, to round-off, over some 10^3 collisions per system. Also
// with every collision leaving the list (near_cap_scale = 0), the path taken
// when a collision makes a disk faster than the list allows. Internal unit
// test: the list is not visible through the C interface. And a build split
// over a pool of 2, 3 or 4 threads (its sort into bins, pair search and
// partner lists) gives the serial build's list bit for bit.
// GG_TEST_QUICK (support/quick.h): the largest split build has 10^4 disks
// instead of 6 x 10^4, through the same passes; every assertion kept.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
extern "C" {  // Debian's cmocka.h has no C++ guard
#include <cmocka.h>
}

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "engine/engine.hpp"
#include "engine/near_list.hpp"
#include "near_list_compare.hpp"
#include "parallel/thread_pool.hpp"
#include "support/quick.h"

namespace {

struct Scene {
    double restitution, period, phi;
    int32_t side = 32;  // a side x side lattice start: N = side^2
};

gg::EngineParams params(const Scene& s, bool listed, double cap_scale) {
    return near_list_compare::fig1_params(s.side * s.side, s.phi, s.restitution, s.period, 17, listed, cap_scale);
}

void compare(const Scene& s, double cap_scale) {
    gg::Engine listed(params(s, true, cap_scale)), gridded(params(s, false, 1.0));
    near_list_compare::lattice_start(listed, s.side);
    near_list_compare::lattice_start(gridded, s.side);
    // Stopped between kicks too, where the listed engine's cells are stale.
    // Small systems run longer, for more collisions per disk, but not so
    // long that the round-off's growth (a factor of about 10 per 3 time
    // units for 16 disks) reaches the tolerances below.
    const double f = std::min(16.0, 1024.0 / listed.size());
    near_list_compare::run_both(listed, gridded, {f * 0.25 + 0.3 * s.period, f * 0.5, f * 1.0});
    const gg::Counters& a = listed.counters();
    const gg::Counters& b = gridded.counters();
    std::printf("N %d R %g T %g phi %g cap x%g: collisions %lld / %lld, crossings %lld / %lld\n", s.side * s.side, s.restitution,
                s.period, s.phi, cap_scale, static_cast<long long>(a.collisions),
                static_cast<long long>(b.collisions), static_cast<long long>(a.cell_crossings),
                static_cast<long long>(b.cell_crossings));
    near_list_compare::assert_collide_alike(listed, gridded, cap_scale);
}

// The Fig. 1 system and its variants, and two small boxes: 64 disks
// (L = 13 sigma) and 16 (L = 5.6 sigma, where a list's bins are 3 a side).
const Scene kScenes[] = {{0.8, 0.002, 0.16},     {0.1, 0.002, 0.16},    {0.8, 0.0001, 0.16},
                         {0.8, 0.002, 0.5},      {0.5, 0.002, 0.3, 8}, {0.5, 0.002, 0.4, 4}};

void listed_and_gridded_collide_alike(void**) {
    for (const Scene& s : kScenes) compare(s, 1.0);
}

void leaving_the_list_changes_nothing(void**) {
    for (const Scene& s : kScenes) compare(s, 0.0);
}

// Random disks, some outside the box (the build wraps them) and some in
// clumps (bins of many disks), in boxes of 3 bins a side and of many.
void split_build_is_the_serial_build(void**) {
    gg::Xoshiro256pp g(7);
    for (const int32_t n : {40, 5000, gg_test_quick() ? 10000 : 60000}) {
        const double length = 1.0, diameter = std::sqrt(4.0 * 0.3 / (gg::kPi * n));
        std::vector<gg::Motion> disks(static_cast<size_t>(n));
        for (int32_t i = 0; i < n; ++i) {
            gg::Motion& d = disks[static_cast<size_t>(i)];
            const double spread = i % 7 == 0 ? 0.01 : 1.0;  // every seventh near (0.3, 0.6), plus whole boxes
            for (int k = 0; k < gg::kDim; ++k)
                d.r[k] = (spread < 1.0 ? 0.3 + 0.3 * k : 0.0) + spread * g.uniform() + std::floor(3.0 * g.symmetric());
        }
        const double skin = 0.5 * diameter;
        std::vector<gg::Motion> serial_disks = disks;
        gg::NearList serial(n, length, diameter, true);
        serial.build(serial_disks.data(), skin);
        assert_true(serial.pairs().size() > static_cast<size_t>(n) / 4);
        for (const int threads : {2, 3, 4}) {
            gg::ThreadPool pool(threads);
            std::vector<gg::Motion> split_disks = disks;
            gg::NearList split(n, length, diameter, true);
            split.build(split_disks.data(), skin, &pool);
            split.build(split_disks.data(), skin, &pool);  // again, into the kept storage
            if (n >= 5000) assert_true(pool.runs() == 2 * 9);  // both builds split: 4 + 2 + 3 runs each
            assert_true(std::memcmp(split_disks.data(), serial_disks.data(), disks.size() * sizeof(gg::Motion)) == 0);
            assert_true(split.pairs().size() == serial.pairs().size());
            assert_true(std::memcmp(split.pairs().data(), serial.pairs().data(),
                                    serial.pairs().size() * sizeof(gg::NearList::Pair)) == 0);
            assert_true(std::memcmp(split.images().data(), serial.images().data(),
                                    serial.images().size() * sizeof(gg::Vec)) == 0);
            for (int32_t i = 0; i < n; ++i) {
                const int32_t* a = split.partners_begin(i);
                const int32_t* b = serial.partners_begin(i);
                assert_true(split.partners_end(i) - a == serial.partners_end(i) - b);
                assert_true(std::equal(a, split.partners_end(i), b));
            }
        }
    }
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(listed_and_gridded_collide_alike),
        cmocka_unit_test(leaving_the_list_changes_nothing),
        cmocka_unit_test(split_build_is_the_serial_build),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
