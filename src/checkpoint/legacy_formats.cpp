// SPDX-License-Identifier: GPL-3.0-or-later
#include "checkpoint/legacy_formats.hpp"

#include <limits>
#include <string>
#include <vector>

#include "checkpoint/archive.hpp"

namespace gg {

namespace {

// A pending event as formats 2 to 4 stored it, with the disk's collision
// counter.
struct LegacyPending {
    double collision_time, crossing_time;
    int32_t partner;
    uint32_t partner_counter;
    int8_t axis, step;
    int16_t padding;
    uint32_t counter;
};
static_assert(sizeof(LegacyPending) == 32, "the stored layout");

struct LegacyPair {
    int32_t i, j;
};

// A generator: four words, the spare normal and whether it is pending.
void read_generator(ArchiveReader& r, Xoshiro256pp::State& g) {
    g = Xoshiro256pp::State{};
    for (uint64_t& w : g.s) r.field(w);
    double spare = 0.0;
    bool has_spare = false;
    r.field(spare);
    r.field(has_spare);
    g.has_spare = has_spare ? 1 : 0;
    g.spare = has_spare ? spare : 0.0;
}

// Each disk's collision counter gives the partner's collisions since a
// prediction; a crossing or candidate that is not there leaves nothing set.
void convert_events(const std::vector<LegacyPending>& pending, SavedState& s) {
    const double inf = std::numeric_limits<double>::infinity();
    s.events.assign(pending.size(), SavedEvent{});
    for (size_t k = 0; k < pending.size(); ++k) {
        const LegacyPending& p = pending[k];
        SavedEvent& e = s.events[k];
        e.padding0 = p.padding;
        if (p.collision_time != inf) {
            e.collision_time = p.collision_time;
            e.partner = p.partner;
            const bool known = p.partner >= 0 && static_cast<size_t>(p.partner) < pending.size();
            e.partner_changes = known ? pending[static_cast<size_t>(p.partner)].counter - p.partner_counter : 0;
        }
        if (p.crossing_time != inf) {
            e.crossing_time = p.crossing_time;
            e.axis = p.axis;
            e.step = p.step;
        }
    }
}

// Formats 2 on: the engine's members from the clock to the cell lists.
void read_engine(ArchiveReader& r, SavedState& s, std::vector<CellGrid::Coord>& cells) {
    r.field(s.time);
    r.field(s.next_kick);
    r.field(s.epoch);
    r.field(s.motion);
    r.field(s.id);
    r.field(s.separated_from);
    r.field(s.last_collision);
    std::vector<LegacyPending> pending;
    r.field(pending);
    convert_events(pending, s);
    r.field(s.next_renumber);
    r.field(s.counters);
    r.field(s.injected);
    r.field(s.dissipated);
    r.field(s.initial_energy);
    r.field(s.collapse_time);
    r.field(s.collapse_count);
    for (int k = 0; k < 5; ++k) read_generator(r, s.streams[k]);
    std::vector<int32_t> heads, links;  // the cell lists: rebuilt
    r.field(heads);
    r.field(links);
    r.field(cells);
}

// Format 4: the kick lanes beyond the first, the storage order's kick
// schedule, and the near list.
void read_kick_state(ArchiveReader& r, SavedState& s) {
    for (int k = 5; k < SavedState::kStreams; ++k) read_generator(r, s.streams[k]);
    r.field(s.renumbered_at_kick);
    r.field(s.listed);
    double since = 0.0, cap2 = 0.0;
    r.field(s.near.skin);
    r.field(s.near.reach);
    r.field(since);
    r.field(s.near.speed2);
    r.field(cap2);
    std::vector<LegacyPair> pairs;  // rebuilt
    r.field(pairs);
    if (!s.listed) s.near = NearList::Bounds{};
}

}  // namespace

Failure read_legacy_state(const unsigned char* data, size_t size, uint32_t version, const EngineParams& p,
                          SavedState& s) {
    ArchiveReader r(data, size);
    std::vector<CellGrid::Coord> cells;
    read_engine(r, s, cells);
    if (version >= 3) {
        r.field(s.repeat_collisions);
        r.field(s.approaching_partner);
    } else {
        s.approaching_partner.assign(tracks_repeats(p) ? static_cast<size_t>(p.n) : 0, -1);
    }
    if (version >= 4) {
        read_kick_state(r, s);
    } else {
        const RandomStreams seeded(p.seed);
        for (int k = 5; k < SavedState::kStreams; ++k) s.streams[k] = seeded.kick_lanes[k - 5].state();
    }
    if (!r.ok()) return fail(GG_ERR_CHECKPOINT, "checkpoint state is truncated or malformed");
    if (r.left() != 0)
        return fail(GG_ERR_CHECKPOINT, "checkpoint state has " + std::to_string(r.left()) + " bytes too many");
    // While listed the cells were not kept: they are rebuilt.
    if (!s.listed) s.cells = std::move(cells);
    return ok();
}

}  // namespace gg
