// SPDX-License-Identifier: GPL-3.0-or-later
// What General and Sized scenes do beyond the paper's gas (engine.hpp,
// Physics): the collision of disks of any masses, sizes and roughness with
// a restitution from the pair, a law or the host; kicks of per-species
// amplitude on disks of per-species mass; the energies with those masses.
#include <cmath>
#include <limits>

#include "collision/restitution_law.hpp"
#include "common/number_text.hpp"
#include "engine/engine.hpp"

namespace gg {


// The normal restitution of slots i and j meeting at time t along n (and the
// tangential one, which holds the model's on entry), before the TC model:
// the pair's own (constant law), the viscoelastic law's, or the host's.
// False, with law_failure_ set, if the host's answer cannot be used; nothing
// has changed then.
bool Engine::law_restitution(int32_t i, int32_t j, double t, const Vec& n, double& e, double& beta) {
    const Motion& a = motion_[i];
    const Motion& b = motion_[j];
    const double gn = dot(n, a.v - b.v);
    switch (params_.model.law) {
        case RestitutionLaw::Constant:
            e = kinds_.pair_restitution(i, j);
            return true;
        case RestitutionLaw::Viscoelastic:
            e = viscoelastic_restitution(gn, params_.model.viscoelastic_delta);
            return true;
        case RestitutionLaw::Callback:
            break;
    }
    Impact im{};
    im.time = t;
    im.i = id_of_[i];
    im.j = id_of_[j];
    im.species_i = kinds_.species(i);
    im.species_j = kinds_.species(j);
    im.normal_speed = gn;
    im.normal = n;
    im.vi = velocity_at_slot(i);
    im.vj = velocity_at_slot(j);
    Vec tangent;
    tangent[0] = -n[1];
    tangent[1] = n[0];
    im.tangential_speed = dot(tangent, a.v - b.v);
    if (kinds_.has_spin()) {
        im.wi = kinds_.spins()[static_cast<size_t>(i)];
        im.wj = kinds_.spins()[static_cast<size_t>(j)];
        im.tangential_speed += kinds_.of(i).radius * im.wi + kinds_.of(j).radius * im.wj;
    }
    std::string why;
    double e_host = params_.model.restitution, beta_host = beta;
    const bool answered = restitution_hook_ && restitution_hook_->restitution(im, e_host, beta_host, why);
    const bool rough = is_rough(params_.model);
    if (answered && e_host >= 0.0 && e_host <= 1.0 && (!rough || (beta_host >= -1.0 && beta_host <= 1.0))) {
        e = e_host;
        if (rough) beta = beta_host;
        return true;
    }
    const std::string where = " for the collision of disks " + std::to_string(im.i) + " and " + std::to_string(im.j) +
                              " at t = " + number_text(t) + " (normal speed " + number_text(gn) + "); the collision was not processed";
    if (!answered)
        law_failure_ = "the restitution callback failed" + (why.empty() ? std::string() : ": " + why) + where;
    else if (!(e_host >= 0.0 && e_host <= 1.0))
        law_failure_ = "the restitution callback returned the normal restitution " + number_text(e_host) +
                       ", which is not in [0, 1]" + where;
    else
        law_failure_ = "the restitution callback returned the tangential restitution " + number_text(beta_host) +
                       ", which is not in [-1, 1]" + where;
    return false;
}

// The plain rule's collision of slots i and j at time t along n, R, its
// angles from the keyed generator of the collision.
CollisionRule::Outcome Engine::collide_keyed(int32_t i, int32_t j, double t, const Vec& n, double R) {
    Xoshiro256pp keyed = keyed_rotation(i, j, t);
    return rule_.apply(motion_[static_cast<size_t>(i)].v, motion_[static_cast<size_t>(j)].v, n, keyed, R);
}

// The collision of slots i and j at time t along n (touching, approaching):
// velocities and spins updated by the general rule, the TC model applied
// after the law. `d` gets the rule's part of the detailed record, every
// field. False if the host's law refused it (nothing changed).
bool Engine::collide_general(int32_t i, int32_t j, double t, const Vec& n, CollisionRule::Outcome& out,
                             GeneralCollision& d) {
    double e = 1.0, beta = params_.model.tangential_restitution;
    if (!law_restitution(i, j, t, n, e, beta)) return false;
    d.tc_elastic = false;
    if (!last_collision_.empty()) {
        const double tc = params_.model.tc_time;
        const bool recent = t - last_collision_[i] < tc || t - last_collision_[j] < tc;
        last_collision_[i] = last_collision_[j] = t;
        if (recent && e != 1.0) {
            e = 1.0;
            d.tc_elastic = true;
        }
    }
    const DiskKinds::Kind& ki = kinds_.of(i);
    const DiskKinds::Kind& kj = kinds_.of(j);
    const ContactPair pair{ki.mass, kj.mass, ki.radius, kj.radius, ki.inertia, kj.inertia};
    double* wi = kinds_.has_spin() ? &kinds_.spins()[static_cast<size_t>(i)] : nullptr;
    double* wj = kinds_.has_spin() ? &kinds_.spins()[static_cast<size_t>(j)] : nullptr;
    if (!is_rough(params_.model)) beta = -1.0;
    d.species_i = kinds_.species(i);
    d.species_j = kinds_.species(j);
    d.wi_before = wi ? *wi : 0.0;
    d.wj_before = wj ? *wj : 0.0;
    Xoshiro256pp keyed;
    Xoshiro256pp& angles = keyed_rotation_ ? (keyed = keyed_rotation(i, j, t)) : rng_.rotation;
    out = general_rule_.apply(motion_[i].v, motion_[j].v, wi, wj, n, pair, e, beta, angles,
                              d.contact_tangential_speed);
    d.wi_after = wi ? *wi : 0.0;
    d.wj_after = wj ? *wj : 0.0;
    d.restitution = e;
    d.tangential_restitution = beta;
    return true;
}

// The kick of General and Sized scenes (Engine::kick_all's): disk slot k
// from lane k mod kKickLanes, its species' amplitude; returns the energy
// gained (masses included), `momentum` the sum of the new momenta and
// `fastest2` the largest squared new speed.
double Engine::kick_all_general(Vec& momentum, double& fastest2) {
    const double dt = now_ - epoch_;
    Xoshiro256pp* const gens[kKickLanes] = {&rng_.kicks, &rng_.kick_lanes[0], &rng_.kick_lanes[1],
                                            &rng_.kick_lanes[2]};
    const bool uniform = params_.drive.distribution == KickDistribution::Uniform;
    // Uniform draws as the paper's kick makes them (XoshiroLanes, 52 bits),
    // Gaussian ones from each lane's own generator.
    XoshiroLanes lanes(gens);
    double gain = 0.0;
    Vec p;
    fastest2 = 0.0;
    for (int32_t k = 0, l = 0; k < params_.n; ++k, l = (l + 1) % kKickLanes) {
        Motion& d = motion_[static_cast<size_t>(k)];
        const DiskKinds::Kind& kind = kinds_.of(k);
        d.r += d.v * dt;
        Vec xi;
        if (uniform) {
            for (int c = 0; c < kDim; ++c) xi[c] = kind.amplitude * lanes.symmetric(l);
        } else {
            const double s = kind.amplitude / std::sqrt(3.0);
            for (int c = 0; c < kDim; ++c) xi[c] = s * gens[l]->normal();
        }
        gain += kind.mass * (dot(d.v, xi) + 0.5 * norm2(xi));
        d.v += xi;
        p += kind.mass * d.v;
        fastest2 = std::max(fastest2, norm2(d.v));
    }
    if (uniform) lanes.store(gens);
    epoch_ = now_;
    momentum = p;
    return gain;
}

double Engine::total_mass() const {
    if (kinds_.count() == 1) return kinds_.kind(0).mass * params_.n;
    CompensatedSum s;
    for (int32_t k = 0; k < params_.n; ++k) s.add(kinds_.of(k).mass);
    return s.value();
}

double Engine::rotational_energy() const {
    if (!kinds_.has_spin()) return 0.0;
    CompensatedSum s;
    for (int32_t k = 0; k < params_.n; ++k) {
        const DiskKinds::Kind& kind = kinds_.of(k);
        const double w = kinds_.spins()[static_cast<size_t>(k)];
        s.add(0.5 * kind.inertia * kind.mass * kind.radius * kind.radius * w * w);
    }
    return s.value();
}

void Engine::set_pair_restitution(int32_t a, int32_t b, double r) {
    const size_t s = params_.mixture.species.size();
    params_.mixture.restitution[static_cast<size_t>(a) * s + static_cast<size_t>(b)] = r;
    params_.mixture.restitution[static_cast<size_t>(b) * s + static_cast<size_t>(a)] = r;
    set_collision_model(params_.model);
}

void Engine::set_spins(const std::vector<double>& w) {
    if (!kinds_.has_spin()) kinds_.spins().assign(static_cast<size_t>(params_.n), 0.0);
    for (size_t k = 0; k < motion_.size(); ++k) kinds_.spins()[k] = w[static_cast<size_t>(id_of_[k])];
    injected_.reset();
    shear_.injected.reset();
    dissipated_.reset();
    initial_energy_ = kinetic_energy() + rotational_energy();
    note_new_energy(initial_energy_);
}

}  // namespace gg
