// SPDX-License-Identifier: GPL-3.0-or-later
// `granulargas run`: the replicas of a scene on a thread pool, in a run
// folder of its own (run_folder.hpp), then the summary (summary.hpp) and
// the figures (figures.hpp).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/program.hpp"
#include "replica/replica.hpp"
#include "scene/scene.hpp"

namespace ggp {

struct RunOptions {
    int threads = 0;          // 0 = all cores
    bool resume = false;
    bool force = false;       // replace what a run writes in a folder that holds other files
    bool quiet = false;
    bool figures = true;      // also needs scene.figures
    double interrupt_at = -1; // tests: behave as if interrupted at this simulated time after the start
    std::string command;      // the command line, for run.json
};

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

// The readable lines printed after a run.
std::string describe_run(const Scene& scene, const RunOutcome& outcome);

}  // namespace ggp
