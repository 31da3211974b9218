// SPDX-License-Identifier: GPL-3.0-or-later
// The pieces of the threaded kick (engine/engine_threads.cpp): the
// jump-ahead against stepping, and that the split passes do run in the
// scenes test_threads compares (so that its agreement is not that of two
// serial runs); the split passes on a pool of one give the serial bits.
// Internal unit test.
#include <cmath>
#include <cstring>
#include <vector>

// Before cmocka.h, whose fail() macro would rename gg::fail.
#include "capi/sim_handle.hpp"
#include "engine/split_tuner.hpp"
#include "granulargas/granulargas.h"
#include "rng/xoshiro256pp.hpp"
#include "rng/xoshiro_jump.hpp"
#include "support/wide_scene.h"

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
extern "C" {  // Debian's cmocka.h has no C++ guard
#include <cmocka.h>
}

namespace {

void test_jump_is_steps(void**) {
    gg::Xoshiro256pp g(12345);
    const uint64_t ns[] = {0, 1, 2, 3, 63, 64, 65, 1000, 2500, 12347};
    for (const uint64_t n : ns) {
        gg::Xoshiro256pp stepped = g;
        for (uint64_t k = 0; k < n; ++k) stepped.next();
        const gg::Xoshiro256pp::State s = g.state();
        const gg::XoshiroJump::State j = gg::XoshiroJump(n).apply({s.s[0], s.s[1], s.s[2], s.s[3]});
        const gg::Xoshiro256pp::State want = stepped.state();
        for (int w = 0; w < 4; ++w) assert_true(j[static_cast<size_t>(w)] == want.s[w]);
    }
}

gg_config wide(int64_t n) { return gg_wide_config(n, 5); }

gg_sim* make(const gg_config& c) {
    gg_sim* sim = nullptr;
    assert_int_equal(gg_sim_create(&c, &sim), GG_OK);
    return sim;
}

std::vector<unsigned char> bytes(const gg_sim* sim) {
    int64_t size = 0;
    assert_int_equal(gg_sim_checkpoint_size(sim, &size), GG_OK);
    std::vector<unsigned char> b(static_cast<size_t>(size));
    assert_int_equal(gg_sim_save_buffer(sim, b.data(), size, nullptr), GG_OK);
    return b;
}

// At the library's own threshold and above its floor, the tuner's trial
// runs kicks serial, then split, then split with groups (and whatever it
// then chooses): the serial bits. Runs before anything lowers the default
// threshold.
void test_tuned_is_serial(void**) {
    const gg_config c = wide(70000);
    gg_sim* plain = make(c);
    gg_config c2 = c;
    c2.threads = 2;
    gg_sim* tuned = make(c2);
    assert_int_equal(gg_sim_advance_time(plain, 20 * c.kick_period), GG_OK);
    assert_int_equal(gg_sim_advance_time(tuned, 20 * c.kick_period), GG_OK);
    const gg::Engine::PhaseTimes t = tuned->engine.phase_times();
    assert_int_equal(t.trials, 1);
    assert_true(t.kicks >= gg::SplitTuner::kSamples);  // the trial's split kicks at least
    assert_true(bytes(plain) == bytes(tuned));
    gg_sim_destroy(plain);
    gg_sim_destroy(tuned);
}

// Two threads at N = 20000 and four at 40000 (test_threads' size, and its
// threshold of 8192 disks per thread): every kick split, the predictions'
// scan and the list builds; at the library's own threshold, none.
void test_split_runs(void**) {
    {
        gg_config c = wide(40000);
        c.threads = 2;
        gg_sim* sim = make(c);
        assert_int_equal(gg_sim_advance_time(sim, 10 * c.kick_period), GG_OK);
        assert_true(sim->engine.phase_times().kicks == 0 && sim->engine.phase_times().runs == 0);
        gg_sim_destroy(sim);
    }
    gg::Engine::set_default_split_threshold(8192);
    for (const int32_t threads : {2, 4}) {
        gg_config c = wide(20000 * threads / 2);
        c.threads = threads;
        gg_sim* sim = make(c);
        assert_int_equal(gg_sim_advance_time(sim, 40 * c.kick_period), GG_OK);
        const gg::Engine::PhaseTimes t = sim->engine.phase_times();
        assert_true(t.kicks >= 39);
        assert_true(t.kick > 0.0 && t.scan > 0.0 && t.mean > 0.0);
        gg_sim_destroy(sim);
    }
}

// The renumbering at a split kick (engine/renumber_split.cpp; every 64
// kicks from 16384 disks on) on 2 and 3 threads: the serial bits, over
// two renumberings and the windows after them.
void test_split_renumbering(void**) {
    gg::Engine::set_default_split_threshold(8192);
    for (const int32_t threads : {2, 3}) {
        const gg_config c = wide(10000 * threads);  // past 8192 a thread
        gg_sim* plain = make(c);
        assert_int_equal(gg_sim_advance_time(plain, 200 * c.kick_period), GG_OK);
        gg_config ct = c;
        ct.threads = threads;
        gg_sim* split = make(ct);
        assert_int_equal(gg_sim_advance_time(split, 200 * c.kick_period), GG_OK);
        assert_true(split->engine.phase_times().renumbers_split >= 2);
        assert_true(bytes(plain) == bytes(split));
        // The grid as the last renumbering filed it (the listed windows
        // since do not keep it): every cell's list, every disk's cell.
        const gg::CellGrid& a = plain->engine.cell_grid();
        const gg::CellGrid& b = split->engine.cell_grid();
        const int32_t m = a.cells_per_side();
        for (int32_t k = 0; k < c.n_particles; ++k) assert_true(a.coord(k) == b.coord(k));
        for (int32_t cy = 0; cy < m; ++cy)
            for (int32_t cx = 0; cx < m; ++cx) {
                std::vector<int32_t> in_a, in_b;
                a.for_each_in_block({cx, cy}, 0, 0, 0, 0, [&](int32_t j, const gg::Vec&) { in_a.push_back(j); });
                b.for_each_in_block({cx, cy}, 0, 0, 0, 0, [&](int32_t j, const gg::Vec&) { in_b.push_back(j); });
                assert_true(in_a == in_b);
            }
        gg_sim_destroy(split);
        gg_sim_destroy(plain);
    }
}

// The window's events by groups (engine/engine_groups.cpp): with the
// rotation off, on 2 and 3 threads, most windows run so, and the state is
// the serial one byte for byte; with the rotation drawn from the shared
// stream, none does; with its angles keyed by the collision, they do.
void test_group_windows(void**) {
    gg::Engine::set_default_split_threshold(4096);
    gg_config c = wide(20000);
    c.rotation_max = 0.0;
    gg_sim* plain = make(c);
    assert_int_equal(gg_sim_advance_time(plain, 60 * c.kick_period), GG_OK);
    for (const int32_t threads : {2, 3}) {
        gg_config ct = c;
        ct.threads = threads;
        gg_sim* sim = make(ct);
        assert_int_equal(gg_sim_advance_time(sim, 60 * c.kick_period), GG_OK);
        const gg::Engine::PhaseTimes t = sim->engine.phase_times();
        assert_true(t.windows_grouped >= 50);
        assert_true(bytes(plain) == bytes(sim));
        gg_sim_destroy(sim);
    }
    gg_sim_destroy(plain);
    gg_config rot = wide(20000);
    rot.threads = 2;
    gg_sim* sim = make(rot);
    assert_int_equal(gg_sim_advance_time(sim, 20 * c.kick_period), GG_OK);
    assert_int_equal(sim->engine.phase_times().windows_grouped, 0);
    gg_sim_destroy(sim);
    // The angles keyed by the collision: by groups again.
    gg_config keyed = wide(20000);
    keyed.rotation_draws = GG_ROTATION_DRAWS_KEYED;
    gg_sim* serial = make(keyed);
    keyed.threads = 2;
    sim = make(keyed);
    assert_int_equal(gg_sim_advance_time(serial, 60 * c.kick_period), GG_OK);
    assert_int_equal(gg_sim_advance_time(sim, 60 * c.kick_period), GG_OK);
    assert_true(sim->engine.phase_times().windows_grouped >= 50);
    assert_true(bytes(serial) == bytes(sim));
    gg_sim_destroy(serial);
    gg_sim_destroy(sim);
}

// The split passes with one task: the serial bits, through the split code.
void test_split_on_one_thread(void**) {
    const gg_config c = wide(6000 + 2);
    gg_sim* plain = make(c);
    gg_sim* split = make(c);
    split->engine.set_threads(1, true);
    assert_int_equal(gg_sim_advance_time(plain, 60 * c.kick_period), GG_OK);
    assert_int_equal(gg_sim_advance_time(split, 60 * c.kick_period), GG_OK);
    assert_true(split->engine.phase_times().kicks >= 59);
    assert_true(bytes(plain) == bytes(split));
    // And on three, below the size at which a run splits on its own.
    gg_sim* three = make(c);
    three->engine.set_threads(3, true);
    assert_int_equal(gg_sim_advance_time(three, 60 * c.kick_period), GG_OK);
    assert_true(bytes(plain) == bytes(three));
    gg_sim_destroy(plain);
    gg_sim_destroy(split);
    gg_sim_destroy(three);
}

// Seven disks on four tasks: the ranges past the last disk are empty, and
// the streams continue from the range that holds it.
void test_split_fewer_disks_than_tasks(void**) {
    const gg_config c = wide(7);
    gg_sim* plain = make(c);
    gg_sim* split = make(c);
    split->engine.set_threads(4, true);
    assert_int_equal(gg_sim_advance_time(plain, 200 * c.kick_period), GG_OK);
    assert_int_equal(gg_sim_advance_time(split, 200 * c.kick_period), GG_OK);
    assert_true(bytes(plain) == bytes(split));
    gg_sim_destroy(plain);
    gg_sim_destroy(split);
}

// The tuner runs each mode in turn in a trial (serial, split, split with
// groups), kSettle + kSamples kicks each in a run, then keeps the mode whose
// median was fastest until the next trial, neither a slow settling period
// nor a slow outlier among the samples flipping it.
void test_tuner_chooses_the_faster(void**) {
    constexpr int modes = gg::SplitTuner::kModes, settle = gg::SplitTuner::kSettle;
    constexpr int samples = gg::SplitTuner::kSamples, run = gg::SplitTuner::kRun;
    static_assert(run == settle + samples && gg::SplitTuner::kTrial == modes * run, "a trial is every mode's run");
    for (int faster = 0; faster < modes; ++faster) {
        gg::SplitTuner tuner;
        for (int trial = 0; trial < 3; ++trial) {
            for (int k = 0; k < modes * run; ++k) {
                const int mode = k / run;  // each mode's kicks in a run, serial first
                assert_true(tuner.split() == (mode >= 1) && tuner.groups() == (mode == 2));
                // The faster mode's settling periods ten times slower than the
                // others', and its last sample an outlier.
                const bool settling = k % run < settle, outlier = k % run == run - 1;
                const double t = mode == faster ? (settling ? 5.0 : outlier ? 1.0 : 0.5) : 0.6;
                tuner.record(t);
            }
            for (int k = modes * run; k < gg::SplitTuner::kEvery; ++k) {
                assert_true(tuner.split() == (faster >= 1) && tuner.groups() == (faster == 2));
                tuner.record(0.5);
            }
        }
        assert_int_equal(tuner.trials(), 3);
        assert_int_equal(tuner.chosen(), faster >= 1 ? 3 : 0);
        assert_int_equal(tuner.chosen_groups(), faster == 2 ? 3 : 0);
    }
    // Equal medians: the earlier mode (serial before split before groups).
    gg::SplitTuner tie;
    for (int k = 0; k < gg::SplitTuner::kTrial; ++k) tie.record(0.5);
    assert_false(tie.split());
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_jump_is_steps),
        cmocka_unit_test(test_tuned_is_serial),
        cmocka_unit_test(test_split_runs),
        cmocka_unit_test(test_split_renumbering),
        cmocka_unit_test(test_split_on_one_thread),
        cmocka_unit_test(test_group_windows),
        cmocka_unit_test(test_split_fewer_disks_than_tasks),
        cmocka_unit_test(test_tuner_chooses_the_faster),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
