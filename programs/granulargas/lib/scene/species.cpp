// SPDX-License-Identifier: GPL-3.0-or-later
// The scene's [[species]] list (a mixture): each species' keys, the rules
// between them, how they are written back, and the gg_mixture they make.
#include "scene/species.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "scene/key_table.hpp"
#include "scene/values.hpp"

namespace ggp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct SpeciesKey {
    const char* name;
    const char* type;
    const char* unit;
    const char* def;
    const char* doc;
};

const SpeciesKey kKeys[] = {
    {"name", "string", "", "\"species<i>\"", "Name of the species (unique; names its rows in the species measurement)."},
    {"count", "integer", "", "(count or fraction)",
     "Disks of this species, >= 0; the counts add up to system.n_particles. Give count in every species or fraction in every one."},
    {"fraction", "float", "", "(count or fraction)",
     "Share of system.n_particles in [0, 1]; the fractions add up to 1 (within 1e-9). Counts are rounded, the last species takes the rest."},
    {"diameter", "float", "sigma", "1",
     "Diameter in units of sigma (system.diameter, or the unit that makes all species cover system.area_fraction), > 0."},
    {"mass", "float", "system.mass", "1", "Mass in units of system.mass, > 0."},
    {"inertia", "float", "", "collision.inertia", "q = I / (m r^2) in (0, 1] of this species' disks (rough disks only)."},
    {"kick_amplitude", "float", "length/time", "drive.amplitude", "This species' kick amplitude dV >= 0."},
    {"restitution", "array of floats", "", "system.restitution for every pair",
     "Row s of the normal restitution per pair of species: S values in [0, 1] (nan: the pair follows system.restitution); "
     "the matrix must be symmetric. Used by restitution_law = \"constant\"."},
};

bool known_key(const std::string& k) {
    for (const SpeciesKey& sk : kKeys)
        if (k == sk.name) return true;
    return false;
}

std::string key_names() {
    std::vector<std::string> v;
    for (const SpeciesKey& sk : kKeys) v.emplace_back(sk.name);
    return join(v);
}

SpeciesSpec read_one(const toml::table& t, size_t i, size_t count, std::set<std::string>& names) {
    const std::string base = "species[" + std::to_string(i) + "]";
    SpeciesSpec sp;
    sp.name = "species" + std::to_string(i);
    for (const auto& [k, node] : t) {
        const std::string key(k.str());
        const std::string path = base + "." + key;
        if (!known_key(key)) fail_at(k.source(), path, "unknown key; a species has " + key_names());
        sp.given.push_back(key);
        if (key == "name") sp.name = read_string(node, path);
        else if (key == "count") sp.count = integer_in(node, path, 0, 100000000);
        else if (key == "fraction") sp.fraction = real_in(node, path, 0, 1, false, false);
        else if (key == "diameter") sp.diameter = real_in(node, path, 0, kInf, true, true);
        else if (key == "mass") sp.mass = real_in(node, path, 0, kInf, true, true);
        else if (key == "inertia") sp.inertia = real_in(node, path, 0, 1, true, false);
        else if (key == "kick_amplitude") sp.kick_amplitude = real_in(node, path, 0, kInf, false, true);
        else if (key == "restitution") {
            const toml::array* a = node.as_array();
            if (!a || a->size() != count)
                fail_at(node.source(), path,
                        "expected an array of " + std::to_string(count) + " restitutions (one per species)");
            for (size_t j = 0; j < a->size(); ++j)
                sp.restitution.push_back(real_in((*a)[j], path + "[" + std::to_string(j) + "]", 0, 1, false, false, true));
        }
    }
    if (sp.name.empty()) fail_at(t.source(), base + ".name", "must not be empty");
    if (!names.insert(sp.name).second) fail_at(t.source(), base + ".name", "\"" + sp.name + "\" is used twice");
    if ((sp.count >= 0) == !std::isnan(sp.fraction))
        fail_at(t.source(), base, "give exactly one of count and fraction");
    return sp;
}

const toml::node* species_node(const toml::table& table, size_t i, const char* key) {
    const toml::node* a = table.get("species");
    const toml::table* t = a && a->as_array() && i < a->as_array()->size() ? (*a->as_array())[i].as_table() : nullptr;
    return t ? t->get(key) : nullptr;
}

