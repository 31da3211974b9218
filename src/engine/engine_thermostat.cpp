// SPDX-License-Identifier: GPL-3.0-or-later
// What a kick does beyond the paper's in a sheared box, and the thermostat
// (DriveKind::Thermostat, docs/shear.md): both act on the velocities
// relative to the flow, c = v - u(y), with u the uniform shear flow
// u_x = gamma_dot (y - L/2) in a sheared box (continuous across the
// sliding images, so a disk's y need not be wrapped: an image at y + L
// moves gamma_dot L faster, as its flow does) and, unsheared, the
// centre-of-mass velocity.
#include <cmath>

#include "engine/engine.hpp"

namespace gg {

// apply_kick in a sheared box or with the thermostat (now_ is the kick's
// time, the epoch moved under gravity): the thermostat's rescaling, or the
// paper's increments with the mean peculiar velocity removed.
double Engine::apply_kick_in_flow(double& speed) {
    if (params_.drive.kind == DriveKind::Thermostat) return apply_thermostat(speed);
    const bool plain = kinds_.count() == 1 && params_.mixture.empty();
    Vec vsum;
    double fastest2 = 0.0;
    const double injected = plain ? params_.mass * kick_all(vsum, fastest2) : kick_all_general(vsum, fastest2);
    speed = std::sqrt(fastest2);
    if (params_.com != ComPolicy::Subtract) return injected;
    return injected + remove_peculiar_mean(plain ? params_.mass * vsum : vsum, speed);
}

// The sheared kick's centre-of-mass removal: the mean peculiar velocity
// (the momentum less the flow's, sum m_k u(y_k), over the total mass)
// taken from every disk, so that the gas stays at rest in the frame of
// the imposed flow. (The lab mean velocity is the flow's mean over the
// disks' heights, gamma_dot (<y> - L/2), which fluctuates: removing it
// would make the gas slip against the boundary.) Every disk is at now_,
// the epoch. `momentum` is the sum of m v; returns the energy this changes
// and widens `speed` by the removed velocity.
double Engine::remove_peculiar_mean(const Vec& momentum, double& speed) {
    const double half = 0.5 * params_.box_length;
    const bool equal = kinds_.count() == 1;
    double ysum = 0.0;
    for (int32_t k = 0; k < params_.n; ++k)
        ysum += (equal ? 1.0 : kinds_.of(k).mass) * (motion_[static_cast<size_t>(k)].r[1] - half);
    const double total = total_mass();
    if (equal) ysum *= kinds_.kind(0).mass;
    Vec c = momentum;
    c[0] -= params_.boundary.shear_rate * ysum;
    c = c * (1.0 / total);
    for (Motion& d : motion_) d.v -= c;
    speed += std::sqrt(norm2(c));
    return 0.5 * total * norm2(c) - dot(c, momentum);
}

// The thermostat at now_: every disk moved to the present (the epoch
// follows), and its velocity relative to the flow scaled by the one factor
// that makes sum m |c|^2 / (2 N) the drive's temperature. A gas with no
// peculiar motion at all cannot be scaled and is left as it is. Returns the
// kinetic energy this changed (either sign); `speed` gets the largest speed.
double Engine::apply_thermostat(double& speed) {
    const double dt = now_ - epoch_;
    if (dt != 0.0)
        for (Motion& d : motion_) d.r += d.v * dt;
    epoch_ = now_;
    const bool sheared = shear_.on;
    const double g = params_.boundary.shear_rate, half = 0.5 * params_.box_length;
    const Vec mean = sheared ? Vec{} : mean_velocity();
    const auto flow = [&](const Motion& d) {
        Vec u = mean;
        if (sheared) u[0] = g * (d.r[1] - half);
        return u;
    };
    CompensatedSum twice_k;
    for (int32_t k = 0; k < params_.n; ++k) {
        const Motion& d = motion_[static_cast<size_t>(k)];
        twice_k.add(kinds_.of(k).mass * norm2(d.v - flow(d)));
    }
    const double temperature = 0.5 * twice_k.value() / params_.n;
    double fastest2 = 0.0;
    CompensatedSum gain;
    const double s = temperature > 0.0 ? std::sqrt(params_.drive.temperature / temperature) : 1.0;
    for (int32_t k = 0; k < params_.n; ++k) {
        Motion& d = motion_[static_cast<size_t>(k)];
        if (temperature > 0.0) {
            const Vec u = flow(d);
            const Vec v = u + s * (d.v - u);
            gain.add(0.5 * kinds_.of(k).mass * (norm2(v) - norm2(d.v)));
            d.v = v;
        }
        fastest2 = std::max(fastest2, norm2(d.v));
    }
    speed = std::sqrt(fastest2);
    return gain.value();
}

}  // namespace gg
