// SPDX-License-Identifier: GPL-3.0-or-later
#include "replica/replica.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include "base/atomic_file.hpp"
#include "replica/records.hpp"
#include "replica/tables.hpp"
#include "base/interrupt.hpp"
#include "base/state_file.hpp"
#include "base/trajectory.hpp"

namespace ggp {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Failure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

void check(gg_status st, const std::string& what, const gg_sim* sim = nullptr) {
    if (st == GG_OK) return;
    throw Failure(what + ": " + gg_status_string(st) + ": " + (sim ? gg_sim_last_error(sim) : gg_last_error()));
}

struct SimPtr {
    gg_sim* p = nullptr;
    StopOnSignal signals;  // registered while the driver advances p
    ~SimPtr() {
        signals.release();
        gg_sim_destroy(p);
    }
};

Counters read_counters(const gg_sim* sim, double t0) {
    gg_stats s;
    std::memset(&s, 0, sizeof s);
    s.struct_size = sizeof s;
    check(gg_sim_get_stats(sim, &s), "gg_sim_get_stats", sim);
    Counters c;
    c.t0 = t0;
    c.time = s.time;
    c.collisions = s.collisions;
    c.kicks = s.kicks;
    c.events = s.events;
    c.roundoff_contacts = s.roundoff_contacts;
    c.stale_events = s.stale_events;
    c.cell_crossings = s.cell_crossings;
    c.kinetic_energy = s.kinetic_energy;
    c.kinetic_energy_com = s.kinetic_energy_com;
    c.initial_kinetic_energy = s.initial_kinetic_energy;
    c.energy_injected = s.energy_injected;
    c.energy_dissipated = s.energy_dissipated;
    return c;
}

// Every result of a measurement, read with the library's getters.
MeasureResult read_results(const gg_measure* m, const MeasureSpec& spec) {
    MeasureResult r;
    r.name = spec.name;
    r.kind = spec.kind;
    int64_t count = 0;
    check(gg_measure_result_count(m, &count), "gg_measure_result_count");
    for (int64_t i = 0; i < count; ++i) {
        const char* name = gg_measure_result_name(m, i);
        if (!name) continue;
        const std::string n(name);
        int64_t len = 0;
        gg_status st = gg_measure_get(m, name, nullptr, 0, &len);
        if (st != GG_OK && st != GG_ERR_ARRAY_LENGTH) {
            r.unavailable[n] = gg_last_error();
            r.order.push_back(n);
            continue;
        }
        std::vector<double> v(static_cast<size_t>(len));
        st = gg_measure_get(m, name, v.data(), len, &len);
        if (st != GG_OK) {
            r.unavailable[n] = gg_last_error();
        } else if (n == "callback_seconds") {
            r.callback_seconds = v.empty() ? 0 : v[0];
            continue;  // wall time: kept apart from the results
        } else {
            r.values[n] = std::move(v);
        }
        r.order.push_back(n);
    }
    return r;
}

gg_sim* create_initial(const Scene& sc, uint64_t seed) {
    gg_sim* sim = nullptr;
    if (!sc.checkpoint_file.empty()) {
        check(gg_sim_load_file(sc.resolve(sc.checkpoint_file).c_str(), &sim), "loading initial.checkpoint " +
                                                                                   sc.resolve(sc.checkpoint_file));
        return sim;
    }
    gg_config c = sc.config;
    c.seed = seed;
    c.init_positions = sc.positions == "square_lattice" ? GG_INIT_SQUARE_LATTICE
                       : sc.positions == "random"       ? GG_INIT_RANDOM
                                                        : GG_INIT_HEX_LATTICE;  // hex also under a file's positions
    c.init_velocities = sc.velocities == "maxwell" ? GG_INIT_MAXWELL : GG_INIT_AT_REST;
    check(gg_sim_create(&c, &sim), "creating the simulation");
    SimPtr guard;
    guard.p = sim;
    if (sc.positions == "file" || sc.velocities == "file") {
        std::vector<double> xy, v;
        read_state_file(sc.resolve(sc.state_file), c.n_particles, sc.velocities == "file", xy, v);
        const int64_t len = 2 * c.n_particles;
        if (sc.positions == "file") check(gg_sim_set_positions(sim, xy.data(), len), "initial.file positions", sim);
        if (sc.velocities == "file") check(gg_sim_set_velocities(sim, v.data(), len), "initial.file velocities", sim);
    }
    guard.p = nullptr;
    return sim;
}

std::vector<unsigned char> state_bytes(const gg_sim* sim) {
    int64_t size = 0;
    check(gg_sim_checkpoint_size(sim, &size), "gg_sim_checkpoint_size", sim);
    std::vector<unsigned char> b(static_cast<size_t>(size));
    int64_t written = 0;
    check(gg_sim_save_buffer(sim, b.data(), size, &written), "gg_sim_save_buffer", sim);
    b.resize(static_cast<size_t>(written));
    return b;
}

// ---- the trajectory observer -----------------------------------------------

struct Trajectory {
    std::vector<std::unique_ptr<TrajectoryWriter>> writers;
    std::vector<std::string> paths;
    int64_t seen = 0;   // frames delivered so far (the frame index)
    int64_t skip = 0;   // frames already in the files (a resume replays them)
    int64_t n = 0;
    bool velocities = true;
    std::vector<double> xy, v;
    std::string error;
    gg_observer_id id = 0;
};

extern "C" int32_t on_frame(void* user, const gg_sim* sim, const gg_sample_event* ev) {
    auto* t = static_cast<Trajectory*>(user);
    const int64_t k = t->seen++;
    if (k < t->skip) return GG_CONTINUE;
    try {
        const int64_t len = 2 * t->n;
        t->xy.resize(static_cast<size_t>(len));
        t->v.resize(static_cast<size_t>(len));
        if (gg_sim_get_positions(sim, t->xy.data(), len) != GG_OK ||
            (t->velocities && gg_sim_get_velocities(sim, GG_FRAME_LAB, t->v.data(), len) != GG_OK))
            throw std::runtime_error(gg_sim_last_error(sim));
        gg_stats s;
        std::memset(&s, 0, sizeof s);
        s.struct_size = sizeof s;
        gg_sim_get_stats(sim, &s);
        for (auto& w : t->writers) w->frame(k, ev->time, s.collisions, t->xy.data(), t->v.data());
        return GG_CONTINUE;
    } catch (const std::exception& e) {
        t->error = std::string("trajectory: ") + e.what();
        return 2;  // neither continue nor stop: the advance call fails
    }
}

// ---- checkpoint state ----------------------------------------------------------

enum class Phase { burn_in, run, done };
const char* phase_name(Phase p) { return p == Phase::burn_in ? "burn_in" : p == Phase::run ? "run" : "done"; }
Phase phase_from(const std::string& s) {
    if (s == "burn_in") return Phase::burn_in;
    if (s == "run") return Phase::run;
    return Phase::done;
}

// Where a checkpoint stands, in the units the driver advances by.
struct Position {
    Phase phase = Phase::burn_in;
    double target_time = 0;  // time mode: the advance_until() target reached
    int64_t collisions = 0;  // collision mode: absolute count reached
    double time = 0;
    int64_t frames = 0;      // trajectory frames written
    int64_t xyz_bytes = -1;
    int64_t h5md_frames = -1;
};

nlohmann::ordered_json position_json(const Position& p) {
    return {{"phase", phase_name(p.phase)}, {"target_time", p.target_time}, {"collisions", p.collisions},
            {"time", p.time},          {"frames", p.frames},           {"xyz_bytes", p.xyz_bytes},
            {"h5md_frames", p.h5md_frames}};
}
Position position_from(const nlohmann::ordered_json& j) {
    Position p;
    p.phase = phase_from(j.at("phase").get<std::string>());
    p.target_time = j.at("target_time").get<double>();
    p.collisions = j.at("collisions").get<int64_t>();
    p.time = j.at("time").get<double>();
    p.frames = j.at("frames").get<int64_t>();
    p.xyz_bytes = j.at("xyz_bytes").get<int64_t>();
    p.h5md_frames = j.at("h5md_frames").get<int64_t>();
    return p;
}

// Everything one replica does; resumable.
class Driver {
public:
    Driver(const ReplicaJob& job, ReplicaResult& out) : job_(job), sc_(*job.scene), out_(out) {
        cdir_ = checkpoint_dir(job.dir);
        tag_ = "replica-" + std::to_string(job.replica);
    }