toml::source_region where(const toml::table& table, size_t i, const char* key) {
    const toml::node* n = species_node(table, i, key);
    if (n) return n->source();
    const toml::node* a = table.get("species");
    return a ? a->source() : table.source();
}

// Counts from fractions; all counts or all fractions; they add up.
void resolve_counts(const toml::table& table, Scene& s) {
    const size_t S = s.species.size();
    const bool by_count = s.species[0].count >= 0;
    const int64_t n = s.config.n_particles;
    for (size_t i = 0; i < S; ++i)
        if ((s.species[i].count >= 0) != by_count)
            fail_at(where(table, i, by_count ? "fraction" : "count"), "species[" + std::to_string(i) + "]",
                    "give count in every species or fraction in every one, not both kinds");
    if (by_count) {
        int64_t sum = 0;
        for (const SpeciesSpec& sp : s.species) sum += sp.count;
        if (sum != n)
            fail_at(where(table, S - 1, "count"), "species[" + std::to_string(S - 1) + "].count",
                    "the counts add up to " + std::to_string(sum) + ", not system.n_particles = " + std::to_string(n));
        return;
    }
    double fsum = 0;
    for (const SpeciesSpec& sp : s.species) fsum += sp.fraction;
    if (std::fabs(fsum - 1) > 1e-9)
        fail_at(where(table, S - 1, "fraction"), "species[" + std::to_string(S - 1) + "].fraction",
                "the fractions add up to " + num(fsum) + ", not 1");
    int64_t used = 0;
    for (size_t i = 0; i + 1 < S; ++i) {
        s.species[i].count = static_cast<int64_t>(std::floor(s.species[i].fraction * static_cast<double>(n) + 0.5));
        used += s.species[i].count;
    }
    if (used > n)
        fail_at(where(table, S - 1, "fraction"), "species[" + std::to_string(S - 1) + "].fraction",
                "rounded counts of the other species exceed system.n_particles");
    s.species[S - 1].count = n - used;
}

void check_symmetric(const toml::table& table, const Scene& s) {
    const size_t S = s.species.size();
    bool any = false;
    for (const SpeciesSpec& sp : s.species) any = any || !sp.restitution.empty();
    if (!any) return;
    for (size_t a = 0; a < S; ++a) {
        if (s.species[a].restitution.empty())
            fail_at(where(table, a, "name"), "species[" + std::to_string(a) + "].restitution",
                    "missing: when one species gives its row of pair restitutions, every species does");
        for (size_t b = 0; b < a; ++b) {
            const double x = s.species[a].restitution[b], y = s.species[b].restitution[a];
            if (!(x == y || (std::isnan(x) && std::isnan(y))))
                fail_at(where(table, a, "restitution"),
                        "species[" + std::to_string(a) + "].restitution[" + std::to_string(b) + "]",
                        num(x) + " differs from species[" + std::to_string(b) + "].restitution[" + std::to_string(a) +
                            "] = " + num(y) + ": the matrix of pair restitutions must be symmetric");
        }
    }
}

// Kinds that weigh every disk with one mass (the library refuses them for
// species of different masses): refused here by name; the default list
// trades them for a species measurement.
void check_measures(const toml::table& table, Scene& s) {
    bool mixed = false;
    for (const SpeciesSpec& sp : s.species) mixed = mixed || sp.mass != s.species[0].mass;
    if (!mixed) return;
    auto one_mass = [](const MeasureSpec& m) {
        return m.kind == "energy" || m.kind == "velocity" || m.kind == "correlations";
    };
    const toml::node* list = table.get("measure");
    if (!list) {
        s.measures.erase(std::remove_if(s.measures.begin(), s.measures.end(), one_mass), s.measures.end());
        MeasureSpec sp = make_measure(*find_kind("species"), "species", During::run);
        sp.given = {"kind", "name"};
        s.measures.insert(s.measures.begin(), sp);
        return;
    }
    for (size_t i = 0; i < s.measures.size(); ++i) {
        if (!one_mass(s.measures[i])) continue;
        const toml::array* a = list->as_array();
        const toml::table* mt = a && i < a->size() ? (*a)[i].as_table() : nullptr;
        const toml::node* k = mt ? mt->get("kind") : nullptr;
        fail_at(k ? k->source() : list->source(), "measure[" + std::to_string(i) + "].kind",
                "kind \"" + s.measures[i].kind + "\" weighs every disk with one mass, and the species have different "
                "masses; kind \"species\" measures each species");
    }
}

}  // namespace

