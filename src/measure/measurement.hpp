// SPDX-License-Identifier: GPL-3.0-or-later
// The base of every built-in measurement. A measurement sees the simulation
// only through the public C interface: the C shim (capi/measure_api.cpp)
// registers it with gg_sim_observe_* like any user observer and forwards the
// events here; at a sample it reads the state with gg_sim_get_positions and
// gg_sim_get_velocities (in def.frame) and passes the arrays. A detached
// measurement gets the same calls from gg_measure_feed_*, so every kind can
// be tested on input with a known answer. Results are named arrays computed
// on demand from what was accumulated.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/failure.hpp"
#include "granulargas/measure.h"

namespace gg::measure {

// What a measurement knows of its simulation, read once at creation with
// gg_sim_get_config().
struct SimInfo {
    int64_t n = 0;
    double box = 0, sigma = 0, mass = 0, restitution = 0;
    int32_t drive = 0, kick_distribution = 0, com_policy = 0;
    double kick_period = 0, kick_amplitude = 0;
    // The boundary of each axis (gg_boundary) and gravity (gg_config).
    int32_t boundary[2] = {GG_BOUNDARY_PERIODIC, GG_BOUNDARY_PERIODIC};
    double gravity[2] = {0, 0};
    double shear_rate = 0;  // gamma_dot of Lees-Edwards shear (gg_config::shear_rate)
    double created_at = 0;  // simulation time when the measurement was created
    // The species (gg_sim_get_species and _info): each disk's, and each
    // species' mass and moment of inertia I (absolute). One species, all
    // disks of mass `mass` and I = 0, for a detached measurement.
    int32_t species_count = 1;
    std::vector<int32_t> species;
    std::vector<double> species_mass, species_inertia;
};

// Which event streams a measurement needs.
struct Streams {
    bool collisions = false;
    bool kicks = false;
    bool samples = false;
};

// A result that cannot be computed now (status NOT_ENOUGH_DATA or
// FIT_FAILED): compute() records it instead of values.
struct Result {
    std::vector<double> values;
    gg_status status = GG_OK;
    std::string why;
};

class ResultSet {
public:
    void set(const std::string& name, std::vector<double> v) { map_[name] = Result{std::move(v), GG_OK, {}}; }
    void scalar(const std::string& name, double v) { set(name, {v}); }
    void unavailable(const std::string& name, gg_status s, std::string why) {
        map_[name] = Result{{}, s, std::move(why)};
    }
    const Result* find(const std::string& name) const {
        auto it = map_.find(name);
        return it == map_.end() ? nullptr : &it->second;
    }
    void clear() { map_.clear(); }

private:
    std::map<std::string, Result> map_;
};

class Measurement {
public:
    Measurement(const gg_measure_def& def, const SimInfo& sim) : def_(def), sim_(sim) {}
    virtual ~Measurement() = default;
    Measurement(const Measurement&) = delete;
    Measurement& operator=(const Measurement&) = delete;

    virtual Streams streams() const = 0;
    // Every result name compute() may produce, in documentation order.
    virtual std::vector<std::string> names() const = 0;

    // Events inside [start, stop] only (the shim filters). Throw only
    // std::bad_alloc; anything else is a bug.
    virtual void on_collisions(const gg_collision_event* /*events*/, int64_t /*count*/) {}
    virtual void on_kicks(const gg_kick_event* /*events*/, int64_t /*count*/) {}
    // The state at `time`: xy and v hold 2 N values (x, y per disk);
    // positions in [0, L), velocities in def.frame.
    virtual void on_sample(double /*time*/, const double* /*xy*/, const double* /*v*/) {}
    // Kinds that read spins: w holds N angular velocities, given just before
    // the on_sample of the same time (attached only; a detached measurement
    // is fed none).
    virtual bool wants_spins() const { return false; }
    virtual void on_spins(const double* /*w*/) {}

    virtual void reset() = 0;
    // Fills `out` with every name of names(): values or the reason why not.
    virtual void compute(ResultSet& out) const = 0;

    // Structure factors only: take another measurement's values as baseline.
    virtual Failure set_baseline(const Measurement* /*baseline*/) {
        return fail(GG_ERR_INVALID_ARGUMENT, "this kind of measurement has no baseline");
    }

    const gg_measure_def& def() const { return def_; }
    const SimInfo& sim() const { return sim_; }

protected:
    gg_measure_def def_;
    SimInfo sim_;
};

// One entry per gg_measure_kind: its defaults and its constructor, which
// checks the kind-specific fields: a bad one is the Failure that
// gg_measure_create() reports, and `out` stays empty.
struct KindEntry {
    int32_t kind;
    const char* name;
    void (*defaults)(gg_measure_def&);
    Failure (*make)(const gg_measure_def&, const SimInfo&, std::unique_ptr<Measurement>& out);
};

// nullptr for an unknown kind.
const KindEntry* find_kind(int32_t kind);

// Checks shared by the kinds, naming the field in the message.
Failure require_positive(double v, const char* field);
Failure require_range_count(int64_t v, int64_t lo, int64_t hi, const char* field);
// NaN (automatic) or finite, and min < max when both are given.
Failure require_fit_range(double lo, double hi, const char* lo_name, const char* hi_name);

}  // namespace gg::measure
