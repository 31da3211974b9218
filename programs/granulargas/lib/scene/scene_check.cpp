// SPDX-License-Identifier: GPL-3.0-or-later
// The library's own check of a scene: its configuration and every
// measurement, made without building a state (detached measurements). A
// refusal points at the scene key of the field the library names
// (gg_last_error_field(), not the English message).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <utility>

#include "scene/key_table.hpp"
#include "scene/values.hpp"

namespace ggp {

namespace {

// The scene key of a gg_config field ("system" when there is none).
std::string config_key(const std::string& field) {
    static const std::pair<const char*, const char*> keys[] = {
        {"n_particles", "system.n_particles"},
        {"box_length", "system.box_length"},
        {"area_fraction", "system.area_fraction"},
        {"diameter", "system.diameter"},
        {"mass", "system.mass"},
        {"restitution", "system.restitution"},
        {"rotation_max", "system.rotation_max_degrees"},
        {"rotation_policy", "system.rotation_policy"},
        {"rotation_draws", "system.rotation_draws"},
        {"tc_time", "system.tc_time"},
        {"drive", "drive.kind"},
        {"kick_period", "drive.period"},
        {"kick_amplitude", "drive.amplitude"},
        {"kick_distribution", "drive.distribution"},
        {"com_policy", "drive.com"},
        {"init_positions", "initial.positions"},
        {"init_velocities", "initial.velocities"},
        {"init_kT", "initial.kT"},
        {"seed", "seed"},
        {"tangential_restitution", "collision.tangential_restitution"},
        {"inertia", "collision.inertia"},
        {"restitution_law", "collision.restitution_law"},
        {"viscoelastic_delta", "collision.viscoelastic_delta"},
        {"boundary_x", "walls.x"},
        {"boundary_y", "walls.y"},
        {"wall_restitution", "walls.restitution"},
        {"wall_elastic_speed", "walls.elastic_speed"},
        {"wall_tangential_restitution", "walls.tangential_restitution"},
        {"vibrating_wall", "walls.vibrating"},
        {"vibration_path", "walls.vibration_path"},
        {"vibration_amplitude", "walls.vibration_amplitude"},
        {"vibration_frequency", "walls.vibration_frequency"},
        {"vibration_phase", "walls.vibration_phase"},
        {"gravity_x", "gravity.x"},
        {"gravity_y", "gravity.y"},
        {"shear_rate", "shear.rate"},
    };
    for (const auto& [f, key] : keys)
        if (field == f) return key;
    return "system";
}

// Memory running out is not the scene's fault.
bool refused(gg_status st) {
    if (st == GG_ERR_OUT_OF_MEMORY) throw std::bad_alloc();
    return st != GG_OK;
}

[[noreturn]] void config_refused(const toml::table* table) {
    const std::string msg = gg_last_error();
    const std::string key = config_key(gg_last_error_field());
    const toml::node* n = find_path(table, key);
    fail_at(n ? n->source() : (table ? table->source() : toml::source_region{}), key, msg);
}

[[noreturn]] void measure_refused(const MeasureSpec& spec, size_t i, const toml::table* table) {
    const std::string msg = gg_last_error();
    const std::string field = gg_last_error_field();
    const toml::node* marr_node = table ? table->get("measure") : nullptr;
    const toml::array* marr = marr_node ? marr_node->as_array() : nullptr;
    const toml::table* mt = marr && i < marr->size() ? (*marr)[i].as_table() : nullptr;
    std::string key = "measure[" + std::to_string(i) + "]";
    toml::source_region r = mt ? mt->source() : (table ? table->source() : toml::source_region{});
    // The measurement key of the same name, where the scene set it.
    if (!field.empty() && mt && mt->get(field)) {
        key += "." + field;
        r = mt->get(field)->source();
    }
    fail_at(r, key, "measurement \"" + spec.name + "\": " + msg);
}

// The first name of spec.results that the measurement has no result of,
// with the names it has; "" when there is none.
std::string unknown_result(const gg_measure* m, const MeasureSpec& spec) {
    int64_t count = 0;
    gg_measure_result_count(m, &count);
    std::vector<std::string> names;
    for (int64_t k = 0; k < count; ++k)
        if (const char* n = gg_measure_result_name(m, k)) names.emplace_back(n);
    for (const std::string& r : spec.results)
        if (std::find(names.begin(), names.end(), r) == names.end())
            return "no result named \"" + r + "\"; kind \"" + spec.kind + "\" has " + join(names);
    return "";
}

}  // namespace

void validate_with_library(const Scene& s, const toml::table* table) {
    if (!s.checkpoint_file.empty()) return;  // the checkpoint's configuration is checked when it loads
    gg_measure_def probe;
    gg_measure_def_default(&probe, GG_MEASURE_COLLISION_RATE, sizeof probe);
    gg_measure* m = nullptr;
    if (refused(gg_measure_create_detached(&s.config, &probe, &m))) config_refused(table);
    gg_measure_destroy(m);
    for (size_t i = 0; i < s.measures.size(); ++i) {
        const MeasureSpec& spec = s.measures[i];
        gg_measure_def d = spec.def;
        d.start = NAN;
        d.stop = std::numeric_limits<double>::infinity();
        d.particles = spec.particles.empty() ? nullptr : spec.particles.data();
        if (!spec.particles.empty()) d.particle_count = static_cast<int64_t>(spec.particles.size());
        if (refused(gg_measure_create_detached(&s.config, &d, &m))) measure_refused(spec, i, table);
        const std::string missing = unknown_result(m, spec);
        gg_measure_destroy(m);
        if (!missing.empty()) {
            const toml::node* marr = table ? table->get("measure") : nullptr;
            const toml::table* mt = marr && marr->as_array() && i < marr->as_array()->size()
                                        ? (*marr->as_array())[i].as_table() : nullptr;
            const toml::node* n = find_path(mt, "results");
            fail_at(n ? n->source() : toml::source_region{}, "measure[" + std::to_string(i) + "].results",
                    "measurement \"" + spec.name + "\": " + missing);
        }
    }
}

}  // namespace ggp
