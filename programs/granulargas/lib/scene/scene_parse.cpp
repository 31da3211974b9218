// SPDX-License-Identifier: GPL-3.0-or-later
// Reading a scene: the keys of each section through the key table, the
// [[measure]] list, the rules between keys, then the library's own check.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "scene/key_table.hpp"
#include "scene/species.hpp"
#include "scene/values.hpp"

namespace ggp {
namespace fs = std::filesystem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using Given = std::map<std::string, const toml::node*>;

// Every key of the table but `measure`, into s; `given` records which.
void read_keys(const toml::table& table, Scene& s, Given& given) {
    const std::set<std::string> sections{"system", "collision", "drive", "walls", "gravity", "shear", "initial", "run", "output", "checkpoint", "trajectory"};
    for (const auto& [k, node] : table) {
        const std::string key(k.str());
        if (key == "measure" || key == "species") continue;
        if (sections.count(key)) {
            const toml::table* sub = node.as_table();
            if (!sub) fail_at(node.source(), key, "expected a table [" + key + "]");
            for (const auto& [k2, n2] : *sub) {
                const std::string path = key + "." + std::string(k2.str());
                const Key* def = find_key(path);
                if (!def) {
                    std::vector<std::string> valid;
                    for (const Key& kk : keys())
                        if (kk.path.rfind(key + ".", 0) == 0) valid.push_back(kk.path.substr(key.size() + 1));
                    fail_at(k2.source(), path, "unknown key; [" + key + "] has: " + join(valid));
                }
                def->read(s, n2, path);
                given[path] = &n2;
            }
            continue;
        }
        const Key* def = find_key(key);
        if (!def || key.find('.') != std::string::npos)
            fail_at(k.source(), key,
                    "unknown key; a scene has name, seed, [system], [collision], [drive], [walls], [gravity], [shear], [initial], "
                    "[run], "
                    "[output], "
                    "[checkpoint], [trajectory], [[species]] and [[measure]]");
        def->read(s, node, key);
        given[key] = &node;
    }
}

// [[measure]] (or the default list, less the burn-in's relaxation when
// there is no burn-in).
void read_measures(const toml::table& table, Scene& s) {
    if (s.burn_in.value <= 0 && !table.get("measure")) {
        // The default relaxation measurement records during the burn-in.
        s.measures.erase(std::remove_if(s.measures.begin(), s.measures.end(),
                                        [](const MeasureSpec& m) { return m.during == During::burn_in; }),
                         s.measures.end());
    }

    if (const toml::node* m = table.get("measure")) {
        const toml::array* a = m->as_array();
        if (!a) fail_at(m->source(), "measure", "expected an array of tables: [[measure]] ... (or measure = [] for none)");
        s.measures.clear();
        std::set<std::string> names;
        size_t i = 0;
        for (const toml::node& e : *a) {
            const toml::table* t = e.as_table();
            if (!t) fail_at(e.source(), "measure[" + std::to_string(i) + "]", "expected a table");
            s.measures.push_back(parse_measure(*t, i, names));
            ++i;
        }
    } else if (s.config.boundary_x == GG_BOUNDARY_WALLS || s.config.boundary_y == GG_BOUNDARY_WALLS || sheared(s)) {
        // A walled scene's default list adds its profile along gravity
        // (else the walled axis), a sheared one its velocity profile.
        MeasureSpec p = make_measure(*find_kind("profile"), "profile", During::run);
        p.given = {"kind", "name"};
        s.measures.push_back(p);
    }

}

// The rules between keys that depend on each other.
void check_rules(const toml::table& table, Scene& s, Given& given) {
    auto at = [&](const std::string& path) { return given.count(path) ? given[path]->source() : table.source(); };
    if (given.count("system.diameter") && s.config.diameter > 0) {
        if (given.count("system.area_fraction") && s.config.area_fraction > 0)
            fail_at(at("system.diameter"), "system.diameter",
                    "give either system.diameter or system.area_fraction, not both");
        s.config.area_fraction = 0;
    }
    if (s.config.diameter <= 0 && s.config.area_fraction <= 0)
        fail_at(at("system.area_fraction"), "system.area_fraction",
                "must be positive unless system.diameter is given");
    const bool from_file = s.positions == "file" || s.velocities == "file";
    if (from_file && s.state_file.empty())
        fail_at(at(s.positions == "file" ? "initial.positions" : "initial.velocities"),
                s.positions == "file" ? "initial.positions" : "initial.velocities", "\"file\" needs initial.file");
    if (!s.state_file.empty() && !from_file)
        fail_at(at("initial.file"), "initial.file",
                "is read only with initial.positions = \"file\" or initial.velocities = \"file\"");
    if (!s.checkpoint_file.empty()) {
        for (const auto& [path, node] : given) {
            const bool system = path.rfind("system.", 0) == 0 || path.rfind("drive.", 0) == 0 ||
                                path.rfind("collision.", 0) == 0 || default_when_periodic(path);
            const bool init = path == "initial.positions" || path == "initial.velocities" || path == "initial.kT" ||
                              path == "initial.file" || path == "seed";
            if (system || init)
                fail_at(node->source(), path,
                        "not allowed with initial.checkpoint, which defines the system, the drive, the state and "
                        "the random streams");
        }
        if (s.replicas != 1)
            fail_at(at("run.replicas"), "run.replicas",
                    "must be 1 with initial.checkpoint (a checkpoint carries its random streams, so replicas "
                    "would be identical); the default is 8, set run.replicas = 1");
    }
    if (s.burn_in.collisions && s.burn_in.value != std::floor(s.burn_in.value))
        fail_at(at("run.burn_in"), "run.burn_in", "a number of collisions must be an integer");
    if (s.duration.collisions && s.duration.value != std::floor(s.duration.value))
        fail_at(at("run.duration"), "run.duration", "a number of collisions must be an integer");
    if (s.trajectory.replica >= s.replicas)
        fail_at(at("trajectory.replica"), "trajectory.replica",
                std::to_string(s.trajectory.replica) + " is not a replica (run.replicas = " +
                    std::to_string(s.replicas) + ")");
    if (sheared(s))
        for (const MeasureSpec& m : s.measures)
            if (m.name == kShearRecord)
                fail_at(table.source(), "measure", std::string("the name \"") + kShearRecord +
                                                      "\" is the shear record's in a sheared scene; name the measurement otherwise");
    if (s.checkpoint_interval > 0 && s.burn_in.collisions && s.duration.collisions)
        fail_at(at("checkpoint.interval"), "checkpoint.interval",
                "is in simulated time, but the run is counted in collisions; use checkpoint.wall_interval");

}

// Measurement windows that can be checked without running.
void check_windows(const toml::table& table, const Scene& s) {
    const toml::array* marr = table.get("measure") ? table.get("measure")->as_array() : nullptr;
    for (size_t i = 0; i < s.measures.size(); ++i) {
        const MeasureSpec& m = s.measures[i];
        const toml::table* mt = marr ? (*marr)[i].as_table() : nullptr;
        const toml::source_region r = mt ? mt->source() : table.source();
        const std::string base = "measure[" + std::to_string(i) + "]";
        if (m.start_given && !s.burn_in.collisions) {
            const double begin = m.during == During::run ? s.burn_in.value : 0.0;
            const double end = m.during == During::burn_in ? s.burn_in.value : kInf;
            const toml::node* sn = find_path(mt, "start");
            if (m.def.start < begin || m.def.start > end)
                fail_at(sn ? sn->source() : r, base + ".start",
                        num(m.def.start) + " is outside its window: during = \"" + during_name(m.during) +
                            "\" records from t = " + num(begin) + " to " + num(end));
        }
        if (m.interval_collisions && (m.during != During::run || s.burn_in.value <= 0)) {
            const toml::node* un = find_path(mt, "interval_unit");
            fail_at(un ? un->source() : r, base + ".interval_unit",
                    "\"collisions\" needs during = \"run\" and run.burn_in > 0: the burn-in's collision rate converts "
                    "it to time");
        }
        if (m.during == During::burn_in && s.burn_in.value == 0)
            fail_at(find_path(mt, "during") ? find_path(mt, "during")->source() : r, base + ".during",
                    "\"burn_in\" needs run.burn_in > 0");
    }
}

}  // namespace

