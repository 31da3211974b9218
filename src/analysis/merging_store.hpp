// SPDX-License-Identifier: GPL-3.0-or-later
// A time series in bounded memory: at most `capacity` entries, each the sum
// of `stride` consecutive samples. When the entries reach the capacity,
// neighbours are summed in pairs and the stride doubles, so the series
// always covers every sample so far, at a spacing that grows with the run,
// and blocks of entries stay equally weighted (block errors remain valid).
// The newest stride - 1 samples at most wait in a pending sum.
//
// An Entry is an array of doubles (std::array or std::vector of a fixed
// width). add() has the strong guarantee: if it throws std::bad_alloc, the
// store is as it was.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "analysis/growth.hpp"

namespace gg::analysis {

template <class Entry>
class MergingStore {
public:
    // capacity >= 2; zero: an entry of the right width holding zeros.
    MergingStore(int64_t capacity, const Entry& zero) : capacity_(capacity), zero_(zero), pending_(zero) {}

    void add(const Entry& sample) {
        Entry next = pending_;
        for (std::size_t q = 0; q < next.size(); ++q) next[q] += sample[q];
        if (pending_samples_ + 1 < stride_) {
            pending_ = next;
            ++pending_samples_;
            return;
        }
        make_room(entries_, 1);
        entries_.push_back(std::move(next));  // cannot throw: room made, nothing copied
        pending_ = zero_;                     // same width: no allocation
        pending_samples_ = 0;
        if (static_cast<int64_t>(entries_.size()) < capacity_) return;
        // In place, without allocating: entry i takes the sum of 2i and
        // 2i + 1 (moved down; every index moved from is written or dropped).
        const std::size_t half = entries_.size() / 2;
        for (std::size_t i = 0; i < half; ++i) {
            Entry& a = entries_[2 * i];
            for (std::size_t q = 0; q < a.size(); ++q) a[q] += entries_[2 * i + 1][q];
            if (i > 0) entries_[i] = std::move(a);
        }
        // An odd last entry becomes the start of the next, doubled, one.
        if (entries_.size() % 2 == 1) {
            pending_ = entries_.back();
            pending_samples_ = stride_;
        }
        entries_.resize(half);
        stride_ *= 2;
    }

    void clear() {
        entries_.clear();
        pending_ = zero_;
        pending_samples_ = 0;
        stride_ = 1;
    }

    // Whole entries in time order, each the sum of stride() samples.
    const std::vector<Entry>& entries() const { return entries_; }
    int64_t stride() const { return stride_; }

private:
    int64_t capacity_;
    Entry zero_;
    std::vector<Entry> entries_;
    Entry pending_;
    int64_t pending_samples_ = 0;
    int64_t stride_ = 1;
};

}  // namespace gg::analysis
