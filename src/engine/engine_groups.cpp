// SPDX-License-Identifier: GPL-3.0-or-later
// A listed window's events by independent groups over the pool, bit for
// bit the serial run (docs/parallel_events.md).
//
// Right after a kick's predictions the disks that can meet before the next
// kick are known (the seeds: every pair noted by the predictions). The
// seeded formation (parallel/seeded_groups.hpp) joins them into groups so
// that no disk of one group can touch a disk of another within the window,
// whatever the collisions inside the groups do (the energy bound,
// docs/parallel.md). Each group then runs on some task, its events taken
// in the calendar's order restricted to the group: by time, at equal times
// by slot. Events of different groups read and write different disks, so
// the union of the groups' runs is the serial run; what they add to shared
// sums (the dissipated energy, a compensated sum whose rounding depends on
// its order; the counters; the collapse watch) is kept per task with each
// event's time and slot, and applied afterwards in that order.
//
// A window runs so only where the serial loop would run it whole and
// alone: no stop condition inside it (an end time, a collision or event
// count, samples, collision observers, the speed guard), the equal disks of
// the paper (PlainPhysics) in a periodic box, and the Deltour-Barrat angle
// not drawn from the shared stream (rotation off, or keyed by the collision).
// Otherwise, or when the groups are too large or the near list does not
// cover their reach, the window runs serially, as without threads; and when
// the merged run shows something the serial loop would have stopped or
// acted at inside the window (the collapse watch, the progress check), the
// grouped disks' records are put back as they were at the kick and the
// window runs serially.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "collision/contact_time.hpp"
#include "engine/engine.hpp"
#include "engine/engine_threads.hpp"
#include "engine/single_predictions.hpp"

