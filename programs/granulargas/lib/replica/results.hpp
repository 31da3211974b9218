// SPDX-License-Identifier: GPL-3.0-or-later
// What one replica leaves: its counters, every result of its measurements,
// its status. A plain record that the run folder, the sweep table and an
// MPI transfer all use.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "granulargas/granulargas.h"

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
    double rotational_energy = 0;  // sum (1/2) I w^2 of rough disks; not in kinetic_energy
    // Walls and gravity (0 in a periodic box): wall collisions (not in
    // `collisions`), the energy lost at walls and given by a vibrating wall
    // (also in energy_dissipated / energy_injected), -sum m g . r now and
    // at the replica's start.
    int64_t wall_collisions = 0;
    double energy_dissipated_walls = 0, energy_injected_walls = 0;
    double potential_energy = 0, initial_potential_energy = 0;
    // E0 + U0 + injected - dissipated - E - E_rot - U: zero up to round-off
    // (E0 includes the initial rotational energy).
    double balance() const {
        return initial_kinetic_energy + initial_potential_energy + energy_injected - energy_dissipated - kinetic_energy -
               rotational_energy - potential_energy;
    }
};

// Whether a configuration has walls or gravity: its outputs then carry the
// wall counters and the potential energy (a periodic scene's do not).
inline bool has_walls_or_gravity(const gg_config& c) {
    return c.boundary_x == GG_BOUNDARY_WALLS || c.boundary_y == GG_BOUNDARY_WALLS || c.gravity_x != 0 || c.gravity_y != 0;
}

enum class Status { finished, interrupted, failed };
const char* status_name(Status s);
Status status_from(const std::string& name);

struct ReplicaResult {
    int64_t replica = 0;
    uint64_t seed = 0;
    Status status = Status::failed;
    std::string error;
    Counters counters;
    std::vector<MeasureResult> measures;
    gg_config config{};          // the effective configuration (derived diameter filled in)
    double wall_seconds = 0;     // this session's
    double cpu_seconds = 0;      // this session's, of the thread that ran it
    double replayed_time = 0;    // simulated time re-run on resume to rebuild measurements
    bool resumed = false;

    // Scalar results (length 1; length-2 ranges as _min/_max) as
    // "measure.result" -> value, NaN when unavailable.
    std::map<std::string, double> scalars() const;
};

}  // namespace ggp
