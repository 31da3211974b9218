// SPDX-License-Identifier: GPL-3.0-or-later
// How an attached measurement observes its simulation: through the public
// observer interface, exactly as a user's observer would. It registers a
// collision, kick or sample observer for each stream its kind needs; the
// trampolines below keep the events inside the measurement's window, hand
// them to the Measurement, time the work ("callback_seconds") and mark the
// result cache stale. A detached measurement gets the same deliveries from
// gg_measure_feed_*.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <new>
#include <string>

#include "capi/measure_handle.hpp"
#include "capi/sim_handle.hpp"

namespace {

// What a trampoline returns when the measurement could not take the events
// (only on memory exhaustion): not GG_CONTINUE or GG_STOP, so the advance
// call fails, with the status and message out_of_memory() reported.
constexpr int32_t kMeasureFailed = -1;
// Batches: a collision observer is called once per this many collisions.
constexpr int64_t kCollisionBatch = 1024;
constexpr int64_t kKickBatch = 64;

class CallbackTimer {
public:
    explicit CallbackTimer(gg_measure* m) : m_(m), t0_(std::chrono::steady_clock::now()) {}
    ~CallbackTimer() { m_->callback_time += std::chrono::steady_clock::now() - t0_; }

private:
    gg_measure* m_;
    std::chrono::steady_clock::time_point t0_;
};

// Events arrive in time order: keep those inside [start, stop].
template <class Event>
void window(const gg_measure* m, const Event*& ev, int64_t& n) {
    int64_t a = 0, b = n;
    while (a < b && ev[a].time < m->start) ++a;
    while (b > a && ev[b - 1].time > m->stop) --b;
    ev += a;
    n = b - a;
}

// An attached measurement that cannot store what it was given: it keeps
// what it has (each kind takes a sample or event whole or not at all) and
// records nothing more, and the advance fails naming it.
int32_t out_of_memory(gg_measure* m, double time) {
    m->full = true;
    m->cache_valid = false;
    if (m->sim) {
        const gg_measure_def& d = m->impl->def();
        const gg::measure::KindEntry* kind = gg::measure::find_kind(d.kind);
        char what[256];
        std::snprintf(what, sizeof what, "the %s measurement (kind %d, interval %.6g, capacity %lld)",
                      kind ? kind->name : "?", static_cast<int>(d.kind), d.interval,
                      static_cast<long long>(d.capacity));
        char when[64];
        std::snprintf(when, sizeof when, "%.17g", time);
        m->sim->observers.report_failure(
            GG_ERR_OUT_OF_MEMORY, std::string(what) + " ran out of memory storing its data at t = " + when +
                                      "; it keeps what it recorded before (gg_measure_get reads it) and "
                                      "records nothing more");
    }
    return kMeasureFailed;
}

// The collisions a measurement is given: without the immediate repeats
// when it leaves them out (after the window: a pair's history starts with
// the measurement).
void drop_repeats(gg_measure* m, const gg_collision_event*& ev, int64_t& n) {
    if (!m->repeats || n == 0) return;
    m->repeats->keep_non_repeats(ev, n, m->kept);
    ev = m->kept.data();
    n = static_cast<int64_t>(m->kept.size());
}
void drop_repeats(gg_measure*, const gg_kick_event*&, int64_t&) {}

// Window, deliver, mark the cache stale.
template <class Event>
int32_t take(gg_measure* m, const Event* ev, int64_t n,
             void (gg::measure::Measurement::*deliver)(const Event*, int64_t)) {
    CallbackTimer timer(m);
    if (m->full && !m->fed) return GG_CONTINUE;
    try {
        window(m, ev, n);
        drop_repeats(m, ev, n);
        if (n > 0) {
            m->cache_valid = false;
            (m->impl.get()->*deliver)(ev, n);
        }
        return GG_CONTINUE;
    } catch (const std::bad_alloc&) {
        return m->fed ? kMeasureFailed : out_of_memory(m, n > 0 ? ev[0].time : 0.0);
    } catch (...) {
        return kMeasureFailed;
    }
}

int32_t take_collisions(void* user, const gg_sim*, const gg_collision_event* ev, int64_t n) {
    return gg::deliver_collisions(static_cast<gg_measure*>(user), ev, n);
}

int32_t take_kicks(void* user, const gg_sim*, const gg_kick_event* ev, int64_t n) {
    return gg::deliver_kicks(static_cast<gg_measure*>(user), ev, n);
}

// A sample reads the state through the public getters, in the kind's frame.
int32_t take_sample(void* user, const gg_sim* sim, const gg_sample_event* s) {
    auto* m = static_cast<gg_measure*>(user);
    if (s->time > m->stop || m->full) return GG_CONTINUE;
    try {
        const int64_t len = static_cast<int64_t>(m->xy.size());
        if (gg_sim_get_positions(sim, m->xy.data(), len) != GG_OK ||
            gg_sim_get_velocities(sim, m->impl->def().frame, m->v.data(), len) != GG_OK)
            return kMeasureFailed;
        if (m->impl->wants_spins()) {
            m->w.resize(static_cast<size_t>(len / 2));
            if (gg_sim_get_angular_velocities(sim, m->w.data(), len / 2) != GG_OK) return kMeasureFailed;
            m->impl->on_spins(m->w.data());
        }
        gg::deliver_sample(m, s->time, m->xy.data(), m->v.data());
        return GG_CONTINUE;
    } catch (const std::bad_alloc&) {
        return out_of_memory(m, s->time);
    } catch (...) {
        return kMeasureFailed;
    }
}

}  // namespace

