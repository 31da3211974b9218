// SPDX-License-Identifier: GPL-3.0-or-later
// The groups of one window (parallel/window_groups.hpp) of a live
// simulation, seen through the public C API only: the state read at the
// window's start, its collisions logged by an observer and attributed post
// hoc to the groups. Shared by tests/internal/test_window_groups_engine.cpp
// (every collision within one group) and bench/bench_groups.cpp (the sizes
// and shares). C++; no engine internals.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "granulargas/granulargas.h"
#include "parallel/window_groups.hpp"

namespace probe {

// A simulation's disks now, as form_window_groups reads them.
struct State {
    int32_t n = 0;
    double L = 1.0;
    std::vector<gg::Vec> r, v;
    std::vector<double> mass, radius, erot;  // per disk
    double largest_radius = 0.0;
    gg::parallel::WindowDisks disks() const {
        gg::parallel::WindowDisks d;
        d.n = n;
        d.box_length = L;
        d.r = r.data();
        d.v = v.data();
        d.mass = mass.data();
        d.radius = radius.data();
        d.rotational_energy = erot.data();
        d.largest_radius = largest_radius;
        return d;
    }
};

// False if any call fails. Species give each disk's mass and radius; rough
// disks (tangential restitution > -1) their rotational energy (1/2) q m a^2 w^2.
inline bool read_state(const gg_sim* sim, State& s) {
    gg_config c;
    gg_config_default(&c, sizeof c);
    int32_t species_count = 0;
    if (gg_sim_get_config(sim, &c) != GG_OK || gg_sim_get_species_count(sim, &species_count) != GG_OK) return false;
    s.n = static_cast<int32_t>(c.n_particles);
    s.L = c.box_length;
    const auto n = static_cast<size_t>(s.n);
    std::vector<double> xy(2 * n), vxy(2 * n), w(n, 0.0);
    std::vector<int32_t> species(n, 0);
    if (gg_sim_get_positions(sim, xy.data(), 2 * s.n) != GG_OK ||
        gg_sim_get_velocities(sim, GG_FRAME_LAB, vxy.data(), 2 * s.n) != GG_OK ||
        gg_sim_get_species(sim, species.data(), s.n) != GG_OK)
        return false;
    if (c.tangential_restitution != -1.0 && gg_sim_get_angular_velocities(sim, w.data(), s.n) != GG_OK) return false;
    std::vector<gg_species_info> info(static_cast<size_t>(species_count));
    for (int32_t k = 0; k < species_count; ++k) {
        gg_species_info_init(&info[static_cast<size_t>(k)], sizeof(gg_species_info));
        if (gg_sim_get_species_info(sim, k, &info[static_cast<size_t>(k)]) != GG_OK) return false;
    }
    s.r.resize(n);
    s.v.resize(n);
    s.mass.resize(n);
    s.radius.resize(n);
    s.erot.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const gg_species_info& k = info[static_cast<size_t>(species[i])];
        s.r[i][0] = xy[2 * i];
        s.r[i][1] = xy[2 * i + 1];
        s.v[i][0] = vxy[2 * i];
        s.v[i][1] = vxy[2 * i + 1];
        s.mass[i] = k.mass;
        s.radius[i] = 0.5 * k.diameter;
        s.largest_radius = std::max(s.largest_radius, s.radius[i]);
        s.erot[i] = 0.5 * k.inertia * k.mass * s.radius[i] * s.radius[i] * w[i] * w[i];
    }
    return true;
}

// The collisions of a span, by disk pair, and their times.
struct Log {
    std::vector<std::pair<int64_t, int64_t>> pairs;
    std::vector<double> times;
};
inline int32_t log_collisions(void* user, const gg_sim*, const gg_collision_event* e, int64_t count) {
    auto* log = static_cast<Log*>(user);
    for (int64_t k = 0; k < count; ++k) {
        log->pairs.emplace_back(e[k].i, e[k].j);
        log->times.push_back(e[k].time);
    }
    return GG_CONTINUE;
}
// Registers log_collisions, batched (the cost of a call per event left out).
inline bool observe(gg_sim* sim, Log* log, gg_observer_id* id) {
    gg_observer_def def;
    gg_observer_def_default(&def, sizeof def);
    def.user_data = log;
    def.batch_size = 4096;
    return gg_sim_observe_collisions(sim, &def, log_collisions, id) == GG_OK;
}

// A span's collisions by group: `across` counts those between two groups
// (none when the groups are valid).
struct Attribution {
    int64_t collisions = 0, across = 0;
    std::vector<int64_t> per_group;
    int64_t most() const {
        int64_t m = 0;
        for (int64_t c : per_group) m = c > m ? c : m;
        return m;
    }
};
// Only the collisions before `until`, if given.
inline Attribution attribute(const Log& log, const gg::parallel::WindowGroups& g,
                             double until = std::numeric_limits<double>::infinity()) {
    Attribution a;
    a.per_group.assign(g.group_size.size(), 0);
    for (size_t k = 0; k < log.pairs.size(); ++k) {
        if (!(log.times[k] < until)) continue;
        const auto& p = log.pairs[k];
        const int32_t gi = g.group_of[static_cast<size_t>(p.first)], gj = g.group_of[static_cast<size_t>(p.second)];
        ++a.collisions;
        if (gi != gj) ++a.across;
        else ++a.per_group[static_cast<size_t>(gi)];
    }
    return a;
}

}  // namespace probe
