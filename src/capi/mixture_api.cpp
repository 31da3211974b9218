// SPDX-License-Identifier: GPL-3.0-or-later
// The C shims for mixtures, rough disks and restitution laws: creating a
// mixture, its species, the pairs' restitutions, the spins, the host's
// restitution law. The physics is the engine's (engine/engine_general.cpp).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "capi/error_state.hpp"
#include "capi/sim_create.hpp"
#include "capi/sim_handle.hpp"
#include "capi/struct_sizes.hpp"
#include "collision/restitution_law.hpp"
#include "config/mixture.hpp"

namespace {

using gg::fail;
using gg::Failure;
using gg::guard_sim;
using gg::ok;

Failure check_species(const gg_sim* sim, int32_t s, const char* name, const std::string& fn) {
    const int32_t count = sim->engine.kinds().count();
    if (s < 0 || s >= count)
        return fail(GG_ERR_OUT_OF_RANGE,
                    fn + name + " = " + std::to_string(s) + " is not a species in [0, " + std::to_string(count) + ")",
                    name);
    return ok();
}

Failure check_n(const gg_sim* sim, int64_t length, const std::string& fn) {
    if (length != sim->engine.size())
        return fail(GG_ERR_ARRAY_LENGTH,
                    fn + "length = " + std::to_string(length) + " but the simulation needs N = " +
                        std::to_string(sim->engine.size()));
    return ok();
}

}  // namespace

