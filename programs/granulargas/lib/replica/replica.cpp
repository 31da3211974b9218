// SPDX-License-Identifier: GPL-3.0-or-later
// The driver of one replica: the burn-in, then the run, each advanced in
// chunks of about a tenth of a second of wall time with checkpoints and
// interrupts between chunks, and the resume from a checkpoint.
#include "replica/replica.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "base/atomic_file.hpp"
#include "base/interrupt.hpp"
#include "replica/measure_set.hpp"
#include "replica/position.hpp"
#include "replica/records.hpp"
#include "replica/shear_record.hpp"
#include "replica/sim_io.hpp"
#include "replica/trajectory_recorder.hpp"

namespace ggp {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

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
        if (p == Phase::run && sheared(sc_)) return true;  // the shear record
        for (const MeasureSpec& m : sc_.measures)
            if (records_in(m.during, p)) return true;
        return writes_trajectory() && records_in(sc_.trajectory.during, p);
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
        take_config();
        const Counters c = read_counters(sim_.p, 0);
        t0_ = c.time;
        n0_ = c.collisions;
        u0_ = start_potential(c);
        target_time_ = t0_;
        total_ = phase_length(sc_.burn_in) + phase_length(sc_.duration);
    }

    double phase_length(const Span& s) const { return s.value > 0 ? s.value : 0.0; }

    // U0 of the balance E0 + U0 + injected - dissipated - E - U. The
    // library's counters (E0 = initial_kinetic_energy, injected,
    // dissipated) run from the simulation's creation, which for a start from
    // initial.checkpoint is that of an earlier run, whose potential energy
    // the checkpoint does not hold: U0 is the one the library's own balance
    // implies at the checkpoint (to round-off, the potential energy at that
    // creation), so that the balance reported covers this run's energy
    // flows. A fresh simulation: its potential energy now.
    double start_potential(const Counters& c) const {
        if (sc_.checkpoint_file.empty()) return c.potential_energy;
        return c.kinetic_energy + c.rotational_energy + c.potential_energy - c.initial_kinetic_energy -
               c.energy_injected + c.energy_dissipated;
    }

    // The configuration the simulation has (a checkpoint start: its seed too).
    void take_config() {
        if (job_.engine_threads > 1)
            check(gg_sim_set_threads(sim_.p, job_.engine_threads), "setting the threads", sim_.p);
        out_.config = read_config(sim_.p);
        if (!sc_.checkpoint_file.empty()) out_.seed = out_.config.seed;
    }

    void resume_from(const nlohmann::ordered_json& state) {
        out_.resumed = true;
        t0_ = state.at("t0").get<double>();
        n0_ = state.at("n0").get<int64_t>();
        u0_ = state.value("u0", 0.0);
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
            take_config();
            open_trajectory(at.xyz_bytes, at.h5md_frames, at.frames);
            target_time_ = at.target_time;
            if (at.phase == Phase::burn_in) {
                phase_burn_in(&at);
            } else {
                load_window_results();
                phase_run();
            }
            return;
        }
        replay_ = true;
        replay_to_ = at;
        replay_bytes_ = read_file(ckpt);
        const bool from_start = at.phase == Phase::burn_in || any_all_recorder();
        if (from_start) {
            check(gg_sim_load_file(start_path().c_str(), &sim_.p), "loading " + start_path());
            take_config();
            target_time_ = t0_;
            open_trajectory(at.xyz_bytes, at.h5md_frames, 0);
            phase_burn_in(nullptr);
        } else {
            check(gg_sim_load_file(window_path().c_str(), &sim_.p), "loading " + window_path());
            take_config();
            nlohmann::ordered_json w;
            if (!read_json(window_results_path(), w)) throw ReplicaFailure("resume: " + window_results_path() + " is missing");
            open_trajectory(at.xyz_bytes, at.h5md_frames, w.at("frames").get<int64_t>());
            load_window_results();
            target_time_ = burn_end_time_;
            phase_run();
        }
    }

    void load_window_results() {
        nlohmann::ordered_json w;
        if (!read_json(window_results_path(), w)) throw ReplicaFailure("resume: " + window_results_path() + " is missing");
        for (const auto& m : w.at("measures")) burn_results_.push_back(measure_from_json(m));
        if (w.contains("burn_in_end_time")) burn_end_time_ = w["burn_in_end_time"].get<double>();
        if (w.contains("burn_in_end_collisions")) burn_end_collisions_ = w["burn_in_end_collisions"].get<int64_t>();
    }

    void open_trajectory(int64_t xyz_keep, int64_t h5md_keep, int64_t frames_seen_at_open) {
        if (!writes_trajectory()) return;
        // Frames before the checkpoint are in the files already; a replay
        // delivers them again and they are skipped.
        const int64_t skip = replay_ ? replay_to_.frames : 0;
        traj_ = std::make_unique<TrajectoryRecorder>(sc_.trajectory, out_.config, sc_.species, sim_.p, job_.dir,
                                                     xyz_keep, h5md_keep, frames_seen_at_open, skip);
    }

    void attach(Phase p) {
        measures_.attach(sim_.p, p, t0_, read_counters(sim_.p, t0_), n0_);
        if (p == Phase::run) shear_.attach(sim_.p);
        if (traj_) traj_->attach(sim_.p, p);
    }

    // Results of the measurements that recorded during the burn-in only,
    // and the position of the phase switch (for a resume that replays
    // the run phase only).
    void finish_burn_in() {
        for (MeasureResult& r : measures_.finish_burn_in()) burn_results_.push_back(std::move(r));
        if (traj_) traj_->detach_after(sim_.p, Phase::burn_in);
        const Counters c = read_counters(sim_.p, t0_);
        burn_end_time_ = c.time;
        burn_end_collisions_ = c.collisions;
        if (!replay_ || replay_reached_) {
            // Before a replay reaches its checkpoint these exist already, identical.
            check(gg_sim_save_file(sim_.p, window_path().c_str()), "writing " + window_path(), sim_.p);
            nlohmann::ordered_json w;
            w["measures"] = nlohmann::ordered_json::array();
            for (const MeasureResult& r : burn_results_) w["measures"].push_back(measure_to_json(r));
            w["frames"] = traj_ ? traj_->frames() : 0;
            w["burn_in_end_time"] = burn_end_time_;
            w["burn_in_end_collisions"] = burn_end_collisions_;
            write_json_atomic(window_results_path(), w);
        }
    }

    void phase_burn_in(const Position* from) {
        attach(Phase::burn_in);
        if (from && from->phase != Phase::burn_in) throw ReplicaFailure("resume: not in the burn-in");
        // The target: from t0 (or from the start's collision count).
        advance_phase(Phase::burn_in, sc_.burn_in, t0_, n0_);
        if (stopped_) return;
        finish_burn_in();
        phase_run();
    }

    void phase_run() {
        attach(Phase::run);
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
            if (traj_ && !traj_->error().empty()) throw ReplicaFailure(traj_->error());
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
        out_.counters.initial_potential_energy = u0_;
    }

    // Whether a resume from a checkpoint in phase p re-runs that phase's
    // recorders (measurements are not in checkpoints).
    bool resume_replays(Phase p) const { return recorders_in(p) || (p == Phase::run && any_all_recorder()); }

    double current_time() { return read_counters(sim_.p, t0_).time; }

    void verify_replay() {
        const std::vector<unsigned char> now = state_bytes(sim_.p);
        if (now != replay_bytes_)
            throw ReplicaFailure("resume: the re-run state differs from the checkpoint (a different build, scene or "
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
        p.frames = traj_ ? traj_->frames() : 0;
        if (traj_) traj_->sync(p);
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
        if (u0_ != 0) s["u0"] = u0_;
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
        out_.counters.initial_potential_energy = u0_;
    }

    void finish() {
        out_.counters = read_counters(sim_.p, t0_);
        out_.counters.initial_potential_energy = u0_;
        out_.measures = measures_.finish(burn_results_);
        if (sheared(sc_)) out_.measures.push_back(shear_.finish(sim_.p, out_.config));
        if (traj_) traj_->close();
        // The final state, to start other runs from (initial.checkpoint).
        check(gg_sim_save_file(sim_.p, (cdir_ + "/" + tag_ + ".final.ggck").c_str()), "writing the final checkpoint",
              sim_.p);
        out_.status = Status::finished;
        nlohmann::ordered_json j = replica_to_json(out_, true);
        write_json_atomic(cdir_ + "/" + tag_ + ".result.json", j);
    }

public:
    bool stopped() const { return stopped_; }

private:
    const ReplicaJob& job_;
    const Scene& sc_;
    ReplicaResult& out_;
    std::string cdir_, tag_;
    SimPtr sim_;
    MeasureSet measures_{sc_};
    ShearRecord shear_{sc_};
    std::vector<MeasureResult> burn_results_;
    std::unique_ptr<TrajectoryRecorder> traj_;
    double t0_ = 0;
    int64_t n0_ = 0;
    double u0_ = 0;  // potential energy at t0 (gravity), for the energy balance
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

}  // namespace ggp
