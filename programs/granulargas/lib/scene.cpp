// SPDX-License-Identifier: GPL-3.0-or-later
#include "scene.hpp"
#include "output_folder.hpp"
#include "toml_input.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <new>
#include <set>
#include <sstream>

namespace ggp {
namespace fs = std::filesystem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// The shortest text that reads back to the same double.
std::string num(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

thread_local const SourceMap* g_sources = nullptr;

[[noreturn]] void fail_at(const toml::source_region& r, const std::string& key, const std::string& what) {
    if (!r.begin && g_sources) {
        // A value copied into this table: its position from the map, or that
        // of the nearest enclosing entry.
        std::string k = key;
        for (;;) {
            auto it = g_sources->find(k);
            if (it != g_sources->end()) throw SceneError(where(it->second) + key + ": " + what);
            const size_t cut = k.find_last_of(".[");
            if (cut == std::string::npos || cut == 0) break;
            k = k.substr(0, cut);
        }
    }
    throw SceneError(where(r) + key + ": " + what);
}

// ---- typed readers: each names the key and the node's position --------------

double read_real(const toml::node& n, const std::string& key) {
    if (auto v = n.as_floating_point()) return v->get();
    if (auto v = n.as_integer()) return static_cast<double>(v->get());
    fail_at(n.source(), key, std::string("expected a number, found ") + std::string(toml::impl::node_type_friendly_names[static_cast<int>(n.type())]));
}

int64_t read_integer(const toml::node& n, const std::string& key) {
    if (auto v = n.as_integer()) return v->get();
    if (auto v = n.as_floating_point()) {
        const double x = v->get();
        if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 9.0e15) return static_cast<int64_t>(x);
        fail_at(n.source(), key, "expected an integer, found " + num(x));
    }
    fail_at(n.source(), key, std::string("expected an integer, found ") + std::string(toml::impl::node_type_friendly_names[static_cast<int>(n.type())]));
}

bool read_bool(const toml::node& n, const std::string& key) {
    if (auto v = n.as_boolean()) return v->get();
    fail_at(n.source(), key, std::string("expected true or false, found ") + std::string(toml::impl::node_type_friendly_names[static_cast<int>(n.type())]));
}

std::string read_string(const toml::node& n, const std::string& key) {
    if (auto v = n.as_string()) return v->get();
    fail_at(n.source(), key, std::string("expected a string, found ") + std::string(toml::impl::node_type_friendly_names[static_cast<int>(n.type())]));
}

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
    return s;
}

std::string read_choice(const toml::node& n, const std::string& key, const std::vector<std::string>& choices) {
    const std::string s = read_string(n, key);
    if (std::find(choices.begin(), choices.end(), s) == choices.end())
        fail_at(n.source(), key, "\"" + s + "\" is not one of " + join(choices));
    return s;
}

