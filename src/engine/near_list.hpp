// SPDX-License-Identifier: GPL-3.0-or-later
// The near list of driven scenes (engine/engine.hpp, "The algorithm"): every
// pair of disks closer than sigma + skin when it was built, each with the
// periodic image at which it can meet, and each disk's partners. While it
// holds every pair that can meet before the next kick (covers), a kick
// tests only its pairs and a disk whose velocity changes is predicted
// against its partners only; the engine is then "listed". It changes how
// the engine finds collisions, never which.
//
// Why it holds: a pair not listed was at least sigma + skin apart at the
// build; every disk has since moved at most `reach` (the largest speed of
// each window between kicks times its length, summed), and moves at most
// speed x span more in the coming window if no disk gets faster than
// `speed` (the engine leaves the list when a collision makes one faster
// than too_fast allows); so the pair cannot close the gap while
// 2 (reach + speed span) < skin. Between fixed flat walls the same holds:
// a disk's displacement is at most its path's length, however it bounces,
// and only a rough wall can make it faster (noted as a collision's speed).
// Under gravity (set_acceleration) a disk's speed grows by at most |g| t
// in free flight: the records hold the velocities at the epoch, the last
// kick, so a speed noted from a record bounds the present one to within
// |g| span, which joins the speed in every bound below.
// In a Lees-Edwards box (set_shear) speeds are the velocities relative to
// the flow, c = v - u(y), and a pair's gap D changes at most at
// |c_i| + |c_j| + gamma_dot D (d(r_j - r_i)/dt = c_j - c_i + gamma_dot
// (y_j - y_i) e_x, at any image): while D <= sigma + skin, at most at
// 2 speed + 2 flow, flow = gamma_dot (sigma + skin) / 2, which joins the
// speed in every bound below (docs/shear.md, "The near list").
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "common/inline.hpp"
#include "common/prefetch.hpp"
#include "engine/motion.hpp"
#include "geometry/vec.hpp"
#include "parallel/split_sort.hpp"

namespace gg {

class ThreadPool;  // parallel/thread_pool.hpp

// The skins a list may have (in diameters), and what a build costs per disk
// in units of one pair test: the cost model of NearList::choose_skin
// (docs/performance.md, "The kick and the near list").
inline constexpr double kNearSkins[] = {0.2, 0.25, 0.3, 0.35, 0.4, 0.5, 0.6, 0.7, 0.85, 1.0, 1.2, 1.5, 2.0, 2.5, 3.0};
inline constexpr double kNearBuildCost = 8.0;
// How many pairs ahead of the one it tests a scan of the list requests both
// disks' records: the pairs come bin by bin, the records in the engine's
// cell order, so at large N each pair's two records are cache misses the
// hardware does not foresee. Measured (gg_bench_threads, N = 10^6, the
// scan after a kick on one thread): 6.4-6.5 ns per disk with none, 4.0-5.8
// with 8 ahead, 3.1-3.4 with 32, 2.2-2.5 with 64, 2.3-3.1 with 128 or 256;
// at N = 10^5, 2.3-2.5 with none and 2.1-2.2 with 16-64. Lists of fewer
// than kNearScanAheadFrom pairs (whose records stay in the caches) request
// nothing: there the requests were 3-6 % more instructions for the paper's
// N = 1024.
inline constexpr size_t kNearScanAhead = 64;
inline constexpr size_t kNearScanAheadFrom = size_t{1} << 15;

class NearList {
public:
    // Two disks by slot, the lower first.
    struct Pair {
        int32_t i, j;
    };
    // What a checkpoint keeps of a list in use (engine/engine_state.hpp): the
    // list itself is rebuilt, these decide when it is next rebuilt.
    struct Bounds {
        double skin = 0.0;    // a length
        double reach = 0.0;   // how far any disk may have moved since the build, up to the last kick
        double speed2 = 0.0;  // the largest squared speed of any disk since the last kick
    };

