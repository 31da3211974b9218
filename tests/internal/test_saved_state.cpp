// SPDX-License-Identifier: GPL-3.0-or-later
// A checkpoint keeps the physics, not the optimisations (engine/
// saved_state.hpp): two runs of one scene that differ only in a choice of
// the algorithm that keeps the trajectory bit for bit write the same
// checkpoint bytes at the same moments. The choices: the near list's bins
// (which order its pairs come in) and the calendar (a calendar queue in a
// driven scene, where the engine otherwise takes a heap). Each run is
// checked to be bitwise the other first. (The near list against the grid
// alone, or lists of other skins, are not such choices: they wrap positions
// into the box at other times, and round-off then differs in the last bits,
// so their checkpoints differ as their trajectories do.) Also: an engine
// restored from a checkpoint writes the checkpoint it was restored from, and
// its checks come in order.
// Internal unit test: the choices are not visible through the C interface.
// The library's headers first: cmocka.h defines a macro fail().
#include "checkpoint/checkpoint_format.hpp"
#include "config/config.hpp"
#include "engine/engine.hpp"
#include "engine/saved_state.hpp"

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
extern "C" {  // Debian's cmocka.h has no C++ guard
#include <cmocka.h>
}

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

namespace {

struct Scene {
    const char* name;
    gg::DriveKind drive;
    gg::KickDistribution distribution;
    double period, amplitude, phi;
    int32_t side;  // a side x side lattice start
};

gg::EngineParams params(const Scene& s, const gg::EngineTuning& tuning) {
    gg::EngineParams p;
    p.n = s.side * s.side;
    p.box_length = 1.0;
    p.diameter = std::sqrt(4.0 * s.phi / (gg::kPi * p.n));
    p.mass = 2.0;
    p.model.restitution = 0.5;
    p.model.rotation_max = 5.0 * gg::kPi / 180.0;
    p.drive.kind = s.drive;
    p.drive.distribution = s.distribution;
    p.drive.period = s.period;
    p.drive.amplitude = s.amplitude;
    p.seed = 23;
    p.tuning = tuning;
    return p;
}

void start(gg::Engine& e, int32_t side) {
    const int32_t n = side * side;
    std::vector<gg::Vec> r(static_cast<size_t>(n)), v(static_cast<size_t>(n));
    gg::Xoshiro256pp g(7);
    for (int32_t i = 0; i < n; ++i) {
        r[static_cast<size_t>(i)][0] = (0.5 + i % side) / side;
        r[static_cast<size_t>(i)][1] = (0.5 + i / side) / side;
        for (int d = 0; d < gg::kDim; ++d) v[static_cast<size_t>(i)][d] = 0.05 * g.symmetric();
    }
    e.set_state(r, v);
}

std::vector<unsigned char> checkpoint(const gg::Engine& e) {
    gg_config c;
    gg::describe_config(e.params(), gg::InitSpec{}, c);
    return gg::write_checkpoint(c, e);
}

bool same_trajectory(const gg::Engine& a, const gg::Engine& b) {
    if (std::memcmp(&a.counters(), &b.counters(), sizeof(gg::Counters)) != 0 || a.time() != b.time()) return false;
    for (int32_t i = 0; i < a.size(); ++i) {
        const gg::Vec ra = a.position_now(i), rb = b.position_now(i);
        const gg::Vec va = a.velocity(i), vb = b.velocity(i);
        if (std::memcmp(&ra, &rb, sizeof ra) != 0 || std::memcmp(&va, &vb, sizeof va) != 0)
            return false;
    }
    return true;
}

// Runs the scene with both choices, stopping between kicks and at kicks,
// and compares trajectories and checkpoints at each stop.
void compare(const Scene& s, const gg::EngineTuning& other) {
    gg::Engine a(params(s, gg::EngineTuning{})), b(params(s, other));
    start(a, s.side);
    start(b, s.side);
    constexpr int64_t none = std::numeric_limits<int64_t>::max();
    const double T = s.period > 0.0 ? s.period : 0.01;
    int stops = 0;
    for (const double t : {0.3 + 0.37 * T, 1.0, 1.0 + 0.5 * T, 2.0 + 0.11 * T, 3.0}) {
        assert_true(a.run(t, none, none) == gg::RunResult::Done);
        assert_true(b.run(t, none, none) == gg::RunResult::Done);
        assert_true(same_trajectory(a, b));
        const std::vector<unsigned char> ca = checkpoint(a), cb = checkpoint(b);
        assert_int_equal(ca.size(), cb.size());
        assert_memory_equal(ca.data(), cb.data(), ca.size());
        ++stops;
    }
    std::printf("%s: %lld collisions, %lld crossings, %d identical checkpoints\n", s.name,
                static_cast<long long>(a.counters().collisions), static_cast<long long>(a.counters().cell_crossings),
                stops);
    assert_true(a.counters().collisions > a.size());
}

// The Fig. 1 regime (listed nearly always), a fast drive (some windows
// predicted from the grid, cells kept), Poisson kicks of Gaussian
// increments, and a free gas.
const Scene kScenes[] = {
    {"fig1", gg::DriveKind::Periodic, gg::KickDistribution::Uniform, 0.002, 0.001, 0.16, 32},
    {"fast", gg::DriveKind::Periodic, gg::KickDistribution::Uniform, 0.05, 0.05, 0.4, 12},
    {"poisson", gg::DriveKind::Poisson, gg::KickDistribution::Gaussian, 0.01, 0.01, 0.3, 16},
    {"free", gg::DriveKind::None, gg::KickDistribution::Uniform, 0.0, 0.0, 0.3, 16},
};

void near_list_bins_change_no_checkpoint(void**) {
    gg::EngineTuning other;
    other.near_bin_scale = 0.4;
    for (const Scene& s : kScenes) compare(s, other);
}

void calendar_changes_no_checkpoint(void**) {
    gg::EngineTuning other;
    other.calendar_queue = true;
    for (const Scene& s : kScenes) compare(s, other);
}

// Restored, an engine writes the bytes it was restored from, and continues
// as the engine it was saved from.
void restored_writes_what_it_read(void**) {
    for (const Scene& s : kScenes) {
        gg::Engine a(params(s, gg::EngineTuning{}));
        start(a, s.side);
        constexpr int64_t none = std::numeric_limits<int64_t>::max();
        assert_true(a.run(1.0 + 0.3 * s.period, none, none) == gg::RunResult::Done);
        gg::Engine b(params(s, gg::EngineTuning{}));
        assert_string_equal(b.restore(a.save()).c_str(), "");
        const std::vector<unsigned char> ca = checkpoint(a), cb = checkpoint(b);
        assert_int_equal(ca.size(), cb.size());
        assert_memory_equal(ca.data(), cb.data(), ca.size());
        assert_true(a.run(2.5, none, none) == gg::RunResult::Done);
        assert_true(b.run(2.5, none, none) == gg::RunResult::Done);
        assert_true(same_trajectory(a, b));
    }
}

// A state is checked in order, each check relying on the ones before: huge
// counters (whose sums would overflow) are refused as such, before the
// storage order's schedule adds them (found by fuzz_checkpoint, with UBSan).
void counters_are_checked_before_they_are_summed(void**) {
    const Scene& s = kScenes[3];
    gg::Engine a(params(s, gg::EngineTuning{}));
    start(a, s.side);
    gg::SavedState st = a.save();
    st.counters.collisions = int64_t{3} << 61;
    st.counters.cell_crossings = int64_t{3} << 61;
    gg::Engine b(params(s, gg::EngineTuning{}));
    assert_non_null(std::strstr(b.restore(st).c_str(), "counter"));
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(near_list_bins_change_no_checkpoint),
        cmocka_unit_test(calendar_changes_no_checkpoint),
        cmocka_unit_test(restored_writes_what_it_read),
        cmocka_unit_test(counters_are_checked_before_they_are_summed),
    };
    return cmocka_run_group_tests_name("saved state", tests, nullptr, nullptr);
}