// Range checks with the interval printed as in the documentation.
double real_in(const toml::node& n, const std::string& key, double lo, double hi, bool lo_open, bool hi_open,
               bool allow_nan = false) {
    const double x = read_real(n, key);
    if (std::isnan(x)) {
        if (allow_nan) return x;
        fail_at(n.source(), key, "nan is not allowed here");
    }
    const bool ok = (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    if (!ok)
        fail_at(n.source(), key,
                num(x) + " is outside " + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]"));
    return x;
}

int64_t integer_in(const toml::node& n, const std::string& key, int64_t lo, int64_t hi) {
    const int64_t x = read_integer(n, key);
    if (x < lo || x > hi)
        fail_at(n.source(), key, std::to_string(x) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
}

During read_during(const toml::node& n, const std::string& key) {
    const std::string s = read_choice(n, key, {"burn_in", "run", "all"});
    return s == "burn_in" ? During::burn_in : s == "all" ? During::all : During::run;
}

// ---- the key table ---------------------------------------------------------

struct Key {
    std::string path;
    std::string type;
    std::string unit;
    std::string doc;
    std::function<void(Scene&, const toml::node&, const std::string&)> read;
    std::function<nlohmann::ordered_json(const Scene&)> write;
};

const std::vector<std::string> kRotation{"rotate_anyway", "resample", "skip"};
const std::vector<std::string> kDrive{"none", "periodic", "poisson"};
const std::vector<std::string> kKick{"uniform", "gaussian"};
const std::vector<std::string> kCom{"subtract", "free"};
const std::vector<std::string> kPositions{"random", "square_lattice", "hex_lattice", "file"};
const std::vector<std::string> kVelocities{"maxwell", "at_rest", "file"};
const std::vector<std::string> kUnits{"time", "collisions"};

nlohmann::ordered_json span_value(const Span& s) {
    if (s.collisions) return static_cast<int64_t>(s.value);
    return s.value;
}

const std::vector<Key>& keys() {
    static const std::vector<Key> k = [] {
        std::vector<Key> v;
        auto add = [&](std::string path, std::string type, std::string unit, std::string doc, auto read, auto write) {
            v.push_back(Key{std::move(path), std::move(type), std::move(unit), std::move(doc), read, write});
        };
        add("name", "string", "", "Name of the scene; the output folder is named after it (no '/', not \".\" or \"..\").",
            [](Scene& s, const toml::node& n, const std::string& key) {
                s.name = read_string(n, key);
                const std::string problem = folder_name_problem(s.name);
                if (!problem.empty()) fail_at(n.source(), key, "\"" + s.name + "\" " + problem);
            },
            [](const Scene& s) { return nlohmann::ordered_json(s.name); });
        add("seed", "integer", "", "Seed of every random stream (placement, velocities, kicks, rotations); replica k uses seed + k.",
            [](Scene& s, const toml::node& n, const std::string& key) {
                s.seed = static_cast<uint64_t>(integer_in(n, key, 0, std::numeric_limits<int64_t>::max()));
            },
            [](const Scene& s) { return nlohmann::ordered_json(s.seed); });

        add("system.n_particles", "integer", "", "Number of disks N, in [1, 10^8].",
            [](Scene& s, const toml::node& n, const std::string& key) { s.config.n_particles = integer_in(n, key, 1, 100000000); },
            [](const Scene& s) { return nlohmann::ordered_json(s.config.n_particles); });
        add("system.box_length", "float", "length", "Side L of the periodic square box; the unit of length of every output.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.config.box_length = real_in(n, key, 0, kInf, true, true); },
            [](const Scene& s) { return nlohmann::ordered_json(s.config.box_length); });
        add("system.area_fraction", "float", "", "Area fraction phi = pi N sigma^2 / (4 L^2), in (0, 0.9069]; 0 when system.diameter is given.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.config.area_fraction = real_in(n, key, 0, 0.9069, false, false); },
            [](const Scene& s) { return nlohmann::ordered_json(s.config.area_fraction); });
        add("system.diameter", "float", "length", "Disk diameter sigma; give it instead of system.area_fraction (0: derived from it).",
            [](Scene& s, const toml::node& n, const std::string& key) { s.config.diameter = real_in(n, key, 0, kInf, false, true); },
            [](const Scene& s) { return nlohmann::ordered_json(s.config.diameter); });
        add("system.mass", "float", "mass", "Mass m of every disk; the unit of mass of every output. The paper's is 2.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.config.mass = real_in(n, key, 0, kInf, true, true); },
            [](const Scene& s) { return nlohmann::ordered_json(s.config.mass); });
        add("system.restitution", "float", "", "Restitution coefficient R, in [0, 1].",
            [](Scene& s, const toml::node& n, const std::string& key) { s.config.restitution = real_in(n, key, 0, 1, false, false); },
            [](const Scene& s) { return nlohmann::ordered_json(s.config.restitution); });
        add("system.rotation_max_degrees", "float", "degree", "Largest Deltour-Barrat rotation of the post-collision relative velocity, in [0, 180]; 0 turns it off.",
            [](Scene& s, const toml::node& n, const std::string& key) {
                s.config.rotation_max = real_in(n, key, 0, 180, false, false) * kPi / 180.0;
            },
            [](const Scene& s) {
                // Degrees as written: the exact inverse of the conversion above
                // for every value read from a file is not guaranteed, so the
                // shortest decimal that converts back to the same radians.
                const double rad = s.config.rotation_max;
                double deg = rad * 180.0 / kPi;
                for (int p = 1; p <= 17; ++p) {
                    std::ostringstream u;
                    u.precision(p);
                    u << deg;
                    const double d = std::stod(u.str());
                    if (d * kPi / 180.0 == rad) {
                        deg = d;
                        break;
                    }
                }
                return nlohmann::ordered_json(deg);
            });
        add("system.rotation_policy", "choice: rotate_anyway, resample, skip", "",
            "What a rotation that would make the pair approach again does (docs/model.md).",
            [](Scene& s, const toml::node& n, const std::string& key) {
                const std::string c = read_choice(n, key, kRotation);
                s.config.rotation_policy = static_cast<int32_t>(std::find(kRotation.begin(), kRotation.end(), c) - kRotation.begin());
            },
            [](const Scene& s) { return nlohmann::ordered_json(kRotation.at(static_cast<size_t>(s.config.rotation_policy))); });
        add("system.tc_time", "float", "time", "TC model against inelastic collapse: a collision within tc_time of either disk's previous one is elastic; 0 = off.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.config.tc_time = real_in(n, key, 0, kInf, false, true); },
            [](const Scene& s) { return nlohmann::ordered_json(s.config.tc_time); });

        add("drive.kind", "choice: periodic, poisson, none", "", "Kicks at t = k T (periodic, the paper's), at Poisson times of mean spacing T, or none (a free gas).",
            [](Scene& s, const toml::node& n, const std::string& key) {
                const std::string c = read_choice(n, key, {"periodic", "poisson", "none"});
                s.config.drive = static_cast<int32_t>(std::find(kDrive.begin(), kDrive.end(), c) - kDrive.begin());
            },
            [](const Scene& s) { return nlohmann::ordered_json(kDrive.at(static_cast<size_t>(s.config.drive))); });
        add("drive.period", "float", "time", "Kick period T > 0, at least GG_MIN_KICK_PERIOD_FRACTION = 1e-7 of sigma / max(dV, sqrt(2 kT / m)).",
            [](Scene& s, const toml::node& n, const std::string& key) { s.config.kick_period = real_in(n, key, 0, kInf, true, true); },
            [](const Scene& s) { return nlohmann::ordered_json(s.config.kick_period); });
        add("drive.amplitude", "float", "length/time", "Kick amplitude dV >= 0: each velocity component gains a random number in [-dV, dV].",
            [](Scene& s, const toml::node& n, const std::string& key) { s.config.kick_amplitude = real_in(n, key, 0, kInf, false, true); },
            [](const Scene& s) { return nlohmann::ordered_json(s.config.kick_amplitude); });
        add("drive.distribution", "choice: uniform, gaussian", "", "Distribution of a kick's components (gaussian: same variance dV^2/3).",
            [](Scene& s, const toml::node& n, const std::string& key) {
                const std::string c = read_choice(n, key, kKick);
                s.config.kick_distribution = static_cast<int32_t>(std::find(kKick.begin(), kKick.end(), c) - kKick.begin());
            },
            [](const Scene& s) { return nlohmann::ordered_json(kKick.at(static_cast<size_t>(s.config.kick_distribution))); });
        add("drive.com", "choice: subtract, free", "", "Subtract the mean velocity after each kick (the paper's) or leave the centre of mass free.",
            [](Scene& s, const toml::node& n, const std::string& key) {
                const std::string c = read_choice(n, key, kCom);
                s.config.com_policy = static_cast<int32_t>(std::find(kCom.begin(), kCom.end(), c) - kCom.begin());
            },
            [](const Scene& s) { return nlohmann::ordered_json(kCom.at(static_cast<size_t>(s.config.com_policy))); });

        add("initial.positions", "choice: random, square_lattice, hex_lattice, file", "",
            "Initial positions: random sequential addition, a lattice, or the x, y columns of initial.file.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.positions = read_choice(n, key, kPositions); },
            [](const Scene& s) { return nlohmann::ordered_json(s.positions); });
        add("initial.velocities", "choice: maxwell, at_rest, file", "",
            "Initial velocities: Maxwellian with energy exactly N kT, at rest, or the vx, vy columns of initial.file.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.velocities = read_choice(n, key, kVelocities); },
            [](const Scene& s) { return nlohmann::ordered_json(s.velocities); });
        add("initial.kT", "float", "energy", "kT of the initial Maxwellian (kinetic energy per disk); the paper's E(0) = 1.65e-3.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.config.init_kT = real_in(n, key, 0, kInf, false, true); },
            [](const Scene& s) { return nlohmann::ordered_json(s.config.init_kT); });
        add("initial.file", "string", "", "CSV file with a header and N rows: columns x, y (length) and, for velocities = \"file\", vx, vy (length/time). Relative to the scene file.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.state_file = read_string(n, key); },
            [](const Scene& s) { return nlohmann::ordered_json(s.state_file); });
        add("initial.checkpoint", "string", "", "Start from this checkpoint (gg_sim_save_file, or a run's checkpoint.ggck): it defines the system, the drive, the state and the random streams. Relative to the scene file.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.checkpoint_file = read_string(n, key); },
            [](const Scene& s) { return nlohmann::ordered_json(s.checkpoint_file); });

        auto span_key = [&](const std::string& path, Span Scene::*field, const std::string& unit_path, bool positive,
                            const std::string& doc) {
            add(path, "float or integer", "time or collisions", doc,
                [field, positive](Scene& s, const toml::node& n, const std::string& key) {
                    (s.*field).value = real_in(n, key, 0, kInf, positive, true);
                },
                [field](const Scene& s) { return span_value(s.*field); });
            add(unit_path, "choice: time, collisions", "", "Unit of " + path + ".",
                [field](Scene& s, const toml::node& n, const std::string& key) {
                    (s.*field).collisions = read_choice(n, key, kUnits) == "collisions";
                },
                [field](const Scene& s) { return nlohmann::ordered_json((s.*field).collisions ? "collisions" : "time"); });
        };
        span_key("run.burn_in", &Scene::burn_in, "run.burn_in_unit", false,
                 "Length of the burn-in (relaxation) before the run proper; measurements and trajectories with during = \"run\" start after it.");
        span_key("run.duration", &Scene::duration, "run.duration_unit", true, "Length of the run after the burn-in (> 0).");
        add("run.replicas", "integer", "", "Independent realisations (seeds seed, seed + 1, ...), run in parallel; errors of the summary come from their spread. In [1, 10000].",
            [](Scene& s, const toml::node& n, const std::string& key) { s.replicas = integer_in(n, key, 1, 10000); },
            [](const Scene& s) { return nlohmann::ordered_json(s.replicas); });

        add("output.directory", "string", "", "Output folder, below the working directory (no \"..\", not absolute: -o names any other); \"\" = the scene's name.",
            [](Scene& s, const toml::node& n, const std::string& key) {
                s.directory = read_string(n, key);
                const std::string problem = output_path_problem(s.directory);
                if (!problem.empty()) fail_at(n.source(), key, "\"" + s.directory + "\" " + problem);
            },
            [](const Scene& s) { return nlohmann::ordered_json(s.directory); });
        add("output.figures", "bool", "", "Draw a PNG per measurement with matplotlib (/usr/bin/python3); a missing plotter never fails the run.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.figures = read_bool(n, key); },
            [](const Scene& s) { return nlohmann::ordered_json(s.figures); });

        add("checkpoint.interval", "float", "time", "Write a checkpoint every this much simulated time; 0 = only on SIGINT/SIGTERM and at the end.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.checkpoint_interval = real_in(n, key, 0, kInf, false, true); },
            [](const Scene& s) { return nlohmann::ordered_json(s.checkpoint_interval); });
        add("checkpoint.wall_interval", "float", "second", "Also write one after this much wall-clock time since the last; 0 = never.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.checkpoint_wall_interval = real_in(n, key, 0, kInf, false, true); },
            [](const Scene& s) { return nlohmann::ordered_json(s.checkpoint_wall_interval); });

        add("trajectory.formats", "array of \"xyz\", \"h5md\"", "", "Trajectory files to write: extended XYZ (trajectory.xyz, OVITO and ASE read it) and H5MD 1.1 (trajectory.h5).",
            [](Scene& s, const toml::node& n, const std::string& key) {
                const toml::array* a = n.as_array();
                if (!a) fail_at(n.source(), key, "expected an array of strings, e.g. [\"xyz\", \"h5md\"]");
                s.trajectory.xyz = s.trajectory.h5md = false;
                for (const toml::node& e : *a) {
                    const std::string f = read_choice(e, key, {"xyz", "h5md"});
                    (f == "xyz" ? s.trajectory.xyz : s.trajectory.h5md) = true;
                }
            },
            [](const Scene& s) {
                nlohmann::ordered_json a = nlohmann::ordered_json::array();
                if (s.trajectory.xyz) a.push_back("xyz");
                if (s.trajectory.h5md) a.push_back("h5md");
                return a;
            });
        add("trajectory.interval", "float", "time", "Simulated time between frames (> 0).",
            [](Scene& s, const toml::node& n, const std::string& key) { s.trajectory.interval = real_in(n, key, 0, kInf, true, true); },
            [](const Scene& s) { return nlohmann::ordered_json(s.trajectory.interval); });
        add("trajectory.during", "choice: run, burn_in, all", "", "Which part of the run the frames cover.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.trajectory.during = read_during(n, key); },
            [](const Scene& s) { return nlohmann::ordered_json(during_name(s.trajectory.during)); });
        add("trajectory.velocities", "bool", "", "Store velocities (lab frame) with the positions.",
            [](Scene& s, const toml::node& n, const std::string& key) { s.trajectory.velocities = read_bool(n, key); },
            [](const Scene& s) { return nlohmann::ordered_json(s.trajectory.velocities); });
        add("trajectory.replica", "integer", "", "The replica whose trajectory is written, in [0, run.replicas).",
            [](Scene& s, const toml::node& n, const std::string& key) { s.trajectory.replica = integer_in(n, key, 0, 9999); },
            [](const Scene& s) { return nlohmann::ordered_json(s.trajectory.replica); });
        return v;
    }();
    return k;
}

const Key* find_key(const std::string& path) {
    for (const Key& k : keys())
        if (k.path == path) return &k;
    return nullptr;
}

// ---- measurement keys ------------------------------------------------------

struct MeasureKey {
    std::string name;
    std::string type;
    std::string unit;
    std::string doc;
    std::function<void(MeasureSpec&, const toml::node&, const std::string&)> read;
    std::function<nlohmann::ordered_json(const MeasureSpec&)> write;
};

const std::vector<std::string> kFrames{"lab", "com"};
const std::vector<std::string> kWindows{"hann", "rectangular"};

nlohmann::ordered_json nan_null(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr); }

const std::vector<MeasureKey>& measure_keys() {
    static const std::vector<MeasureKey> k = [] {
        std::vector<MeasureKey> v;
        auto add = [&](std::string name, std::string type, std::string unit, std::string doc, auto read, auto write) {
            v.push_back(MeasureKey{std::move(name), std::move(type), std::move(unit), std::move(doc), read, write});
        };
        auto real_key = [&](const char* name, double gg_measure_def::*f, double lo, bool lo_open, const char* unit,
                            const char* doc, bool allow_nan) {
            add(name, allow_nan ? "float or nan" : "float", unit, doc,
                [f, lo, lo_open, allow_nan](MeasureSpec& m, const toml::node& n, const std::string& key) {
                    m.def.*f = real_in(n, key, lo, kInf, lo_open, false, allow_nan);
                },
                [f](const MeasureSpec& m) { return nan_null(m.def.*f); });
        };
        auto int_key = [&](const char* name, int64_t gg_measure_def::*f, int64_t lo, int64_t hi, const char* doc) {
            add(name, "integer", "", doc,
                [f, lo, hi](MeasureSpec& m, const toml::node& n, const std::string& key) { m.def.*f = integer_in(n, key, lo, hi); },
                [f](const MeasureSpec& m) { return nlohmann::ordered_json(m.def.*f); });
        };
        real_key("interval", &gg_measure_def::interval, 0, true, "time", "Sampling interval (> 0).", false);
        add("start", "float", "time",
            "Record from this time after the run's start on (>= 0); default: when `during` begins.",
            [](MeasureSpec& m, const toml::node& n, const std::string& key) {
                m.def.start = real_in(n, key, 0, kInf, false, true);
                m.start_given = true;
            },
            [](const MeasureSpec& m) { return m.start_given ? nlohmann::ordered_json(m.def.start) : nlohmann::ordered_json(nullptr); });
        add("stop", "float or inf", "time", "Record until this time after the run's start (inf = until `during` ends).",
            [](MeasureSpec& m, const toml::node& n, const std::string& key) { m.def.stop = real_in(n, key, 0, kInf, false, false); },
            [](const MeasureSpec& m) { return nan_null(m.def.stop); });
        add("frame", "choice: com, lab", "", "Frame of the velocities: centre of mass or lab.",
            [](MeasureSpec& m, const toml::node& n, const std::string& key) {
                m.def.frame = read_choice(n, key, {"com", "lab"}) == "com" ? GG_FRAME_COM : GG_FRAME_LAB;
            },
            [](const MeasureSpec& m) { return nlohmann::ordered_json(m.def.frame == GG_FRAME_COM ? "com" : "lab"); });
        add("window", "choice: hann, rectangular", "", "Window of the spectra.",
            [](MeasureSpec& m, const toml::node& n, const std::string& key) {
                m.def.window = read_choice(n, key, kWindows) == "hann" ? GG_WINDOW_HANN : GG_WINDOW_RECTANGULAR;
            },
            [](const MeasureSpec& m) { return nlohmann::ordered_json(m.def.window == GG_WINDOW_HANN ? "hann" : "rectangular"); });
        int_key("bins", &gg_measure_def::bins, 0, 1000000, "Histogram or radial bins (per decade on logarithmic scales); 0 = the kind's automatic choice.");
        real_key("range_max", &gg_measure_def::range_max, 0, false, "kind's", "Upper end of a histogram (velocity: v^2) or k range (structure: 1/length); 0 = automatic.", false);
        real_key("cell_size", &gg_measure_def::cell_size, 0, true, "sigma", "Coarse-graining cell side (correlations), in diameters.", false);
        int_key("segment_length", &gg_measure_def::segment_length, 0, int64_t{1} << 30, "Welch segment length, in points (tracers: 0 = the whole series).");
        int_key("capacity", &gg_measure_def::capacity, 0, int64_t{1} << 40, "Most items stored (places, snapshots, series, samples).");
        int_key("blocks", &gg_measure_def::blocks, 2, 1000, "Blocks for the error bars within a replica, in [2, 1000].");
        add("particles", "array of integers", "", "Indices of the tracer disks (distinct, in [0, N)); [] = particle_count disks evenly spaced.",
            [](MeasureSpec& m, const toml::node& n, const std::string& key) {
                const toml::array* a = n.as_array();
                if (!a) fail_at(n.source(), key, "expected an array of disk indices");
                m.particles.clear();
                for (const toml::node& e : *a) m.particles.push_back(integer_in(e, key, 0, 100000000 - 1));
            },
            [](const MeasureSpec& m) { return nlohmann::ordered_json(m.particles); });
        int_key("particle_count", &gg_measure_def::particle_count, 1, 100000000, "Number of tracers when particles = [].");
        real_key("fit_min", &gg_measure_def::fit_min, -kInf, false, "axis", "Fit range, lower end, in the unit of the fitted axis; nan = automatic.", true);
        real_key("fit_max", &gg_measure_def::fit_max, -kInf, false, "axis", "Fit range, upper end; nan = automatic.", true);
        real_key("fit2_min", &gg_measure_def::fit2_min, -kInf, false, "axis", "Second fit range (tracers: high frequencies), lower end; nan = automatic.", true);
        real_key("fit2_max", &gg_measure_def::fit2_max, -kInf, false, "axis", "Second fit range, upper end; nan = automatic.", true);
        return v;
    }();
    return k;
}

const MeasureKey* find_measure_key(const std::string& name) {
    for (const MeasureKey& k : measure_keys())
        if (k.name == name) return &k;
    return nullptr;
}

bool kind_reads(const KindInfo& kind, const std::string& key) {
    std::istringstream s(kind.keys);
    std::string w;
    while (s >> w)
        if (w == key) return true;
    return false;
}

MeasureSpec make_measure(const KindInfo& kind, const std::string& name, During during) {
    MeasureSpec m;
    m.kind = kind.name;
    m.kind_id = kind.id;
    m.name = name;
    m.during = during;
    gg_measure_def_default(&m.def, kind.id, sizeof m.def);
    return m;
}

std::vector<MeasureSpec> default_measures() {
    std::vector<MeasureSpec> v;
    MeasureSpec relax = make_measure(*find_kind("energy"), "relaxation", During::burn_in);
    relax.def.interval = 0.05;
    relax.given = {"kind", "name", "during", "interval"};
    v.push_back(relax);
    MeasureSpec energy = make_measure(*find_kind("energy"), "energy", During::run);
    energy.def.interval = 0.05;
    energy.given = {"kind", "name", "interval"};
    v.push_back(energy);
    MeasureSpec rate = make_measure(*find_kind("collision_rate"), "collision_rate", During::run);
    rate.given = {"kind", "name"};
    v.push_back(rate);
    return v;
}

MeasureSpec parse_measure(const toml::table& t, size_t index, std::set<std::string>& names) {
    const std::string base = "measure[" + std::to_string(index) + "]";
    const toml::node* kind_node = t.get("kind");
    if (!kind_node) fail_at(t.source(), base, "needs kind = one of energy, collision_rate, snapshots, dissipation_places, velocity, correlations, structure, dissipated_energy, tracers");
    std::vector<std::string> kind_names;
    for (const KindInfo& k : measure_kinds()) kind_names.push_back(k.name);
    const KindInfo* kind = find_kind(read_choice(*kind_node, base + ".kind", kind_names));
    MeasureSpec m = make_measure(*kind, kind->name, During::run);
    m.given.push_back("kind");
    for (const auto& [k, node] : t) {
        const std::string key(k.str());
        const std::string path = base + "." + key;
        if (key == "kind") continue;
        if (key == "name") {
            m.name = read_string(node, path);
            bool ok = !m.name.empty();
            for (char c : m.name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
            if (!ok) fail_at(node.source(), path, "must be letters, digits, '_' or '-' (it names files)");
        } else if (key == "during") {
            m.during = read_during(node, path);
        } else if (const MeasureKey* mk = find_measure_key(key)) {
            if (!kind_reads(*kind, key))
                fail_at(k.source(), path, std::string("kind \"") + kind->name + "\" does not read " + key +
                                              "; it reads: " + kind->keys);
            mk->read(m, node, path);
        } else {
            fail_at(k.source(), path, std::string("unknown key; a measurement has kind, name, during and, for \"") +
                                          kind->name + "\": " + kind->keys);
        }
        m.given.push_back(key);
    }
    if (!names.insert(m.name).second)
        fail_at(t.source(), base + ".name", "\"" + m.name + "\" is used by another measurement; give each a distinct name");
    if (m.start_given && m.def.stop < m.def.start)
        fail_at(t.source(), base + ".stop", "stop = " + num(m.def.stop) + " is before start = " + num(m.def.start));
    return m;
}

const toml::node* find_path(const toml::table* t, const std::string& path) {
    return t ? t->at_path(path).node() : nullptr;
}

}  // namespace

// ---- public ------------------------------------------------------------------

std::string where(const toml::source_region& r) {
    if (!r.begin) return "";
    std::string s = r.path ? *r.path : std::string("<scene>");
    return s + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column) + ": ";
}

