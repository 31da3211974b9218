// SPDX-License-Identifier: GPL-3.0-or-later
// The collision of two disks of any masses and sizes, smooth or rough
// (docs/mixtures.md, "The collision"), with the Deltour-Barrat
// rotation of CollisionRule as an independent option.
//
// n is the unit vector from i to j at contact, t = (-n_y, n_x), g = v_i - v_j.
// Disk k has mass m_k, radius a_k, moment of inertia I_k = q_k m_k a_k^2 and
// angular velocity w_k (counter-clockwise). The relative velocity of the
// contact points is g + (a_i w_i + a_j w_j) t: its normal part g_n = n . g
// becomes -e g_n, its tangential part g_t = t . g + a_i w_i + a_j w_j
// becomes -beta g_t (beta = -1: smooth, w untouched; +1: perfectly rough).
// The impulses on i, -J_n n - J_t t (and the opposite on j), are
//
//   J_n = (1 + e) mu g_n,       mu = m_i m_j / (m_i + m_j),
//   J_t = (1 + beta) m_t g_t,   1 / m_t = 1/m_i + 1/m_j + 1/(q_i m_i) + 1/(q_j m_j),
//
// and the spins change by w_k -= J_t / (q_k m_k a_k). The kinetic energy
// (translational and rotational) lost is
//
//   dE = (mu / 2)(1 - e^2) g_n^2 + (m_t / 2)(1 - beta^2) g_t^2,
//
// which is (m/4)(1 - R^2) g_n^2 for equal smooth disks. Afterwards the
// translational relative velocity may be rotated about the pair's centre of
// mass (momentum and |g'| kept, so dE is unchanged).
#pragma once

#include "collision/collision_rule.hpp"

namespace gg {

// The two disks of a collision.
struct ContactPair {
    double mi, mj;  // masses
    double ai, aj;  // radii
    double qi, qj;  // I / (m a^2)
};

struct GeneralRule {
    double rotation_max = 0.0;
    RotationPolicy policy = RotationPolicy::RotateAnyway;

    // Updates vi, vj and (rough: beta > -1) *wi, *wj in place, with normal
    // restitution e and tangential restitution beta. Sets gt to g_t before
    // the collision (contact points; t . g for smooth disks). The outcome's
    // energy is dE above.
    CollisionRule::Outcome apply(Vec& vi, Vec& vj, double* wi, double* wj, const Vec& n, const ContactPair& p,
                                 double e, double beta, Xoshiro256pp& rng, double& gt) const;
};

}  // namespace gg
