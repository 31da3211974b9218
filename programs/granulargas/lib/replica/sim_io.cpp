// SPDX-License-Identifier: GPL-3.0-or-later
#include "replica/sim_io.hpp"

#include <cstring>

#include "base/state_file.hpp"
#include "scene/species.hpp"

namespace ggp {

void check(gg_status st, const std::string& what, const gg_sim* sim) {
    if (st == GG_OK) return;
    throw ReplicaFailure(what + ": " + gg_status_string(st) + ": " + (sim ? gg_sim_last_error(sim) : gg_last_error()));
}

Counters read_counters(const gg_sim* sim, double t0) {
    gg_stats s;
    std::memset(&s, 0, sizeof s);
    s.struct_size = sizeof s;
    check(gg_sim_get_stats(sim, &s), "gg_sim_get_stats", sim);
    Counters c;
    c.t0 = t0;
    c.time = s.time;
    c.collisions = s.collisions;
    c.kicks = s.kicks;
    c.events = s.events;
    c.roundoff_contacts = s.roundoff_contacts;
    c.stale_events = s.stale_events;
    c.cell_crossings = s.cell_crossings;
    c.kinetic_energy = s.kinetic_energy;
    c.kinetic_energy_com = s.kinetic_energy_com;
    c.initial_kinetic_energy = s.initial_kinetic_energy;
    c.energy_injected = s.energy_injected;
    c.energy_dissipated = s.energy_dissipated;
    c.rotational_energy = s.rotational_energy;
    c.wall_collisions = s.wall_collisions;
    c.energy_dissipated_walls = s.energy_dissipated_walls;
    c.energy_injected_walls = s.energy_injected_walls;
    c.potential_energy = s.potential_energy;
    return c;
}

// Every result of a measurement, read with the library's getters.
MeasureResult read_results(const gg_measure* m, const MeasureSpec& spec) {
    MeasureResult r;
    r.name = spec.name;
    r.kind = spec.kind;
    int64_t count = 0;
    check(gg_measure_result_count(m, &count), "gg_measure_result_count");
    for (int64_t i = 0; i < count; ++i) {
        const char* name = gg_measure_result_name(m, i);
        if (!name) continue;
        const std::string n(name);
        if (!spec.keeps(n)) continue;
        int64_t len = 0;
        gg_status st = gg_measure_get(m, name, nullptr, 0, &len);
        if (st != GG_OK && st != GG_ERR_ARRAY_LENGTH) {
            r.unavailable[n] = gg_last_error();
            r.order.push_back(n);
            continue;
        }
        std::vector<double> v(static_cast<size_t>(len));
        st = gg_measure_get(m, name, v.data(), len, &len);
        if (st != GG_OK) {
            r.unavailable[n] = gg_last_error();
        } else if (n == "callback_seconds") {
            r.callback_seconds = v.empty() ? 0 : v[0];
            continue;  // wall time: kept apart from the results
        } else {
            r.values[n] = std::move(v);
        }
        r.order.push_back(n);
    }
    return r;
}

namespace {

// Adds the imposed flow gamma_dot (y - L/2) to every x velocity: a sheared
// scene then starts in its uniform shear flow instead of building it by
// viscous diffusion from the boundary (a time of order L^2 / viscosity).
void add_shear_flow(gg_sim* sim, const gg_config& c) {
    const size_t n = 2 * static_cast<size_t>(c.n_particles);
    std::vector<double> r(n), v(n);
    check(gg_sim_get_positions(sim, r.data(), static_cast<int64_t>(n)), "reading the positions", sim);
    check(gg_sim_get_velocities(sim, GG_FRAME_LAB, v.data(), static_cast<int64_t>(n)), "reading the velocities", sim);
    for (size_t i = 0; i < n / 2; ++i) v[2 * i] += c.shear_rate * (r[2 * i + 1] - 0.5 * c.box_length);
    check(gg_sim_set_velocities(sim, v.data(), static_cast<int64_t>(n)), "shear.initial_flow", sim);
}

}  // namespace

gg_sim* create_initial(const Scene& sc, uint64_t seed) {
    gg_sim* sim = nullptr;
    if (!sc.checkpoint_file.empty()) {
        check(gg_sim_load_file(sc.resolve(sc.checkpoint_file).c_str(), &sim), "loading initial.checkpoint " +
                                                                                   sc.resolve(sc.checkpoint_file));
        return sim;
    }
    gg_config c = sc.config;
    c.seed = seed;
    c.init_positions = sc.positions == "square_lattice" ? GG_INIT_SQUARE_LATTICE
                       : sc.positions == "random"       ? GG_INIT_RANDOM
                       : sc.positions == "compressed"   ? GG_INIT_COMPRESSED
                                                        : GG_INIT_HEX_LATTICE;  // hex also under a file's positions
    c.init_velocities = sc.velocities == "maxwell" ? GG_INIT_MAXWELL : GG_INIT_AT_REST;
    if (sc.species.empty()) {
        check(gg_sim_create(&c, &sim), "creating the simulation");
    } else {
        const MixtureArrays mix(sc);
        const gg_status st = gg_sim_create_mixture(&c, &mix.mixture, &sim);
        if (st != GG_OK) {
            const std::string field = gg_last_error_field();
            std::string key = species_key_of_field(field);
            // The largest species' size against the box: the diameter unit and the species' diameters.
            if (field == "diameter" || field == "area_fraction") key = "diameter, with system." + field;
            check(st, "creating the mixture" + (key.empty() ? std::string() : " (species." + key + ")"));
        }
    }
    SimPtr guard;
    guard.p = sim;
    if (sc.positions == "file" || sc.velocities == "file") {
        std::vector<double> xy, v, w;
        read_state_file(sc.resolve(sc.state_file), c.n_particles, sc.velocities == "file", xy, v, w);
        const int64_t len = 2 * c.n_particles;
        if (sc.positions == "file") check(gg_sim_set_positions(sim, xy.data(), len), "initial.file positions", sim);
        if (sc.velocities == "file") check(gg_sim_set_velocities(sim, v.data(), len), "initial.file velocities", sim);
        if (!w.empty()) check(gg_sim_set_angular_velocities(sim, w.data(), c.n_particles), "initial.file spins", sim);
    }
    if (sheared(sc) && sc.shear_initial_flow && sc.velocities != "file") add_shear_flow(sim, c);
    guard.p = nullptr;
    return sim;
}

std::vector<unsigned char> state_bytes(const gg_sim* sim) {
    int64_t size = 0;
    check(gg_sim_checkpoint_size(sim, &size), "gg_sim_checkpoint_size", sim);
    std::vector<unsigned char> b(static_cast<size_t>(size));
    int64_t written = 0;
    check(gg_sim_save_buffer(sim, b.data(), size, &written), "gg_sim_save_buffer", sim);
    b.resize(static_cast<size_t>(written));
    return b;
}

gg_config read_config(const gg_sim* sim) {
    gg_config c;
    c.struct_size = sizeof c;
    check(gg_sim_get_config(sim, &c), "gg_sim_get_config", sim);
    return c;
}

}  // namespace ggp
