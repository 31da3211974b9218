// SPDX-License-Identifier: GPL-3.0-or-later
// The kick, and what the engine predicts from in the window it opens: the
// near list (engine/near_list.hpp) while one holds for the window, else
// the cell grid.
#include <cmath>

#include "common/inline.hpp"
#include "engine/engine.hpp"
#include "engine/group_window.hpp"
#include "engine/kick_pass.hpp"
#include "parallel/thread_pool.hpp"

namespace gg {

// Moves every disk to now_ (the epoch follows) and adds its increment:
// disk slot k draws from lane k mod kKickLanes, so that the lanes'
// generators run side by side (engine/kick_pass.hpp). Returns the energy
// gained over the mass (the sum of v . xi + xi^2 / 2); `vsum` gets the sum
// of the new velocities and `fastest2` the largest squared new speed. The
// gains of one kick are summed plainly, per axis, in two partial sums
// (their round-off is some N eps of one gain, far below the energy
// balance's tolerance); the kicks' sum is compensated (injected_).
double Engine::kick_all(Vec& vsum, double& fastest2) {
    static_assert(kDim == 2, "written for 2D");
    const double dt = now_ - epoch_;
    Xoshiro256pp* const gens[kKickLanes] = {&rng_.kicks, &rng_.kick_lanes[0], &rng_.kick_lanes[1],
                                            &rng_.kick_lanes[2]};
    static_assert(kKickLanes == 4, "the lanes listed above");
    double* const disks = motion_.data()->r.c.data();
    const Drive& drive = params_.drive;
    KickSums sums;
    if (split_uniform_kick()) return kick_split(vsum, fastest2, false);
    if (drive.distribution == KickDistribution::Uniform) {
        XoshiroLanes lanes(gens);
        kick_pass_uniform(disks, params_.n, dt, drive.amplitude, lanes, sums);
        lanes.store(gens);
    } else {
        kick_pass_each(disks, params_.n, dt, [&](int l) { return drive.gaussian_increment(*gens[l]); }, sums);
    }
    epoch_ = now_;
    vsum[0] = sums.vsum[0];
    vsum[1] = sums.vsum[1];
    fastest2 = sums.fastest2;
    return sums.gain[0] + sums.gain[1];
}

// The kick's velocities, at next_kick_ (now_ follows): every disk's
// increment and, if so set, the centre of mass's velocity removed. Returns
// the energy injected; `speed` gets a bound on every speed after the kick.
GG_ALWAYS_INLINE double Engine::apply_kick(double& speed) {
    now_ = next_kick_;
    // The paper's kicks test one flag: neither gravity nor a flow.
    if (kick_extras_) {
        if (walls_.gravity) move_epoch_with_gravity();  // the kick passes take present velocities
        if (flow_kick_) return apply_kick_in_flow(speed);  // engine_thermostat.cpp
    }
    const double m = params_.mass;
    // Disks of one kind (the paper's gas, and rough disks or a law alone)
    // take the paper's kick pass; vsum is the sum of the velocities, else
    // of the momenta.
    const bool plain = kinds_.count() == 1 && params_.mixture.empty();
    const bool remove = params_.com == ComPolicy::Subtract;
    // A split uniform kick removes the plain mean in its own run of the pool.
    const bool removed = plain && remove && split_uniform_kick();
    Vec vsum;
    double fastest2 = 0.0;
    double injected = plain ? m * (removed ? kick_split(vsum, fastest2, true) : kick_all(vsum, fastest2))
                            : kick_all_general(vsum, fastest2);
    speed = std::sqrt(fastest2);
    if (remove) {
        const double total = plain ? 0.0 : total_mass();
        const Vec mean = plain ? plain_mean(vsum) : vsum * (1.0 / total);
        injected -= plain ? 0.5 * m * params_.n * norm2(mean) : 0.5 * total * norm2(mean);
        // The epoch is now_: the disks stay where they are.
        if (!removed) {
            if (threads_ && split_kick())
                subtract_mean(mean);  // over the pool
            else
                for (Motion& d : motion_) d.v -= mean;
        }
        speed += std::sqrt(norm2(mean));
    }
    return injected;
}

RunResult Engine::process_kick(Control& control) {
    // Near the speed limit only (engine/speed_guard.cpp): the state before
    // the kick is kept, and restored if the kick took a disk past its limit.
    // (The thermostat's and a sheared box's kicks are always checked.)
    const bool checked = kick_may_pass_limit();
    if (checked) save_before_kick();
    if (threads_) begin_kick_passes();
    double speed = 0.0;
    const double injected = apply_kick(speed);
    if (checked && !kick_within_limit()) return RunResult::SpeedLimit;
    injected_.add(injected);
    after_kick_energy(injected);
    ++counters_.kicks;
    for (const int32_t k : approaching_set_) approaching_partner_[static_cast<size_t>(k)] = -1;
    approaching_set_.clear();
    next_kick_ = params_.drive.next_kick_time(counters_.kicks, now_, rng_.kick_times);
    const double span = next_kick_ - now_;
    // Sheared, the list bounds speeds relative to the flow (engine_shear_listed.cpp).
    if (shear_.on && near_.enabled()) speed = flow_speed_bound(span);
    if (near_.enabled()) near_.start_window(now_, speed);
    if (threads_)
        plan_window_timed(speed, span);
    else
        plan_window(speed, span);
    if (near_.in_use()) {
        near_.set_window(span);
        defer_filing_ = threads_ && GroupedWindow::scene(*this);
        predict_window_listed();
        defer_filing_ = false;
    } else {
        predict_all();
    }
    if (sink_ && sink_->wants_kicks())
        control = sink_->on_kick(KickRecord{now_, counters_.kicks, injected});
    // The speed limit keeps every energy finite; this is the guard of last
    // resort against running on a non-finite state.
    return std::isfinite(injected) ? RunResult::Done : RunResult::NotFinite;
}

// Listed for the coming window while the list covers it for disks up to
// twice as fast as any is now: the one-in-a-window collision that makes a
// disk faster than that leaves the list (process_collision). Else a new
// list, with a skin for the disks' speed, or the grid; every disk is at
// now_. The storage order is restored on the grid's cells, so they are
// made current first.
void Engine::plan_window(double speed, double span) {
    if (near_.holds(2.0 * speed, span)) return;
    const bool renumber_due = renumbering() && counters_.kicks - renumbered_at_kick_ >= kRenumberKicks;
    const double skin = near_.enabled() ? near_.choose_skin(speed * span / params_.diameter, span) : 0.0;
    const bool list = skin > 0.0 && near_.covers(0.0, 2.0 * speed, span, skin);
    if (renumber_due) {
        resync_and_renumber();  // renumber_split.cpp
        renumbered_at_kick_ = counters_.kicks;
    } else if (!list || !near_.in_use()) {
        resync_all();
    } else if (shear_.on) {
        wrap_sheared_strays();  // engine_shear_listed.cpp
    }
    if (list)
        start_list(skin);
    else
        near_.leave();
}

// A new near list of the given skin (every disk synchronised at now_, the
// epoch): its build wraps every position into the box, and resets every
// pending event and separated partner (the listed kick resets only the
// ones a window touched). The engine's cell grid is not touched: listed,
// it is not kept (resync_all refiles it when the engine leaves the list).
void Engine::start_list(double skin) {
    ThreadPool* const pool = threads_ && !shear_.on ? list_pool() : nullptr;
    if (shear_.on)
        near_.build(motion_.data(), skin, nullptr, shear_delta(now_));  // serial
    else
        near_.build(motion_.data(), skin, pool);
    const auto reset = [&](int64_t b, int64_t e) {
        for (size_t k = static_cast<size_t>(b); k < static_cast<size_t>(e); ++k) {
            separated_from_[k] = -1;
            clear_prediction(pending_[k]);
        }
    };
    for_ranges(pool, static_cast<int64_t>(motion_.size()), reset);
    touched_in_window_.clear();
}

// A collision within a listed window made a disk faster than the list
// allows: every disk is synchronised, wrapped and filed in its cell, and
// predicted from the grid for the rest of the window. The next kick builds
// a new list. Separated partners are kept: the pair that just collided
// must not be found at contact again.
void Engine::leave_list(double t) {
    now_ = t;
    resync_all();
    for (int32_t k = 0; k < params_.n; ++k) predict_one(k, t);
}

}  // namespace gg