namespace gg {

namespace {

// Windows with fewer seeds run serially: their events cost less than a run
// of the pool.
constexpr size_t kMinSeeds = 8;
// A group larger than this runs the window serially: its events, one after
// another, would be most of the window, and finding a group's next event
// scans its members.
constexpr int32_t kMaxGroup = 256;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

// A scene whose listed windows may run by groups: its kick split with the
// groups (the tuner's choice, engine_threads.cpp), equal smooth disks in a periodic
// box, the angle not drawn from the shared stream (rotation off, or keyed:
// gg_config::rotation_draws).
bool GroupedWindow::scene(const Engine& e_) {
    const Engine::Threads& th = *e_.threads_;
    return th.groups_now && th.split_now && th.pool.size() >= 2 && e_.physics_ == Physics::Plain && !e_.walls_.bounded && !e_.shear_.on &&
           (e_.keyed_rotation_ || !(e_.rule_.rotation_max > 0.0));
}

// This window, by groups: the serial loop would run it whole, from this
// kick to the next, with nothing to stop or watch at any event inside it.
bool GroupedWindow::may_run(double t_end, int64_t collision_target, int64_t event_target) const {
    constexpr int64_t kNone = std::numeric_limits<int64_t>::max();
    if (!e_.near_.in_use() || !scene(e_)) return false;
    if (collision_target != kNone || event_target != kNone || !(t_end >= e_.next_kick_) || e_.quiet_watch_) return false;
    if (e_.collision_extras_ & (Engine::kGuard | Engine::kBuildDetails)) return false;
    if (e_.sink_ && (e_.sink_->wants_collisions() || e_.sink_->next_sample_time() < e_.next_kick_)) return false;
    if (e_.stop_requested_.load(std::memory_order_relaxed)) return false;
    return e_.touched_in_window_.size() >= 2 * kMinSeeds;
}

// After a listed kick that left the calendar unfiled: the window by groups,
// or the calendar filed for the serial loop.
void GroupedWindow::after_listed_kick(double t_end, int64_t collision_target, int64_t event_target, RunResult r,
                                      Control control) {
    e_.filing_deferred_ = false;
    const bool ok = r == RunResult::Done && control == Control::Continue;
    if (ok && may_run(t_end, collision_target, event_target) && run()) return;
    e_.file_listed(e_.touched_in_window_);
}

// The window from the kick just made (now_) to next_kick_, by groups: true
// if it ran so, false if it is left to the serial loop (every disk as the
// kick left it).
bool GroupedWindow::run() {
    Engine::Threads& th = *e_.threads_;
    GroupWindow& gw = th.groups;
    Clock::time_point t0 = Clock::now();
    const int32_t n = e_.params_.n;
    // The kick's predictions noted every meeting as the pair (i, j) in turn.
    gw.seeds.clear();
    for (size_t k = 0; k + 1 < e_.touched_in_window_.size(); k += 2)
        gw.seeds.emplace_back(e_.touched_in_window_[k], e_.touched_in_window_[k + 1]);
    parallel::WindowDisks d;
    d.n = n;
    d.box_length = e_.params_.box_length;
    d.r = &e_.motion_[0].r;
    d.v = &e_.motion_[0].v;
    d.stride = 2;
    static_assert(sizeof(Motion) == 2 * sizeof(Vec), "stride 2 reads the records");
    d.uniform_mass = e_.params_.mass;
    d.uniform_radius = 0.5 * e_.params_.diameter;
    d.largest_radius = d.uniform_radius;
    // Every pair not listed was sigma + skin apart at the build, and each
    // disk has since moved at most the list's reach (the epoch is now_).
    parallel::NeighbourView near{e_.near_.partner_starts(), e_.near_.partner_data(),
                                 (e_.near_.skin() - 2.0 * e_.near_.bounds().reach) * (1.0 - 1e-9)};
    const double fastest = std::sqrt(e_.near_.bounds().speed2);
    const parallel::SparseGroups& g = gw.groups;
    const int tasks = th.pool.size();
    gw.tallies.resize(static_cast<size_t>(tasks));
    gw.next.store(0, std::memory_order_relaxed);
    // One run of the pool: task 0 forms the groups while the others wait
    // for them, so that a worker asleep since the kick's last pass wakes
    // during the formation rather than after it.
    std::atomic<int> formed{0};  // 1: go, -1: refused
    Clock::time_point t1;
    th.pool.run([&](int task) {
        GroupTally& tally = gw.tallies[static_cast<size_t>(task)];
        tally.clear();
        if (task == 0) {
            gw.groups = gw.grouper.form(d, e_.next_kick_ - e_.now_, gw.seeds, near, fastest);
            const double s2 = g.fastest * g.fastest * (1.0 + 1e-6);
            // Not covered, too large, or a collision could make a disk too
            // fast for the list (the serial loop would then leave it).
            const bool go = near.coverage > 0.0 && g.covered && g.groups() > 0 && g.largest() <= kMaxGroup &&
                            !e_.near_.too_fast(s2);
            t1 = Clock::now();
            if (go) {
                if (gw.group_of.size() != static_cast<size_t>(n)) gw.group_of.assign(static_cast<size_t>(n), -1);
                save_grouped();
            }
            formed.store(go ? 1 : -1, std::memory_order_release);
            if (!go) return;
        } else {
            int state;
            for (int spins = 0; (state = formed.load(std::memory_order_acquire)) == 0; ++spins)
                if (spins > 64) std::this_thread::yield();
            if (state < 0) return;
        }
        for (;;) {
            const int32_t k = gw.next.fetch_add(1, std::memory_order_relaxed);
            if (k >= g.groups()) break;
            run_group(k, tally);
        }
    });
    th.times.group_form += std::chrono::duration<double>(t1 - t0).count();
    if (formed.load(std::memory_order_relaxed) < 0) {
        ++th.times.windows_refused;
        th.times.group_events += since(t1);
        return false;
    }
    t0 = t1;
    th.times.group_events += since(t0);
    t0 = Clock::now();
    const bool merged = merge_groups();
    if (merged) {
        ++th.times.windows_grouped;
        e_.calendar_.clear();
    } else {
        restore_grouped();
        ++th.times.windows_undone;
    }
    for (const int32_t k : g.members) gw.group_of[static_cast<size_t>(k)] = -1;
    th.times.group_merge += since(t0);
    return merged;
}

// The grouped disks' records as the kick left them, and their groups.
void GroupedWindow::save_grouped() {
    GroupWindow& gw = e_.threads_->groups;
    const parallel::SparseGroups& g = gw.groups;
    gw.motion.clear();
    gw.pending.clear();
    gw.separated.clear();
    gw.approaching.clear();
    gw.last_collision.clear();
    for (int32_t k = 0; k < g.groups(); ++k) {
        for (int32_t p = g.start[static_cast<size_t>(k)]; p < g.start[static_cast<size_t>(k) + 1]; ++p) {
            const int32_t i = g.members[static_cast<size_t>(p)];
            gw.group_of[static_cast<size_t>(i)] = k;
            gw.motion.push_back(e_.motion_[i]);
            gw.pending.push_back(e_.pending_[i]);
            gw.separated.push_back(e_.separated_from_[i]);
            if (!e_.approaching_partner_.empty()) gw.approaching.push_back(e_.approaching_partner_[i]);
            if (!e_.last_collision_.empty()) gw.last_collision.push_back(e_.last_collision_[i]);
        }
    }
}

void GroupedWindow::restore_grouped() {
    GroupWindow& gw = e_.threads_->groups;
    const std::vector<int32_t>& members = gw.groups.members;
    for (size_t p = 0; p < members.size(); ++p) {
        const int32_t i = members[p];
        e_.motion_[i] = gw.motion[p];
        e_.pending_[i] = gw.pending[p];
        e_.separated_from_[i] = gw.separated[p];
        if (!e_.approaching_partner_.empty()) e_.approaching_partner_[i] = gw.approaching[p];
        if (!e_.last_collision_.empty()) e_.last_collision_[i] = gw.last_collision[p];
    }
}

// Group k's events until the next kick, in the calendar's order restricted
// to it: the earliest pending event of its members, at equal times the
// lower slot (members are in slot order, so the first of equal times).
void GroupedWindow::run_group(int32_t k, GroupTally& tally) {
    const parallel::SparseGroups& g = e_.threads_->groups.groups;
    const int32_t* first = g.members.data() + g.start[static_cast<size_t>(k)];
    const int32_t* last = g.members.data() + g.start[static_cast<size_t>(k) + 1];
    for (;;) {
        double best = e_.next_kick_;
        int32_t i = -1;
        for (const int32_t* p = first; p != last; ++p) {
            const double te = e_.pending_[*p].time();
            if (te < best) {
                best = te;
                i = *p;
            }
        }
        if (i < 0) return;
        if (e_.pending_[i].is_crossing()) {  // listed in a periodic box: none
            tally.anomaly = true;
            return;
        }
        group_collision(i, best, k, tally);
        if (tally.anomaly) return;
    }
}

// process_collision's path for this engine's windows by groups (equal disks,
// periodic box, no observer records, no angle from the shared stream): the
// same arithmetic, its shared sums into the tally.
void GroupedWindow::group_collision(int32_t i, double t, int32_t k, GroupTally& tally) {
    const int32_t j = e_.pending_[i].partner;
    // Predictions never pair disks of different groups (group_predict, and
    // the kick's meetings are the seeds): a partner outside is a bug.
    if (e_.threads_->groups.group_of[static_cast<size_t>(j)] != k) {
        tally.anomaly = true;
        return;
    }
    if (e_.pending_[j].counter != e_.pending_[i].partner_counter) {
        ++tally.stale;
        tally.events.push_back(GroupEvent{t, i, false, 0.0});
        group_predict(i, t, k, tally);
        return;
    }
    Motion& a = e_.motion_[i];
    Motion& b = e_.motion_[j];
    const double dt = t - e_.epoch_;
    const Vec ri = a.r + a.v * dt;
    const Vec rj = b.r + b.v * dt;
    const Vec dr = e_.min_image(rj - ri);
    const Vec n = dr * (1.0 / std::sqrt(norm2(dr)));
    tally.events.push_back(GroupEvent{t, i, false, 0.0});
    if (!(dot(n, a.v - b.v) > 0.0)) {  // resting_contact
        e_.separated_from_[i] = j;
        e_.separated_from_[j] = i;
        if (!e_.approaching_partner_.empty()) {
            if (e_.approaching_partner_[i] == j) e_.approaching_partner_[i] = -1;
            if (e_.approaching_partner_[j] == i) e_.approaching_partner_[j] = -1;
        }
        ++tally.roundoff;
        group_predict(i, t, k, tally);
        group_predict(j, t, k, tally);
        return;
    }
    const bool tracks = !e_.approaching_partner_.empty();
    const bool repeat = tracks && e_.approaching_partner_[i] == j && e_.approaching_partner_[j] == i;
    const double R = e_.restitution_now(i, j, t);
    // The angle keyed by the collision (rng/keyed_stream.hpp), never the
    // shared stream (scene() refuses it).
    const CollisionRule::Outcome out =
        e_.rule_.rotation_max > 0.0 ? e_.collide_keyed(i, j, t, n, R) : e_.rule_.reflect(a.v, b.v, n, R);
    if (tracks) {
        e_.approaching_partner_[i] = out.separating ? -1 : j;
        e_.approaching_partner_[j] = out.separating ? -1 : i;
        if (!out.separating) {
            tally.approaching.push_back(i);
            tally.approaching.push_back(j);
        }
        if (repeat) ++tally.repeats;
    }
    a.r = ri - a.v * dt;
    b.r = rj - b.v * dt;
    e_.separated_from_[i] = out.separating ? j : -1;
    e_.separated_from_[j] = out.separating ? i : -1;
    const double fastest2 = std::max(norm2(a.v), norm2(b.v));
    tally.speed2 = std::max(tally.speed2, fastest2);
    ++e_.pending_[i].counter;
    ++e_.pending_[j].counter;
    GroupEvent& e = tally.events.back();
    e.collided = true;
    e.energy = out.energy_dissipated;
    if (e_.near_.too_fast(fastest2)) {  // the formation's speed bound excludes it
        tally.anomaly = true;
        return;
    }
    group_predict(i, t, k, tally);
    group_predict(j, t, k, tally);
}

// predict_listed for a disk of group k: its listed partners of the group
// and the lone disks (which no task writes). A partner in another group
// cannot meet it within the window (that is what makes the groups), so
// skipping it changes no prediction; reading it would race with its task.
void GroupedWindow::group_predict(int32_t i, double t, int32_t k, GroupTally& tally) {
    const std::vector<int32_t>& group_of = e_.threads_->groups.group_of;
    PendingEvent& ev = e_.pending_[i];
    ev.collision_time = std::numeric_limits<double>::infinity();
    ev.partner = -1;
    const int32_t* first = e_.near_.partners_begin(i);
    const int32_t* last = e_.near_.partners_end(i);
    const Vec ri = e_.motion_[i].r;
    e_.earliest_collision<false>(i, t, ev, [&](auto&& f) {
        for (const int32_t* p = first; p != last; ++p) {
            const int32_t o = group_of[static_cast<size_t>(*p)];
            if (o == k || o < 0) f(*p, e_.near_.nearest_shift(e_.motion_[*p].r - ri));
        }
    });
    tally.touched.push_back(i);
}

// The tasks' tallies applied in the serial order of the events (by time,
// then slot): the collapse watch and the count of events up to the next
// progress check are replayed first; if the serial loop would have stopped
// or acted within the window, false (nothing applied). Else the counters,
// the dissipated energy (a compensated sum: its order is the serial one),
// the repeat bookkeeping and the list's speed, and the clock at the last
// event.
bool GroupedWindow::merge_groups() {
    GroupWindow& gw = e_.threads_->groups;
    gw.merged.clear();
    for (const GroupTally& tally : gw.tallies) {
        if (tally.anomaly) return false;
        gw.merged.insert(gw.merged.end(), tally.events.begin(), tally.events.end());
    }
    std::sort(gw.merged.begin(), gw.merged.end(), [](const GroupEvent& x, const GroupEvent& y) {
        return x.t < y.t || (x.t == y.t && x.slot < y.slot);
    });
    double watch_time = e_.last_collision_time_;
    int64_t watch_count = e_.same_time_collisions_;
    int64_t collisions = e_.counters_.collisions;
    for (const GroupEvent& e : gw.merged) {
        if (e.t != watch_time) {
            watch_time = e.t;
            watch_count = 0;
        } else if (++watch_count >= e_.collapse_limit_) {
            return false;
        }
        if (e.collided) ++collisions;
        if (collisions + e_.counters_.cell_crossings >= e_.next_bookkeeping_) return false;
    }
    e_.last_collision_time_ = watch_time;
    e_.same_time_collisions_ = watch_count;
    e_.counters_.collisions = collisions;
    for (const GroupEvent& e : gw.merged)
        if (e.energy != 0.0) e_.dissipated_.add(e.energy);
    for (const GroupTally& tally : gw.tallies) {
        e_.counters_.stale_events += tally.stale;
        e_.counters_.roundoff_contacts += tally.roundoff;
        e_.repeat_collisions_ += tally.repeats;
        e_.near_.note_speed2(tally.speed2);
        e_.approaching_set_.insert(e_.approaching_set_.end(), tally.approaching.begin(), tally.approaching.end());
        e_.touched_in_window_.insert(e_.touched_in_window_.end(), tally.touched.begin(), tally.touched.end());
    }
    if (!gw.merged.empty()) e_.now_ = gw.merged.back().t;
    return true;
}

}  // namespace gg
