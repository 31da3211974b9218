// SPDX-License-Identifier: GPL-3.0-or-later
// The windows' events by independent groups (engine/engine_groups.cpp)
// against the serial engine, state bit for bit: where the windows run by
// groups (rotation off or keyed by the collision), where the formation is refused (a collision could make a disk too
// fast for the near list; groups too large or not covered when the kicks
// are a hundred times the Fig. 1 amplitude), and where a grouped window is
// undone because the serial loop would have acted inside it (the progress
// check). Each case asserts that it was hit. Internal unit test.
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

// Before cmocka.h, whose fail() macro would rename gg::fail.
#include "engine/engine.hpp"
#include "rng/xoshiro256pp.hpp"

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
extern "C" {  // Debian's cmocka.h has no C++ guard
#include <cmocka.h>
}

namespace {

constexpr int64_t kNone = std::numeric_limits<int64_t>::max();

// The Fig. 1 system (m = 2, R = 0.8, T = 0.002, phi = 0.16) without the
// rotation, n disks in a box of side `box`, kicks of amplitude dv.
gg::EngineParams params(int32_t n, double box, double dv, double cap_scale = 1.0, double phi = 0.16,
                        double restitution = 0.8) {
    gg::EngineParams p;
    p.n = n;
    p.box_length = box;
    p.diameter = std::sqrt(4.0 * phi * box * box / (gg::kPi * n));
    p.mass = 2.0;
    p.model.restitution = restitution;
    p.model.rotation_max = 0.0;
    p.drive.kind = gg::DriveKind::Periodic;
    p.drive.period = 0.002;
    p.drive.amplitude = dv;
    p.seed = 7;
    p.tuning.near_list = true;
    p.tuning.near_cap_scale = cap_scale;
    return p;
}

// A square lattice filling the box, velocities of rms about 0.025 per axis.
void start(gg::Engine& e, double box) {
    const int32_t n = e.size();
    const int32_t side = static_cast<int32_t>(std::ceil(std::sqrt(static_cast<double>(n))));
    std::vector<gg::Vec> r(static_cast<size_t>(n)), v(static_cast<size_t>(n));
    gg::Xoshiro256pp g(99);
    for (int32_t i = 0; i < n; ++i) {
        r[static_cast<size_t>(i)][0] = box * (0.5 + i % side) / side;
        r[static_cast<size_t>(i)][1] = box * (0.5 + i / side) / side;
        for (int d = 0; d < gg::kDim; ++d) v[static_cast<size_t>(i)][d] = 0.04 * g.symmetric();
    }
    e.set_state(r, v);
}

// Every number the trajectory leaves: positions, velocities, counters and
// energies, as bits.
std::vector<double> digest(const gg::Engine& e) {
    std::vector<double> d;
    for (int32_t id = 0; id < e.size(); ++id) {
        const gg::Vec r = e.position_now(id), v = e.velocity(id);
        d.insert(d.end(), {r[0], r[1], v[0], v[1]});
    }
    const gg::Counters& c = e.counters();
    for (const int64_t k : {c.collisions, c.kicks, c.cell_crossings, c.stale_events, c.roundoff_contacts,
                            e.repeat_collisions()})
        d.push_back(static_cast<double>(k));
    d.insert(d.end(), {e.energy_injected(), e.energy_dissipated(), e.time()});
    return d;
}

bool same(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The same scene run serially and on `threads` threads (passes split from
// `per_task` disks per thread) to each of `stops` kick periods, compared
// after each; returns the threaded engine's phase counts.
gg::Engine::PhaseTimes compare(const gg::EngineParams& p, int32_t threads, int32_t per_task,
                               std::initializer_list<int> stops) {
    gg::Engine serial(p), split(p);
    start(serial, p.box_length);
    start(split, p.box_length);
    split.set_threads(threads);
    split.set_split_threshold(per_task);
    for (const int k : stops) {
        const double t = k * p.drive.period;
        assert_true(serial.run(t, kNone, kNone) == gg::RunResult::Done);
        assert_true(split.run(t, kNone, kNone) == gg::RunResult::Done);
        assert_true(same(digest(serial), digest(split)));
    }
    const gg::Engine::PhaseTimes t = split.phase_times();
    print_message("    %d threads to %d periods: %lld windows by groups, %lld refused, %lld undone\n", threads,
                  *(stops.end() - 1), static_cast<long long>(t.windows_grouped),
                  static_cast<long long>(t.windows_refused), static_cast<long long>(t.windows_undone));
    return t;
}

// The Fig. 1 system with 16384 disks in the unit box (about 90 meetings a
// window), on 2 and 3 threads.
void test_grouped_windows(void**) {
    for (const int32_t threads : {2, 3}) {
        const gg::Engine::PhaseTimes t = compare(params(16384, 1.0, 0.001), threads, 1024, {40, 80, 150});
        assert_true(t.windows_grouped >= 100);
        assert_int_equal(t.windows_undone, 0);
    }
    // The Fig. 1 rotation (5 degrees, rotate anyway: repeats tracked), its
    // angles keyed by the collision (gg_config::rotation_draws).
    gg::EngineParams keyed = params(16384, 1.0, 0.001);
    keyed.model.rotation_max = 5.0 * gg::kPi / 180.0;
    keyed.keyed_rotation = true;
    assert_true(compare(keyed, 2, 1024, {40, 150}).windows_grouped >= 100);
    // Sticky and denser (R = 0.1, phi = 0.3): larger groups, chains of
    // collisions within a window, dissipations of every size.
    const gg::Engine::PhaseTimes t = compare(params(16384, 1.0, 0.001, 1.0, 0.3, 0.1), 2, 1024, {50, 150});
    assert_true(t.windows_grouped >= 100);
}

// The near list's speed cap scaled down a thousandfold: the formation's
// speed bound is over it in every window with seeds, so each is refused and
// runs serially (leaving the list at its first collision, as it must).
void test_refused_too_fast(void**) {
    const gg::Engine::PhaseTimes t = compare(params(16384, 1.0, 0.001, 1e-3), 2, 1024, {30, 60});
    assert_true(t.windows_refused >= 20);
    assert_int_equal(t.windows_grouped, 0);
}

// Kicks a hundred times the Fig. 1 amplitude: groups percolate or pass the near
// list's coverage in some windows (docs/parallel.md), which run serially;
// the others by groups.
void test_refused_hard_kicks(void**) {
    const gg::Engine::PhaseTimes t = compare(params(8192, 1.0, 0.1), 2, 1024, {60, 200});
    assert_true(t.windows_refused >= 10);
    assert_true(t.windows_grouped >= 5);
}

// 4096 disks in the unit box, one run of 8000 periods (about 10^5 events):
// the progress check (every 65536 events of a run) falls inside some
// window; the serial loop makes it at that event, so that window is undone
// and runs serially.
void test_undone_at_progress_check(void**) {
    const gg::Engine::PhaseTimes t = compare(params(4096, 1.0, 0.001), 2, 1024, {8000});
    assert_true(t.windows_undone >= 1);
    assert_true(t.windows_grouped >= 1000);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_grouped_windows),
        cmocka_unit_test(test_refused_too_fast),
        cmocka_unit_test(test_refused_hard_kicks),
        cmocka_unit_test(test_undone_at_progress_check),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
