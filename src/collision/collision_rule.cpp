// SPDX-License-Identifier: GPL-3.0-or-later
#include "collision/collision_rule.hpp"

#include <algorithm>
#include <cmath>

namespace gg {

namespace {

Vec rotate(const Vec& g, double theta) {
    const double c = std::cos(theta), s = std::sin(theta);
    Vec r;
    r[0] = c * g[0] - s * g[1];
    r[1] = s * g[0] + c * g[1];
    return r;
}

// The angles theta in (-tmax, tmax) for which rotating g (already separating,
// n . g <= 0) keeps n . rot(theta) g <= 0 form one interval around 0; draws
// uniformly from it. Combined with a first unconditional draw that was
// rejected, this yields exactly the uniform law on the separating angles,
// i.e. rejection sampling without the loop.
double separating_angle(const Vec& g, const Vec& n, double tmax, Xoshiro256pp& rng) {
    // psi: angle of g measured from n, in [pi/2, 3pi/2] for a separating g.
    double psi = std::atan2(n[0] * g[1] - n[1] * g[0], dot(n, g));
    if (psi < 0.0) psi += 2.0 * kPi;
    const double lo = std::max(-tmax, 0.5 * kPi - psi);
    const double hi = std::min(tmax, 1.5 * kPi - psi);
    if (!(hi > lo)) return 0.0;
    return lo + (hi - lo) * rng.uniform();
}

}  // namespace

CollisionRule::Outcome CollisionRule::apply(Vec& vi, Vec& vj, const Vec& n, Xoshiro256pp& rng,
                                            double R) const {
    if (rotation_max <= 0.0) return reflect(vi, vj, n, R);
    const Vec g = vi - vj;
    const double gn = dot(n, g);
    Outcome out{gn, 0.25 * mass * (1.0 - R * R) * gn * gn, true};
    const Vec g_plain = g - (1.0 + R) * gn * n;  // separating: n . g_plain = -R gn
    out.angle = rotation_max * rng.symmetric();
    Vec g_new = rotate(g_plain, out.angle);
    if (dot(n, g_new) > 0.0) {
        switch (policy) {
            case RotationPolicy::Skip:
                g_new = g_plain;
                out.angle = 0.0;
                out.redrawn = true;
                break;
            case RotationPolicy::Resample:
                out.angle = separating_angle(g_plain, n, rotation_max, rng);
                g_new = rotate(g_plain, out.angle);
                out.redrawn = true;
                break;
            case RotationPolicy::RotateAnyway:
                out.separating = false;  // the pair collides again at once
                break;
        }
    }
    const Vec centre = 0.5 * (vi + vj);
    vi = centre + 0.5 * g_new;
    vj = centre - 0.5 * g_new;
    return out;
}

}  // namespace gg
