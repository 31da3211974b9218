// SPDX-License-Identifier: GPL-3.0-or-later
// The C shims for gg_measure: argument checks, creation, feeding a detached
// measurement, and the result cache. How an attached measurement observes its
// simulation is in measure_observers.cpp; the measurements themselves live in
// src/measure/.
#include <algorithm>
#include <cmath>
#include <string>

#include "capi/error_state.hpp"
#include "capi/measure_handle.hpp"
#include "capi/sim_handle.hpp"
#include "capi/struct_sizes.hpp"
#include "config/config.hpp"
#include "measure/kinds.hpp"
#include "measure/repeat_filter.hpp"

namespace {

using gg::fail;
using gg::Failure;
using gg::ok;

Failure in_callback(const gg_measure* m, const char* fn) {
    if (m->sim && m->sim->observers.in_callback())
        return fail(GG_ERR_IN_CALLBACK, std::string(fn) + " may not be called from an observer callback");
    return ok();
}

gg_status null_measure(const char* fn) {
    return gg::set_thread_error(GG_ERR_NULL_POINTER, std::string(fn) + ": measure is NULL");
}

// The frame of every call on a gg_measure: NULL check, and the simulation
// it observes (if any) taken for this thread, as for calls on the
// simulation itself.
template <class Body>
gg_status guard_measure(const gg_measure* m, const char* fn, Body&& body) {
    if (!m) return null_measure(fn);
    if (!m->sim) return gg::guard(nullptr, std::forward<Body>(body));
    gg::HandleUse use(m->sim);
    if (!use.ok()) return gg::busy(fn);
    return gg::guard(nullptr, std::forward<Body>(body));
}

// The fields every kind shares, checked before the kind sees them (a kind
// may size its buffers by `blocks`).
Failure check_common(const gg_measure_def& d, double now) {
    if (!(std::isnan(d.start) || (std::isfinite(d.start) && d.start >= now)))
        return fail(GG_ERR_OUT_OF_RANGE,
                    "start = " + std::to_string(d.start) + " must be NaN (now) or a finite time >= now = " +
                        std::to_string(now),
                    "start");
    if (std::isnan(d.stop)) return fail(GG_ERR_NOT_FINITE, "stop is NaN (use +inf for no end)", "stop");
    const double start = std::isnan(d.start) ? now : d.start;
    if (!(d.stop >= start))
        return fail(GG_ERR_OUT_OF_RANGE,
                    "stop = " + std::to_string(d.stop) + " is before start " + std::to_string(start), "stop");
    if (d.frame != GG_FRAME_LAB && d.frame != GG_FRAME_COM)
        return fail(GG_ERR_OUT_OF_RANGE, "frame = " + std::to_string(d.frame) + " is not a gg_frame", "frame");
    if (d.window != GG_WINDOW_HANN && d.window != GG_WINDOW_RECTANGULAR)
        return fail(GG_ERR_OUT_OF_RANGE, "window = " + std::to_string(d.window) + " is not a gg_window", "window");
    if (d.blocks < 2 || d.blocks > 1000)
        return fail(GG_ERR_OUT_OF_RANGE, "blocks = " + std::to_string(d.blocks) + " must be in [2, 1000]",
                    "blocks");
    if (!std::isfinite(d.repeat_window))
        return fail(GG_ERR_NOT_FINITE, "repeat_window is not finite", "repeat_window");
    if (d.repeat_window < 0)
        return fail(GG_ERR_OUT_OF_RANGE,
                    "repeat_window = " + std::to_string(d.repeat_window) + " must be >= 0 (0 keeps every collision)",
                    "repeat_window");
    return ok();
}

// dt_min: the smallest interval a sample observer of the simulation
// accepts (0 for a detached measurement, which is fed its samples).
Failure check_interval(const gg_measure_def& d, const gg::measure::Streams& streams, double dt_min) {
    if (!streams.samples) return ok();
    if (!std::isfinite(d.interval)) return fail(GG_ERR_NOT_FINITE, "interval is not finite", "interval");
    if (!(d.interval > 0))
        return fail(GG_ERR_OUT_OF_RANGE, "interval = " + std::to_string(d.interval) + " must be > 0", "interval");
    if (!(d.interval >= dt_min))
        return fail(GG_ERR_OUT_OF_RANGE, "interval = " + gg::describe_interval(d.interval, dt_min), "interval");
    return ok();
}

// Checks the caller's size and widens the definition into `def`.
Failure check_def(const gg_measure_def& in, gg_measure_def& def, const gg::measure::KindEntry*& entry,
                  const std::string& fn) {
    Failure f = gg::check_size<gg_measure_def>(in.struct_size, fn + "def->struct_size");
    if (f.status != GG_OK) return f;
    gg_measure_def defaults{};
    if (const auto* kind = gg::measure::find_kind(in.kind)) {
        gg::measure::common_defaults(defaults, in.kind);
        kind->defaults(defaults);
    }
    def = gg::widen(in, defaults);
    entry = gg::measure::find_kind(def.kind);
    if (!entry)
        return fail(GG_ERR_OUT_OF_RANGE, fn + "kind = " + std::to_string(def.kind) + " is not a gg_measure_kind",
                    "kind");
    return ok();
}

Failure check_fed(const gg_measure* m, const char* fn) {
    if (!m->fed)
        return fail(GG_ERR_INVALID_ARGUMENT, std::string(fn) +
                                                 ": this measurement observes a simulation; only one made "
                                                 "with gg_measure_create_detached() can be fed");
    return ok();
}

bool finite_event(const gg_collision_event& e) {
    return std::isfinite(e.time) && std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.normal_speed) &&
           std::isfinite(e.energy_dissipated);
}
bool finite_event(const gg_kick_event& e) { return std::isfinite(e.time) && std::isfinite(e.energy_injected); }

