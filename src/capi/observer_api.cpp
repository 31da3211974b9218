// SPDX-License-Identifier: GPL-3.0-or-later
// The C shims for observers: checking a gg_observer_def, registering and
// removing collision (basic and detailed), kick, wall and sample observers, and the
// smallest sample interval. Delivery is the observer registry's
// (src/observers/observer_registry.cpp).
#include <cmath>
#include <limits>
#include <string>

#include "capi/error_state.hpp"
#include "capi/sim_handle.hpp"
#include "capi/struct_sizes.hpp"

namespace {

using gg::fail;
using gg::Failure;
using gg::guard_sim;
using gg::ok;

gg_observer_def default_observer_def() {
    gg_observer_def d{};
    d.struct_size = sizeof(gg_observer_def);
    d.user_data = nullptr;
    d.batch_size = 1;
    d.sample_interval = 0.1;
    d.sample_start = std::numeric_limits<double>::quiet_NaN();
    return d;
}

// Checks a caller's observer definition and widens it into `out`.
Failure check_observer_def(const gg_sim* sim, const gg_observer_def* def, const void* callback,
                           const gg_observer_id* id, const char* fn, gg_observer_def& out) {
    if (sim->observers.in_callback()) return gg::in_callback(fn);
    if (!id) return fail(GG_ERR_NULL_POINTER, std::string(fn) + ": id is NULL");
    if (!def || !callback)
        return fail(GG_ERR_NULL_POINTER, std::string(fn) + ": def and callback must not be NULL");
    Failure f = gg::check_size<gg_observer_def>(def->struct_size, std::string(fn) + ": def->struct_size");
    if (f.status != GG_OK) return f;
    out = gg::widen(*def, default_observer_def());
    if (out.reserved0 != 0)
        return fail(GG_ERR_INVALID_ARGUMENT, std::string(fn) + ": def->reserved0 = " +
                                                 std::to_string(out.reserved0) + " but must be 0");
    if (out.batch_size < 1 || out.batch_size > (int64_t{1} << 30))
        return fail(GG_ERR_OUT_OF_RANGE, std::string(fn) + ": def->batch_size = " +
                                             std::to_string(out.batch_size) +
                                             " is outside [1, 2^30]");
    return ok();
}

// A caller's configuration of any released size, widened.
template <class Callback>
gg_status observe_collisions(gg_sim* sim, const gg_observer_def* def, Callback callback, gg_observer_id* id,
                             const char* fn) {
    return guard_sim(sim, fn, [&]() -> Failure {
        gg_observer_def d;
        Failure f = check_observer_def(sim, def, reinterpret_cast<const void*>(callback), id, fn, d);
        if (f.status != GG_OK) return f;
        *id = sim->observers.add_collisions(d, callback);
        sim->refresh_sink();
        return ok();
    });
}

}  // namespace

namespace gg {

double min_sample_interval(const gg_sim* sim) {
    const Engine& e = sim->engine;
    const EngineParams& p = e.params();
    if (p.drive.kind != DriveKind::None) return GG_MIN_SAMPLE_FRACTION * p.drive.period;
    const Vec mean = e.mean_velocity();
    double s = 0.0;
    for (int32_t i = 0; i < e.size(); ++i) s += norm2(e.velocity(i) - mean);
    const double u = std::sqrt(s / e.size());
    return GG_MIN_SAMPLE_FRACTION * (u > 0.0 ? p.diameter / u : 1.0);
}

std::string describe_interval(double dt, double dt_min) {
    return std::to_string(dt) + " is below " + std::to_string(dt_min) +
           " (GG_MIN_SAMPLE_FRACTION of the system's time scale) or too small to advance the clock";
}

}  // namespace gg

