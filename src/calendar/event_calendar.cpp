#include "calendar/event_calendar.hpp"

namespace gg {

void EventCalendar::set(int32_t i, double t) {
    const int32_t p = pos_[static_cast<size_t>(i)];
    if (p < 0) {
        heap_.push_back(Slot{t, i});
        pos_[static_cast<size_t>(i)] = static_cast<int32_t>(heap_.size() - 1);
        sift_up(heap_.size() - 1);
        return;
    }
    const double old = heap_[static_cast<size_t>(p)].time;
    heap_[static_cast<size_t>(p)].time = t;
    if (t < old)
        sift_up(static_cast<size_t>(p));
    else
        sift_down(static_cast<size_t>(p));
}

void EventCalendar::erase(int32_t i) {
    const int32_t p = pos_[static_cast<size_t>(i)];
    if (p < 0) return;
    pos_[static_cast<size_t>(i)] = -1;
    const Slot last = heap_.back();
    heap_.pop_back();
    if (static_cast<size_t>(p) == heap_.size()) return;
    place(static_cast<size_t>(p), last);
    sift_up(static_cast<size_t>(p));
    sift_down(static_cast<size_t>(pos_[static_cast<size_t>(last.who)]));
}

void EventCalendar::clear() {
    for (const Slot& s : heap_) pos_[static_cast<size_t>(s.who)] = -1;
    heap_.clear();
}

void EventCalendar::sift_up(size_t k) {
    const Slot s = heap_[k];
    while (k > 0) {
        const size_t parent = (k - 1) / 2;
        if (!before(s, heap_[parent])) break;
        place(k, heap_[parent]);
        k = parent;
    }
    place(k, s);
}

void EventCalendar::sift_down(size_t k) {
    const Slot s = heap_[k];
    const size_t n = heap_.size();
    for (;;) {
        size_t child = 2 * k + 1;
        if (child >= n) break;
        if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
        if (!before(heap_[child], s)) break;
        place(k, heap_[child]);
        k = child;
    }
    place(k, s);
}

}  // namespace gg

namespace gg {

bool EventCalendar::consistent(int64_t n) const {
    if (pos_.size() != static_cast<size_t>(n) || heap_.size() > static_cast<size_t>(n)) return false;
    int64_t filed = 0;
    for (int64_t i = 0; i < n; ++i) {
        const int32_t p = pos_[static_cast<size_t>(i)];
        if (p == -1) continue;
        if (p < 0 || static_cast<size_t>(p) >= heap_.size() || heap_[static_cast<size_t>(p)].who != i)
            return false;
        ++filed;
    }
    if (filed != static_cast<int64_t>(heap_.size())) return false;
    for (size_t k = 1; k < heap_.size(); ++k)
        if (before(heap_[k], heap_[(k - 1) / 2]) || !(heap_[k].time == heap_[k].time)) return false;
    return heap_.empty() || heap_[0].time == heap_[0].time;
}

}  // namespace gg
