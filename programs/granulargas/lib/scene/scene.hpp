// SPDX-License-Identifier: GPL-3.0-or-later
// A scene: everything one `granulargas run` does, read from TOML. Every key
// has a default (a scene without keys is the paper's Fig. 1 system); the
// key table (scene_keys()) is the one place that lists them, and drives the
// parser, the resolved-configuration output and `granulargas defaults`.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "granulargas/granulargas.h"
#include "base/toml_input.hpp"
#include "granulargas/granulargas.h"
#include "granulargas/measure.h"

namespace ggp {

// When a measurement or a trajectory records.
enum class During { burn_in, run, all };

// A length of simulated time or a number of collisions.
struct Span {
    double value = 0;
    bool collisions = false;  // false: simulated time
};

struct MeasureSpec {
    std::string name;      // unique within the scene; names its files
    std::string kind;      // "energy", ...
    int32_t kind_id = 0;   // a gg_measure_kind
    During during = During::run;
    gg_measure_def def{};  // library defaults of the kind, then the scene's keys;
                           // start/stop are relative to the run's start (t0)
    bool start_given = false;
    // interval_unit = "collisions": def.interval is collisions per disk,
    // converted to time when the measurement begins (replica/measure_set.hpp).
    bool interval_collisions = false;
    std::vector<int64_t> particles;  // tracers; empty = evenly spaced
    std::vector<std::string> results;  // the results kept; empty = all
    std::vector<std::string> given;  // keys set in the file (for the resolved output)

    // Whether the result `name` is kept in the run's outputs.
    bool keeps(const std::string& name) const;
};

struct TrajectorySpec {
    bool xyz = false;
    bool h5md = false;
    double interval = 0.1;
    During during = During::run;
    bool velocities = true;
    int64_t replica = 0;
};

// One species of a mixture ([[species]]); NaN inertia / kick_amplitude
// follow collision.inertia / drive.amplitude.
struct SpeciesSpec {
    std::string name;
    int64_t count = -1;  // -1 until resolved from the fraction
    double fraction = NAN;
    double diameter = 1, mass = 1;  // relative to sigma and system.mass
    double inertia = NAN, kick_amplitude = NAN;
    std::vector<double> restitution;  // row of the pair matrix; empty: every pair follows system.restitution
    std::vector<std::string> given;
};

struct Scene {
    std::string name = "fig1";
    std::string source;      // file it came from; "" for the built-in scene
    std::string base_dir;    // directory relative paths are resolved against
    uint64_t seed = 1;
    gg_config config{};      // struct_size set; mass 2, init_kT 1.65e-3
    std::string positions = "random";    // random | square_lattice | hex_lattice | file
    std::string velocities = "maxwell";  // maxwell | at_rest | file
    std::string state_file;              // initial.file (CSV x,y[,vx,vy])
    std::string checkpoint_file;         // initial.checkpoint
    Span burn_in{20.0, false};
    Span duration{100.0, false};
    int64_t replicas = 8;
    std::string directory;               // output.directory; "" = name
    bool figures = true;
    double checkpoint_interval = 0;      // simulated time; 0 = none
    double checkpoint_wall_interval = 600;  // seconds of wall time; 0 = none
    TrajectorySpec trajectory;
    double shear_interval = 0.1;         // shear.interval: sampling of the stress of a sheared scene
    bool shear_initial_flow = true;      // shear.initial_flow: start in the imposed flow
    std::vector<MeasureSpec> measures;
    std::vector<SpeciesSpec> species;    // empty: one species (gg_sim_create)
    bool builtin = false;  // the default scene, unchanged (the summary then quotes the paper)

    Scene();
    // Output folder (absolute or relative to the working directory).
    std::string output_directory() const;
    // Path of initial.file / initial.checkpoint resolved against base_dir.
    std::string resolve(const std::string& path) const;
};

// The built-in default scene (the same as an empty file).
Scene default_scene();

// Parses a scene file. `name_default` is the file's stem. Throws SceneError.
Scene load_scene_file(const std::string& path);
// Where the values of a table built from pieces came from (toml++ keeps no
// source position in a copied node): dotted key -> position, with
// "measure[i]" and "measure[i].key" for measurements.
using SourceMap = std::map<std::string, toml::source_region>;
void record_sources(const toml::node& node, const std::string& path, SourceMap& out);

// Parses a TOML table (a file's, or a sweep's expanded point). Throws
// SceneError; positions of values without one come from `sources`.
Scene parse_scene(const toml::table& table, const std::string& source, const std::string& base_dir,
                  const std::string& name_default, const SourceMap* sources = nullptr);

// The resolved scene (every key with its value) as JSON and as TOML text
// that parse_scene() reads back to the same scene.
nlohmann::ordered_json scene_to_json(const Scene& scene);
std::string scene_to_toml(const Scene& scene);

// Checks the model parameters and every measurement with the library
// (without building the state); throws SceneError naming the key.
void validate_with_library(const Scene& scene, const toml::table* table);

// One documented key: used by `granulargas defaults` and docs/program.md.
struct KeyDoc {
    std::string path;     // "system.restitution", "measure.interval"
    std::string type;     // "float", "integer", "string", "bool", "choice", ...
    std::string def;      // default, as TOML text
    std::string unit;
    std::string doc;
};
std::vector<KeyDoc> scene_key_docs();

// Measurement kinds: TOML name <-> gg_measure_kind.
struct KindInfo {
    const char* name;
    int32_t id;
    const char* keys;   // space-separated measurement keys this kind reads
    const char* what;
};
const std::vector<KindInfo>& measure_kinds();
const KindInfo* find_kind(const std::string& name);
const KindInfo* find_kind(int32_t id);

const char* during_name(During d);

// Whether the scene is sheared (shear.rate > 0): its replicas then add the
// record kShearRecord (replica/shear_record.hpp) to their measurements.
inline bool sheared(const Scene& s) { return s.config.shear_rate > 0; }
constexpr const char* kShearRecord = "shear_stress";

// The (name, kind) of every measurement whose results a run writes: the
// scene's, then the shear record of a sheared scene.
std::vector<std::pair<std::string, std::string>> output_measures(const Scene& s);

}  // namespace ggp