    void run() {
        const auto wall0 = Clock::now();
        last_ckpt_wall_ = wall0;
        out_.replica = job_.replica;
        out_.seed = sc_.seed + static_cast<uint64_t>(job_.replica);
        fs::create_directories(cdir_);

        nlohmann::ordered_json state;
        const bool have_state = job_.resume && read_json(state_path(), state);
        if (have_state) {
            resume_from(state);
        } else {
            start_fresh();
        }
        out_.wall_seconds = seconds_since(wall0);
    }

private:
    std::string state_path() const { return cdir_ + "/" + tag_ + ".json"; }
    std::string start_path() const { return cdir_ + "/" + tag_ + ".start.ggck"; }
    std::string window_path() const { return cdir_ + "/" + tag_ + ".window.ggck"; }
    std::string window_results_path() const { return cdir_ + "/" + tag_ + ".window.json"; }

    bool writes_trajectory() const {
        return (sc_.trajectory.xyz || sc_.trajectory.h5md) && sc_.trajectory.replica == job_.replica;
    }
    bool recorders_in(Phase p) const {
        for (const MeasureSpec& m : sc_.measures)
            if (m.during == During::all || (p == Phase::burn_in ? m.during == During::burn_in : m.during == During::run))
                return true;
        if (writes_trajectory()) {
            const During d = sc_.trajectory.during;
            if (d == During::all || (p == Phase::burn_in ? d == During::burn_in : d == During::run)) return true;
        }
        return false;
    }
    bool any_all_recorder() const {
        for (const MeasureSpec& m : sc_.measures)
            if (m.during == During::all) return true;
        return writes_trajectory() && sc_.trajectory.during == During::all;
    }

