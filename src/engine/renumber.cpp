// SPDX-License-Identifier: GPL-3.0-or-later
// Keeping disks stored in cell order.
//
// Slots and ids. The caller names disks by id (0 .. N-1, the order of
// gg_sim_get_positions). The engine stores them in slots: every per-disk
// array of the engine (engine/engine.hpp) is indexed by slot, and so are
// the calendar, the cell lists, the near list and every partner. Systems
// from kRenumberMinDisks disks on keep their slots in the cell grid's
// row-major order, refreshed as the disks move (renumber(), below), so
// that the neighbours a prediction visits sit in nearby memory; smaller
// ones keep slot = id.
// id_of_ and slot_of_ translate; every public function speaks ids. Slots
// are part of the dynamics in one respect: events at exactly equal times
// are taken in slot order, a disk's earliest contact with two partners at
// exactly the same time is the one with the lower slot, and kicks draw
// their increments in slot order. Nothing else orders the dynamics: not the
// order of the cell lists, of the near list or of the calendar, so that
// those can be rebuilt in any order (a checkpoint does not store them).
//
// A prediction visits the disks of the cells around one disk. With disks
// stored in the caller's order those neighbours are scattered over the whole
// state, and past a few 10^4 disks nearly every visit misses the cache.
// Stored in the grid's row-major cell order, the disks of one row of cells
// are contiguous, so a block of 3 x 3 cells is three short runs of memory.
// Disks drift out of order as they move, so the order is refreshed: in a
// free scene after every kRenumberEvents x N collisions and crossings, in a
// driven one every kRenumberKicks kicks (when every disk is synchronised and
// the calendar is rebuilt anyway). Small systems fit in cache and are never
// renumbered.
//
// Renumbering changes which slot a disk occupies, never its state; the
// caller sees ids throughout. It is part of the dynamics' bookkeeping in one
// respect: events at exactly equal times are ordered by slot, so are a
// disk's contacts at exactly equal times, and kicks draw
// their increments in slot order, so runs are reproducible for a given
// configuration and seed (the schedule depends only on event counts, and is
// checkpointed), but not equal to a run with a different schedule.
#include <algorithm>
#include <limits>
#include <numeric>

#include "engine/engine.hpp"
#include "engine/reorder_twins.hpp"
#include "parallel/thread_pool.hpp"

