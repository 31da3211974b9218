// SPDX-License-Identifier: GPL-3.0-or-later
#include "collision/collision_rule.hpp"

#include "collision/rotation.hpp"

namespace gg {

CollisionRule::Outcome CollisionRule::apply(Vec& vi, Vec& vj, const Vec& n, Xoshiro256pp& rng,
                                            double R) const {
    if (rotation_max <= 0.0) return reflect(vi, vj, n, R);
    const Vec g = vi - vj;
    const double gn = dot(n, g);
    Outcome out{gn, 0.25 * mass * (1.0 - R * R) * gn * gn, true};
    const Vec g_plain = g - (1.0 + R) * gn * n;  // separating: n . g_plain = -R gn
    const Vec g_new = rotation::rotated(g_plain, n, rotation_max, policy, rng, out);
    const Vec centre = 0.5 * (vi + vj);
    vi = centre + 0.5 * g_new;
    vj = centre - 0.5 * g_new;
    return out;
}

}  // namespace gg
