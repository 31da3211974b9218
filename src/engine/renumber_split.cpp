// SPDX-License-Identifier: GPL-3.0-or-later
// The renumbering at a kick (engine/renumber.cpp) over the pool, where the
// kick's passes split: resync_all() then renumber(false), giving every array
// bit for bit, the cell grid's lists included. At N = 10^5 the serial pair
// takes some 6 ms every kRenumberKicks kicks, about 1 ns per disk and period,
// the largest serial part of a split kick after the near list's build.
#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "engine/engine.hpp"
#include "engine/engine_threads.hpp"
#include "parallel/split_sort.hpp"
#include "parallel/thread_pool.hpp"

namespace gg {

// Periodic boxes only: resync's walls, gravity and shear stay serial.
void Engine::resync_and_renumber() {
    ThreadPool* pool = threads_ && !walls_.bounded && !walls_.gravity && !shear_.on && renumbering() ? list_pool() : nullptr;
    if (pool && pool->size() > 1) return resync_and_renumber_split(*pool);
    resync_all();
    renumber(false);
}

void Engine::resync_and_renumber_split(ThreadPool& pool) {
    ++threads_->times.renumbers_split;
    Threads::Renumbering& w = threads_->renumbering;
    const int32_t n = params_.n;
    const size_t un = static_cast<size_t>(n);
    const int tasks = pool.size();
    const auto range = [&](int t, int64_t count) {
        return std::pair<int64_t, int64_t>{count * t / tasks, count * (t + 1) / tasks};
    };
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
    const int32_t* const old_of = w.old_of.data();
    int32_t* const new_of = w.new_of.data();

    // Each array gathered into its kept twin, which it then becomes.
    auto permute = [&](auto& v, auto& twin) {
        twin.resize(v.size());
        pool.run([&](int t) {
            const auto [b, e] = range(t, n);
            for (int64_t to = b; to < e; ++to) twin[static_cast<size_t>(to)] = v[static_cast<size_t>(old_of[to])];
        });
        v.swap(twin);
    };
    permute(motion_, w.motion);
    if (!last_collision_.empty()) permute(last_collision_, w.reals);
    permute(pending_, w.pending);
    permute(separated_from_, w.ints);
    if (!approaching_partner_.empty()) permute(approaching_partner_, w.ints);
    permute(id_of_, w.ints);
    kinds_.permute(w.old_of);
    w.coords.resize(un);  // the cells in the new order
    pool.run([&](int t) {
        const auto [b, e] = range(t, n);
        for (int64_t to = b; to < e; ++to) new_of[old_of[to]] = static_cast<int32_t>(to);
    });
    for (int32_t& k : approaching_set_) k = new_of[k];
    pool.run([&](int t) {
        const auto [b, e] = range(t, n);
        for (int64_t k = b; k < e; ++k) {
            const size_t s = static_cast<size_t>(k);
            slot_of_[static_cast<size_t>(id_of_[s])] = static_cast<int32_t>(k);  // derive_slots: ids are a permutation
            int32_t& lp = separated_from_[s];
            if (lp >= 0) lp = new_of[lp];
            if (!approaching_partner_.empty() && approaching_partner_[s] >= 0)
                approaching_partner_[s] = new_of[approaching_partner_[s]];
            int32_t& partner = pending_[s].partner;
            if (partner >= 0) partner = new_of[partner];
            w.coords[s] = w.coord[static_cast<size_t>(old_of[s])];
        }
        const auto [c0, c1] = range(t, cells);
        grid_.clear_heads(c0, c1);
    });
    pool.run([&](int t) {
        const auto [b, e] = range(t, n);
        grid_.file_sorted(static_cast<int32_t>(b), static_cast<int32_t>(e), w.coords.data());
    });
}

}  // namespace gg
