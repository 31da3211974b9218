// SPDX-License-Identifier: GPL-3.0-or-later
// The engine's state between events: its construction, new states and
// collision models, the synchronisation of every disk to the present, the
// guards of the event loop (progress, collapse) and the consistency check.
#include <algorithm>
#include <cmath>

#include "engine/engine.hpp"

namespace gg {

namespace {

// Cell size for the scene (the grid never makes cells smaller than one
// diameter, nor more than about eight per disk). Driven: windows between
// kicks are short, cell crossings inside them are rare, so the smallest
// cells give the fewest candidate pairs. Free: crossings compete with
// candidates. Per collision, crossings cost about A / (n sigma s) (mean free
// path over cell side s) and the disks of a block B n s^2, least in total
// at q = n s^2 disks per cell proportional to n^(-1/3), i.e. to phi^(-1/3);
// the prefactor is measured (docs/performance.md, "Memory"). From
// phi = 0.15 up the grid's floor of one diameter decides.
// A vibrating wall reaches 2 A into the box: its end cell must hold every
// disk it can touch (engine_walls.cpp).
double engine_cell_size(const EngineParams& p) {
    const double reach = p.boundary.vibrates() ? 2.0 * p.boundary.amplitude + 0.5 * p.diameter : 0.0;
    if (p.drive.kind != DriveKind::None) return std::max(p.diameter, reach);
    const double density = p.n / (p.box_length * p.box_length);
    const double per_cell = 0.2 * std::cbrt(0.16 / area_fraction(p));
    return std::max(std::sqrt(per_cell / density), reach);
}

// Driven scenes keep a near list, periodic, between fixed flat walls (also
// under gravity: engine_walls.cpp) or sheared (engine_shear_listed.cpp). A
// vibrating wall (contacts searched along its path, speeds it raises)
// predicts from the grid alone.
bool keeps_near_list(const EngineParams& p) {
    return p.tuning.near_list && p.drive.kind != DriveKind::None && !p.boundary.vibrates();
}

}  // namespace

Engine::Engine(const EngineParams& p)
    : params_(p),
      physics_(physics_of(p)),
      rule_(CollisionRule::of(p.model, p.mass)),
      general_rule_{p.model.rotation_max, p.model.policy},
      sigma2_(p.diameter * p.diameter),
      contact_guard2_(p.diameter * p.diameter * (1.0 + 1e-8)),
      grid_(p.box_length, p.diameter, p.n, engine_cell_size(p)),
      calendar_(p.n, p.drive.kind == DriveKind::None || p.tuning.calendar_queue),
      near_(p.n, p.box_length, p.diameter, keeps_near_list(p), p.tuning.near_cap_scale, p.tuning.near_bin_scale),
      motion_(static_cast<size_t>(p.n)),
      pending_(static_cast<size_t>(p.n)),
      separated_from_(static_cast<size_t>(p.n), -1),
      last_collision_(uses_tc_model(p) ? static_cast<size_t>(p.n) : 0, -std::numeric_limits<double>::infinity()),
      approaching_partner_(tracks_repeats(p) ? static_cast<size_t>(p.n) : 0, -1),
      collapse_limit_(std::max<int64_t>(100000, 100 * static_cast<int64_t>(p.n))),
      rng_(p.seed),
      keyed_rotation_(p.keyed_rotation),
      rotation_key_(rotation_key(p.seed)) {
    walls_.bounded = p.boundary.bounded();
    walls_.gravity = p.boundary.has_gravity();
    grid_.set_walls(p.boundary.walled(0), p.boundary.walled(1));
    near_.set_walls(p.boundary.walled(0), p.boundary.walled(1));
    near_.set_shear(p.boundary.shear_rate);
    near_.set_acceleration(std::sqrt(norm2(p.boundary.gravity)));
    next_kick_ = params_.drive.next_kick_time(0, 0.0, rng_.kick_times);
    id_of_.resize(static_cast<size_t>(p.n));
    for (int32_t k = 0; k < p.n; ++k) id_of_[k] = k;
    derive_slots();
    kinds_.build(p.n, p.mixture, p.mass, p.diameter, p.inertia, p.drive.amplitude, p.model, slot_of_,
                 p.boundary.rough_walls());
    init_speed_guard();
    init_shear(0.0, 0);
    flow_kick_ = p.drive.kind == DriveKind::Thermostat || p.boundary.sheared();
    kick_extras_ = flow_kick_ || walls_.gravity;
    // Gravity can add at most the fall across the box to the kinetic
    // energy (g lies along walled axes: config.cpp).
    const double fall = (std::fabs(p.boundary.gravity[0]) + std::fabs(p.boundary.gravity[1])) * p.box_length;
    walls_.gravity_allowance = fall > 0.0 ? fall * (kinds_.count() == 1 ? p.n * kinds_.kind(0).mass : total_mass()) : 0.0;
    note_new_energy(0.0);
}

// Under gravity the stored velocities are the epoch's (engine_walls.cpp):
// every disk's present one is g (t - e) more.
Vec Engine::mean_velocity() const {
    const Vec drift = walls_.gravity ? (now_ - epoch_) * params_.boundary.gravity : Vec{};
    if (kinds_.equal_masses()) {
        Vec s;
        for (const Motion& d : motion_) s += d.v;
        return walls_.gravity ? s * (1.0 / params_.n) + drift : s * (1.0 / params_.n);
    }
    Vec p;
    for (int32_t k = 0; k < params_.n; ++k) p += kinds_.of(k).mass * motion_[static_cast<size_t>(k)].v;
    return walls_.gravity ? p * (1.0 / total_mass()) + drift : p * (1.0 / total_mass());
}

double Engine::kinetic_energy() const {
    CompensatedSum s;
    if (walls_.gravity) {
        for (int32_t k = 0; k < params_.n; ++k) s.add(0.5 * kinds_.of(k).mass * norm2(velocity_at_slot(k)));
        return s.value();
    }
    if (kinds_.count() == 1) {
        for (const Motion& d : motion_) s.add(norm2(d.v));
        return 0.5 * kinds_.kind(0).mass * s.value();
    }
    for (int32_t k = 0; k < params_.n; ++k) s.add(0.5 * kinds_.of(k).mass * norm2(motion_[static_cast<size_t>(k)].v));
    return s.value();
}

void Engine::set_positions(const std::vector<Vec>& r) {
    for (size_t k = 0; k < motion_.size(); ++k) motion_[k].r = r[static_cast<size_t>(id_of_[k])];
    // Under gravity the records' velocities are the old epoch's: made the
    // present ones, where the new epoch is.
    if (walls_.gravity)
        for (Motion& d : motion_) d.v += (now_ - epoch_) * params_.boundary.gravity;
    epoch_ = now_;
    near_.leave();
    grid_.clear();
    for (int32_t i = 0; i < params_.n; ++i) grid_.insert(i, grid_.coord_of(motion_[i].r));
    forget_repeat_partners();
    reset_collapse_watch();
    renumber(false);
    predict_all();
}

void Engine::set_state(const std::vector<Vec>& r, const std::vector<Vec>& v) {
    for (size_t k = 0; k < motion_.size(); ++k) motion_[k].v = v[static_cast<size_t>(id_of_[k])];
    epoch_ = now_;  // every record is replaced: v are the present velocities
    non_finite_ = false;
    injected_.reset();
    shear_.injected.reset();
    dissipated_.reset();
    initial_energy_ = kinetic_energy() + rotational_energy();
    note_new_energy(initial_energy_);
    set_positions(r);
}

void Engine::set_velocities(const std::vector<Vec>& v) {
    resync_all();
    for (size_t k = 0; k < motion_.size(); ++k) motion_[k].v = v[static_cast<size_t>(id_of_[k])];
    non_finite_ = false;
    forget_repeat_partners();
    reset_collapse_watch();
    injected_.reset();
    shear_.injected.reset();
    dissipated_.reset();
    initial_energy_ = kinetic_energy() + rotational_energy();
    note_new_energy(initial_energy_);
    predict_all();
}

void Engine::set_collision_model(const CollisionModel& model) {
    params_.model = model;
    rule_ = CollisionRule::of(model, params_.mass);
    general_rule_ = GeneralRule{model.rotation_max, model.policy};
    physics_ = physics_of(params_);
    kinds_.set_model(model, params_.mixture);
    const size_t n = static_cast<size_t>(params_.n);
    // Previous collision times are unknown for a model that just began to
    // use them: no collision counts as recent.
    if (!uses_tc_model(params_))
        std::vector<double>().swap(last_collision_);
    else if (last_collision_.size() != n)
        last_collision_.assign(n, -std::numeric_limits<double>::infinity());
    if (!tracks_repeats(params_)) {
        std::vector<int32_t>().swap(approaching_partner_);
        approaching_set_.clear();
    } else if (approaching_partner_.size() != n) {
        approaching_partner_.assign(n, -1);
        approaching_set_.clear();
    }
    reset_collapse_watch();
}

// Stores disk i's position at now_, wrapped into the box, and re-files it
// if its cell changed (round-off at a cell wall; only where every disk is
// about to be predicted afresh). Afterwards i's record is valid at now_:
// the caller moves the epoch there once every disk is.
inline void Engine::resync(int32_t i) {
    const double L = params_.box_length;
    Vec r = position_at_slot(i);
    if (walls_.bounded) {
        if (walls_.gravity) motion_[i].v = velocity_at_slot(i);
        if (shear_.on) shear_wrap(i, r);
    }
    for (int d = 0; d < kDim; ++d) r[d] = wrap_coordinate(r[d], L);
    motion_[i].r = r;
    const CellGrid::Coord c = grid_.coord_of(r);
    // Compared per component: one 8-byte load of the two 4-byte components
    // just stored would wait for them (no store forwarding), at every disk.
    const CellGrid::Coord& filed = grid_.coord(i);
    if (c[0] != filed[0] || c[1] != filed[1]) grid_.move(i, c);
}

// Also ends the listed regime: the cells are current afterwards.
void Engine::resync_all() {
    for (int32_t i = 0; i < params_.n; ++i) resync(i);
    epoch_ = now_;
    near_.leave();
}

// Sheared, before a build at a kick (every disk at now_, the epoch): the disks that
// round-off left past an end of y (their crossing due now) moved and filed
// as resync moves them, the sliding images' offset and velocity included;
// the build's own wrap knows no sliding images. The rest are in the box.
void Engine::wrap_sheared_strays() {
    const double L = params_.box_length;
    for (int32_t i = 0; i < params_.n; ++i) {
        const double y = motion_[i].r[1];
        if (y < 0.0 || y >= L) resync(i);
    }
}

// Moves the epoch to now_ without touching cells or pending events (free
// scenes, between events): every position is extrapolated, none wrapped, so
// each disk stays exactly where its cell and its predicted crossing say.
void Engine::move_epoch() {
    if (walls_.gravity) return move_epoch_with_gravity();
    const double dt = now_ - epoch_;
    if (dt == 0.0) return;
    for (Motion& d : motion_) d.r += d.v * dt;
    epoch_ = now_;
}

// After a stalled clock: the crossings at one instant have moved disks
// through cells (and wrapped their records) without moving them; every disk
// is filed where it is and predicted afresh, as after a new state.
void Engine::refile_all() {
    resync_all();
    forget_repeat_partners();
    predict_all();
}

void Engine::forget_repeat_partners() {
    std::fill(approaching_partner_.begin(), approaching_partner_.end(), -1);
    approaching_set_.clear();
}

// A new state or collision model ends a collapse: the count starts afresh.
void Engine::reset_collapse_watch() {
    last_collision_time_ = -1.0;
    same_time_collisions_ = 0;
}

// Every max(kQuietCheck, 8 N) events (kQuietSpan): Stalled when the clock
// has not moved over kQuietCheck crossings; for a watched count,
// NoEvents when no collision can come any more, exactly (every disk moves
// alike) or by the bound; else Done (go on).
RunResult Engine::check_progress() {
    next_progress_check_ = counters_.collisions + counters_.cell_crossings +
                           std::max<int64_t>(kQuietCheck, 8 * static_cast<int64_t>(params_.n));
    if (now_ != progress_time_) {
        progress_time_ = now_;
        progress_crossings_ = counters_.cell_crossings;
    } else if (counters_.cell_crossings - progress_crossings_ >= kQuietCheck) {
        return RunResult::Stalled;
    }
    if (!quiet_watch_) return RunResult::Done;
    if (counters_.collisions != quiet_collisions_) {
        quiet_collisions_ = counters_.collisions;
        quiet_since_ = now_;
        return RunResult::Done;
    }
    const Vec& first = motion_[0].v;
    const bool alike = std::all_of(motion_.begin(), motion_.end(),
                                   [&](const Motion& d) { return d.v[0] == first[0] && d.v[1] == first[1]; });
    if (alike) return RunResult::NoEvents;
    const Vec mean = mean_velocity();
    CompensatedSum s;
    for (int32_t k = 0; k < params_.n; ++k) s.add(norm2(velocity_at_slot(k) - mean));
    const double rms = std::sqrt(s.value() / params_.n);
    if (!std::isfinite(rms)) return RunResult::NotFinite;
    const double L = params_.box_length;
    const bool quiet = (now_ - quiet_since_) * rms >= kQuietSpan * L * L / params_.diameter;
    return quiet ? RunResult::NoEvents : RunResult::Done;
}

// The event-count bookkeeping of the loop: renumbering (free scenes) and the
// progress check, whichever is due.
// Walls (engine_walls.cpp) call it at once for a collapse at a wall and
// for a progress check due by wall events, and for a wall observer's
// GG_STOP or failure.
RunResult Engine::bookkeeping() {
    if (shear_.limit) {  // a crossing of the sheared boundary refused (engine_shear.cpp)
        shear_.limit = false;
        next_bookkeeping_ = std::min(next_renumber_, next_progress_check_);
        return RunResult::SpeedLimit;
    }
    if (walls_.collapse) {
        walls_.collapse = false;
        next_bookkeeping_ = std::min(next_renumber_, next_progress_check_);
        refile_all();
        return RunResult::Collapse;
    }
    const int64_t events = counters_.collisions + counters_.cell_crossings;
    if (events >= next_renumber_) renumber(true);
    RunResult r = RunResult::Done;
    if (events >= next_progress_check_ || walls_.progress_due) {
        walls_.progress_due = false;
        r = check_progress();
        if (r == RunResult::Stalled) refile_all();
    }
    next_bookkeeping_ = std::min(next_renumber_, next_progress_check_);
    // A wall observer's answer wins over the checks', as a collision
    // observer's does in after_event().
    if (walls_.answer != Control::Continue) {
        r = walls_.answer == Control::Stop ? RunResult::Stopped : RunResult::CallbackFailed;
        walls_.answer = Control::Continue;
    }
    return r;
}

Engine::Check Engine::check() const {
    // Invariant: every event due at or before now_ has been processed, so a
    // disk's synchronised position lies in the cell it is filed in (up to
    // round-off), and that cell lies in the box. Listed, the cells are not
    // kept (so not checked), and every pair closer than sigma is listed.
    Check out;
    if (params_.boundary.any_wall() && !wall_check(out)) return out;
    const bool listed = near_.in_use();
    const double tol = 1e-9 * params_.box_length;
    const double cs = grid_.cell_size();
    for (int32_t i = 0; i < params_.n; ++i) {
        const Vec r = position_at_slot(i);
        if (!all_finite(r) || !all_finite(motion_[i].v)) {
            out.finite = false;
            out.message = "disk " + std::to_string(id_of_[i]) + " has a non-finite position or velocity";
            return out;
        }
        for (int d = 0; d < kDim && !listed; ++d) {
            const double lo = grid_.coord(i)[d] * cs;
            if (r[d] < lo - tol || r[d] > lo + cs + tol) {
                out.inside = false;
                out.message = "disk " + std::to_string(id_of_[i]) + " has left its cell (coordinate " +
                              std::to_string(d) + " = " + std::to_string(r[d]) + ")";
                return out;
            }
        }
    }
    const bool sized = physics_ == Physics::Sized;
    const auto overlap = [&](int32_t i, int32_t j, const Vec& dr) {
        const double s2 = sized ? contact2<true>(i, j) : sigma2_;
        const double d2 = norm2(dr);
        if (d2 < s2)
            out.worst_overlap = std::max(out.worst_overlap, sized ? 1.0 - std::sqrt(d2 / s2)
                                                                  : 1.0 - std::sqrt(d2) / params_.diameter);
    };
    if (listed) {  // at the nearest image, sliding in a sheared box
        for (const NearList::Pair& q : near_.pairs()) {
            const Vec d = position_at_slot(q.j) - position_at_slot(q.i);
            double image_vx = 0.0;
            overlap(q.i, q.j, shear_.on ? shear_image(d, now_, image_vx) : d + near_.nearest_shift(d));
        }
        return out;
    }
    if (shear_.on) {
        shear_check(out);
        return out;
    }
    for (int32_t i = 0; i < params_.n; ++i) {
        const Vec ri = position_at_slot(i);
        grid_.for_each_neighbour(grid_.coord(i), [&](int32_t j, const Vec& shift) {
            if (j > i) overlap(i, j, position_at_slot(j) + shift - ri);
        });
    }
    return out;
}

}  // namespace gg
