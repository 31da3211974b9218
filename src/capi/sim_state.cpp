// SPDX-License-Identifier: GPL-3.0-or-later
// The C shims for a gg_sim's state: positions and velocities in and out,
// disks by range, and the check of a state (lengths, finiteness, the box,
// overlaps). sim.cpp holds creation, advances and the collision model.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "capi/error_state.hpp"
#include "capi/sim_create.hpp"
#include "capi/sim_handle.hpp"
#include "config/config.hpp"
#include "engine/engine.hpp"
#include "init/initial_state.hpp"

namespace {

using gg::fail;
using gg::guard_sim;
using gg::Failure;
using gg::ok;
using gg::Vec;

Failure check_length(const gg_sim* sim, int64_t length, const char* fn) {
    const int64_t want = 2 * static_cast<int64_t>(sim->engine.size());
    if (length != want)
        return fail(GG_ERR_ARRAY_LENGTH, std::string(fn) + ": length = " + std::to_string(length) +
                                             " but the simulation needs 2 N = " + std::to_string(want));
    return ok();
}

Failure read_vectors(const double* a, int64_t length, std::vector<Vec>& out, const char* fn,
                     const char* what) {
    out.resize(static_cast<size_t>(length / 2));
    for (int64_t k = 0; k < length; ++k) {
        if (!std::isfinite(a[k]))
            return fail(GG_ERR_NOT_FINITE, std::string(fn) + ": " + what + "[" + std::to_string(k) +
                                               "] (disk " + std::to_string(k / 2) +
                                               ") is not finite");
        out[static_cast<size_t>(k / 2)][static_cast<int>(k % 2)] = a[k];
    }
    return ok();
}

// t: the time the positions are for; shear_offset: a sheared box's offset of
// its images then (0 unsheared).
Failure validate_positions(const gg::EngineParams& p, const std::vector<Vec>& r, const char* fn, double t,
                           double shear_offset) {
    for (size_t i = 0; i < r.size(); ++i)
        for (int d = 0; d < gg::kDim; ++d)
            if (!(r[i][d] >= 0.0 && r[i][d] < p.box_length))
                return fail(GG_ERR_OUTSIDE_BOX, std::string(fn) + ": disk " + std::to_string(i) +
                                                    " coordinate " + std::to_string(d) + " = " +
                                                    std::to_string(r[i][d]) + " is outside [0, " +
                                                    std::to_string(p.box_length) + ")");
    if (p.boundary.any_wall()) {
        const std::vector<double> d = !p.mixture.empty()
                                          ? p.mixture.by_disk([](const gg::Species& s) { return s.diameter; })
                                          : std::vector<double>(r.size(), p.diameter);
        const int32_t k = gg::find_wall_overlap(p.box_length, d, r, gg::wall_band(p.boundary, t), GG_OVERLAP_TOLERANCE);
        if (k >= 0)
            return fail(GG_ERR_OVERLAP, std::string(fn) + ": disk " + std::to_string(k) + " at (" +
                                            std::to_string(r[static_cast<size_t>(k)][0]) + ", " +
                                            std::to_string(r[static_cast<size_t>(k)][1]) +
                                            ") overlaps a wall (its centre must be a radius from each wall)");
    }
    if (!p.mixture.empty()) {
        const std::vector<double> d = p.mixture.by_disk([](const gg::Species& s) { return s.diameter; });
        const gg::OverlapPair o = gg::find_overlap_sized(p.box_length, d, r, GG_OVERLAP_TOLERANCE, shear_offset);
        if (o.i >= 0)
            return fail(GG_ERR_OVERLAP, std::string(fn) + ": disks " + std::to_string(o.i) + " and " +
                                            std::to_string(o.j) + " are " + std::to_string(o.distance) +
                                            " apart, closer than their contact distance " +
                                            std::to_string(0.5 * (d[static_cast<size_t>(o.i)] + d[static_cast<size_t>(o.j)])));
        return ok();
    }
    const gg::OverlapPair o = gg::find_overlap(p.box_length, p.diameter, r, GG_OVERLAP_TOLERANCE, shear_offset);
    if (o.i >= 0)
        return fail(GG_ERR_OVERLAP, std::string(fn) + ": disks " + std::to_string(o.i) + " and " +
                                        std::to_string(o.j) + " are " + std::to_string(o.distance) +
                                        " apart, closer than the diameter " +
                                        std::to_string(p.diameter));
    return ok();
}

}  // namespace

