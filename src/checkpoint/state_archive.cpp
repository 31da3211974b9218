// SPDX-License-Identifier: GPL-3.0-or-later
#include "checkpoint/state_archive.hpp"

#include <cmath>

namespace gg {

namespace {

// A time a pending event may hold: +inf (none before the horizon), or a
// finite time from the present up to the next kick.
bool valid_event_time(double t, double now, double next_kick) {
    return t == std::numeric_limits<double>::infinity() || (t >= now && t < next_kick);
}

constexpr int64_t kMaxCount = int64_t{1} << 62;

}  // namespace

size_t StateArchive::min_bytes_per_disk() {
    return sizeof(Motion) + sizeof(int32_t) /* id */ + sizeof(int32_t) /* separated partner */ +
           sizeof(Engine::Pending) + sizeof(int32_t) /* cell link */ + sizeof(CellGrid::Coord);
}

std::string StateArchive::complete_load(Engine& e) {
    const size_t n = static_cast<size_t>(e.params_.n);
    if (e.motion_.size() != n || e.id_of_.size() != n || e.separated_from_.size() != n || e.pending_.size() != n ||
        e.last_collision_.size() != (uses_tc_model(e.params_) ? n : 0))
        return "per-disk arrays do not have N entries";
    if (!std::isfinite(e.now_) || std::isnan(e.next_kick_) || e.next_kick_ < e.now_)
        return "clock or next kick time invalid";
    if (!std::isfinite(e.epoch_) || e.epoch_ > e.now_) return "the epoch of the positions is invalid or past the present";
    // Counters are summed in pairs (collisions + kicks, collisions +
    // crossings): below 2^62 each, no sum overflows.
    const Counters& c = e.counters_;
    for (const int64_t k : {c.collisions, c.kicks, c.cell_crossings, c.stale_events, c.roundoff_contacts,
                            e.same_time_collisions_})
        if (k < 0 || k >= kMaxCount) return "a counter is negative or beyond 2^62";
    for (const Xoshiro256pp* g : {&e.rng_.placement, &e.rng_.velocities, &e.rng_.kicks, &e.rng_.kick_times,
                                  &e.rng_.rotation})
        if ((g->s_[0] | g->s_[1] | g->s_[2] | g->s_[3]) == 0) return "a random stream has the all-zero state";
    e.derive_slots();
    for (size_t k = 0; k < n; ++k) {
        const int32_t id = e.id_of_[k];
        if (id < 0 || static_cast<size_t>(id) >= n || e.slot_of_[static_cast<size_t>(id)] != static_cast<int32_t>(k))
            return "disk order arrays are not inverse permutations";
    }
    if (!e.grid_.consistent(e.params_.n)) return "cell lists inconsistent";
    // Repeats: a format 2 checkpoint leaves the engine's own (none).
    if (e.repeat_collisions_ < 0 || e.repeat_collisions_ > c.collisions) return "repeat count outside [0, collisions]";
    if (e.approaching_partner_.size() != (tracks_repeats(e.params_) ? n : 0)) return "repeat partners do not have N entries";
    e.approaching_set_.clear();
    for (size_t k = 0; k < e.approaching_partner_.size(); ++k) {
        const int32_t partner = e.approaching_partner_[k];
        if (partner < -1 || partner >= e.params_.n || static_cast<size_t>(partner) == k) return "repeat partner out of range";
        if (partner >= 0 && e.params_.drive.kind != DriveKind::None) e.approaching_set_.push_back(static_cast<int32_t>(k));
    }
    for (size_t i = 0; i < n; ++i) {
        if (!all_finite(e.motion_[i].r) || !all_finite(e.motion_[i].v))
            return "disk " + std::to_string(i) + " has an invalid position or velocity";
        if (e.separated_from_[i] < -1 || e.separated_from_[i] >= e.params_.n) return "partner index out of range";
        if (!e.last_collision_.empty() && !(e.last_collision_[i] <= e.now_))
            return "disk " + std::to_string(i) + " has its last collision in the future";
        const Engine::Pending& p = e.pending_[i];
        const bool crossing_ok = p.crossing_time == std::numeric_limits<double>::infinity() ||
                                 (p.axis >= 0 && p.axis < kDim && (p.step == 1 || p.step == -1));
        const bool collision_ok = p.collision_time == std::numeric_limits<double>::infinity() ||
                                  (p.partner >= 0 && p.partner < e.params_.n && static_cast<size_t>(p.partner) != i);
        if (!valid_event_time(p.crossing_time, e.now_, e.next_kick_) ||
            !valid_event_time(p.collision_time, e.now_, e.next_kick_) || !crossing_ok || !collision_ok)
            return "pending event of disk " + std::to_string(i) + " invalid";
    }
    // The near list: listed only where the scene can be, the bounds finite,
    // every pair two distinct slots, lower first.
    NearList& near = e.near_;
    if (near.in_use_ && !near.enabled_) return "listed, but the scene keeps no near list";
    if ((near.in_use_ && !(near.bounds_.skin > 0.0 && e.params_.diameter + near.bounds_.skin <= e.params_.box_length / 3.0)) ||
        !std::isfinite(near.bounds_.reach) || near.bounds_.reach < 0.0 || !std::isfinite(near.since_) ||
        near.since_ > e.now_ || !(near.bounds_.speed2 >= 0.0) || std::isnan(near.cap2_) ||
        e.renumbered_at_kick_ < 0 || e.renumbered_at_kick_ > c.kicks)
        return "near list bounds invalid";
    if (!near.in_use_) near.pairs_.clear();
    for (const NearList::Pair& q : near.pairs_)
        if (q.i < 0 || q.i >= q.j || q.j >= e.params_.n) return "near list pair out of range";
    for (const Xoshiro256pp& g : e.rng_.kick_lanes)
        if ((g.s_[0] | g.s_[1] | g.s_[2] | g.s_[3]) == 0) return "a random stream has the all-zero state";
    if (near.in_use_) {
        near.images_.resize(near.pairs_.size());
        for (size_t k = 0; k < near.pairs_.size(); ++k)
            near.images_[k] = near.nearest_shift(e.motion_[static_cast<size_t>(near.pairs_[k].j)].r -
                                                 e.motion_[static_cast<size_t>(near.pairs_[k].i)].r);
        near.derive_partners();
        // Which disks had an event is not stored: the next kick resets all.
        e.touched_in_window_.resize(n);
        for (size_t k = 0; k < n; ++k) e.touched_in_window_[k] = static_cast<int32_t>(k);
        // Listed windows schedule no crossings.
        for (const Engine::Pending& p : e.pending_)
            if (p.crossing_time != std::numeric_limits<double>::infinity()) return "crossing pending while listed";
    }
    const Engine::Check check = e.check();
    if (!check.finite || !check.inside) return check.message;
    if (check.worst_overlap > 1e-9) return "disks overlap by " + std::to_string(check.worst_overlap);
    e.file_all();
    return "";
}

}  // namespace gg