const char* during_name(During d) { return d == During::burn_in ? "burn_in" : d == During::all ? "all" : "run"; }

const std::vector<KindInfo>& measure_kinds() {
    static const std::vector<KindInfo> k{
        {"energy", GG_MEASURE_ENERGY, "interval start stop frame blocks capacity fit_min fit_max",
         "Fig. 1: energy per particle E(t) = (1/N) sum (1/2) m v^2, its mean and the fit E_inf + A exp(-t/tau)"},
        {"collision_rate", GG_MEASURE_COLLISION_RATE, "interval start stop blocks capacity",
         "Fig. 2: collision count C(t) and the rate gamma"},
        {"snapshots", GG_MEASURE_SNAPSHOTS, "interval start stop frame capacity",
         "Fig. 3(a): configurations (positions, velocities)"},
        {"dissipation_places", GG_MEASURE_DISSIPATION_PLACES,
         "start stop capacity segment_length window bins fit_min fit_max",
         "Figs. 3(b), 4: collision places and their power spectrum P ~ f^-alpha"},
        {"velocity", GG_MEASURE_VELOCITY, "interval start stop frame bins range_max blocks capacity",
         "Fig. 5: velocity distributions, T_g = <v^2>, kurtosis, a2"},
        {"correlations", GG_MEASURE_CORRELATIONS, "interval start stop frame cell_size bins blocks",
         "Fig. 7: real-space correlations C_rhorho, C_par, C_perp, C_ee"},
        {"structure", GG_MEASURE_STRUCTURE, "interval start stop frame range_max capacity bins blocks fit_min fit_max",
         "Figs. 8, 9: structure factors S_rho(k), S_v(k) and their exponents"},
        {"dissipated_energy", GG_MEASURE_DISSIPATED_ENERGY, "start stop bins capacity fit_min fit_max",
         "Fig. 10: distribution of the energy dissipated per collision, mu, Delta"},
        {"tracers", GG_MEASURE_TRACERS,
         "interval start stop particles particle_count capacity segment_length window bins fit_min fit_max fit2_min fit2_max",
         "Fig. 11: tracer trajectories, mean-square displacement, spectra"},
    };
    return k;
}

