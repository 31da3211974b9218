// SPDX-License-Identifier: GPL-3.0-or-later
// A sweep file read and expanded into its runs: [sweep], the base scene
// ([sweep] scene, then [scene]), the [grid] axes and the [[point]]s, each
// point's scene parsed (and checked by the library) before anything runs.
#include <algorithm>
#include <filesystem>
#include <set>

#include "base/atomic_file.hpp"
#include "base/output_folder.hpp"
#include "base/toml_input.hpp"
#include "scene/values.hpp"
#include "sweep/sweep.hpp"

namespace ggp {
namespace fs = std::filesystem;

nlohmann::ordered_json node_json(const toml::node& n) {
    if (auto v = n.as_integer()) return v->get();
    if (auto v = n.as_floating_point()) return number(v->get());
    if (auto v = n.as_boolean()) return v->get();
    if (auto v = n.as_string()) return v->get();
    if (auto a = n.as_array()) {
        nlohmann::ordered_json j = nlohmann::ordered_json::array();
        for (const auto& e : *a) j.push_back(node_json(e));
        return j;
    }
    return nullptr;  // tables are not parameter values
}

namespace {

// Writes `value` at the dotted path inside `t`, creating tables.
void put_path(toml::table& t, const std::string& path, const toml::node& value) {
    const size_t dot = path.find('.');
    if (dot == std::string::npos) {
        t.insert_or_assign(path, value);
        return;
    }
    const std::string head = path.substr(0, dot);
    if (!t.get(head) || !t.get(head)->is_table()) t.insert_or_assign(head, toml::table{});
    put_path(*t.get(head)->as_table(), path.substr(dot + 1), value);
}

}  // namespace

// Leaves of a table as dotted paths, in file order.
void leaves(const toml::table& t, const std::string& prefix, std::vector<std::pair<std::string, const toml::node*>>& out) {
    for (const auto& [k, v] : t) {
        const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
        if (const toml::table* sub = v.as_table()) leaves(*sub, path, out);
        else out.emplace_back(path, &v);
    }
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
        const auto& x = a.second->source().begin;
        const auto& y = b.second->source().begin;
        return x.line != y.line ? x.line < y.line : x.column < y.column;
    });
}

