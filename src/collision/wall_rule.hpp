// SPDX-License-Identifier: GPL-3.0-or-later
// The tangential part of a rough disk's collision with a flat wall
// (docs/walls.md, "The model"), in the convention of the disk-disk rule
// (collision/general_rule.hpp): the wall is a partner of infinite mass and
// moment of inertia that does not move along its face.
//
// n is the unit vector from the disk to the wall, t = (-n_y, n_x); the disk
// has mass m, radius a, moment of inertia I = q m a^2, velocity v_t = t . v
// along the wall and spin w (counter-clockwise). Its contact point, a n from
// the centre, moves along t at g_t = v_t + a w (w z x a n = a w t), which
// becomes -beta g_t (beta = -1: smooth, nothing changes; +1: perfectly
// rough, g_t reversed). The tangential impulse on the disk, -J_t t, is
//
//   J_t = (1 + beta) m_t g_t,   1 / m_t = 1/m + 1/(q m),  m_t = m q / (1 + q),
//
// so v_t -= J_t / m and w -= J_t / (q m a), and the kinetic energy
// (translational and rotational) lost is (m_t / 2)(1 - beta^2) g_t^2. The
// normal part (restitution e_w) is independent of it.
#pragma once

namespace gg {

struct WallTangential {
    double vt, w;  // after
    double lost;   // energy, >= 0
};

inline WallTangential rough_wall_rule(double vt, double w, double m, double a, double q, double beta) {
    const double gt = vt + a * w;
    const double k = (1.0 + beta) * gt / (1.0 + q);  // J_t / (q m)
    const double lost = 0.5 * (m * q / (1.0 + q)) * (1.0 - beta * beta) * gt * gt;
    return {vt - q * k, w - k / a, lost};
}

}  // namespace gg