const KindInfo* find_kind(const std::string& name) {
    for (const KindInfo& k : measure_kinds())
        if (name == k.name) return &k;
    return nullptr;
}
const KindInfo* find_kind(int32_t id) {
    for (const KindInfo& k : measure_kinds())
        if (id == k.id) return &k;
    return nullptr;
}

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
    struct Guard {
        const SourceMap* saved;
        explicit Guard(const SourceMap* m) : saved(g_sources) { g_sources = m; }
        ~Guard() { g_sources = saved; }
    } guard(sources);
    Scene s;
    s.source = source;
    s.base_dir = base_dir;
    if (!name_default.empty()) s.name = name_default;
    std::map<std::string, const toml::node*> given;

    const std::set<std::string> sections{"system", "drive", "initial", "run", "output", "checkpoint", "trajectory"};
    for (const auto& [k, node] : table) {
        const std::string key(k.str());
        if (key == "measure") continue;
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
                    "unknown key; a scene has name, seed, [system], [drive], [initial], [run], [output], "
                    "[checkpoint], [trajectory] and [[measure]]");
        def->read(s, node, key);
        given[key] = &node;
    }
    s.config.seed = s.seed;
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
    }

    // Keys that depend on each other.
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
            const bool system = path.rfind("system.", 0) == 0 || path.rfind("drive.", 0) == 0;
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
    if (s.checkpoint_interval > 0 && s.burn_in.collisions && s.duration.collisions)
        fail_at(at("checkpoint.interval"), "checkpoint.interval",
                "is in simulated time, but the run is counted in collisions; use checkpoint.wall_interval");

    // Measurement windows that can be checked without running.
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
        if (m.during == During::burn_in && s.burn_in.value == 0)
            fail_at(find_path(mt, "during") ? find_path(mt, "during")->source() : r, base + ".during",
                    "\"burn_in\" needs run.burn_in > 0");
    }
    validate_with_library(s, &table);
    return s;
}

