// SPDX-License-Identifier: GPL-3.0-or-later
// The predictions of every disk at once (after a kick or a new state), from
// the cell grid or the near list, and the filing of the whole calendar.
// The predictions of single disks, at events, are engine.cpp's.
#include <algorithm>
#include <cmath>

#include "collision/contact_time.hpp"
#include "common/inline.hpp"
#include "engine/engine.hpp"
#include "engine/single_predictions.hpp"

namespace gg {

// Predicts every disk at once from the cell grid (after a gridded kick or a
// new state, when every disk is synchronised to now_ and wrapped into the
// box): crossings per disk, then each candidate pair of the grid's
// half-shell sweep once, updating both disks. Gives the same predictions as
// predict() for each disk; it only shares the pair work. Every separated
// partner is forgotten (all callers change velocities or positions), so the
// contact guard of predict() has nothing to exclude.
void Engine::predict_all() {
    if (shear_.on)
        predict_all_sheared();
    else if (physics_ == Physics::Sized)
        predict_all_of<true>();
    else
        predict_all_of<false>();
}

template <bool Sized>
void Engine::predict_all_of() {
    move_epoch();  // a no-op where the callers have just synchronised every disk
    const double t = now_;
    const double horizon = next_kick_;
    const double span = horizon - t;
    with_event_.clear();
    for (int32_t i = 0; i < params_.n; ++i) {
        separated_from_[i] = -1;
        Pending& ev = pending_[i];
        clear_prediction(ev);
        if (may_cross(i, span)) {
            earliest_crossing(i, t, ev);
            if (ev.crossing_time < horizon) with_event_.push_back(i);
        }
    }
    // The epoch is now_, so positions are the stored ones.
    grid_.for_each_pair([&](int32_t i, int32_t j, const Vec& shift) {
        consider_pair<Sized>(i, j, motion_[j].r + shift - motion_[i].r, t, horizon);
    });
    if (params_.drive.kind == DriveKind::None) {
        file_all();
        return;
    }
    // Driven: only the disks with an event before the next kick are filed
    // (a handful; the calendar breaks ties by disk, so the filing order does
    // not matter).
    calendar_.clear();
    for (const int32_t i : with_event_) calendar_.set(i, pending_[i].time());
}

// A candidate pair of a prediction pass (dr = r_j - r_i at the image that
// can meet, at time t): lowers both disks' collision candidates (at equal
// times, to the partner of lower slot), and notes both as having an event,
// if they meet before the horizon.
template <bool Sized>
GG_ALWAYS_INLINE void Engine::consider_pair(int32_t i, int32_t j, const Vec& dr, double t, double horizon) {
    const double tau = contact_time(dr, motion_[i].v, motion_[j].v, contact2<Sized>(i, j));
    const double tc = t + tau;
    if (!(tc < horizon)) return;
    note_pair(i, j, tc);
}

// The split scan's meetings (engine_threads.cpp), in its pair order.
void Engine::note_meetings(const PairMeeting* m, size_t count) {
    for (size_t k = 0; k < count; ++k) note_pair(m[k].i, m[k].j, m[k].tc);
}

// The listed kick's predictions (every disk synchronised at now_, the epoch):
// the disks the last window gave an event or a separated partner are reset,
// then (between walls) every disk's wall contact is found and every listed
// pair is tested. No cell crossings: the cells are not kept.
void Engine::predict_window_listed() {
    if (shear_.on)  // engine_shear_listed.cpp
        physics_ == Physics::Sized ? predict_window_listed_sheared<true>() : predict_window_listed_sheared<false>();
    else if (physics_ == Physics::Sized)
        predict_window_listed_of<true>();
    else
        predict_window_listed_of<false>();
}

template <bool Sized>
void Engine::predict_window_listed_of() {
    const double t = now_;
    const double horizon = next_kick_;
    for (const int32_t k : touched_in_window_) {
        separated_from_[k] = -1;
        clear_prediction(pending_[k]);
    }
    with_event_.clear();
    if (walls_.bounded) listed_walls_at_kick(t);  // fixed walls only: the list's scenes
    // Most listed pairs cannot meet within the window: with dr = r_j - r_i,
    // dv = v_j - v_i, b = dr . dv and c = |dr|^2 - sigma^2, contact at some
    // tau <= span needs c + 2 b tau <= 0 (as |dr + dv tau|^2 >= c + sigma^2 +
    // 2 b tau), so c <= -2 b span. That test (doubled, for round-off and the
    // clock's rounding of now + tau) turns them away without a branch that
    // depends on the sign of b; the rest go to contact_time. The difference
    // is formed as the grid's sweep forms it, with the shift of the nearest
    // image.
    const double reach2 = 4.0 * (horizon - t);
    if (threads_ && split_scan()) {
        scan_listed_split<Sized>(t, horizon, reach2);  // and files them
    } else {
        const Motion* m = motion_.data();
        const Vec* image = near_.images().data();
        const NearList::Pair* const pairs = near_.pairs().data();
        const size_t count = near_.pairs().size();
        scan_pairs_ahead(pairs, m, 0, count, count, [&](size_t k) GG_ALWAYS_INLINE_LAMBDA {
            const NearList::Pair& q = pairs[k];
            const Motion& a = m[q.i];
            const Motion& b = m[q.j];
            const Vec dr = b.r + image[k] - a.r;
            const double c = norm2(dr) - contact2<Sized>(q.i, q.j);
            const double closing = -dot(dr, b.v - a.v);
            if (c > closing * reach2) return;
            consider_pair<Sized>(q.i, q.j, dr, t, horizon);
        });
        if (!defer_filing_) {
            calendar_.clear();
            for (const int32_t i : with_event_) calendar_.set(i, pending_[i].time());
        }
    }
    filing_deferred_ = defer_filing_;
    touched_in_window_.swap(with_event_);
}

// False only when disk i surely stays in its cell for `span` from now
// (positions at the epoch now_): along each axis its distance to the wall
// it moves toward exceeds what it travels, with a margin for the round-off
// of earliest_crossing's division and of the clock. Saves the division of
// earliest_crossing for almost every disk at a kick. Bounded scenes
// (walls stop a disk short of its cell's end, gravity bends its path)
// always compute it.
inline bool Engine::may_cross(int32_t i, double span) const {
    if (walls_.bounded) return true;
    const CellGrid::Coord& c = grid_.coord(i);
    const double cs = grid_.cell_size();
    const Motion& d = motion_[i];
    const double travel = span * (1.0 + 1e-9) + 1e-12 * std::fabs(now_);
    bool may = false;
    for (int k = 0; k < kDim; ++k) {
        // Without branches: the sign of a velocity is a coin flip. A zero
        // component (either sign) has no wall ahead and never skips.
        const double wall = (c[k] + (d.v[k] > 0.0 ? 1 : 0)) * cs;
        const double gap = std::copysign(1.0, d.v[k]) * (wall - d.r[k]);
        may |= !(gap > std::fabs(d.v[k]) * travel);
    }
    return may;
}

// Files every disk's pending event anew: the calendar holds exactly the
// disks with an event before the horizon, at that event's time.
void Engine::file_all() {
    const double horizon = next_kick_;
    if (params_.drive.kind != DriveKind::None) {
        // Driven: a handful of disks have an event before the next kick, and
        // this runs at every kick; filing just those is the cheapest.
        calendar_.clear();
        for (int32_t i = 0; i < params_.n; ++i) {
            const double te = pending_[i].time();
            if (te < horizon) calendar_.set(i, te);
        }
        return;
    }
    // Free: every disk has an event; filed at once at the tuned width.
    std::vector<double> due(static_cast<size_t>(params_.n), std::numeric_limits<double>::infinity());
    for (int32_t i = 0; i < params_.n; ++i) {
        const double te = pending_[i].time();
        if (te < horizon) due[static_cast<size_t>(i)] = te;
    }
    calendar_.assign(due);
}

}  // namespace gg
