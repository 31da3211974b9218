// SPDX-License-Identifier: GPL-3.0-or-later
// The energy input: when kicks happen and what each disk receives.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "geometry/vec.hpp"
#include "rng/xoshiro256pp.hpp"

namespace gg {

// Thermostat: no kicks; at every t = k T the velocities relative to the
// flow are scaled to the temperature `temperature` (engine_thermostat.cpp).
enum class DriveKind : int32_t { None = 0, Periodic = 1, Poisson = 2, Thermostat = 3 };
enum class KickDistribution : int32_t { Uniform = 0, Gaussian = 1 };

struct Drive {
    DriveKind kind = DriveKind::None;
    KickDistribution distribution = KickDistribution::Uniform;
    double period = 0.0;     // T
    double amplitude = 0.0;  // dV
    double temperature = 0.0;  // the thermostat's kT (energy), Thermostat only

    // Time of kick number k+1 given that kick k happened at t_k. Periodic
    // kicks are computed as (k+1) T, never accumulated, so they do not drift.
    double next_kick_time(int64_t kicks_done, double t_last, Xoshiro256pp& times) const {
        switch (kind) {
            case DriveKind::Periodic:
            case DriveKind::Thermostat:
                return static_cast<double>(kicks_done + 1) * period;
            case DriveKind::Poisson:
                return t_last + period * times.exponential();
            case DriveKind::None:
                break;
        }
        return std::numeric_limits<double>::infinity();
    }

    // The increments (docs/model.md, "Driving"); components independent,
    // of variance dV^2 / 3 in both distributions.
    // - Uniform (the paper's): each component dV u, u uniform in [-1, 1) in
    //   steps of 2^-51, made from a 64-bit output r of xoshiro256++ as
    //   (2 + (r >> 12) 2^-51) - 3, which is exact (XoshiroLanes::symmetric;
    //   the kick pass of engine/kick_pass.hpp draws x then y for each disk,
    //   disk slot k from lane k mod kKickLanes).
    // - Gaussian: each component dV / sqrt(3) times a standard normal
    //   (Xoshiro256pp::normal, the Marsaglia polar method), drawn here.
    Vec gaussian_increment(Xoshiro256pp& rng) const {
        Vec xi;
        const double s = amplitude / std::sqrt(3.0);
        for (int d = 0; d < kDim; ++d) xi[d] = s * rng.normal();
        return xi;
    }
};

}  // namespace gg
