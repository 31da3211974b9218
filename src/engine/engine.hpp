// SPDX-License-Identifier: GPL-3.0-or-later
// The event-driven engine: N hard disks in a periodic box, advanced exactly
// from one event to the next.
//
// The model and the algorithm, and where each part lives: README.md in
// this folder. The event loop is run(); a collision is process_collision,
// a crossing process_crossing, a kick process_kick (engine_kick.cpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "calendar/event_calendar.hpp"
#include "collision/collision_rule.hpp"
#include "collision/general_rule.hpp"
#include "drive/drive.hpp"
#include "engine/boundary_state.hpp"
#include "engine/compensated_sum.hpp"
#include "engine/disk_kinds.hpp"
#include "engine/engine_params.hpp"
#include "engine/event_sink.hpp"
#include "engine/guard_state.hpp"
#include "engine/impact.hpp"
#include "engine/kick_phases.hpp"
#include "engine/run_control.hpp"
#include "engine/motion.hpp"
#include "engine/near_list.hpp"
#include "engine/pending_event.hpp"
#include "geometry/cell_grid.hpp"
#include "geometry/vec.hpp"
#include "rng/keyed_stream.hpp"
#include "rng/xoshiro256pp.hpp"
#include "species/species.hpp"

namespace gg {

struct ReorderTwins;  // engine/reorder_twins.hpp
struct SavedState;
class GroupedWindow;  // engine/group_window.hpp

class Engine {
public:
    explicit Engine(const EngineParams& p);

    // The threads of the kick's passes (engine_threads.cpp): 1 runs them on
    // the caller's thread; more split them over a pool, with the same bits.
    // `split` runs the split passes even on one (for their phase times).
    void set_threads(int32_t threads, bool split = false);
    int32_t threads() const;
    // The disks per task from which every pass splits (half as many listed
    // pairs for the predictions' scan), untuned: by default passes split
    // from a floor only where timing them says it is faster
    // (engine/split_tuner.hpp). For benchmarks.
    void set_split_threshold(int32_t disks_per_task);
    // The same for every pool formed from now on, in this process: tests
    // lower it so that their systems split (the results never depend on it).
    static void set_default_split_threshold(int32_t disks_per_task);
    using PhaseTimes = KickPhaseTimes;  // engine/kick_phases.hpp
    PhaseTimes phase_times() const;

    const EngineParams& params() const { return params_; }
    int32_t size() const { return params_.n; }
    double time() const { return now_; }
    const Counters& counters() const { return counters_; }
    double energy_injected() const { return injected_.value(); }
    double energy_dissipated() const { return dissipated_.value(); }  // at walls too
    // Walls (engine_walls.cpp): the collisions with them and the energy they
    // took (also in energy_dissipated()); the potential energy -sum m g . r.
    int64_t wall_collisions() const { return walls_.collisions; }
    double wall_energy_dissipated() const { return walls_.dissipated.value(); }
    double wall_energy_injected() const { return walls_.injected.value(); }  // by the vibrating wall
    double potential_energy() const;
    // Lees-Edwards shear (engine_shear.cpp): the work of the sliding
    // boundary (also in energy_injected()), and the images' offset delta in
    // [0, L) now.
    bool sheared() const { return shear_.on; }
    double shear_energy_injected() const { return shear_.injected.value(); }
    double shear_offset() const { return shear_.on ? shear_delta(now_) : 0.0; }
    // The collisional virial sum over collisions of r_ij,a dp_i,b (r_ij =
    // r_i - r_j at contact, dp_i the impulse on i), components xx, xy, yx,
    // yy, since shear_virial_since(), and its collisions (sheared scenes only).
    const double* shear_virial() const { return shear_.virial; }
    double shear_virial_since() const { return shear_.virial_since; }
    int64_t shear_virial_collisions() const { return shear_.virial_collisions; }
    void reset_shear_virial();
    double initial_kinetic_energy() const { return initial_energy_; }
    // Collisions that were immediate repeats (docs/model.md): also counted in
    // counters().collisions.
    int64_t repeat_collisions() const { return repeat_collisions_; }
    RandomStreams& streams() { return rng_; }
    // gg_config::rotation_draws = GG_ROTATION_DRAWS_KEYED: the generator
    // the collision of slots i and j at time t draws its angles from, a
    // function of the seed, the disks' ids (not slots: renumbering keeps
    // it), t and their velocities (motion_, as the rule is about to see
    // them) alone (rng/keyed_stream.hpp).
    bool keyed_rotation() const { return keyed_rotation_; }
    Xoshiro256pp keyed_rotation(int32_t i, int32_t j, double t) const {
        const int32_t a = id_of_[static_cast<size_t>(i)], b = id_of_[static_cast<size_t>(j)];
        const Vec& va = motion_[static_cast<size_t>(a < b ? i : j)].v;
        const Vec& vb = motion_[static_cast<size_t>(a < b ? j : i)].v;
        const double v[4] = {va[0], va[1], vb[0], vb[1]};
        return keyed_stream(rotation_key_, a < b ? a : b, a < b ? b : a, t, v);
    }

