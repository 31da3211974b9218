// SPDX-License-Identifier: GPL-3.0-or-later
// The host's restitution law as the engine sees it (engine/engine.hpp).
#pragma once

#include <cstdint>
#include <string>

#include "geometry/vec.hpp"

namespace gg {

// What a restitution law given by the host sees of one impact, and what it
// answers (capi/restitution_api.cpp implements it over the C callback).
struct Impact {
    double time;
    int32_t i, j;                  // ids
    int32_t species_i, species_j;  // 0 without a mixture
    double normal_speed;           // n . (v_i - v_j) > 0
    double tangential_speed;       // g_t of the contact points (general_rule.hpp)
    Vec normal, vi, vj;
    double wi, wj;                 // spins (0 for smooth disks)
};
class RestitutionHook {
public:
    virtual ~RestitutionHook() = default;
    // Sets e (and, for rough disks, beta, which holds the model's value on
    // entry); false with `why` when the host's answer is unusable.
    virtual bool restitution(const Impact& impact, double& e, double& beta, std::string& why) = 0;
};

}  // namespace gg