// gg_measure_feed_collisions and _kicks: the checks, then the delivery an
// attached measurement would get the events through.
template <class Event>
gg_status feed(gg_measure* m, const Event* events, int64_t count, const char* fn,
               bool gg::measure::Streams::*wants, int32_t (*deliver)(gg_measure*, const Event*, int64_t)) {
    return guard_measure(m, fn, [&]() -> Failure {
        Failure f = check_fed(m, fn);
        if (f.status != GG_OK) return f;
        if (count < 0 || (count > 0 && !events))
            return fail(GG_ERR_NULL_POINTER, std::string(fn) + ": events is NULL or count < 0");
        for (int64_t k = 0; k < count; ++k)
            if (!finite_event(events[k]))
                return fail(GG_ERR_NOT_FINITE, std::string(fn) + ": events[" + std::to_string(k) +
                                                   "] has a field that is not finite");
        if (!(m->impl->streams().*wants)) return ok();
        if (deliver(m, events, count) != GG_CONTINUE) throw std::bad_alloc();
        return ok();
    });
}

gg::measure::SimInfo sim_info(const gg_config& cfg) {
    gg::measure::SimInfo info;
    info.n = cfg.n_particles;
    info.box = cfg.box_length;
    info.sigma = cfg.diameter;  // resolved: both callers pass a described configuration
    info.mass = cfg.mass;
    info.restitution = cfg.restitution;
    info.drive = cfg.drive;
    info.kick_distribution = cfg.kick_distribution;
    info.com_policy = cfg.com_policy;
    info.kick_period = cfg.kick_period;
    info.kick_amplitude = cfg.kick_amplitude;
    info.boundary[0] = cfg.boundary_x;
    info.boundary[1] = cfg.boundary_y;
    info.gravity[0] = cfg.gravity_x;
    info.gravity[1] = cfg.gravity_y;
    info.shear_rate = cfg.shear_rate;
    return info;
}

