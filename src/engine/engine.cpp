#include "engine/engine.hpp"

#include <algorithm>
#include <cmath>

#include "collision/contact_time.hpp"

namespace gg {

namespace {

// Cell size for the scene. Driven: windows between kicks are short, cell
// crossings inside them are rare, so the smallest cells (one diameter) give
// the fewest candidate pairs. Free: crossings compete with collisions, so no
// more than about two cells per disk (measured: N = 10^5, phi = 0.16,
// 4.5e5 collisions/s against 3.5e5 with one-diameter cells).
double engine_cell_size(const EngineParams& p) {
    if (p.drive.kind != DriveKind::None) return p.diameter;
    return p.box_length / (std::sqrt(2.0 * p.n) + 1.0);
}

}  // namespace

Engine::Engine(const EngineParams& p)
    : p_(p),
      sigma2_(p.diameter * p.diameter),
      contact_guard2_(p.diameter * p.diameter * (1.0 + 1e-8)),
      grid_(p.box_length, p.diameter, p.n, engine_cell_size(p)),
      calendar_(p.n),
      r_(static_cast<size_t>(p.n)),
      v_(static_cast<size_t>(p.n)),
      t_(static_cast<size_t>(p.n), 0.0),
      counter_(static_cast<size_t>(p.n), 0),
      last_partner_(static_cast<size_t>(p.n), -1),
      separating_(static_cast<size_t>(p.n), 0),
      last_collision_(static_cast<size_t>(p.n), -std::numeric_limits<double>::infinity()),
      pending_(static_cast<size_t>(p.n)),
      collapse_limit_(std::max<int64_t>(100000, 100 * static_cast<int64_t>(p.n))),
      rng_(p.seed) {
    next_kick_ = p_.drive.next_kick_time(0, 0.0, rng_.kick_times);
}

Vec Engine::min_image(Vec d) const {
    const double L = p_.box_length;
    for (int k = 0; k < kDim; ++k) d[k] -= L * std::nearbyint(d[k] / L);
    return d;
}

Vec Engine::mean_velocity() const {
    Vec s;
    for (const Vec& v : v_) s += v;
    return s * (1.0 / p_.n);
}

double Engine::kinetic_energy() const {
    CompensatedSum s;
    for (const Vec& v : v_) s.add(norm2(v));
    return 0.5 * p_.mass * s.value();
}

void Engine::set_positions(const std::vector<Vec>& r) {
    r_ = r;
    std::fill(t_.begin(), t_.end(), now_);
    grid_.clear();
    for (int32_t i = 0; i < p_.n; ++i) grid_.insert(i, grid_.coord_of(r_[i]));
    std::fill(last_partner_.begin(), last_partner_.end(), -1);
    predict_all();
}

void Engine::set_state(const std::vector<Vec>& r, const std::vector<Vec>& v) {
    v_ = v;
    injected_.reset();
    dissipated_.reset();
    initial_energy_ = kinetic_energy();
    set_positions(r);
}

void Engine::set_velocities(const std::vector<Vec>& v) {
    resync_all();
    v_ = v;
    std::fill(last_partner_.begin(), last_partner_.end(), -1);
    injected_.reset();
    dissipated_.reset();
    initial_energy_ = kinetic_energy();
    predict_all();
}

// Brings every disk's clock to now_, wraps positions into the box and
// re-files disks whose cell changed.
void Engine::resync_all() {
    const double L = p_.box_length;
    for (int32_t i = 0; i < p_.n; ++i) {
        Vec r = r_[i] + v_[i] * (now_ - t_[i]);
        for (int d = 0; d < kDim; ++d) r[d] = wrap_coordinate(r[d], L);
        r_[i] = r;
        t_[i] = now_;
        const CellGrid::Coord c = grid_.coord_of(r);
        if (c != grid_.coord(i)) grid_.move(i, c);
    }
}

// Predicts every disk at once (after a kick or a new state, when every disk
// is synchronised to now_): crossings per disk, then each candidate pair
// once from the cell grid's half-shell sweep, updating both disks. Gives
// the same predictions as predict() for each disk; it only shares the pair
// work. Right after a kick no pair is "just separated" (last_partner_ was
// reset), so the contact guard of predict() has nothing to exclude; after
// set_state the same holds.
void Engine::predict_all() {
    calendar_.clear();
    const double t = now_;
    const double horizon = next_kick_;
    best_.assign(static_cast<size_t>(p_.n), horizon);
    for (int32_t i = 0; i < p_.n; ++i) earliest_crossing(i, t, best_[i], pending_[i]);
    grid_.for_each_pair([&](int32_t i, int32_t j, const Vec& shift) {
        // All clocks equal now_, so positions are the stored ones.
        const Vec dr = r_[j] + shift - r_[i];
        const Vec dv = v_[j] - v_[i];
        const double tau = contact_time(dr, dv, sigma2_, norm2(v_[i]) + norm2(v_[j]));
        const double tc = t + tau;
        if (tc < best_[i]) {
            best_[i] = tc;
            pending_[i].partner = j;
            pending_[i].partner_counter = counter_[j];
        }
        if (tc < best_[j]) {
            best_[j] = tc;
            pending_[j].partner = i;
            pending_[j].partner_counter = counter_[i];
        }
    });
    for (int32_t i = 0; i < p_.n; ++i)
        if (best_[i] < horizon) calendar_.set(i, best_[i]);
}

// Lowers `best` to the time disk i leaves its cell, if earlier, and records
// the crossing in ev. Computed from the cell index (not the position) so that
// round-off cannot make a disk bounce between two cells. Returns whether it
// lowered best.
bool Engine::earliest_crossing(int32_t i, double t, double& best, Pending& ev) const {
    const CellGrid::Coord& c = grid_.coord(i);
    const double cs = grid_.cell_size();
    const Vec& vi = v_[i];
    bool lowered = false;
    for (int d = 0; d < kDim; ++d) {
        double tc;
        if (vi[d] > 0.0)
            tc = t_[i] + ((c[d] + 1) * cs - r_[i][d]) / vi[d];
        else if (vi[d] < 0.0)
            tc = t_[i] + (c[d] * cs - r_[i][d]) / vi[d];
        else
            continue;
        if (tc < t) tc = t;
        if (tc < best) {
            best = tc;
            ev.partner = -1;
            ev.axis = static_cast<int8_t>(d);
            ev.step = vi[d] > 0.0 ? 1 : -1;
            lowered = true;
        }
    }
    return lowered;
}

// Finds disk i's earliest event after time t and before the horizon (the
// next kick) and files it, or removes i from the calendar.
void Engine::predict(int32_t i, double t) {
    double best = next_kick_;
    Pending ev;
    bool found = earliest_crossing(i, t, best, ev);
    const CellGrid::Coord& c = grid_.coord(i);
    const Vec& vi = v_[i];

    const Vec ri = r_[i] + vi * (t - t_[i]);
    grid_.for_each_neighbour(c, [&](int32_t j, const Vec& shift) {
        if (j == i) return;
        const Vec dr = r_[j] + v_[j] * (t - t_[j]) + shift - ri;
        const Vec dv = v_[j] - vi;
        const double tau = contact_time(dr, dv, sigma2_, norm2(vi) + norm2(v_[j]));
        if (!(t + tau < best)) return;
        // A pair whose last event was with each other and left it separating
        // (as measured by the collision itself) cannot meet again while at
        // contact: round-off in n . g' ~ 0 (R = 0, grazing) must not make it
        // collide again at once.
        if (last_partner_[i] == j && last_partner_[j] == i && separating_[i] &&
            norm2(dr) < contact_guard2_)
            return;
        best = t + tau;
        ev.partner = j;
        ev.partner_counter = counter_[j];
        found = true;
    });

    if (found && best < next_kick_) {
        pending_[i] = ev;
        calendar_.set(i, best);
    } else {
        calendar_.erase(i);
    }
}

void Engine::process_crossing(int32_t i, double t) {
    const Pending ev = pending_[i];
    r_[i] += v_[i] * (t - t_[i]);
    t_[i] = t;
    CellGrid::Coord c = grid_.coord(i);
    const int32_t m = grid_.cells_per_side();
    c[ev.axis] += ev.step;
    if (c[ev.axis] >= m) {
        c[ev.axis] = 0;
        r_[i][ev.axis] -= p_.box_length;
    } else if (c[ev.axis] < 0) {
        c[ev.axis] = m - 1;
        r_[i][ev.axis] += p_.box_length;
    }
    grid_.move(i, c);
    ++counters_.cell_crossings;
    predict(i, t);
}

void Engine::process_collision(int32_t i, double t, Control& control) {
    const int32_t j = pending_[i].partner;
    if (counter_[j] != pending_[i].partner_counter) {
        ++counters_.stale_events;
        predict(i, t);
        return;
    }
    r_[i] += v_[i] * (t - t_[i]);
    t_[i] = t;
    r_[j] += v_[j] * (t - t_[j]);
    t_[j] = t;
    const Vec dr = min_image(r_[j] - r_[i]);
    const Vec n = dr * (1.0 / std::sqrt(norm2(dr)));
    last_partner_[i] = j;
    last_partner_[j] = i;
    if (!(dot(n, v_[i] - v_[j]) > 0.0)) {
        // Predicted as approaching (b < 0 by round-off) but not approaching
        // by the collision's own measure: a resting contact. No velocity
        // changes, no collision is counted; the pair is marked separating so
        // that it is not predicted again until either disk changes.
        separating_[i] = separating_[j] = 1;
        ++counters_.roundoff_contacts;
        predict(i, t);
        predict(j, t);
        return;
    }
    // TC model: a disk that collided less than tc ago collides elastically.
    const bool elastic = p_.tc_time > 0.0 && (t - last_collision_[i] < p_.tc_time ||
                                              t - last_collision_[j] < p_.tc_time);
    const CollisionRule::Outcome out =
        p_.rule.apply(v_[i], v_[j], n, rng_.rotation, elastic ? 1.0 : p_.rule.restitution);
    last_collision_[i] = last_collision_[j] = t;
    separating_[i] = separating_[j] = out.separating ? 1 : 0;
    ++counter_[i];
    ++counter_[j];
    ++counters_.collisions;
    dissipated_.add(out.energy_dissipated);
    predict(i, t);
    predict(j, t);
    if (sink_ && sink_->wants_collisions()) {
        const Vec mid = r_[i] + 0.5 * dr;
        CollisionRecord rec{t,
                            i,
                            j,
                            wrap_coordinate(mid[0], p_.box_length),
                            wrap_coordinate(mid[1], p_.box_length),
                            out.normal_speed,
                            out.energy_dissipated};
        control = sink_->on_collision(rec);
    }
}

void Engine::process_kick(Control& control) {
    now_ = next_kick_;
    resync_all();
    const double m = p_.mass;
    CompensatedSum gain;
    Vec vsum;
    for (int32_t i = 0; i < p_.n; ++i) {
        const Vec xi = p_.drive.increment(rng_.kicks);
        gain.add(dot(v_[i], xi) + 0.5 * norm2(xi));
        v_[i] += xi;
        vsum += v_[i];
    }
    double injected = m * gain.value();
    if (p_.com == ComPolicy::Subtract) {
        const Vec mean = vsum * (1.0 / p_.n);
        for (Vec& v : v_) v -= mean;
        injected -= 0.5 * m * p_.n * norm2(mean);
    }
    injected_.add(injected);
    ++counters_.kicks;
    std::fill(last_partner_.begin(), last_partner_.end(), -1);
    next_kick_ = p_.drive.next_kick_time(counters_.kicks, now_, rng_.kick_times);
    predict_all();
    if (sink_ && sink_->wants_kicks())
        control = sink_->on_kick(KickRecord{now_, counters_.kicks, injected});
}

// True when the collision about to happen would be one too many at a time
// value that has not moved: an inelastic collapse, whose collisions converge
// geometrically in time until they all land on one double.
bool Engine::collapsing(double t) {
    if (t != last_collision_time_) {
        last_collision_time_ = t;
        same_time_collisions_ = 0;
        return false;
    }
    return ++same_time_collisions_ >= collapse_limit_;
}

RunResult Engine::run(double t_end, int64_t collision_target, int64_t event_target) {
    Control control = Control::Continue;
    for (;;) {
        if (counters_.collisions >= collision_target) break;
        if (counters_.collisions + counters_.kicks >= event_target) break;
        const double t_internal = calendar_.top_time();
        const double t_next = std::min(t_internal, next_kick_);
        if (!std::isfinite(t_next) && !std::isfinite(t_end)) {
            // No collision and no kick will ever come: a count cannot be met.
            if (sink_) sink_->flush();
            return RunResult::NoEvents;
        }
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
        if (t_internal < next_kick_) {
            const int32_t i = calendar_.top();
            now_ = t_internal;
            if (pending_[i].partner < 0) {
                process_crossing(i, t_internal);
            } else {
                if (collapsing(t_internal)) {
                    if (sink_) sink_->flush();
                    return RunResult::Collapse;
                }
                process_collision(i, t_internal, control);
            }
        } else {
            process_kick(control);
        }
        if (control != Control::Continue) break;
    }
    if (sink_) {
        const Control flushed = sink_->flush();
        if (control == Control::Continue) control = flushed;
    }
    if (control == Control::Stop) return RunResult::Stopped;
    if (control == Control::Fail) return RunResult::CallbackFailed;
    return RunResult::Done;
}

std::string Engine::loaded_state_problem() const {
    const size_t n = static_cast<size_t>(p_.n);
    if (r_.size() != n || v_.size() != n || t_.size() != n || counter_.size() != n ||
        last_partner_.size() != n || separating_.size() != n || last_collision_.size() != n ||
        pending_.size() != n)
        return "per-disk arrays do not have N entries";
    if (!std::isfinite(now_) || std::isnan(next_kick_) || next_kick_ < now_)
        return "clock or next kick time invalid";
    if (counters_.collisions < 0 || counters_.kicks < 0 || counters_.cell_crossings < 0 ||
        counters_.stale_events < 0 || same_time_collisions_ < 0)
        return "negative counter";
    if (!grid_.consistent(p_.n)) return "cell lists inconsistent";
    if (!calendar_.consistent(p_.n)) return "event calendar inconsistent";
    for (size_t i = 0; i < n; ++i) {
        if (!all_finite(r_[i]) || !all_finite(v_[i]) || !std::isfinite(t_[i]) || t_[i] > now_)
            return "disk " + std::to_string(i) + " has an invalid position, velocity or clock";
        if (last_partner_[i] < -1 || last_partner_[i] >= p_.n) return "partner index out of range";
        const Pending& e = pending_[i];
        if (!calendar_.contains(static_cast<int32_t>(i))) continue;
        if (e.partner < -1 || e.partner >= p_.n || e.axis < 0 || e.axis >= kDim ||
            (e.partner < 0 && e.step != 1 && e.step != -1))
            return "pending event of disk " + std::to_string(i) + " invalid";
    }
    const Check c = check();
    if (!c.finite || !c.inside) return c.message;
    if (c.worst_overlap > 1e-9) return "disks overlap by " + std::to_string(c.worst_overlap);
    return "";
}

Engine::Check Engine::check() const {
    // Invariant: every event due at or before now_ has been processed, so a
    // disk's synchronised position lies in the cell it is filed in (up to
    // round-off), and that cell lies in the box.
    Check out;
    const double tol = 1e-9 * p_.box_length;
    const double cs = grid_.cell_size();
    for (int32_t i = 0; i < p_.n; ++i) {
        const Vec r = position_now(i);
        if (!all_finite(r) || !all_finite(v_[i])) {
            out.finite = false;
            out.message = "disk " + std::to_string(i) + " has a non-finite position or velocity";
            return out;
        }
        for (int d = 0; d < kDim; ++d) {
            const double lo = grid_.coord(i)[d] * cs;
            if (r[d] < lo - tol || r[d] > lo + cs + tol) {
                out.inside = false;
                out.message = "disk " + std::to_string(i) + " has left its cell (coordinate " +
                              std::to_string(d) + " = " + std::to_string(r[d]) + ")";
                return out;
            }
        }
    }
    for (int32_t i = 0; i < p_.n; ++i) {
        const Vec ri = position_now(i);
        grid_.for_each_neighbour(grid_.coord(i), [&](int32_t j, const Vec& shift) {
            if (j <= i) return;
            const double d2 = norm2(position_now(j) + shift - ri);
            if (d2 < sigma2_) {
                const double ov = 1.0 - std::sqrt(d2) / p_.diameter;
                if (ov > out.worst_overlap) out.worst_overlap = ov;
            }
        });
    }
    return out;
}

}  // namespace gg