Scene load_scene_file(const std::string& path) {
    const toml::table t = parse_toml_file(path);
    const fs::path p(path);
    return parse_scene(t, path, p.parent_path().string(), p.stem().string());
}

void validate_with_library(const Scene& s, const toml::table* table) {
    if (!s.checkpoint_file.empty()) return;  // the checkpoint's configuration is checked when it loads
    // The library checks the configuration with a detached measurement,
    // without building a state.
    gg_measure_def probe;
    gg_measure_def_default(&probe, GG_MEASURE_COLLISION_RATE, sizeof probe);
    gg_measure* m = nullptr;
    // Memory running out is not the scene's fault.
    auto refused = [](gg_status st) {
        if (st == GG_ERR_OUT_OF_MEMORY) throw std::bad_alloc();
        return st != GG_OK;
    };
    if (refused(gg_measure_create_detached(&s.config, &probe, &m))) {
        const std::string msg = gg_last_error();
        // The library names the gg_config field; point at the scene key.
        static const std::pair<const char*, const char*> fields[] = {
            {"n_particles", "system.n_particles"}, {"box_length", "system.box_length"},
            {"area_fraction", "system.area_fraction"}, {"area fraction", "system.area_fraction"},
            {"diameter", "system.diameter"}, {"mass", "system.mass"},
            {"restitution", "system.restitution"}, {"rotation_max", "system.rotation_max_degrees"},
            {"kick_period", "drive.period"}, {"kick_amplitude", "drive.amplitude"},
            {"init_kT", "initial.kT"}, {"tc_time", "system.tc_time"}};
        std::string key = "system";
        for (const auto& [field, path] : fields)
            if (msg.find(field) != std::string::npos) {
                key = path;
                // Derived from each other: the one the scene gave.
                if (key == "system.diameter" || key == "system.area_fraction")
                    key = s.config.diameter > 0 ? "system.diameter" : "system.area_fraction";
                break;
            }
        const toml::node* n = find_path(table, key);
        fail_at(n ? n->source() : (table ? table->source() : toml::source_region{}), key, msg);
    }
    gg_measure_destroy(m);
    const toml::node* marr_node = table ? table->get("measure") : nullptr;
    const toml::array* marr = marr_node ? marr_node->as_array() : nullptr;
    for (size_t i = 0; i < s.measures.size(); ++i) {
        const MeasureSpec& spec = s.measures[i];
        gg_measure_def d = spec.def;
        d.start = NAN;
        d.stop = kInf;
        d.particles = spec.particles.empty() ? nullptr : spec.particles.data();
        if (!spec.particles.empty()) d.particle_count = static_cast<int64_t>(spec.particles.size());
        if (refused(gg_measure_create_detached(&s.config, &d, &m))) {
            const std::string msg = gg_last_error();
            const toml::table* mt = marr && i < marr->size() ? (*marr)[i].as_table() : nullptr;
            std::string key = "measure[" + std::to_string(i) + "]";
            toml::source_region r = mt ? mt->source() : (table ? table->source() : toml::source_region{});
            // Point at the key the library names, if the scene set it.
            for (const std::string& g : spec.given) {
                const size_t at = msg.find(g);
                const bool word = at != std::string::npos &&
                                  (at + g.size() == msg.size() || !std::isalnum(static_cast<unsigned char>(msg[at + g.size()])) ) &&
                                  msg[at + g.size()] != '_';
                if (word && mt && mt->get(g)) {
                    key += "." + g;
                    r = mt->get(g)->source();
                    break;
                }
            }
            fail_at(r, key, "measurement \"" + spec.name + "\": " + msg);
        }
        gg_measure_destroy(m);
    }
}