namespace {

// A key that a sweep may vary: any scene key but the run's identity.
void check_axis_key(const std::string& key, const toml::source_region& r, const std::string& where_) {
    if (key == "seed") fail_at(r, where_ + "." + key, "seeds are given by sweep.seeds");
    if (key == "run.replicas") fail_at(r, where_ + "." + key, "a sweep runs one replica per run; use sweep.seeds");
    if (key.rfind("output.", 0) == 0 || key == "name") fail_at(r, where_ + "." + key, "the sweep names and places its runs");
    if (key.rfind("measure", 0) == 0) fail_at(r, where_ + "." + key, "measurements are the same for every run: set them in [scene]");
    if (key.rfind("species", 0) == 0) fail_at(r, where_ + "." + key, "the species are the same for every run: set them in [scene]");
    bool known = false;
    for (const KeyDoc& d : scene_key_docs())
        if (d.path == key) known = true;
    if (!known) fail_at(r, where_ + "." + key, "not a scene key (see `granulargas defaults`)");
}

// One key of [sweep].
void read_sweep_key(Sweep& s, const toml::key& k, const toml::node& v) {
    const std::string key(k.str());
    const std::string path_ = "sweep." + key;
    if (key == "name") {
        if (!v.is_string()) fail_at(v.source(), path_, "expected a non-empty string");
        s.name = v.as_string()->get();
        const std::string problem = folder_name_problem(s.name);
        if (!problem.empty()) fail_at(v.source(), path_, "\"" + s.name + "\" " + problem);
    } else if (key == "directory") {
        if (!v.is_string()) fail_at(v.source(), path_, "expected a string");
        s.directory = v.as_string()->get();
        const std::string problem = output_path_problem(s.directory);
        if (!problem.empty()) fail_at(v.source(), path_, "\"" + s.directory + "\" " + problem);
    } else if (key == "scene") {
        if (!v.is_string()) fail_at(v.source(), path_, "expected the path of a scene file");
        s.base_source = v.as_string()->get();
    } else if (key == "seeds") {
        const toml::array* a = v.as_array();
        if (!a || a->empty()) fail_at(v.source(), path_, "expected a non-empty array of seeds, e.g. [1, 2, 3]");
        s.seeds.clear();
        std::set<uint64_t> seen;
        for (const auto& e : *a) {
            const auto* i = e.as_integer();
            if (!i || i->get() < 0) fail_at(e.source(), path_, "a seed is an integer >= 0");
            if (!seen.insert(static_cast<uint64_t>(i->get())).second)
                fail_at(e.source(), path_, std::to_string(i->get()) + " is listed twice");
            s.seeds.push_back(static_cast<uint64_t>(i->get()));
        }
    } else if (key == "figures" || key == "run_figures") {
        if (!v.is_boolean()) fail_at(v.source(), path_, "expected true or false");
        (key == "figures" ? s.figures : s.run_figures) = v.as_boolean()->get();
    } else {
        fail_at(k.source(), path_, "unknown key; [sweep] has name, directory, scene, seeds, figures, run_figures");
    }
}

// [sweep]: name, directory, the base scene file, seeds, figures.
void read_sweep_table(Sweep& s) {
    const toml::node* n = s.table.get("sweep");
    if (!n) return;
    const toml::table* t = n->as_table();
    if (!t) fail_at(n->source(), "sweep", "expected a table [sweep]");
    for (const auto& [k, v] : *t) read_sweep_key(s, k, v);
}

// The base scene: a file, then [scene] on top; seed and replicas are the sweep's.
void read_base(Sweep& s) {
    if (!s.base_source.empty()) {
        const std::string f = fs::path(s.base_source).is_absolute() ? s.base_source
                                                                    : (fs::path(s.base_dir) / s.base_source).string();
        if (!fs::exists(f)) fail_at(s.table.at_path("sweep.scene").node()->source(), "sweep.scene", f + ": no such file");
        try {
            s.base = parse_toml_file(f);
        } catch (const SceneError& e) {
            // The file's own position when it has one, else where sweep.scene names it.
            if (std::string(e.what()).rfind(f + ":", 0) == 0) throw;
            fail_at(s.table.at_path("sweep.scene").node()->source(), "sweep.scene", e.what());
        }
        s.base_source = f;
        record_sources(s.base, "", s.sources);
    }
    if (const toml::node* n = s.table.get("scene")) {
        const toml::table* t = n->as_table();
        if (!t) fail_at(n->source(), "scene", "expected a table [scene]");
        record_sources(*t, "", s.sources);
        std::vector<std::pair<std::string, const toml::node*>> l;
        for (const auto& [k, v] : *t) {
            if (std::string(k.str()) == "measure") {
                s.base.insert_or_assign("measure", v);
                continue;
            }
            if (const toml::table* sub = v.as_table()) {
                for (const auto& [k2, v2] : *sub) put_path(s.base, std::string(k.str()) + "." + std::string(k2.str()), v2);
            } else {
                s.base.insert_or_assign(k, v);
            }
        }
    }
    for (const char* key : {"seed", "run.replicas"}) {
        const toml::node* n = s.base.at_path(key).node();
        if (n && !(std::string(key) == "run.replicas" && n->as_integer() && n->as_integer()->get() == 1))
            fail_at(n->source(), key,
                    std::string(key) == "seed" ? "seeds are given by sweep.seeds" : "a sweep runs one replica per run; use sweep.seeds");
    }
}

// [grid]: the axes, in file order.
void read_grid(Sweep& s) {
    if (const toml::node* n = s.table.get("grid")) {
        const toml::table* t = n->as_table();
        if (!t) fail_at(n->source(), "grid", "expected a table [grid] of key = [values]");
        std::vector<std::pair<std::string, const toml::node*>> l;
        leaves(*t, "", l);
        for (const auto& [key, node] : l) {
            check_axis_key(key, node->source(), "grid");
            const toml::array* a = node->as_array();
            if (!a || a->empty()) fail_at(node->source(), "grid." + key, "expected a non-empty array of values");
            Axis ax;
            ax.key = key;
            for (auto& e : *const_cast<toml::array*>(a)) ax.values.push_back(&e);
            s.grid.push_back(ax);
        }
    }
}

// [[point]]: single points.
void read_points(Sweep& s) {
    if (const toml::node* n = s.table.get("point")) {
        const toml::array* a = n->as_array();
        if (!a) fail_at(n->source(), "point", "expected [[point]] tables");
        for (const auto& e : *a) {
            const toml::table* t = e.as_table();
            if (!t) fail_at(e.source(), "point", "expected a table");
            std::vector<std::pair<std::string, const toml::node*>> l;
            leaves(*t, "", l);
            for (const auto& [key, node] : l) check_axis_key(key, node->source(), "point");
            s.points.push_back(t);
        }
    }
}

}  // namespace

