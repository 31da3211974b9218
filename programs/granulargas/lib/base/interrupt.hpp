// SPDX-License-Identifier: GPL-3.0-or-later
// SIGINT and SIGTERM: the first one asks every running replica to stop at
// its next event (gg_sim_request_stop(), async-signal-safe) and to leave a
// checkpoint; a second one ends the program at once. A simulation is
// stopped by a signal only while a StopOnSignal registers it.
#pragma once

#include <atomic>

#include "granulargas/granulargas.h"

namespace ggp {

// Set by the first SIGINT/SIGTERM (or by request_interrupt()).
extern std::atomic<bool> g_interrupt;

void install_signal_handlers();

// What the first signal does, from ordinary code (the testing option
// --interrupt-at): g_interrupt, and a stop request to every registered
// simulation.
void request_interrupt();

// Registers a simulation for the lifetime of this object: a signal then
// stops its running advance at the next event. The simulation must outlive
// the registration (destroy it after this object is gone, or after
// release()).
class StopOnSignal {
public:
    StopOnSignal() = default;
    explicit StopOnSignal(gg_sim* sim) { watch(sim); }
    ~StopOnSignal() { release(); }
    StopOnSignal(const StopOnSignal&) = delete;
    StopOnSignal& operator=(const StopOnSignal&) = delete;

    // Registers `sim` (nullptr: nothing) in place of the one registered.
    // A signal that has already arrived stops its next advance at once.
    void watch(gg_sim* sim);
    // Unregisters; on return no signal handler holds the pointer.
    void release();

private:
    int slot_ = -1;
};

}  // namespace ggp