// ---- output ------------------------------------------------------------------

nlohmann::ordered_json scene_to_json(const Scene& s) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const Key& k : keys()) {
        const size_t dot = k.path.find('.');
        if (dot == std::string::npos)
            j[k.path] = k.write(s);
        else
            j[k.path.substr(0, dot)][k.path.substr(dot + 1)] = k.write(s);
    }
    // Derived values, for the reader (a checkpoint start fills them from the checkpoint).
    nlohmann::ordered_json measures = nlohmann::ordered_json::array();
    for (const MeasureSpec& m : s.measures) {
        nlohmann::ordered_json e;
        e["name"] = m.name;
        e["kind"] = m.kind;
        e["during"] = during_name(m.during);
        const KindInfo* kind = find_kind(m.kind_id);
        for (const MeasureKey& mk : measure_keys())
            if (kind_reads(*kind, mk.name)) e[mk.name] = mk.write(m);
        measures.push_back(e);
    }
    j["measure"] = measures;
    return j;
}

namespace {
void put_toml(toml::table& t, const std::string& key, const nlohmann::ordered_json& v, bool is_float) {
    if (v.is_null()) return;
    if (v.is_boolean()) t.insert_or_assign(key, v.get<bool>());
    else if (v.is_string()) t.insert_or_assign(key, v.get<std::string>());
    else if (v.is_number_float() || (is_float && v.is_number())) t.insert_or_assign(key, v.get<double>());
    else if (v.is_number_unsigned()) t.insert_or_assign(key, static_cast<int64_t>(v.get<uint64_t>()));
    else if (v.is_number_integer()) t.insert_or_assign(key, v.get<int64_t>());
    else if (v.is_array()) {
        toml::array a;
        for (const auto& e : v) {
            if (e.is_string()) a.push_back(e.get<std::string>());
            else if (e.is_number_integer()) a.push_back(e.get<int64_t>());
            else a.push_back(e.get<double>());
        }
        t.insert_or_assign(key, a);
    }
}
}  // namespace