extern "C" {

GG_API gg_status gg_sim_get_positions(const gg_sim* sim, double* xy, int64_t length) {
    return guard_sim(sim, "gg_sim_get_positions", [&]() -> Failure {
        if (!xy) return fail(GG_ERR_NULL_POINTER, "gg_sim_get_positions: xy is NULL");
        Failure f = check_length(sim, length, "gg_sim_get_positions");
        if (f.status != GG_OK) return f;
        const double L = sim->engine.params().box_length;
        for (int32_t i = 0; i < sim->engine.size(); ++i) {
            const Vec r = sim->engine.position_now(i);
            xy[2 * i] = gg::wrap_coordinate(r[0], L);
            xy[2 * i + 1] = gg::wrap_coordinate(r[1], L);
        }
        return ok();
    });
}

GG_API gg_status gg_sim_get_velocities(const gg_sim* sim, int32_t frame, double* v, int64_t length) {
    return guard_sim(sim, "gg_sim_get_velocities", [&]() -> Failure {
        if (!v) return fail(GG_ERR_NULL_POINTER, "gg_sim_get_velocities: v is NULL");
        if (frame != GG_FRAME_LAB && frame != GG_FRAME_COM)
            return fail(GG_ERR_OUT_OF_RANGE, "gg_sim_get_velocities: frame = " + std::to_string(frame) +
                                                 " is neither GG_FRAME_LAB nor GG_FRAME_COM");
        Failure f = check_length(sim, length, "gg_sim_get_velocities");
        if (f.status != GG_OK) return f;
        const Vec shift = frame == GG_FRAME_COM ? sim->engine.mean_velocity() : Vec{};
        for (int32_t i = 0; i < sim->engine.size(); ++i) {
            const Vec w = sim->engine.velocity(i) - shift;
            v[2 * i] = w[0];
            v[2 * i + 1] = w[1];
        }
        return ok();
    });
}

GG_API gg_status gg_sim_get_disks(const gg_sim* sim, int64_t first, int64_t count, int32_t frame,
                                  double* xy, double* v, int64_t length) {
    return guard_sim(sim, "gg_sim_get_disks", [&]() -> Failure {
        const char* fn = "gg_sim_get_disks: ";
        if (!xy && !v) return fail(GG_ERR_NULL_POINTER, std::string(fn) + "xy and v are both NULL");
        const int64_t n = sim->engine.size();
        if (first < 0 || count < 0 || first > n || count > n - first)
            return fail(GG_ERR_OUT_OF_RANGE, std::string(fn) + "disks [" + std::to_string(first) + ", " +
                                                 std::to_string(first) + " + " + std::to_string(count) +
                                                 ") are not within [0, N = " + std::to_string(n) + ")");
        if (frame != GG_FRAME_LAB && frame != GG_FRAME_COM)
            return fail(GG_ERR_OUT_OF_RANGE, std::string(fn) + "frame = " + std::to_string(frame) +
                                                 " is neither GG_FRAME_LAB nor GG_FRAME_COM");
        if (length != 2 * count)
            return fail(GG_ERR_ARRAY_LENGTH, std::string(fn) + "length = " + std::to_string(length) +
                                                 " but 2 count = " + std::to_string(2 * count));
        const double L = sim->engine.params().box_length;
        const Vec shift = v && frame == GG_FRAME_COM ? sim->engine.mean_velocity() : Vec{};
        for (int64_t k = 0; k < count; ++k) {
            const int32_t i = static_cast<int32_t>(first + k);
            if (xy) {
                const Vec r = sim->engine.position_now(i);
                xy[2 * k] = gg::wrap_coordinate(r[0], L);
                xy[2 * k + 1] = gg::wrap_coordinate(r[1], L);
            }
            if (v) {
                const Vec w = sim->engine.velocity(i) - shift;
                v[2 * k] = w[0];
                v[2 * k + 1] = w[1];
            }
        }
        return ok();
    });
}

GG_API gg_status gg_sim_set_positions(gg_sim* sim, const double* xy, int64_t length) {
    return guard_sim(sim, "gg_sim_set_positions", [&]() -> Failure {
        const char* fn = "gg_sim_set_positions";
        if (sim->observers.in_callback()) return gg::in_callback(fn);
        if (!xy) return fail(GG_ERR_NULL_POINTER, "gg_sim_set_positions: xy is NULL");
        Failure f = check_length(sim, length, fn);
        if (f.status != GG_OK) return f;
        std::vector<Vec> r;
        f = read_vectors(xy, length, r, fn, "xy");
        if (f.status != GG_OK) return f;
        f = validate_positions(sim->engine.params(), r, fn, sim->engine.time(), sim->engine.shear_offset());
        if (f.status != GG_OK) return f;
        sim->engine.set_positions(r);
        return ok();
    });
}

GG_API gg_status gg_sim_set_velocities(gg_sim* sim, const double* v, int64_t length) {
    return guard_sim(sim, "gg_sim_set_velocities", [&]() -> Failure {
        const char* fn = "gg_sim_set_velocities";
        if (sim->observers.in_callback()) return gg::in_callback(fn);
        if (!v) return fail(GG_ERR_NULL_POINTER, "gg_sim_set_velocities: v is NULL");
        Failure f = check_length(sim, length, fn);
        if (f.status != GG_OK) return f;
        std::vector<Vec> w;
        f = read_vectors(v, length, w, fn, "v");
        if (f.status != GG_OK) return f;
        f = gg::check_speeds(sim->engine.params(), v, length, std::string(fn) + ": ");
        if (f.status != GG_OK) return f;
        sim->engine.set_velocities(w);
        return ok();
    });
}

GG_API gg_status gg_sim_validate(const gg_sim* sim, double* worst_overlap) {
    return guard_sim(sim, "gg_sim_validate", [&]() -> Failure {
        const gg::Engine::Check c = sim->engine.check();
        if (worst_overlap) *worst_overlap = c.worst_overlap;
        if (!c.finite) return fail(GG_ERR_NOT_FINITE, "gg_sim_validate: " + c.message);
        const gg::Engine& e = sim->engine;
        const struct {
            const char* name;
            double value;
        } energies[] = {{"kinetic energy", e.kinetic_energy()},
                        {"injected energy", e.energy_injected()},
                        {"dissipated energy", e.energy_dissipated()}};
        for (const auto& en : energies)
            if (!std::isfinite(en.value))
                return fail(GG_ERR_NOT_FINITE, std::string("gg_sim_validate: the ") + en.name + " is " +
                                                   std::to_string(en.value));
        if (!c.inside) return fail(GG_ERR_OUTSIDE_BOX, "gg_sim_validate: " + c.message);
        if (c.worst_overlap > GG_OVERLAP_TOLERANCE)
            return fail(GG_ERR_OVERLAP, "gg_sim_validate: worst relative overlap " +
                                            std::to_string(c.worst_overlap) + " exceeds " +
                                            std::to_string(GG_OVERLAP_TOLERANCE));
        return ok();
    });
}

}  // extern "C"
