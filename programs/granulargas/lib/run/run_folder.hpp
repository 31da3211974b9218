// SPDX-License-Identifier: GPL-3.0-or-later
// A run's folder: claimed for one writer (base/output_folder.hpp) and, once
// the replicas are done, its tables (one CSV per measurement, results.csv,
// summary.csv) and run.json. Sweeps write each run's folder the same way.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/output_folder.hpp"
#include "replica/results.hpp"
#include "scene/scene.hpp"

namespace ggp {

// Takes `dir` for the scene: with resume, a folder of the same scene; else
// a new or empty one, or with force any, whose earlier run's files go
// (and the scene is written as scene.toml). Throws FolderError with the
// message to print when refused.
std::unique_ptr<OutputFolder> claim_run_folder(const Scene& scene, const std::string& dir, bool resume, bool force,
                                               const std::string& command);

// Writes the run folder's tables and run.json from finished replicas.
// Returns run.json.
nlohmann::ordered_json write_run_outputs(const Scene& scene, const std::string& dir, const std::vector<ReplicaResult>& reps,
                                         const nlohmann::ordered_json& execution);

// The "program" entry of run.json and sweep.json.
nlohmann::ordered_json program_json();

}  // namespace ggp
