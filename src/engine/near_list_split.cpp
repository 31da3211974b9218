// SPDX-License-Identifier: GPL-3.0-or-later
// The counting sorts of a near list's build (NearList::sort_into_bins and
// NearList::derive_partners) over a pool of threads, giving the serial
// arrays bit for bit (parallel/split_sort.hpp: each task owns a range of
// the keys, rows of bins or disks, and reads the blocks of the input, 4
// bytes a disk or 8 a pair, that hold some of them).
#include <algorithm>

#include "common/inline.hpp"
#include "engine/near_list.hpp"
#include "parallel/split_sort.hpp"
#include "parallel/thread_pool.hpp"

namespace gg {

using namespace split_sort;

// sort_into_bins over the pool: the wrap and each disk's bin over ranges of
// disks, the counting sort over ranges of rows of bins (each task visiting
// the blocks of disks with bins in its rows; the disks are stored in cell
// order: about its share), then the binned positions.
void NearList::sort_into_bins_split(Motion* m, int32_t bins, ThreadPool& pool) {
    const double per = bins / length_;
    const int tasks = pool.size();
    const int64_t keys = int64_t{bins} * bins;
    bin_of_.resize(static_cast<size_t>(n_));
    binned_.resize(static_cast<size_t>(n_));
    binned_r_.resize(static_cast<size_t>(n_));
    spans_.resize(n_);
    int32_t* const bin_of = bin_of_.data();
    pool.run([&](int t) {
        const KeyRange blocks = key_range(spans_.blocks(), t, tasks);
        const int64_t end = std::min<int64_t>(n_, blocks.hi * Spans::kBlock);
        for (int64_t k = blocks.lo * Spans::kBlock; k < end; ++k) {
            Vec& r = m[k].r;
            int32_t c[kDim];
            for (int a = 0; a < kDim; ++a) {
                r[a] = wrap_coordinate(r[a], length_);
                c[a] = std::min(bins - 1, static_cast<int32_t>(r[a] * per));
            }
            bin_of[k] = c[1] * bins + c[0];
        }
        spans_.summarise(blocks.lo, blocks.hi, [&](int64_t k, auto&& note) { note(bin_of[k]); });
    });
    split_counting_sort(bin_of, static_cast<int32_t>(keys), pool, bin_start_, binned_.data(), spans_, bins);
    pool.run([&](int t) {
        const KeyRange r = key_range(n_, t, tasks);
        for (int32_t at = r.lo; at < r.hi; ++at) binned_r_[static_cast<size_t>(at)] = m[binned_[static_cast<size_t>(at)]].r;
    });
}

// derive_partners over the pool, over ranges of disks, each task visiting
// the blocks of pairs that name its disks (pairs are listed bin by bin).
void NearList::derive_partners_split(ThreadPool& pool) {
    const int tasks = pool.size();
    start_.resize(static_cast<size_t>(n_) + 1);
    start_[0] = 0;
    adj_.resize(2 * pairs_.size());
    std::vector<int32_t> totals(static_cast<size_t>(tasks));
    int32_t* const start = start_.data();
    const Pair* const pairs = pairs_.data();
    spans_.resize(static_cast<int64_t>(pairs_.size()));
    pool.run([&](int t) {
        const KeyRange blocks = key_range(spans_.blocks(), t, tasks);
        spans_.summarise(blocks.lo, blocks.hi, [&](int64_t k, auto&& note) {
            note(pairs[k].i);
            note(pairs[k].j);
        });
    });
    pool.run([&](int t) {
        const KeyRange r = key_range(n_, t, tasks);
        std::fill(start + r.lo + 1, start + r.hi + 1, 0);
        spans_.for_items(r, [&](int64_t k) {
            const Pair q = pairs[k];
            if (q.i >= r.lo && q.i < r.hi) ++start[q.i + 1];
            if (q.j >= r.lo && q.j < r.hi) ++start[q.j + 1];
        });
        totals[static_cast<size_t>(t)] = running_sum(start, r);
    });
    const std::vector<int32_t> first = offsets(totals);
    int32_t* const adj = adj_.data();
    pool.run([&](int t) {
        const KeyRange r = key_range(n_, t, tasks);
        std::vector<int32_t> fill;
        place_range(start, r, first[static_cast<size_t>(t)], fill);
        spans_.for_items(r, [&](int64_t k) {
            const Pair q = pairs[k];
            if (q.i >= r.lo && q.i < r.hi) adj[fill[static_cast<size_t>(q.i - r.lo)]++] = q.j;
            if (q.j >= r.lo && q.j < r.hi) adj[fill[static_cast<size_t>(q.j - r.lo)]++] = q.i;
        });
    });
}

}  // namespace gg