// The species of sim (gg_sim_get_species, _info) into info; refuses the
// paper's kinds that weigh every disk with one mass when the masses differ.
Failure add_species(gg_sim* sim, const gg::measure::KindEntry* entry, gg::measure::SimInfo& info) {
    int32_t count = 1;
    if (gg_sim_get_species_count(sim, &count) != GG_OK) return fail(GG_ERR_INTERNAL, gg_last_error());
    info.species_count = count;
    info.species.assign(static_cast<size_t>(info.n), 0);
    if (gg_sim_get_species(sim, info.species.data(), info.n) != GG_OK) return fail(GG_ERR_INTERNAL, gg_last_error());
    bool equal = true;
    for (int32_t s = 0; s < count; ++s) {
        gg_species_info si;
        gg_species_info_init(&si, sizeof si);
        if (gg_sim_get_species_info(sim, s, &si) != GG_OK) return fail(GG_ERR_INTERNAL, gg_last_error());
        info.species_mass.push_back(si.mass);
        info.species_inertia.push_back(si.inertia * si.mass * 0.25 * si.diameter * si.diameter);
        equal = equal && si.mass == info.species_mass.front();
    }
    const int32_t k = entry->kind;
    if (!equal && (k == GG_MEASURE_ENERGY || k == GG_MEASURE_VELOCITY || k == GG_MEASURE_CORRELATIONS))
        return fail(GG_ERR_INVALID_ARGUMENT,
                    std::string("the ") + entry->name +
                        " measurement weighs every disk with one mass, and this mixture's species have "
                        "different masses; GG_MEASURE_SPECIES measures each species",
                    "kind");
    if (count == 1) info.mass = info.species_mass.front();
    return ok();
}

// Makes the measurement of `def` for the system `info` and checks the
// shared fields; the handle is not attached.
Failure build(gg_measure& m, const gg_measure_def& def, const gg::measure::SimInfo& info,
              const gg::measure::KindEntry* entry, const std::string& fn, double dt_min) {
    Failure f = check_common(def, info.created_at);
    if (f.status != GG_OK) return gg::prefixed(f, fn + entry->name + ": ");
    f = entry->make(def, info, m.impl);
    if (f.failed()) return gg::prefixed(f, fn + entry->name + ": ");
    f = check_interval(def, m.impl->streams(), dt_min);
    if (f.status != GG_OK) return gg::prefixed(f, fn + entry->name + ": ");
    m.names = m.impl->names();
    m.names.push_back("callback_seconds");
    // The repeats kind counts the repeats it is given the window of; every
    // other kind that takes collisions has them left out.
    if (def.repeat_window > 0 && def.kind != GG_MEASURE_REPEATS && m.impl->streams().collisions)
        m.repeats = std::make_unique<gg::measure::RepeatDetector>(info.n, def.repeat_window);
    m.start = std::isnan(def.start) ? info.created_at : def.start;
    m.stop = def.stop;
    m.xy.assign(static_cast<size_t>(2 * info.n), 0.0);
    m.v.assign(static_cast<size_t>(2 * info.n), 0.0);
    return ok();
}

const gg::measure::Result* lookup(const gg_measure* m, const char* name, Failure& f) {
    if (!m->cache_valid) {
        m->cache.clear();
        m->impl->compute(m->cache);
        m->cache.scalar("callback_seconds", std::chrono::duration<double>(m->callback_time).count());
        m->cache_valid = true;
    }
    const gg::measure::Result* r = m->cache.find(name);
    if (!r) {
        if (std::find(m->names.begin(), m->names.end(), name) != m->names.end())
            f = fail(GG_ERR_INTERNAL, std::string("measurement did not compute its result \"") + name + "\"");
        else
            f = fail(GG_ERR_NOT_FOUND, std::string("no result named \"") + name + "\" in this measurement");
        return nullptr;
    }
    if (r->status != GG_OK) {
        f = fail(r->status, std::string(name) + ": " + r->why);
        return nullptr;
    }
    f = ok();
    return r;
}

}  // namespace