const char* during_name(During d) { return d == During::burn_in ? "burn_in" : d == During::all ? "all" : "run"; }

Scene::Scene() {
    gg_config_default(&config, sizeof config);
    config.n_particles = 1024;
    config.area_fraction = 0.16;
    config.restitution = 0.8;
    config.kick_amplitude = 0.001;
    config.kick_period = 0.002;
    config.mass = 2.0;      // the paper's
    config.init_kT = 1.65e-3;  // the paper's E(0) = E_inf + A of Fig. 1
    config.seed = 1;
    measures = default_measures();
}

std::string Scene::output_directory() const { return directory.empty() ? name : directory; }

std::string Scene::resolve(const std::string& path) const {
    if (path.empty() || fs::path(path).is_absolute() || base_dir.empty()) return path;
    return (fs::path(base_dir) / path).lexically_normal().string();
}

Scene default_scene() { return Scene(); }

std::vector<std::pair<std::string, std::string>> output_measures(const Scene& s) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const MeasureSpec& m : s.measures) out.emplace_back(m.name, m.kind);
    if (sheared(s)) out.emplace_back(kShearRecord, kShearRecord);
    return out;
}

void record_sources(const toml::node& node, const std::string& path, SourceMap& out) {
    if (node.source().begin) out[path] = node.source();
    if (const toml::table* t = node.as_table()) {
        for (const auto& [k, v] : *t) record_sources(v, path.empty() ? std::string(k.str()) : path + "." + std::string(k.str()), out);
    } else if (const toml::array* a = node.as_array()) {
        if (a->is_array_of_tables())
            for (size_t i = 0; i < a->size(); ++i) record_sources((*a)[i], path + "[" + std::to_string(i) + "]", out);
    }
}

Scene parse_scene(const toml::table& table, const std::string& source, const std::string& base_dir,
                  const std::string& name_default, const SourceMap* sources) {
    SourcesInUse in_use(sources);
    Scene s;
    s.source = source;
    s.base_dir = base_dir;
    if (!name_default.empty()) s.name = name_default;
    Given given;
    read_keys(table, s, given);
    s.config.seed = s.seed;
    read_measures(table, s);
    read_species(table, s);
    check_rules(table, s, given);
    check_windows(table, s);
    validate_with_library(s, &table);
    return s;
}

Scene load_scene_file(const std::string& path) {
    const toml::table t = parse_toml_file(path);
    const fs::path p(path);
    return parse_scene(t, path, p.parent_path().string(), p.stem().string());
}

}  // namespace ggp
