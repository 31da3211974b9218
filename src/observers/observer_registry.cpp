// SPDX-License-Identifier: GPL-3.0-or-later
#include "observers/observer_registry.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

namespace gg {

gg_observer_id ObserverRegistry::add_collisions(const gg_observer_def& def,
                                                gg_collision_callback cb) {
    collisions_.push_back({next_id_, cb, nullptr, nullptr, def.user_data, def.batch_size, {}, {}, {}, false});
    collisions_.back().buffer.reserve(static_cast<size_t>(std::min<int64_t>(def.batch_size, 1 << 16)));
    return next_id_++;
}

gg_observer_id ObserverRegistry::add_collisions(const gg_observer_def& def,
                                                gg_collision_detail_callback cb) {
    collisions_.push_back({next_id_, nullptr, cb, nullptr, def.user_data, def.batch_size, {}, {}, {}, false});
    collisions_.back().details.reserve(static_cast<size_t>(std::min<int64_t>(def.batch_size, 1 << 14)));
    ++detailed_;
    return next_id_++;
}

gg_observer_id ObserverRegistry::add_collisions(const gg_observer_def& def, gg_collision_record_callback cb) {
    collisions_.push_back({next_id_, nullptr, nullptr, cb, def.user_data, def.batch_size, {}, {}, {}, false});
    collisions_.back().records.reserve(static_cast<size_t>(std::min<int64_t>(def.batch_size, 1 << 14)));
    ++detailed_;
    return next_id_++;
}

gg_observer_id ObserverRegistry::add_kicks(const gg_observer_def& def, gg_kick_callback cb) {
    kicks_.push_back({next_id_, cb, def.user_data, def.batch_size, {}, false});
    kicks_.back().buffer.reserve(static_cast<size_t>(std::min<int64_t>(def.batch_size, 1 << 16)));
    return next_id_++;
}

gg_observer_id ObserverRegistry::add_walls(const gg_observer_def& def, gg_wall_callback cb, uint32_t record_size) {
    walls_.push_back({next_id_, cb, def.user_data, def.batch_size, {}, false, record_size});
    walls_.back().buffer.reserve(static_cast<size_t>(std::min<int64_t>(def.batch_size, 1 << 14)));
    return next_id_++;
}

gg_observer_id ObserverRegistry::add_samples(const gg_observer_def& def, double t0,
                                             gg_sample_callback cb) {
    samples_.push_back({next_id_, cb, def.user_data, t0, def.sample_interval, 0, false});
    return next_id_++;
}

bool ObserverRegistry::remove(gg_observer_id id) {
    bool found = false;
    auto mark = [&](auto& list) {
        for (auto& s : list)
            if (s.id == id && !s.removed) {
                s.removed = true;
                found = true;
            }
    };
    mark(collisions_);
    mark(kicks_);
    mark(samples_);
    mark(walls_);
    internal_.erase(std::remove(internal_.begin(), internal_.end(), id), internal_.end());
    if (found) {
        dirty_ = true;
        if (depth_ == 0) compact();
    }
    return found;
}

bool ObserverRegistry::is_internal(gg_observer_id id) const {
    return std::find(internal_.begin(), internal_.end(), id) != internal_.end();
}

void ObserverRegistry::compact() {
    auto gone = [](const auto& s) { return s.removed; };
    for (const CollisionStream& s : collisions_)
        if (s.removed && (s.detailed || s.recorded)) --detailed_;
    collisions_.erase(std::remove_if(collisions_.begin(), collisions_.end(), gone),
                      collisions_.end());
    kicks_.erase(std::remove_if(kicks_.begin(), kicks_.end(), gone), kicks_.end());
    walls_.erase(std::remove_if(walls_.begin(), walls_.end(), gone), walls_.end());
    samples_.erase(std::remove_if(samples_.begin(), samples_.end(), gone), samples_.end());
    dirty_ = false;
}

Control ObserverRegistry::judge(int32_t result, gg_observer_id id, const char* kind) {
    const gg_status reported = reported_status_;
    reported_status_ = GG_OK;
    if (result == GG_CONTINUE) return Control::Continue;
    if (result == GG_STOP) return Control::Stop;
    if (reported != GG_OK) {
        failure_status_ = reported;
        failure_ = std::move(reported_);
        return Control::Fail;
    }
    failure_status_ = GG_ERR_CALLBACK_FAILED;
    failure_ = std::string(kind) + " observer " + std::to_string(id) + " returned " +
               std::to_string(result) + " (neither GG_CONTINUE nor GG_STOP)";
    return Control::Fail;
}

template <class S>
Control ObserverRegistry::deliver(S& s, const char* kind) {
    if (s.buffer.empty() || s.removed) {
        s.buffer.clear();
        return Control::Continue;
    }
    if (s.record_size < sizeof(s.buffer[0])) {
        // In place, front to back: record k moves to k * record_size, never past its own start.
        unsigned char* base = reinterpret_cast<unsigned char*>(s.buffer.data());
        for (size_t k = 1; k < s.buffer.size(); ++k)
            std::memmove(base + k * s.record_size, base + k * sizeof(s.buffer[0]), s.record_size);
    }
    ++depth_;
    const int32_t r = s.callback(s.user, owner_, s.buffer.data(), static_cast<int64_t>(s.buffer.size()));
    --depth_;
    s.buffer.clear();
    return judge(r, s.id, kind);
}

Control ObserverRegistry::deliver(CollisionStream& s, const char* kind) {
    if (buffered(s) == 0 || s.removed) {
        s.buffer.clear();
        s.details.clear();
        s.records.clear();
        return Control::Continue;
    }
    ++depth_;
    const int32_t r =
        s.detailed   ? s.detailed(s.user, owner_, s.details.data(), static_cast<int64_t>(s.details.size()))
        : s.recorded ? s.recorded(s.user, owner_, s.records.data(), static_cast<int64_t>(s.records.size()))
                     : s.basic(s.user, owner_, s.buffer.data(), static_cast<int64_t>(s.buffer.size()));
    --depth_;
    s.buffer.clear();
    s.details.clear();
    s.records.clear();
    return judge(r, s.id, kind);
}

template <class S, class E>
Control ObserverRegistry::push(std::vector<S>& streams, const E& ev, const char* kind) {
    Control worst = Control::Continue;
    // Index loop: callbacks may mark entries removed but never add any.
    for (size_t k = 0; k < streams.size(); ++k) {
        S& s = streams[k];
        if (s.removed) continue;
        s.buffer.push_back(ev);
        if (static_cast<int64_t>(s.buffer.size()) >= s.batch) {
            const Control c = deliver(s, kind);
            if (c == Control::Fail || (c == Control::Stop && worst == Control::Continue)) worst = c;
        }
    }
    if (dirty_ && depth_ == 0) compact();
    return worst;
}

Control ObserverRegistry::on_collision(const CollisionRecord& c) {
    const gg_collision_event ev{c.time, c.i, c.j, c.x, c.y, c.normal_speed, c.energy_dissipated};
    gg_collision_detail detail{};
    if (c.detail) {
        const CollisionDetail& d = *c.detail;
        detail.event = ev;
        for (int k = 0; k < 2; ++k) {
            detail.vi_before[k] = d.vi_before[k];
            detail.vj_before[k] = d.vj_before[k];
            detail.vi_after[k] = d.vi_after[k];
            detail.vj_after[k] = d.vj_after[k];
            detail.normal[k] = d.normal[k];
        }
        detail.tangential_speed = d.tangential_speed();
        detail.rotation_angle = d.rotation_angle;
        detail.restitution = d.restitution;
        const auto flag = [](bool set, gg_collision_flags f) { return set ? static_cast<uint32_t>(f) : 0u; };
        detail.flags = flag(d.repeat, GG_COLLISION_REPEAT) | flag(d.leaves_approaching, GG_COLLISION_LEAVES_APPROACHING) |
                       flag(d.tc_elastic, GG_COLLISION_TC_ELASTIC) | flag(d.angle_redrawn, GG_COLLISION_ANGLE_REDRAWN);
    }
    // A record is the detail and what follows it (built per record stream:
    // most scenes have none).
    const auto record = [&]() {
        gg_collision_record r{};
        r.detail = detail;
        if (const CollisionDetail* d = c.detail) {
            r.species_i = d->species_i;
            r.species_j = d->species_j;
            r.wi_before = d->wi_before;
            r.wj_before = d->wj_before;
            r.wi_after = d->wi_after;
            r.wj_after = d->wj_after;
            r.tangential_restitution = d->tangential_restitution;
            r.contact_tangential_speed = d->contact_tangential_speed;
        }
        return r;
    };
    Control worst = Control::Continue;
    // Index loop: callbacks may mark entries removed but never add any.
    for (size_t k = 0; k < collisions_.size(); ++k) {
        CollisionStream& s = collisions_[k];
        if (s.removed) continue;
        if (s.detailed)
            s.details.push_back(detail);
        else if (s.recorded)
            s.records.push_back(record());
        else
            s.buffer.push_back(ev);
        if (static_cast<int64_t>(buffered(s)) >= s.batch) {
            const Control r = deliver(s, "collision");
            if (r == Control::Fail || (r == Control::Stop && worst == Control::Continue)) worst = r;
        }
    }
    if (dirty_ && depth_ == 0) compact();
    return worst;
}

Control ObserverRegistry::on_kick(const KickRecord& k) {
    gg_kick_event ev{k.time, k.index, k.energy_injected};
    return push(kicks_, ev, "kick");
}

Control ObserverRegistry::on_wall_collision(const WallRecord& w) {
    const WallImpact& m = w.impact;
    const uint32_t flags = (m.elastic ? static_cast<uint32_t>(GG_WALL_EVENT_ELASTIC) : 0u) |
                           (m.moving ? static_cast<uint32_t>(GG_WALL_EVENT_MOVING) : 0u);
    const gg_wall_event ev{w.time,         w.disk,        w.wall,        flags,         w.x,
                           w.y,            m.wall_velocity, m.vn_before, m.vn_after,    m.restitution,
                           m.energy_dissipated, m.energy_injected, m.vt_before, m.vt_after, m.spin_before,
                           m.spin_after,   m.tangential_restitution};
    return push(walls_, ev, "wall collision");
}

double ObserverRegistry::next_sample_time() const {
    double t = std::numeric_limits<double>::infinity();
    for (const Sampler& s : samples_)
        if (!s.removed) t = std::min(t, s.next_time());
    return t;
}

Control ObserverRegistry::on_sample(double t) {
    // Batched observers first receive everything buffered, so that at a
    // sample every observer has seen all events up to its time.
    Control worst = flush();
    if (worst == Control::Fail) return worst;
    for (size_t k = 0; k < samples_.size(); ++k) {
        Sampler& s = samples_[k];
        if (s.removed || s.next_time() != t) continue;
        const gg_sample_event ev{t, s.next_index};
        ++s.next_index;
        ++depth_;
        const int32_t r = s.callback(s.user, owner_, &ev);
        --depth_;
        const Control c = judge(r, s.id, "sample");
        if (c == Control::Fail || (c == Control::Stop && worst == Control::Continue)) worst = c;
    }
    if (dirty_ && depth_ == 0) compact();
    return worst;
}

Control ObserverRegistry::flush() {
    Control worst = Control::Continue;
    auto all = [&](auto& list, const char* kind) {
        for (size_t k = 0; k < list.size(); ++k) {
            const Control c = deliver(list[k], kind);
            if (c == Control::Fail || (c == Control::Stop && worst == Control::Continue)) worst = c;
        }
    };
    all(collisions_, "collision");
    all(kicks_, "kick");
    all(walls_, "wall collision");
    if (dirty_ && depth_ == 0) compact();
    return worst;
}

}  // namespace gg