    void start_fresh() {
        sim_.p = create_initial(sc_, out_.seed);
        begin_common();
        check(gg_sim_save_file(sim_.p, start_path().c_str()), "writing " + start_path(), sim_.p);
        open_trajectory(-1, -1, 0);
        phase_burn_in(nullptr);
    }

    // Common to every start: t0, n0, the effective configuration.
    void begin_common() {
        out_.config.struct_size = sizeof out_.config;
        check(gg_sim_get_config(sim_.p, &out_.config), "gg_sim_get_config", sim_.p);
        if (!sc_.checkpoint_file.empty()) out_.seed = out_.config.seed;
        const Counters c = read_counters(sim_.p, 0);
        t0_ = c.time;
        n0_ = c.collisions;
        target_time_ = t0_;
        total_ = phase_length(sc_.burn_in) + phase_length(sc_.duration);
    }

    double phase_length(const Span& s) const { return s.value > 0 ? s.value : 0.0; }

    void resume_from(const nlohmann::ordered_json& state) {
        out_.resumed = true;
        t0_ = state.at("t0").get<double>();
        n0_ = state.at("n0").get<int64_t>();
        const Position at = position_from(state.at("position"));
        const std::string ckpt = cdir_ + "/" + state.at("checkpoint").get<std::string>();
        total_ = phase_length(sc_.burn_in) + phase_length(sc_.duration);
        if (state.contains("burn_in_end_collisions")) burn_end_collisions_ = state["burn_in_end_collisions"].get<int64_t>();
        if (state.contains("burn_in_end_time")) burn_end_time_ = state["burn_in_end_time"].get<double>();

        // Measurements are not in checkpoints (the library has no way to save
        // one), so a phase that records is re-run from where its recorders
        // began, up to the checkpoint, and checked against it byte for byte.
        if (!resume_replays(at.phase)) {
            check(gg_sim_load_file(ckpt.c_str(), &sim_.p), "loading " + ckpt);
            out_.config.struct_size = sizeof out_.config;
            check(gg_sim_get_config(sim_.p, &out_.config), "gg_sim_get_config", sim_.p);
            if (!sc_.checkpoint_file.empty()) out_.seed = out_.config.seed;
            open_trajectory(at.xyz_bytes, at.h5md_frames, at.frames);
            target_time_ = at.target_time;
            if (at.phase == Phase::burn_in) {
                phase_burn_in(&at);
            } else {
                load_window_results();
                phase_run(&at, nullptr);
            }
            return;
        }
        replay_ = true;
        replay_to_ = at;
        replay_bytes_ = read_file(ckpt);
        const bool from_start = at.phase == Phase::burn_in || any_all_recorder();
        if (from_start) {
            check(gg_sim_load_file(start_path().c_str(), &sim_.p), "loading " + start_path());
            out_.config.struct_size = sizeof out_.config;
            check(gg_sim_get_config(sim_.p, &out_.config), "gg_sim_get_config", sim_.p);
            if (!sc_.checkpoint_file.empty()) out_.seed = out_.config.seed;
            target_time_ = t0_;
            open_trajectory(at.xyz_bytes, at.h5md_frames, 0);
            phase_burn_in(nullptr);
        } else {
            check(gg_sim_load_file(window_path().c_str(), &sim_.p), "loading " + window_path());
            out_.config.struct_size = sizeof out_.config;
            check(gg_sim_get_config(sim_.p, &out_.config), "gg_sim_get_config", sim_.p);
            if (!sc_.checkpoint_file.empty()) out_.seed = out_.config.seed;
            nlohmann::ordered_json w;
            if (!read_json(window_results_path(), w)) throw Failure("resume: " + window_results_path() + " is missing");
            open_trajectory(at.xyz_bytes, at.h5md_frames, w.at("frames").get<int64_t>());
            load_window_results();
            target_time_ = burn_end_time_;
            phase_run(nullptr, nullptr);
        }
    }

