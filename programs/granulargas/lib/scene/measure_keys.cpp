// SPDX-License-Identifier: GPL-3.0-or-later
// The keys of a [[measure]] table (one table, as for the scene's keys),
// the measurement kinds the program knows and the keys each reads, the
// default measurements, and the parse of one [[measure]].
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>

#include "scene/key_table.hpp"
#include "scene/values.hpp"

namespace ggp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::vector<std::string> kWindows{"hann", "rectangular"};

// Appends MeasureKeys: any key, a real field of gg_measure_def, an integer one.
struct MeasureKeyAdder {
    std::vector<MeasureKey>& v;
    void operator()(std::string name, std::string type, std::string unit, std::string doc, MeasureKey::Reader read,
                    MeasureKey::Writer write) {
        v.push_back(MeasureKey{std::move(name), std::move(type), std::move(unit), std::move(doc), std::move(read),
                               std::move(write)});
    }
    void real(const char* name, double gg_measure_def::*f, double lo, bool lo_open, const char* unit, const char* doc,
              bool allow_nan) {
        (*this)(name, allow_nan ? "float or nan" : "float", unit, doc,
                [f, lo, lo_open, allow_nan](MeasureSpec& m, const toml::node& n, const std::string& key) {
                    m.def.*f = real_in(n, key, lo, kInf, lo_open, false, allow_nan);
                },
                [f](const MeasureSpec& m) { return nan_null(m.def.*f); });
    }
    void integer(const char* name, int64_t gg_measure_def::*f, int64_t lo, int64_t hi, const char* doc) {
        (*this)(name, "integer", "", doc,
                [f, lo, hi](MeasureSpec& m, const toml::node& n, const std::string& key) { m.def.*f = integer_in(n, key, lo, hi); },
                [f](const MeasureSpec& m) { return nlohmann::ordered_json(m.def.*f); });
    }
};

void window_keys(MeasureKeyAdder& add) {
    add.real("interval", &gg_measure_def::interval, 0, true, "time or collisions",
             "Sampling interval (> 0), in the unit interval_unit names.", false);
    add("interval_unit", "choice: time, collisions", "",
        "Unit of interval: simulated time, or collisions per disk (during = \"run\" only: converted to time when the run "
        "begins, with the mean collision rate of the burn-in, 2 C / (N t), so that hot and cold systems sample the same "
        "number of mean free times).",
        [](MeasureSpec& m, const toml::node& n, const std::string& key) {
            m.interval_collisions = read_choice(n, key, {"time", "collisions"}) == "collisions";
        },
        [](const MeasureSpec& m) { return nlohmann::ordered_json(m.interval_collisions ? "collisions" : "time"); });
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
}

void shape_keys(MeasureKeyAdder& add) {
    add("axis", "choice: auto, x, y", "", "The profile's axis z (auto: gravity's, else the walled one, else the shear's gradient; x or y: that one, in any box).",
        [](MeasureSpec& m, const toml::node& n, const std::string& key) {
            const std::string a = read_choice(n, key, {"auto", "x", "y"});
            m.def.axis = a == "x" ? 0 : a == "y" ? 1 : -1;
        },
        [](const MeasureSpec& m) { return nlohmann::ordered_json(m.def.axis == 0 ? "x" : m.def.axis == 1 ? "y" : "auto"); });
    add.integer("bins", &gg_measure_def::bins, 0, 1000000, "Histogram or radial bins (per decade on logarithmic scales); 0 = the kind's automatic choice.");
    add.real("range_max", &gg_measure_def::range_max, 0, false, "kind's", "Upper end of a histogram (velocity: v^2) or k range (structure: 1/length); 0 = automatic.", false);
    add.real("cell_size", &gg_measure_def::cell_size, 0, true, "sigma", "Coarse-graining cell side (correlations), in diameters.", false);
    add.integer("segment_length", &gg_measure_def::segment_length, 0, int64_t{1} << 30, "Welch segment length, in points (tracers: 0 = the whole series).");
    add.integer("capacity", &gg_measure_def::capacity, 0, int64_t{1} << 40, "Most items stored (places, snapshots, series, samples).");
    add.integer("blocks", &gg_measure_def::blocks, 2, 1000, "Blocks for the error bars within a replica, in [2, 1000].");
}

void tracer_keys(MeasureKeyAdder& add) {
    add("particles", "array of integers", "", "Indices of the tracer disks (distinct, in [0, N)); [] = particle_count disks evenly spaced.",
        [](MeasureSpec& m, const toml::node& n, const std::string& key) {
            const toml::array* a = n.as_array();
            if (!a) fail_at(n.source(), key, "expected an array of disk indices");
            m.particles.clear();
            for (const toml::node& e : *a) m.particles.push_back(integer_in(e, key, 0, 100000000 - 1));
        },
        [](const MeasureSpec& m) { return nlohmann::ordered_json(m.particles); });
    add.integer("particle_count", &gg_measure_def::particle_count, 1, 100000000, "Number of tracers when particles = [].");
}

