// SPDX-License-Identifier: GPL-3.0-or-later
// The scene's keys, one table (Key: path, type, unit, documentation, how to
// read it into a Scene and how to write it back), section by section. The
// parser, the resolved output and `granulargas defaults` all come from it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "base/output_folder.hpp"
#include "scene/key_table.hpp"
#include "scene/values.hpp"

namespace ggp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

const std::vector<std::string> kRotation{"rotate_anyway", "resample", "skip"};
const std::vector<std::string> kDraws{"stream", "keyed"};  // index = gg_rotation_draws
// By gg_drive_kind (its index); GG_DRIVE_THERMOSTAT is named, not offered as a choice.
const std::vector<std::string> kDrive{"none", "periodic", "poisson", "thermostat"};
const std::vector<std::string> kKick{"uniform", "gaussian"};
const std::vector<std::string> kCom{"subtract", "free"};
const std::vector<std::string> kPositions{"random", "square_lattice", "hex_lattice", "compressed", "file"};
const std::vector<std::string> kLaws{"constant", "viscoelastic"};
const std::vector<std::string> kVelocities{"maxwell", "at_rest", "file"};
const std::vector<std::string> kUnits{"time", "collisions"};
const std::vector<std::string> kBoundaries{"periodic", "walls"};  // index = gg_boundary
const std::vector<std::string> kWalls{"none", "x_low", "x_high", "y_low", "y_high"};  // index = gg_wall
const std::vector<std::string> kPaths{"sine", "sawtooth"};  // index = gg_vibration_path

nlohmann::ordered_json span_value(const Span& s) {
    if (s.collisions) return static_cast<int64_t>(s.value);
    return s.value;
}

// Appends a Key to the table.
struct KeyAdder {
    std::vector<Key>& v;
    void operator()(std::string path, std::string type, std::string unit, std::string doc, Key::Reader read,
                    Key::Writer write) {
        v.push_back(Key{std::move(path), std::move(type), std::move(unit), std::move(doc), std::move(read),
                        std::move(write)});
    }
};

void identity_keys(KeyAdder& add) {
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
}

void system_keys(KeyAdder& add) {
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
    add("system.rotation_draws", "choice: stream, keyed", "",
        "Where the rotation angles come from: one stream in the order of the collisions, or keyed by the pair's ids and "
        "the collision time (a different trajectory, the same gas; docs/model.md).",
        [](Scene& s, const toml::node& n, const std::string& key) {
            const std::string c = read_choice(n, key, kDraws);
            s.config.rotation_draws = static_cast<int32_t>(std::find(kDraws.begin(), kDraws.end(), c) - kDraws.begin());
        },
        [](const Scene& s) { return nlohmann::ordered_json(kDraws.at(static_cast<size_t>(s.config.rotation_draws))); });
    add("system.tc_time", "float", "time", "TC model against inelastic collapse: a collision within tc_time of either disk's previous one is elastic; 0 = off.",
        [](Scene& s, const toml::node& n, const std::string& key) { s.config.tc_time = real_in(n, key, 0, kInf, false, true); },
        [](const Scene& s) { return nlohmann::ordered_json(s.config.tc_time); });
}

