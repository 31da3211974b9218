// SPDX-License-Identifier: GPL-3.0-or-later
#include "base/interrupt.hpp"

#include <csignal>
#include <sched.h>

namespace ggp {

std::atomic<bool> g_interrupt{false};

namespace {

// One slot per simulation that may be running: --threads is at most 4096,
// and each thread runs one simulation at a time.
constexpr int kSlots = 4096;
std::atomic<gg_sim*> g_slots[kSlots];
// Signal handlers between their first and last look at the slots: a slot
// is free for reuse (and its simulation for destruction) only when this
// is zero after the slot was cleared.
std::atomic<int> g_in_handler{0};

static_assert(std::atomic<gg_sim*>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler may use lock-free atomics only");

void stop_all() {
    for (std::atomic<gg_sim*>& s : g_slots)
        if (gg_sim* sim = s.load()) gg_sim_request_stop(sim);
}

extern "C" void on_signal(int sig) {
    g_in_handler.fetch_add(1);
    const bool again = g_interrupt.exchange(true);
    stop_all();
    g_in_handler.fetch_sub(1);
    // A second signal ends the program at once (the last checkpoint stays
    // usable): the default action, as if no handler were installed.
    if (again) {
        std::signal(sig, SIG_DFL);
        std::raise(sig);
    }
}

}  // namespace

void install_signal_handlers() {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
}

void request_interrupt() {
    g_in_handler.fetch_add(1);
    g_interrupt = true;
    stop_all();
    g_in_handler.fetch_sub(1);
}

void StopOnSignal::watch(gg_sim* sim) {
    release();
    if (!sim) return;
    for (int k = 0; k < kSlots; ++k) {
        gg_sim* expected = nullptr;
        if (g_slots[k].compare_exchange_strong(expected, sim)) {
            slot_ = k;
            break;
        }
    }
    // A signal before the registration: it is not lost, since g_interrupt
    // is read before every advance, but the request makes the next advance
    // stop at once as well.
    if (g_interrupt.load()) gg_sim_request_stop(sim);
}

void StopOnSignal::release() {
    if (slot_ < 0) return;
    g_slots[slot_].store(nullptr);
    slot_ = -1;
    while (g_in_handler.load() != 0) sched_yield();
}

}  // namespace ggp
