// SPDX-License-Identifier: GPL-3.0-or-later
#include "measure/repeat_filter.hpp"

#include <cstddef>


namespace gg::measure {

RepeatDetector::RepeatDetector(int64_t n, double window)
    : window_(window), partner_(static_cast<size_t>(n), -1), last_(static_cast<size_t>(n), 0.0) {}

RepeatDetector::Verdict RepeatDetector::classify(const gg_collision_event& e) {
    Verdict v;
    const int64_t n = static_cast<int64_t>(partner_.size());
    if (e.i < 0 || e.j < 0 || e.i >= n || e.j >= n || e.i == e.j) return v;
    const size_t i = static_cast<size_t>(e.i), j = static_cast<size_t>(e.j);
    v.same_pair = partner_[i] == e.j && partner_[j] == e.i;
    if (v.same_pair) {
        v.dt = e.time - last_[i];
        v.repeat = v.dt <= window_;
    }
    partner_[i] = e.j;
    partner_[j] = e.i;
    last_[i] = last_[j] = e.time;
    return v;
}

void RepeatDetector::keep_non_repeats(const gg_collision_event* ev, int64_t count,
                                      std::vector<gg_collision_event>& out) {
    out.clear();
    out.reserve(static_cast<size_t>(count));
    for (int64_t k = 0; k < count; ++k)
        if (!classify(ev[k]).repeat) out.push_back(ev[k]);
}

}  // namespace gg::measure
