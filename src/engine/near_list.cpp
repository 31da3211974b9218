// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/near_list.hpp"

#include <algorithm>
#include <cmath>

#include "common/inline.hpp"
#include "parallel/thread_pool.hpp"

namespace gg {

namespace {

// The four bins of the half of a 3 x 3 block ahead of a bin, in the order
// the scan visits them: (+1, 0), (-1, +1), (0, +1), (+1, +1).
constexpr int32_t kAhead[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};

// The bins ahead of bin (bx, by) of a grid of bins x bins over a box of side
// L: each one's range [from, to) in the binned order and the periodic shift
// of its disks (nonzero only where the block wraps around the box).
struct Ahead {
    int32_t from[4], to[4];
    Vec shift[4];
};

GG_ALWAYS_INLINE Ahead ahead_of(int32_t bx, int32_t by, int32_t bins, double L, const int32_t* start) {
    Ahead a;
    for (int o = 0; o < 4; ++o) {
        int32_t x = bx + kAhead[o][0], y = by + kAhead[o][1];
        a.shift[o] = Vec{};
        if (x < 0) {
            x += bins;
            a.shift[o][0] = -L;
        } else if (x >= bins) {
            x -= bins;
            a.shift[o][0] = L;
        }
        if (y >= bins) {
            y -= bins;
            a.shift[o][1] = L;
        }
        a.from[o] = start[y * bins + x];
        a.to[o] = start[y * bins + x + 1];
    }
    return a;
}

}  // namespace

NearList::NearList(int32_t n, double box_length, double diameter, bool enabled, double cap_scale,
                   double bin_scale)
    : n_(n),
      length_(box_length),
      diameter_(diameter),
      area_fraction_(kPi * n * diameter * diameter / (4.0 * box_length * box_length)),
      enabled_(enabled),
      cap_scale_(cap_scale),
      bin_scale_(bin_scale) {}

// Of kNearSkins, the one of least cost per disk and kick: pairs per disk
// 2 phi ((1 + s)^2 - 1), each tested at every kick, plus kNearBuildCost and
// a test of each pair once per build, spread over the kicks a list of skin s
// lasts, (0.4995 s - 2 travel) / travel; among the skins that hold for the
// coming window with room to spare (covers() for disks twice as fast) and
// leave at least 3 bins a side (bins_per_side). The flow's share and
// gravity's (drift() over the window, in diameters) join each skin's travel.
double NearList::choose_skin(double travel0, double span) const {
    const double room = length_ / diameter_;

    double best = 0.0, best_cost = std::numeric_limits<double>::infinity();
    for (const double s : kNearSkins) {
        const double travel = travel0 + drift(s * diameter_, span) * span / diameter_;
        if (!(0.4995 * s > 2.0 * travel) || room < 3.0 * (1.0 + s)) continue;
        const double pairs = 2.0 * area_fraction_ * ((1.0 + s) * (1.0 + s) - 1.0);
        const double kicks = travel > 0.0 ? (0.4995 * s - 2.0 * travel) / travel : std::numeric_limits<double>::infinity();
        const double cost = pairs + (kNearBuildCost + pairs) / std::max(1.0, kicks);
        if (cost < best_cost) {
            best_cost = cost;
            best = s;
        }
    }
    return best * diameter_;
}

// Bins at least the cut wide, at least 3 a side (choose_skin keeps room for
// them), so that the half block never meets a bin twice; and no more than
// about 2 N bins in all, wider than the cut where the box is large for its
// disks (else a few disks in a wide box would sweep millions of empty bins).
int32_t NearList::bins_per_side(double cut) const {
    const int32_t most = static_cast<int32_t>(std::min(length_ / cut, 1e6));
    return std::min(most, std::max<int32_t>(3, static_cast<int32_t>(std::sqrt(2.0 * n_) * bin_scale_)));
}

void NearList::build(Motion* m, double skin, ThreadPool* pool, double delta) {
    bounds_.skin = skin;
    const double cut = diameter_ + skin;
    const int32_t bins = bins_per_side(cut);
    if (sheared_) {
        sort_into_bins(m, bins);
        list_pairs(bins, cut * cut);
        list_sheared_pairs(bins, cut * cut, delta);
        derive_partners();
    } else if (pool && pool->size() > 1 && bins >= 2 * pool->size()) {
        sort_into_bins_split(m, bins, *pool);
        list_pairs_split(bins, cut * cut, *pool);
        if (walled_[0] || walled_[1]) drop_walled_images();
        derive_partners_split(*pool);
    } else {
        sort_into_bins(m, bins);
        list_pairs(bins, cut * cut);
        if (walled_[0] || walled_[1]) drop_walled_images();
        derive_partners();
    }
    in_use_ = true;
    bounds_.reach = 0.0;
}

// Wraps every position, and counting-sorts the disks by bin: bin_start_,
// bin_of_, binned_ and binned_r_.
void NearList::sort_into_bins(Motion* m, int32_t bins) {
    const double per = bins / length_;
    const size_t n = static_cast<size_t>(n_);
    bin_start_.assign(static_cast<size_t>(bins) * bins + 1, 0);
    bin_of_.resize(n);
    for (size_t k = 0; k < n; ++k) {
        Vec& r = m[k].r;
        int32_t c[kDim];
        for (int d = 0; d < kDim; ++d) {
            r[d] = wrap_coordinate(r[d], length_);
            c[d] = std::min(bins - 1, static_cast<int32_t>(r[d] * per));
        }
        bin_of_[k] = c[1] * bins + c[0];
        ++bin_start_[static_cast<size_t>(bin_of_[k]) + 1];
    }
    for (size_t b = 0; b + 1 < bin_start_.size(); ++b) bin_start_[b + 1] += bin_start_[b];
    binned_.resize(n);
    binned_r_.resize(n);
    std::vector<int32_t> fill(bin_start_.begin(), bin_start_.end() - 1);
    for (size_t k = 0; k < n; ++k) {
        const size_t at = static_cast<size_t>(fill[static_cast<size_t>(bin_of_[k])]++);
        binned_[at] = static_cast<int32_t>(k);
        binned_r_[at] = m[k].r;
    }
}

// Bin by bin, from each disk (in bin order, positions from binned_r_,
// contiguous): the disks after it in its bin, then those of the half of its
// 3 x 3 block ahead of it, each with the periodic shift of its bin. For
// pairs closer than the cut that shift is the nearest image's. Every
// candidate is written and the count advanced by the test's outcome: no
// branch on it. Lower slot first (and the image from it): the contact time
// of a pair across the box edge depends in its last bits on the order.
// Rows [row0, row1) of bins into out_pairs and out_images from `count` on
// (advanced; the vectors may be longer than count).
GG_ALWAYS_INLINE void NearList::list_rows(int32_t row0, int32_t row1, int32_t bins, double cut2,
                                          std::vector<Pair>& out_pairs, std::vector<Vec>& out_images,
                                          size_t& count) const {
    const Vec* const rb = binned_r_.data();
    const int32_t* const id = binned_.data();
    const int32_t* const start = bin_start_.data();
    for (int32_t by = row0; by < row1; ++by) {
        // The row above (wrapped), whose bins bx - 1 .. bx + 1 are one run
        // of binned_ away from the box's left and right edges.
        const int32_t above = (by + 1 < bins ? by + 1 : 0) * bins;
        Vec up{};
        up[1] = by + 1 < bins ? 0.0 : length_;
        for (int32_t bx = 0; bx < bins; ++bx) {
            const int32_t b = by * bins + bx;
            const int32_t s0 = start[b], s1 = start[b + 1];
            if (s0 == s1) continue;
            const bool inner = bx > 0 && bx + 1 < bins;
            Ahead a;
            if (inner) {
                a.to[0] = start[b + 2];
                a.from[1] = start[above + bx - 1];
                a.to[3] = start[above + bx + 2];
                a.shift[2] = up;
            } else {
                a = ahead_of(bx, by, bins, length_, start);
            }
            const size_t ahead = inner ? static_cast<size_t>(a.to[0] - s1) + static_cast<size_t>(a.to[3] - a.from[1])
                                       : static_cast<size_t>(a.to[0] - a.from[0]) + static_cast<size_t>(a.to[1] - a.from[1]) +
                                             static_cast<size_t>(a.to[2] - a.from[2]) + static_cast<size_t>(a.to[3] - a.from[3]);
            const size_t here = static_cast<size_t>(s1 - s0);
            const size_t need = here * (here - 1) / 2 + here * ahead;
            // Room for every candidate past the pairs so far (grown within
            // a capacity kept from list to list: only what grows is filled).
            if (out_pairs.size() < count + need) {
                if (out_pairs.capacity() < count + need) {
                    out_pairs.reserve(2 * (count + need));
                    out_images.reserve(2 * (count + need));
                }
                out_pairs.resize(count + need);
                out_images.resize(count + need);
            }
            Pair* const pairs = out_pairs.data();
            Vec* const images = out_images.data();
            // Away from the box's left and right edges, the rest of the bin
            // and the next bin are one run of binned_, and so are the three
            // bins of the row above: two loops, not five (their exits are
            // what mispredicts), and no periodic shift along x.
            for (int32_t at = s0; at < s1; ++at) {
                const int32_t i = id[at];
                const Vec ri = rb[at];
                const auto test = [&](int32_t k, const Vec& s) GG_ALWAYS_INLINE_LAMBDA {
                    const int32_t j = id[k];
                    const Vec d = rb[k] - ri;
                    const bool in = norm2(d + s) < cut2;
                    const bool lower = i < j;
                    pairs[count] = lower ? Pair{i, j} : Pair{j, i};
                    images[count] = lower ? s : Vec{} - s;
                    count += in ? 1 : 0;
                };
                if (inner) {
                    for (int32_t k = at + 1; k < a.to[0]; ++k) test(k, Vec{});
                    for (int32_t k = a.from[1]; k < a.to[3]; ++k) test(k, a.shift[2]);
                } else {
                    for (int32_t k = at + 1; k < s1; ++k) test(k, Vec{});
                    for (int o = 0; o < 4; ++o)
                        for (int32_t k = a.from[o]; k < a.to[o]; ++k) test(k, a.shift[o]);
                }
            }
        }
    }
}

void NearList::list_pairs(int32_t bins, double cut2) {
    size_t count = 0;
    list_rows(0, bins, bins, cut2, pairs_, images_, count);
    pairs_.resize(count);
    images_.resize(count);
}

// list_pairs over ranges of rows of bins on the pool, each into its own
// vectors, then concatenated in row order (each task copying its own): the
// serial scan's list.
void NearList::list_pairs_split(int32_t bins, double cut2, ThreadPool& pool) {
    const int tasks = pool.size();
    part_pairs_.resize(static_cast<size_t>(tasks));
    part_images_.resize(static_cast<size_t>(tasks));
    std::vector<size_t> counts(static_cast<size_t>(tasks), 0);
    pool.run([&](int t) {
        const size_t k = static_cast<size_t>(t);
        const int32_t r0 = static_cast<int32_t>(int64_t{bins} * t / tasks);
        const int32_t r1 = static_cast<int32_t>(int64_t{bins} * (t + 1) / tasks);
        size_t count = 0;
        list_rows(r0, r1, bins, cut2, part_pairs_[k], part_images_[k], count);
        counts[k] = count;
    });
    std::vector<size_t> at(static_cast<size_t>(tasks) + 1, 0);
    for (size_t k = 0; k < counts.size(); ++k) at[k + 1] = at[k] + counts[k];
    pairs_.resize(at.back());
    images_.resize(at.back());
    pool.run([&](int t) {
        const size_t k = static_cast<size_t>(t);
        std::copy_n(part_pairs_[k].begin(), counts[k], pairs_.begin() + static_cast<std::ptrdiff_t>(at[k]));
        std::copy_n(part_images_[k].begin(), counts[k], images_.begin() + static_cast<std::ptrdiff_t>(at[k]));
    });
}

// Between walls: the scan's pairs at an image across a walled axis removed
// (the cell grid has none), the rest kept in their order. The scan itself
// stays the periodic scenes' own.
void NearList::drop_walled_images() {
    size_t kept = 0;
    for (size_t k = 0; k < pairs_.size(); ++k) {
        const Vec& s = images_[k];
        if ((walled_[0] && s[0] != 0.0) || (walled_[1] && s[1] != 0.0)) continue;
        pairs_[kept] = pairs_[k];
        images_[kept] = s;
        ++kept;
    }
    pairs_.resize(kept);
    images_.resize(kept);
}

// Sheared: the periodic scan's pairs across y = 0 are not the box's (its
// images above slide by delta along x); they are dropped, and the pairs
// between the top row of bins and the images of the bottom row at
// (delta, L) listed instead, every disk of the one against every disk of
// the other (bins are at least the cut high, so no pair closer than it
// across the boundary lies elsewhere). About N / 2 tests: (N / bins)^2
// with bins^2 >= N / 2, where the box has room for them (bins_per_side).
// The image stored is the one nearest now; the engine forms each pair's
// image afresh from the offset at the time it needs it.
void NearList::list_sheared_pairs(int32_t bins, double cut2, double delta) {
    size_t kept = 0;
    for (size_t k = 0; k < pairs_.size(); ++k) {
        if (images_[k][1] != 0.0) continue;
        pairs_[kept] = pairs_[k];
        images_[kept] = images_[k];
        ++kept;
    }
    pairs_.resize(kept);
    images_.resize(kept);
    const int32_t* const start = bin_start_.data();
    const int32_t top0 = start[(bins - 1) * bins], top1 = start[bins * bins];
    const int32_t bottom0 = start[0], bottom1 = start[bins];
    for (int32_t a = top0; a < top1; ++a) {
        const int32_t i = binned_[static_cast<size_t>(a)];
        const Vec ri = binned_r_[static_cast<size_t>(a)];
        for (int32_t b = bottom0; b < bottom1; ++b) {
            const int32_t j = binned_[static_cast<size_t>(b)];
            Vec s;
            s[1] = length_;
            const double dx = binned_r_[static_cast<size_t>(b)][0] + delta - ri[0];
            s[0] = delta - length_ * std::nearbyint(dx / length_);
            if (!(norm2(binned_r_[static_cast<size_t>(b)] + s - ri) < cut2)) continue;
            const bool lower = i < j;
            pairs_.push_back(lower ? Pair{i, j} : Pair{j, i});
            images_.push_back(lower ? s : Vec{} - s);
        }
    }
}

// Each disk's partners (start_, adj_), by a counting sort of the pairs.
void NearList::derive_partners() {
    const size_t n = static_cast<size_t>(n_);
    start_.assign(n + 1, 0);
    for (const Pair& q : pairs_) {
        ++start_[static_cast<size_t>(q.i) + 1];
        ++start_[static_cast<size_t>(q.j) + 1];
    }
    for (size_t k = 0; k < n; ++k) start_[k + 1] += start_[k];
    adj_.resize(2 * pairs_.size());
    std::vector<int32_t> fill(start_.begin(), start_.end() - 1);
    for (const Pair& q : pairs_) {
        adj_[static_cast<size_t>(fill[static_cast<size_t>(q.i)]++)] = q.j;
        adj_[static_cast<size_t>(fill[static_cast<size_t>(q.j)]++)] = q.i;
    }
}

// A build on a wrapped copy lists the pairs closer than the cut now (the
// records at the last kick), a superset of what can meet while the list
// holds by the saved bounds, which count the travel since the original
// build. The images are then those of the records as they are (nearest
// for a pair within the cut).
void NearList::restore(const Motion* m, const Bounds& bounds, double since, double delta) {
    std::vector<Motion> wrapped(m, m + n_);
    build(wrapped.data(), bounds.skin, nullptr, delta);
    bounds_ = bounds;
    since_ = since;
    if (sheared_) return;  // the engine forms the sheared images itself
    for (size_t k = 0; k < pairs_.size(); ++k)
        images_[k] = nearest_shift(m[static_cast<size_t>(pairs_[k].j)].r - m[static_cast<size_t>(pairs_[k].i)].r);
}

}  // namespace gg
