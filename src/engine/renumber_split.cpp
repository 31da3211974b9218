// SPDX-License-Identifier: GPL-3.0-or-later
// The renumbering at a kick (engine/renumber.cpp): resync_all() then
// renumber(false), over the pool where the kick's passes split, giving every
// array bit for bit, the cell grid's lists included (the positions, cells
// and sort here, the arrays in Engine::reorder). At N = 10^5 the serial pair
// takes some 4 ms every kRenumberKicks kicks, the largest serial part of a
// split kick after the near list's build.
#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "engine/engine.hpp"
#include "engine/engine_threads.hpp"
#include "parallel/split_sort.hpp"
#include "parallel/thread_pool.hpp"

namespace gg {

// Split in periodic boxes only: resync's walls, gravity and shear stay
// serial.
void Engine::resync_and_renumber() {
    ThreadPool* const split = threads_ && !walls_.bounded && !walls_.gravity && !shear_.on && renumbering() ? list_pool() : nullptr;
    if (!split || split->size() < 2) {
        resync_all();
        renumber(false);
        return;
    }
    ThreadPool& pool = *split;
    ++threads_->times.renumbers_split;
    Threads::Renumbering& w = threads_->renumbering;
    const int32_t n = params_.n;
    const size_t un = static_cast<size_t>(n);
    const int tasks = pool.size();
    // resync_all's positions (every disk at now_, wrapped) and their cells;
    // its filing is not needed: the grid is refiled below.
    const double L = params_.box_length;
    w.coord.resize(un);
    w.key.resize(un);
    w.spans.resize(n);
    pool.run([&](int t) {
        const split_sort::KeyRange blocks = split_sort::key_range(w.spans.blocks(), t, tasks);
        const int64_t end = std::min<int64_t>(n, blocks.hi * split_sort::Spans::kBlock);
        for (int64_t k = blocks.lo * split_sort::Spans::kBlock; k < end; ++k) {
            const size_t s = static_cast<size_t>(k);
            Vec r = position_at_slot(static_cast<int32_t>(k));
            for (int d = 0; d < kDim; ++d) r[d] = wrap_coordinate(r[d], L);
            motion_[s].r = r;
            w.coord[s] = grid_.coord_of(r);
            w.key[s] = static_cast<int32_t>(grid_.flat(w.coord[s]));
        }
        w.spans.summarise(blocks.lo, blocks.hi, [&](int64_t k, auto&& note) { note(w.key[static_cast<size_t>(k)]); });
    });
    epoch_ = now_;
    near_.leave();
    next_renumber_ = std::numeric_limits<int64_t>::max();  // renumber()'s, for a driven scene

    // renumber()'s counting sort by cell: the old slot of each new slot.
    const int64_t cells = static_cast<int64_t>(grid_.cells_per_side()) * grid_.cells_per_side();
    w.old_of.resize(un);
    w.new_of.resize(un);
    split_counting_sort(w.key.data(), static_cast<int32_t>(cells), pool, w.start, w.old_of.data(), w.spans);
    for_ranges(&pool, n, [&](int64_t b, int64_t e) {
        for (int64_t to = b; to < e; ++to) w.new_of[static_cast<size_t>(w.old_of[static_cast<size_t>(to)])] = static_cast<int32_t>(to);
    });
    reorder(w.old_of, w.new_of, w.coord.data(), &pool, w.twins);
}

}  // namespace gg
