// SPDX-License-Identifier: GPL-3.0-or-later
#include "sweep/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <set>
#include <sstream>

#include "base/distribute.hpp"
#include "base/interrupt.hpp"
#include "base/atomic_file.hpp"
#include "replica/records.hpp"
#include "replica/tables.hpp"
#include "base/output_folder.hpp"
#include "base/pool.hpp"
#include "run/run.hpp"
#include "base/toml_input.hpp"

namespace ggp {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail_at(const toml::source_region& r, const std::string& key, const std::string& what) {
    throw SceneError(where(r) + key + ": " + what);
}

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

// A key that a sweep may vary: any scene key but the run's identity.
void check_axis_key(const std::string& key, const toml::source_region& r, const std::string& where_) {
    if (key == "seed") fail_at(r, where_ + "." + key, "seeds are given by sweep.seeds");
    if (key == "run.replicas") fail_at(r, where_ + "." + key, "a sweep runs one replica per run; use sweep.seeds");
    if (key.rfind("output.", 0) == 0 || key == "name") fail_at(r, where_ + "." + key, "the sweep names and places its runs");
    if (key.rfind("measure", 0) == 0) fail_at(r, where_ + "." + key, "measurements are the same for every run: set them in [scene]");
    bool known = false;
    for (const KeyDoc& d : scene_key_docs())
        if (d.path == key) known = true;
    if (!known) fail_at(r, where_ + "." + key, "not a scene key (see `granulargas defaults`)");
}

std::string param_text(const nlohmann::ordered_json& v) {
    if (v.is_number_float()) return shortest(v.get<double>());
    if (v.is_string()) return v.get<std::string>();
    return v.dump();
}

}  // namespace

nlohmann::ordered_json record_to_json(const RunRecord& r) {
    nlohmann::ordered_json j;
    j["index"] = r.index;
    j["id"] = r.id;
    nlohmann::ordered_json p = nlohmann::ordered_json::object();
    for (const auto& [k, v] : r.params) p[k] = v;
    j["params"] = p;
    nlohmann::ordered_json order = nlohmann::ordered_json::array();
    for (const auto& kv : r.params) order.push_back(kv.first);
    j["param_order"] = order;
    j["seed"] = r.seed;
    j["status"] = status_name(r.status);
    j["error"] = r.error;
    j["counters"] = counters_to_json(r.counters);
    j["config"] = config_to_json(r.config);
    nlohmann::ordered_json s = nlohmann::ordered_json::object();
    for (const auto& [k, v] : r.scalars) s[k] = number(v);
    j["scalars"] = s;
    j["wall_seconds"] = r.wall_seconds;
    return j;
}

