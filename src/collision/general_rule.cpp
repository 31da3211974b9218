// SPDX-License-Identifier: GPL-3.0-or-later
#include "collision/general_rule.hpp"

#include <cmath>
#include <limits>

#include "collision/rotation.hpp"

namespace gg {

namespace {

// J_t / (q m a). The configuration keeps q m at least 1 / GG_MAGNITUDE_LIMIT
// (fuzz_mixture found q m = 0: 0 / 0, a NaN spin, then NaN positions), but
// times a tiny radius the product can still leave the normal range: there,
// and only there, divide in turn, so that every other disk keeps these bits.
inline double spin_change(double jt, double qm, double a) {
    const double moment = qm * a;
    return moment >= std::numeric_limits<double>::min() ? jt / moment : jt / qm / a;
}

}  // namespace

CollisionRule::Outcome GeneralRule::apply(Vec& vi, Vec& vj, double* wi, double* wj, const Vec& n,
                                          const ContactPair& p, double e, double beta, Xoshiro256pp& rng,
                                          double& gt) const {
    Vec t;
    t[0] = -n[1];
    t[1] = n[0];
    const Vec g = vi - vj;
    const double gn = dot(n, g);
    const double M = p.mi + p.mj;
    double mu = p.mi * p.mj / M;
    // Masses above ~1e154 each (allowed up to GG_MAGNITUDE_LIMIT) overflow the
    // product: then the order that cannot, only there, so that every other
    // pair keeps these bits (fuzz_mixture: two 1.6e159 disks went NaN).
    if (!std::isfinite(mu)) mu = p.mi * (p.mj / M);
    const bool rough = beta > -1.0;
    gt = dot(t, g) + (rough ? p.ai * *wi + p.aj * *wj : 0.0);
    const double jn = (1.0 + e) * mu * gn;
    double jt = 0.0, mt = 0.0;
    if (rough) {
        mt = 1.0 / (1.0 / p.mi + 1.0 / p.mj + 1.0 / (p.qi * p.mi) + 1.0 / (p.qj * p.mj));
        jt = (1.0 + beta) * mt * gt;
        *wi -= spin_change(jt, p.qi * p.mi, p.ai);
        *wj -= spin_change(jt, p.qj * p.mj, p.aj);
    }
    CollisionRule::Outcome out{gn, 0.5 * mu * (1.0 - e * e) * gn * gn + 0.5 * mt * (1.0 - beta * beta) * gt * gt,
                               true};
    const Vec impulse = jn * n + jt * t;  // on j; -impulse on i
    vi -= impulse * (1.0 / p.mi);
    vj += impulse * (1.0 / p.mj);
    if (rotation_max <= 0.0) return out;
    const Vec g_plain = vi - vj;
    const Vec g_new = rotation::rotated(g_plain, n, rotation_max, policy, rng, out);
    const Vec centre = (p.mi / M) * vi + (p.mj / M) * vj;
    vi = centre + (p.mj / M) * g_new;
    vj = centre - (p.mi / M) * g_new;
    return out;
}

}  // namespace gg