    void load_window_results() {
        nlohmann::ordered_json w;
        if (!read_json(window_results_path(), w)) throw Failure("resume: " + window_results_path() + " is missing");
        for (const auto& m : w.at("measures")) burn_results_.push_back(measure_from_json(m));
        if (w.contains("burn_in_end_time")) burn_end_time_ = w["burn_in_end_time"].get<double>();
        if (w.contains("burn_in_end_collisions")) burn_end_collisions_ = w["burn_in_end_collisions"].get<int64_t>();
    }

    void open_trajectory(int64_t xyz_keep, int64_t h5md_keep, int64_t frames_seen_at_open) {
        if (!writes_trajectory()) return;
        traj_ = std::make_unique<Trajectory>();
        traj_->n = out_.config.n_particles;
        traj_->velocities = sc_.trajectory.velocities;
        // Frames before the checkpoint are in the files already; a replay
        // delivers them again and they are skipped.
        traj_->skip = replay_ ? replay_to_.frames : 0;
        traj_->seen = frames_seen_at_open;
        if (!replay_ && frames_seen_at_open > 0) traj_->skip = 0;
        const std::string dir = job_.dir;
        if (sc_.trajectory.xyz) {
            traj_->paths.push_back(dir + "/trajectory.xyz");
            traj_->writers.push_back(open_xyz(dir + "/trajectory.xyz", out_.config, sc_.trajectory.velocities, xyz_keep));
        }
        if (sc_.trajectory.h5md) {
            traj_->paths.push_back(dir + "/trajectory.h5");
            traj_->writers.push_back(open_h5md(dir + "/trajectory.h5", out_.config, sc_.trajectory.velocities, h5md_keep));
        }
    }

    void attach_trajectory(Phase p) {
        if (!traj_ || traj_->id > 0) return;
        const During d = sc_.trajectory.during;
        const bool on = d == During::all || (p == Phase::burn_in ? d == During::burn_in : d == During::run);
        if (!on) return;
        gg_observer_def def;
        gg_observer_def_default(&def, sizeof def);
        def.user_data = traj_.get();
        def.sample_interval = sc_.trajectory.interval;
        check(gg_sim_observe_samples(sim_.p, &def, on_frame, &traj_->id), "trajectory observer", sim_.p);
    }
    void detach_trajectory_after(Phase p) {
        if (!traj_ || traj_->id <= 0) return;
        const During d = sc_.trajectory.during;
        if (p == Phase::burn_in && d == During::burn_in) {
            check(gg_sim_remove_observer(sim_.p, traj_->id), "trajectory observer", sim_.p);
            traj_->id = -1;  // done for good
        }
    }

