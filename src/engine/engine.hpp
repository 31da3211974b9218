// SPDX-License-Identifier: GPL-3.0-or-later
// The event-driven engine: the state of N hard disks in a periodic box, the
// event loop that advances it exactly from one collision, cell crossing or
// kick to the next, and the kicks.
//
// The model (docs/model.md): disks move in straight lines between events; a
// collision applies the collision rule (collision/collision_rule.hpp) at the
// contact time (collision/contact_time.hpp); the drive (drive/drive.hpp)
// adds a random velocity to every disk at every kick. The algorithm, for the
// paper's regime (every kick changes every velocity, and only a few
// collisions happen between kicks):
// - Predictions never reach past the next global velocity change (the next
//   kick). Most disks then have no event at all within the window and are
//   not in the calendar; a kick synchronises all disks (O(N), unavoidable)
//   and predicts afresh only within the new window. Cell crossings are
//   scheduled only when they fall inside the window.
// - In driven scenes, while a near list (pairs closer than
//   sigma (1 + skin) when it was built) holds every pair that can meet
//   before the next kick, the engine is "listed": a kick moves every disk,
//   kicks it and tests only the listed pairs, and a disk whose velocity
//   changes within the window is predicted against its listed partners
//   only. Cells are not kept then (no crossings are scheduled; the grid
//   stays as it was when the engine last left it) and pending events are
//   reset only for the disks that had one. The list is rebuilt, with a skin
//   chosen for the disks' speed, when the disks may have moved far enough
//   for an unlisted pair to meet before the next kick. The engine leaves
//   the list, every disk refiled in its cell, when no list can hold for the
//   coming window, and at once when a collision makes a disk faster than
//   the list allows (Engine::leave_list). Otherwise ("gridded", and always
//   in free scenes) predictions search the cell grid and crossings move
//   disks between cells.
// - One event per disk; a prediction records its partner's collision counter
//   and is found stale when it comes due, instead of being deleted. The
//   collision candidate is kept apart from the cell crossing, so a crossing
//   searches only the cells the disk newly borders.
// - The calendar (calendar/event_calendar.hpp) is a calendar queue in free
//   scenes, where every disk always has an event, and a plain indexed heap
//   in driven ones, where a handful of disks have one between two kicks.
// - Stopping (end time, collision count) never modifies the state, so a run
//   split over several calls is bitwise identical to one call.
//
// Positions from a shared epoch. Disks are not moved at every event: disk i
// stores r_i(e), its position extrapolated back to one time e common to all
// disks (the epoch), and its position now is r_i(e) + v_i (t - e). A
// velocity change rewrites r_i(e) so that the disk stays where it is; a cell
// crossing writes nothing but a periodic wrap. So a disk is one 32-byte
// record (r_i(e), v_i), and a neighbour visited in a prediction costs one
// cache line. The epoch moves to the present at every kick, in free scenes
// every kRenumberEvents x N events, and when one disk has travelled
// kEpochSpan boxes, so that t - e stays a few free flights and r_i(e) never
// lies far from the box (far away, positions would lose bits).
//
// Slots and ids. The caller names disks by id (0 .. N-1, the order of
// gg_sim_get_positions). The engine stores them in slots: every per-disk
// array below is indexed by slot, and so are the calendar, the cell lists,
// partners and separated_from_. Systems from kRenumberMinDisks disks on
// keep their slots in the cell grid's row-major order, refreshed as the
// disks move (renumber(), engine/renumber.cpp), so that the neighbours a
// prediction visits sit in nearby memory; smaller ones keep slot = id.
// id_of_ and slot_of_ translate; every public function speaks ids. Slots
// are part of the dynamics in one respect: events at exactly equal times
// are taken in slot order, and kicks draw their increments in slot order.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "calendar/event_calendar.hpp"
#include "collision/collision_rule.hpp"
#include "drive/drive.hpp"
#include "engine/compensated_sum.hpp"
#include "engine/event_sink.hpp"
#include "geometry/cell_grid.hpp"
#include "geometry/vec.hpp"
#include "rng/xoshiro256pp.hpp"

