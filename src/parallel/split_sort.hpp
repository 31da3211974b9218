// SPDX-License-Identifier: GPL-3.0-or-later
// A stable counting sort over a pool of threads that gives the serial sort's
// arrays bit for bit (the near list's bins, the engine's renumbering). Each
// task owns a range of the keys and reads all the input in its serial order,
// counting and placing only its own keys: within a key the order stays the
// input's, as in the serial sort, and the tasks' ranges are joined by one
// serial sum of their counts. A task skips the blocks of the input that hold
// none of its keys (Spans): nearly sorted inputs split; an input in no
// order has every task read all of it (4 bytes an item, twice).
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace gg {

class ThreadPool;

namespace split_sort {

// Keys [lo, hi) of task t of `tasks` over `keys`, in whole units of `unit`
// keys (the last range takes the rest).
struct KeyRange {
    int32_t lo, hi;
};
KeyRange key_range(int64_t keys, int t, int tasks, int64_t unit = 1);

// start[lo + 1 .. hi] holds the counts of keys lo .. hi - 1: their running
// sum within the range; returns the range's total.
int32_t running_sum(int32_t* start, KeyRange r);

// Adds the ranges before t to start[lo + 1 .. hi]; `fill` gets each key's
// first place (key lo's is `offset`, start[lo] being the task before's).
void place_range(int32_t* start, KeyRange r, int32_t offset, std::vector<int32_t>& fill);

// Every task's first place: the totals before it.
std::vector<int32_t> offsets(const std::vector<int32_t>& totals);

// The least and the greatest key of each block of kBlock items, so that a
// task visits only the blocks that hold some of its keys. Inputs nearly in
// key order (disks stored in cell order, pairs listed bin by bin) then cost
// each task about its share, not the whole input.
struct Spans {
    static constexpr int64_t kBlock = 1024;
    std::vector<int32_t> lo, hi;
    int64_t items = 0;

    void resize(int64_t n) {
        items = n;
        lo.resize(static_cast<size_t>((n + kBlock - 1) / kBlock));
        hi.resize(lo.size());
    }
    int64_t blocks() const { return static_cast<int64_t>(lo.size()); }
    // Blocks [b0, b1): keys_of(item, note) calls note(key) for each key of
    // the item.
    template <class KeysOf>
    void summarise(int64_t b0, int64_t b1, KeysOf&& keys_of) {
        for (int64_t b = b0; b < b1; ++b) {
            int32_t least = std::numeric_limits<int32_t>::max(), most = std::numeric_limits<int32_t>::min();
            const int64_t end = std::min(items, (b + 1) * kBlock);
            for (int64_t k = b * kBlock; k < end; ++k)
                keys_of(k, [&](int32_t key) {
                    least = key < least ? key : least;
                    most = key > most ? key : most;
                });
            lo[static_cast<size_t>(b)] = least;
            hi[static_cast<size_t>(b)] = most;
        }
    }
    // f(item) for every item, in order, of the blocks with keys in r.
    template <class F>
    void for_items(KeyRange r, F&& f) const {
        for (int64_t b = 0; b < blocks(); ++b) {
            if (hi[static_cast<size_t>(b)] < r.lo || lo[static_cast<size_t>(b)] >= r.hi) continue;
            const int64_t end = std::min(items, (b + 1) * kBlock);
            for (int64_t k = b * kBlock; k < end; ++k) f(k);
        }
    }
};

}  // namespace split_sort

// Sorts the items 0 .. n - 1 by key[item] (each in [0, keys)), stably,
// where `spans` summarises the n items' keys (the caller's pass that forms
// them does it): start (keys + 1 entries) gets each key's first place and
// start[keys] = n, order[place] the item placed there (n entries, owned by
// the caller). Keys are split among the tasks in whole units of `unit`.
void split_counting_sort(const int32_t* key, int32_t keys, ThreadPool& pool, std::vector<int32_t>& start, int32_t* order,
                         const split_sort::Spans& spans, int64_t unit = 1);

}  // namespace gg
