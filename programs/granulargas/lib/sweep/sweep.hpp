// SPDX-License-Identifier: GPL-3.0-or-later
// Sweeps: a grid and/or a list of points in scene-key space, times a list of
// seeds, expanded into independent runs (one replica each) that are spread
// over threads and MPI ranks. The pieces are separate so that other
// commands (`granulargas paper` runs its plan's sweeps with them):
//   load_sweep() -> expand() (sweep_file.cpp) -> run_sweeps() (sweep_runs.cpp:
//   run_point() for each run, on the threads of every rank) -> RunRecord per
//   run -> write_sweep_outputs() (sweep_outputs.cpp: tables, sweep_fits()).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "base/distribute.hpp"
#include "replica/replica.hpp"
#include "scene/scene.hpp"

namespace ggp {

struct Axis {
    std::string key;                 // scene key, e.g. "drive.amplitude"
    std::vector<toml::node*> values;  // owned by Sweep::table
};

struct Sweep {
    std::string name;
    std::string source;      // the sweep file
    std::string base_dir;
    std::string directory;   // output folder ("" = name)
    std::vector<uint64_t> seeds{1};
    bool figures = true;
    bool run_figures = false;
    toml::table table;       // the whole file
    toml::table base;        // the base scene: sweep.scene's file, then [scene]
    std::string base_source;
    std::vector<Axis> grid;  // in file order; the last varies fastest
    std::vector<const toml::table*> points;
    SourceMap sources;       // positions of the base scene's values
    std::string output_directory() const { return directory.empty() ? name : directory; }
};

// One run of a sweep: its scene (one replica, its own folder) and where it
// sits in the sweep.
struct SweepRun {
    size_t index = 0;
    std::string id;                                 // "0007": its folder under runs/
    std::vector<std::pair<std::string, nlohmann::ordered_json>> params;  // axis key -> value
    uint64_t seed = 1;
    Scene scene;
};

// The record of one run: what the sweep's tables and fits are made of.
struct RunRecord {
    size_t index = 0;
    std::string id;
    std::vector<std::pair<std::string, nlohmann::ordered_json>> params;
    uint64_t seed = 0;
    Status status = Status::failed;
    std::string error;
    Counters counters;
    gg_config config{};
    std::map<std::string, double> scalars;  // "measure.result"
    double wall_seconds = 0;
    double cpu_seconds = 0;  // of the thread that ran it, this session
};
nlohmann::ordered_json record_to_json(const RunRecord& r);
RunRecord record_from_json(const nlohmann::ordered_json& j);

Sweep load_sweep(const std::string& path);  // throws SceneError
std::vector<SweepRun> expand(const Sweep& sweep);  // throws SceneError (with the value's line)
// The runs expand() makes (points x seeds), counted without making them.
double count_runs(const Sweep& sweep);
// Memory a run of an expanded sweep takes, for messages: the resident size
// of expanding 10^4 runs with the default measurements, less that of one,
// divided by 10^4 (this program, 0.2.x, x86-64).
constexpr size_t kSweepRunBytes = 2600;

// Runs one point in its folder (resuming it when asked); never throws.
RunRecord run_point(const SweepRun& run, bool resume, double interrupt_at, Progress* progress);

// One sweep being run: its runs, the records of those finished (earlier, or
// as they come back to rank 0) and the ones left to do.
struct SweepBatch {
    Sweep sweep;
    std::vector<SweepRun> runs;
    std::vector<RunRecord> records;
    std::vector<bool> have;
    std::vector<size_t> todo;
    double cost = 1;  // relative cost of a run, for the order (longest first)
};

// Fills batch.todo: every run but, on resume, those whose record.json and
// scene.toml show them finished with the same scene (their records kept).
void find_todo(SweepBatch& batch, bool resume);

struct RunSettings {
    int threads = 0;          // per rank
    bool resume = false;
    bool quiet = false;
    double interrupt_at = -1;
    std::string label;        // of the progress line ("granulargas sweep")
};

// Runs the todo runs of every batch, most costly first, on the threads of
// every MPI rank (distribute.hpp); on rank 0 records and have are filled
// as runs come back, and failures are printed as they happen.
void run_sweeps(const MpiSession& mpi, std::vector<SweepBatch>& batches, const RunSettings& settings);

// Marks the runs that did not come back as interrupted; counts each status.
struct Tally {
    size_t finished = 0, interrupted = 0, failed = 0, earlier = 0;
};
Tally tally(SweepBatch& batch);

// results.csv, results.json, fits.json, timing.csv, sweep.json, figures.
void write_sweep_outputs(const Sweep& sweep, const std::vector<SweepRun>& runs, const std::vector<RunRecord>& records,
                         const std::string& dir, const nlohmann::ordered_json& execution, bool figures);

// The paper's sweep-level fits that the sweep's axes allow.
nlohmann::ordered_json sweep_fits(const Sweep& sweep, const std::vector<SweepRun>& runs, const std::vector<RunRecord>& records);

// A TOML value as JSON (tables are no parameter values: null).
nlohmann::ordered_json node_json(const toml::node& n);
// A parameter value as text (results.csv, messages).
std::string param_text(const nlohmann::ordered_json& v);
// Leaves of a table as dotted paths, in file order.
void leaves(const toml::table& t, const std::string& prefix, std::vector<std::pair<std::string, const toml::node*>>& out);

// `granulargas sweep ...`; returns the exit code.
int cmd_sweep(int argc, char** argv, const char* help);

}  // namespace ggp
