// SPDX-License-Identifier: GPL-3.0-or-later
// What the engine tells the outside world. The engine knows nothing of the C
// callbacks; the observer registry implements this interface. A scene with
// no observers has no sink and pays one predictable branch per event.
#pragma once

#include <cstdint>

#include "geometry/vec.hpp"

namespace gg {

enum class Control { Continue, Stop, Fail };

// What only detailed observers receive; built only when one is registered.
struct CollisionDetail {
    Vec vi_before, vj_before;
    Vec vi_after, vj_after;
    Vec normal;               // unit, from i to j
    double rotation_angle;    // radians, applied to the post-collision relative velocity
    double restitution;       // R applied (1 for an elastic TC-model collision)
    bool repeat;              // an immediate repeat (docs/model.md)
    bool leaves_approaching;  // the pair still approaches after it (rotate anyway)
    bool tc_elastic;          // made elastic by the TC model
    bool angle_redrawn;       // the first angle pointed inward and the policy replaced it
    // General and Sized scenes only (else as below): species, spins before
    // and after, the tangential restitution applied and g_t of the contact
    // points before (collision/general_rule.hpp).
    int32_t species_i = 0, species_j = 0;
    double wi_before = 0.0, wj_before = 0.0, wi_after = 0.0, wj_after = 0.0;
    double tangential_restitution = -1.0;
    double contact_tangential_speed = 0.0;
    // (-n_y, n_x) . (v_i - v_j) before the collision.
    double tangential_speed() const {
        Vec tangent;
        tangent[0] = -normal[1];
        tangent[1] = normal[0];
        return dot(tangent, vi_before - vj_before);
    }
};

// What the general collision rule adds to a record (engine_general.cpp),
// filled at every collision of General and Sized scenes: every field is
// written, so it needs no initialisation.
struct GeneralCollision {
    double restitution, tangential_restitution, contact_tangential_speed;
    double wi_before, wj_before, wi_after, wj_after;
    int32_t species_i, species_j;
    bool tc_elastic;
};

struct CollisionRecord {
    double time;
    int32_t i, j;
    double x, y;  // midpoint, wrapped into the box
    double normal_speed;
    double energy_dissipated;
    const CollisionDetail* detail = nullptr;  // set when wants_collision_details()
};

// One collision of a disk with a wall (engine_walls.cpp), built only when a
// wall observer is registered. Normal velocities are along the wall's
// inward normal; `wall` is the gg_wall value.
struct WallImpact {
    double wall_velocity, vn_before, vn_after;
    double restitution, energy_dissipated, energy_injected;
    bool elastic, moving;
    // Along the wall's tangent (gg_wall_event's), and the spin.
    double vt_before, vt_after, spin_before, spin_after, tangential_restitution;
};
struct WallRecord {
    double time;
    int32_t disk;  // id
    int32_t wall;
    double x, y;   // the centre at contact, wrapped into the box
    WallImpact impact;
};

struct KickRecord {
    double time;
    int64_t index;
    double energy_injected;
};

class EventSink {
public:
    virtual ~EventSink() = default;
    virtual bool wants_collisions() const = 0;
    // A detailed collision observer is registered: the engine then fills
    // CollisionRecord::detail.
    virtual bool wants_collision_details() const = 0;
    virtual bool wants_kicks() const = 0;
    // A wall observer is registered (asked only at wall collisions).
    virtual bool wants_wall_collisions() const = 0;
    virtual Control on_collision(const CollisionRecord& c) = 0;
    virtual Control on_wall_collision(const WallRecord& w) = 0;
    virtual Control on_kick(const KickRecord& k) = 0;
    // Earliest pending sample time, +inf if none.
    virtual double next_sample_time() const = 0;
    // Delivers every sample due at time t (the engine has set its clock to t).
    virtual Control on_sample(double t) = 0;
    // Delivers buffered batches; called when an advance call ends.
    virtual Control flush() = 0;
};

}  // namespace gg
