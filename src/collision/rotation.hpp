// SPDX-License-Identifier: GPL-3.0-or-later
// The Deltour-Barrat rotation of a post-collision relative velocity, shared
// by the rule of equal smooth disks (collision_rule.cpp) and the general
// rule (general_rule.cpp): the angle, its policies, the rotated vector.
#pragma once

#include <algorithm>
#include <cmath>

#include "collision/collision_rule.hpp"
#include "common/inline.hpp"

namespace gg::rotation {

GG_ALWAYS_INLINE Vec rotate(const Vec& g, double theta) {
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
GG_ALWAYS_INLINE double separating_angle(const Vec& g, const Vec& n, double tmax, Xoshiro256pp& rng) {
    // psi: angle of g measured from n, in [pi/2, 3pi/2] for a separating g.
    double psi = std::atan2(n[0] * g[1] - n[1] * g[0], dot(n, g));
    if (psi < 0.0) psi += 2.0 * kPi;
    const double lo = std::max(-tmax, 0.5 * kPi - psi);
    const double hi = std::min(tmax, 1.5 * kPi - psi);
    if (!(hi > lo)) return 0.0;
    return lo + (hi - lo) * rng.uniform();
}

// g_plain (separating) rotated by a random angle in (-tmax, tmax) under
// `policy`; out's angle, redrawn and separating record what was done.
GG_ALWAYS_INLINE Vec rotated(const Vec& g_plain, const Vec& n, double tmax, RotationPolicy policy,
                             Xoshiro256pp& rng, CollisionRule::Outcome& out) {
    out.angle = tmax * rng.symmetric();
    Vec g_new = rotate(g_plain, out.angle);
    if (dot(n, g_new) > 0.0) {
        switch (policy) {
            case RotationPolicy::Skip:
                g_new = g_plain;
                out.angle = 0.0;
                out.redrawn = true;
                break;
            case RotationPolicy::Resample:
                out.angle = separating_angle(g_plain, n, tmax, rng);
                g_new = rotate(g_plain, out.angle);
                out.redrawn = true;
                break;
            case RotationPolicy::RotateAnyway:
                out.separating = false;  // the pair collides again at once
                break;
        }
    }
    return g_new;
}

}  // namespace gg::rotation
