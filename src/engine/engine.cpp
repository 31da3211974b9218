// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/engine.hpp"
#include "engine/kick_pass.hpp"

#include <algorithm>
#include <cmath>

#include "collision/contact_time.hpp"
#include "common/inline.hpp"
#include "common/prefetch.hpp"
#include "granulargas/granulargas.h"

namespace gg {

namespace {

// Cell size for the scene (the grid never makes cells smaller than one
// diameter, nor more than about eight per disk). Driven: windows between
// kicks are short, cell crossings inside them are rare, so the smallest
// cells give the fewest candidate pairs. Free: crossings compete with
// candidates. Per collision, crossings cost about A / (n sigma s) (mean free
// path over cell side s) and the disks of a block B n s^2, least in total
// at q = n s^2 disks per cell proportional to n^(-1/3), i.e. to phi^(-1/3);
// the prefactor is measured (docs/performance.md, "Cell size"). From
// phi = 0.15 up the grid's floor of one diameter decides.
double engine_cell_size(const EngineParams& p) {
    if (p.drive.kind != DriveKind::None) return p.diameter;
    const double density = p.n / (p.box_length * p.box_length);
    const double per_cell = 0.2 * std::cbrt(0.16 / area_fraction(p));
    return std::sqrt(per_cell / density);
}

}  // namespace

Engine::Engine(const EngineParams& p)
    : p_(p),
      sigma2_(p.diameter * p.diameter),
      contact_guard2_(p.diameter * p.diameter * (1.0 + 1e-8)),
      grid_(p.box_length, p.diameter, p.n, engine_cell_size(p)),
      calendar_(p.n, p.drive.kind == DriveKind::None),
      m_(static_cast<size_t>(p.n)),
      separated_from_(static_cast<size_t>(p.n), -1),
      last_collision_(uses_tc_model(p) ? static_cast<size_t>(p.n) : 0, -std::numeric_limits<double>::infinity()),
      pending_(static_cast<size_t>(p.n)),
      collapse_limit_(std::max<int64_t>(100000, 100 * static_cast<int64_t>(p.n))),
      again_with_(tracks_repeats(p) ? static_cast<size_t>(p.n) : 0, -1),
      rng_(p.seed) {
    // Boxes too small for a list's bins are left to the grid by choose_skin.
    near_usable_ = p.near_list && p.drive.kind != DriveKind::None;
    near_skin_ = 0.5 * p.diameter;  // replaced at each build (choose_skin)
    next_kick_ = p_.drive.next_kick_time(0, 0.0, rng_.kick_times);
    id_of_.resize(static_cast<size_t>(p.n));
    for (int32_t k = 0; k < p.n; ++k) id_of_[k] = k;
    derive_slots();
}

Vec Engine::min_image(Vec d) const {
    const double L = p_.box_length;
    for (int k = 0; k < kDim; ++k) d[k] -= L * std::nearbyint(d[k] / L);
    return d;
}

Vec Engine::mean_velocity() const {
    Vec s;
    for (const Motion& d : m_) s += d.v;
    return s * (1.0 / p_.n);
}

double Engine::kinetic_energy() const {
    CompensatedSum s;
    for (const Motion& d : m_) s.add(norm2(d.v));
    return 0.5 * p_.mass * s.value();
}

void Engine::set_positions(const std::vector<Vec>& r) {
    for (size_t k = 0; k < m_.size(); ++k) m_[k].r = r[static_cast<size_t>(id_of_[k])];
    epoch_ = now_;
    listed_ = false;
    grid_.clear();
    for (int32_t i = 0; i < p_.n; ++i) grid_.insert(i, grid_.coord_of(m_[i].r));
    forget_repeat_partners();
    reset_collapse_watch();
    renumber(false);
    predict_all();
}

void Engine::set_state(const std::vector<Vec>& r, const std::vector<Vec>& v) {
    for (size_t k = 0; k < m_.size(); ++k) m_[k].v = v[static_cast<size_t>(id_of_[k])];
    non_finite_ = false;
    injected_.reset();
    dissipated_.reset();
    initial_energy_ = kinetic_energy();
    set_positions(r);
}

void Engine::set_velocities(const std::vector<Vec>& v) {
    resync_all();
    for (size_t k = 0; k < m_.size(); ++k) m_[k].v = v[static_cast<size_t>(id_of_[k])];
    non_finite_ = false;
    forget_repeat_partners();
    reset_collapse_watch();
    injected_.reset();
    dissipated_.reset();
    initial_energy_ = kinetic_energy();
    predict_all();
}

// Stores disk i's position at now_, wrapped into the box, and re-files it
// if its cell changed (round-off at a cell wall; only where every disk is
// about to be predicted afresh). Afterwards i's record is valid at now_:
// the caller moves the epoch there once every disk is.
inline void Engine::resync(int32_t i) {
    const double L = p_.box_length;
    Vec r = m_[i].r + m_[i].v * (now_ - epoch_);
    for (int d = 0; d < kDim; ++d) r[d] = wrap_coordinate(r[d], L);
    m_[i].r = r;
    const CellGrid::Coord c = grid_.coord_of(r);
    // Compared per component: one 8-byte load of the two 4-byte components
    // just stored would wait for them (no store forwarding), at every disk.
    const CellGrid::Coord& filed = grid_.coord(i);
    if (c[0] != filed[0] || c[1] != filed[1]) grid_.move(i, c);
}

// Also ends the listed regime: the cells are current afterwards.
void Engine::resync_all() {
    for (int32_t i = 0; i < p_.n; ++i) resync(i);
    epoch_ = now_;
    listed_ = false;
}

// Moves the epoch to now_ without touching cells or pending events (free
// scenes, between events): every position is extrapolated, none wrapped, so
// each disk stays exactly where its cell and its predicted crossing say.
void Engine::move_epoch() {
    const double dt = now_ - epoch_;
    if (dt == 0.0) return;
    for (Motion& d : m_) d.r += d.v * dt;
    epoch_ = now_;
}

// Predicts every disk at once from the cell grid (after a gridded kick or a
// new state, when every disk is synchronised to now_ and wrapped into the
// box): crossings per disk, then each candidate pair of the grid's
// half-shell sweep once, updating both disks. Gives the same predictions as
// predict() for each disk; it only shares the pair work. Every separated
// partner is forgotten (all callers change velocities or positions), so the
// contact guard of predict() has nothing to exclude.
void Engine::predict_all() {
    move_epoch();  // a no-op where the callers have just synchronised every disk
    const double t = now_;
    const double horizon = next_kick_;
    const double span = horizon - t;
    due_.clear();
    for (int32_t i = 0; i < p_.n; ++i) {
        separated_from_[i] = -1;
        Pending& ev = pending_[i];
        const uint32_t counter = ev.counter;
        ev = Pending{};
        ev.counter = counter;
        if (may_cross(i, span)) {
            earliest_crossing(i, t, ev);
            if (ev.crossing_time < horizon) due_.push_back(i);
        }
    }
    // The epoch is now_, so positions are the stored ones.
    grid_.for_each_pair([&](int32_t i, int32_t j, const Vec& shift) {
        consider_pair(i, j, m_[j].r + shift - m_[i].r, t, horizon);
    });
    if (p_.drive.kind == DriveKind::None) {
        file_all();
        return;
    }
    // Driven: only the disks with an event before the next kick are filed
    // (a handful; the calendar breaks ties by disk, so the filing order does
    // not matter).
    calendar_.clear();
    for (const int32_t i : due_) calendar_.set(i, pending_[i].time());
}

// A candidate pair of a prediction pass (dr = r_j - r_i at the image that
// can meet, at time t): lowers both disks' collision candidates (at equal
// times, to the partner of lower slot), and notes both as due, if they meet
// before the horizon.
GG_ALWAYS_INLINE void Engine::consider_pair(int32_t i, int32_t j, const Vec& dr, double t, double horizon) {
    const double tau = contact_time(dr, m_[i].v, m_[j].v, sigma2_);
    const double tc = t + tau;
    if (!(tc < horizon)) return;
    if (tc < pending_[i].collision_time || (tc == pending_[i].collision_time && j < pending_[i].partner)) {
        pending_[i].collision_time = tc;
        pending_[i].partner = j;
        pending_[i].partner_counter = pending_[j].counter;
    }
    if (tc < pending_[j].collision_time || (tc == pending_[j].collision_time && i < pending_[j].partner)) {
        pending_[j].collision_time = tc;
        pending_[j].partner = i;
        pending_[j].partner_counter = pending_[i].counter;
    }
    due_.push_back(i);
    due_.push_back(j);
}

// The listed kick's predictions (every disk synchronised at now_, the epoch):
// the disks the last window gave an event or a separated partner are reset,
// then every listed pair is tested. No crossings: the cells are not kept.
void Engine::predict_window_listed() {
    const double t = now_;
    const double horizon = next_kick_;
    for (const int32_t k : dirty_) {
        separated_from_[k] = -1;
        Pending& ev = pending_[k];
        const uint32_t counter = ev.counter;
        ev = Pending{};
        ev.counter = counter;
    }
    due_.clear();
    // Most listed pairs cannot meet within the window: with dr = r_j - r_i,
    // dv = v_j - v_i, b = dr . dv and c = |dr|^2 - sigma^2, contact at some
    // tau <= span needs c + 2 b tau <= 0 (as |dr + dv tau|^2 >= c + sigma^2 +
    // 2 b tau), so c <= -2 b span. That test (doubled, for round-off and the
    // clock's rounding of now + tau) turns them away without a branch that
    // depends on the sign of b; the rest go to contact_time. The difference
    // is formed as the grid's sweep forms it, with the shift of the nearest
    // image.
    const double reach2 = 4.0 * (horizon - t);
    const Motion* m = m_.data();
    const Vec* image = near_image_.data();
    for (const NearPair& q : near_) {
        const Motion& a = m[q.i];
        const Motion& b = m[q.j];
        const Vec dr = b.r + *image++ - a.r;
        const double c = norm2(dr) - sigma2_;
        const double closing = -dot(dr, b.v - a.v);
        if (c > closing * reach2) continue;
        consider_pair(q.i, q.j, dr, t, horizon);
    }
    calendar_.clear();
    for (const int32_t i : due_) calendar_.set(i, pending_[i].time());
    dirty_.swap(due_);
}

// False only when disk i surely stays in its cell for `span` from now
// (positions at the epoch now_): along each axis its distance to the wall
// it moves toward exceeds what it travels, with a margin for the round-off
// of earliest_crossing's division and of the clock. Saves the division of
// earliest_crossing for almost every disk at a kick.
inline bool Engine::may_cross(int32_t i, double span) const {
    const CellGrid::Coord& c = grid_.coord(i);
    const double cs = grid_.cell_size();
    const Motion& d = m_[i];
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

// Whether the near list holds every pair that can meet within `span`: a
// pair not listed was at least sigma + skin apart when the list was built;
// each disk has since moved at most `reach` (near_reach_: the largest speed
// between two kicks, collisions included, times their interval, summed) and
// moves at most speed x span more if no disk gets faster than `speed` before
// the next kick (process_collision leaves the list when one does), so the
// pair cannot close the gap while 2 (reach + speed span) < skin. The factor
// covers the round-off of the distances.
inline bool Engine::near_list_covers(double reach, double speed, double span, double skin) const {
    return 2.0 * (reach + speed * span) < 0.999 * skin;
}

// The periodic shift (0 or -+L per axis) that takes a difference of two
// positions to its nearest image: positions inside the box, or (listed)
// within half a skin of where they were wrapped into it.
inline Vec Engine::near_shift(const Vec& d) const {
    const double L = p_.box_length, half = 0.5 * L;
    Vec s;
    for (int k = 0; k < kDim; ++k) s[k] = d[k] > half ? -L : (d[k] < -half ? L : 0.0);
    return s;
}

// The skin of the next near list (a length), for disks that travel at most
// `travel` diameters over one window (the fastest disk's speed times the
// period): of kNearSkins, the one of least cost per disk and kick by the
// model of kNearSkins (pairs per disk 2 phi ((1 + s)^2 - 1), pair tests,
// plus kNearBuildCost and a test of each pair once per build, over the
// kicks a list of skin s lasts, (0.4995 s - 2 travel) / travel), among those
// that hold for the coming window with room to spare (near_list_covers for
// disks twice as fast) and leave at least 3 bins a side (build_near_list).
// 0 if none does: the grid then predicts.
double Engine::choose_skin(double travel) const {
    const double phi = area_fraction(p_);
    const double room = p_.box_length / p_.diameter;
    double best = 0.0, best_cost = std::numeric_limits<double>::infinity();
    for (const double s : kNearSkins) {
        if (!(0.4995 * s > 2.0 * travel) || room < 3.0 * (1.0 + s)) continue;
        const double pairs = 2.0 * phi * ((1.0 + s) * (1.0 + s) - 1.0);
        const double kicks = travel > 0.0 ? (0.4995 * s - 2.0 * travel) / travel : std::numeric_limits<double>::infinity();
        const double cost = pairs + (kNearBuildCost + pairs) / std::max(1.0, kicks);
        if (cost < best_cost) {
            best_cost = cost;
            best = s;
        }
    }
    return best * p_.diameter;
}

// Lists every pair closer than sigma + skin once, from a binning of its own
// (cells of at least sigma + skin, counting-sorted, so that a pair is in one
// cell or in neighbouring ones): from each disk, the disks after it in its
// cell and those of the half of its 3 x 3 block ahead of it. The engine's
// cell grid is not touched: listed, it is not kept (resync_all refiles it
// when the engine leaves the list). Every disk is wrapped into the box
// first; then each disk's partners, and every pending event and separated
// partner reset (the listed kick resets only the dirty ones). Every disk
// must be synchronised at now_, the epoch.
void Engine::build_near_list() {
    const double L = p_.box_length;
    const double cut = p_.diameter + near_skin_;
    const double cut2 = cut * cut;
    // choose_skin keeps at least 3 bins a side, so the half block never
    // meets a bin twice; and no more than about 2 N bins in all, wider than
    // the cut where the box is large for its disks (else a few disks in a
    // wide box would sweep millions of empty bins).
    const int32_t most = static_cast<int32_t>(std::min(L / cut, 1e6));
    const int32_t bins = std::min(most, std::max<int32_t>(3, static_cast<int32_t>(std::sqrt(2.0 * p_.n))));
    const double per = bins / L;
    const size_t n = static_cast<size_t>(p_.n);
    bin_start_.assign(static_cast<size_t>(bins) * bins + 1, 0);
    bin_of_.resize(n);
    for (size_t k = 0; k < n; ++k) {
        Vec& r = m_[k].r;
        int32_t c[kDim];
        for (int d = 0; d < kDim; ++d) {
            r[d] = wrap_coordinate(r[d], L);
            c[d] = std::min(bins - 1, static_cast<int32_t>(r[d] * per));
        }
        bin_of_[k] = c[1] * bins + c[0];
        ++bin_start_[static_cast<size_t>(bin_of_[k]) + 1];
    }
    for (size_t b = 0; b + 1 < bin_start_.size(); ++b) bin_start_[b + 1] += bin_start_[b];
    binned_.resize(n);
    binned_r_.resize(n);
    {
        std::vector<int32_t> fill(bin_start_.begin(), bin_start_.end() - 1);
        for (size_t k = 0; k < n; ++k) {
            const size_t at = static_cast<size_t>(fill[static_cast<size_t>(bin_of_[k])]++);
            binned_[at] = static_cast<int32_t>(k);
            binned_r_[at] = m_[k].r;
        }
    }
    // Bin by bin, from each disk (in bin order, positions from binned_r_,
    // contiguous): the disks after it in its bin, then those of the half of
    // its 3 x 3 block ahead of it, each with the periodic shift of its bin
    // (nonzero only where the block wraps around the box). For pairs closer
    // than the cut that shift is the nearest image's (at least 3 bins a
    // side, each at least the cut wide). Every candidate is written and the
    // count advanced by the test's outcome: no branch on it. Lower slot
    // first (and the image from it): the contact time of a pair across the
    // box edge depends in its last bits on the order.
    const int32_t ahead[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    const Vec* const rb = binned_r_.data();
    const int32_t* const id = binned_.data();
    const int32_t* const start = bin_start_.data();
    size_t count = 0;
    for (int32_t by = 0; by < bins; ++by) {
        for (int32_t bx = 0; bx < bins; ++bx) {
            const int32_t b = by * bins + bx;
            const int32_t s0 = start[b], s1 = start[b + 1];
            if (s0 == s1) continue;
            int32_t from[4], to[4];
            Vec shift[4];
            size_t need = static_cast<size_t>(s1 - s0) * static_cast<size_t>(s1 - s0 - 1) / 2;
            for (int o = 0; o < 4; ++o) {
                int32_t x = bx + ahead[o][0], y = by + ahead[o][1];
                shift[o] = Vec{};
                if (x < 0) {
                    x += bins;
                    shift[o][0] = -L;
                } else if (x >= bins) {
                    x -= bins;
                    shift[o][0] = L;
                }
                if (y >= bins) {
                    y -= bins;
                    shift[o][1] = L;
                }
                from[o] = start[y * bins + x];
                to[o] = start[y * bins + x + 1];
                need += static_cast<size_t>(s1 - s0) * static_cast<size_t>(to[o] - from[o]);
            }
            // Room for every candidate past the pairs so far (grown within
            // a capacity kept from list to list: only what grows is filled).
            if (near_.size() < count + need) {
                if (near_.capacity() < count + need) {
                    near_.reserve(2 * (count + need));
                    near_image_.reserve(2 * (count + need));
                }
                near_.resize(count + need);
                near_image_.resize(count + need);
            }
            NearPair* const pairs = near_.data();
            Vec* const images = near_image_.data();
            // Away from the box's left and right edges, the rest of the bin
            // and the next bin are one run of binned_, and so are the three
            // bins of the row above: two loops, not five (their exits are
            // what mispredicts).
            const bool inner = bx > 0 && bx + 1 < bins;
            for (int32_t at = s0; at < s1; ++at) {
                const int32_t i = id[at];
                const Vec ri = rb[at];
                const auto test = [&](int32_t k, const Vec& s) GG_ALWAYS_INLINE_LAMBDA {
                    const int32_t j = id[k];
                    const Vec d = rb[k] - ri;
                    const bool in = norm2(d + s) < cut2;
                    const bool lower = i < j;
                    pairs[count] = lower ? NearPair{i, j} : NearPair{j, i};
                    images[count] = lower ? s : Vec{} - s;
                    count += in ? 1 : 0;
                };
                if (inner) {
                    for (int32_t k = at + 1; k < to[0]; ++k) test(k, Vec{});
                    for (int32_t k = from[1]; k < to[3]; ++k) test(k, shift[2]);
                } else {
                    for (int32_t k = at + 1; k < s1; ++k) test(k, Vec{});
                    for (int o = 0; o < 4; ++o)
                        for (int32_t k = from[o]; k < to[o]; ++k) test(k, shift[o]);
                }
            }
        }
    }
    near_.resize(count);
    near_image_.resize(count);
    derive_partners(false);
    for (size_t k = 0; k < n; ++k) {
        separated_from_[k] = -1;
        const uint32_t counter = pending_[k].counter;
        pending_[k] = Pending{};
        pending_[k].counter = counter;
    }
    dirty_.clear();
    listed_ = true;
    near_reach_ = 0.0;
}

// What derives from the near list: each pair's periodic image (the shift
// to add to r_j, which stays the nearest while the list holds; if `images`)
// and each disk's partners (near_start_, near_adj_, by a counting sort).
void Engine::derive_partners(bool images) {
    const size_t n = static_cast<size_t>(p_.n);
    if (images) {
        near_image_.resize(near_.size());
        for (size_t k = 0; k < near_.size(); ++k)
            near_image_[k] =
                near_shift(m_[static_cast<size_t>(near_[k].j)].r - m_[static_cast<size_t>(near_[k].i)].r);
    }
    near_start_.assign(n + 1, 0);
    for (const NearPair& q : near_) {
        ++near_start_[static_cast<size_t>(q.i) + 1];
        ++near_start_[static_cast<size_t>(q.j) + 1];
    }
    for (size_t k = 0; k < n; ++k) near_start_[k + 1] += near_start_[k];
    near_adj_.resize(2 * near_.size());
    std::vector<int32_t> fill(near_start_.begin(), near_start_.end() - 1);
    for (const NearPair& q : near_) {
        near_adj_[static_cast<size_t>(fill[static_cast<size_t>(q.i)]++)] = q.j;
        near_adj_[static_cast<size_t>(fill[static_cast<size_t>(q.j)]++)] = q.i;
    }
}

// A collision within a listed window made a disk faster than the list
// allows (near_cap2_): every disk is synchronised, wrapped and filed in its
// cell, and predicted from the grid for the rest of the window. The next
// kick builds a new list. Separated partners are kept: the pair that just
// collided must not be found at contact again.
void Engine::leave_list(double t) {
    now_ = t;
    resync_all();
    for (int32_t k = 0; k < p_.n; ++k) predict(k, t);
}

// Files every disk's pending event anew: the calendar holds exactly the
// disks with an event before the horizon, at that event's time.
void Engine::file_all() {
    const double horizon = next_kick_;
    if (p_.drive.kind != DriveKind::None) {
        // Driven: a handful of disks have an event before the next kick, and
        // this runs at every kick; filing just those is the cheapest.
        calendar_.clear();
        for (int32_t i = 0; i < p_.n; ++i) {
            const double te = pending_[i].time();
            if (te < horizon) calendar_.set(i, te);
        }
        return;
    }
    // Free: every disk has an event; filed at once at the tuned width.
    std::vector<double> due(static_cast<size_t>(p_.n), std::numeric_limits<double>::infinity());
    for (int32_t i = 0; i < p_.n; ++i) {
        const double te = pending_[i].time();
        if (te < horizon) due[static_cast<size_t>(i)] = te;
    }
    calendar_.assign(due);
}

// Sets ev's crossing to the time disk i leaves its cell (+inf at or past
// the horizon). Computed from the cell index (not the position) so that
// round-off cannot make a disk bounce between two cells.
void Engine::earliest_crossing(int32_t i, double t, Pending& ev) const {
    // Written with selects: the signs of the velocity and which wall comes
    // first are coin flips, which branches would mispredict half the time.
    // A zero velocity component never crosses; the result is the one the
    // first-wins loop over the axes would give, ties to axis 0.
    constexpr double inf = std::numeric_limits<double>::infinity();
    const CellGrid::Coord& c = grid_.coord(i);
    const double cs = grid_.cell_size();
    const Motion& d = m_[i];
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

// Lowers ev's collision candidate to disk i's earliest contact after time t
// (and before the horizon) with the disks that `block` visits: block(f)
// calls f(j, shift) for each disk j (and periodic image) of some cells
// around i's own. Of contacts at exactly the same time the lower slot wins,
// so that the result does not depend on the order of the visit.
template <class Block>
void Engine::earliest_collision(int32_t i, double t, Pending& ev, Block&& block) const {
    // The earliest time taken so far, or the horizon; at most the largest
    // double, so that the neighbours that cannot meet (+inf) fail the first
    // test below also in free scenes, before any candidate is found.
    double best = std::min(std::min(ev.collision_time, next_kick_), std::numeric_limits<double>::max());
    const Vec& vi = m_[i].v;
    const double dt = t - epoch_;
    const Vec ri = m_[i].r + vi * dt;
    // Read once: the walk's stores into ev could alias it for the compiler.
    const int32_t separated = separated_from_[i];
    block([&](int32_t j, const Vec& shift) {
        if (j == i) return;
        const Vec dr = m_[j].r + m_[j].v * dt + shift - ri;
        const double tc = t + contact_time(dr, vi, m_[j].v, sigma2_);
        if (!(tc <= best)) return;
        if (tc == best && !(j < ev.partner)) return;
        // A pair whose last event was with each other and left it separating
        // (as measured by the collision itself) cannot meet again while at
        // contact: round-off in n . g' ~ 0 (R = 0, grazing) must not make it
        // collide again at once.
        if (j == separated && separated_from_[j] == i && norm2(dr) < contact_guard2_)
            return;
        best = tc;
        ev.collision_time = best;
        ev.partner = j;
        ev.partner_counter = pending_[j].counter;
    });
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

// Finds disk i's earliest event after time t, searching its whole block.
void Engine::predict(int32_t i, double t) {
    if (listed_) {
        predict_listed(i, t);
        return;
    }
    Pending& ev = pending_[i];
    ev.collision_time = std::numeric_limits<double>::infinity();
    ev.partner = -1;
    earliest_crossing(i, t, ev);
    const CellGrid::Coord& c = grid_.coord(i);
    earliest_collision(i, t, ev, [&](auto&& f) { grid_.for_each_neighbour(c, f); });
    file(i);
}

// Listed: disk i's earliest collision after time t with its listed
// partners (no crossings while listed), each at the image nearest at the
// epoch, which is the one nearest now (both disks are within half a skin of
// where they were at the build).
void Engine::predict_listed(int32_t i, double t) {
    Pending& ev = pending_[i];
    ev.collision_time = std::numeric_limits<double>::infinity();
    ev.partner = -1;
    const int32_t* first = near_adj_.data() + near_start_[static_cast<size_t>(i)];
    const int32_t* last = near_adj_.data() + near_start_[static_cast<size_t>(i) + 1];
    const Vec ri = m_[i].r;
    earliest_collision(i, t, ev, [&](auto&& f) {
        for (const int32_t* p = first; p != last; ++p) f(*p, near_shift(m_[*p].r - ri));
    });
    dirty_.push_back(i);
    file(i);
}

// Moves disk i into the next cell. Its collision candidate stays valid (no
// velocity changed) and was the earliest over the old block; only the layer
// of cells the disk now borders can offer an earlier one.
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
    if (std::abs(m_[i].v[axis]) * (t - epoch_) > kEpochSpan * p_.box_length) move_epoch();
    CellGrid::Coord c = grid_.coord(i);
    const int32_t m = grid_.cells_per_side();
    c[axis] += step;
    if (c[axis] >= m) {
        c[axis] = 0;
        m_[i].r[axis] -= p_.box_length;
    } else if (c[axis] < 0) {
        c[axis] = m - 1;
        m_[i].r[axis] += p_.box_length;
    }
    grid_.move(i, c);
    ++counters_.cell_crossings;
    earliest_crossing(i, t, ev);
    earliest_collision(i, t, ev, [&](auto&& f) { grid_.for_each_in_layer(c, axis, step, f); });
    file(i);
}

// Starts loading the records the event of disk k reads first, so that they
// arrive while the current event is processed. At large N the events hop at
// random through memory and each one otherwise begins with cache misses in
// a row. A collision prefetches its own partner's records in
// process_collision. (Deeper prefetching did not pay: docs/performance.md.)
void Engine::prefetch_disk(int32_t k) const {
    if (k < 0) return;
    prefetch(&m_[k]);
    prefetch(&pending_[k]);
    prefetch(&grid_.coord(k));
}

GG_ALWAYS_INLINE void Engine::process_collision(int32_t i, double t, Control& control) {
    const int32_t j = pending_[i].partner;
    if (pending_[j].counter != pending_[i].partner_counter) {
        ++counters_.stale_events;
        predict(i, t);
        return;
    }
    // The partner's prediction comes after i's: start loading what it will
    // touch (its cell and its calendar entry; its pending event has just
    // been read) now.
    prefetch(&grid_.coord(j));
    calendar_.prefetch(j);
    const double dt = t - epoch_;
    const Vec ri = m_[i].r + m_[i].v * dt;
    const Vec rj = m_[j].r + m_[j].v * dt;
    const Vec dr = min_image(rj - ri);
    const Vec n = dr * (1.0 / std::sqrt(norm2(dr)));
    if (!(dot(n, m_[i].v - m_[j].v) > 0.0)) {
        // Predicted as approaching (b < 0 by round-off) but not approaching
        // by the collision's own measure: a resting contact. No velocity
        // changes, no collision is counted; the pair is marked separating so
        // that it is not predicted again until either disk changes.
        separated_from_[i] = j;
        separated_from_[j] = i;
        if (!again_with_.empty()) {  // the pair rests now: its next collision is no repeat
            if (again_with_[i] == j) again_with_[i] = -1;
            if (again_with_[j] == i) again_with_[j] = -1;
        }
        ++counters_.roundoff_contacts;
        predict(i, t);
        predict(j, t);
        return;
    }
    // TC model: a disk that collided less than tc ago collides elastically.
    // last_collision_ is empty in scenes without it.
    double R = p_.rule.restitution;
    if (!last_collision_.empty()) {
        if (t - last_collision_[i] < p_.tc_time || t - last_collision_[j] < p_.tc_time) R = 1.0;
        last_collision_[i] = last_collision_[j] = t;
    }
    // Repeat tracking and detailed records, when the run needs either
    // (collision_extras_, one test per collision otherwise). An immediate
    // repeat: the last collision of both disks was this pair's, and it left
    // them approaching (docs/model.md). The detailed record needs the
    // velocities before the collision.
    const uint32_t extras = collision_extras_;
    bool repeat = false;
    double before[4] = {0.0, 0.0, 0.0, 0.0};
    if (extras) {
        if (extras & kTrackRepeats) repeat = again_with_[i] == j && again_with_[j] == i;
        if (extras & kBuildDetails) {
            before[0] = m_[i].v[0];
            before[1] = m_[i].v[1];
            before[2] = m_[j].v[0];
            before[3] = m_[j].v[1];
        }
    }
    const CollisionRule::Outcome out = p_.rule.rotation_max > 0.0
                                           ? p_.rule.apply(m_[i].v, m_[j].v, n, rng_.rotation, R)
                                           : p_.rule.reflect(m_[i].v, m_[j].v, n, R);
    if (extras & kTrackRepeats) {
        again_with_[i] = out.separating ? -1 : j;
        again_with_[j] = out.separating ? -1 : i;
        if (!out.separating && p_.drive.kind != DriveKind::None) {
            again_set_.push_back(i);
            again_set_.push_back(j);
        }
        if (repeat) ++repeat_collisions_;
    }
    // The new velocities' positions at the epoch, so that both disks are at
    // ri, rj at time t.
    m_[i].r = ri - m_[i].v * dt;
    m_[j].r = rj - m_[j].v * dt;
    separated_from_[i] = out.separating ? j : -1;
    separated_from_[j] = out.separating ? i : -1;
    double fastest2 = 0.0;
    if (near_usable_) {
        fastest2 = std::max(norm2(m_[i].v), norm2(m_[j].v));
        near_speed2_ = std::max(near_speed2_, fastest2);
    }
    ++pending_[i].counter;
    ++pending_[j].counter;
    ++counters_.collisions;
    if (out.energy_dissipated != 0.0) dissipated_.add(out.energy_dissipated);  // none when elastic
    if (listed_ && fastest2 > near_cap2_) {
        leave_list(t);
    } else {
        predict(i, t);
        predict(j, t);
    }
    if (sink_ && sink_->wants_collisions()) {
        const Vec mid = ri + 0.5 * dr;
        CollisionRecord rec{t,
                            id_of_[i],
                            id_of_[j],
                            wrap_coordinate(mid[0], p_.box_length),
                            wrap_coordinate(mid[1], p_.box_length),
                            out.normal_speed,
                            out.energy_dissipated};
        CollisionDetail detail;
        if (extras & kBuildDetails) {
            Vec tangent;
            tangent[0] = -n[1];
            tangent[1] = n[0];
            Vec vi_before, vj_before;
            vi_before[0] = before[0];
            vi_before[1] = before[1];
            vj_before[0] = before[2];
            vj_before[1] = before[3];
            detail.vi_before = vi_before;
            detail.vj_before = vj_before;
            detail.vi_after = m_[i].v;
            detail.vj_after = m_[j].v;
            detail.normal = n;
            detail.tangential_speed = dot(tangent, vi_before - vj_before);
            detail.rotation_angle = out.angle;
            detail.restitution = R;
            uint32_t flags = 0;
            if (repeat) flags |= GG_COLLISION_REPEAT;
            if (!out.separating) flags |= GG_COLLISION_LEAVES_APPROACHING;
            if (R != p_.rule.restitution) flags |= GG_COLLISION_TC_ELASTIC;
            if (out.redrawn) flags |= GG_COLLISION_ANGLE_REDRAWN;
            detail.flags = flags;
            rec.detail = &detail;
        }
        control = sink_->on_collision(rec);
    }
}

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
    static_assert(sizeof(Motion) == 4 * sizeof(double), "r then v, nothing between");
    const double dt = now_ - epoch_;
    Xoshiro256pp* const gens[kKickLanes] = {&rng_.kicks, &rng_.kick_lanes[0], &rng_.kick_lanes[1],
                                            &rng_.kick_lanes[2]};
    static_assert(kKickLanes == 4, "the lanes listed above");
    double* const disks = m_.data()->r.c.data();
    KickSums sums;
    if (p_.drive.distribution == KickDistribution::Uniform) {
        XoshiroLanes lanes(gens);
        kick_pass_uniform(disks, p_.n, dt, p_.drive.amplitude, lanes, sums);
        lanes.store(gens);
    } else {
        kick_pass_each(disks, p_.n, dt, [&](int l) { return p_.drive.increment(*gens[l]); }, sums);
    }
    epoch_ = now_;
    vsum[0] = sums.vsum[0];
    vsum[1] = sums.vsum[1];
    fastest2 = sums.fastest2;
    return sums.gain[0] + sums.gain[1];
}

bool Engine::process_kick(Control& control) {
    now_ = next_kick_;
    const double m = p_.mass;
    Vec vsum;
    double fastest2 = 0.0;
    double injected = m * kick_all(vsum, fastest2);
    double speed = std::sqrt(fastest2);  // a bound on every speed after the kick
    if (p_.com == ComPolicy::Subtract) {
        const Vec mean = vsum * (1.0 / p_.n);
        injected -= 0.5 * m * p_.n * norm2(mean);
        // The epoch is now_: the disks stay where they are.
        for (Motion& d : m_) d.v -= mean;
        speed += std::sqrt(norm2(mean));
    }
    injected_.add(injected);
    ++counters_.kicks;
    for (const int32_t k : again_set_) again_with_[static_cast<size_t>(k)] = -1;
    again_set_.clear();
    next_kick_ = p_.drive.next_kick_time(counters_.kicks, now_, rng_.kick_times);
    const double span = next_kick_ - now_;
    if (near_usable_) {
        near_reach_ += std::sqrt(near_speed2_) * (now_ - near_since_);
        near_since_ = now_;
        near_speed2_ = speed * speed;
    }
    // Listed while the list covers the window for disks up to twice as fast
    // as any is now: the one-in-a-window collision that makes a disk faster
    // than that leaves the list (process_collision).
    if (!listed_ || !near_list_covers(near_reach_, 2.0 * speed, span, near_skin_)) {
        // A new list, or the grid. Every disk is at now_. The storage order
        // is restored on the grid's cells, so they are made current first.
        const bool renumber_due = renumbering() && counters_.kicks - renumbered_at_kick_ >= kRenumberKicks;
        const double skin = near_usable_ ? choose_skin(speed * span / p_.diameter) : 0.0;
        const bool list = skin > 0.0 && near_list_covers(0.0, 2.0 * speed, span, skin);
        if (!list || renumber_due || !listed_) resync_all();
        if (renumber_due) {
            renumber(false);
            renumbered_at_kick_ = counters_.kicks;
        }
        if (list) {
            near_skin_ = skin;
            build_near_list();
        } else {
            listed_ = false;
        }
    }
    if (listed_) {
        const double cap = p_.near_cap_scale * (0.5 * 0.999 * near_skin_ - near_reach_) / span;
        near_cap2_ = cap * cap;
        predict_window_listed();
    } else {
        predict_all();
    }
    if (sink_ && sink_->wants_kicks())
        control = sink_->on_kick(KickRecord{now_, counters_.kicks, injected});
    // Speeds the interface accepts cannot overflow here (GG_MAGNITUDE_LIMIT);
    // this is the guard of last resort against running on a non-finite state.
    return std::isfinite(injected);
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

// A new state or collision model ends a collapse: the count starts afresh.
void Engine::reset_collapse_watch() {
    last_collision_time_ = -1.0;
    same_time_collisions_ = 0;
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
    std::fill(again_with_.begin(), again_with_.end(), -1);
    again_set_.clear();
}

// Every max(kQuietCheck, 8 N) events (kQuietSpan): Stalled when the clock
// has not moved over kQuietCheck crossings; for a watched count,
// NoEvents when no collision can come any more, exactly (every disk moves
// alike) or by the bound; else Done (go on).
RunResult Engine::check_progress() {
    next_progress_check_ = counters_.collisions + counters_.cell_crossings +
                           std::max<int64_t>(kQuietCheck, 8 * static_cast<int64_t>(p_.n));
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
    bool alike = true;
    for (const Motion& d : m_)
        if (d.v[0] != m_[0].v[0] || d.v[1] != m_[0].v[1]) {
            alike = false;
            break;
        }
    if (alike) return RunResult::NoEvents;
    const Vec mean = mean_velocity();
    CompensatedSum s;
    for (const Motion& d : m_) s.add(norm2(d.v - mean));
    const double rms = std::sqrt(s.value() / p_.n);
    if (!std::isfinite(rms)) return RunResult::NotFinite;
    const bool quiet = (now_ - quiet_since_) * rms >= kQuietSpan * p_.box_length * p_.box_length / p_.diameter;
    return quiet ? RunResult::NoEvents : RunResult::Done;
}

void Engine::set_collision_model(double restitution, double rotation_max, RotationPolicy policy,
                                 double tc_time) {
    p_.rule.restitution = restitution;
    p_.rule.rotation_max = rotation_max;
    p_.rule.policy = policy;
    p_.tc_time = tc_time;
    const size_t n = static_cast<size_t>(p_.n);
    // Previous collision times are unknown for a model that just began to
    // use them: no collision counts as recent.
    if (!uses_tc_model(p_))
        std::vector<double>().swap(last_collision_);
    else if (last_collision_.size() != n)
        last_collision_.assign(n, -std::numeric_limits<double>::infinity());
    if (!tracks_repeats(p_)) {
        std::vector<int32_t>().swap(again_with_);
        again_set_.clear();
    } else if (again_with_.size() != n) {
        again_with_.assign(n, -1);
        again_set_.clear();
    }
    reset_collapse_watch();
}

// The event-count bookkeeping of the loop: renumbering (free scenes) and the
// progress check, whichever is due.
RunResult Engine::bookkeeping() {
    const int64_t events = counters_.collisions + counters_.cell_crossings;
    if (events >= next_renumber_) renumber(true);
    RunResult r = RunResult::Done;
    if (events >= next_progress_check_) {
        r = check_progress();
        if (r == RunResult::Stalled) refile_all();
    }
    next_bookkeeping_ = std::min(next_renumber_, next_progress_check_);
    return r;
}

RunResult Engine::run(double t_end, int64_t collision_target, int64_t event_target) {
    // A count that kicks will not bring closer is watched (kQuietSpan): no
    // drive, or kicks that change no relative velocity and do not count.
    constexpr int64_t kNone = std::numeric_limits<int64_t>::max();
    const bool kicks_help = p_.drive.kind != DriveKind::None && (p_.drive.amplitude > 0.0 || event_target != kNone);
    const bool counted = collision_target != kNone || event_target != kNone;
    quiet_watch_ = counted && !kicks_help;
    next_progress_check_ = counters_.collisions + counters_.cell_crossings + kQuietCheck;
    next_bookkeeping_ = std::min(next_renumber_, next_progress_check_);
    quiet_collisions_ = counters_.collisions;
    quiet_since_ = now_;
    progress_time_ = now_;
    progress_crossings_ = counters_.cell_crossings;
    // Observers cannot be added during a run, and the scene's tracking
    // changes only between runs: decided once here.
    collision_extras_ = (again_with_.empty() ? 0u : kTrackRepeats) |
                        (sink_ && sink_->wants_collision_details() ? kBuildDetails : 0u);
    if (non_finite_) return RunResult::NotFinite;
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
            const int32_t i = next.disk;
            prefetch_disk(next.after);
            now_ = t_internal;
            if (pending_[i].is_crossing()) {
                process_crossing(i, t_internal);
            } else {
                if (collapsing(t_internal)) {
                    if (sink_) sink_->flush();
                    return RunResult::Collapse;
                }
                process_collision(i, t_internal, control);
            }
            if (counters_.collisions + counters_.cell_crossings >= next_bookkeeping_) {
                const RunResult r = bookkeeping();
                if (r != RunResult::Done && control == Control::Continue) {
                    if (sink_) sink_->flush();
                    return r;
                }
            }
        } else {
            if (!process_kick(control)) {
                non_finite_ = true;
                if (sink_) sink_->flush();
                return RunResult::NotFinite;
            }
            // Kicks of dV = 0 and a collision count: the kicks themselves are
            // what repeats for ever when nothing moves.
            if (quiet_watch_ && control == Control::Continue) {
                const RunResult r = check_progress();
                if (r == RunResult::NoEvents || r == RunResult::NotFinite) {
                    if (sink_) sink_->flush();
                    return r;
                }
            }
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

Engine::Check Engine::check() const {
    // Invariant: every event due at or before now_ has been processed, so a
    // disk's synchronised position lies in the cell it is filed in (up to
    // round-off), and that cell lies in the box. Listed, the cells are not
    // kept (so not checked), and every pair closer than sigma is listed.
    Check out;
    const double tol = 1e-9 * p_.box_length;
    const double cs = grid_.cell_size();
    for (int32_t i = 0; i < p_.n; ++i) {
        const Vec r = position_at_slot(i);
        if (!all_finite(r) || !all_finite(m_[i].v)) {
            out.finite = false;
            out.message = "disk " + std::to_string(id_of_[i]) + " has a non-finite position or velocity";
            return out;
        }
        for (int d = 0; d < kDim && !listed_; ++d) {
            const double lo = grid_.coord(i)[d] * cs;
            if (r[d] < lo - tol || r[d] > lo + cs + tol) {
                out.inside = false;
                out.message = "disk " + std::to_string(id_of_[i]) + " has left its cell (coordinate " +
                              std::to_string(d) + " = " + std::to_string(r[d]) + ")";
                return out;
            }
        }
    }
    const auto overlap = [&](const Vec& dr) {
        const double d2 = norm2(dr);
        if (d2 < sigma2_) {
            const double ov = 1.0 - std::sqrt(d2) / p_.diameter;
            if (ov > out.worst_overlap) out.worst_overlap = ov;
        }
    };
    if (listed_) {
        for (const NearPair& q : near_) {
            const Vec d = position_at_slot(q.j) - position_at_slot(q.i);
            overlap(d + near_shift(d));
        }
        return out;
    }
    for (int32_t i = 0; i < p_.n; ++i) {
        const Vec ri = position_at_slot(i);
        grid_.for_each_neighbour(grid_.coord(i), [&](int32_t j, const Vec& shift) {
            if (j <= i) return;
            overlap(position_at_slot(j) + shift - ri);
        });
    }
    return out;
}

}  // namespace gg
