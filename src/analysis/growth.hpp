// SPDX-License-Identifier: GPL-3.0-or-later
// Appending to several arrays as one step: room is made in every array
// first (which may throw std::bad_alloc before anything changed), then the
// appends cannot throw. A measurement that runs out of memory is left as it
// was before the sample that did not fit.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace gg::analysis {

// Capacity for `extra` more elements, growing geometrically.
template <class T>
void make_room(std::vector<T>& v, std::size_t extra) {
    if (v.capacity() - v.size() >= extra) return;
    v.reserve(std::max(v.size() + extra, 2 * v.capacity()));
}

}  // namespace gg::analysis