    // For n disks of diameter sigma in a box of side L. A list is used only
    // where `enabled` (driven scenes). cap_scale scales the speed a window
    // allows (too_fast); bin_scale the number of bins a build sorts the disks
    // into (the order of the pairs, never which). Both are 1 but in tests.
    NearList(int32_t n, double box_length, double diameter, bool enabled, double cap_scale = 1.0,
             double bin_scale = 1.0);

    // Walled axes (engine/boundary.hpp): no pair is listed at an image
    // across them (the cell grid's set_walls).
    void set_walls(bool x, bool y) {
        walled_[0] = x;
        walled_[1] = y;
    }
    // A Lees-Edwards box of shear rate gamma_dot: pairs across the sliding
    // boundary are listed at the images the offset puts them at (build's
    // delta), and the bounds count the flow's share of a pair's closing.
    void set_shear(double gamma_dot) {
        shear_rate_ = std::fabs(gamma_dot);
        sheared_ = gamma_dot != 0.0;
    }
    bool sheared() const { return sheared_; }
    // |g|: under gravity the speeds noted (the records', at the epoch) grow
    // by at most |g| span within a window.
    void set_acceleration(double g) { accel_ = g; }

    bool enabled() const { return enabled_; }
    bool in_use() const { return in_use_; }
    double skin() const { return bounds_.skin; }
    const Bounds& bounds() const { return bounds_; }

    // The skin of a new list for disks that travel at most `travel`
    // diameters over the coming window of `span`, by the cost model; 0 if
    // none holds.
    double choose_skin(double travel, double span) const;
    bool covers(double reach, double speed, double span, double skin) const {
        return 2.0 * (reach + (speed + drift(skin, span)) * span) < 0.999 * skin;
    }
    // In use and holding for a window of `span` while no disk is faster than `speed`.
    bool holds(double speed, double span) const { return in_use_ && covers(bounds_.reach, speed, span, bounds_.skin); }

    // Lists every pair of the n disks m[0 .. n) closer than sigma + skin,
    // after wrapping each position into the box (the disks stay where they
    // are; their records change by whole box lengths). Puts the list in use.
    // With a pool of several threads the sort into bins, the pair scan
    // (over rows of bins, its pairs concatenated in row order) and the
    // partner lists are split: the same list. Sheared, `delta` is the
    // sliding images' offset now (and the build is serial).
    void build(Motion* m, double skin, ThreadPool* pool = nullptr, double delta = 0.0);
    // The list the engine had, rebuilt from positions m (not wrapped, as the
    // records were at the last kick): in use with `bounds`, last kick at
    // `since` (sheared, the offset then is delta). Every pair that can meet
    // before the next rebuild is listed.
    void restore(const Motion* m, const Bounds& bounds, double since, double delta = 0.0);
    void leave() { in_use_ = false; }

    // The motion bounds. At a kick at time `now`, after which no disk is
    // faster than `speed`: the last window's travel joins the reach.
    void start_window(double now, double speed) {
        bounds_.reach += (std::sqrt(bounds_.speed2) + drift(bounds_.skin, now - since_)) * (now - since_);
        since_ = now;
        bounds_.speed2 = speed * speed;
    }
    // A collision gave a disk the squared speed v2.
    void note_speed2(double v2) { bounds_.speed2 = std::max(bounds_.speed2, v2); }
    // In use, for a window of `span` from the last kick: the largest speed a
    // collision may give a disk while the list still holds.
    void set_window(double span) {
        const double cap = cap_scale_ * (0.5 * 0.999 * bounds_.skin - bounds_.reach - drift(bounds_.skin, span) * span) / span;
        cap2_ = cap * cap;
    }
    bool too_fast(double v2) const { return v2 > cap2_; }