namespace gg {

enum class ComPolicy : int32_t { Subtract = 0, Free = 1 };

struct EngineParams {
    int32_t n = 0;
    double box_length = 1.0;
    double diameter = 0.0;
    double mass = 1.0;
    CollisionRule rule;
    Drive drive;
    ComPolicy com = ComPolicy::Subtract;
    uint64_t seed = 1;
    double tc_time = 0.0;  // TC model: collisions this soon after a disk's last one are elastic
    // Internal tests only: predict from the grid alone (no near list), and
    // scale the speed a listed window allows (below 1, collisions leave the
    // list where they need not; the dynamics are the same either way).
    bool near_list = true;
    double near_cap_scale = 1.0;
};

// The TC model changes a collision only if some collisions are inelastic;
// only then are per-disk last-collision times kept.
inline bool uses_tc_model(const EngineParams& p) { return p.rule.restitution != 1.0 && p.tc_time > 0.0; }

// Only "rotate anyway" leaves pairs approaching after a collision, so only
// then are immediate repeats possible and the partner each disk left
// approaching is kept (again_with_).
inline bool tracks_repeats(const EngineParams& p) {
    return p.rule.rotation_max > 0.0 && p.rule.policy == RotationPolicy::RotateAnyway;
}

// phi = pi N sigma^2 / (4 L^2).
inline double area_fraction(const EngineParams& p) {
    return kPi * p.n * p.diameter * p.diameter / (4.0 * p.box_length * p.box_length);
}

struct Counters {
    int64_t collisions = 0;
    int64_t kicks = 0;
    int64_t cell_crossings = 0;
    int64_t stale_events = 0;
    int64_t roundoff_contacts = 0;  // predicted contacts found not approaching (no velocity change)
};

// Why a run returned.
enum class RunResult { Done, Stopped, CallbackFailed, NoEvents, Collapse, NotFinite, Stalled };

// A count of collisions (or of events without kicks) that nothing can bring
// any closer is given up (RunResult::NoEvents): exactly when every disk
// moves alike, else after the disks have moved, at their rms speed relative
// to the centre of mass, kQuietSpan L^2 / sigma without one collision (a
// pair whose relative orbit on the torus closes without a contact has
// covered it after about L^2 / sigma). Checked every kQuietCheck events
// (collisions and crossings, at least 8 N), on the test that schedules the
// renumbering (no cost per event). The same check finds a clock that has
// not moved over kQuietCheck crossings (RunResult::Stalled): a disk so
// fast that crossing a cell takes less than the clock's resolution.
inline constexpr double kQuietSpan = 100.0;
inline constexpr int64_t kQuietCheck = 65536;

// Storage order (engine/renumber.cpp): systems from this size on keep their
// disks in cell order, refreshed every kRenumberEvents x N collisions and
// crossings (free scenes) or every kRenumberKicks kicks (driven scenes).
inline constexpr int32_t kRenumberMinDisks = 16384;
inline constexpr int64_t kRenumberEvents = 8;
inline constexpr int64_t kRenumberKicks = 64;
// Driven scenes: the kick's predictions test only the pairs of a near list,
// those closer than sigma (1 + skin) when it was built (Engine::
// near_list_covers says when it still holds every pair that can meet before
// the next kick). The skin is chosen at each build (Engine::choose_skin)
// from these, by a cost model: a wider skin lists more pairs, whose test
// every kick pays, and lasts more kicks before the next build, which costs
// about kNearBuildCost pair tests per disk (measured: 325 instructions per
// disk against 47 per listed pair, N = 1024, phi = 0.16).
inline constexpr double kNearSkins[] = {0.2, 0.25, 0.3, 0.35, 0.4, 0.5, 0.6, 0.7, 0.85, 1.0, 1.2, 1.5, 2.0, 2.5, 3.0};
inline constexpr double kNearBuildCost = 8.0;
// The epoch of the positions also moves when a disk has travelled this many
// box lengths along an axis since the last move (Engine::process_crossing).
inline constexpr double kEpochSpan = 16.0;

class Engine {
public:
    explicit Engine(const EngineParams& p);

    const EngineParams& params() const { return p_; }
    int32_t size() const { return p_.n; }
    double time() const { return now_; }
    const Counters& counters() const { return counters_; }
    double energy_injected() const { return injected_.value(); }
    double energy_dissipated() const { return dissipated_.value(); }
    double initial_kinetic_energy() const { return initial_energy_; }
    // Collisions that were immediate repeats (docs/model.md): also counted in
    // counters().collisions.
    int64_t repeat_collisions() const { return repeat_collisions_; }
    RandomStreams& streams() { return rng_; }