    void attach_measures(Phase p) {
        for (size_t i = 0; i < sc_.measures.size(); ++i) {
            const MeasureSpec& spec = sc_.measures[i];
            const bool now = p == Phase::burn_in ? (spec.during == During::burn_in || spec.during == During::all)
                                                 : spec.during == During::run;
            if (!now) continue;
            gg_measure_def d = spec.def;
            d.start = spec.start_given ? t0_ + spec.def.start : NAN;
            d.stop = std::isinf(spec.def.stop) ? spec.def.stop : t0_ + spec.def.stop;
            if (!spec.particles.empty()) {
                d.particles = spec.particles.data();
                d.particle_count = static_cast<int64_t>(spec.particles.size());
            } else {
                d.particles = nullptr;
            }
            gg_measure* m = nullptr;
            check(gg_measure_create(sim_.p, &d, &m), "measurement \"" + spec.name + "\"", sim_.p);
            measures_.push_back({i, m});
        }
    }

    // Results of the measurements that recorded during the burn-in only,
    // and the position of the phase switch (for a resume that replays
    // the run phase only).
    void finish_burn_in() {
        std::vector<Active> keep;
        for (Active& a : measures_) {
            if (sc_.measures[a.spec].during == During::burn_in) {
                check(gg_measure_detach(a.m), "detaching \"" + sc_.measures[a.spec].name + "\"");
                burn_results_.push_back(read_results(a.m, sc_.measures[a.spec]));
                gg_measure_destroy(a.m);
            } else {
                keep.push_back(a);
            }
        }
        measures_ = keep;
        detach_trajectory_after(Phase::burn_in);
        const Counters c = read_counters(sim_.p, t0_);
        burn_end_time_ = c.time;
        burn_end_collisions_ = c.collisions;
        if (!replay_ || replay_reached_) {
            // Before a replay reaches its checkpoint these exist already, identical.
            check(gg_sim_save_file(sim_.p, window_path().c_str()), "writing " + window_path(), sim_.p);
            nlohmann::ordered_json w;
            w["measures"] = nlohmann::ordered_json::array();
            for (const MeasureResult& r : burn_results_) w["measures"].push_back(measure_to_json(r));
            w["frames"] = traj_ ? traj_->seen : 0;
            w["burn_in_end_time"] = burn_end_time_;
            w["burn_in_end_collisions"] = burn_end_collisions_;
            write_json_atomic(window_results_path(), w);
        }
    }

    void phase_burn_in(const Position* from) {
        attach_measures(Phase::burn_in);
        attach_trajectory(Phase::burn_in);
        if (from && from->phase != Phase::burn_in) throw Failure("resume: not in the burn-in");
        // The target: from t0 (or from the start's collision count).
        advance_phase(Phase::burn_in, sc_.burn_in, t0_, n0_);
        if (stopped_) return;
        finish_burn_in();
        phase_run(nullptr, nullptr);
    }

    void phase_run(const Position* from, const void*) {
        (void)from;
        attach_measures(Phase::run);
        attach_trajectory(Phase::run);
        advance_phase(Phase::run, sc_.duration, burn_end_time_, burn_end_collisions_);
        if (stopped_) return;
        finish();
    }