    // Replaces the state. Positions must lie in [0, L); the caller validates.
    void set_positions(const std::vector<Vec>& r);
    void set_velocities(const std::vector<Vec>& v);
    void set_state(const std::vector<Vec>& r, const std::vector<Vec>& v);
    // Angular velocities by id (rough scenes keep them; others ignore them
    // until a rough model comes). Resets the energy totals like velocities.
    void set_spins(const std::vector<double>& w);

    // Position of disk `id` at the current time (not wrapped) and velocity.
    Vec position_now(int32_t id) const { return position_at_slot(slot_of_[id]); }
    Vec velocity(int32_t id) const { return velocity_at_slot(slot_of_[id]); }
    // Angular velocity (0 where spins are not kept), species and its kind.
    double spin(int32_t id) const { return kinds_.has_spin() ? kinds_.spins()[static_cast<size_t>(slot_of_[id])] : 0.0; }
    bool has_spin() const { return kinds_.has_spin(); }
    int32_t species(int32_t id) const { return kinds_.species(slot_of_[id]); }
    const DiskKinds& kinds() const { return kinds_; }
    const CellGrid& cell_grid() const { return grid_; }  // as last filed (tests)
    Physics physics() const { return physics_; }
    // The centre-of-mass velocity (the mean velocity for equal masses).
    Vec mean_velocity() const;
    double total_mass() const;
    double kinetic_energy() const;     // translational, lab frame
    double rotational_energy() const;  // sum of (1/2) I w^2; 0 without spins

    // Runs until the first of: time t_end reached (events with time <= t_end
    // are processed), the collision counter reaching collision_target, the
    // event counter (collisions + kicks) reaching event_target.
    // A pending stop request (request_stop) ends it before the next event
    // with RunResult::Stopped, and is then withdrawn.
    RunResult run(double t_end, int64_t collision_target, int64_t event_target);

    // Asks the current run, or the next one if none is running, to stop
    // before its next event. Any thread, and signal handlers: one lock-free
    // atomic store.
    void request_stop() { stop_requested_.store(true, std::memory_order_relaxed); }
    // Withdraws a request no run has taken yet; true if there was one.
    bool withdraw_stop() { return stop_requested_.exchange(false, std::memory_order_relaxed); }

    void set_sink(EventSink* sink) { sink_ = sink; }
    // The host's restitution law (RestitutionLaw::Callback), or null.
    void set_restitution_hook(RestitutionHook* hook) { restitution_hook_ = hook; }
    const std::string& law_failure() const { return law_failure_; }
    // Why the last run stopped with RunResult::SpeedLimit.
    const std::string& limit_failure() const { return limit_failure_; }
    // "" if every disk is within the speed limit (engine/speed_guard.cpp),
    // else what the first one passed ("disk 3 a velocity component of ...").
    std::string first_past_limit() const;
    // A pair of species' own restitution (the caller validates), or NaN to
    // follow the model's.
    void set_pair_restitution(int32_t a, int32_t b, double r);

    // Replaces restitution, rotation and the TC model of a live simulation
    // (the caller validates; mass and geometry stay). Predictions depend on
    // none of them; the collapse watch restarts.
    void set_collision_model(const CollisionModel& model);

