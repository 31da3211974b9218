// SPDX-License-Identifier: GPL-3.0-or-later
#include "run/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "base/atomic_file.hpp"
#include "replica/records.hpp"
#include "replica/tables.hpp"
#include "base/output_folder.hpp"
#include "base/pool.hpp"

extern char** environ;

namespace ggp {
namespace fs = std::filesystem;

namespace {
using Clock = std::chrono::steady_clock;

std::string now_iso() {
    const std::time_t t = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S%z", std::localtime(&t));
    return buf;
}

std::string host_name() {
    char buf[256] = {0};
    if (gethostname(buf, sizeof buf - 1) != 0) return "";
    return buf;
}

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

std::string exe_dir() {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : p.parent_path().string();
}

std::string plot_script() {
    if (const char* e = std::getenv("GRANULARGAS_PLOT_SCRIPT")) return e;
    const std::string installed = exe_dir() + "/../share/granulargas/granulargas_plot.py";
    if (fs::exists(installed)) return fs::path(installed).lexically_normal().string();
#ifdef GG_PLOT_SCRIPT_SOURCE
    if (fs::exists(GG_PLOT_SCRIPT_SOURCE)) return GG_PLOT_SCRIPT_SOURCE;
#endif
    return "";
}

// Takes the run's output folder (OutputFolder: one writer, no other run's
// results replaced unasked): for --resume, a folder of the same scene; else
// a new or empty one, or with --force any, whose earlier run's files go.
// Null, with the message printed and out.exit_code set, when refused.
std::unique_ptr<OutputFolder> claim_run_folder(const Scene& scene, const RunOptions& opt, RunOutcome& out) {
    const std::string& dir = out.dir;
    auto refuse = [&](const std::string& why) -> std::unique_ptr<OutputFolder> {
        std::fprintf(stderr, "granulargas: %s\n", why.c_str());
        out.exit_code = kExitUsage;
        return nullptr;
    };
    std::error_code ec;
    if (opt.resume && !fs::is_directory(dir, ec)) return refuse("--resume: " + dir + " does not exist: nothing to resume");
    std::unique_ptr<OutputFolder> folder;
    try {
        folder = std::make_unique<OutputFolder>(dir, opt.resume ? Claim::resume : opt.force ? Claim::force : Claim::fresh,
                                                opt.command);
    } catch (const FolderError& e) {
        return refuse(e.what());
    }
    if (opt.resume) {
        // The same scene, or nothing to resume.
        std::string old;
        if (!read_text(dir + "/scene.toml", old)) return refuse("--resume: " + dir + "/scene.toml not found: nothing to resume");
        if (old != scene_to_toml(scene))
            return refuse("--resume: the scene differs from the one " + dir + " was started with (" + dir +
                          "/scene.toml); run it without --resume, or resume with that scene");
        return folder;
    }
    clear_previous(dir);
    write_file_atomic(dir + "/scene.toml", scene_to_toml(scene));
    return folder;
}

}  // namespace

std::string program_version() { return gg_version_string(); }

std::string plus_minus(double v, double e) {
    char buf[96];
    if (!std::isfinite(v)) return "unavailable";
    if (!std::isfinite(e) || e <= 0) {
        std::snprintf(buf, sizeof buf, "%.5g", v);
        return buf;
    }
    // The error to two significant digits, the value to the same place.
    const int ev = v != 0 ? static_cast<int>(std::floor(std::log10(std::fabs(v)))) : 0;
    const int ee = static_cast<int>(std::floor(std::log10(e)));
    const int decimals = std::clamp(ev - ee + 1, 0, 12);
    if (ev >= -2 && ev <= 4) {
        const int d = std::clamp(1 - ee, 0, 12);
        std::snprintf(buf, sizeof buf, "%.*f ± %.*f", d, v, d, e);
    } else {
        const double scale = std::pow(10.0, ev);
        std::snprintf(buf, sizeof buf, "(%.*f ± %.*f)e%+03d", decimals, v / scale, decimals, e / scale, ev);
    }
    return buf;
}

std::vector<std::pair<std::string, Estimate>> summarise(const Scene& scene, const std::vector<ReplicaResult>& reps) {
    std::vector<std::string> keys;
    std::set<std::string> seen;
    std::vector<std::map<std::string, double>> all;
    for (const ReplicaResult& r : reps) {
        if (r.status != Status::finished) continue;
        all.push_back(r.scalars());
    }
    // Scene order of measurements, library order of results.
    for (const MeasureSpec& m : scene.measures)
        for (const ReplicaResult& r : reps)
            for (const MeasureResult& mr : r.measures) {
                if (mr.name != m.name) continue;
                for (const std::string& name : mr.order) {
                    for (const std::string& k : {m.name + "." + name, m.name + "." + name + "_min", m.name + "." + name + "_max"}) {
                        bool has = false;
                        for (const auto& s : all) has = has || s.count(k);
                        if (has && seen.insert(k).second) keys.push_back(k);
                    }
                }
            }
    std::vector<std::pair<std::string, Estimate>> out;
    for (const std::string& k : keys) {
        if (k.size() > 6 && k.compare(k.size() - 6, 6, "_error") == 0) continue;
        Estimate e;
        std::vector<double> v;
        for (const auto& s : all) {
            auto it = s.find(k);
            if (it != s.end() && std::isfinite(it->second)) v.push_back(it->second);
        }
        e.n = static_cast<int64_t>(v.size());
        const std::string mname = k.substr(0, k.find('.'));
        const std::string rname = k.substr(k.find('.') + 1);
        for (const MeasureSpec& m : scene.measures)
            if (m.name == mname) e.unit = scalar_unit(m.kind, rname);
        if (v.empty()) {
            e.mean = NAN;
            e.error = NAN;
            e.error_from = "none";
        } else {
            double sum = 0;
            for (double x : v) sum += x;
            e.mean = sum / static_cast<double>(v.size());
            if (v.size() >= 2) {
                double ss = 0;
                for (double x : v) ss += (x - e.mean) * (x - e.mean);
                e.error = std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
                e.error_from = "replicas";
            } else {
                e.error = NAN;
                e.error_from = "none";
                for (const auto& s : all) {
                    auto it = s.find(k + "_error");
                    if (it != s.end() && std::isfinite(it->second)) {
                        e.error = it->second;
                        e.error_from = "blocks within one replica";
                    }
                }
            }
        }
        out.emplace_back(k, e);
    }
    return out;
}

nlohmann::ordered_json write_run_outputs(const Scene& scene, const std::string& dir, const std::vector<ReplicaResult>& reps,
                                 const nlohmann::ordered_json& execution) {
    nlohmann::ordered_json files = {{"measurements", nlohmann::ordered_json::array()}, {"tables", nlohmann::ordered_json::array()},
                            {"trajectory", nlohmann::ordered_json::array()}, {"checkpoints", nlohmann::ordered_json::array()}};
    nlohmann::ordered_json by_measure = nlohmann::ordered_json::object();
    for (const MeasureSpec& m : scene.measures) {
        std::vector<const MeasureResult*> per;
        for (const ReplicaResult& r : reps)
            for (const MeasureResult& mr : r.measures)
                if (mr.name == m.name) per.push_back(&mr);
        const std::vector<std::string> written = write_measure_tables(dir, m.name, m.kind, per);
        for (const std::string& f : written) files["measurements"].push_back(f);
        by_measure[m.name] = {{"kind", m.kind}, {"files", written}};
        // Results that could not be computed, with the library's reason.
        nlohmann::ordered_json why = nlohmann::ordered_json::object();
        for (const MeasureResult* mr : per)
            for (const auto& [name, reason] : mr->unavailable) why[name] = reason;
        if (!why.empty()) by_measure[m.name]["unavailable"] = why;
    }

    // results.csv: one row per replica.
    const auto summary = summarise(scene, reps);
    std::vector<std::string> scalar_keys;
    {
        std::set<std::string> seen;
        for (const MeasureSpec& m : scene.measures)
            for (const ReplicaResult& r : reps) {
                const auto s = r.scalars();
                for (const MeasureResult& mr : r.measures) {
                    if (mr.name != m.name) continue;
                    for (const std::string& name : mr.order)
                        for (const std::string& k :
                             {m.name + "." + name, m.name + "." + name + "_min", m.name + "." + name + "_max"})
                            if (s.count(k) && seen.insert(k).second) scalar_keys.push_back(k);
                }
            }
    }
    std::string results = "replica,seed,time [time],collisions [count],kicks [count],events [count],"
                          "energy_injected [mass*length^2/time^2],energy_dissipated [mass*length^2/time^2],"
                          "energy_balance [mass*length^2/time^2]";
    for (const std::string& k : scalar_keys) {
        const std::string mname = k.substr(0, k.find('.'));
        std::string unit;
        for (const MeasureSpec& m : scene.measures)
            if (m.name == mname) unit = scalar_unit(m.kind, k.substr(k.find('.') + 1));
        results += "," + k + (unit.empty() ? "" : " [" + unit + "]");
    }
    results += "\n";
    for (const ReplicaResult& r : reps) {
        const Counters& c = r.counters;
        results += std::to_string(r.replica) + "," + std::to_string(r.seed) + "," + shortest(c.time) + "," +
                   std::to_string(c.collisions) + "," + std::to_string(c.kicks) + "," + std::to_string(c.events) + "," +
                   shortest(c.energy_injected) + "," + shortest(c.energy_dissipated) + "," + shortest(c.balance());
        const auto s = r.scalars();
        for (const std::string& k : scalar_keys) {
            auto it = s.find(k);
            results += "," + (it == s.end() ? std::string() : shortest(it->second));
        }
        results += "\n";
    }
    write_file_atomic(dir + "/results.csv", results);
    files["tables"].push_back("results.csv");

    std::string sum = "measurement,result,unit,mean,error,replicas,error_from\n";
    nlohmann::ordered_json sj = nlohmann::ordered_json::object();
    for (const auto& [k, e] : summary) {
        const std::string mname = k.substr(0, k.find('.'));
        const std::string rname = k.substr(k.find('.') + 1);
        sum += mname + "," + rname + "," + e.unit + "," + shortest(e.mean) + "," + shortest(e.error) + "," +
               std::to_string(e.n) + "," + e.error_from + "\n";
        sj[k] = {{"mean", number(e.mean)}, {"error", number(e.error)}, {"replicas", e.n},
                 {"error_from", e.error_from}, {"unit", e.unit}};
    }
    write_file_atomic(dir + "/summary.csv", sum);
    files["tables"].push_back("summary.csv");

    nlohmann::ordered_json replicas = nlohmann::ordered_json::array();
    for (const ReplicaResult& r : reps) {
        const Counters& c = r.counters;
        nlohmann::ordered_json rj;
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
        replicas.push_back(rj);
    }
    if (!reps.empty() && (scene.trajectory.xyz || scene.trajectory.h5md)) {
        if (scene.trajectory.xyz) files["trajectory"].push_back("trajectory.xyz");
        if (scene.trajectory.h5md) files["trajectory"].push_back("trajectory.h5");
    }
    for (const ReplicaResult& r : reps)
        files["checkpoints"].push_back("checkpoints/replica-" + std::to_string(r.replica) + ".final.ggck");

    nlohmann::ordered_json j;
    j["program"] = {{"name", "granulargas"}, {"version", program_version()}, {"library_version", gg_version_string()}};
    j["status"] = "finished";
    j["scene_file"] = scene.source;
    j["scene"] = scene_to_json(scene);
    j["effective_config"] = reps.empty() ? nlohmann::ordered_json(nullptr) : config_to_json(reps[0].config);
    j["mass_convention"] = "energies are (1/2) m v^2 with m = system.mass; T_g = <v^2> does not depend on m";
    j["replicas"] = replicas;
    j["summary"] = sj;
    j["measurements"] = by_measure;
    j["files"] = files;
    j["execution"] = execution;
    write_json_atomic(dir + "/run.json", j);
    return j;
}

std::vector<std::string> draw_figures(const std::string& dir, const std::string& what, std::string& note) {
    const std::string script = plot_script();
    if (script.empty()) {
        note = "figures skipped: granulargas_plot.py not found (set GRANULARGAS_PLOT_SCRIPT)";
        return {};
    }
    const char* py_env = std::getenv("GRANULARGAS_PYTHON");
    const std::string python = py_env ? py_env : "/usr/bin/python3";
    if (access(python.c_str(), X_OK) != 0) {
        note = "figures skipped: " + python + " not found (Debian: apt-get install python3-matplotlib)";
        return {};
    }
    std::error_code ec;
    fs::create_directories(dir + "/figures", ec);
    const std::string log = dir + "/figures/plot.log";
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
    std::vector<std::string> args{python, script, what, dir};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, python.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
        note = "figures skipped: cannot start " + python;
        return {};
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::vector<std::string> pngs;
    std::ifstream l(log);
    std::string line;
    std::string last;
    while (std::getline(l, line)) {
        if (line.rfind("wrote ", 0) == 0) pngs.push_back(line.substr(6));
        else if (!line.empty()) last = line;
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        note = "figures skipped: " + (last.empty() ? std::string("the plotter failed") : last) + " (see " + log + ")";
        return pngs;
    }
    fs::remove(log, ec);
    return pngs;
}

RunOutcome execute_run(const Scene& scene, const RunOptions& opt) {
    RunOutcome out;
    const auto wall0 = Clock::now();
    const std::string started = now_iso();
    out.dir = scene.output_directory();
    const std::string dir = out.dir;
    std::unique_ptr<OutputFolder> folder = claim_run_folder(scene, opt, out);
    if (!folder) return out;
    std::error_code ec;
    fs::create_directories(checkpoint_dir(dir), ec);

    const int64_t n = scene.replicas;
    out.replicas.resize(static_cast<size_t>(n));
    std::vector<std::unique_ptr<Progress>> progress;
    for (int64_t k = 0; k < n; ++k) progress.push_back(std::make_unique<Progress>());
    std::vector<bool> from_disk(static_cast<size_t>(n), false);
    const int threads = std::min<int>(default_threads(opt.threads), static_cast<int>(n));
    {
        ThreadPool pool(threads);
        for (int64_t k = 0; k < n; ++k) {
            if (opt.resume && load_finished_replica(dir, k, out.replicas[static_cast<size_t>(k)])) {
                from_disk[static_cast<size_t>(k)] = true;
                progress[static_cast<size_t>(k)]->fraction = 1.0;
                progress[static_cast<size_t>(k)]->done = true;
                continue;
            }
            pool.submit([&, k] {
                ReplicaJob job;
                job.scene = &scene;
                job.replica = k;
                job.dir = dir;
                job.resume = opt.resume;
                job.progress = progress[static_cast<size_t>(k)].get();
                job.interrupt_at = opt.interrupt_at;
                out.replicas[static_cast<size_t>(k)] = run_replica(job);
            });
        }
        ProgressLine line(!opt.quiet);
        int64_t last_collisions = 0;
        auto last = Clock::now();
        double rate = 0;
        bool first = true;  // a first line at once, then four a second
        while (first || !pool.wait_idle(line.enabled() ? 0.25 : 1.0)) {
            first = false;
            if (!line.enabled()) continue;
            double frac = 0, tmax = 0, energy = 0;
            int64_t coll = 0, running = 0, done = 0;
            for (const auto& p : progress) {
                frac += p->fraction;
                coll += p->collisions;
                tmax = std::max(tmax, p->time.load());
                if (p->running) {
                    ++running;
                    energy += p->energy;
                }
                if (p->done) ++done;
            }
            frac /= static_cast<double>(n);
            const double dt = std::chrono::duration<double>(Clock::now() - last).count();
            if (dt > 0.5) {
                rate = static_cast<double>(coll - last_collisions) / dt;
                last_collisions = coll;
                last = Clock::now();
            }
            const double elapsed = std::chrono::duration<double>(Clock::now() - wall0).count();
            const double eta = frac > 0.01 ? elapsed * (1 - frac) / frac : NAN;
            if (rate == 0 && elapsed > 0) rate = static_cast<double>(coll) / elapsed;
            char of[64] = "";
            if (!scene.burn_in.collisions && !scene.duration.collisions)
                std::snprintf(of, sizeof of, " of %.4g", scene.burn_in.value + scene.duration.value);
            char buf[256];
            std::snprintf(buf, sizeof buf,
                          "granulargas: %3.0f%%  ETA %s  t = %.4g%s  %.3g collisions/s  E/N = %.3e  replicas: %lld done, %lld running",
                          100 * frac, format_duration(eta).c_str(), tmax, of, rate,
                          running ? energy / static_cast<double>(running) : 0.0, static_cast<long long>(done),
                          static_cast<long long>(running));
            line.show(buf);
        }
        line.clear();
    }
    out.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();

    bool any_failed = false, any_interrupted = false;
    for (const ReplicaResult& r : out.replicas) {
        any_failed = any_failed || r.status == Status::failed;
        any_interrupted = any_interrupted || r.status == Status::interrupted;
    }
    nlohmann::ordered_json execution;
    execution["started"] = started;
    execution["wall_seconds"] = out.wall_seconds;
    execution["threads"] = threads;
    execution["host"] = host_name();
    execution["command"] = opt.command;
    execution["resumed"] = opt.resume;
    nlohmann::ordered_json per = nlohmann::ordered_json::array();
    for (size_t k = 0; k < out.replicas.size(); ++k) {
        const ReplicaResult& r = out.replicas[k];
        nlohmann::ordered_json cb = nlohmann::ordered_json::object();
        for (const MeasureResult& m : r.measures) cb[m.name] = m.callback_seconds;
        per.push_back({{"replica", r.replica},
                       {"wall_seconds", r.wall_seconds},
                       {"from_earlier_session", static_cast<bool>(from_disk[k])},
                       {"resumed", r.resumed},
                       {"replayed_time", r.replayed_time},
                       {"measurement_callback_seconds", cb}});
    }
    execution["replicas"] = per;

    if (any_failed || any_interrupted) {
        nlohmann::ordered_json j;
        j["program"] = {{"name", "granulargas"}, {"version", program_version()}, {"library_version", gg_version_string()}};
        j["status"] = any_failed ? "failed" : "interrupted";
        j["scene_file"] = scene.source;
        j["scene"] = scene_to_json(scene);
        nlohmann::ordered_json reps = nlohmann::ordered_json::array();
        for (const ReplicaResult& r : out.replicas) {
            nlohmann::ordered_json rj{{"replica", r.replica}, {"status", status_name(r.status)}};
            if (!r.error.empty()) rj["error"] = r.error;
            reps.push_back(rj);
        }
        j["replicas"] = reps;
        j["execution"] = execution;
        try {
            write_json_atomic(dir + "/run.json", j);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "granulargas: %s\n", e.what());
        }
        for (const ReplicaResult& r : out.replicas)
            if (r.status == Status::failed)
                std::fprintf(stderr, "granulargas: replica %lld failed: %s\n", static_cast<long long>(r.replica),
                             r.error.c_str());
        if (!any_failed)
            std::fprintf(stderr, "granulargas: interrupted; checkpoints in %s; continue with --resume\n",
                         checkpoint_dir(dir).c_str());
        out.exit_code = any_failed ? kExitFailed : kExitInterrupted;
        out.run_json = j;
        return out;
    }
    try {
        out.run_json = write_run_outputs(scene, dir, out.replicas, execution);
        if (scene.figures && opt.figures) {
            out.figures = draw_figures(dir, "run", out.figures_note);
            out.run_json["files"]["figures"] = out.figures;
            write_json_atomic(dir + "/run.json", out.run_json);
        } else {
            out.figures_note = "figures off (output.figures = false or --no-figures)";
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "granulargas: writing the outputs: %s\n", e.what());
        out.exit_code = kExitFailed;
    }
    return out;
}

