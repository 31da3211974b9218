// SPDX-License-Identifier: GPL-3.0-or-later
// `granulargas sweep SWEEP.toml`: the sweep read and expanded, its folder
// claimed (rank 0), its runs on every thread of every rank, its outputs
// and a summary of the fits.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "base/atomic_file.hpp"
#include "base/cli.hpp"
#include "base/interrupt.hpp"
#include "base/output_folder.hpp"
#include "base/pool.hpp"
#include "base/program.hpp"
#include "run/summary.hpp"
#include "sweep/sweep.hpp"

namespace ggp {
namespace fs = std::filesystem;

namespace {

using Json = nlohmann::ordered_json;

// The sweep and its runs, or the exit status (printed on the lead rank).
int load_batch(const Options& a, bool lead, SweepBatch& b) {
    try {
        b.sweep = load_sweep(a.file);
        if (!a.output.empty()) b.sweep.directory = a.output;
        b.runs = expand(b.sweep);
    } catch (const SceneError& e) {
        if (lead) std::fprintf(stderr, "granulargas sweep: %s\n", e.what());
        return kExitUsage;
    } catch (const std::bad_alloc&) {
        if (lead)
            std::fprintf(stderr,
                         "granulargas sweep: out of memory expanding %s into %.0f runs: every run's resolved scene "
                         "is held in memory at once (about %zu bytes each); split the sweep into smaller ones, or "
                         "give it more memory\n",
                         a.file.c_str(), count_runs(b.sweep), kSweepRunBytes);
        return kExitFailed;
    }
    return kExitOk;
}

// Rank 0 takes the folder (a refusal: no runs handed out, so that the
// other ranks end too) and finds the runs left to do.
std::unique_ptr<OutputFolder> claim(const Options& a, SweepBatch& b, std::string& refused) {
    const std::string dir = b.sweep.output_directory();
    std::unique_ptr<OutputFolder> folder;
    try {
        folder = std::make_unique<OutputFolder>(dir, a.resume ? Claim::resume : a.force ? Claim::force : Claim::fresh,
                                                a.command);
    } catch (const FolderError& e) {
        refused = e.what();
        return nullptr;
    }
    std::error_code ec;
    fs::create_directories(dir + "/runs", ec);
    if (!a.resume)
        for (const char* f : {"results.csv", "results.json", "fits.json", "sweep.json", "timing.csv"})
            fs::remove(dir + "/" + f, ec);
    find_todo(b, a.resume);
    return folder;
}

void print_fits(const std::string& dir) {
    Json fits;
    read_json(dir + "/fits.json", fits);
    auto num = [](const Json& v) { return v.is_null() ? NAN : v.get<double>(); };
    for (const auto& f : fits) {
        std::string g;
        if (f.contains("group"))
            for (const auto& [k, v] : f["group"].items()) g += (g.empty() ? " at " : ", ") + k + " = " + param_text(v);
        const std::string fit = f["fit"].get<std::string>(), measure = f["measurement"].get<std::string>();
        if (f.contains("result")) {
            const auto& p = f["result"]["params"];
            const auto& e = f["result"]["errors"];
            std::string txt;
            for (const auto& [k, v] : p.items()) txt += (txt.empty() ? "" : ", ") + k + " = " + plus_minus(num(v), num(e[k]));
            std::printf("  fit %s (%s)%s: %s, chi2/dof = %.3g\n", fit.c_str(), measure.c_str(), g.c_str(), txt.c_str(),
                        num(f["result"]["chi2_dof"]));
        } else if (f.contains("skipped")) {
            std::printf("  fit %s (%s)%s: not made: %s\n", fit.c_str(), measure.c_str(), g.c_str(),
                        f["skipped"].get<std::string>().c_str());
        }
    }
}

// The outputs once every run came back (or sweep.json saying it was
// interrupted), and the exit status.
int finish(const Options& a, const MpiSession& mpi, SweepBatch& b, int threads, double wall) {
    const std::string dir = b.sweep.output_directory();
    Tally t = tally(b);
    const Json exec{{"wall_seconds", wall},  {"threads_per_rank", threads}, {"ranks", mpi.size()},
                    {"command", a.file},     {"resumed", a.resume},        {"runs_from_earlier_sessions", t.earlier},
                    {"built_with_mpi", MpiSession::built_with_mpi()}};
    if (t.interrupted > 0 && !g_interrupt.load()) t.interrupted = 0;
    try {
        if (t.interrupted == 0)
            write_sweep_outputs(b.sweep, b.runs, b.records, dir, exec, b.sweep.figures && !a.no_figures);
        else
            write_json_atomic(dir + "/sweep.json", {{"status", "interrupted"}, {"finished_runs", t.finished},
                                                    {"runs", b.runs.size()}, {"execution", exec}});
    } catch (const std::exception& e) {
        std::fprintf(stderr, "granulargas sweep: writing the outputs: %s\n", e.what());
        return kExitFailed;
    }
    if (t.interrupted > 0) {
        std::fprintf(stderr, "granulargas sweep: interrupted with %zu of %zu runs finished; continue with --resume\n",
                     t.finished, b.runs.size());
        return kExitInterrupted;
    }
    if (!a.quiet) {
        std::printf("granulargas sweep \"%s\": %zu runs (%zu points x %zu seeds) in %.1f s on %d thread%s x %d rank%s%s\n",
                    b.sweep.name.c_str(), b.runs.size(), b.runs.size() / b.sweep.seeds.size(), b.sweep.seeds.size(), wall,
                    threads, threads == 1 ? "" : "s", mpi.size(), mpi.size() == 1 ? "" : "s",
                    t.earlier ? (" (" + std::to_string(t.earlier) + " finished earlier)").c_str() : "");
        if (t.failed) std::printf("  %zu runs failed (their messages are above and in results.json)\n", t.failed);
        print_fits(dir);
        std::printf("  files: %s/ (results.csv, results.json, fits.json, sweep.json, runs/*/)\n", dir.c_str());
    }
    return t.failed ? kExitSomeFailed : kExitOk;
}

}  // namespace

int cmd_sweep(int argc, char** argv, const char* help) {
    const Options a = parse_options(argc, argv, 2, "sweep", help,
                                    kOutput | kThreads | kResume | kForce | kQuiet | kNoFigures | kInterruptAt | kFile);
    if (a.file.empty()) {
        std::fprintf(stderr, "granulargas sweep: needs a sweep file\nTry 'granulargas sweep --help'.\n");
        return kExitUsage;
    }
    MpiSession mpi(&argc, &argv);
    const bool lead = mpi.coordinator();
    if (!mpi.problem().empty()) {
        std::fprintf(stderr, "granulargas sweep: %s\n", mpi.problem().c_str());
        return kExitUsage;
    }
    std::vector<SweepBatch> batches(1);
    SweepBatch& b = batches[0];
    if (const int st = load_batch(a, lead, b); st != kExitOk) return st;
    std::unique_ptr<OutputFolder> folder;
    std::string refused;
    if (lead) folder = claim(a, b, refused);
    RunSettings s;
    s.threads = default_threads(a.threads);
    s.resume = a.resume;
    s.quiet = a.quiet;
    s.interrupt_at = a.interrupt_at;
    s.label = "granulargas sweep";
    install_signal_handlers();
    const auto wall0 = std::chrono::steady_clock::now();
    run_sweeps(mpi, batches, s);
    if (!lead) return kExitOk;
    if (!refused.empty()) {
        std::fprintf(stderr, "granulargas sweep: %s\n", refused.c_str());
        return kExitUsage;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return finish(a, mpi, b, s.threads, wall);
}

}  // namespace ggp