extern "C" {

GG_API gg_status gg_observer_def_default(gg_observer_def* def, uint32_t struct_size) {
    return gg::guard(nullptr, [&]() -> Failure {
        if (!def) return fail(GG_ERR_NULL_POINTER, "gg_observer_def_default: def is NULL");
        Failure f = gg::check_size<gg_observer_def>(struct_size, "gg_observer_def_default: struct_size");
        if (f.status != GG_OK) return f;
        gg::narrow(def, struct_size, default_observer_def());
        return ok();
    });
}

GG_API gg_status gg_sim_observe_collisions(gg_sim* sim, const gg_observer_def* def,
                                           gg_collision_callback callback, gg_observer_id* id) {
    return observe_collisions(sim, def, callback, id, "gg_sim_observe_collisions");
}

GG_API gg_status gg_sim_observe_collision_details(gg_sim* sim, const gg_observer_def* def,
                                                  gg_collision_detail_callback callback,
                                                  gg_observer_id* id) {
    return observe_collisions(sim, def, callback, id, "gg_sim_observe_collision_details");
}

GG_API gg_status gg_sim_observe_collision_records(gg_sim* sim, const gg_observer_def* def, uint32_t record_size,
                                                  gg_collision_record_callback callback, gg_observer_id* id) {
    const char* fn = "gg_sim_observe_collision_records";
    if (sim && !gg::known_size<gg_collision_record>(record_size))
        return guard_sim(sim, fn, [&]() -> Failure {
            return gg::check_size<gg_collision_record>(record_size, std::string(fn) + ": record_size");
        });
    return observe_collisions(sim, def, callback, id, fn);
}

GG_API gg_status gg_sim_observe_wall_collisions(gg_sim* sim, const gg_observer_def* def, uint32_t record_size,
                                                gg_wall_callback callback, gg_observer_id* id) {
    const char* fn = "gg_sim_observe_wall_collisions";
    return guard_sim(sim, fn, [&]() -> Failure {
        gg_observer_def d;
        Failure f = check_observer_def(sim, def, reinterpret_cast<const void*>(callback), id, fn, d);
        if (f.status != GG_OK) return f;
        f = gg::check_size<gg_wall_event>(record_size, std::string(fn) + ": record_size");
        if (f.status != GG_OK) return f;
        *id = sim->observers.add_walls(d, callback, record_size);
        sim->refresh_sink();
        return ok();
    });
}

GG_API gg_status gg_sim_observe_kicks(gg_sim* sim, const gg_observer_def* def,
                                      gg_kick_callback callback, gg_observer_id* id) {
    return guard_sim(sim, "gg_sim_observe_kicks", [&]() -> Failure {
        gg_observer_def d;
        Failure f = check_observer_def(sim, def, reinterpret_cast<const void*>(callback), id,
                                       "gg_sim_observe_kicks", d);
        if (f.status != GG_OK) return f;
        *id = sim->observers.add_kicks(d, callback);
        sim->refresh_sink();
        return ok();
    });
}

GG_API gg_status gg_sim_observe_samples(gg_sim* sim, const gg_observer_def* def,
                                        gg_sample_callback callback, gg_observer_id* id) {
    return guard_sim(sim, "gg_sim_observe_samples", [&]() -> Failure {
        gg_observer_def d;
        Failure f = check_observer_def(sim, def, reinterpret_cast<const void*>(callback), id,
                                       "gg_sim_observe_samples", d);
        if (f.status != GG_OK) return f;
        if (d.batch_size != 1)
            return fail(GG_ERR_OUT_OF_RANGE, "gg_sim_observe_samples: batch_size must be 1 "
                                             "(the state is read during the call)");
        const double now = sim->engine.time();
        const double t0 = std::isnan(d.sample_start) ? now : d.sample_start;
        if (!std::isfinite(t0) || !std::isfinite(d.sample_interval))
            return fail(GG_ERR_NOT_FINITE, "gg_sim_observe_samples: sample_start and "
                                           "sample_interval must be finite");
        if (t0 < now)
            return fail(GG_ERR_OUT_OF_RANGE, "gg_sim_observe_samples: sample_start = " +
                                                 std::to_string(t0) + " is before the current time " +
                                                 std::to_string(now));
        const double dt_min = gg::min_sample_interval(sim);
        if (!(d.sample_interval >= dt_min) || !(t0 + d.sample_interval > t0))
            return fail(GG_ERR_OUT_OF_RANGE, "gg_sim_observe_samples: sample_interval = " +
                                                 gg::describe_interval(d.sample_interval, dt_min));
        *id = sim->observers.add_samples(d, t0, callback);
        sim->refresh_sink();
        return ok();
    });
}

GG_API gg_status gg_sim_remove_observer(gg_sim* sim, gg_observer_id id) {
    return guard_sim(sim, "gg_sim_remove_observer", [&]() -> Failure {
        if (sim->observers.is_internal(id))
            return fail(GG_ERR_NOT_FOUND, "gg_sim_remove_observer: observer " + std::to_string(id) +
                                              " was not registered by the host but by a measurement "
                                              "for itself (gg_measure_detach() or gg_measure_destroy() "
                                              "removes it)");
        if (!sim->observers.remove(id))
            return fail(GG_ERR_NOT_FOUND, "gg_sim_remove_observer: no observer with id " +
                                              std::to_string(id));
        if (!sim->observers.in_callback()) sim->refresh_sink();
        return ok();
    });
}

}  // extern "C"

