// SPDX-License-Identifier: GPL-3.0-or-later
// The engine's guards, fed states the C interface refuses (so they cannot
// be reached through it): a run whose kicks would overflow stops before the
// first with RunResult::SpeedLimit; one whose velocities are NaN stops with
// RunResult::NotFinite instead of looping. Internal unit test.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
extern "C" {  // Debian's cmocka.h has no C++ guard
#include <cmocka.h>
}

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "engine/engine.hpp"

namespace {

gg::EngineParams driven(int32_t n) {
    gg::EngineParams p;
    p.n = n;
    p.box_length = 1.0;
    p.diameter = 0.02;
    p.model.restitution = 0.8;
    p.model.rotation_max = 0.08;
    p.drive.kind = gg::DriveKind::Periodic;
    p.drive.period = 0.002;
    p.drive.amplitude = 1e300;  // refused by gg_sim_create
    return p;
}

std::vector<gg::Vec> lattice(int32_t n) {
    std::vector<gg::Vec> r(static_cast<size_t>(n));
    for (int32_t i = 0; i < n; ++i) {
        r[static_cast<size_t>(i)][0] = (0.5 + i % 8) / 8.0;
        r[static_cast<size_t>(i)][1] = (0.5 + i / 8) / 8.0;
    }
    return r;
}

// The speed limit (engine/speed_guard.cpp) refuses the first kick, before
// it is made: nothing overflows.
void overflowing_kicks_stop_the_run(void**) {
    gg::Engine e(driven(64));
    e.set_state(lattice(64), std::vector<gg::Vec>(64));
    constexpr int64_t none = std::numeric_limits<int64_t>::max();
    const double inf = std::numeric_limits<double>::infinity();
    assert_true(e.run(inf, 1000, none) == gg::RunResult::SpeedLimit);
    assert_true(e.counters().kicks == 0);
    assert_true(e.velocity(5)[0] == 0.0 && e.time() == 0.0);
    assert_true(e.limit_failure().find("GG_MAGNITUDE_LIMIT") != std::string::npos);
    // And again, at once, on the next call.
    assert_true(e.run(inf, 1000, none) == gg::RunResult::SpeedLimit);
    assert_true(e.counters().kicks == 0);
}

void nan_velocities_stop_the_run(void**) {
    gg::EngineParams p = driven(64);
    p.drive.kind = gg::DriveKind::None;
    p.drive.amplitude = 0.0;
    gg::Engine e(p);
    std::vector<gg::Vec> v(64);
    for (auto& w : v) w[0] = 0.1;
    v[3][1] = std::numeric_limits<double>::quiet_NaN();
    e.set_state(lattice(64), v);
    constexpr int64_t none = std::numeric_limits<int64_t>::max();
    const double inf = std::numeric_limits<double>::infinity();
    assert_true(e.run(inf, 10, none) == gg::RunResult::NotFinite);
    assert_true(e.run(5.0, none, none) != gg::RunResult::Stopped);  // returns at all
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(overflowing_kicks_stop_the_run),
        cmocka_unit_test(nan_velocities_stop_the_run),
    };
    return cmocka_run_group_tests_name("engine guards", tests, nullptr, nullptr);
}
