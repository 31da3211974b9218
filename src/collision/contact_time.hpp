// SPDX-License-Identifier: GPL-3.0-or-later
// Time until two disks moving in straight lines touch.
#pragma once

#include <limits>

#include "geometry/vec.hpp"

namespace gg {

// Relative approach speeds below this fraction of the pair's speeds are
// below the resolution of the velocities themselves: a collision could not
// change them (its velocity change would be under one ulp), so such a pair
// counts as not approaching. Stated in docs/model_limits.md.
inline constexpr double kApproachResolution = 1e-14;

// dr = r_j - r_i (image included), vi and vj the velocities (dv = vj - vi),
// sigma2 = sigma^2.
// Returns the smallest t >= 0 with |dr + dv t| = sigma for an approaching
// pair, or +inf. Uses the cancellation-free root c / (-b + sqrt(b^2 - v^2 c))
// of v^2 t^2 + 2 b t + c = 0. A pair found touching or overlapping (c <= 0,
// round-off at contact) while approaching collides at once (t = 0); a pair
// found overlapping while separating is left to separate.
//
// The tests run cheapest first: most candidate pairs are separating (b >= 0)
// or approach but miss (c > 0 with a negative discriminant), and those are
// turned away before the resolution test needs the pair's speeds.
inline double contact_time(const Vec& dr, const Vec& vi, const Vec& vj, double sigma2) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const Vec dv = vj - vi;
    const double b = dot(dr, dv);
    if (b >= 0.0) return inf;
    const double r2 = norm2(dr);
    const double c = r2 - sigma2;
    const double disc = b * b - norm2(dv) * c;
    if (c > 0.0 && disc <= 0.0) return inf;
    // Approach speed -b / |dr| against the resolution (squared, no sqrt):
    // (|v_i| + |v_j|)^2 <= 2 (|v_i|^2 + |v_j|^2).
    const double speed2 = norm2(vi) + norm2(vj);
    if (b * b <= 2.0 * kApproachResolution * kApproachResolution * speed2 * r2) return inf;
    if (c <= 0.0) return 0.0;
    return c / (-b + std::sqrt(disc));
}

}  // namespace gg