std::string describe_run(const Scene& scene, const RunOutcome& out) {
    std::ostringstream s;
    const auto summary = summarise(scene, out.replicas);
    auto get = [&](const std::string& key) -> const Estimate* {
        for (const auto& [k, e] : summary)
            if (k == key) return &e;
        return nullptr;
    };
    const gg_config& c = out.replicas.empty() ? scene.config : out.replicas[0].config;
    const int64_t n = scene.replicas;
    char head[512];
    std::snprintf(head, sizeof head,
                  "granulargas %s: scene \"%s\": N = %lld, phi = %.4g, R = %.4g, dV = %.4g, T = %.4g, m = %.4g; "
                  "%lld replica%s (seed %llu%s)\n",
                  program_version().c_str(), scene.name.c_str(), static_cast<long long>(c.n_particles), c.area_fraction,
                  c.restitution, c.kick_amplitude, c.kick_period, c.mass, static_cast<long long>(n), n == 1 ? "" : "s",
                  static_cast<unsigned long long>(out.replicas.empty() ? scene.seed : out.replicas[0].seed),
                  n > 1 ? (" to " + std::to_string(out.replicas.back().seed)).c_str() : "");
    s << head;
    auto error_note = [&](const Estimate& e) -> std::string {
        if (e.error_from == "replicas") return "error from " + std::to_string(e.n) + " independent replicas";
        if (e.error_from == "blocks within one replica")
            return "error from blocks of one replica: too small unless blocks outlast the correlation time";
        return "no error estimate";
    };
    auto line = [&](const std::string& label, const std::string& text) {
        s << "  " << label;
        for (size_t i = label.size(); i < 28; ++i) s << ' ';
        s << text << "\n";
    };
    for (const MeasureSpec& m : scene.measures) {
        const std::string p = m.name + ".";
        if (m.kind == "energy") {
            const Estimate* mean = get(p + "mean");
            const Estimate* tau = get(p + "tau");
            if (m.during != During::burn_in && mean && std::isfinite(mean->mean)) {
                char b[64];
                std::snprintf(b, sizeof b, "%g", c.mass);
                line("steady energy per disk", "E = (1/2) m <v^2> = " + plus_minus(mean->mean, mean->error) + "  (m = " + b +
                                                   "; " + error_note(*mean) +
                                                   (scene.builtin ? "; paper: 1.21e-03" : "") + ")");
            }
            if ((m.during != During::run || !mean || !std::isfinite(mean->mean)) && tau && std::isfinite(tau->mean)) {
                line("relaxation time", "tau = " + plus_minus(tau->mean, tau->error) +
                                            "  (fit E_inf + A exp(-t/tau) over \"" + m.name + "\"; " + error_note(*tau) +
                                            (scene.builtin ? "; paper: 2.63" : "") + ")");
            }
        } else if (m.kind == "collision_rate") {
            const Estimate* r = get(p + "rate");
            if (r && std::isfinite(r->mean))
                line("collision rate", "gamma = " + plus_minus(r->mean, r->error) + " per unit time, whole system  (" +
                                           error_note(*r) + ")");
        } else if (m.kind == "velocity") {
            const Estimate* t = get(p + "T_g");
            const Estimate* a2 = get(p + "a2");
            if (t && std::isfinite(t->mean))
                line("granular temperature", "T_g = <v^2> = " + plus_minus(t->mean, t->error) +
                                                 (a2 ? ", a2 = " + plus_minus(a2->mean, a2->error) : std::string()) + "  (" +
                                                 error_note(*t) + ")");
        } else if (m.kind == "dissipation_places") {
            const Estimate* a = get(p + "alpha");
            if (a && std::isfinite(a->mean)) line("dissipation places", "P(f) ~ f^-alpha, alpha = " + plus_minus(a->mean, a->error));
        } else if (m.kind == "dissipated_energy") {
            const Estimate* mu = get(p + "mu");
            const Estimate* cut = get(p + "cutoff");
            if (mu && std::isfinite(mu->mean))
                line("dissipated energy", "P(dE) ~ dE^-mu, mu = " + plus_minus(mu->mean, mu->error) +
                                              (cut && std::isfinite(cut->mean) ? ", Delta = " + plus_minus(cut->mean, cut->error) : std::string()));
        } else if (m.kind == "structure") {
            const Estimate* b1 = get(p + "beta1");
            const Estimate* b2 = get(p + "beta2");
            if (b1 && std::isfinite(b1->mean))
                line("structure factors", "beta1 = " + plus_minus(b1->mean, b1->error) +
                                              (b2 ? ", beta2 = " + plus_minus(b2->mean, b2->error) : std::string()));
        } else if (m.kind == "tracers") {
            const Estimate* lo = get(p + "slope_low");
            const Estimate* hi = get(p + "slope_high");
            if (lo && std::isfinite(lo->mean))
                line("tracer spectrum", "slopes " + plus_minus(lo->mean, lo->error) + " (low f), " +
                                            (hi ? plus_minus(hi->mean, hi->error) : std::string("?")) + " (high f)");
        }
    }
    double worst = 0, injected = 0;
    int64_t collisions = 0;
    for (const ReplicaResult& r : out.replicas) {
        worst = std::max(worst, std::fabs(r.counters.balance()));
        injected += r.counters.energy_injected;
        collisions += r.counters.collisions;
    }
    char b[256];
    std::snprintf(b, sizeof b, "E0 + injected - dissipated - E = %.1e at worst (of %.3g injected per replica)", worst,
                  injected / static_cast<double>(std::max<size_t>(1, out.replicas.size())));
    line("energy balance", b);
    std::snprintf(b, sizeof b, "%.3g collisions in %.1f s of wall time (%.3g per second)", static_cast<double>(collisions),
                  out.wall_seconds, static_cast<double>(collisions) / std::max(out.wall_seconds, 1e-9));
    line("run", b);
    line("files", out.dir + "/ (run.json, summary.csv, results.csv, one CSV per measurement)");
    if (!out.figures.empty()) {
        std::string f;
        for (const std::string& p : out.figures) f += (f.empty() ? "" : ", ") + p;
        line("figures", f);
    } else {
        line("figures", out.figures_note);
    }
    return s.str();
}

}  // namespace ggp
