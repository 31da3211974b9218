// SPDX-License-Identifier: GPL-3.0-or-later
// The object behind the opaque gg_sim handle, shared by the C shims.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "capi/error_state.hpp"
#include "capi/restitution_hook.hpp"
#include "common/failure.hpp"
#include "config/config.hpp"
#include "engine/engine.hpp"
#include "observers/observer_registry.hpp"

struct gg_measure;

struct gg_sim {
    gg::Engine engine;
    gg::InitSpec init;
    gg::ObserverRegistry observers;
    gg::HostRestitution restitution{observers};
    mutable std::string last_error;
    // Measurements attached to this simulation (not owned): detached when it dies.
    std::vector<gg_measure*> measures;
    // The thread inside a call on this handle (its token), or null.
    mutable std::atomic<const void*> owner{nullptr};

    gg_sim(const gg::EngineParams& p, const gg::InitSpec& i)
        : engine(p), init(i), observers(this) {}

    void refresh_sink() { engine.set_sink(observers.empty() ? nullptr : &observers); }
};

namespace gg {
// The failure of a call that changes a simulation, made from inside one of
// its observer callbacks.
inline Failure in_callback(const char* fn) {
    return fail(GG_ERR_IN_CALLBACK, std::string(fn) +
                                        " may not be called from inside an observer callback; "
                                        "the simulation is read-only there");
}

// A token unique to the calling thread.
inline const void* this_thread_token() {
    static thread_local const char token = 0;
    return &token;
}

// Held for the duration of a call on a handle: takes the handle for this
// thread, or finds it already taken by this thread (a callback calling
// back), or by another one (then ok() is false and nothing may be touched,
// not even the handle's message).
class HandleUse {
public:
    explicit HandleUse(const gg_sim* sim) : sim_(sim) {
        const void* me = this_thread_token();
        const void* holder = nullptr;
        if (sim->owner.compare_exchange_strong(holder, me, std::memory_order_acquire))
            taken_ = true;
        else
            ok_ = holder == me;
    }
    ~HandleUse() {
        if (taken_) sim_->owner.store(nullptr, std::memory_order_release);
    }
    HandleUse(const HandleUse&) = delete;
    HandleUse& operator=(const HandleUse&) = delete;
    bool ok() const { return taken_ || ok_; }

private:
    const gg_sim* sim_;
    bool taken_ = false;
    bool ok_ = false;
};

inline gg_status busy(const char* fn) {
    return set_thread_error(GG_ERR_BUSY, std::string(fn) +
                                             ": the handle is in use by another thread; one handle "
                                             "must not be used by two threads at once");
}

// The frame of every call on a gg_sim: NULL check, the handle taken for
// this thread, exceptions turned into a status, the message kept.
template <class Body>
gg_status guard_sim(const gg_sim* sim, const char* fn, Body&& body) {
    if (!sim) return null_handle(fn);
    HandleUse use(sim);
    if (!use.ok()) return busy(fn);
    return guard(&sim->last_error, std::forward<Body>(body));
}

// Smallest sample interval a sample observer on sim accepts now
// (GG_MIN_SAMPLE_FRACTION of the system's time scale).
double min_sample_interval(const gg_sim* sim);
// "<dt> is below <dt_min> ...": the reason a sample interval is refused.
std::string describe_interval(double dt, double dt_min);

}  // namespace gg
