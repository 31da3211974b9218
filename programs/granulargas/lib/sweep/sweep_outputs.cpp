// SPDX-License-Identifier: GPL-3.0-or-later
// A sweep's own files: results.csv (a row per run: parameters, seed,
// counters, every scalar result), results.json and fits.json (with the
// sweep-level fits), timing.csv (wall and CPU seconds per run), sweep.json
// and the figures.
#include <map>
#include <set>

#include "base/atomic_file.hpp"
#include "replica/tables.hpp"
#include "run/figures.hpp"
#include "run/run_folder.hpp"
#include "sweep/sweep.hpp"

namespace ggp {

namespace {

using Json = nlohmann::ordered_json;

// Every parameter and every scalar, in first-seen order (scalars then in
// scene order of measurements).
void columns(const std::vector<SweepRun>& runs, const std::vector<RunRecord>& records, std::vector<std::string>& params,
             std::vector<std::string>& scalars) {
    std::set<std::string> seen_p, seen_s;
    std::vector<std::string> all;
    for (const RunRecord& r : records) {
        for (const auto& kv : r.params)
            if (seen_p.insert(kv.first).second) params.push_back(kv.first);
        for (const auto& kv : r.scalars)
            if (seen_s.insert(kv.first).second) all.push_back(kv.first);
    }
    for (const auto& [mname, kind] : output_measures(runs.front().scene))
        for (const std::string& k : all)
            if (k.rfind(mname + ".", 0) == 0) scalars.push_back(k);
}

std::string results_csv(const std::vector<SweepRun>& runs, const std::vector<RunRecord>& records) {
    std::vector<std::string> params, scalars;
    columns(runs, records, params, scalars);
    std::string csv = "run,status";
    for (const std::string& p : params) csv += "," + p;
    csv += ",seed,time [time],collisions [count],kicks [count],energy_balance [mass*length^2/time^2]";
    for (const std::string& k : scalars) {
        const std::string mname = k.substr(0, k.find('.'));
        std::string unit;
        for (const auto& [name, kind] : output_measures(runs.front().scene))
            if (name == mname) unit = scalar_unit(kind, k.substr(k.find('.') + 1));
        csv += "," + k + (unit.empty() ? "" : " [" + unit + "]");
    }
    csv += "\n";
    for (const RunRecord& r : records) {
        csv += r.id + "," + status_name(r.status);
        std::map<std::string, Json> pm(r.params.begin(), r.params.end());
        for (const std::string& p : params) csv += "," + (pm.count(p) ? param_text(pm[p]) : std::string());
        csv += "," + std::to_string(r.seed) + "," + shortest(r.counters.time) + "," + std::to_string(r.counters.collisions) +
               "," + std::to_string(r.counters.kicks) + "," + shortest(r.counters.balance());
        for (const std::string& k : scalars) {
            auto it = r.scalars.find(k);
            csv += "," + (it == r.scalars.end() ? std::string() : shortest(it->second));
        }
        csv += "\n";
    }
    return csv;
}

Json sweep_json(const Sweep& sweep, const std::vector<SweepRun>& runs, const std::vector<RunRecord>& records,
                const Json& execution) {
    Json sj;
    sj["program"] = program_json();
    sj["sweep_file"] = sweep.source;
    sj["name"] = sweep.name;
    sj["seeds"] = sweep.seeds;
    Json axes = Json::array();
    for (const Axis& a : sweep.grid) {
        Json v = Json::array();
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
    return sj;
}

}  // namespace

void write_sweep_outputs(const Sweep& sweep, const std::vector<SweepRun>& runs, const std::vector<RunRecord>& records,
                         const std::string& dir, const Json& execution, bool figures) {
    write_file_atomic(dir + "/results.csv", results_csv(runs, records));
    // results.json does not depend on threads or ranks: no times in it.
    Json rows = Json::array();
    std::string timing = "run,wall_seconds,cpu_seconds\n";
    for (const RunRecord& r : records) {
        Json j = record_to_json(r);
        j.erase("wall_seconds");
        j.erase("cpu_seconds");
        rows.push_back(j);
        timing += r.id + "," + shortest(r.wall_seconds) + "," + shortest(r.cpu_seconds) + "\n";
    }
    const Json fits = sweep_fits(sweep, runs, records);
    write_json_atomic(dir + "/results.json", {{"runs", rows}, {"fits", fits}});
    write_json_atomic(dir + "/fits.json", fits);
    write_file_atomic(dir + "/timing.csv", timing);
    Json sj = sweep_json(sweep, runs, records, execution);
    if (figures) {
        std::string note;
        const auto pngs = draw_figures(dir, "sweep", note);
        sj["figures"] = pngs;
        if (!note.empty()) sj["figures_note"] = note;
    }
    write_json_atomic(dir + "/sweep.json", sj);
}

}  // namespace ggp