std::string param_text(const nlohmann::ordered_json& v) {
    if (v.is_number_float()) return shortest(v.get<double>());
    if (v.is_string()) return v.get<std::string>();
    return v.dump();
}

Sweep load_sweep(const std::string& path) {
    Sweep s;
    s.source = path;
    const fs::path p(path);
    s.base_dir = p.parent_path().string();
    s.name = p.stem().string();
    if (!fs::exists(path)) throw SceneError(path + ": no such file");
    s.table = parse_toml_file(path);
    for (const auto& [k, v] : s.table) {
        const std::string key(k.str());
        if (key != "sweep" && key != "scene" && key != "grid" && key != "point")
            fail_at(k.source(), key, "unknown key; a sweep file has [sweep], [scene], [grid] and [[point]]");
    }
    read_sweep_table(s);
    read_base(s);
    read_grid(s);
    read_points(s);
    return s;
}

double count_runs(const Sweep& s) {
    double grid = s.grid.empty() ? 0.0 : 1.0;
    for (const Axis& a : s.grid) grid *= static_cast<double>(a.values.size());
    const double points = grid + static_cast<double>(s.points.size());
    return std::max(points, 1.0) * static_cast<double>(s.seeds.size());
}

std::vector<SweepRun> expand(const Sweep& s) {
    // Points: the grid's product (last axis fastest), then the list.
    std::vector<std::vector<std::pair<std::string, const toml::node*>>> points;
    if (!s.grid.empty()) {
        std::vector<size_t> at(s.grid.size(), 0);
        for (;;) {
            std::vector<std::pair<std::string, const toml::node*>> p;
            for (size_t a = 0; a < s.grid.size(); ++a) p.emplace_back(s.grid[a].key, s.grid[a].values[at[a]]);
            points.push_back(p);
            size_t a = s.grid.size();
            while (a > 0) {
                --a;
                if (++at[a] < s.grid[a].values.size()) break;
                at[a] = 0;
                if (a == 0) {
                    a = s.grid.size() + 1;
                    break;
                }
            }
            if (a == s.grid.size() + 1) break;
        }
    }
    for (const toml::table* t : s.points) {
        std::vector<std::pair<std::string, const toml::node*>> p;
        leaves(*t, "", p);
        points.push_back(p);
    }
    if (points.empty()) points.emplace_back();  // the base scene alone, per seed

    std::vector<SweepRun> runs;
    const size_t total = points.size() * s.seeds.size();
    const size_t width = std::max<size_t>(4, std::to_string(total - 1).size());
    const std::string dir = s.output_directory();
    for (const auto& p : points) {
        for (uint64_t seed : s.seeds) {
            SweepRun r;
            r.index = runs.size();
            r.id = std::to_string(r.index);
            r.id = std::string(width - r.id.size(), '0') + r.id;
            toml::table t = s.base;
            SourceMap sources = s.sources;
            for (const auto& [key, node] : p) {
                put_path(t, key, *node);
                sources[key] = node->source();
                r.params.emplace_back(key, node_json(*node));
            }
            t.insert_or_assign("seed", static_cast<int64_t>(seed));
            put_path(t, "run.replicas", toml::value<int64_t>(1));
            r.seed = seed;
            const std::string base_dir = s.base_source.empty() ? s.base_dir : fs::path(s.base_source).parent_path().string();
            r.scene = parse_scene(t, s.source, base_dir, s.name + "-" + r.id, &sources);
            r.scene.directory = dir + "/runs/" + r.id;
            r.scene.figures = s.run_figures;
            runs.push_back(std::move(r));
        }
    }
    return runs;
}

}  // namespace ggp
