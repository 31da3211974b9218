// SPDX-License-Identifier: GPL-3.0-or-later
// A stable counting sort over a pool of threads that gives the serial sort's
// arrays bit for bit (the near list's bins, the engine's renumbering). Each
// task owns a range of the keys and reads all the input in its serial order,
// counting and placing only its own keys: within a key the order stays the
// input's, as in the serial sort, and the tasks' ranges are joined by one
// serial sum of their counts. Every task reads the whole input (4 bytes an
// item, twice), a cost that grows with the threads: meant for a few.
#pragma once

#include <cstdint>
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

}  // namespace split_sort

// Sorts the items 0 .. n - 1 by key[item] (each in [0, keys)), stably:
// start (keys + 1 entries) gets each key's first place and start[keys] = n,
// order[place] the item placed there (n entries, owned by the caller). Keys
// are split among the tasks in whole units of `unit`.
void split_counting_sort(const int32_t* key, int32_t n, int32_t keys, ThreadPool& pool, std::vector<int32_t>& start,
                         int32_t* order, int64_t unit = 1);

}  // namespace gg