namespace gg {

int32_t deliver_collisions(gg_measure* m, const gg_collision_event* ev, int64_t n) {
    return take(m, ev, n, &measure::Measurement::on_collisions);
}

int32_t deliver_kicks(gg_measure* m, const gg_kick_event* ev, int64_t n) {
    return take(m, ev, n, &measure::Measurement::on_kicks);
}

void deliver_sample(gg_measure* m, double time, const double* xy, const double* v) {
    CallbackTimer timer(m);
    m->cache_valid = false;
    m->impl->on_sample(time, xy, v);
}

Failure attach_measure(gg_measure* m, gg_sim* sim, double interval) {
    const measure::Streams streams = m->impl->streams();
    gg_observer_def od{};
    gg_observer_def_default(&od, sizeof od);
    od.user_data = m;
    Failure f = ok();
    auto registered = [&](gg_status s) -> bool {
        if (s == GG_OK) {
            for (gg_observer_id id : {m->collisions_id, m->kicks_id, m->samples_id})
                if (id > 0 && !sim->observers.is_internal(id)) sim->observers.mark_internal(id);
            return true;
        }
        f = fail(s, std::string("registering the observer failed: ") + gg_last_error());
        detach_measure(m);
        return false;
    };
    m->sim = sim;
    sim->measures.push_back(m);
    if (streams.collisions) {
        od.batch_size = kCollisionBatch;
        if (!registered(gg_sim_observe_collisions(sim, &od, take_collisions, &m->collisions_id))) return f;
    }
    if (streams.kicks) {
        od.batch_size = kKickBatch;
        if (!registered(gg_sim_observe_kicks(sim, &od, take_kicks, &m->kicks_id))) return f;
    }
    if (streams.samples) {
        od.batch_size = 1;
        od.sample_interval = interval;
        od.sample_start = m->start;
        if (!registered(gg_sim_observe_samples(sim, &od, take_sample, &m->samples_id))) return f;
    }
    return ok();
}

// Removes the measurement's observers through the registry itself: an id
// the host has already removed is no failure to report here.
void detach_measure(gg_measure* m) {
    if (!m->sim) return;
    bool removed = false;
    for (gg_observer_id id : {m->collisions_id, m->kicks_id, m->samples_id})
        if (id > 0) removed = m->sim->observers.remove(id) || removed;
    if (removed && !m->sim->observers.in_callback()) m->sim->refresh_sink();
    auto& list = m->sim->measures;
    list.erase(std::remove(list.begin(), list.end(), m), list.end());
    m->sim = nullptr;
}

void orphan_measure(gg_measure* m) {
    m->sim = nullptr;  // the observers go with the simulation's registry
}

}  // namespace gg
