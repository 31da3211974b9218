// SPDX-License-Identifier: GPL-3.0-or-later
#include "run/run_folder.hpp"

#include <cmath>
#include <filesystem>

#include "base/atomic_file.hpp"
#include "base/program.hpp"
#include "replica/records.hpp"
#include "replica/replica.hpp"
#include "replica/tables.hpp"
#include "run/summary.hpp"

namespace ggp {
namespace fs = std::filesystem;

namespace {

// Files of an earlier run in this folder that this one would not overwrite
// (--force): those its run.json lists, if they lie inside the folder.
void clear_previous(const std::string& dir) {
    nlohmann::ordered_json old;
    std::error_code ec;
    if (read_json(dir + "/run.json", old) && old.contains("files") && old["files"].is_object()) {
        for (const auto& [group, list] : old["files"].items())
            if (list.is_array())
                for (const auto& f : list) {
                    if (!f.is_string()) continue;
                    const fs::path p = fs::path(f.get<std::string>()).lexically_normal();
                    if (p.empty() || p.is_absolute() || *p.begin() == "..") continue;  // not ours to remove
                    fs::remove(fs::path(dir) / p, ec);
                }
    }
    fs::remove_all(checkpoint_dir(dir), ec);
    fs::remove_all(dir + "/figures", ec);
    for (const char* f : {"run.json", "results.csv", "summary.csv", "trajectory.xyz", "trajectory.h5"})
        fs::remove(dir + "/" + f, ec);
}

using Json = nlohmann::ordered_json;

// A CSV cell: quoted when it holds a comma, quote or line break.
std::string csv_quoted(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
    return q + "\"";
}

// One CSV per measurement; their names, and per measurement its files and
// the results the library could not compute (with its reason).
Json measure_tables(const Scene& scene, const std::string& dir, const std::vector<ReplicaResult>& reps, Json& files) {
    Json by_measure = Json::object();
    for (const auto& [mname, kind] : output_measures(scene)) {
        std::vector<const MeasureResult*> per;
        for (const ReplicaResult& r : reps)
            for (const MeasureResult& mr : r.measures)
                if (mr.name == mname) per.push_back(&mr);
        const std::vector<std::string> written = write_measure_tables(dir, mname, kind, per);
        for (const std::string& f : written) files["measurements"].push_back(f);
        by_measure[mname] = {{"kind", kind}, {"files", written}};
        Json why = Json::object();
        for (const MeasureResult* mr : per)
            for (const auto& [name, reason] : mr->unavailable) why[name] = reason;
        if (!why.empty()) by_measure[mname]["unavailable"] = why;
    }
    return by_measure;
}

// results.csv: one row per replica, its counters and every scalar result.
std::string results_csv(const Scene& scene, const std::vector<ReplicaResult>& reps) {
    const std::vector<std::string> keys = scalar_keys(scene, reps);
    std::string results = "replica,seed,time [time],collisions [count],kicks [count],events [count],"
                          "energy_injected [mass*length^2/time^2],energy_dissipated [mass*length^2/time^2],"
                          "energy_balance [mass*length^2/time^2]";
    // Rough disks carry rotational energy, which the balance includes.
    bool rough = false;
    for (const ReplicaResult& r : reps) rough = rough || r.config.tangential_restitution > -1 || r.counters.rotational_energy != 0;
    if (rough) results += ",rotational_energy [mass*length^2/time^2]";
    bool walls = false;
    for (const ReplicaResult& r : reps) walls = walls || has_walls_or_gravity(r.config);
    if (walls)
        results += ",wall_collisions [count],energy_dissipated_walls [mass*length^2/time^2],"
                   "energy_injected_walls [mass*length^2/time^2],potential_energy [mass*length^2/time^2]";
    for (const std::string& k : keys) {
        const std::string mname = k.substr(0, k.find('.'));
        std::string unit;
        for (const auto& [name, kind] : output_measures(scene))
            if (name == mname) unit = scalar_unit(kind, k.substr(k.find('.') + 1));
        results += "," + k + (unit.empty() ? "" : " [" + unit + "]");
    }
    results += "\n";
    for (const ReplicaResult& r : reps) {
        const Counters& c = r.counters;
        results += std::to_string(r.replica) + "," + std::to_string(r.seed) + "," + shortest(c.time) + "," +
                   std::to_string(c.collisions) + "," + std::to_string(c.kicks) + "," + std::to_string(c.events) + "," +
                   shortest(c.energy_injected) + "," + shortest(c.energy_dissipated) + "," + shortest(c.balance());
        if (rough) results += "," + shortest(c.rotational_energy);
        if (walls)
            results += "," + std::to_string(c.wall_collisions) + "," + shortest(c.energy_dissipated_walls) + "," +
                       shortest(c.energy_injected_walls) + "," + shortest(c.potential_energy);
        const auto s = r.scalars();
        for (const std::string& k : keys) {
            auto it = s.find(k);
            results += "," + (it == s.end() ? std::string() : shortest(it->second));
        }
        results += "\n";
    }
    return results;
}

// summary.csv, and the same as JSON for run.json.
std::string summary_csv(const Scene& scene, const std::vector<ReplicaResult>& reps, Json& sj) {
    std::string sum = "measurement,result,unit,mean,error,replicas,error_from,note\n";
    sj = Json::object();
    for (const auto& [k, e] : summarise(scene, reps)) {
        const std::string mname = k.substr(0, k.find('.'));
        const std::string rname = k.substr(k.find('.') + 1);
        sum += mname + "," + rname + "," + e.unit + "," + shortest(e.mean) + "," + shortest(e.error) + "," +
               std::to_string(e.n) + "," + e.error_from + "," + csv_quoted(e.note) + "\n";
        sj[k] = {{"mean", number(e.mean)}, {"error", number(e.error)}, {"replicas", e.n},
                 {"error_from", e.error_from}, {"unit", e.unit}};
        if (!e.note.empty()) sj[k]["note"] = e.note;
    }
    return sum;
}

Json replicas_json(const std::vector<ReplicaResult>& reps) {
    Json replicas = Json::array();
    for (const ReplicaResult& r : reps) {
        const Counters& c = r.counters;
        Json rj;
        rj["replica"] = r.replica;
        rj["seed"] = r.seed;
        rj["status"] = status_name(r.status);
        if (!r.error.empty()) rj["error"] = r.error;
        rj["counters"] = counters_to_json(c);
        rj["energy_balance"] = {{"initial", c.initial_kinetic_energy},
                                {"injected", c.energy_injected},
                                {"dissipated", c.energy_dissipated},
                                {"final", c.kinetic_energy},
                                {"balance", c.balance()},
                                {"relative", number(c.energy_injected > 0 ? std::fabs(c.balance()) / c.energy_injected : NAN)}};
        if (c.rotational_energy != 0) rj["energy_balance"]["final_rotational"] = c.rotational_energy;
        if (has_walls_or_gravity(r.config)) {
            rj["energy_balance"]["initial_potential"] = c.initial_potential_energy;
            rj["energy_balance"]["final_potential"] = c.potential_energy;
            rj["energy_balance"]["dissipated_walls"] = c.energy_dissipated_walls;
            rj["energy_balance"]["injected_walls"] = c.energy_injected_walls;
            rj["wall_collisions"] = c.wall_collisions;
        }
        replicas.push_back(rj);
    }
    return replicas;
}

}  // namespace

Json program_json() {
    return {{"name", "granulargas"}, {"version", program_version()}, {"library_version", gg_version_string()}};
}

std::unique_ptr<OutputFolder> claim_run_folder(const Scene& scene, const std::string& dir, bool resume, bool force,
                                               const std::string& command) {
    std::error_code ec;
    if (resume && !fs::is_directory(dir, ec)) throw FolderError("--resume: " + dir + " does not exist: nothing to resume");
    auto folder = std::make_unique<OutputFolder>(dir, resume ? Claim::resume : force ? Claim::force : Claim::fresh, command);
    if (resume) {
        // The same scene, or nothing to resume.
        std::string old;
        if (!read_text(dir + "/scene.toml", old)) throw FolderError("--resume: " + dir + "/scene.toml not found: nothing to resume");
        if (old != scene_to_toml(scene))
            throw FolderError("--resume: the scene differs from the one " + dir + " was started with (" + dir +
                              "/scene.toml); run it without --resume, or resume with that scene");
        return folder;
    }
    clear_previous(dir);
    write_file_atomic(dir + "/scene.toml", scene_to_toml(scene));
    return folder;
}

Json write_run_outputs(const Scene& scene, const std::string& dir, const std::vector<ReplicaResult>& reps,
                       const Json& execution) {
    Json files = {{"measurements", Json::array()}, {"tables", Json::array()}, {"trajectory", Json::array()},
                  {"checkpoints", Json::array()}};
    const Json by_measure = measure_tables(scene, dir, reps, files);
    write_file_atomic(dir + "/results.csv", results_csv(scene, reps));
    files["tables"].push_back("results.csv");
    Json sj;
    write_file_atomic(dir + "/summary.csv", summary_csv(scene, reps, sj));
    files["tables"].push_back("summary.csv");
    if (!reps.empty() && (scene.trajectory.xyz || scene.trajectory.h5md)) {
        if (scene.trajectory.xyz) files["trajectory"].push_back("trajectory.xyz");
        if (scene.trajectory.h5md) files["trajectory"].push_back("trajectory.h5");
    }
    for (const ReplicaResult& r : reps)
        files["checkpoints"].push_back("checkpoints/replica-" + std::to_string(r.replica) + ".final.ggck");
    Json j;
    j["program"] = program_json();
    j["status"] = "finished";
    j["scene_file"] = scene.source;
    j["scene"] = scene_to_json(scene);
    j["effective_config"] = reps.empty() ? Json(nullptr) : config_to_json(reps[0].config);
    j["mass_convention"] = "energies are (1/2) m v^2 with m = system.mass; T_g = <v^2> does not depend on m";
    j["replicas"] = replicas_json(reps);
    j["summary"] = sj;
    j["measurements"] = by_measure;
    j["files"] = files;
    j["execution"] = execution;
    write_json_atomic(dir + "/run.json", j);
    return j;
}

}  // namespace ggp
