// SPDX-License-Identifier: GPL-3.0-or-later
// What the engine is given (engine.hpp): the system, the collision model,
// the drive, the mixture and the algorithm's tuning, and the choices they
// imply (which event loop, whether TC times and repeat partners are kept).
#pragma once

#include <cstdint>

#include "collision/collision_rule.hpp"
#include "engine/boundary.hpp"
#include "drive/drive.hpp"
#include "geometry/vec.hpp"
#include "species/species.hpp"

namespace gg {

enum class ComPolicy : int32_t { Subtract = 0, Free = 1 };

// Choices of the algorithm that the internal tests vary; the C interface
// always takes these defaults.
struct EngineTuning {
    // Driven scenes may predict from a near list (else from the grid alone:
    // the same collisions, predicted at other times, so other last bits).
    bool near_list = true;
    // Scales the speed a listed window allows: below 1, collisions leave the
    // list where they need not.
    double near_cap_scale = 1.0;
    // Scales the number of bins a near list's build sorts the disks into:
    // the order of its pairs, never which, so never the trajectory.
    double near_bin_scale = 1.0;
    // A calendar queue in driven scenes too (else a heap there): the same
    // order of events, so never the trajectory.
    bool calendar_queue = false;
};

struct EngineParams {
    int32_t n = 0;
    double box_length = 1.0;
    double diameter = 0.0;  // of every disk; in a mixture the largest species' (cells, near lists)
    double mass = 1.0;      // of every disk (a mixture's are its species')
    CollisionModel model;
    Drive drive;
    ComPolicy com = ComPolicy::Subtract;
    uint64_t seed = 1;
    EngineTuning tuning;
    double inertia = 0.5;   // q = I / (m r^2) of every disk (a mixture's are its species')
    SpeciesTable mixture;   // empty: every disk alike
    Boundary boundary;      // periodic, g = 0 by default (engine/boundary.hpp)
    bool keyed_rotation = false;  // gg_config::rotation_draws == GG_ROTATION_DRAWS_KEYED
};

// The TC model changes a collision only if some collisions are inelastic;
// only then are per-disk last-collision times kept.
inline bool uses_tc_model(const EngineParams& p) {
    return p.model.tc_time > 0.0 &&
           (p.model.restitution != 1.0 || p.model.law != RestitutionLaw::Constant || p.mixture.any_inelastic_pair());
}

// Which version of the event loop a scene runs (Engine::run): the paper's
// gas of equal smooth disks of constant restitution (Plain) pays for
// nothing else. General: masses, species, rough disks or a restitution law,
// each paid per collision; Sized: also contact distances per pair (paid per
// pair a prediction tests).
enum class Physics : uint8_t { Plain, General, Sized };
// Each also in a Lees-Edwards box (Sheared<P>, engine_shear.cpp): only its
// loop pays for the sliding images.
struct PlainPhysics {
    static constexpr bool kSized = false, kGeneral = false, kShear = false;
};
struct GeneralPhysics {
    static constexpr bool kSized = false, kGeneral = true, kShear = false;
};
struct SizedPhysics {
    static constexpr bool kSized = true, kGeneral = true, kShear = false;
};
template <class P>
struct Sheared {
    static constexpr bool kSized = P::kSized, kGeneral = P::kGeneral, kShear = true;
};
// Spins are kept for rough disks and at rough walls (also with smooth
// disk-disk collisions, which leave them as they are).
inline bool keeps_spins(const EngineParams& p) { return is_rough(p.model) || p.boundary.rough_walls(); }
inline Physics physics_of(const EngineParams& p) {
    if (!p.mixture.empty() && p.mixture.sized()) return Physics::Sized;
    if (!p.mixture.empty() || keeps_spins(p) || p.model.law != RestitutionLaw::Constant) return Physics::General;
    return Physics::Plain;
}

// Only "rotate anyway" leaves pairs approaching after a collision, so only
// then are immediate repeats possible and the partner each disk left
// approaching is kept.
inline bool tracks_repeats(const EngineParams& p) {
    return p.model.rotation_max > 0.0 && p.model.policy == RotationPolicy::RotateAnyway;
}

// phi = pi N sigma^2 / (4 L^2); a mixture's, the sum of its disks' areas over L^2.
// Where a diameter's square or the box's would leave the normal range (a
// diameter of 1e-150 L), the squares are taken relative to the box: squared
// one by one they would lose their bits, and gg_sim_get_config's area
// fraction would disagree with its own diameter (found by fuzz_mixture).
inline double area_fraction(const EngineParams& p) {
    const double L = p.box_length;
    constexpr double kSafe = 1e-290;
    if (!p.mixture.empty()) {
        const double d_min = p.mixture.smallest_diameter(), d_max = p.mixture.largest_diameter();
        if (d_min * d_min > kSafe && L * L > kSafe) return p.mixture.disk_area() / (L * L);
        return p.mixture.disk_area_in(d_max) * (d_max / L) * (d_max / L);
    }
    if (p.diameter * p.diameter > kSafe && L * L > kSafe) return kPi * p.n * p.diameter * p.diameter / (4.0 * L * L);
    return 0.25 * kPi * p.n * (p.diameter / L) * (p.diameter / L);
}

}  // namespace gg