namespace gg {

bool Engine::renumbering() const { return params_.n >= kRenumberMinDisks; }

// Restores row-major cell order: a stable counting sort of the slots by cell,
// then every per-disk array, the cross references between disks (partners),
// the cell lists and (if refile_calendar) the calendar follow. Disks must be
// filed in their current cells (true between events). The calendar holds
// the pending events before the horizon, so it is refiled from them.
void Engine::renumber(bool refile_calendar) {
    const int64_t n = params_.n;
    const bool free_scene = params_.drive.kind == DriveKind::None;
    // Free scenes of any size come here on this schedule: the epoch of the
    // positions moves to the present (every disk is synchronised at a kick
    // already), so that t - epoch stays a few free flights.
    next_renumber_ = free_scene ? counters_.collisions + counters_.cell_crossings + kRenumberEvents * n
                                : std::numeric_limits<int64_t>::max();
    move_epoch();
    if (!renumbering()) return;

    // old slot of each new slot, by a counting sort on the flat cell index
    const int64_t cells = static_cast<int64_t>(grid_.cells_per_side()) * grid_.cells_per_side();
    std::vector<int32_t> start(static_cast<size_t>(cells + 1), 0);
    for (int32_t k = 0; k < n; ++k) ++start[static_cast<size_t>(grid_.flat(grid_.coord(k)) + 1)];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<int32_t> old_of(static_cast<size_t>(n));
    std::vector<int32_t> new_of(static_cast<size_t>(n));
    for (int32_t k = 0; k < n; ++k) {
        const int32_t to = start[static_cast<size_t>(grid_.flat(grid_.coord(k)))]++;
        old_of[static_cast<size_t>(to)] = k;
        new_of[static_cast<size_t>(k)] = to;
    }

    ReorderTwins twins;
    reorder(old_of, new_of, grid_.coords(), nullptr, twins);

    if (refile_calendar) file_all();
}

// The order old_of (the old slot of each new slot) and new_of (its
// inverse) applied: every per-disk array gathered (into `twins`, then
// swapped in), the slots, the cross references between disks, and the cell
// lists refiled from old_cells (each old slot's cell) in slot order, each
// list running from high to low slot as insert() at the head leaves it.
// Over the pool's ranges of disks where `pool`, else on this thread.
void Engine::reorder(const std::vector<int32_t>& old_of, const std::vector<int32_t>& new_of,
                     const CellGrid::Coord* old_cells, ThreadPool* pool, ReorderTwins& twins) {
    const int64_t n = params_.n;
    const auto permute = [&](auto& v, auto& twin) {
        twin.resize(v.size());
        for_ranges(pool, n, [&](int64_t b, int64_t e) {
            for (int64_t to = b; to < e; ++to) twin[static_cast<size_t>(to)] = v[static_cast<size_t>(old_of[static_cast<size_t>(to)])];
        });
        v.swap(twin);
    };
    permute(motion_, twins.motion);
    if (!last_collision_.empty()) permute(last_collision_, twins.reals);
    permute(pending_, twins.pending);
    permute(separated_from_, twins.ints);
    if (!approaching_partner_.empty()) permute(approaching_partner_, twins.ints);
    for (int32_t& k : approaching_set_) k = new_of[static_cast<size_t>(k)];
    permute(id_of_, twins.ints);
    kinds_.permute(old_of);
    if (pool)  // a running engine's ids are a permutation: scattered in parallel
        for_ranges(pool, n, [&](int64_t b, int64_t e) {
            for (int64_t k = b; k < e; ++k) slot_of_[static_cast<size_t>(id_of_[static_cast<size_t>(k)])] = static_cast<int32_t>(k);
        });
    else
        derive_slots();
    near_.leave();  // the near list names slots
    twins.coords.resize(static_cast<size_t>(n));
    for_ranges(pool, n, [&](int64_t b, int64_t e) {
        for (int64_t k = b; k < e; ++k) {
            const size_t s = static_cast<size_t>(k);
            int32_t& lp = separated_from_[s];
            if (lp >= 0) lp = new_of[static_cast<size_t>(lp)];
            if (!approaching_partner_.empty() && approaching_partner_[s] >= 0)
                approaching_partner_[s] = new_of[static_cast<size_t>(approaching_partner_[s])];
            int32_t& partner = pending_[s].partner;
            if (partner >= 0) partner = new_of[static_cast<size_t>(partner)];
            twins.coords[s] = old_cells[old_of[s]];
        }
    });
    const int64_t cells = static_cast<int64_t>(grid_.cells_per_side()) * grid_.cells_per_side();
    for_ranges(pool, cells, [&](int64_t b, int64_t e) { grid_.clear_heads(b, e); });
    for_ranges(pool, n, [&](int64_t b, int64_t e) {
        grid_.file_sorted(static_cast<int32_t>(b), static_cast<int32_t>(e), twins.coords.data());
    });
}

// slot_of_ from id_of_. Ids out of range or repeated (a damaged checkpoint)
// leave slots that the checkpoint's load finds not inverse.
void Engine::derive_slots() {
    const size_t n = static_cast<size_t>(params_.n);
    slot_of_.assign(n, -1);
    for (size_t k = 0; k < id_of_.size(); ++k) {
        const int32_t id = id_of_[k];
        if (id >= 0 && static_cast<size_t>(id) < n) slot_of_[static_cast<size_t>(id)] = static_cast<int32_t>(k);
    }
}

}  // namespace gg
