// SPDX-License-Identifier: GPL-3.0-or-later
// The counting sorts of a near list's build (NearList::sort_into_bins and
// NearList::derive_partners) over a pool of threads, giving the serial
// arrays bit for bit (parallel/split_sort.hpp: each task owns a range of
// the keys, rows of bins or disks, and reads all the input, 4 bytes a disk
// or 8 a pair).
#include <algorithm>

#include "common/inline.hpp"
#include "engine/near_list.hpp"
#include "parallel/split_sort.hpp"
#include "parallel/thread_pool.hpp"

namespace gg {

using namespace split_sort;

// sort_into_bins over the pool: the wrap and each disk's bin over ranges of
// disks, then the count and the placing over ranges of rows of bins.
void NearList::sort_into_bins_split(Motion* m, int32_t bins, ThreadPool& pool) {
    const double per = bins / length_;
    const int tasks = pool.size();
    const int64_t keys = int64_t{bins} * bins;
    bin_start_.resize(static_cast<size_t>(keys) + 1);
    bin_start_[0] = 0;
    bin_of_.resize(static_cast<size_t>(n_));
    binned_.resize(static_cast<size_t>(n_));
    binned_r_.resize(static_cast<size_t>(n_));
    pool.run([&](int t) {
        const KeyRange d = key_range(n_, t, tasks);
        for (int32_t k = d.lo; k < d.hi; ++k) {
            Vec& r = m[k].r;
            int32_t c[kDim];
            for (int a = 0; a < kDim; ++a) {
                r[a] = wrap_coordinate(r[a], length_);
                c[a] = std::min(bins - 1, static_cast<int32_t>(r[a] * per));
            }
            bin_of_[static_cast<size_t>(k)] = c[1] * bins + c[0];
        }
    });
    std::vector<int32_t> totals(static_cast<size_t>(tasks));
    int32_t* const start = bin_start_.data();
    const int32_t* const bin_of = bin_of_.data();
    pool.run([&](int t) {
        const KeyRange r = key_range(keys, t, tasks, bins);
        std::fill(start + r.lo + 1, start + r.hi + 1, 0);
        for (int32_t k = 0; k < n_; ++k) {
            const int32_t b = bin_of[k];
            if (b >= r.lo && b < r.hi) ++start[b + 1];
        }
        totals[static_cast<size_t>(t)] = running_sum(start, r);
    });
    const std::vector<int32_t> first = offsets(totals);
    pool.run([&](int t) {
        const KeyRange r = key_range(keys, t, tasks, bins);
        std::vector<int32_t> fill;
        place_range(start, r, first[static_cast<size_t>(t)], fill);
        for (int32_t k = 0; k < n_; ++k) {
            const int32_t b = bin_of[k];
            if (b < r.lo || b >= r.hi) continue;
            const size_t at = static_cast<size_t>(fill[static_cast<size_t>(b - r.lo)]++);
            binned_[at] = k;
            binned_r_[at] = m[k].r;
        }
    });
}

// derive_partners over the pool, over ranges of disks.
void NearList::derive_partners_split(ThreadPool& pool) {
    const int tasks = pool.size();
    start_.resize(static_cast<size_t>(n_) + 1);
    start_[0] = 0;
    adj_.resize(2 * pairs_.size());
    std::vector<int32_t> totals(static_cast<size_t>(tasks));
    int32_t* const start = start_.data();
    const Pair* const pairs = pairs_.data();
    const size_t count = pairs_.size();
    pool.run([&](int t) {
        const KeyRange r = key_range(n_, t, tasks);
        std::fill(start + r.lo + 1, start + r.hi + 1, 0);
        for (size_t k = 0; k < count; ++k) {
            const Pair q = pairs[k];
            if (q.i >= r.lo && q.i < r.hi) ++start[q.i + 1];
            if (q.j >= r.lo && q.j < r.hi) ++start[q.j + 1];
        }
        totals[static_cast<size_t>(t)] = running_sum(start, r);
    });
    const std::vector<int32_t> first = offsets(totals);
    int32_t* const adj = adj_.data();
    pool.run([&](int t) {
        const KeyRange r = key_range(n_, t, tasks);
        std::vector<int32_t> fill;
        place_range(start, r, first[static_cast<size_t>(t)], fill);
        for (size_t k = 0; k < count; ++k) {
            const Pair q = pairs[k];
            if (q.i >= r.lo && q.i < r.hi) adj[fill[static_cast<size_t>(q.i - r.lo)]++] = q.j;
            if (q.j >= r.lo && q.j < r.hi) adj[fill[static_cast<size_t>(q.j - r.lo)]++] = q.i;
        }
    });
}

}  // namespace gg