    // Advances through one phase in chunks of about a tenth of a second of
    // wall time (a split run is bitwise the same as one call), writing
    // checkpoints and watching for interrupts between chunks; a signal
    // during a chunk stops it at its next event (interrupt_in_chunk()).
    void advance_phase(Phase phase, const Span& span, double t_begin, int64_t n_begin) {
        phase_ = phase;
        if (span.value <= 0) return;
        sim_.signals.watch(sim_.p);
        Chunking ch;
        ch.t_begin = t_begin;
        ch.t_end = t_begin + span.value;
        ch.n_end = n_begin + static_cast<int64_t>(span.value);
        ch.dt = span.collisions ? 0 : std::max(span.value * 1e-4, 1e-9);
        if (sc_.checkpoint_interval > 0) {
            const double k = std::floor((current_time() - t0_) / sc_.checkpoint_interval + 1e-9) + 1;
            ch.next_ckpt = t0_ + k * sc_.checkpoint_interval;
        }
        for (;;) {
            const Counters c = read_counters(sim_.p, t0_);
            publish(phase, span, t_begin, n_begin, c);
            const bool done = span.collisions ? c.collisions >= ch.n_end : target_time_ >= ch.t_end;
            if (done) return;
            if (job_.interrupt_at >= 0 && c.time >= t0_ + job_.interrupt_at) request_interrupt();
            if (g_interrupt.load()) {
                if (replay_ && !replay_reached_) {
                    // The checkpoint on disk is later than this state: keep it.
                    stopped_ = true;
                    out_.status = Status::interrupted;
                    return;
                }
                interrupt();
                return;
            }
            const gg_status st = advance_chunk(phase, span, c, ch);
            if (traj_ && !traj_->error.empty()) throw Failure(traj_->error);
            if (st == GG_STOPPED && g_interrupt.load()) {
                interrupt_in_chunk();
                return;
            }
            check(st, std::string("advancing the ") + (phase == Phase::burn_in ? "burn-in" : "run"), sim_.p);
            if (replay_ && !replay_reached_ && replay_to_.phase == phase) {
                const Counters r = read_counters(sim_.p, t0_);
                const bool at = span.collisions ? r.collisions == replay_to_.collisions
                                                : target_time_ == replay_to_.target_time;
                if (at) verify_replay();
            }
            // Periodic checkpoints (none while a replay has not reached the
            // checkpoint it resumes: that one is later).
            const double now = current_time();
            const bool periodic = now >= ch.next_ckpt;
            const bool wall = sc_.checkpoint_wall_interval > 0 &&
                              seconds_since(last_ckpt_wall_) >= sc_.checkpoint_wall_interval;
            if ((periodic || wall) && (!replay_ || replay_reached_)) save_checkpoint();
            while (now >= ch.next_ckpt) ch.next_ckpt += sc_.checkpoint_interval;
        }
    }

    // The targets of one phase and the chunk size that adapts to the wall time.
    struct Chunking {
        double t_begin = 0, t_end = 0;
        int64_t n_end = 0;
        double dt = 0;       // time mode: simulated time per chunk
        int64_t dn = 1000;   // collision mode: collisions per chunk
        double next_ckpt = INFINITY;
    };

    // One advance call towards the phase's end, the next periodic
    // checkpoint or the checkpoint a replay must reach; target_time_ moves
    // only when the target is reached (not when a signal stopped the call).
    gg_status advance_chunk(Phase phase, const Span& span, const Counters& c, Chunking& ch) {
        const bool replaying = replay_ && !replay_reached_ && replay_to_.phase == phase;
        const auto w0 = Clock::now();
        gg_status st;
        if (span.collisions) {
            int64_t target = std::min(ch.n_end, c.collisions + ch.dn);
            if (replaying) target = std::min(target, replay_to_.collisions);
            st = gg_sim_advance_collisions(sim_.p, target - c.collisions);
        } else {
            double target = std::min(ch.t_end, target_time_ + ch.dt);
            if (target_time_ < ch.t_begin) target = std::min(ch.t_end, ch.t_begin + ch.dt);
            target = std::min(target, ch.next_ckpt);
            if (replaying) target = std::min(target, replay_to_.target_time);
            // After a resume from a checkpoint that a signal left inside a
            // chunk, the clock is past the last target reached.
            target = std::max(target, c.time);
            st = gg_sim_advance_until(sim_.p, target);
            if (st == GG_OK) target_time_ = target;
        }
        const double w = seconds_since(w0);
        // Aim at about 0.1 s per chunk.
        const double f = std::clamp(0.1 / std::max(w, 1e-4), 0.25, 4.0);
        if (span.collisions)
            ch.dn = std::max<int64_t>(1, static_cast<int64_t>(static_cast<double>(ch.dn) * f));
        else
            ch.dt *= f;
        return st;
    }

