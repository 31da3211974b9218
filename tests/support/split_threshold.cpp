// SPDX-License-Identifier: GPL-3.0-or-later
// For test_threads, from the engine's internals: the disks per thread at
// which the simulations it creates from now on split their passes (the
// library's own threshold is tuned for speed and lets none of the test's
// systems split; the results never depend on it).
#include <cstdint>

#include "engine/engine.hpp"

extern "C" void gg_test_split_threshold(int32_t disks_per_thread) {
    gg::Engine::set_default_split_threshold(disks_per_thread);
}