RunRecord record_from_json(const nlohmann::ordered_json& j) {
    RunRecord r;
    r.index = j.at("index").get<size_t>();
    r.id = j.at("id").get<std::string>();
    for (const auto& k : j.at("param_order")) r.params.emplace_back(k.get<std::string>(), j.at("params").at(k.get<std::string>()));
    r.seed = j.at("seed").get<uint64_t>();
    r.status = status_from(j.at("status").get<std::string>());
    r.error = j.at("error").get<std::string>();
    r.counters = counters_from_json(j.at("counters"));
    const auto& c = j.at("config");
    gg_config_default(&r.config, sizeof r.config);
    r.config.n_particles = c.at("n_particles").get<int64_t>();
    r.config.area_fraction = c.at("area_fraction").get<double>();
    r.config.diameter = c.at("diameter").get<double>();
    r.config.box_length = c.at("box_length").get<double>();
    r.config.mass = c.at("mass").get<double>();
    r.config.restitution = c.at("restitution").get<double>();
    r.config.kick_period = c.at("kick_period").get<double>();
    r.config.kick_amplitude = c.at("kick_amplitude").get<double>();
    r.config.seed = c.at("seed").get<uint64_t>();
    for (const auto& [k, v] : j.at("scalars").items()) r.scalars[k] = number_from(v);
    r.wall_seconds = j.value("wall_seconds", 0.0);
    return r;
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
    if (const toml::node* n = s.table.get("sweep")) {
        const toml::table* t = n->as_table();
        if (!t) fail_at(n->source(), "sweep", "expected a table [sweep]");
        for (const auto& [k, v] : *t) {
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
    }
    // The base scene: a file, then [scene] on top.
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

RunRecord run_point(const SweepRun& run, const std::string& sweep_dir, bool resume, double interrupt_at,
                    Progress* progress) {
    (void)sweep_dir;
    RunRecord rec;
    rec.index = run.index;
    rec.id = run.id;
    rec.params = run.params;
    rec.seed = run.seed;
    const std::string dir = run.scene.output_directory();
    try {
        std::error_code ec;
        bool resuming = false;
        if (resume) {
            std::string old;
            resuming = read_text(dir + "/scene.toml", old) && old == scene_to_toml(run.scene);
        }
        if (!resuming) {
            fs::remove_all(dir, ec);
            fs::create_directories(dir);
            write_file_atomic(dir + "/scene.toml", scene_to_toml(run.scene));
        }
        ReplicaJob job;
        job.scene = &run.scene;
        job.replica = 0;
        job.dir = dir;
        job.resume = resuming;
        job.progress = progress;
        job.interrupt_at = interrupt_at;
        ReplicaResult r;
        if (!(resuming && load_finished_replica(dir, 0, r))) r = run_replica(job);
        rec.status = r.status;
        rec.error = r.error;
        rec.counters = r.counters;
        rec.config = r.config;
        rec.scalars = r.scalars();
        rec.wall_seconds = r.wall_seconds;
        if (r.status == Status::finished) {
            nlohmann::ordered_json exec = {{"wall_seconds", r.wall_seconds}, {"resumed", r.resumed}, {"replayed_time", r.replayed_time}};
            write_run_outputs(run.scene, dir, {r}, exec);
            if (run.scene.figures) {
                std::string note;
                draw_figures(dir, "run", note);
            }
            write_json_atomic(dir + "/record.json", record_to_json(rec));
        }
    } catch (const std::exception& e) {
        rec.status = Status::failed;
        rec.error = e.what();
    }
    return rec;
}

nlohmann::ordered_json sweep_fits(const Sweep& sweep, const std::vector<SweepRun>& runs, const std::vector<RunRecord>& records) {
    nlohmann::ordered_json fits = nlohmann::ordered_json::array();
    std::set<std::string> axes;
    for (const Axis& a : sweep.grid) axes.insert(a.key);
    for (const toml::table* t : sweep.points) {
        std::vector<std::pair<std::string, const toml::node*>> l;
        leaves(*t, "", l);
        for (const auto& kv : l) axes.insert(kv.first);
    }
    const Scene& scene = runs.front().scene;
    // Points (seeds merged): key = params except the varied ones.
    struct Point {
        std::vector<double> values;  // per seed
        std::vector<double> errors;  // the measurement's own error, per seed
        gg_config config{};
    };
    auto group_key = [&](const RunRecord& r, const std::set<std::string>& varied) {
        nlohmann::ordered_json g = nlohmann::ordered_json::object();
        for (const auto& [k, v] : r.params)
            if (!varied.count(k)) g[k] = v;
        return g;
    };
    auto mean_error = [](const Point& p, double& mean, double& err, std::string& from) {
        double s = 0;
        for (double v : p.values) s += v;
        mean = s / static_cast<double>(p.values.size());
        if (p.values.size() >= 2) {
            double ss = 0;
            for (double v : p.values) ss += (v - mean) * (v - mean);
            err = std::sqrt(ss / static_cast<double>(p.values.size() - 1) / static_cast<double>(p.values.size()));
            from = "seeds";
        } else {
            err = p.errors.empty() ? NAN : p.errors[0];
            from = "blocks within one run";
        }
    };
    auto fit_json = [](const gg_fit& f, const std::vector<std::string>& names) {
        nlohmann::ordered_json p = nlohmann::ordered_json::object(), e = nlohmann::ordered_json::object();
        for (size_t i = 0; i < names.size(); ++i) {
            p[names[i]] = number(f.params[i]);
            e[names[i]] = number(f.errors[i]);
        }
        return nlohmann::ordered_json{{"params", p}, {"errors", e}, {"chi2_dof", number(f.chi2_dof)}, {"dof", f.dof}};
    };

    for (const MeasureSpec& m : scene.measures) {
        // Fig. 2b: gamma(eps) = gamma0 + gamma1 / (1 - eps)^c over R.
        if (m.kind == "collision_rate") {
            nlohmann::ordered_json entry{{"fit", "collision_rate"},
                                 {"paper", "Fig. 2(b), eq. (8): gamma = gamma0 + gamma1 / (1 - eps)^c, eps = 1 - R^2"},
                                 {"measurement", m.name}};
            if (!axes.count("system.restitution")) {
                entry["skipped"] = "system.restitution is not varied by the sweep";
                fits.push_back(entry);
                continue;
            }
            std::map<std::string, std::map<double, Point>> groups;
            std::map<std::string, nlohmann::ordered_json> gjson;
            for (const RunRecord& r : records) {
                if (r.status != Status::finished) continue;
                auto it = r.scalars.find(m.name + ".rate");
                if (it == r.scalars.end() || !std::isfinite(it->second)) continue;
                const nlohmann::ordered_json g = group_key(r, {"system.restitution"});
                const std::string gk = g.dump();
                gjson[gk] = g;
                Point& p = groups[gk][r.config.restitution];
                p.values.push_back(it->second);
                auto e = r.scalars.find(m.name + ".rate_error");
                p.errors.push_back(e == r.scalars.end() ? NAN : e->second);
            }
            for (auto& [gk, pts] : groups) {
                nlohmann::ordered_json f = entry;
                f["group"] = gjson[gk];
                std::vector<double> eps, gamma, err;
                nlohmann::ordered_json data = nlohmann::ordered_json::array();
                std::string from;
                for (auto& [R, p] : pts) {
                    double mean, e;
                    mean_error(p, mean, e, from);
                    data.push_back({{"R", R}, {"eps", 1 - R * R}, {"gamma", mean}, {"error", number(e)}, {"seeds", p.values.size()}});
                    if (1 - R * R >= 1.0) continue;  // R = 0: eps = 1 is outside the fit's domain
                    eps.push_back(1 - R * R);
                    gamma.push_back(mean);
                    err.push_back(e);
                }
                f["data"] = data;
                f["error_from"] = from;
                bool errs_ok = true;
                for (double e : err) errs_ok = errs_ok && std::isfinite(e) && e > 0;
                if (eps.size() < 4) {
                    f["skipped"] = "needs at least 4 values of R with 0 < R (has " + std::to_string(eps.size()) + ")";
                } else {
                    gg_fit out;
                    out.struct_size = sizeof out;
                    const gg_status st = gg_fit_collision_rate(eps.data(), gamma.data(), errs_ok ? err.data() : nullptr,
                                                               static_cast<int64_t>(eps.size()), &out);
                    if (st == GG_OK) f["result"] = fit_json(out, {"gamma0", "gamma1", "c"});
                    else f["skipped"] = std::string("fit failed: ") + gg_last_error();
                }
                fits.push_back(f);
            }
        }
        // Fig. 6: T_g = c0 zeta^lambda, zeta = (dV^2 / T) / (1 - R^2).
        if (m.kind == "velocity" || m.kind == "energy") {
            if (m.kind == "energy" && m.during == During::burn_in) continue;
            bool has_velocity = false;
            for (const MeasureSpec& o : scene.measures) has_velocity = has_velocity || o.kind == "velocity";
            if (m.kind == "energy" && has_velocity) continue;
            nlohmann::ordered_json entry{{"fit", "temperature_scaling"},
                                 {"paper", "Fig. 6, eq. (9): T_g = c0 zeta^lambda, zeta = (dV^2/T) / (1 - R^2)"},
                                 {"measurement", m.name},
                                 {"T_g", m.kind == "velocity" ? "T_g = <v^2> of the velocity measurement"
                                                              : "T_g = 2 E / m from the energy measurement's mean"}};
            const std::set<std::string> varied{"drive.amplitude", "drive.period", "system.restitution"};
            bool any = false;
            for (const std::string& v : varied) any = any || axes.count(v);
            if (!any) {
                entry["skipped"] = "none of drive.amplitude, drive.period, system.restitution is varied";
                fits.push_back(entry);
                continue;
            }
            std::map<std::string, std::map<std::string, Point>> groups;
            std::map<std::string, nlohmann::ordered_json> gjson;
            std::map<std::string, double> zeta_of;
            for (const RunRecord& r : records) {
                if (r.status != Status::finished) continue;
                const std::string key = m.kind == "velocity" ? m.name + ".T_g" : m.name + ".mean";
                auto it = r.scalars.find(key);
                if (it == r.scalars.end() || !std::isfinite(it->second)) continue;
                const double scale = m.kind == "velocity" ? 1.0 : 2.0 / r.config.mass;
                const double R = r.config.restitution;
                if (R >= 1.0) continue;
                const double zeta = r.config.kick_amplitude * r.config.kick_amplitude / r.config.kick_period / (1 - R * R);
                const nlohmann::ordered_json g = group_key(r, varied);
                const std::string gk = g.dump();
                gjson[gk] = g;
                nlohmann::ordered_json pk = nlohmann::ordered_json::object();
                for (const auto& [k, v] : r.params)
                    if (varied.count(k)) pk[k] = v;
                Point& p = groups[gk][pk.dump()];
                zeta_of[gk + pk.dump()] = zeta;
                p.values.push_back(it->second * scale);
                auto e = r.scalars.find(key + "_error");
                p.errors.push_back(e == r.scalars.end() ? NAN : e->second * scale);
            }
            for (auto& [gk, pts] : groups) {
                nlohmann::ordered_json f = entry;
                f["group"] = gjson[gk];
                std::vector<double> x, y, err;
                nlohmann::ordered_json data = nlohmann::ordered_json::array();
                std::string from;
                for (auto& [pk, p] : pts) {
                    double mean, e;
                    mean_error(p, mean, e, from);
                    const double z = zeta_of[gk + pk];
                    data.push_back({{"point", nlohmann::ordered_json::parse(pk)}, {"zeta", z}, {"T_g", mean}, {"error", number(e)},
                                    {"seeds", p.values.size()}});
                    x.push_back(z);
                    y.push_back(mean);
                    err.push_back(e);
                }
                f["data"] = data;
                f["error_from"] = from;
                bool errs_ok = true;
                for (double e : err) errs_ok = errs_ok && std::isfinite(e) && e > 0;
                std::set<double> distinct(x.begin(), x.end());
                if (distinct.size() < 3) {
                    f["skipped"] = "needs at least 3 distinct zeta (has " + std::to_string(distinct.size()) + ")";
                } else {
                    gg_fit out;
                    out.struct_size = sizeof out;
                    const gg_status st = gg_fit_power_law(x.data(), y.data(), errs_ok ? err.data() : nullptr,
                                                          static_cast<int64_t>(x.size()), &out);
                    if (st == GG_OK) f["result"] = fit_json(out, {"c0", "lambda"});
                    else f["skipped"] = std::string("fit failed: ") + gg_last_error();
                }
                fits.push_back(f);
            }
        }
    }
    return fits;
}

void write_sweep_outputs(const Sweep& sweep, const std::vector<SweepRun>& runs, const std::vector<RunRecord>& records,
                         const std::string& dir, const nlohmann::ordered_json& execution, bool figures) {
    // Columns: every parameter, the seed, counters, every scalar (first seen order).
    std::vector<std::string> params, scalars;
    std::set<std::string> seen_p, seen_s;
    for (const RunRecord& r : records) {
        for (const auto& kv : r.params)
            if (seen_p.insert(kv.first).second) params.push_back(kv.first);
        for (const auto& kv : r.scalars)
            if (seen_s.insert(kv.first).second) scalars.push_back(kv.first);
    }
    // Scalars in scene order (measurement, then library order) rather than alphabetical.
    std::vector<std::string> ordered;
    for (const MeasureSpec& m : runs.front().scene.measures)
        for (const std::string& k : scalars)
            if (k.rfind(m.name + ".", 0) == 0) ordered.push_back(k);
    scalars = ordered;
    std::string csv = "run,status";
    for (const std::string& p : params) csv += "," + p;
    csv += ",seed,time [time],collisions [count],kicks [count],energy_balance [mass*length^2/time^2]";
    const Scene& sc = runs.front().scene;
    for (const std::string& k : scalars) {
        const std::string mname = k.substr(0, k.find('.'));
        std::string unit;
        for (const MeasureSpec& m : sc.measures)
            if (m.name == mname) unit = scalar_unit(m.kind, k.substr(k.find('.') + 1));
        csv += "," + k + (unit.empty() ? "" : " [" + unit + "]");
    }
    csv += "\n";
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    std::string timing = "run,wall_seconds\n";
    for (const RunRecord& r : records) {
        csv += r.id + "," + status_name(r.status);
        std::map<std::string, nlohmann::ordered_json> pm(r.params.begin(), r.params.end());
        for (const std::string& p : params) csv += "," + (pm.count(p) ? param_text(pm[p]) : std::string());
        csv += "," + std::to_string(r.seed) + "," + shortest(r.counters.time) + "," + std::to_string(r.counters.collisions) +
               "," + std::to_string(r.counters.kicks) + "," + shortest(r.counters.balance());
        for (const std::string& k : scalars) {
            auto it = r.scalars.find(k);
            csv += "," + (it == r.scalars.end() ? std::string() : shortest(it->second));
        }
        csv += "\n";
        nlohmann::ordered_json j = record_to_json(r);
        j.erase("wall_seconds");
        rows.push_back(j);
        timing += r.id + "," + shortest(r.wall_seconds) + "\n";
    }
    write_file_atomic(dir + "/results.csv", csv);
    const nlohmann::ordered_json fits = sweep_fits(sweep, runs, records);
    write_json_atomic(dir + "/results.json", {{"runs", rows}, {"fits", fits}});
    write_json_atomic(dir + "/fits.json", fits);
    write_file_atomic(dir + "/timing.csv", timing);
    nlohmann::ordered_json sj;
    sj["program"] = {{"name", "granulargas"}, {"version", program_version()}, {"library_version", gg_version_string()}};
    sj["sweep_file"] = sweep.source;
    sj["name"] = sweep.name;
    sj["seeds"] = sweep.seeds;
    nlohmann::ordered_json axes = nlohmann::ordered_json::array();
    for (const Axis& a : sweep.grid) {
        nlohmann::ordered_json v = nlohmann::ordered_json::array();
        for (const toml::node* n : a.values) v.push_back(node_json(*n));
        axes.push_back({{"key", a.key}, {"values", v}});
    }
    sj["grid"] = axes;
    sj["points"] = sweep.points.size();
    sj["runs"] = records.size();
    sj["base_scene"] = scene_to_json(runs.front().scene);
    sj["base_scene"].erase("seed");
    sj["execution"] = execution;
    int finished = 0;
    for (const RunRecord& r : records) finished += r.status == Status::finished;
    sj["finished_runs"] = finished;
    if (figures) {
        std::string note;
        const auto pngs = draw_figures(dir, "sweep", note);
        sj["figures"] = pngs;
        if (!note.empty()) sj["figures_note"] = note;
    }
    write_json_atomic(dir + "/sweep.json", sj);
}

namespace {

struct CliArgs {
    std::string file, output, command;
    int threads = 0;
    bool resume = false, force = false, quiet = false, no_figures = false;
    double interrupt_at = -1;
};

}  // namespace

int cmd_sweep(int argc, char** argv, const char* help) {
    CliArgs a;
    for (int i = 2; i < argc; ++i) {
        const std::string s = argv[i];
        auto bad = [&](const std::string& what) {
            std::fprintf(stderr, "granulargas sweep: %s\nTry 'granulargas sweep --help'.\n", what.c_str());
            return kExitUsage;
        };
        auto value = [&](std::string& out) {
            const size_t eq = s.find('=');
            if (s.rfind("--", 0) == 0 && eq != std::string::npos) {
                out = s.substr(eq + 1);
                return true;
            }
            if (i + 1 >= argc) return false;
            out = argv[++i];
            return true;
        };
        const std::string opt = s.substr(0, s.find('='));
        std::string v;
        if (s == "-h" || s == "--help") {
            std::fputs(help, stdout);
            return kExitOk;
        } else if (s == "--resume") a.resume = true;
        else if (s == "--force") a.force = true;
        else if (s == "-q" || s == "--quiet") a.quiet = true;
        else if (s == "--no-figures") a.no_figures = true;
        else if (opt == "-o" || opt == "--output") {
            if (!value(v) || v.empty()) return bad(opt + " needs a folder");
            a.output = v;
        } else if (opt == "-j" || opt == "--threads") {
            if (!value(v)) return bad(opt + " needs a value");
            char* end = nullptr;
            const long n = std::strtol(v.c_str(), &end, 10);
            if (end == v.c_str() || *end || n < 1 || n > 4096) return bad("--threads: \"" + v + "\" is not a number of threads in [1, 4096]");
            a.threads = static_cast<int>(n);
        } else if (opt == "--interrupt-at") {
            if (!value(v)) return bad(opt + " needs a value");
            char* end = nullptr;
            a.interrupt_at = std::strtod(v.c_str(), &end);
            if (end == v.c_str() || *end || !(a.interrupt_at >= 0)) return bad("--interrupt-at: \"" + v + "\" is not a time >= 0");
        } else if (!s.empty() && s[0] == '-') return bad("unknown option " + s);
        else if (a.file.empty()) a.file = s;
        else return bad("one sweep file at most");
    }
    if (a.file.empty()) {
        std::fprintf(stderr, "granulargas sweep: needs a sweep file\nTry 'granulargas sweep --help'.\n");
        return kExitUsage;
    }
    for (int i = 0; i < argc; ++i) a.command += (i ? " " : "") + std::string(argv[i]);
    MpiSession mpi(&argc, &argv);
    const bool lead = mpi.coordinator();
    if (!mpi.problem().empty()) {
        std::fprintf(stderr, "granulargas sweep: %s\n", mpi.problem().c_str());
        return kExitUsage;
    }
    Sweep sweep;
    std::vector<SweepRun> runs;
    try {
        sweep = load_sweep(a.file);
        if (!a.output.empty()) sweep.directory = a.output;
        runs = expand(sweep);
    } catch (const SceneError& e) {
        if (lead) std::fprintf(stderr, "granulargas sweep: %s\n", e.what());
        return kExitUsage;
    } catch (const std::bad_alloc&) {
        if (lead)
            std::fprintf(stderr,
                         "granulargas sweep: out of memory expanding %s into %.0f runs: every run's resolved scene "
                         "is held in memory at once (about %zu bytes each); split the sweep into smaller ones, or "
                         "give it more memory\n",
                         a.file.c_str(), count_runs(sweep), kSweepRunBytes);
        return kExitFailed;
    }
    const std::string dir = sweep.output_directory();
    std::error_code ec;
    std::vector<RunRecord> records(runs.size());
    std::vector<bool> have(runs.size(), false);
    std::vector<size_t> todo;
    // The lead rank owns the folder; refused, it hands out no runs, so that
    // the other ranks end too, and then says why.
    std::unique_ptr<OutputFolder> folder;
    std::string refused;
    if (lead) {
        try {
            folder = std::make_unique<OutputFolder>(dir, a.resume ? Claim::resume : a.force ? Claim::force : Claim::fresh,
                                                    a.command);
        } catch (const FolderError& e) {
            refused = e.what();
        }
    }
    if (lead && refused.empty()) {
        fs::create_directories(dir + "/runs", ec);
        if (!a.resume) {
            for (const char* f : {"results.csv", "results.json", "fits.json", "sweep.json", "timing.csv"}) fs::remove(dir + "/" + f, ec);
        }
        for (size_t i = 0; i < runs.size(); ++i) {
            nlohmann::ordered_json j;
            if (a.resume && read_json(runs[i].scene.output_directory() + "/record.json", j)) {
                try {
                    RunRecord r = record_from_json(j);
                    std::string old;
                    if (r.status == Status::finished &&
                        read_text(runs[i].scene.output_directory() + "/scene.toml", old) &&
                        old == scene_to_toml(runs[i].scene)) {
                        records[i] = r;
                        have[i] = true;
                        continue;
                    }
                } catch (const std::exception&) {
                }
            }
            todo.push_back(i);
        }
    }
    const int threads = default_threads(a.threads);
    install_signal_handlers();
    const auto wall0 = std::chrono::steady_clock::now();
    std::vector<std::unique_ptr<Progress>> progress;
    for (size_t i = 0; i < runs.size(); ++i) progress.push_back(std::make_unique<Progress>());
    ProgressLine line(lead && !a.quiet);
    size_t done = 0, failed = 0;
    const size_t skipped = runs.size() - todo.size();
    auto work = [&](size_t i) -> std::string {
        const RunRecord r = run_point(runs[i], dir, a.resume, a.interrupt_at, progress[i].get());
        return record_to_json(r).dump();
    };
    auto on_result = [&](size_t i, const std::string& text) {
        if (text.empty()) return;
        records[i] = record_from_json(nlohmann::ordered_json::parse(text));
        have[i] = true;
        if (records[i].status == Status::finished) ++done;
        if (records[i].status == Status::failed) {
            ++failed;
            line.clear();
            std::fprintf(stderr, "granulargas sweep: run %s failed: %s\n", records[i].id.c_str(), records[i].error.c_str());
        }
    };
    auto tick = [&] {
        if (!line.enabled()) return;
        double frac = 0;
        int64_t running = 0;
        for (size_t i : todo) {
            frac += progress[i]->done ? 1.0 : progress[i]->fraction.load();
            running += progress[i]->running;
        }
        const double f = todo.empty() ? 1.0 : frac / static_cast<double>(todo.size());
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        char buf[256];
        std::snprintf(buf, sizeof buf, "granulargas sweep: %3.0f%%  ETA %s  runs %zu/%zu done%s, %lld running here", 100 * f,
                      format_duration(f > 0.01 ? elapsed * (1 - f) / f : NAN).c_str(), done + skipped, runs.size(),
                      failed ? (", " + std::to_string(failed) + " failed").c_str() : "", static_cast<long long>(running));
        line.show(buf);
    };
    run_tasks(mpi, todo, threads, work, on_result, tick);
    line.clear();
    if (!lead) return kExitOk;
    if (!refused.empty()) {
        std::fprintf(stderr, "granulargas sweep: %s\n", refused.c_str());
        return kExitUsage;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

    size_t finished = 0, interrupted = 0, bad = 0;
    for (size_t i = 0; i < runs.size(); ++i) {
        if (!have[i]) {
            records[i].index = i;
            records[i].id = runs[i].id;
            records[i].params = runs[i].params;
            records[i].seed = runs[i].seed;
            records[i].status = Status::interrupted;
        }
        finished += records[i].status == Status::finished;
        interrupted += records[i].status == Status::interrupted;
        bad += records[i].status == Status::failed;
    }
    nlohmann::ordered_json exec{{"wall_seconds", wall},        {"threads_per_rank", threads}, {"ranks", mpi.size()},
                        {"command", a.file},            {"resumed", a.resume},        {"runs_from_earlier_sessions", skipped},
                        {"built_with_mpi", MpiSession::built_with_mpi()}};
    if (interrupted > 0 && !g_interrupt.load()) interrupted = 0;
    try {
        if (interrupted == 0) {
            write_sweep_outputs(sweep, runs, records, dir, exec, sweep.figures && !a.no_figures);
        } else {
            write_json_atomic(dir + "/sweep.json", {{"status", "interrupted"}, {"finished_runs", finished},
                                                    {"runs", runs.size()}, {"execution", exec}});
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "granulargas sweep: writing the outputs: %s\n", e.what());
        return kExitFailed;
    }
    if (interrupted > 0) {
        std::fprintf(stderr, "granulargas sweep: interrupted with %zu of %zu runs finished; continue with --resume\n",
                     finished, runs.size());
        return kExitInterrupted;
    }
    if (!a.quiet) {
        std::printf("granulargas sweep \"%s\": %zu runs (%zu points x %zu seeds) in %.1f s on %d thread%s x %d rank%s%s\n",
                    sweep.name.c_str(), runs.size(), runs.size() / sweep.seeds.size(), sweep.seeds.size(), wall, threads,
                    threads == 1 ? "" : "s", mpi.size(), mpi.size() == 1 ? "" : "s",
                    skipped ? (" (" + std::to_string(skipped) + " finished earlier)").c_str() : "");
        if (bad) std::printf("  %zu runs failed (their messages are above and in results.json)\n", bad);
        nlohmann::ordered_json fits;
        read_json(dir + "/fits.json", fits);
        for (const auto& f : fits) {
            std::string g;
            if (f.contains("group"))
                for (const auto& [k, v] : f["group"].items()) g += (g.empty() ? " at " : ", ") + k + " = " + param_text(v);
            if (f.contains("result")) {
                const auto& p = f["result"]["params"];
                const auto& e = f["result"]["errors"];
                std::string txt;
                for (const auto& [k, v] : p.items())
                    txt += (txt.empty() ? "" : ", ") + k + " = " +
                           plus_minus(v.is_null() ? NAN : v.get<double>(), e[k].is_null() ? NAN : e[k].get<double>());
                std::printf("  fit %s (%s)%s: %s, chi2/dof = %.3g\n", f["fit"].get<std::string>().c_str(),
                            f["measurement"].get<std::string>().c_str(), g.c_str(), txt.c_str(),
                            f["result"]["chi2_dof"].is_null() ? NAN : f["result"]["chi2_dof"].get<double>());
            } else if (f.contains("skipped")) {
                std::printf("  fit %s (%s)%s: not made: %s\n", f["fit"].get<std::string>().c_str(),
                            f["measurement"].get<std::string>().c_str(), g.c_str(), f["skipped"].get<std::string>().c_str());
            }
        }
        std::printf("  files: %s/ (results.csv, results.json, fits.json, sweep.json, runs/*/)\n", dir.c_str());
    }
    return bad ? kExitSomeFailed : kExitOk;
}

}  // namespace ggp
