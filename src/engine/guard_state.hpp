// SPDX-License-Identifier: GPL-3.0-or-later
// The speed limit's state (engine/speed_guard.cpp): what the engine keeps
// to stop a run before a disk's velocity passes GG_MAGNITUDE_LIMIT, and to
// undo the one event that would have.
#pragma once

#include <vector>

#include "engine/motion.hpp"
#include "geometry/vec.hpp"
#include "rng/xoshiro256pp.hpp"

namespace gg {

// kind_limit: each kind's largest velocity component. collision_energy:
// the energy up to which no collision can reach a limit; kick_energy: the
// energy up to which no kick can take a disk past one; quiet_energy the
// less of the two. ceiling: a bound on the energy, the kicks' injected
// energy added to it, made energy_bound() again where it passes
// quiet_energy. energy_ref: the energy at the last new state, balance_ref
// injected less dissipated energy then. undo: what a checked collision
// changes; before_kick: what a checked kick changes.
struct SpeedGuardState {
    std::vector<double> kind_limit;
    double collision_energy = 0.0;
    double kick_energy = 0.0;
    double quiet_energy = 0.0;
    double ceiling = 0.0;
    double energy_ref = 0.0;
    double balance_ref = 0.0;
    struct Undo {
        Vec vi, vj;
        double wi = 0.0, wj = 0.0;
        double ti = 0.0, tj = 0.0;
        Xoshiro256pp rotation;
    };
    Undo undo;
    struct BeforeKick {
        std::vector<Motion> motion;
        RandomStreams streams{1};
        double now = 0.0, epoch = 0.0;
    };
    BeforeKick before_kick;
};

}  // namespace gg
