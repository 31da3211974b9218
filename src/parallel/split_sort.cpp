// SPDX-License-Identifier: GPL-3.0-or-later
#include "parallel/split_sort.hpp"

#include <algorithm>

#include "parallel/thread_pool.hpp"

namespace gg {

namespace split_sort {

KeyRange key_range(int64_t keys, int t, int tasks, int64_t unit) {
    const int64_t units = keys / unit;
    const int64_t lo = units * t / tasks * unit, hi = t + 1 == tasks ? keys : units * (t + 1) / tasks * unit;
    return {static_cast<int32_t>(lo), static_cast<int32_t>(hi)};
}

int32_t running_sum(int32_t* start, KeyRange r) {
    for (int32_t k = r.lo + 1; k < r.hi; ++k) start[k + 1] += start[k];
    return r.hi > r.lo ? start[r.hi] : 0;
}

void place_range(int32_t* start, KeyRange r, int32_t offset, std::vector<int32_t>& fill) {
    fill.resize(static_cast<size_t>(r.hi - r.lo));
    for (int32_t k = r.lo; k < r.hi; ++k) {
        start[k + 1] += offset;
        fill[static_cast<size_t>(k - r.lo)] = k == r.lo ? offset : start[k];
    }
}

std::vector<int32_t> offsets(const std::vector<int32_t>& totals) {
    std::vector<int32_t> o(totals.size(), 0);
    for (size_t t = 1; t < totals.size(); ++t) o[t] = o[t - 1] + totals[t - 1];
    return o;
}

}  // namespace split_sort

void split_counting_sort(const int32_t* key, int32_t keys, ThreadPool& pool, std::vector<int32_t>& start, int32_t* order,
                         const split_sort::Spans& spans, int64_t unit) {
    using namespace split_sort;
    const int tasks = pool.size();
    start.resize(static_cast<size_t>(keys) + 1);
    start[0] = 0;
    int32_t* const s = start.data();
    std::vector<int32_t> totals(static_cast<size_t>(tasks));
    pool.run([&](int t) {
        const KeyRange r = key_range(keys, t, tasks, unit);
        std::fill(s + r.lo + 1, s + r.hi + 1, 0);
        spans.for_items(r, [&](int64_t k) {
            const int32_t b = key[k];
            if (b >= r.lo && b < r.hi) ++s[b + 1];
        });
        totals[static_cast<size_t>(t)] = running_sum(s, r);
    });
    const std::vector<int32_t> first = offsets(totals);
    pool.run([&](int t) {
        const KeyRange r = key_range(keys, t, tasks, unit);
        std::vector<int32_t> fill;
        place_range(s, r, first[static_cast<size_t>(t)], fill);
        spans.for_items(r, [&](int64_t k) {
            const int32_t b = key[k];
            if (b >= r.lo && b < r.hi) order[fill[static_cast<size_t>(b - r.lo)]++] = static_cast<int32_t>(k);
        });
    });
}

}  // namespace gg