    // A signal stopped an advance at its next event, short of its target.
    // Where a resume loads the checkpoint and goes on (no recorders in this
    // phase), this state is the checkpoint: continuing from it is bitwise
    // the uninterrupted run. Where a resume re-runs the recorders from an
    // earlier state and checks that it arrives at the checkpoint byte for
    // byte, only states at chunk targets can be arrived at again: the last
    // checkpoint is kept (and the work since it is done again).
    void interrupt_in_chunk() {
        if (replay_ && !replay_reached_) {
            stopped_ = true;
            out_.status = Status::interrupted;
            return;
        }
        if (!resume_replays(phase_)) {
            interrupt();
            return;
        }
        stopped_ = true;
        out_.status = Status::interrupted;
        out_.counters = read_counters(sim_.p, t0_);
    }

    // Whether a resume from a checkpoint in phase p re-runs that phase's
    // recorders (measurements are not in checkpoints).
    bool resume_replays(Phase p) const { return recorders_in(p) || (p == Phase::run && any_all_recorder()); }

    double current_time() { return read_counters(sim_.p, t0_).time; }

    void verify_replay() {
        const std::vector<unsigned char> now = state_bytes(sim_.p);
        if (now != replay_bytes_)
            throw Failure("resume: the re-run state differs from the checkpoint (a different build, scene or "
                          "library?); start the run again without --resume");
        replay_reached_ = true;
        out_.replayed_time = read_counters(sim_.p, t0_).time - replay_begin_time();
    }
    double replay_begin_time() const {
        return (replay_to_.phase == Phase::burn_in || any_all_recorder()) ? t0_ : burn_end_time_;
    }

    void publish(Phase phase, const Span& span, double t_begin, int64_t n_begin, const Counters& c) {
        if (!job_.progress) return;
        double done_len = phase == Phase::run ? phase_length(sc_.burn_in) : 0.0;
        double in = span.collisions ? static_cast<double>(c.collisions - n_begin) : (c.time - t_begin);
        in = std::clamp(in, 0.0, span.value);
        // Phases in different units count as equal halves.
        double frac;
        if (sc_.burn_in.collisions == sc_.duration.collisions || sc_.burn_in.value <= 0)
            frac = total_ > 0 ? (done_len + in) / total_ : 1.0;
        else
            frac = (phase == Phase::run ? 0.5 : 0.0) + 0.5 * (span.value > 0 ? in / span.value : 1.0);
        job_.progress->fraction = std::clamp(frac, 0.0, 1.0);
        job_.progress->time = c.time - t0_;  // since the run began
        job_.progress->collisions = c.collisions;
        job_.progress->energy = c.kinetic_energy_com / static_cast<double>(std::max<int64_t>(1, out_.config.n_particles));
    }

    Position position_now() {
        Position p;
        const Counters c = read_counters(sim_.p, t0_);
        p.phase = phase_;
        p.target_time = target_time_;
        p.collisions = c.collisions;
        p.time = c.time;
        p.frames = traj_ ? traj_->seen : 0;
        if (traj_) {
            for (size_t i = 0; i < traj_->writers.size(); ++i) {
                const int64_t pos = traj_->writers[i]->sync();
                if (traj_->paths[i].size() > 4 && traj_->paths[i].substr(traj_->paths[i].size() - 4) == ".xyz")
                    p.xyz_bytes = pos;
                else
                    p.h5md_frames = pos;
            }
        }
        return p;
    }

    // A checkpoint: the simulation (a new file each time), then the state
    // that names it (written atomically), then the old file goes. A crash at
    // any moment leaves a consistent pair.
    void save_checkpoint() {
        const Position p = position_now();
        nlohmann::ordered_json old;
        const bool had = read_json(state_path(), old);
        const int64_t gen = had ? old.value("generation", int64_t{0}) + 1 : 1;
        const std::string name = tag_ + "." + std::to_string(gen) + ".ggck";
        check(gg_sim_save_file(sim_.p, (cdir_ + "/" + name).c_str()), "writing checkpoint " + name, sim_.p);
        nlohmann::ordered_json s;
        s["generation"] = gen;
        s["checkpoint"] = name;
        s["t0"] = t0_;
        s["n0"] = n0_;
        s["position"] = position_json(p);
        s["burn_in_end_time"] = burn_end_time_;
        s["burn_in_end_collisions"] = burn_end_collisions_;
        write_json_atomic(state_path(), s);
        if (had && old.contains("checkpoint")) {
            std::error_code ec;
            const std::string prev = old["checkpoint"].get<std::string>();
            if (prev != name) fs::remove(cdir_ + "/" + prev, ec);
        }
        last_ckpt_wall_ = Clock::now();
    }