    // Replaces the state. Positions must lie in [0, L); the caller validates.
    void set_positions(const std::vector<Vec>& r);
    void set_velocities(const std::vector<Vec>& v);
    void set_state(const std::vector<Vec>& r, const std::vector<Vec>& v);

    // Position of disk `id` at the current time (not wrapped) and velocity.
    Vec position_now(int32_t id) const { return position_at_slot(slot_of_[id]); }
    const Vec& velocity(int32_t id) const { return m_[slot_of_[id]].v; }
    Vec mean_velocity() const;
    double kinetic_energy() const;  // lab frame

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

    // Replaces restitution, rotation and the TC model of a live simulation
    // (the caller validates; mass and geometry stay). Predictions depend on
    // none of them; the collapse watch restarts.
    void set_collision_model(double restitution, double rotation_max, RotationPolicy policy, double tc_time);

    // Consistency check of the stored state; see gg_sim_validate.
    struct Check {
        bool finite = true;
        bool inside = true;
        double worst_overlap = 0.0;  // max(1 - d / sigma) over overlapping pairs
        std::string message;
    };
    Check check() const;

    // The checkpoint (checkpoint/state_archive.hpp) writes and reads the
    // fields below and rebuilds what derives from them.
    friend struct StateArchive;

private:
    struct Pending;
    Vec position_at_slot(int32_t k) const { return m_[k].r + m_[k].v * (now_ - epoch_); }
    bool renumbering() const;
    void renumber(bool refile_calendar);
    void derive_slots();
    void resync(int32_t i);
    void resync_all();
    void move_epoch();
    void predict(int32_t i, double t);
    void predict_listed(int32_t i, double t);
    void earliest_crossing(int32_t i, double t, Pending& ev) const;
    template <class Block>
    void earliest_collision(int32_t i, double t, Pending& ev, Block&& block) const;
    void file(int32_t i);
    void file_all();
    void predict_all();
    void predict_window_listed();
    double kick_all(Vec& vsum, double& fastest2);
    void consider_pair(int32_t i, int32_t j, const Vec& dr, double t, double horizon);
    bool may_cross(int32_t i, double span) const;
    bool near_list_covers(double reach, double speed, double span, double skin) const;
    double choose_skin(double travel) const;
    void build_near_list();
    void derive_partners(bool images);
    void leave_list(double t);
    Vec near_shift(const Vec& d) const;
    void process_crossing(int32_t i, double t);
    void prefetch_disk(int32_t k) const;
    void process_collision(int32_t i, double t, Control& control);
    bool collapsing(double t);
    void reset_collapse_watch();
    RunResult check_progress();
    RunResult bookkeeping();
    void refile_all();
    void forget_repeat_partners();
    bool process_kick(Control& control);  // false: the kick left a non-finite energy
    Vec min_image(Vec d) const;

    // A disk's next event: its earliest collision candidate and the time it
    // leaves its cell, kept apart so that a cell crossing keeps the candidate
    // found so far and searches only the cells it newly borders. Times at or
    // past the horizon (the next kick) are stored as +inf. The filed event is
    // the earlier of the two; the crossing wins a tie.
    struct Pending {
        double collision_time = std::numeric_limits<double>::infinity();
        double crossing_time = std::numeric_limits<double>::infinity();
        int32_t partner = -1;          // -1: no collision candidate
        uint32_t partner_counter = 0;  // partner's collision counter at prediction
        int8_t axis = 0;               // crossing: which axis
        int8_t step = 0;               // crossing: +1 or -1
        int16_t padding = 0;           // explicit, so checkpoints hold no stray bytes
        // Not part of the prediction: this disk's collision count (mod 2^32),
        // kept here because a staleness check reads it together with the
        // partner's pending event, and a prediction is then one line fewer.
        uint32_t counter = 0;
        bool is_crossing() const { return crossing_time <= collision_time; }
        double time() const { return crossing_time <= collision_time ? crossing_time : collision_time; }
    };