namespace {
// TOML text of a table: toml++ writes doubles with 17 digits; this writes
// the shortest text that reads back to the same double (std::to_chars).
std::string emit_value(const toml::node& n) {
    if (auto v = n.as_floating_point()) {
        const double x = v->get();
        if (std::isnan(x)) return "nan";
        if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, x);
        std::string t(buf, r.ptr);
        if (t.find_first_of(".eE") == std::string::npos) t += ".0";
        return t;
    }
    if (auto v = n.as_integer()) return std::to_string(v->get());
    if (auto v = n.as_boolean()) return v->get() ? "true" : "false";
    if (auto v = n.as_string()) {
        std::string t = "\"";
        for (char c : v->get()) {
            if (c == '"' || c == '\\') t += '\\';
            if (c == '\n') {
                t += "\\n";
                continue;
            }
            t += c;
        }
        return t + "\"";
    }
    if (auto a = n.as_array()) {
        std::string t = "[";
        for (size_t i = 0; i < a->size(); ++i) t += (i ? ", " : "") + emit_value((*a)[i]);
        return t + "]";
    }
    return "\"\"";
}

std::string emit_toml(const toml::table& root) {
    std::string out;
    for (const auto& [k, v] : root)
        if (!v.is_table() && !(v.is_array() && v.as_array()->is_array_of_tables() && !v.as_array()->empty()))
            out += std::string(k.str()) + " = " + emit_value(v) + "\n";
    for (const auto& [k, v] : root)
        if (const toml::table* t = v.as_table()) {
            out += "\n[" + std::string(k.str()) + "]\n";
            for (const auto& [k2, v2] : *t) out += std::string(k2.str()) + " = " + emit_value(v2) + "\n";
        }
    for (const auto& [k, v] : root)
        if (v.is_array() && v.as_array()->is_array_of_tables() && !v.as_array()->empty())
            for (const auto& e : *v.as_array()) {
                out += "\n[[" + std::string(k.str()) + "]]\n";
                for (const auto& [k2, v2] : *e.as_table()) out += std::string(k2.str()) + " = " + emit_value(v2) + "\n";
            }
    return out;
}
}  // namespace