    void interrupt() {
        save_checkpoint();
        stopped_ = true;
        out_.status = Status::interrupted;
        out_.counters = read_counters(sim_.p, t0_);
    }

    void finish() {
        out_.counters = read_counters(sim_.p, t0_);
        out_.measures = burn_results_;
        for (Active& a : measures_) {
            out_.measures.push_back(read_results(a.m, sc_.measures[a.spec]));
            gg_measure_destroy(a.m);
        }
        measures_.clear();
        // Scene order.
        std::vector<MeasureResult> ordered;
        for (const MeasureSpec& s : sc_.measures)
            for (const MeasureResult& r : out_.measures)
                if (r.name == s.name) ordered.push_back(r);
        out_.measures = ordered;
        if (traj_) {
            for (auto& w : traj_->writers) w->sync();
            traj_->writers.clear();
        }
        // The final state, to start other runs from (initial.checkpoint).
        check(gg_sim_save_file(sim_.p, (cdir_ + "/" + tag_ + ".final.ggck").c_str()), "writing the final checkpoint",
              sim_.p);
        out_.status = Status::finished;
        nlohmann::ordered_json j = replica_to_json(out_, true);
        write_json_atomic(cdir_ + "/" + tag_ + ".result.json", j);
    }

public:
    bool stopped() const { return stopped_; }
    ~Driver() {
        for (Active& a : measures_) gg_measure_destroy(a.m);
    }

private:
    struct Active {
        size_t spec;
        gg_measure* m;
    };
    const ReplicaJob& job_;
    const Scene& sc_;
    ReplicaResult& out_;
    std::string cdir_, tag_;
    SimPtr sim_;
    std::vector<Active> measures_;
    std::vector<MeasureResult> burn_results_;
    std::unique_ptr<Trajectory> traj_;
    double t0_ = 0;
    int64_t n0_ = 0;
    double total_ = 0;
    double target_time_ = 0;  // the last advance_until() target (time mode)
    double burn_end_time_ = 0;
    int64_t burn_end_collisions_ = 0;
    Phase phase_ = Phase::burn_in;
    bool stopped_ = false;
    bool replay_ = false, replay_reached_ = false;
    Position replay_to_;
    std::vector<unsigned char> replay_bytes_;
    Clock::time_point last_ckpt_wall_;
};

}  // namespace

std::string checkpoint_dir(const std::string& dir) { return dir + "/checkpoints"; }

ReplicaResult run_replica(const ReplicaJob& job) {
    ReplicaResult out;
    if (job.progress) job.progress->running = true;
    const auto wall0 = Clock::now();
    try {
        Driver d(job, out);
        d.run();
        if (d.stopped() && out.status != Status::interrupted) out.status = Status::interrupted;
    } catch (const std::exception& e) {
        out.status = Status::failed;
        out.error = e.what();
        out.wall_seconds = seconds_since(wall0);
    }
    if (job.progress) {
        job.progress->running = false;
        job.progress->done = out.status == Status::finished;
        if (out.status == Status::finished) job.progress->fraction = 1.0;
    }
    return out;
}

bool load_finished_replica(const std::string& dir, int64_t replica, ReplicaResult& out) {
    nlohmann::ordered_json j;
    if (!read_json(checkpoint_dir(dir) + "/replica-" + std::to_string(replica) + ".result.json", j)) return false;
    try {
        out = replica_from_json(j);
    } catch (const std::exception&) {
        return false;
    }
    return out.status == Status::finished;
}

}  // namespace ggp
