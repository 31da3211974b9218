// Time until two disks moving in straight lines touch.
#pragma once

#include <limits>

#include "geometry/vec.hpp"

namespace gg {

// Relative approach speeds below this fraction of the pair's speeds are
// below the resolution of the velocities themselves: a collision could not
// change them (its velocity change would be under one ulp), so such a pair
// counts as not approaching. Stated in docs/model.md.
inline constexpr double kApproachResolution = 1e-14;

// dr = r_j - r_i (image included), dv = v_j - v_i, sigma2 = sigma^2,
// speed2 = |v_i|^2 + |v_j|^2.
// Returns the smallest t >= 0 with |dr + dv t| = sigma for an approaching
// pair, or +inf. Uses the cancellation-free root c / (-b + sqrt(b^2 - v^2 c))
// of v^2 t^2 + 2 b t + c = 0. A pair found touching or overlapping (c <= 0,
// round-off at contact) while approaching collides at once (t = 0); a pair
// found overlapping while separating is left to separate.
inline double contact_time(const Vec& dr, const Vec& dv, double sigma2, double speed2) {
    const double b = dot(dr, dv);
    if (b >= 0.0) return std::numeric_limits<double>::infinity();
    // Approach speed -b / |dr| against the resolution (squared, no sqrt):
    // (|v_i| + |v_j|)^2 <= 2 speed2.
    if (b * b <= 2.0 * kApproachResolution * kApproachResolution * speed2 * norm2(dr))
        return std::numeric_limits<double>::infinity();
    const double c = norm2(dr) - sigma2;
    if (c <= 0.0) return 0.0;
    const double disc = b * b - norm2(dv) * c;
    if (disc <= 0.0) return std::numeric_limits<double>::infinity();
    return c / (-b + std::sqrt(disc));
}

}  // namespace gg