    // Consistency check of the stored state; see gg_sim_validate.
    struct Check {
        bool finite = true;
        bool inside = true;
        double worst_overlap = 0.0;  // max(1 - d / sigma) over overlapping pairs
        std::string message;
    };
    Check check() const;

    // What a checkpoint keeps (engine/saved_state.hpp), and the engine
    // rebuilt from it: "" if the state is one this engine could have
    // produced (the engine is then that one), else what is wrong with it
    // (the engine is then unusable).
    SavedState save() const;
    std::string restore(const SavedState& s);

private:
    using Pending = PendingEvent;  // engine/pending_event.hpp
    // engine.cpp: the event loop, collisions, crossings, predictions.
    // Under gravity motion_[k].v is the velocity at the epoch, and the
    // position gains g (t - e)^2 / 2 (engine_walls.cpp).
    Vec position_at_slot(int32_t k) const {
        const double dt = now_ - epoch_;
        const Vec r = motion_[k].r + motion_[k].v * dt;
        return walls_.gravity ? r + (0.5 * dt * dt) * params_.boundary.gravity : r;
    }
    Vec velocity_at_slot(int32_t k) const {
        return walls_.gravity ? motion_[k].v + (now_ - epoch_) * params_.boundary.gravity : motion_[k].v;
    }
    Vec min_image(Vec d) const;
    RunResult start_run(int64_t collision_target, int64_t event_target);
    template <class P>
    RunResult run_loop(double t_end, int64_t collision_target, int64_t event_target);
    RunResult after_event(Control control);
    RunResult after_kick(Control control);
    RunResult finish(RunResult r);
    void prefetch_disk(int32_t k) const;
    template <bool Sized, bool Shear>
    void process_crossing(int32_t i, double t);
    // Done, or LawFailed (the host's law refused it) or SpeedLimit (it would
    // pass the speed limit): then nothing changed.
    template <class P>
    RunResult process_collision(int32_t i, double t, Control& control);
    template <bool Sized, bool Shear>
    void resting_contact(int32_t i, int32_t j, double t);
    double restitution_now(int32_t i, int32_t j, double t);  // single_predictions.hpp
    void note_repeat(int32_t i, int32_t j, bool separating, bool repeat);
    template <class P>
    CollisionDetail detail_of(const Vec (&before)[2], const Vec& vi, const Vec& vj, const Vec& n,
                              const CollisionRule::Outcome& out, double R, bool repeat,
                              const GeneralCollision& general) const;
    template <class P>
    CollisionDetail detail_now(const Vec (&before)[2], int32_t i, int32_t j, const Vec& n,
                               const CollisionRule::Outcome& out, double R, bool repeat,
                               const GeneralCollision& general, double dt, double image_vx) const;
    Control report_collision(int32_t i, int32_t j, double t, const Vec& mid, const CollisionRule::Outcome& out,
                             const CollisionDetail* detail);
    // True when the collision (or wall contact) about to happen would be one
    // too many at a time value that has not moved: an inelastic collapse,
    // whose collisions converge geometrically in time until they all land
    // on one double.
    bool collapsing(double t) {
        if (t != last_collision_time_) {
            last_collision_time_ = t;
            same_time_collisions_ = 0;
            return false;
        }
        return ++same_time_collisions_ >= collapse_limit_;
    }
    // sigma_ij^2 of slots i and j.
    template <bool Sized>
    double contact2(int32_t i, int32_t j) const {
        if constexpr (Sized) {
            const double* a = kinds_.radii();
            const double s = a[i] + a[j];
            return s * s;
        } else {
            (void)i;
            (void)j;
            return sigma2_;
        }
    }
    template <bool Sized>
    void predict(int32_t i, double t);
    template <bool Sized>
    void predict_listed(int32_t i, double t);
    void predict_one(int32_t i, double t);  // predict() of this scene's geometry
    void predict_all();
    template <bool Sized>
    void predict_all_of();
    void predict_window_listed();
    template <bool Sized>
    void predict_window_listed_of();
    template <bool Sized>
    void consider_pair(int32_t i, int32_t j, const Vec& dr, double t, double horizon);
    void note_pair(int32_t i, int32_t j, double tc);
    void note_meetings(const PairMeeting* m, size_t count);  // note_pair of each, in order
    // engine_threads.cpp: the passes split over the pool (threads_ set).
    struct Threads;
    struct ThreadsDeleter {
        void operator()(Threads* t) const;
    };
    std::unique_ptr<Threads, ThreadsDeleter> threads_;
    bool split_kick() const;
    void begin_kick_passes();  // at a kick: whether its passes split
    void end_timed_period();   // as a run returns
    double kick_split(Vec& vsum, double& fastest2, bool remove_mean);
    void subtract_mean(const Vec& mean);
    bool split_scan() const;
    template <bool Sized>
    void scan_listed_split(double t, double horizon, double reach2);
    void file_with_event();
    void file_listed(const std::vector<int32_t>& with_event);
    void plan_window_timed(double speed, double span);
    // engine_groups.cpp: a listed window's events by independent groups.
    friend class GroupedWindow;
    ThreadPool* list_pool();
    void earliest_crossing(int32_t i, double t, Pending& ev) const;
    template <bool Sized, bool Shear>
    void predict_any(int32_t i, double t);  // predict() with or without shear
    // engine_shear.cpp: Lees-Edwards shear (shear_.on scenes only).
    double shear_delta(double t) const { return shear_.ref_delta + shear_.speed * (t - shear_.ref_time); }
    template <class F>
    void for_each_sheared_neighbour(const CellGrid::Coord& c, double t, F&& f) const;
    template <bool Sized>
    void predict_sheared(int32_t i, double t);
    void predict_all_sheared();
    bool near_shear_boundary(const CellGrid::Coord& c) const {
        const int32_t k = grid_.layers();
        return c[1] < k || c[1] >= grid_.cells_per_side() - k;
    }
    template <bool Sized>
    void process_shear_crossing(int32_t i, double t, int32_t step);
    template <bool Sized>
    void process_shift();
    Vec shear_image(Vec d, double t, double& image_vx) const;
    void shear_collision(int32_t i, int32_t j, const Vec& dr, const Vec& vi_before, double image_vx,
                         double vjx_before);
    void init_shear(double ref_time, int32_t q);
    void shear_check(Check& out) const;
    void shear_wrap(int32_t i, Vec& r);
    // engine_shear_listed.cpp: a sheared box's listed windows.
    template <class F>
    void for_each_listed_image(int32_t i, const Vec& ri, double t, F&& f) const;
    template <bool Sized>
    void predict_listed_sheared(int32_t i, double t);
    template <bool Sized>
    void predict_window_listed_sheared();
    void listed_shear_crossing(int32_t i, double t, Pending& ev);
    double flow_speed_bound(double span);
    double flow_speed2(const Vec& vi, const Vec& ri, const Vec& vj, const Vec& rj) const;
    std::vector<Motion> sheared_positions_now() const;
    void wrap_sheared_strays();
    // engine_walls.cpp: walls and gravity (walls_.bounded scenes only).
    void earliest_crossing_bounded(int32_t i, double t, Pending& ev) const;
    void process_wall(int32_t i, double t, int axis, int32_t step);
    // Listed between fixed walls (no cells kept): a disk's wall contact, and every disk's at a kick.
    void listed_wall(int32_t i, double t, Pending& ev);
    void file_at_wall(int32_t i, const Pending& ev);
    void listed_walls_at_kick(double t);
    struct TangentialBefore {
        double vt, w;  // velocity along the wall's tangent, spin
    };
    double rough_wall(int32_t i, double dt, int axis, int32_t step, TangentialBefore& before);
    void report_wall(int32_t i, double t, int axis, int32_t step, double w, double vn,
                     const TangentialBefore& tangential);
    double radius_of_slot(int32_t i) const;
    double wall_time(bool moving, int side, double lo, double hi, double z, double u, double g, double a, double t,
                     bool& contact) const;
    void move_epoch_with_gravity();
    bool wall_check(Check& out) const;
    template <bool Sized, class Block>
    void earliest_collision(int32_t i, double t, Pending& ev, Block&& block) const;
    bool may_cross(int32_t i, double span) const;
    void file(int32_t i);
    void file_all();
    // engine_general.cpp: the collisions of General and Sized scenes.
    // The plain rule with keyed rotation draws (engine_general.cpp): out of
    // the event loop's line, so that the stream's path stays as it was.
    CollisionRule::Outcome collide_keyed(int32_t i, int32_t j, double t, const Vec& n, double R);
    bool collide_general(int32_t i, int32_t j, double t, const Vec& n, CollisionRule::Outcome& out,
                         GeneralCollision& g);
    bool law_restitution(int32_t i, int32_t j, double t, const Vec& n, double& e, double& beta);
    double kick_all_general(Vec& momentum, double& fastest2);
    // engine_kick.cpp: kicks and the choice between the list and the grid.
    // Done; NotFinite (the kick left a non-finite energy); SpeedLimit (it
    // would pass the speed limit, and was not made: nothing changed).
    RunResult process_kick(Control& control);
    double apply_kick(double& speed);
    // engine_thermostat.cpp: apply_kick's form where flow_kick_ is set (the
    // thermostat, or kicks in a sheared box), relative to the flow.
    double apply_kick_in_flow(double& speed);
    double remove_peculiar_mean(const Vec& momentum, double& speed);
    double apply_thermostat(double& speed);
    double kick_all(Vec& vsum, double& fastest2);
    // Whether kick_all splits its pass over the pool (kick_split).
    bool split_uniform_kick() const {
        return params_.drive.distribution == KickDistribution::Uniform && threads_ && split_kick();
    }
    // The plain gas's mean velocity from the sum of the velocities.
    Vec plain_mean(const Vec& vsum) const { return vsum * (1.0 / params_.n); }
    void plan_window(double speed, double span);
    void start_list(double skin);
    void leave_list(double t);
    // engine_state.cpp: new states, synchronising, guards.
    void resync(int32_t i);
    void resync_all();
    void move_epoch();
    void refile_all();
    void forget_repeat_partners();
    void reset_collapse_watch();
    RunResult check_progress();
    RunResult bookkeeping();
    // speed_guard.cpp: the speed limit (RunResult::SpeedLimit).
    void init_speed_guard();
    void note_new_energy(double energy);
    // The kinetic energy as the kicks and collisions since the last new
    // state left it (up to round-off).
    double energy_bound() const {
        return guard_.energy_ref + (injected_.value() - dissipated_.value()) - guard_.balance_ref + walls_.gravity_allowance;
    }
    void update_guard();
    // Per kick, before it: whether it is to be checked; after it, with the
    // energy it injected: whether the collisions until the next are.
    bool kick_may_pass_limit() {
        if (guard_.ceiling <= guard_.quiet_energy) return false;
        update_guard();
        return !(guard_.ceiling <= guard_.kick_energy);
    }
    void after_kick_energy(double injected) {
        guard_.ceiling += injected;
        if (!(guard_.ceiling <= guard_.quiet_energy)) update_guard();
    }
    void save_before_kick();
    bool kick_within_limit();
    void save_undo(int32_t i, int32_t j);
    bool pair_within_limit(int32_t i, int32_t j, double t);
    std::string past_limit(int32_t k) const;
    // saved_state.cpp: what a restored state does not keep.
    void rebuild_derived(const SavedState& s);
    // renumber.cpp: the storage order (renumber_split.cpp: over the pool).
    bool renumbering() const;
    void renumber(bool refile_calendar);
    void derive_slots();
    void reorder(const std::vector<int32_t>& old_of, const std::vector<int32_t>& new_of,
                 const CellGrid::Coord* old_cells, ThreadPool* pool, ReorderTwins& twins);
    void resync_and_renumber();

