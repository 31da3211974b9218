// SPDX-License-Identifier: GPL-3.0-or-later
// gg_checksum's --split (bench/checksum.c), from the engine's internals (the
// archive): the kick's split passes forced on a simulation whatever its
// size (Engine::set_threads(threads, true)), so that the scenes too small
// to split on their own go through the split code on 1, 2 and 4 threads; and
// how often they did.
#include "capi/sim_handle.hpp"
#include "granulargas/granulargas.h"

extern "C" void gg_checksum_force_split(gg_sim* sim, int32_t threads) { sim->engine.set_threads(threads, true); }

// The kicks and the predictions' scans that ran split since the last force.
extern "C" void gg_checksum_split_passes(const gg_sim* sim, int64_t* kicks, int64_t* scans) {
    const gg::Engine::PhaseTimes t = sim->engine.phase_times();
    *kicks = t.kicks;
    *scans = t.scans;
}