    EngineParams p_;
    double sigma2_;
    double contact_guard2_;  // sigma^2 (1 + 1e-8): "still at contact"
    double now_ = 0.0;
    double next_kick_;       // also the prediction horizon
    CellGrid grid_;
    EventCalendar calendar_;
    // Position at the epoch and velocity, one record of 32 bytes aligned to
    // 32: a neighbour visited in predict() costs exactly one cache line (the
    // neighbour loop is most of the run time at large N).
    struct alignas(32) Motion {
        Vec r;
        Vec v;
    };
    static_assert(sizeof(Motion) == 32, "one half cache line per disk");
    // Everything per disk below is indexed by slot (see "Slots and ids").
    std::vector<Motion> m_;
    double epoch_ = 0.0;  // the time every m_[i].r is valid at
    std::vector<int32_t> id_of_;
    std::vector<int32_t> slot_of_;
    // Free scenes: the event count (collisions + crossings) at which
    // renumber() next runs (and moves the epoch).
    int64_t next_renumber_ = std::numeric_limits<int64_t>::max();
    // The disk whose collision with this one was its last event and left the
    // pair separating, or -1: the pair is not predicted to meet again while
    // at contact (earliest_collision). Reset at kicks and new states.
    std::vector<int32_t> separated_from_;
    std::vector<double> last_collision_;  // time of each disk's last collision; empty without the TC model
    std::vector<Pending> pending_;
    // Driven scenes (near_usable_): the near list, each pair closer than
    // sigma + near_skin_ when it was built, once (lower slot first), each
    // pair's periodic image (near_image_), and the same pairs as each disk's
    // partners (near_start_, near_adj_); the skin of the list (a length,
    // chosen at its build); whether the engine is listed (see the top); a
    // bound on how far any disk has moved since the build (near_reach_),
    // the time of the last kick, the largest squared speed any disk has had
    // since, and the largest squared speed a collision may give a disk
    // before the next kick while the list still holds (near_cap2_). Saved
    // in checkpoints (format 4), so that a loaded simulation continues on
    // the same list.
    struct NearPair {
        int32_t i, j;
    };
    bool near_usable_ = false;
    bool listed_ = false;
    double near_skin_ = 0.0;
    double near_reach_ = 0.0;
    double near_since_ = 0.0;
    double near_speed2_ = 0.0;
    double near_cap2_ = 0.0;
    std::vector<NearPair> near_;
    std::vector<Vec> near_image_;
    std::vector<int32_t> near_start_;
    std::vector<int32_t> near_adj_;
    // build_near_list's binning (kept for their storage): each bin's first
    // entry in binned_, each disk's bin, the disks by bin and their
    // positions in that order.
    std::vector<int32_t> bin_start_;
    std::vector<int32_t> bin_of_;
    std::vector<int32_t> binned_;
    std::vector<Vec> binned_r_;
    // Listed: the slots whose pending event or separated partner may differ
    // from none since the last kick (the next kick resets just those).
    std::vector<int32_t> dirty_;
    // Driven scenes: the kick count at the last renumbering.
    int64_t renumbered_at_kick_ = 0;
    // The disks a kick's predictions gave an event before the horizon (some
    // twice): what the calendar is filled with.
    std::vector<int32_t> due_;
    Counters counters_;
    // Inelastic-collapse watch: collisions in a row at one time value.
    double last_collision_time_ = -1.0;
    int64_t same_time_collisions_ = 0;
    int64_t collapse_limit_;
    // Partner slot each disk's last collision left approaching, or -1
    // (tracks_repeats() scenes only, else empty); the repeat count.
    std::vector<int32_t> again_with_;
    int64_t repeat_collisions_ = 0;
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
    double progress_time_ = 0.0;       // the clock when it last moved, seen at a check
    int64_t progress_crossings_ = 0;   // the crossing count then
    // Driven scenes: the slots whose again_with_ may be set, so that a kick
    // clears those instead of all N (most kicks see a handful of collisions).
    std::vector<int32_t> again_set_;
    // A kick left a non-finite energy: every run stops at once until the
    // velocities are set anew.
    bool non_finite_ = false;
    // What process_collision does beyond the rule in this run: track
    // repeats (again_with_ kept) and build detailed records.
    static constexpr uint32_t kTrackRepeats = 1, kBuildDetails = 2;
    uint32_t collision_extras_ = 0;
    CompensatedSum injected_;
    CompensatedSum dissipated_;
    double initial_energy_ = 0.0;
    RandomStreams rng_;
    EventSink* sink_ = nullptr;
    // Set by request_stop() from any thread, read once per event by run().
    std::atomic<bool> stop_requested_{false};
    static_assert(std::atomic<bool>::is_always_lock_free, "request_stop must be async-signal-safe");
};

}  // namespace gg
