// SPDX-License-Identifier: GPL-3.0-or-later
#include "replica/records.hpp"

#include <cmath>
#include <utility>

#include "base/atomic_file.hpp"
#include "replica/replica.hpp"

namespace ggp {

nlohmann::ordered_json measure_to_json(const MeasureResult& m, bool arrays) {
    nlohmann::ordered_json j;
    j["name"] = m.name;
    j["kind"] = m.kind;
    j["order"] = m.order;
    nlohmann::ordered_json v = nlohmann::ordered_json::object();
    for (const auto& [name, values] : m.values) {
        if (!arrays && values.size() > 2) continue;
        nlohmann::ordered_json a = nlohmann::ordered_json::array();
        for (double x : values) a.push_back(number(x));
        v[name] = a;
    }
    j["values"] = v;
    j["unavailable"] = m.unavailable;
    j["callback_seconds"] = m.callback_seconds;
    return j;
}

MeasureResult measure_from_json(const nlohmann::ordered_json& j) {
    MeasureResult m;
    m.name = j.at("name").get<std::string>();
    m.kind = j.at("kind").get<std::string>();
    m.order = j.at("order").get<std::vector<std::string>>();
    for (const auto& [name, a] : j.at("values").items()) {
        std::vector<double> v;
        v.reserve(a.size());
        for (const auto& x : a) v.push_back(number_from(x));
        m.values[name] = std::move(v);
    }
    m.unavailable = j.at("unavailable").get<std::map<std::string, std::string>>();
    m.callback_seconds = j.value("callback_seconds", 0.0);
    return m;
}

nlohmann::ordered_json counters_to_json(const Counters& c) {
    nlohmann::ordered_json j = {{"t0", c.t0},
            {"time", c.time},
            {"collisions", c.collisions},
            {"kicks", c.kicks},
            {"events", c.events},
            {"roundoff_contacts", c.roundoff_contacts},
            {"stale_events", c.stale_events},
            {"cell_crossings", c.cell_crossings},
            {"kinetic_energy", c.kinetic_energy},
            {"kinetic_energy_com", c.kinetic_energy_com},
            {"initial_kinetic_energy", c.initial_kinetic_energy},
            {"energy_injected", c.energy_injected},
            {"energy_dissipated", c.energy_dissipated}};
    // Smooth disks have none: their records stay as they were.
    if (c.rotational_energy != 0) j["rotational_energy"] = c.rotational_energy;
    // Nor have periodic scenes walls or gravity.
    if (c.wall_collisions != 0 || c.potential_energy != 0 || c.initial_potential_energy != 0) {
        j["wall_collisions"] = c.wall_collisions;
        j["energy_dissipated_walls"] = c.energy_dissipated_walls;
        j["energy_injected_walls"] = c.energy_injected_walls;
        j["potential_energy"] = c.potential_energy;
        j["initial_potential_energy"] = c.initial_potential_energy;
    }
    return j;
}

Counters counters_from_json(const nlohmann::ordered_json& j) {
    Counters c;
    c.t0 = j.at("t0").get<double>();
    c.time = j.at("time").get<double>();
    c.collisions = j.at("collisions").get<int64_t>();
    c.kicks = j.at("kicks").get<int64_t>();
    c.events = j.at("events").get<int64_t>();
    c.roundoff_contacts = j.at("roundoff_contacts").get<int64_t>();
    c.stale_events = j.at("stale_events").get<int64_t>();
    c.cell_crossings = j.at("cell_crossings").get<int64_t>();
    c.kinetic_energy = j.at("kinetic_energy").get<double>();
    c.kinetic_energy_com = j.at("kinetic_energy_com").get<double>();
    c.initial_kinetic_energy = j.at("initial_kinetic_energy").get<double>();
    c.energy_injected = j.at("energy_injected").get<double>();
    c.energy_dissipated = j.at("energy_dissipated").get<double>();
    c.rotational_energy = j.value("rotational_energy", 0.0);
    c.wall_collisions = j.value("wall_collisions", int64_t{0});
    c.energy_dissipated_walls = j.value("energy_dissipated_walls", 0.0);
    c.energy_injected_walls = j.value("energy_injected_walls", 0.0);
    c.potential_energy = j.value("potential_energy", 0.0);
    c.initial_potential_energy = j.value("initial_potential_energy", 0.0);
    return c;
}

namespace {
// The walls' and gravity's fields of gg_config (since 0.4), by name.
const std::pair<const char*, int32_t gg_config::*> kWallInts[] = {
    {"boundary_x", &gg_config::boundary_x}, {"boundary_y", &gg_config::boundary_y},
    {"vibrating_wall", &gg_config::vibrating_wall}, {"vibration_path", &gg_config::vibration_path}};
const std::pair<const char*, double gg_config::*> kWallReals[] = {
    {"wall_restitution", &gg_config::wall_restitution},       {"wall_elastic_speed", &gg_config::wall_elastic_speed},
    {"gravity_x", &gg_config::gravity_x},                     {"gravity_y", &gg_config::gravity_y},
    {"vibration_amplitude", &gg_config::vibration_amplitude}, {"vibration_frequency", &gg_config::vibration_frequency},
    {"vibration_phase", &gg_config::vibration_phase},         {"wall_tangential_restitution", &gg_config::wall_tangential_restitution}};
}  // namespace

nlohmann::ordered_json config_to_json(const gg_config& c) {
    nlohmann::ordered_json j = {{"n_particles", c.n_particles},         {"box_length", c.box_length},
            {"diameter", c.diameter},               {"area_fraction", c.area_fraction},
            {"mass", c.mass},                       {"restitution", c.restitution},
            {"rotation_max", c.rotation_max},       {"rotation_policy", c.rotation_policy},
            {"drive", c.drive},                     {"kick_period", c.kick_period},
            {"kick_amplitude", c.kick_amplitude},   {"kick_distribution", c.kick_distribution},
            {"com_policy", c.com_policy},           {"init_positions", c.init_positions},
            {"init_velocities", c.init_velocities}, {"init_kT", c.init_kT},
            {"seed", c.seed},                       {"tc_time", c.tc_time}};
    // Periodic scenes' records stay as they were.
    if (has_walls_or_gravity(c)) {
        for (const auto& [name, field] : kWallInts) j[name] = c.*field;
        for (const auto& [name, field] : kWallReals) j[name] = c.*field;
    }
    if (c.shear_rate != 0.0) j["shear_rate"] = c.shear_rate;
    if (c.rotation_draws != GG_ROTATION_DRAWS_STREAM) j["rotation_draws"] = c.rotation_draws;
    return j;
}

gg_config config_from_json(const nlohmann::ordered_json& j) {
    gg_config c;
    gg_config_default(&c, sizeof c);
    c.n_particles = j.at("n_particles").get<int64_t>();
    c.box_length = j.at("box_length").get<double>();
    c.diameter = j.at("diameter").get<double>();
    c.area_fraction = j.at("area_fraction").get<double>();
    c.mass = j.at("mass").get<double>();
    c.restitution = j.at("restitution").get<double>();
    c.rotation_max = j.at("rotation_max").get<double>();
    c.rotation_policy = j.at("rotation_policy").get<int32_t>();
    c.drive = j.at("drive").get<int32_t>();
    c.kick_period = j.at("kick_period").get<double>();
    c.kick_amplitude = j.at("kick_amplitude").get<double>();
    c.kick_distribution = j.at("kick_distribution").get<int32_t>();
    c.com_policy = j.at("com_policy").get<int32_t>();
    c.init_positions = j.at("init_positions").get<int32_t>();
    c.init_velocities = j.at("init_velocities").get<int32_t>();
    c.init_kT = j.at("init_kT").get<double>();
    c.seed = j.at("seed").get<uint64_t>();
    c.tc_time = j.at("tc_time").get<double>();
    for (const auto& [name, field] : kWallInts) c.*field = j.value(name, c.*field);
    for (const auto& [name, field] : kWallReals) c.*field = j.value(name, c.*field);
    c.shear_rate = j.value("shear_rate", c.shear_rate);
    c.rotation_draws = j.value("rotation_draws", c.rotation_draws);
    return c;
}

nlohmann::ordered_json replica_to_json(const ReplicaResult& r, bool arrays) {
    nlohmann::ordered_json j;
    j["replica"] = r.replica;
    j["seed"] = r.seed;
    j["status"] = status_name(r.status);
    j["error"] = r.error;
    j["counters"] = counters_to_json(r.counters);
    j["config"] = config_to_json(r.config);
    j["wall_seconds"] = r.wall_seconds;
    j["cpu_seconds"] = r.cpu_seconds;
    j["replayed_time"] = r.replayed_time;
    j["resumed"] = r.resumed;
    nlohmann::ordered_json m = nlohmann::ordered_json::array();
    for (const MeasureResult& x : r.measures) m.push_back(measure_to_json(x, arrays));
    j["measures"] = m;
    return j;
}

ReplicaResult replica_from_json(const nlohmann::ordered_json& j) {
    ReplicaResult r;
    r.replica = j.at("replica").get<int64_t>();
    r.seed = j.at("seed").get<uint64_t>();
    r.status = status_from(j.at("status").get<std::string>());
    r.error = j.at("error").get<std::string>();
    r.counters = counters_from_json(j.at("counters"));
    r.config = config_from_json(j.at("config"));
    r.wall_seconds = j.at("wall_seconds").get<double>();
    r.cpu_seconds = j.value("cpu_seconds", 0.0);
    r.replayed_time = j.at("replayed_time").get<double>();
    r.resumed = j.at("resumed").get<bool>();
    for (const auto& m : j.at("measures")) r.measures.push_back(measure_from_json(m));
    return r;
}

// The replicas' files on disk: their checkpoints and finished results.
std::string checkpoint_dir(const std::string& dir) { return dir + "/checkpoints"; }

bool load_finished_replica(const std::string& dir, int64_t replica, ReplicaResult& out) {
    nlohmann::ordered_json j;
    if (!read_json(checkpoint_dir(dir) + "/replica-" + std::to_string(replica) + ".result.json", j)) return false;
    try {
        out = replica_from_json(j);
    } catch (const std::exception&) {
        return false;
    }
    return out.status == Status::finished;
}

}  // namespace ggp