std::string scene_to_toml(const Scene& s) {
    toml::table root;
    for (const Key& k : keys()) {
        const nlohmann::ordered_json v = k.write(s);
        const bool is_float = k.type == "float";
        const size_t dot = k.path.find('.');
        if (dot == std::string::npos) {
            put_toml(root, k.path, v, is_float);
        } else {
            const std::string sec = k.path.substr(0, dot);
            if (!root.contains(sec)) root.insert(sec, toml::table{});
            // A checkpoint start must not repeat the system it carries.
            if (!s.checkpoint_file.empty() &&
                (sec == "system" || sec == "drive" ||
                 (sec == "initial" && k.path != "initial.checkpoint")))
                continue;
            if (k.path == "system.diameter" && s.config.diameter <= 0) continue;
            if (k.path == "system.area_fraction" && s.config.area_fraction <= 0) continue;
            if (k.path == "initial.file" && s.state_file.empty()) continue;
            if (k.path == "initial.checkpoint" && s.checkpoint_file.empty()) continue;
            put_toml(*root[sec].as_table(), k.path.substr(dot + 1), v, is_float);
        }
    }
    if (!s.checkpoint_file.empty()) root.erase("seed");
    toml::array measures;
    for (const MeasureSpec& m : s.measures) {
        toml::table e;
        e.insert("name", m.name);
        e.insert("kind", m.kind);
        e.insert("during", during_name(m.during));
        const KindInfo* kind = find_kind(m.kind_id);
        for (const MeasureKey& mk : measure_keys()) {
            if (!kind_reads(*kind, mk.name)) continue;
            if (mk.name == "start" && !m.start_given) continue;
            nlohmann::ordered_json v = mk.write(m);
            if (v.is_null()) {
                // nan (automatic) and inf (no end) are TOML values.
                const double x = mk.name == "stop" ? m.def.stop
                                 : mk.name == "fit_min" ? m.def.fit_min
                                 : mk.name == "fit_max" ? m.def.fit_max
                                 : mk.name == "fit2_min" ? m.def.fit2_min
                                                         : m.def.fit2_max;
                e.insert(mk.name, x);
                continue;
            }
            put_toml(e, mk.name, v, mk.type.rfind("float", 0) == 0);
        }
        measures.push_back(e);
    }
    root.insert("measure", measures);
    return emit_toml(root);
}

std::vector<KeyDoc> scene_key_docs() {
    std::vector<KeyDoc> out;
    const Scene s;
    for (const Key& k : keys()) {
        nlohmann::ordered_json v = k.write(s);
        std::string def = v.dump();
        if (k.path == "system.diameter") def = "0 (derived from system.area_fraction)";
        if (k.path == "output.directory") def = "\"\" (the scene's name)";
        if (k.path == "name") def = "the file's stem (\"fig1\" for the built-in scene)";
        if (v.is_number_float()) def = num(v.get<double>());
        out.push_back(KeyDoc{k.path, k.type, def, k.unit, k.doc});
    }
    for (const MeasureKey& mk : measure_keys()) {
        std::string kinds;
        for (const KindInfo& kd : measure_kinds())
            if (kind_reads(kd, mk.name)) kinds += std::string(kinds.empty() ? "" : ", ") + kd.name;
        // The library's default for each kind that reads the key.
        std::string def;
        std::set<std::string> texts;
        for (const KindInfo& kd : measure_kinds()) {
            if (!kind_reads(kd, mk.name)) continue;
            MeasureSpec m = make_measure(kd, kd.name, During::run);
            nlohmann::ordered_json v = mk.write(m);
            std::string text = v.is_number_float() ? num(v.get<double>()) : v.dump();
            if (mk.name == "start") text = "when `during` begins";
            if (v.is_null() && mk.name != "start") text = mk.name == "stop" ? "inf" : "nan";
            def += std::string(def.empty() ? "" : "; ") + kd.name + ": " + text;
            texts.insert(text);
        }
        if (texts.size() == 1) def = *texts.begin();  // the same for every kind
        out.push_back(KeyDoc{"measure." + mk.name, mk.type, def, mk.unit, mk.doc + " Read by: " + kinds + "."});
    }
    return out;
}

}  // namespace ggp
