// SPDX-License-Identifier: GPL-3.0-or-later
// The event loop and what it calls for each event: a collision, a cell
// crossing (the kick is engine_kick.cpp), and the predictions they make.
#include "engine/engine.hpp"
#include "engine/group_window.hpp"
#include "engine/sheared_block.hpp"
#include "engine/single_predictions.hpp"

#include <algorithm>
#include <cmath>

#include "collision/contact_time.hpp"
#include "common/inline.hpp"
#include "common/prefetch.hpp"

namespace gg {

Vec Engine::min_image(Vec d) const {
    const double L = params_.box_length;
    for (int k = 0; k < kDim; ++k) d[k] -= L * std::nearbyint(d[k] / L);
    return d;
}

// ---- the event loop ----

// Decided once per run: the watches of the progress check, and what a
// collision does beyond the rule (observers cannot be added during a run,
// and the scene's tracking changes only between runs).
RunResult Engine::start_run(int64_t collision_target, int64_t event_target) {
    // A count that kicks will not bring closer is watched (kQuietSpan): no
    // drive, or kicks that change no relative velocity and do not count.
    constexpr int64_t kNone = std::numeric_limits<int64_t>::max();
    const Drive& drive = params_.drive;
    const bool kicks_help = drive.kind != DriveKind::None && (drive.amplitude > 0.0 || event_target != kNone);
    const bool counted = collision_target != kNone || event_target != kNone;
    quiet_watch_ = counted && !kicks_help;
    next_progress_check_ = counters_.collisions + counters_.cell_crossings + kQuietCheck;
    next_bookkeeping_ = std::min(next_renumber_, next_progress_check_);
    quiet_collisions_ = counters_.collisions;
    quiet_since_ = now_;
    progress_time_ = now_;
    progress_crossings_ = counters_.cell_crossings;
    collision_extras_ = (approaching_partner_.empty() ? 0u : kTrackRepeats) |
                        (sink_ && sink_->wants_collision_details() ? kBuildDetails : 0u) | (collision_extras_ & kGuard);
    return non_finite_ ? RunResult::NotFinite : RunResult::Done;
}

// A run that ends early: observers get what they have buffered.
RunResult Engine::finish(RunResult r) {
    if (threads_) end_timed_period();
    if (sink_) sink_->flush();
    return r;
}

RunResult Engine::run(double t_end, int64_t collision_target, int64_t event_target) {
    if (start_run(collision_target, event_target) != RunResult::Done) return RunResult::NotFinite;
    if (physics_ == Physics::Plain && !shear_.on) return run_loop<PlainPhysics>(t_end, collision_target, event_target);
    if (params_.model.law == RestitutionLaw::Callback && !restitution_hook_) {
        law_failure_ = "the restitution law is GG_RESTITUTION_HOST but no restitution callback is set "
                       "(gg_sim_set_restitution_callback)";
        return RunResult::NoLaw;
    }
    if (shear_.on) {
        if (physics_ == Physics::Plain) return run_loop<Sheared<PlainPhysics>>(t_end, collision_target, event_target);
        if (physics_ == Physics::General)
            return run_loop<Sheared<GeneralPhysics>>(t_end, collision_target, event_target);
        return run_loop<Sheared<SizedPhysics>>(t_end, collision_target, event_target);
    }
    if (physics_ == Physics::General) return run_loop<GeneralPhysics>(t_end, collision_target, event_target);
    return run_loop<SizedPhysics>(t_end, collision_target, event_target);
}

// The event loop of one Physics (engine.hpp): P::kSized, contact distances
// per pair; P::kGeneral, the general collision rule.
template <class P>
RunResult Engine::run_loop(double t_end, int64_t collision_target, int64_t event_target) {
    Control control = Control::Continue;
    for (;;) {
        if (counters_.collisions >= collision_target) break;
        if (counters_.collisions + counters_.kicks >= event_target) break;
        if (stop_requested_.load(std::memory_order_relaxed) && stop_requested_.exchange(false)) {
            control = Control::Stop;
            break;
        }
        const EventCalendar::Upcoming next = calendar_.upcoming();
        const double t_internal = next.time;
        double t_next = std::min(t_internal, next_kick_);
        // Sheared: the sliding images' offset passing a cell (engine_shear.cpp).
        if constexpr (P::kShear) t_next = std::min(t_next, shear_.next_shift);
        // No collision and no kick will ever come: a count cannot be met.
        if (!std::isfinite(t_next) && !std::isfinite(t_end)) return finish(RunResult::NoEvents);
        if (sink_) {
            const double t_sample = sink_->next_sample_time();
            if (t_sample < t_next && t_sample <= t_end) {
                now_ = std::max(now_, t_sample);
                control = sink_->on_sample(t_sample);
                if (control != Control::Continue) break;
                continue;
            }
        }
        if (t_next > t_end) {
            if (std::isfinite(t_end)) now_ = std::max(now_, t_end);
            break;
        }
        RunResult r = RunResult::Done;
        if (P::kShear && shear_.next_shift <= t_internal && shear_.next_shift < next_kick_) {
            now_ = shear_.next_shift;
            process_shift<P::kSized>();
            r = after_event(control);
        } else if (t_internal < next_kick_) {
            const int32_t i = next.disk;
            prefetch_disk(next.after);
            now_ = t_internal;
            if (pending_[i].is_crossing()) {
                process_crossing<P::kSized, P::kShear>(i, t_internal);
            } else {
                // A collision the host's law refuses does not happen: the
                // collapse watch is left as it was before it.
                const double watch_time = last_collision_time_;
                const int64_t watch_count = same_time_collisions_;
                if (collapsing(t_internal)) {
                    // Disks too fast for the clock's resolution can have
                    // moved past cells between same-time events: file every
                    // disk where it is, so the state stays one to go on from.
                    refile_all();
                    return finish(RunResult::Collapse);
                }
                const RunResult c = process_collision<P>(i, t_internal, control);
                if (c != RunResult::Done) {
                    last_collision_time_ = watch_time;
                    same_time_collisions_ = watch_count;
                    return finish(c);
                }
            }
            r = after_event(control);
        } else {
            r = process_kick(control);
            if (r == RunResult::NotFinite) non_finite_ = true;
            if (r == RunResult::Done) r = after_kick(control);
            // With threads, the window's events by independent groups
            // (engine_groups.cpp), where this loop would run it whole.
            if (filing_deferred_) GroupedWindow(*this).after_listed_kick(t_end, collision_target, event_target, r, control);
        }
        if (r != RunResult::Done) return finish(r);
        if (control != Control::Continue) break;
    }
    if (threads_) end_timed_period();
    if (sink_) {
        const Control flushed = sink_->flush();
        if (control == Control::Continue) control = flushed;
    }
    if (control == Control::Stop) return RunResult::Stopped;
    if (control == Control::Fail) return RunResult::CallbackFailed;
    return RunResult::Done;
}

// After a collision or crossing: the event-count bookkeeping, when due. A
// result other than Done ends the run, unless an observer already asked to.
RunResult Engine::after_event(Control control) {
    if (counters_.collisions + counters_.cell_crossings < next_bookkeeping_) return RunResult::Done;
    const RunResult r = bookkeeping();
    return control == Control::Continue ? r : RunResult::Done;
}

// After a kick: with kicks of dV = 0 and a collision count, the kicks
// themselves are what repeats for ever when nothing moves.
RunResult Engine::after_kick(Control control) {
    if (!quiet_watch_ || control != Control::Continue) return RunResult::Done;
    const RunResult r = check_progress();
    return r == RunResult::NoEvents || r == RunResult::NotFinite ? r : RunResult::Done;
}

// ---- events ----

// Starts loading the records the event of disk k reads first, so that they
// arrive while the current event is processed. At large N the events hop at
// random through memory and each one otherwise begins with cache misses in
// a row. A collision prefetches its own partner's records in
// process_collision.
void Engine::prefetch_disk(int32_t k) const {
    if (k < 0) return;
    prefetch(&motion_[k]);
    prefetch(&pending_[k]);
    prefetch(&grid_.coord(k));
}

// Moves disk i into the next cell. Its collision candidate stays valid (no
// velocity changed) and was the earliest over the old block; only the layer
// of cells the disk now borders can offer an earlier one.
template <bool Sized, bool Shear>
void Engine::process_crossing(int32_t i, double t) {
    Pending& ev = pending_[i];
    const int axis = ev.axis;
    const int32_t step = ev.step;
    // A disk far faster than the rest (a free scene started so) can travel
    // many boxes between two epochs; its record r_i(e) then lies as far
    // away, and positions would lose as many bits. Past kEpochSpan boxes
    // along this axis the epoch moves now: the speed of the other disks
    // never triggers it, and in a gas of one temperature the scheduled moves
    // (renumber()) always come first.
    if (std::abs(motion_[i].v[axis]) * (t - epoch_) > kEpochSpan * params_.box_length) move_epoch();
    CellGrid::Coord c = grid_.coord(i);
    const int32_t m = grid_.cells_per_side();
    c[axis] += step;
    // Past the last cell of an axis: a periodic wrap, or on a walled axis
    // the disk's contact with the wall (earliest_crossing_bounded; listed,
    // listed_wall files the disk in the wall's cell for it), or across the
    // sliding boundary of a sheared box.
    if constexpr (Shear) {
        if (axis == 1 && (c[1] >= m || c[1] < 0)) return process_shear_crossing<Sized>(i, t, step);
    }
    if (c[axis] >= m) {
        if (walls_.bounded && params_.boundary.walled(axis)) return process_wall(i, t, axis, step);
        c[axis] = 0;
        motion_[i].r[axis] -= params_.box_length;
    } else if (c[axis] < 0) {
        if (walls_.bounded && params_.boundary.walled(axis)) return process_wall(i, t, axis, step);
        c[axis] = m - 1;
        motion_[i].r[axis] += params_.box_length;
    }
    grid_.move(i, c);
    ++counters_.cell_crossings;
    earliest_crossing(i, t, ev);
    if constexpr (Shear) {
        // Next to the sliding boundary the new layer is not a layer of the
        // sheared block: the whole block is searched (the candidate kept).
        if (near_shear_boundary(c)) {
            earliest_collision<Sized>(i, t, ev, [&](auto&& f) { for_each_sheared_neighbour(c, t, f); });
            file(i);
            return;
        }
    }
    earliest_collision<Sized>(i, t, ev, [&](auto&& f) { grid_.for_each_in_layer(c, axis, step, f); });
    file(i);
}

// Predicted as approaching (b < 0 by round-off) but not approaching by the
// collision's own measure: a resting contact. No velocity changes, no
// collision is counted; the pair is marked separating so that it is not
// predicted again until either disk changes.
template <bool Sized, bool Shear>
void Engine::resting_contact(int32_t i, int32_t j, double t) {
    separated_from_[i] = j;
    separated_from_[j] = i;
    if (!approaching_partner_.empty()) {  // the pair rests now: its next collision is no repeat
        if (approaching_partner_[i] == j) approaching_partner_[i] = -1;
        if (approaching_partner_[j] == i) approaching_partner_[j] = -1;
    }
    ++counters_.roundoff_contacts;
    predict_any<Sized, Shear>(i, t);
    predict_any<Sized, Shear>(j, t);
}

// After a collision of i and j: the partner each left approaching (none if
// the pair separates), and the count of immediate repeats.
inline void Engine::note_repeat(int32_t i, int32_t j, bool separating, bool repeat) {
    approaching_partner_[i] = separating ? -1 : j;
    approaching_partner_[j] = separating ? -1 : i;
    if (!separating && params_.drive.kind != DriveKind::None) {
        approaching_set_.push_back(i);
        approaching_set_.push_back(j);
    }
    if (repeat) ++repeat_collisions_;
}

template <class P>
GG_ALWAYS_INLINE RunResult Engine::process_collision(int32_t i, double t, Control& control) {
    const int32_t j = pending_[i].partner;
    if (pending_[j].counter != pending_[i].partner_counter) {
        ++counters_.stale_events;
        predict_any<P::kSized, P::kShear>(i, t);
        return RunResult::Done;
    }
    // The partner's prediction comes after i's: start loading what it will
    // touch (its cell and its calendar entry; its pending event has just
    // been read) now.
    prefetch(&grid_.coord(j));
    calendar_.prefetch(j);
    Motion& a = motion_[i];
    Motion& b = motion_[j];
    const double dt = t - epoch_;
    const Vec ri = a.r + a.v * dt;
    const Vec rj = b.r + b.v * dt;
    // Sheared: j's image may be one sliding at image_vx (engine_shear.cpp),
    // whose velocity the rule sees.
    double image_vx = 0.0;
    const Vec dr = P::kShear ? shear_image(rj - ri, t, image_vx) : min_image(rj - ri);
    const Vec n = dr * (1.0 / std::sqrt(norm2(dr)));
    if (!(P::kShear ? dot(n, a.v - b.v) - n[0] * image_vx > 0.0 : dot(n, a.v - b.v) > 0.0)) {
        resting_contact<P::kSized, P::kShear>(i, j, t);
        return RunResult::Done;
    }
    double R = 0.0;
    // Repeat tracking and detailed records, when the run needs either
    // (collision_extras_, one test per collision otherwise). An immediate
    // repeat: the last collision of both disks was this pair's, and it left
    // them approaching (docs/model.md). The detailed record needs the
    // velocities before the collision.
    const uint32_t extras = collision_extras_;
    bool repeat = false;
    Vec before[2];
    if (extras) {
        if (extras & kTrackRepeats) repeat = approaching_partner_[i] == j && approaching_partner_[j] == i;
        if (extras & kBuildDetails) {
            before[0] = a.v;
            before[1] = b.v;
        }
        // Near the speed limit: what the collision changes, to undo it
        // (engine/speed_guard.cpp).
        if (extras & kGuard) save_undo(i, j);
    }
    if constexpr (!P::kGeneral) R = restitution_now(i, j, t);
    CollisionRule::Outcome out;
    // General scenes: the rule's part of the detailed record (restitutions,
    // spins, species), filled whether or not a record is built.
    GeneralCollision general;
    [[maybe_unused]] const double vjx = b.v[0];
    [[maybe_unused]] const Vec vi_before = a.v;
    if constexpr (P::kShear) b.v[0] += image_vx;
    if constexpr (P::kGeneral) {
        if (!collide_general(i, j, t, n, out, general)) {
            if constexpr (P::kShear) b.v[0] = vjx;
            return RunResult::LawFailed;
        }
        R = general.restitution;
    } else if (rule_.rotation_max > 0.0) {
        out = keyed_rotation_ ? collide_keyed(i, j, t, n, R) : rule_.apply(a.v, b.v, n, rng_.rotation, R);
    } else {
        out = rule_.reflect(a.v, b.v, n, R);
    }
    if constexpr (P::kShear) b.v[0] -= image_vx;
    if (extras) {
        if ((extras & kGuard) && !pair_within_limit(i, j, t)) return RunResult::SpeedLimit;
        if (extras & kTrackRepeats) note_repeat(i, j, out.separating, repeat);
    }
    if constexpr (P::kShear) shear_collision(i, j, dr, vi_before, image_vx, vjx);
    // The new velocities' positions at the epoch, so that both disks are at
    // ri, rj at time t.
    a.r = ri - a.v * dt;
    b.r = rj - b.v * dt;
    separated_from_[i] = out.separating ? j : -1;
    separated_from_[j] = out.separating ? i : -1;
    double fastest2 = 0.0;
    if (near_.enabled()) {
        if constexpr (P::kShear)  // relative to the flow (engine_shear_listed.cpp)
            fastest2 = flow_speed2(a.v, ri, b.v, rj);
        else
            fastest2 = std::max(norm2(a.v), norm2(b.v));
        near_.note_speed2(fastest2);
    }
    ++pending_[i].counter;
    ++pending_[j].counter;
    ++counters_.collisions;
    if (out.energy_dissipated != 0.0) dissipated_.add(out.energy_dissipated);  // none when elastic
    if (near_.in_use() && near_.too_fast(fastest2)) {
        leave_list(t);
    } else {
        predict_any<P::kSized, P::kShear>(i, t);
        predict_any<P::kSized, P::kShear>(j, t);
    }
    if (sink_ && sink_->wants_collisions()) {
        CollisionDetail detail{};
        if (extras & kBuildDetails) detail = detail_now<P>(before, i, j, n, out, R, repeat, general, dt, image_vx);
        control = report_collision(i, j, t, ri + 0.5 * dr, out, extras & kBuildDetails ? &detail : nullptr);
    }
    return RunResult::Done;
}

// detail_of for the collision of i and j just made, at dt after the
// epoch: under gravity the records hold the present velocities (the
// engine keeps the epoch's, engine_walls.cpp); sheared, j's are those of
// the image i met, moving image_vx faster along x (docs/shear.md).
template <class P>
GG_ALWAYS_INLINE CollisionDetail Engine::detail_now(const Vec (&before)[2], int32_t i, int32_t j, const Vec& n,
                                                    const CollisionRule::Outcome& out, double R, bool repeat,
                                                    const GeneralCollision& general, double dt,
                                                    [[maybe_unused]] double image_vx) const {
    CollisionDetail detail;
    if constexpr (P::kShear) {
        Vec seen_before[2] = {before[0], before[1]};
        seen_before[1][0] += image_vx;
        Vec seen = motion_[j].v;
        seen[0] += image_vx;
        detail = detail_of<P>(seen_before, motion_[i].v, seen, n, out, R, repeat, general);
    } else {
        detail = detail_of<P>(before, motion_[i].v, motion_[j].v, n, out, R, repeat, general);
    }
    if (walls_.gravity) {
        const Vec drift = dt * params_.boundary.gravity;
        for (Vec* w : {&detail.vi_before, &detail.vj_before, &detail.vi_after, &detail.vj_after}) *w += drift;
    }
    return detail;
}

// The detailed record of a collision: velocities before and after, the
// normal, the rule's choices (and, general scenes, species and spins).
template <class P>
GG_ALWAYS_INLINE CollisionDetail Engine::detail_of(const Vec (&before)[2], const Vec& vi, const Vec& vj, const Vec& n,
                                                   const CollisionRule::Outcome& out, double R, bool repeat,
                                                   const GeneralCollision& general) const {
    if constexpr (P::kGeneral) {
        return CollisionDetail{before[0],          before[1],         vi,
                               vj,                 n,                 out.angle,
                               R,                  repeat,            !out.separating,
                               general.tc_elastic, out.redrawn,       general.species_i,
                               general.species_j,  general.wi_before, general.wj_before,
                               general.wi_after,   general.wj_after,  general.tangential_restitution,
                               general.contact_tangential_speed};
    } else {
        (void)general;
        CollisionDetail d{before[0], before[1], vi, vj, n, out.angle, R, repeat, !out.separating,
                          R != rule_.restitution, out.redrawn};
        d.contact_tangential_speed = d.tangential_speed();  // smooth disks: the contact points' is the centres'
        return d;
    }
}

// The record of a collision of i and j at time t, midpoint `mid`, for the
// observers (with its detail, if detailed observers are registered).
Control Engine::report_collision(int32_t i, int32_t j, double t, const Vec& mid, const CollisionRule::Outcome& out,
                                 const CollisionDetail* detail) {
    const double L = params_.box_length;
    const double dt = t - epoch_;
    const Vec at = walls_.gravity ? mid + (0.5 * dt * dt) * params_.boundary.gravity : mid;
    const CollisionRecord rec{t,
                              id_of_[i],
                              id_of_[j],
                              wrap_coordinate(at[0], L),
                              wrap_coordinate(at[1], L),
                              out.normal_speed,
                              out.energy_dissipated,
                              detail};
    return sink_->on_collision(rec);
}

// ---- predictions ----

void Engine::predict_one(int32_t i, double t) {
    if (shear_.on)
        physics_ == Physics::Sized ? predict_sheared<true>(i, t) : predict_sheared<false>(i, t);
    else if (physics_ == Physics::Sized)
        predict<true>(i, t);
    else
        predict<false>(i, t);
}

// Sets ev's crossing to the time disk i leaves its cell (+inf at or past
// the horizon). Computed from the cell index (not the position) so that
// round-off cannot make a disk bounce between two cells.
void Engine::earliest_crossing(int32_t i, double t, Pending& ev) const {
    // Written with selects: the signs of the velocity and which wall comes
    // first are coin flips, which branches would mispredict half the time.
    // A zero velocity component never crosses; the result is the one the
    // first-wins loop over the axes would give, ties to axis 0.
    if (walls_.bounded) return earliest_crossing_bounded(i, t, ev);
    constexpr double inf = std::numeric_limits<double>::infinity();
    const CellGrid::Coord& c = grid_.coord(i);
    const double cs = grid_.cell_size();
    const Motion& d = motion_[i];
    double tc[kDim];
    for (int k = 0; k < kDim; ++k) {
        const double wall = (c[k] + (d.v[k] > 0.0 ? 1 : 0)) * cs;
        const double x = epoch_ + (wall - d.r[k]) / d.v[k];
        tc[k] = d.v[k] == 0.0 ? inf : (x < t ? t : x);
    }
    static_assert(kDim == 2, "written for 2D");
    const bool any0 = tc[0] < next_kick_;
    const bool take1 = tc[1] < (any0 ? tc[0] : next_kick_);
    const bool any = any0 | take1;
    const int axis = take1 ? 1 : 0;
    ev.crossing_time = any ? tc[axis] : inf;
    if (any) {
        ev.axis = static_cast<int8_t>(axis);
        ev.step = d.v[axis] > 0.0 ? 1 : -1;
    }
}

// Files disk i's pending event, or removes i from the calendar if it has none
// before the horizon.
void Engine::file(int32_t i) {
    const double te = pending_[i].time();
    if (te < next_kick_)
        calendar_.set(i, te);
    else
        calendar_.erase(i);
}

}  // namespace gg
