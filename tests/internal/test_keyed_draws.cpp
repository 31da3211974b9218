// SPDX-License-Identifier: GPL-3.0-or-later
// Keyed rotation draws (gg_config::rotation_draws = GG_ROTATION_DRAWS_KEYED)
// are keyed by what names the collision, not by the engine's bookkeeping:
// every detailed record's angle is theta_max times the first number of
// keyed_stream(rotation_key(seed), lower id, higher id, time, the velocities
// before it), recomputed here from the record alone, in a gas large enough
// to be renumbered several times (slots change, ids do not; from 16384 disks
// on, engine/renumber.cpp), with the smooth rule and with the general one
// (rough disks). Also: the generator is symmetric in nothing but what it is
// given (another id, time or velocity bit gives another angle).
// The library's headers first: cmocka.h defines a macro fail().
#include "granulargas/granulargas.h"
#include "rng/keyed_stream.hpp"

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

namespace {

struct Check {
    uint64_t key;
    double tmax;
    int64_t records = 0, mismatches = 0, rotated = 0;
};

int32_t check_angles(void* user, const gg_sim*, const gg_collision_detail* d, int64_t n) {
    Check& c = *static_cast<Check*>(user);
    for (int64_t k = 0; k < n; ++k) {
        const gg_collision_detail& r = d[k];
        const bool i_first = r.event.i < r.event.j;
        const double* lo = i_first ? r.vi_before : r.vj_before;
        const double* hi = i_first ? r.vj_before : r.vi_before;
        const double v[4] = {lo[0], lo[1], hi[0], hi[1]};
        gg::Xoshiro256pp g = gg::keyed_stream(c.key, static_cast<int32_t>(i_first ? r.event.i : r.event.j),
                                              static_cast<int32_t>(i_first ? r.event.j : r.event.i), r.event.time, v);
        const double expected = c.tmax * g.symmetric();
        ++c.records;
        if (r.rotation_angle != 0.0) ++c.rotated;
        if (r.rotation_angle != expected) ++c.mismatches;
    }
    return GG_CONTINUE;
}

void check_keyed_by_ids(double beta) {
    gg_config c;
    assert_int_equal(gg_config_default(&c, sizeof c), GG_OK);
    c.n_particles = 16384;  // kRenumberMinDisks: renumbered every 8 N collisions and crossings
    c.area_fraction = 0.3;
    c.restitution = 1.0;
    c.rotation_max = 0.1;
    c.rotation_policy = GG_ROTATION_ROTATE_ANYWAY;  // every angle is the first draw
    c.rotation_draws = GG_ROTATION_DRAWS_KEYED;
    c.tangential_restitution = beta;
    c.drive = GG_DRIVE_NONE;
    c.init_kT = 0.5;
    c.seed = 17;
    gg_sim* sim = nullptr;
    assert_int_equal(gg_sim_create(&c, &sim), GG_OK);
    Check check{gg::rotation_key(c.seed), c.rotation_max};
    gg_observer_def def;
    assert_int_equal(gg_observer_def_default(&def, sizeof def), GG_OK);
    def.user_data = &check;
    def.batch_size = 512;
    gg_observer_id id = 0;
    assert_int_equal(gg_sim_observe_collision_details(sim, &def, check_angles, &id), GG_OK);
    // Collisions and crossings past 3 x 8 N: three renumberings at least.
    assert_int_equal(gg_sim_advance_events(sim, 400000), GG_OK);
    gg_stats s;
    s.struct_size = sizeof s;
    assert_int_equal(gg_sim_get_stats(sim, &s), GG_OK);
    std::printf("beta = %g: %lld crossings, %lld records, %lld rotated, %lld angles not the keyed draw\n", beta,
                static_cast<long long>(s.cell_crossings), static_cast<long long>(check.records), static_cast<long long>(check.rotated),
                static_cast<long long>(check.mismatches));
    assert_true(s.collisions + s.cell_crossings >= 3 * 8 * 16384);
    assert_int_equal(check.records, s.collisions);
    assert_true(check.rotated > check.records * 9 / 10);
    assert_int_equal(check.mismatches, 0);
    assert_int_equal(gg_sim_destroy(sim), GG_OK);
}

void keyed_by_ids_across_renumberings(void**) { check_keyed_by_ids(-1.0); }
void keyed_by_ids_general_rule(void**) { check_keyed_by_ids(0.4); }

// Each input changes the draw; the pair's order is the caller's (lower id first).
void every_input_counts(void**) {
    const double v[4] = {0.1, -0.2, 0.3, 0.4};
    const uint64_t base = gg::keyed_stream(1, 3, 9, 0.5, v).next();
    assert_true(gg::keyed_stream(1, 3, 9, 0.5, v).next() == base);
    assert_true(gg::keyed_stream(2, 3, 9, 0.5, v).next() != base);
    assert_true(gg::keyed_stream(1, 9, 3, 0.5, v).next() != base);
    assert_true(gg::keyed_stream(1, 3, 10, 0.5, v).next() != base);
    assert_true(gg::keyed_stream(1, 3, 9, std::nextafter(0.5, 1.0), v).next() != base);
    for (int k = 0; k < 4; ++k) {
        double w[4] = {v[0], v[1], v[2], v[3]};
        w[k] = std::nextafter(w[k], 1.0);
        assert_true(gg::keyed_stream(1, 3, 9, 0.5, w).next() != base);
    }
    assert_true(gg::rotation_key(1) != gg::rotation_key(2));
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(keyed_by_ids_across_renumberings),
        cmocka_unit_test(keyed_by_ids_general_rule),
        cmocka_unit_test(every_input_counts),
    };
    return cmocka_run_group_tests_name("keyed draws", tests, nullptr, nullptr);
}
