// SPDX-License-Identifier: GPL-3.0-or-later
// Running sweeps: one run (run_point: its folder, its replica, its outputs
// and record), which runs are left to do, and all the runs of one or more
// sweeps over the threads of every MPI rank.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "base/atomic_file.hpp"
#include "base/interrupt.hpp"
#include "base/pool.hpp"
#include "replica/records.hpp"
#include "run/figures.hpp"
#include "run/run_folder.hpp"
#include "sweep/sweep.hpp"

namespace ggp {
namespace fs = std::filesystem;

namespace {

// CPU time of the calling thread (user + system): a run's own, whatever
// else the process does on its other threads.
double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The progress line over every run left to do.
class SweepProgress {
public:
    SweepProgress(std::vector<SweepBatch>& batches, const RunSettings& s, bool lead)
        : batches_(batches), label_(s.label), line_(lead && !s.quiet), wall0_(std::chrono::steady_clock::now()) {
        for (SweepBatch& b : batches) {
            total_ += b.runs.size();
            earlier_ += b.runs.size() - b.todo.size();
            progress_.emplace_back();
            for (size_t i = 0; i < b.runs.size(); ++i) progress_.back().push_back(std::make_unique<Progress>());
        }
    }
    Progress* of(size_t batch, size_t run) { return progress_[batch][run].get(); }
    void came_back(const RunRecord& r) {
        if (r.status == Status::finished) ++done_;
        if (r.status != Status::failed) return;
        ++failed_;
        line_.clear();
        std::fprintf(stderr, "%s: run %s failed: %s\n", label_.c_str(), r.id.c_str(), r.error.c_str());
    }
    void tick();
    void clear() { line_.clear(); }

private:
    std::vector<SweepBatch>& batches_;
    std::string label_;
    ProgressLine line_;
    std::chrono::steady_clock::time_point wall0_;
    std::vector<std::vector<std::unique_ptr<Progress>>> progress_;
    size_t total_ = 0, earlier_ = 0, done_ = 0, failed_ = 0;
};

void SweepProgress::tick() {
    if (!line_.enabled()) return;
    double frac = 0;
    int64_t running = 0;
    size_t todo = 0;
    for (size_t b = 0; b < batches_.size(); ++b)
        for (size_t i : batches_[b].todo) {
            const Progress& p = *progress_[b][i];
            frac += p.done ? 1.0 : p.fraction.load();
            running += p.running;
            ++todo;
        }
    const double f = todo == 0 ? 1.0 : frac / static_cast<double>(todo);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s: %3.0f%%  ETA %s  runs %zu/%zu done%s, %lld running here", label_.c_str(), 100 * f,
                  format_duration(f > 0.01 ? elapsed * (1 - f) / f : NAN).c_str(), done_ + earlier_, total_,
                  failed_ ? (", " + std::to_string(failed_) + " failed").c_str() : "", static_cast<long long>(running));
    line_.show(buf);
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
    j["cpu_seconds"] = r.cpu_seconds;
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
    r.config = config_from_json(j.at("config"));
    for (const auto& [k, v] : j.at("scalars").items()) r.scalars[k] = number_from(v);
    r.wall_seconds = j.value("wall_seconds", 0.0);
    r.cpu_seconds = j.value("cpu_seconds", 0.0);
    return r;
}

RunRecord run_point(const SweepRun& run, bool resume, double interrupt_at, Progress* progress) {
    const double cpu0 = thread_cpu_seconds();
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
            rec.cpu_seconds = thread_cpu_seconds() - cpu0;
            write_json_atomic(dir + "/record.json", record_to_json(rec));
        }
    } catch (const std::exception& e) {
        rec.status = Status::failed;
        rec.error = e.what();
    }
    rec.cpu_seconds = thread_cpu_seconds() - cpu0;
    return rec;
}

void find_todo(SweepBatch& b, bool resume) {
    b.records.assign(b.runs.size(), RunRecord{});
    b.have.assign(b.runs.size(), false);
    b.todo.clear();
    for (size_t i = 0; i < b.runs.size(); ++i) {
        nlohmann::ordered_json j;
        const std::string dir = b.runs[i].scene.output_directory();
        if (resume && read_json(dir + "/record.json", j)) {
            try {
                RunRecord r = record_from_json(j);
                std::string old;
                if (r.status == Status::finished && read_text(dir + "/scene.toml", old) &&
                    old == scene_to_toml(b.runs[i].scene)) {
                    b.records[i] = r;
                    b.have[i] = true;
                    continue;
                }
            } catch (const std::exception&) {
            }
        }
        b.todo.push_back(i);
    }
}

void run_sweeps(const MpiSession& mpi, std::vector<SweepBatch>& batches, const RunSettings& s) {
    // Task k is run i of batch b, the same on every rank (every rank expands
    // the same sweeps); rank 0 hands out those left to do, the costliest
    // batches' first so that the last runs to start are short ones.
    std::vector<std::pair<size_t, size_t>> tasks;  // (batch, run)
    std::vector<size_t> first(batches.size());
    for (size_t b = 0; b < batches.size(); ++b) {
        first[b] = tasks.size();
        for (size_t i = 0; i < batches[b].runs.size(); ++i) tasks.emplace_back(b, i);
    }
    std::vector<size_t> order(batches.size());
    for (size_t b = 0; b < batches.size(); ++b) order[b] = b;
    std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return batches[x].cost > batches[y].cost; });
    std::vector<size_t> todo;
    for (size_t b : order)
        for (size_t i : batches[b].todo) todo.push_back(first[b] + i);
    SweepProgress progress(batches, s, mpi.coordinator());
    auto work = [&](size_t k) -> std::string {
        const auto [b, i] = tasks[k];
        return record_to_json(run_point(batches[b].runs[i], s.resume, s.interrupt_at, progress.of(b, i))).dump();
    };
    auto on_result = [&](size_t k, const std::string& text) {
        if (text.empty()) return;
        const auto [b, i] = tasks[k];
        batches[b].records[i] = record_from_json(nlohmann::ordered_json::parse(text));
        batches[b].have[i] = true;
        progress.came_back(batches[b].records[i]);
    };
    run_tasks(mpi, todo, s.threads, work, on_result, [&] { progress.tick(); });
    progress.clear();
}

Tally tally(SweepBatch& b) {
    Tally t;
    t.earlier = b.runs.size() - b.todo.size();
    for (size_t i = 0; i < b.runs.size(); ++i) {
        if (!b.have[i]) {
            b.records[i].index = i;
            b.records[i].id = b.runs[i].id;
            b.records[i].params = b.runs[i].params;
            b.records[i].seed = b.runs[i].seed;
            b.records[i].status = Status::interrupted;
        }
        t.finished += b.records[i].status == Status::finished;
        t.interrupted += b.records[i].status == Status::interrupted;
        t.failed += b.records[i].status == Status::failed;
    }
    return t;
}

}  // namespace ggp
