// SPDX-License-Identifier: GPL-3.0-or-later
// The host's restitution law (gg_sim_set_restitution_callback) as the
// engine's RestitutionHook: the impact as a gg_impact, the callback called
// with the simulation read-only, its status judged.
#pragma once

#include <string>

#include "engine/engine.hpp"
#include "granulargas/granulargas.h"
#include "observers/observer_registry.hpp"

namespace gg {

class HostRestitution final : public RestitutionHook {
public:
    explicit HostRestitution(ObserverRegistry& registry) : registry_(registry) {}
    void set(gg_restitution_callback callback, void* user) {
        callback_ = callback;
        user_ = user;
    }
    bool set() const { return callback_ != nullptr; }

    bool restitution(const Impact& im, double& e, double& beta, std::string& why) override {
        gg_impact c{};
        c.struct_size = sizeof c;
        c.time = im.time;
        c.i = im.i;
        c.j = im.j;
        c.species_i = im.species_i;
        c.species_j = im.species_j;
        c.normal_speed = im.normal_speed;
        c.tangential_speed = im.tangential_speed;
        for (int k = 0; k < 2; ++k) {
            c.normal[k] = im.normal[k];
            c.vi[k] = im.vi[k];
            c.vj[k] = im.vj[k];
        }
        c.wi = im.wi;
        c.wj = im.wj;
        registry_.enter_callback();
        const int32_t r = callback_(user_, &c, &e, &beta);
        registry_.leave_callback();
        if (r == GG_CONTINUE) return true;
        why = "it returned " + std::to_string(r) + " (not GG_CONTINUE)";
        return false;
    }

private:
    ObserverRegistry& registry_;
    gg_restitution_callback callback_ = nullptr;
    void* user_ = nullptr;
};

}  // namespace gg