void stream_keys(MeasureKeyAdder& add) {
    add.real("repeat_window", &gg_measure_def::repeat_window, 0, false, "time",
             "Leave out the immediate same-pair repeats, collisions of the pair both disks last collided with, at most "
             "this much later (0 keeps every collision; repeats: what counts as one, 1e-9).",
             false);
    add("results", "array of strings", "",
        "The results kept in the run's files, by the library's names ([] = all); large arrays not listed are not "
        "written (e.g. the places of a long record: results = [\"log_frequency\", \"log_power\", \"log_power_error\", "
        "\"alpha\", \"alpha_error\"]).",
        [](MeasureSpec& m, const toml::node& n, const std::string& key) {
            const toml::array* a = n.as_array();
            if (!a) fail_at(n.source(), key, "expected an array of result names");
            m.results.clear();
            for (const toml::node& e : *a) m.results.push_back(read_string(e, key));
        },
        [](const MeasureSpec& m) { return nlohmann::ordered_json(m.results); });
}

void fit_keys(MeasureKeyAdder& add) {
    add.real("fit_min", &gg_measure_def::fit_min, -kInf, false, "axis", "Fit range, lower end, in the unit of the fitted axis; nan = automatic.", true);
    add.real("fit_max", &gg_measure_def::fit_max, -kInf, false, "axis", "Fit range, upper end; nan = automatic.", true);
    add.real("fit2_min", &gg_measure_def::fit2_min, -kInf, false, "axis", "Second fit range (tracers: high frequencies), lower end; nan = automatic.", true);
    add.real("fit2_max", &gg_measure_def::fit2_max, -kInf, false, "axis", "Second fit range, upper end; nan = automatic.", true);
}

}  // namespace

const std::vector<MeasureKey>& measure_keys() {
    static const std::vector<MeasureKey> k = [] {
        std::vector<MeasureKey> v;
        MeasureKeyAdder add{v};
        for (void (*section)(MeasureKeyAdder&) : {window_keys, shape_keys, tracer_keys, stream_keys, fit_keys})
            section(add);
        return v;
    }();
    return k;
}

bool MeasureSpec::keeps(const std::string& name) const {
    return results.empty() || name == "callback_seconds" || std::find(results.begin(), results.end(), name) != results.end();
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
    std::vector<std::string> kind_names;
    for (const KindInfo& k : measure_kinds()) kind_names.push_back(k.name);
    const toml::node* kind_node = t.get("kind");
    if (!kind_node) fail_at(t.source(), base, "needs kind = one of " + join(kind_names));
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

const std::vector<KindInfo>& measure_kinds() {
    static const std::vector<KindInfo> k{
        {"energy", GG_MEASURE_ENERGY, "interval interval_unit start stop frame blocks capacity fit_min fit_max results",
         "Fig. 1: energy per particle E(t) = (1/N) sum (1/2) m v^2, its mean and the fit E_inf + A exp(-t/tau)"},
        {"collision_rate", GG_MEASURE_COLLISION_RATE, "interval interval_unit start stop blocks capacity repeat_window results",
         "Fig. 2: collision count C(t) and the rate gamma"},
        {"snapshots", GG_MEASURE_SNAPSHOTS, "interval interval_unit start stop frame capacity results",
         "Fig. 3(a): configurations (positions, velocities)"},
        {"dissipation_places", GG_MEASURE_DISSIPATION_PLACES,
         "start stop capacity segment_length window bins fit_min fit_max repeat_window results",
         "Figs. 3(b), 4: collision places and their power spectrum P ~ f^-alpha"},
        {"velocity", GG_MEASURE_VELOCITY, "interval interval_unit start stop frame bins range_max blocks capacity results",
         "Fig. 5: velocity distributions, T_g = <v^2>, kurtosis, a2"},
        {"correlations", GG_MEASURE_CORRELATIONS, "interval interval_unit start stop frame cell_size bins blocks results",
         "Fig. 7: real-space correlations C_rhorho, C_par, C_perp, C_ee"},
        {"structure", GG_MEASURE_STRUCTURE,
         "interval interval_unit start stop frame range_max capacity bins blocks fit_min fit_max results",
         "Figs. 8, 9: structure factors S_rho(k), S_v(k) and their exponents"},
        {"dissipated_energy", GG_MEASURE_DISSIPATED_ENERGY, "start stop bins capacity fit_min fit_max repeat_window results",
         "Fig. 10: distribution of the energy dissipated per collision, mu, Delta"},
        {"tracers", GG_MEASURE_TRACERS,
         "interval interval_unit start stop particles particle_count capacity segment_length window bins fit_min fit_max "
         "fit2_min fit2_max results",
         "Fig. 11: tracer trajectories, mean-square displacement, spectra, the centre-of-mass walk"},
        {"repeats", GG_MEASURE_REPEATS, "interval interval_unit start stop repeat_window results",
         "Figs. 2, 4: immediate same-pair repeats, the collision rate with and without them"},
        {"place_windows", GG_MEASURE_PLACE_WINDOWS,
         "interval interval_unit start stop capacity segment_length window bins fit_min fit_max cell_size repeat_window "
         "results",
         "Figs. 3, 4 per window of capacity places: alpha, the places' index of dispersion and the disks'"},
        {"species", GG_MEASURE_SPECIES,
         "interval interval_unit start stop frame bins range_max blocks capacity fit_min results",
         "Beyond the paper: per species of a mixture (or rough disks) the partial and rotational temperatures, "
         "their ratios, a2, collision rates per pair of species, the scaled speed distribution"},
        {"profile", GG_MEASURE_PROFILE, "interval interval_unit start stop frame axis bins blocks capacity fit_min results",
         "Beyond the paper, walls, gravity and shear: density, mean velocity and temperature profiles along `axis` "
         "(auto: gravity, else the walled axis, else the shear's gradient), the centre of mass height and its "
         "fluctuation"},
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

}  // namespace ggp