void read_species(const toml::table& table, Scene& s) {
    const toml::node* node = table.get("species");
    if (!node) return;
    const toml::array* a = node->as_array();
    if (!a || (!a->empty() && !a->is_array_of_tables()))
        fail_at(node->source(), "species", "expected an array of tables: [[species]] ...");
    if (a->size() > GG_MAX_SPECIES)
        fail_at(node->source(), "species", std::to_string(a->size()) + " species; at most " + std::to_string(GG_MAX_SPECIES));
    if (!s.checkpoint_file.empty() && !a->empty())
        fail_at(node->source(), "species", "not allowed with initial.checkpoint, which carries its mixture");
    std::set<std::string> names;
    for (size_t i = 0; i < a->size(); ++i) s.species.push_back(read_one(*(*a)[i].as_table(), i, a->size(), names));
    if (s.species.empty()) return;
    resolve_counts(table, s);
    check_symmetric(table, s);
    check_measures(table, s);
}

MixtureArrays::MixtureArrays(const Scene& s) {
    gg_mixture_default(&mixture, sizeof mixture);
    const size_t S = s.species.size();
    for (const SpeciesSpec& sp : s.species) {
        counts.push_back(sp.count);
        diameters.push_back(sp.diameter);
        masses.push_back(sp.mass);
        inertia.push_back(std::isnan(sp.inertia) ? s.config.inertia : sp.inertia);
        kicks.push_back(std::isnan(sp.kick_amplitude) ? s.config.kick_amplitude : sp.kick_amplitude);
    }
    bool pairs = false;
    for (const SpeciesSpec& sp : s.species) pairs = pairs || !sp.restitution.empty();
    if (pairs)
        for (const SpeciesSpec& sp : s.species) restitution.insert(restitution.end(), sp.restitution.begin(), sp.restitution.end());
    mixture.species_count = static_cast<int32_t>(S);
    mixture.counts = counts.data();
    mixture.diameters = diameters.data();
    mixture.masses = masses.data();
    mixture.inertia = inertia.data();
    mixture.kick_amplitudes = kicks.data();
    mixture.restitution = pairs ? restitution.data() : nullptr;
}

std::string species_key_of_field(const std::string& field) {
    if (field == "counts") return "count";
    if (field == "diameters") return "diameter";
    if (field == "masses") return "mass";
    if (field == "inertia") return "inertia";
    if (field == "kick_amplitudes") return "kick_amplitude";
    if (field == "restitution") return "restitution";
    return "";
}

nlohmann::ordered_json species_to_json(const Scene& s) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const SpeciesSpec& sp : s.species) {
        nlohmann::ordered_json e;
        e["name"] = sp.name;
        e["count"] = sp.count;
        e["diameter"] = sp.diameter;
        e["mass"] = sp.mass;
        e["inertia"] = std::isnan(sp.inertia) ? s.config.inertia : sp.inertia;
        e["kick_amplitude"] = std::isnan(sp.kick_amplitude) ? s.config.kick_amplitude : sp.kick_amplitude;
        if (!sp.restitution.empty()) {
            nlohmann::ordered_json r = nlohmann::ordered_json::array();
            for (double x : sp.restitution) r.push_back(nan_null(x));
            e["restitution"] = r;
        }
        a.push_back(e);
    }
    return a;
}

toml::array species_to_toml(const Scene& s) {
    toml::array out;
    for (const SpeciesSpec& sp : s.species) {
        toml::table e;
        e.insert("name", sp.name);
        e.insert("count", sp.count);
        e.insert("diameter", sp.diameter);
        e.insert("mass", sp.mass);
        e.insert("inertia", std::isnan(sp.inertia) ? s.config.inertia : sp.inertia);
        e.insert("kick_amplitude", std::isnan(sp.kick_amplitude) ? s.config.kick_amplitude : sp.kick_amplitude);
        if (!sp.restitution.empty()) {
            toml::array r;
            for (double x : sp.restitution) r.push_back(x);
            e.insert("restitution", r);
        }
        out.push_back(e);
    }
    return out;
}

std::vector<KeyDoc> species_key_docs() {
    std::vector<KeyDoc> v;
    for (const SpeciesKey& k : kKeys) v.push_back(KeyDoc{std::string("species.") + k.name, k.type, k.def, k.unit, k.doc});
    return v;
}

}  // namespace ggp
