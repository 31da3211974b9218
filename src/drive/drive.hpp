// SPDX-License-Identifier: GPL-3.0-or-later
// The energy input: when kicks happen and what each disk receives.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "geometry/vec.hpp"
#include "rng/xoshiro256pp.hpp"

namespace gg {

enum class DriveKind : int32_t { None = 0, Periodic = 1, Poisson = 2 };
enum class KickDistribution : int32_t { Uniform = 0, Gaussian = 1 };

struct Drive {
    DriveKind kind = DriveKind::None;
    KickDistribution distribution = KickDistribution::Uniform;
    double period = 0.0;     // T
    double amplitude = 0.0;  // dV

    // Time of kick number k+1 given that kick k happened at t_k. Periodic
    // kicks are computed as (k+1) T, never accumulated, so they do not drift.
    double next_kick_time(int64_t kicks_done, double t_last, Xoshiro256pp& times) const {
        switch (kind) {
            case DriveKind::Periodic:
                return static_cast<double>(kicks_done + 1) * period;
            case DriveKind::Poisson:
                return t_last + period * times.exponential();
            case DriveKind::None:
                break;
        }
        return std::numeric_limits<double>::infinity();
    }

    // One velocity increment. Uniform components in [-dV, dV] have variance
    // dV^2 / 3; the Gaussian option uses the same variance.
    Vec increment(Xoshiro256pp& rng) const {
        if (distribution == KickDistribution::Uniform) return uniform_increment(rng);
        Vec xi;
        {
            const double s = amplitude / std::sqrt(3.0);
            for (int d = 0; d < kDim; ++d) xi[d] = s * rng.normal();
        }
        return xi;
    }
    // increment() for the uniform distribution, for loops that decide once.
    Vec uniform_increment(Xoshiro256pp& rng) const {
        Vec xi;
        for (int d = 0; d < kDim; ++d) xi[d] = amplitude * rng.symmetric();
        return xi;
    }
};

}  // namespace gg