    // The pairs (lower slot first) and the shift to add to r_j for the
    // image at which each can meet.
    const std::vector<Pair>& pairs() const { return pairs_; }
    const std::vector<Vec>& images() const { return images_; }
    // Disk i's partners: [partners_begin(i), partners_end(i)).
    const int32_t* partners_begin(int32_t i) const { return adj_.data() + start_[static_cast<size_t>(i)]; }
    const int32_t* partners_end(int32_t i) const { return adj_.data() + start_[static_cast<size_t>(i) + 1]; }
    // The same as arrays: disk i's partners are partner_data()[partner_starts()[i] .. partner_starts()[i + 1]).
    const int32_t* partner_starts() const { return start_.data(); }
    const int32_t* partner_data() const { return adj_.data(); }
    // The periodic shift (0 or -+L per axis) that takes a difference of two
    // positions to its nearest image: positions inside the box, or (in use)
    // within half a skin of where they were wrapped into it. Along a walled
    // axis it is 0 for every listed pair with no test: listed partners stay
    // closer than sigma + 2 skin < L / 2 (choose_skin keeps L >= 3 (sigma + skin)).
    Vec nearest_shift(const Vec& d) const {
        const double half = 0.5 * length_;
        Vec s;
        for (int k = 0; k < kDim; ++k) s[k] = d[k] > half ? -length_ : (d[k] < -half ? length_ : 0.0);
        return s;
    }

private:
    // What joins the speed noted over a window of `span` in every bound:
    // the flow's share of a pair's closing, gamma_dot (sigma + skin) / 2,
    // and gravity's growth of a record's speed, |g| span (both 0 in the
    // paper's scenes, where the bounds are the speeds alone bit for bit).
    double drift(double skin, double span) const { return 0.5 * shear_rate_ * (diameter_ + skin) + accel_ * span; }
    int32_t bins_per_side(double cut) const;
    void list_sheared_pairs(int32_t bins, double cut2, double delta);
    void sort_into_bins(Motion* m, int32_t bins);
    void list_pairs(int32_t bins, double cut2);
    void list_pairs_split(int32_t bins, double cut2, ThreadPool& pool);
    void drop_walled_images();
    void list_rows(int32_t row0, int32_t row1, int32_t bins, double cut2, std::vector<Pair>& out_pairs,
                   std::vector<Vec>& out_images, size_t& count) const;
    void derive_partners();
    // The same over a pool (engine/near_list_split.cpp): the same arrays.
    void sort_into_bins_split(Motion* m, int32_t bins, ThreadPool& pool);
    void derive_partners_split(ThreadPool& pool);

    int32_t n_;
    double length_;
    double diameter_;
    double area_fraction_;
    bool enabled_;
    bool walled_[kDim] = {false, false};
    bool sheared_ = false;
    double shear_rate_ = 0.0;
    double accel_ = 0.0;
    double cap_scale_;
    double bin_scale_;
    bool in_use_ = false;
    Bounds bounds_;
    double since_ = 0.0;  // the time of the last kick
    double cap2_ = 0.0;
    std::vector<Pair> pairs_;
    std::vector<Vec> images_;
    std::vector<int32_t> start_;  // disk i's partners: adj_[start_[i] .. start_[i + 1])
    std::vector<int32_t> adj_;
    // The build's bins (kept for their storage): each bin's first entry in
    // binned_, each disk's bin, the disks by bin and their positions in
    // that order.
    std::vector<int32_t> bin_start_;
    std::vector<int32_t> bin_of_;
    std::vector<int32_t> binned_;
    std::vector<Vec> binned_r_;
    // A split scan's pairs and images per range of rows.
    split_sort::Spans spans_;  // the split sorts' scratch
    std::vector<std::vector<Pair>> part_pairs_;
    std::vector<std::vector<Vec>> part_images_;
};

// f(k) for the pairs k in [b, e) of a list of `total`, in order, each pair's
// records requested kNearScanAhead pairs before f reaches it where the list
// is long enough to need it.
template <class F>
GG_ALWAYS_INLINE void scan_pairs_ahead(const NearList::Pair* pairs, const Motion* m, size_t b, size_t e, size_t total,
                                       F&& f) {
    const bool ahead = total >= kNearScanAheadFrom;
    for (size_t k = b; k < e; ++k) {
        if (ahead && k + kNearScanAhead < e) {
            prefetch(&m[pairs[k + kNearScanAhead].i]);
            prefetch(&m[pairs[k + kNearScanAhead].j]);
        }
        f(k);
    }
}

}  // namespace gg
