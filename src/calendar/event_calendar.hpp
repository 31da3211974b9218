// The event calendar: at most one pending event per disk, in an indexed
// binary min-heap ordered by (time, disk index). Updating a disk's event is
// O(log n) in place; nothing is ever deleted lazily here — staleness of a
// *partner* is detected by the engine with per-disk collision counters.
//
// In the driven regime the calendar holds only the few disks that have an
// event before the next kick, so it stays tiny; in a free gas it holds one
// entry per disk.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace gg {

class EventCalendar {
public:
    explicit EventCalendar(int64_t n = 0) : pos_(static_cast<size_t>(n), -1) {}

    bool empty() const { return heap_.empty(); }
    bool contains(int32_t i) const { return pos_[static_cast<size_t>(i)] >= 0; }
    int64_t size() const { return static_cast<int64_t>(heap_.size()); }
    int32_t top() const { return heap_.front().who; }
    double top_time() const {
        return heap_.empty() ? std::numeric_limits<double>::infinity() : heap_.front().time;
    }

    // Inserts or moves disk i's event to time t.
    void set(int32_t i, double t);
    // Removes disk i's event if it has one.
    void erase(int32_t i);
    void clear();

    template <class A, class Self>
    static void archive(A& a, Self& self) {
        a.field(self.heap_);
        a.field(self.pos_);
    }
    // After loading: a valid heap whose index matches its slots.
    bool consistent(int64_t n) const;

private:
    struct Slot {
        double time;
        int32_t who;
        int32_t padding = 0;  // explicit, so checkpoints hold no stray bytes
    };
    static bool before(const Slot& a, const Slot& b) {
        return a.time < b.time || (a.time == b.time && a.who < b.who);
    }
    void sift_up(size_t k);
    void sift_down(size_t k);
    void place(size_t k, const Slot& s) {
        heap_[k] = s;
        pos_[static_cast<size_t>(s.who)] = static_cast<int32_t>(k);
    }

    std::vector<Slot> heap_;
    std::vector<int32_t> pos_;
};

}  // namespace gg
