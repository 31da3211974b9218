// Time until two disks moving in straight lines touch.
#pragma once

#include <limits>

#include "geometry/vec.hpp"

namespace gg {

// dr = r_j - r_i (image included), dv = v_j - v_i, sigma2 = sigma^2.
// Returns the smallest t >= 0 with |dr + dv t| = sigma for an approaching
// pair, or +inf. Uses the cancellation-free root c / (-b + sqrt(b^2 - v^2 c))
// of v^2 t^2 + 2 b t + c = 0. A pair found touching or overlapping (c <= 0,
// round-off at contact) while approaching collides at once (t = 0); a pair
// found overlapping while separating is left to separate.
inline double contact_time(const Vec& dr, const Vec& dv, double sigma2) {
    const double b = dot(dr, dv);
    if (b >= 0.0) return std::numeric_limits<double>::infinity();
    const double c = norm2(dr) - sigma2;
    if (c <= 0.0) return 0.0;
    const double disc = b * b - norm2(dv) * c;
    if (disc <= 0.0) return std::numeric_limits<double>::infinity();
    return c / (-b + std::sqrt(disc));
}

}  // namespace gg
