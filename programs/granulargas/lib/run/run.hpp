// SPDX-License-Identifier: GPL-3.0-or-later
// `granulargas run`: the replicas of a scene on a thread pool, then the run
// folder (CSV per measurement, results.csv, summary.csv, run.json, figures).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replica/replica.hpp"
#include "scene/scene.hpp"

namespace ggp {

// Exit codes of the program (docs/program.md).
enum ExitCode {
    kExitOk = 0,
    kExitFailed = 1,       // a simulation or an output failed
    kExitUsage = 2,        // bad command line, scene or sweep file
    kExitInterrupted = 3,  // SIGINT/SIGTERM: checkpoints written, --resume continues
    kExitSomeFailed = 4    // a sweep finished, but some of its runs failed
};

struct RunOptions {
    int threads = 0;          // 0 = all cores
    bool resume = false;
    bool force = false;       // replace what a run writes in a folder that holds other files
    bool quiet = false;
    bool figures = true;      // also needs scene.figures
    double interrupt_at = -1; // tests: behave as if interrupted at this simulated time after the start
    std::string command;      // the command line, for run.json
};

// Summary of one scalar over replicas.
struct Estimate {
    double mean = 0;
    double error = 0;          // standard error of the mean over replicas, or the
                               // measurement's own error with one replica; NaN if none
    int64_t n = 0;             // replicas with a finite value
    std::string error_from;    // "replicas", "blocks within one replica", "none"
    std::string unit;
};

// Mean and error of every scalar result over the finished replicas, in
// scene order.
std::vector<std::pair<std::string, Estimate>> summarise(const Scene& scene, const std::vector<ReplicaResult>& reps);

struct RunOutcome {
    int exit_code = kExitOk;
    std::string dir;
    std::vector<ReplicaResult> replicas;
    nlohmann::ordered_json run_json;
    std::vector<std::string> figures;
    std::string figures_note;  // why there are none
    double wall_seconds = 0;
};

// Runs a whole scene (every replica) in its output folder.
RunOutcome execute_run(const Scene& scene, const RunOptions& options);

// Writes the run folder's tables and run.json from finished replicas
// (also used by sweeps, one folder per run). Returns run.json.
nlohmann::ordered_json write_run_outputs(const Scene& scene, const std::string& dir, const std::vector<ReplicaResult>& reps,
                                 const nlohmann::ordered_json& execution);

// Draws the figures of a run or sweep folder with matplotlib; returns the
// PNG files written, or an empty list and the reason in `note`.
std::vector<std::string> draw_figures(const std::string& dir, const std::string& what, std::string& note);

// The readable lines printed after a run.
std::string describe_run(const Scene& scene, const RunOutcome& outcome);

// "1.1984(44)e-03"-style text is hard to read; this gives "1.1984e-03 ± 4.4e-06".
std::string plus_minus(double value, double error);

// The program's version string (the library it was built with).
std::string program_version();

}  // namespace ggp
