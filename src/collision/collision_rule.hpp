// SPDX-License-Identifier: GPL-3.0-or-later
// The collision rule of the paper's eq. (1) with the Deltour-Barrat rotation
// of the post-collision relative velocity.
#pragma once

#include <cstdint>

#include "geometry/vec.hpp"
#include "rng/xoshiro256pp.hpp"

namespace gg {

// Values match gg_rotation_policy.
enum class RotationPolicy : int32_t { RotateAnyway = 0, Resample = 1, Skip = 2 };

// Values match gg_restitution_law: where a collision's normal restitution
// comes from (collision/restitution_law.hpp).
enum class RestitutionLaw : int32_t { Constant = 0, Viscoelastic = 1, Callback = 2 };

// The collision model of a simulation (gg_collision_model, docs/model.md):
// the rule's restitution and rotation, and the TC model's time (collisions
// this soon after a disk's last one are elastic; 0 = off); the tangential
// restitution of rough disks (-1: smooth) and the restitution law.
struct CollisionModel {
    double restitution = 1.0;   // R (the constant law's, and every pair's without its own)
    double rotation_max = 0.0;  // theta_max, radians; 0 = off
    RotationPolicy policy = RotationPolicy::RotateAnyway;
    double tc_time = 0.0;
    double tangential_restitution = -1.0;  // beta in [-1, 1]; -1 = smooth
    RestitutionLaw law = RestitutionLaw::Constant;
    double viscoelastic_delta = 0.0;  // the viscoelastic law's delta, (velocity)^(-1/5)
};

// Rough disks: a tangential restitution other than -1.
inline bool is_rough(const CollisionModel& m) { return m.tangential_restitution != -1.0; }

struct CollisionRule {
    double restitution = 1.0;   // R
    double rotation_max = 0.0;  // theta_max, radians; 0 = off
    RotationPolicy policy = RotationPolicy::RotateAnyway;
    double mass = 1.0;

    // The rule of `model` for disks of mass m.
    static CollisionRule of(const CollisionModel& model, double m) {
        return CollisionRule{model.restitution, model.rotation_max, model.policy, m};
    }

    struct Outcome {
        double normal_speed;       // n . (v_i - v_j) before, > 0 for an approaching pair
        double energy_dissipated;  // (m/4)(1 - R^2) normal_speed^2
        bool separating;           // the new relative velocity points apart (exactly, not as rounded)
        double angle = 0.0;        // rotation applied to the post-collision relative velocity
        bool redrawn = false;      // the first angle pointed inward and the policy replaced it
    };

    // n: unit vector from i to j. Updates vi and vj in place, with
    // restitution R (the rule's own, or 1 for a TC-model elastic collision).
    Outcome apply(Vec& vi, Vec& vj, const Vec& n, Xoshiro256pp& rng, double R) const;

    // apply() for a rule without rotation (rotation_max <= 0), inline so that
    // the engine's collisions without rotation make no call; the same
    // arithmetic, so the same result.
    Outcome reflect(Vec& vi, Vec& vj, const Vec& n, double R) const {
        const double gn = dot(n, vi - vj);
        const Outcome out{gn, 0.25 * mass * (1.0 - R * R) * gn * gn, true};
        const double delta = 0.5 * (1.0 + R) * gn;
        vi -= delta * n;
        vj += delta * n;
        return out;
    }
};

}  // namespace gg
