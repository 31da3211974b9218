// SPDX-License-Identifier: GPL-3.0-or-later
// The uniform kick pass's versions (engine/kick_pass.hpp) against the plain
// one-disk-at-a-time pass with the scalar lanes: the same positions,
// velocities, sums and generator states, bit for bit, for every remainder
// of n modulo the four lanes. The library picks a version by the processor;
// a run must not depend on which. Internal unit test.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
extern "C" {  // Debian's cmocka.h has no C++ guard
#include <cmocka.h>
}

#include <cmath>
#include <cstring>
#include <vector>

#include "engine/kick_pass.hpp"
#include "geometry/vec.hpp"

namespace {

using Pass = void (*)(double*, int32_t, double, double, gg::XoshiroLanes&, gg::KickSums&);

struct Run {
    std::vector<double> disks;
    gg::KickSums sums;
    gg::Xoshiro256pp gens[gg::kKickLanes];
};

// Disks with positions in [0, 1) and velocities in [-0.05, 0.05), seeded.
std::vector<double> start(int32_t n) {
    gg::Xoshiro256pp g(7);
    std::vector<double> d(4 * static_cast<size_t>(n));
    for (size_t k = 0; k < d.size(); ++k) d[k] = (k % 4 < 2 ? 1.0 : 0.1) * (g.uniform() - (k % 4 < 2 ? 0.0 : 0.5));
    return d;
}

void seed(Run& r) {
    for (int l = 0; l < gg::kKickLanes; ++l) r.gens[l] = gg::Xoshiro256pp(100 + static_cast<uint64_t>(l));
}

Run by_pass(int32_t n, Pass pass) {
    Run r;
    r.disks = start(n);
    seed(r);
    gg::Xoshiro256pp* const g[gg::kKickLanes] = {&r.gens[0], &r.gens[1], &r.gens[2], &r.gens[3]};
    for (int kick = 0; kick < 3; ++kick) {  // the lanes' states carry over
        gg::XoshiroLanes lanes(g);
        pass(r.disks.data(), n, 0.002, 0.001, lanes, r.sums);
        lanes.store(g);
    }
    return r;
}

Run by_disk(int32_t n) {
    Run r;
    r.disks = start(n);
    seed(r);
    gg::Xoshiro256pp* const g[gg::kKickLanes] = {&r.gens[0], &r.gens[1], &r.gens[2], &r.gens[3]};
    for (int kick = 0; kick < 3; ++kick) {
        gg::XoshiroLanes lanes(g);
        gg::kick_pass_each(
            r.disks.data(), n, 0.002,
            [&](int l) {
                const double x = lanes.symmetric(l);
                const double y = lanes.symmetric(l);
                gg::Vec xi;
                xi[0] = 0.001 * x;
                xi[1] = 0.001 * y;
                return xi;
            },
            r.sums);
        lanes.store(g);
    }
    return r;
}

void assert_same(const Run& a, const Run& b) {
    assert_int_equal(a.disks.size(), b.disks.size());
    assert_memory_equal(a.disks.data(), b.disks.data(), a.disks.size() * sizeof(double));
    assert_memory_equal(&a.sums, &b.sums, sizeof a.sums);
    for (int l = 0; l < gg::kKickLanes; ++l) {
        gg::Xoshiro256pp x = a.gens[l], y = b.gens[l];
        assert_true(x.next() == y.next());
    }
}

const int32_t kSizes[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 13, 64, 1021, 1024};

void baseline_matches_one_disk_at_a_time(void**) {
    for (const int32_t n : kSizes) assert_same(by_pass(n, gg::kick_pass_uniform_baseline), by_disk(n));
}

void chosen_version_matches_one_disk_at_a_time(void**) {
    for (const int32_t n : kSizes) assert_same(by_pass(n, gg::kick_pass_uniform), by_disk(n));
}

void avx2_matches_one_disk_at_a_time(void**) {
#if GG_KICK_AVX2
    if (!__builtin_cpu_supports("avx2")) skip();
    for (const int32_t n : kSizes) assert_same(by_pass(n, gg::kick_pass_uniform_avx2), by_disk(n));
#else
    skip();
#endif
}

// The sums are what they say: the gain against its definition, the largest
// squared speed against a direct maximum (a test of the test above, which
// would pass for a pass that summed nothing the same way twice).
void sums_are_the_kicks(void**) {
    const int32_t n = 1021;
    Run r = by_disk(n);
    double vx = 0.0, top = 0.0;
    for (int32_t k = 0; k < n; ++k) {
        const double* d = r.disks.data() + 4 * k;
        vx += d[2];
        top = d[2] * d[2] + d[3] * d[3] > top ? d[2] * d[2] + d[3] * d[3] : top;
    }
    assert_true(top == r.sums.fastest2);
    assert_true(std::fabs(vx - r.sums.vsum[0]) < 1e-14);
    // One kick from rest at zero velocity gains exactly xi^2 / 2 per disk.
    std::vector<double> d(4 * static_cast<size_t>(n), 0.0);
    gg::Xoshiro256pp gens[gg::kKickLanes] = {gg::Xoshiro256pp(1), gg::Xoshiro256pp(2), gg::Xoshiro256pp(3),
                                             gg::Xoshiro256pp(4)};
    gg::Xoshiro256pp* const g[gg::kKickLanes] = {&gens[0], &gens[1], &gens[2], &gens[3]};
    gg::XoshiroLanes lanes(g);
    gg::KickSums s;
    gg::kick_pass_uniform(d.data(), n, 0.002, 0.001, lanes, s);
    double half_sq = 0.0;
    for (int32_t k = 0; k < n; ++k) half_sq += 0.5 * (d[4 * k + 2] * d[4 * k + 2] + d[4 * k + 3] * d[4 * k + 3]);
    assert_true(std::fabs(s.gain[0] + s.gain[1] - half_sq) < 1e-12 * half_sq);
    assert_true(s.gain[0] > 0.0 && s.gain[1] > 0.0);
}

// The lanes step as the reference generator does (the step is written once,
// rng/xoshiro256pp.hpp; this checks the lanes' use of it): each lane's
// numbers are the reference's outputs r converted as 2 + (r >> 12) 2^-51 - 3.
void lanes_step_as_the_reference(void**) {
    gg::Xoshiro256pp gens[gg::kKickLanes] = {gg::Xoshiro256pp(11), gg::Xoshiro256pp(12), gg::Xoshiro256pp(13),
                                             gg::Xoshiro256pp(14)};
    gg::Xoshiro256pp reference[gg::kKickLanes] = {gens[0], gens[1], gens[2], gens[3]};
    gg::Xoshiro256pp* const g[gg::kKickLanes] = {&gens[0], &gens[1], &gens[2], &gens[3]};
    gg::XoshiroLanes lanes(g);
    for (int k = 0; k < 1000; ++k)
        for (int l = 0; l < gg::kKickLanes; ++l) {
            const uint64_t r = reference[l].next();
            const double expected = (2.0 + static_cast<double>(r >> 12) * 0x1.0p-51) - 3.0;
            assert_true(lanes.symmetric(l) == expected);
        }
    lanes.store(g);
    for (int l = 0; l < gg::kKickLanes; ++l) assert_true(gens[l].next() == reference[l].next());
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(baseline_matches_one_disk_at_a_time),
        cmocka_unit_test(chosen_version_matches_one_disk_at_a_time),
        cmocka_unit_test(avx2_matches_one_disk_at_a_time),
        cmocka_unit_test(sums_are_the_kicks),
        cmocka_unit_test(lanes_step_as_the_reference),
    };
    return cmocka_run_group_tests_name("kick pass", tests, nullptr, nullptr);
}
