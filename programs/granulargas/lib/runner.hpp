// SPDX-License-Identifier: GPL-3.0-or-later
// One replica of a scene: one gg_sim on the calling thread, from its initial
// state through the burn-in and the run, with its measurements, trajectory
// and checkpoints. The result is a plain record (ReplicaResult) that the
// run folder, the sweep table and MPI transfer all use.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "interrupt.hpp"
#include "scene.hpp"

namespace ggp {

// Every result of one measurement of one replica.
struct MeasureResult {
    std::string name;
    std::string kind;
    std::vector<std::string> order;                     // result names, library order
    std::map<std::string, std::vector<double>> values;  // available results
    std::map<std::string, std::string> unavailable;     // name -> the library's reason
    double callback_seconds = 0;
};

struct Counters {
    double t0 = 0;  // simulated time at the start
    double time = 0;
    int64_t collisions = 0, kicks = 0, events = 0, roundoff_contacts = 0, stale_events = 0, cell_crossings = 0;
    double kinetic_energy = 0, kinetic_energy_com = 0;
    double initial_kinetic_energy = 0, energy_injected = 0, energy_dissipated = 0;
    // E0 + injected - dissipated - E: zero up to round-off.
    double balance() const { return initial_kinetic_energy + energy_injected - energy_dissipated - kinetic_energy; }
};

enum class Status { finished, interrupted, failed };
const char* status_name(Status s);

struct ReplicaResult {
    int64_t replica = 0;
    uint64_t seed = 0;
    Status status = Status::failed;
    std::string error;
    Counters counters;
    std::vector<MeasureResult> measures;
    gg_config config{};          // the effective configuration (derived diameter filled in)
    double wall_seconds = 0;     // this session's
    double replayed_time = 0;    // simulated time re-run on resume to rebuild measurements
    bool resumed = false;

    // Scalar results (length 1; length-2 ranges as _min/_max) as
    // "measure.result" -> value, NaN when unavailable.
    std::map<std::string, double> scalars() const;
};

// With arrays = false only the scalars, counters and status (what a sweep
// table and an MPI transfer need).
nlohmann::ordered_json replica_to_json(const ReplicaResult& r, bool arrays);
ReplicaResult replica_from_json(const nlohmann::ordered_json& j);

// Shared between the worker running a replica and whoever shows progress.
struct Progress {
    std::atomic<double> fraction{0};
    std::atomic<double> time{0};
    std::atomic<int64_t> collisions{0};
    std::atomic<double> energy{0};  // current kinetic energy per disk, COM frame
    std::atomic<bool> running{false};
    std::atomic<bool> done{false};
};

struct ReplicaJob {
    const Scene* scene = nullptr;
    int64_t replica = 0;
    std::string dir;          // the run folder (exists)
    bool resume = false;      // continue from dir/checkpoints if there is a checkpoint
    Progress* progress = nullptr;
    double interrupt_at = -1;  // tests: act as if SIGINT arrived once t0 + this is passed (< 0: never)
};

// Runs (or resumes) one replica. Never throws; failures are in the result.
// A finished replica's result is also saved in dir/checkpoints so that a
// resumed run does not redo it.
ReplicaResult run_replica(const ReplicaJob& job);

// The saved result of a finished replica, if dir holds one for this scene.
bool load_finished_replica(const std::string& dir, int64_t replica, ReplicaResult& out);

std::string checkpoint_dir(const std::string& dir);

}  // namespace ggp
