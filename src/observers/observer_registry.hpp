// SPDX-License-Identifier: GPL-3.0-or-later
// The observers registered on one simulation and their delivery: the bridge
// between the engine's EventSink and the C callbacks.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/event_sink.hpp"
#include "granulargas/granulargas.h"

namespace gg {

class ObserverRegistry final : public EventSink {
public:
    explicit ObserverRegistry(const gg_sim* owner) : owner_(owner) {}

    gg_observer_id add_collisions(const gg_observer_def& def, gg_collision_callback cb);
    gg_observer_id add_collisions(const gg_observer_def& def, gg_collision_detail_callback cb);
    gg_observer_id add_collisions(const gg_observer_def& def, gg_collision_record_callback cb);
    gg_observer_id add_kicks(const gg_observer_def& def, gg_kick_callback cb);
    // record_size: a released size of gg_wall_event, the stride delivered.
    gg_observer_id add_walls(const gg_observer_def& def, gg_wall_callback cb, uint32_t record_size);
    gg_observer_id add_samples(const gg_observer_def& def, double t0, gg_sample_callback cb);
    bool remove(gg_observer_id id);
    // Observers a measurement registered for itself: the host did not
    // register them, so gg_sim_remove_observer() refuses their ids (only the
    // measurement removes them, through remove()).
    void mark_internal(gg_observer_id id) { internal_.push_back(id); }
    bool is_internal(gg_observer_id id) const;
    bool empty() const { return collisions_.empty() && kicks_.empty() && samples_.empty() && walls_.empty(); }

    bool in_callback() const { return depth_ > 0; }
    // Around a host callback that is not an observer (the restitution law):
    // the simulation is read-only inside it, as in observers.
    void enter_callback() { ++depth_; }
    void leave_callback() { --depth_; }
    // Message and status of the last callback failure: GG_ERR_CALLBACK_FAILED,
    // or what the failing callback reported with report_failure().
    const std::string& failure() const { return failure_; }
    gg_status failure_status() const { return failure_status_; }
    // For the library's own observers (measurements): called by a callback
    // just before it returns neither GG_CONTINUE nor GG_STOP, so that the
    // advance fails with this status and message instead.
    void report_failure(gg_status status, std::string message) {
        reported_status_ = status;
        reported_ = std::move(message);
    }

    bool wants_collisions() const override { return !collisions_.empty(); }
    bool wants_collision_details() const override { return detailed_ > 0; }
    bool wants_kicks() const override { return !kicks_.empty(); }
    bool wants_wall_collisions() const override { return !walls_.empty(); }
    Control on_collision(const CollisionRecord& c) override;
    Control on_wall_collision(const WallRecord& w) override;
    Control on_kick(const KickRecord& k) override;
    double next_sample_time() const override;
    Control on_sample(double t) override;
    Control flush() override;

private:
    template <class Event, class Callback>
    struct Stream {
        gg_observer_id id;
        Callback callback;
        void* user;
        int64_t batch;
        std::vector<Event> buffer;
        bool removed = false;
        // The host's record size when shorter than Event's (an older
        // layout, its prefix): deliver() packs the buffer to that stride.
        uint32_t record_size = sizeof(Event);
    };
    struct Sampler {
        gg_observer_id id;
        gg_sample_callback callback;
        void* user;
        double t0, dt;
        int64_t next_index = 0;
        bool removed = false;
        double next_time() const { return t0 + static_cast<double>(next_index) * dt; }
    };

    // Basic, detailed and record collision observers share one list, so
    // that all kinds are called in registration order; each keeps its own
    // buffer.
    struct CollisionStream {
        gg_observer_id id;
        gg_collision_callback basic;
        gg_collision_detail_callback detailed;  // exactly one of the three is set
        gg_collision_record_callback recorded;
        void* user;
        int64_t batch;
        std::vector<gg_collision_event> buffer;
        std::vector<gg_collision_detail> details;
        std::vector<gg_collision_record> records;
        bool removed = false;
    };

    template <class S, class E>
    Control push(std::vector<S>& streams, const E& ev, const char* kind);
    template <class S>
    Control deliver(S& s, const char* kind);
    Control deliver(CollisionStream& s, const char* kind);
    size_t buffered(const CollisionStream& s) const {
        return s.detailed ? s.details.size() : s.recorded ? s.records.size() : s.buffer.size();
    }
    Control judge(int32_t result, gg_observer_id id, const char* kind);
    void compact();

    const gg_sim* owner_;
    gg_observer_id next_id_ = 1;
    int depth_ = 0;
    bool dirty_ = false;
    std::string failure_;
    gg_status failure_status_ = GG_ERR_CALLBACK_FAILED;
    gg_status reported_status_ = GG_OK;  // by the callback being judged
    std::string reported_;
    std::vector<CollisionStream> collisions_;
    int64_t detailed_ = 0;  // detailed collision observers not yet compacted away
    std::vector<Stream<gg_kick_event, gg_kick_callback>> kicks_;
    std::vector<Stream<gg_wall_event, gg_wall_callback>> walls_;
    std::vector<Sampler> samples_;
    std::vector<gg_observer_id> internal_;  // a few per attached measurement
};

}  // namespace gg