void drive_keys(KeyAdder& add) {
    add("drive.kind", "choice: periodic, poisson, thermostat, none", "",
        "Kicks at t = k T (periodic, the paper's), at Poisson times of mean spacing T, a thermostat (no kicks: at every "
        "t = k T the velocities relative to the flow are scaled to the temperature initial.kT > 0), or none (a free gas).",
        [](Scene& s, const toml::node& n, const std::string& key) {
            const std::string c = read_choice(n, key, {"periodic", "poisson", "thermostat", "none"});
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
}

void collision_keys(KeyAdder& add) {
    add("collision.tangential_restitution", "float", "", "Rough disks: tangential restitution beta in [-1, 1]; -1 is smooth (no spin), +1 perfectly rough.",
        [](Scene& s, const toml::node& n, const std::string& key) { s.config.tangential_restitution = real_in(n, key, -1, 1, false, false); },
        [](const Scene& s) { return nlohmann::ordered_json(s.config.tangential_restitution); });
    add("collision.inertia", "float", "", "Moment of inertia q = I / (m r^2) in (0, 1] of every disk (1/2 uniform, 1 a ring), with q m >= 1 / GG_MAGNITUDE_LIMIT; a species may set its own. Matters only for rough disks.",
        [](Scene& s, const toml::node& n, const std::string& key) { s.config.inertia = real_in(n, key, 0, 1, true, false); },
        [](const Scene& s) { return nlohmann::ordered_json(s.config.inertia); });
    add("collision.restitution_law", "choice: constant, viscoelastic", "",
        "Normal restitution: constant (system.restitution, or a pair of species' own) or viscoelastic (Brilliantov and Poeschel, e(g) = 1 - C1 delta g^(1/5) + C2 delta^2 g^(2/5) of the normal impact speed g; docs/mixtures.md).",
        [](Scene& s, const toml::node& n, const std::string& key) {
            const std::string c = read_choice(n, key, kLaws);
            s.config.restitution_law = c == "viscoelastic" ? GG_RESTITUTION_VISCOELASTIC : GG_RESTITUTION_CONSTANT;
        },
        [](const Scene& s) {
            return nlohmann::ordered_json(s.config.restitution_law == GG_RESTITUTION_VISCOELASTIC ? "viscoelastic" : "constant");
        });
    add("collision.viscoelastic_delta", "float", "(length/time)^(-1/5)", "delta >= 0 of the viscoelastic law (read only with restitution_law = \"viscoelastic\").",
        [](Scene& s, const toml::node& n, const std::string& key) { s.config.viscoelastic_delta = real_in(n, key, 0, kInf, false, true); },
        [](const Scene& s) { return nlohmann::ordered_json(s.config.viscoelastic_delta); });
}

void initial_keys(KeyAdder& add) {
    add("initial.positions", "choice: random, square_lattice, hex_lattice, compressed, file", "",
        "Initial positions: random sequential addition, a lattice, random overlapping disks compressed out of their overlaps (dense gases and mixtures, phi up to 0.7 and beyond), or the x, y columns of initial.file.",
        [](Scene& s, const toml::node& n, const std::string& key) { s.positions = read_choice(n, key, kPositions); },
        [](const Scene& s) { return nlohmann::ordered_json(s.positions); });
    add("initial.velocities", "choice: maxwell, at_rest, file", "",
        "Initial velocities: Maxwellian with energy exactly N kT, at rest, or the vx, vy columns of initial.file.",
        [](Scene& s, const toml::node& n, const std::string& key) { s.velocities = read_choice(n, key, kVelocities); },
        [](const Scene& s) { return nlohmann::ordered_json(s.velocities); });
    add("initial.kT", "float", "energy", "kT of the initial Maxwellian (kinetic energy per disk); the paper's E(0) = 1.65e-3.",
        [](Scene& s, const toml::node& n, const std::string& key) { s.config.init_kT = real_in(n, key, 0, kInf, false, true); },
        [](const Scene& s) { return nlohmann::ordered_json(s.config.init_kT); });
    add("initial.file", "string", "", "CSV file with a header and N rows: columns x, y (length) and, for velocities = \"file\", vx, vy (length/time) and optionally w (spin, 1/time). Relative to the scene file.",
        [](Scene& s, const toml::node& n, const std::string& key) { s.state_file = read_string(n, key); },
        [](const Scene& s) { return nlohmann::ordered_json(s.state_file); });
    add("initial.checkpoint", "string", "", "Start from this checkpoint (gg_sim_save_file, or a run's checkpoint.ggck): it defines the system, the drive, the state and the random streams. Relative to the scene file.",
        [](Scene& s, const toml::node& n, const std::string& key) { s.checkpoint_file = read_string(n, key); },
        [](const Scene& s) { return nlohmann::ordered_json(s.checkpoint_file); });
}

void run_keys(KeyAdder& add) {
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
}

void output_keys(KeyAdder& add) {
    add("output.directory", "string", "", "Output folder, below the working directory (no \"..\", not absolute: -o names any other); \"\" = the scene's name.",
        [](Scene& s, const toml::node& n, const std::string& key) {
            s.directory = read_string(n, key);
            const std::string problem = output_path_problem(s.directory);
            if (!problem.empty()) fail_at(n.source(), key, "\"" + s.directory + "\" " + problem);
        },
        [](const Scene& s) { return nlohmann::ordered_json(s.directory); });
    add("output.figures", "bool", "", "Draw a PNG per measurement with matplotlib (\"Figures\" below); a missing plotter never fails the run.",
        [](Scene& s, const toml::node& n, const std::string& key) { s.figures = read_bool(n, key); },
        [](const Scene& s) { return nlohmann::ordered_json(s.figures); });

    add("checkpoint.interval", "float", "time", "Write a checkpoint every this much simulated time; 0 = only on SIGINT/SIGTERM and at the end.",
        [](Scene& s, const toml::node& n, const std::string& key) { s.checkpoint_interval = real_in(n, key, 0, kInf, false, true); },
        [](const Scene& s) { return nlohmann::ordered_json(s.checkpoint_interval); });
    add("checkpoint.wall_interval", "float", "second", "Also write one after this much wall-clock time since the last; 0 = never.",
        [](Scene& s, const toml::node& n, const std::string& key) { s.checkpoint_wall_interval = real_in(n, key, 0, kInf, false, true); },
        [](const Scene& s) { return nlohmann::ordered_json(s.checkpoint_wall_interval); });
}

void trajectory_keys(KeyAdder& add) {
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
}

void wall_keys(KeyAdder& add) {
    auto boundary = [&](const std::string& path, int32_t gg_config::*field, const char* axis) {
        add(path, "choice: periodic, walls", "",
            std::string("What bounds the box along ") + axis + ": periodic (the paper's), or a flat hard wall at " + axis +
                " = 0 and " + axis + " = L (docs/walls.md).",
            [field](Scene& s, const toml::node& n, const std::string& key) {
                const std::string c = read_choice(n, key, kBoundaries);
                s.config.*field = static_cast<int32_t>(std::find(kBoundaries.begin(), kBoundaries.end(), c) - kBoundaries.begin());
            },
            [field](const Scene& s) { return nlohmann::ordered_json(kBoundaries.at(static_cast<size_t>(s.config.*field))); });
    };
    auto real = [&](const std::string& path, double gg_config::*field, const std::string& unit, double lo, double hi,
                    bool lo_open, bool hi_open, const std::string& doc) {
        add(path, "float", unit, doc,
            [=](Scene& s, const toml::node& n, const std::string& key) { s.config.*field = real_in(n, key, lo, hi, lo_open, hi_open); },
            [field](const Scene& s) { return nlohmann::ordered_json(s.config.*field); });
    };
    boundary("walls.x", &gg_config::boundary_x, "x");
    boundary("walls.y", &gg_config::boundary_y, "y");
    real("walls.restitution", &gg_config::wall_restitution, "", 0, 1, false, false,
         "Normal restitution e_w of the walls, in [0, 1]; tangential velocity and spin are kept unless "
         "walls.tangential_restitution makes the walls rough.");
    real("walls.tangential_restitution", &gg_config::wall_tangential_restitution, "", -1, 1, false, false,
         "Tangential restitution beta_w of the walls, in [-1, 1]: the contact point's tangential velocity becomes "
         "-beta_w times itself (-1: smooth walls; +1: perfectly rough; docs/walls.md, \"Rough walls\").");
    real("walls.elastic_speed", &gg_config::wall_elastic_speed, "length/time", 0, kInf, false, true,
         "Impacts on a wall slower than this are elastic (against a disk's collapse on an inelastic floor); 0 = off.");
    add("walls.vibrating", "choice: none, x_low, x_high, y_low, y_high", "",
        "The wall that vibrates, displaced inward by A (1 + sin(phase + omega t)); y_low is a vibrated bed's floor.",
        [](Scene& s, const toml::node& n, const std::string& key) {
            const std::string c = read_choice(n, key, kWalls);
            s.config.vibrating_wall = static_cast<int32_t>(std::find(kWalls.begin(), kWalls.end(), c) - kWalls.begin());
        },
        [](const Scene& s) { return nlohmann::ordered_json(kWalls.at(static_cast<size_t>(s.config.vibrating_wall))); });
    add("walls.vibration_path", "choice: sine, sawtooth", "",
        "The vibrating wall's path: sine, or sawtooth (inward at A omega / pi from 0 to 2 A, then back at once).",
        [](Scene& s, const toml::node& n, const std::string& key) {
            const std::string c = read_choice(n, key, kPaths);
            s.config.vibration_path = static_cast<int32_t>(std::find(kPaths.begin(), kPaths.end(), c) - kPaths.begin());
        },
        [](const Scene& s) { return nlohmann::ordered_json(kPaths.at(static_cast<size_t>(s.config.vibration_path))); });
    real("walls.vibration_amplitude", &gg_config::vibration_amplitude, "length", 0, kInf, false, true,
         "Amplitude A >= 0 of the vibrating wall (2 A + the largest diameter below L / 2).");
    real("walls.vibration_frequency", &gg_config::vibration_frequency, "radian/time", 0, kInf, false, true,
         "Angular frequency omega >= 0 of the vibrating wall (A omega within a quarter of the speed limit; while A > 0, a period of at least GG_MIN_KICK_PERIOD_FRACTION of the time scale the kick period obeys).");
    real("walls.vibration_phase", &gg_config::vibration_phase, "radian", -kInf, kInf, true, true,
         "Phase of the vibrating wall at t = 0.");
    real("gravity.x", &gg_config::gravity_x, "length/time^2", -kInf, kInf, true, true,
         "x component of the uniform acceleration g; nonzero only when walls.x = \"walls\".");
    real("gravity.y", &gg_config::gravity_y, "length/time^2", -kInf, kInf, true, true,
         "y component of g (e.g. -1 for a bed on its floor); nonzero only when walls.y = \"walls\".");
}

void shear_keys(KeyAdder& add) {
    add("shear.rate", "float", "1/time",
        "Shear rate gamma_dot >= 0 of Lees-Edwards boundaries (the uniform shear flow u_x(y) = gamma_dot (y - L/2), "
        "docs/shear.md); 0 is the periodic box. Needs periodic walls and no gravity; any drive.kind.",
        [](Scene& s, const toml::node& n, const std::string& key) { s.config.shear_rate = real_in(n, key, 0, kInf, false, true); },
        [](const Scene& s) { return nlohmann::ordered_json(s.config.shear_rate); });
    add("shear.interval", "float", "time",
        "Simulated time between the samples of the kinetic stress and the temperature of a sheared scene (> 0).",
        [](Scene& s, const toml::node& n, const std::string& key) { s.shear_interval = real_in(n, key, 0, kInf, true, true); },
        [](const Scene& s) { return nlohmann::ordered_json(s.shear_interval); });
    add("shear.initial_flow", "bool", "",
        "Add the imposed flow gamma_dot (y - L/2) to the initial x velocities (not to initial.file's or a checkpoint's); "
        "false builds it from the boundary by viscous diffusion.",
        [](Scene& s, const toml::node& n, const std::string& key) { s.shear_initial_flow = read_bool(n, key); },
        [](const Scene& s) { return nlohmann::ordered_json(s.shear_initial_flow); });
}

}  // namespace

bool default_when_periodic(const std::string& path) {
    return path.rfind("walls.", 0) == 0 || path.rfind("gravity.", 0) == 0 || path.rfind("shear.", 0) == 0 ||
           path == "system.rotation_draws";
}

const std::vector<Key>& keys() {
    static const std::vector<Key> k = [] {
        std::vector<Key> v;
        KeyAdder add{v};
        for (void (*section)(KeyAdder&) : {identity_keys, system_keys, collision_keys, drive_keys, wall_keys, shear_keys, initial_keys,
                                           run_keys, output_keys, trajectory_keys})
            section(add);
        return v;
    }();
    return k;
}

bool left_out(const Key& k, const Scene& s) {
    static const Scene defaults;
    return default_when_periodic(k.path) && k.write(s) == k.write(defaults);
}

const Key* find_key(const std::string& path) {
    for (const Key& k : keys())
        if (k.path == path) return &k;
    return nullptr;
}

}  // namespace ggp