extern "C" {

GG_API gg_status gg_mixture_default(gg_mixture* mixture, uint32_t struct_size) {
    return gg::guard(nullptr, [&]() -> Failure {
        if (!mixture) return fail(GG_ERR_NULL_POINTER, "gg_mixture_default: mixture is NULL");
        Failure f = gg::check_size<gg_mixture>(struct_size, "gg_mixture_default: struct_size");
        if (f.failed()) return f;
        gg_mixture m;
        gg::fill_default_mixture(m);
        gg::narrow(mixture, struct_size, m);
        return ok();
    });
}

GG_API gg_status gg_sim_create_mixture(const gg_config* config, const gg_mixture* mixture, gg_sim** out) {
    if (out) *out = nullptr;
    return gg::guard(nullptr, [&]() -> Failure {
        const std::string fn = "gg_sim_create_mixture: ";
        if (!out || !config || !mixture)
            return fail(GG_ERR_NULL_POINTER, fn + "config, mixture and out must not be NULL");
        Failure f = gg::check_size<gg_config>(config->struct_size, fn + "config->struct_size");
        if (f.failed()) return f;
        f = gg::check_size<gg_mixture>(mixture->struct_size, fn + "mixture->struct_size");
        if (f.failed()) return f;
        gg_config defaults;
        gg::fill_default_config(defaults);
        gg_mixture mixture_defaults;
        gg::fill_default_mixture(mixture_defaults);
        const gg_config c = gg::widen(*config, defaults);
        const gg_mixture m = gg::widen(*mixture, mixture_defaults);
        std::unique_ptr<gg_sim> sim;
        f = gg::build_sim(c, &m, sim);
        if (f.failed()) return gg::prefixed(f, fn);
        *out = sim.release();
        return ok();
    });
}

GG_API gg_status gg_sim_get_species_count(const gg_sim* sim, int32_t* count) {
    return guard_sim(sim, "gg_sim_get_species_count", [&]() -> Failure {
        if (!count) return fail(GG_ERR_NULL_POINTER, "gg_sim_get_species_count: count is NULL");
        *count = sim->engine.kinds().count();
        return ok();
    });
}

GG_API gg_status gg_sim_get_species(const gg_sim* sim, int32_t* species, int64_t length) {
    return guard_sim(sim, "gg_sim_get_species", [&]() -> Failure {
        const std::string fn = "gg_sim_get_species: ";
        if (!species) return fail(GG_ERR_NULL_POINTER, fn + "species is NULL");
        Failure f = check_n(sim, length, fn);
        if (f.failed()) return f;
        for (int32_t i = 0; i < sim->engine.size(); ++i) species[i] = sim->engine.species(i);
        return ok();
    });
}

GG_API gg_status gg_species_info_init(gg_species_info* info, uint32_t struct_size) {
    return gg::guard(nullptr, [&]() -> Failure {
        if (!info) return fail(GG_ERR_NULL_POINTER, "gg_species_info_init: info is NULL");
        Failure f = gg::check_size<gg_species_info>(struct_size, "gg_species_info_init: struct_size");
        if (f.failed()) return f;
        gg::narrow(info, struct_size, gg_species_info{});
        return ok();
    });
}

GG_API gg_status gg_sim_get_species_info(const gg_sim* sim, int32_t s, gg_species_info* out) {
    return guard_sim(sim, "gg_sim_get_species_info", [&]() -> Failure {
        const std::string fn = "gg_sim_get_species_info: ";
        if (!out) return fail(GG_ERR_NULL_POINTER, fn + "out is NULL");
        Failure f = gg::check_size<gg_species_info>(out->struct_size, fn + "out->struct_size");
        if (f.failed()) return f;
        f = check_species(sim, s, "s", fn);
        if (f.failed()) return f;
        const gg::DiskKinds::Kind& k = sim->engine.kinds().kind(s);
        gg_species_info info{};
        info.struct_size = sizeof info;
        for (int32_t i = 0; i < sim->engine.size(); ++i) info.count += sim->engine.species(i) == s ? 1 : 0;
        info.diameter = 2.0 * k.radius;
        info.mass = k.mass;
        info.inertia = k.inertia;
        info.kick_amplitude = k.amplitude;
        gg::narrow(out, out->struct_size, info);
        return ok();
    });
}

GG_API gg_status gg_sim_get_pair_restitution(const gg_sim* sim, int32_t a, int32_t b, double* restitution) {
    return guard_sim(sim, "gg_sim_get_pair_restitution", [&]() -> Failure {
        const std::string fn = "gg_sim_get_pair_restitution: ";
        if (!restitution) return fail(GG_ERR_NULL_POINTER, fn + "restitution is NULL");
        Failure f = gg::first_failure({check_species(sim, a, "a", fn), check_species(sim, b, "b", fn)});
        if (f.failed()) return f;
        const gg::EngineParams& p = sim->engine.params();
        *restitution = p.mixture.empty() ? p.model.restitution : p.mixture.pair_restitution(a, b, p.model.restitution);
        return ok();
    });
}

GG_API gg_status gg_sim_set_pair_restitution(gg_sim* sim, int32_t a, int32_t b, double restitution) {
    return guard_sim(sim, "gg_sim_set_pair_restitution", [&]() -> Failure {
        const std::string fn = "gg_sim_set_pair_restitution: ";
        if (sim->observers.in_callback()) return gg::in_callback("gg_sim_set_pair_restitution");
        Failure f = gg::first_failure({check_species(sim, a, "a", fn), check_species(sim, b, "b", fn)});
        if (f.failed()) return f;
        if (std::isinf(restitution))
            return fail(GG_ERR_NOT_FINITE, fn + "restitution is infinite (NaN: follow the model's)", "restitution");
        if (!std::isnan(restitution) && !(restitution >= 0.0 && restitution <= 1.0))
            return fail(GG_ERR_OUT_OF_RANGE, fn + "restitution = " + std::to_string(restitution) + " is outside [0, 1]",
                        "restitution");
        if (sim->engine.params().mixture.empty()) {
            gg::CollisionModel m = sim->engine.params().model;
            if (std::isnan(restitution)) return ok();  // the one pair follows the model already
            m.restitution = restitution;
            sim->engine.set_collision_model(m);
            return ok();
        }
        sim->engine.set_pair_restitution(a, b, restitution);
        return ok();
    });
}

GG_API gg_status gg_sim_get_angular_velocities(const gg_sim* sim, double* w, int64_t length) {
    return guard_sim(sim, "gg_sim_get_angular_velocities", [&]() -> Failure {
        const std::string fn = "gg_sim_get_angular_velocities: ";
        if (!w) return fail(GG_ERR_NULL_POINTER, fn + "w is NULL");
        Failure f = check_n(sim, length, fn);
        if (f.failed()) return f;
        for (int32_t i = 0; i < sim->engine.size(); ++i) w[i] = sim->engine.spin(i);
        return ok();
    });
}

GG_API gg_status gg_sim_set_angular_velocities(gg_sim* sim, const double* w, int64_t length) {
    return guard_sim(sim, "gg_sim_set_angular_velocities", [&]() -> Failure {
        const std::string fn = "gg_sim_set_angular_velocities: ";
        if (sim->observers.in_callback()) return gg::in_callback("gg_sim_set_angular_velocities");
        if (!w) return fail(GG_ERR_NULL_POINTER, fn + "w is NULL");
        Failure f = check_n(sim, length, fn);
        if (f.failed()) return f;
        const gg::Engine& e = sim->engine;
        std::vector<double> spins(static_cast<size_t>(length));
        for (int32_t i = 0; i < e.size(); ++i) {
            if (!std::isfinite(w[i]))
                return fail(GG_ERR_NOT_FINITE, fn + "w[" + std::to_string(i) + "] is not finite");
            const gg::DiskKinds::Kind& k = e.kinds().kind(e.species(i));
            const double inertia = k.inertia * k.mass * k.radius * k.radius;
            if (!(inertia * w[i] * w[i] * e.size() <= GG_MAGNITUDE_LIMIT))
                return fail(GG_ERR_OUT_OF_RANGE, fn + "w[" + std::to_string(i) + "] = " + std::to_string(w[i]) +
                                                     ": I w^2 N exceeds GG_MAGNITUDE_LIMIT (energies would overflow)");
            spins[static_cast<size_t>(i)] = w[i];
        }
        sim->engine.set_spins(spins);
        return ok();
    });
}

GG_API gg_status gg_sim_set_restitution_callback(gg_sim* sim, gg_restitution_callback callback, void* user_data) {
    return guard_sim(sim, "gg_sim_set_restitution_callback", [&]() -> Failure {
        if (sim->observers.in_callback()) return gg::in_callback("gg_sim_set_restitution_callback");
        sim->restitution.set(callback, user_data);
        sim->engine.set_restitution_hook(callback ? &sim->restitution : nullptr);
        return ok();
    });
}

GG_API double gg_viscoelastic_restitution(double normal_speed, double delta) {
    if (!(normal_speed >= 0.0) || !(delta >= 0.0) || !std::isfinite(normal_speed) || !std::isfinite(delta))
        return std::nan("");
    return gg::viscoelastic_restitution(normal_speed, delta);
}

}  // extern "C"