    EngineParams params_;
    Physics physics_;
    CollisionRule rule_;
    GeneralRule general_rule_;
    DiskKinds kinds_;
    RestitutionHook* restitution_hook_ = nullptr;
    std::string law_failure_;
    double sigma2_;
    double contact_guard2_;  // sigma^2 (1 + 1e-8): "still at contact"
    double now_ = 0.0;
    double next_kick_;       // also the prediction horizon
    double epoch_ = 0.0;     // the time every motion_[i].r is valid at
    CellGrid grid_;
    EventCalendar calendar_;
    NearList near_;
    // Everything per disk below is indexed by slot (engine/renumber.cpp, "Slots and ids").
    std::vector<Motion> motion_;
    std::vector<int32_t> id_of_;
    std::vector<int32_t> slot_of_;
    std::vector<Pending> pending_;
    // The disk whose collision with this one was its last event and left the
    // pair separating, or -1: the pair is not predicted to meet again while
    // at contact (earliest_collision). Reset at kicks and new states.
    std::vector<int32_t> separated_from_;
    std::vector<double> last_collision_;  // time of each disk's last collision; empty without the TC model
    // Partner slot each disk's last collision left approaching, or -1
    // (tracks_repeats() scenes only, else empty); in driven scenes the
    // slots where it may be set, so that a kick clears those instead of all
    // N; and the number of immediate repeats.
    std::vector<int32_t> approaching_partner_;
    std::vector<int32_t> approaching_set_;
    int64_t repeat_collisions_ = 0;
    // The disks a kick's predictions gave an event before the horizon (some
    // twice): what the calendar is filled with. Listed: the slots whose
    // pending event or separated partner may have been set since the last
    // kick (the next kick resets just those).
    std::vector<int32_t> with_event_;
    std::vector<int32_t> touched_in_window_;
    // The storage order's schedule: free scenes, the event count
    // (collisions + crossings) at which renumber() next runs (and moves the
    // epoch); driven scenes, the kick count at the last renumbering.
    int64_t next_renumber_ = std::numeric_limits<int64_t>::max();
    int64_t renumbered_at_kick_ = 0;
    Counters counters_;
    // Inelastic-collapse watch: collisions in a row at one time value.
    double last_collision_time_ = -1.0;
    int64_t same_time_collisions_ = 0;
    int64_t collapse_limit_;
    // Bookkeeping by event count (collisions + crossings): the earlier of
    // the next renumbering and the next progress check, so that the event
    // loop tests one number. The progress check (kQuietSpan): whether the
    // count is watched, the collision count and time when the quiet
    // stretch began, the clock and crossing count when it last moved.
    int64_t next_bookkeeping_ = std::numeric_limits<int64_t>::max();
    int64_t next_progress_check_ = std::numeric_limits<int64_t>::max();
    bool quiet_watch_ = false;
    int64_t quiet_collisions_ = 0;
    double quiet_since_ = 0.0;
    double progress_time_ = 0.0;
    int64_t progress_crossings_ = 0;
    // A kick left a non-finite energy: every run stops at once until the
    // velocities are set anew.
    bool non_finite_ = false;
    // What process_collision does beyond the rule in this run: track
    // repeats (approaching_partner_ kept) and build detailed records.
    // kGuard: check each collision against the speed limit.
    static constexpr uint32_t kTrackRepeats = 1, kBuildDetails = 2, kGuard = 4;
    uint32_t collision_extras_ = 0;
    SpeedGuardState guard_;  // engine/guard_state.hpp
    std::string limit_failure_;
    CompensatedSum injected_;
    CompensatedSum dissipated_;
    WallState walls_;   // engine/boundary_state.hpp
    ShearState shear_;  // engine/boundary_state.hpp
    // The kicks act relative to a flow (apply_kick_in_flow): the thermostat,
    // or a sheared box; kick_extras_: that or gravity (apply_kick's one test).
    bool flow_kick_ = false;
    bool kick_extras_ = false;
    // Where a window may run by groups (engine_groups.cpp), the listed
    // kick's predictions leave the calendar unfiled (and say so).
    bool defer_filing_ = false;
    bool filing_deferred_ = false;
    double initial_energy_ = 0.0;
    RandomStreams rng_;
    // Rotation angles keyed by collision rather than drawn from
    // rng_.rotation in event order (keyed_rotation()), and their key.
    bool keyed_rotation_;
    uint64_t rotation_key_;
    EventSink* sink_ = nullptr;
    // Set by request_stop() from any thread, read once per event by run().
    std::atomic<bool> stop_requested_{false};
    static_assert(std::atomic<bool>::is_always_lock_free, "request_stop must be async-signal-safe");
};

}  // namespace gg