extern "C" {

GG_API gg_status gg_measure_def_default(gg_measure_def* def, int32_t kind, uint32_t struct_size) {
    return gg::guard(nullptr, [&]() -> Failure {
        if (!def) return fail(GG_ERR_NULL_POINTER, "gg_measure_def_default: def is NULL");
        Failure f = gg::check_size<gg_measure_def>(struct_size, "gg_measure_def_default: struct_size");
        if (f.status != GG_OK) return f;
        const auto* entry = gg::measure::find_kind(kind);
        if (!entry)
            return fail(GG_ERR_OUT_OF_RANGE, "gg_measure_def_default: kind = " + std::to_string(kind) +
                                                 " is not a gg_measure_kind");
        gg_measure_def d{};
        gg::measure::common_defaults(d, kind);
        entry->defaults(d);
        gg::narrow(def, struct_size, d);
        return ok();
    });
}

GG_API gg_status gg_measure_create(gg_sim* sim, const gg_measure_def* def_in, gg_measure** out) {
    return gg::guard_sim(sim, "gg_measure_create", [&]() -> Failure {
        const std::string fn = "gg_measure_create: ";
        if (!def_in || !out) return fail(GG_ERR_NULL_POINTER, fn + (def_in ? "out" : "def") + " is NULL");
        if (sim->observers.in_callback())
            return fail(GG_ERR_IN_CALLBACK, fn + "may not be called from an observer callback");
        const gg::measure::KindEntry* entry = nullptr;
        gg_measure_def wide;
        const gg_measure_def* def = &wide;
        Failure f = check_def(*def_in, wide, entry, fn);
        if (f.status != GG_OK) return f;
        gg_config cfg{};
        cfg.struct_size = sizeof(gg_config);
        gg_stats st{};
        st.struct_size = sizeof(gg_stats);
        if (gg_sim_get_config(sim, &cfg) != GG_OK || gg_sim_get_stats(sim, &st) != GG_OK)
            return fail(GG_ERR_INTERNAL, fn + "could not read the simulation: " + gg_last_error());
        gg::measure::SimInfo info = sim_info(cfg);
        info.created_at = st.time;
        f = add_species(sim, entry, info);
        if (f.status != GG_OK) return gg::prefixed(f, fn);
        auto m = std::make_unique<gg_measure>();
        f = build(*m, *def, info, entry, fn, gg::min_sample_interval(sim));
        if (f.status != GG_OK) return f;

        f = gg::attach_measure(m.get(), sim, def->interval);
        if (f.status != GG_OK) return fail(f.status, fn + f.message);
        *out = m.release();
        return ok();
    });
}

GG_API gg_status gg_measure_create_detached(const gg_config* config_in, const gg_measure_def* def_in,
                                            gg_measure** out) {
    return gg::guard(nullptr, [&]() -> Failure {
        const std::string fn = "gg_measure_create_detached: ";
        if (!config_in || !def_in || !out)
            return fail(GG_ERR_NULL_POINTER, fn + "config, def and out must not be NULL");
        Failure f = gg::check_size<gg_config>(config_in->struct_size, fn + "config->struct_size");
        if (f.status != GG_OK) return f;
        gg_config defaults;
        gg::fill_default_config(defaults);
        const gg_config config = gg::widen(*config_in, defaults);
        const gg::measure::KindEntry* entry = nullptr;
        gg_measure_def wide;
        const gg_measure_def* def = &wide;
        f = check_def(*def_in, wide, entry, fn);
        if (f.status != GG_OK) return f;
        // The same checks as gg_sim_create, without making a simulation.
        gg::EngineParams params;
        gg::InitSpec init;
        f = gg::translate_config(config, params, init);
        if (f.status != GG_OK) return gg::prefixed(f, fn);
        gg_config resolved{};
        gg::describe_config(params, init, resolved);
        gg::measure::SimInfo info = sim_info(resolved);
        info.created_at = std::isnan(def->start) ? 0.0 : std::min(0.0, def->start);
        info.species.assign(static_cast<size_t>(info.n), 0);
        info.species_mass.assign(1, info.mass);
        info.species_inertia.assign(1, 0.0);
        auto m = std::make_unique<gg_measure>();
        f = build(*m, *def, info, entry, fn, 0.0);
        if (f.status != GG_OK) return f;
        m->fed = true;
        m->params = params;
        *out = m.release();
        return ok();
    });
}

GG_API gg_status gg_measure_feed_collisions(gg_measure* measure, const gg_collision_event* events,
                                            int64_t count) {
    return feed(measure, events, count, "gg_measure_feed_collisions", &gg::measure::Streams::collisions,
                gg::deliver_collisions);
}

GG_API gg_status gg_measure_feed_kicks(gg_measure* measure, const gg_kick_event* events, int64_t count) {
    return feed(measure, events, count, "gg_measure_feed_kicks", &gg::measure::Streams::kicks, gg::deliver_kicks);
}

GG_API gg_status gg_measure_feed_sample(gg_measure* measure, double time, const double* positions,
                                        const double* velocities, int64_t length) {
    return guard_measure(measure, "gg_measure_feed_sample", [&]() -> Failure {
        const char* fn = "gg_measure_feed_sample";
        Failure f = check_fed(measure, fn);
        if (f.status != GG_OK) return f;
        if (!positions || !velocities)
            return fail(GG_ERR_NULL_POINTER, std::string(fn) + ": positions and velocities must not be NULL");
        const int64_t want = static_cast<int64_t>(measure->xy.size());
        if (length != want)
            return fail(GG_ERR_ARRAY_LENGTH, std::string(fn) + ": length = " + std::to_string(length) +
                                                 ", the measurement's system needs 2 N = " + std::to_string(want));
        if (!std::isfinite(time)) return fail(GG_ERR_NOT_FINITE, std::string(fn) + ": time is not finite");
        const double box = measure->impl->sim().box;
        for (int64_t k = 0; k < length; ++k) {
            if (!std::isfinite(positions[k]) || !std::isfinite(velocities[k]))
                return fail(GG_ERR_NOT_FINITE, std::string(fn) + ": entry " + std::to_string(k) + " is not finite");
            if (!(positions[k] >= 0 && positions[k] < box))
                return fail(GG_ERR_OUTSIDE_BOX, std::string(fn) + ": positions[" + std::to_string(k) +
                                                    "] is outside [0, L)");
        }
        f = gg::check_speeds(measure->params, velocities, length, std::string(fn) + ": velocities: ");
        if (f.status != GG_OK) return f;
        if (!measure->impl->streams().samples || time < measure->start || time > measure->stop) return ok();
        gg::deliver_sample(measure, time, positions, velocities);
        return ok();
    });
}

GG_API gg_status gg_measure_destroy(gg_measure* measure) {
    if (!measure) return GG_OK;
    return guard_measure(measure, "gg_measure_destroy", [&]() -> Failure {
        Failure f = in_callback(measure, "gg_measure_destroy");
        if (f.status != GG_OK) return f;
        gg::detach_measure(measure);
        delete measure;
        return ok();
    });
}

GG_API gg_status gg_measure_detach(gg_measure* measure) {
    return guard_measure(measure, "gg_measure_detach", [&]() -> Failure {
        Failure f = in_callback(measure, "gg_measure_detach");
        if (f.status != GG_OK) return f;
        gg::detach_measure(measure);
        return ok();
    });
}

GG_API gg_status gg_measure_reset(gg_measure* measure) {
    return guard_measure(measure, "gg_measure_reset", [&]() -> Failure {
        Failure f = in_callback(measure, "gg_measure_reset");
        if (f.status != GG_OK) return f;
        measure->impl->reset();
        measure->callback_time = {};
        measure->cache_valid = false;
        return ok();
    });
}

GG_API gg_status gg_measure_result_count(const gg_measure* measure, int64_t* count) {
    return guard_measure(measure, "gg_measure_result_count", [&]() -> Failure {
        if (!count) return fail(GG_ERR_NULL_POINTER, "gg_measure_result_count: count is NULL");
        *count = static_cast<int64_t>(measure->names.size());
        return ok();
    });
}

GG_API const char* gg_measure_result_name(const gg_measure* measure, int64_t index) {
    if (!measure || index < 0 || index >= static_cast<int64_t>(measure->names.size())) return nullptr;
    return measure->names[static_cast<size_t>(index)].c_str();
}

GG_API gg_status gg_measure_get_result_name(const gg_measure* measure, int64_t index, const char** name) {
    if (name) *name = nullptr;
    return guard_measure(measure, "gg_measure_get_result_name", [&]() -> Failure {
        if (!name) return fail(GG_ERR_NULL_POINTER, "gg_measure_get_result_name: name is NULL");
        const int64_t n = static_cast<int64_t>(measure->names.size());
        if (index < 0 || index >= n)
            return fail(GG_ERR_OUT_OF_RANGE, "gg_measure_get_result_name: index = " + std::to_string(index) +
                                                 " is outside [0, " + std::to_string(n) + ")");
        *name = measure->names[static_cast<size_t>(index)].c_str();
        return ok();
    });
}

GG_API gg_status gg_measure_get(const gg_measure* measure, const char* name, double* out,
                                int64_t capacity, int64_t* length) {
    return guard_measure(measure, "gg_measure_get", [&]() -> Failure {
        if (!name || !length)
            return fail(GG_ERR_NULL_POINTER, std::string("gg_measure_get: ") + (name ? "length" : "name") + " is NULL");
        Failure f;
        const gg::measure::Result* r = lookup(measure, name, f);
        if (!r) return f;
        const int64_t n = static_cast<int64_t>(r->values.size());
        *length = n;
        if (!out) return ok();
        if (capacity < n)
            return fail(GG_ERR_ARRAY_LENGTH, std::string("gg_measure_get: \"") + name + "\" has " +
                                                 std::to_string(n) + " values, capacity is " +
                                                 std::to_string(capacity));
        std::copy(r->values.begin(), r->values.end(), out);
        return ok();
    });
}

GG_API gg_status gg_measure_get_scalar(const gg_measure* measure, const char* name, double* value) {
    return guard_measure(measure, "gg_measure_get_scalar", [&]() -> Failure {
        if (!name || !value)
            return fail(GG_ERR_NULL_POINTER, std::string("gg_measure_get_scalar: ") + (name ? "value" : "name") + " is NULL");
        Failure f;
        const gg::measure::Result* r = lookup(measure, name, f);
        if (!r) return f;
        if (r->values.size() != 1)
            return fail(GG_ERR_ARRAY_LENGTH, std::string("gg_measure_get_scalar: \"") + name + "\" has " +
                                                 std::to_string(r->values.size()) +
                                                 " values; read it with gg_measure_get()");
        *value = r->values[0];
        return ok();
    });
}

GG_API gg_status gg_measure_set_baseline(gg_measure* measure, const gg_measure* baseline) {
    return guard_measure(measure, "gg_measure_set_baseline", [&]() -> Failure {
        Failure f = in_callback(measure, "gg_measure_set_baseline");
        if (f.status != GG_OK) return f;
        f = measure->impl->set_baseline(baseline ? baseline->impl.get() : nullptr);
        if (f.failed()) return fail(f.status, std::string("gg_measure_set_baseline: ") + f.message);
        measure->cache_valid = false;
        return ok();
    });
}

}  // extern "C"
