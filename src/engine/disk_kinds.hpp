// SPDX-License-Identifier: GPL-3.0-or-later
// What each disk is, for the engine's general collisions (engine/physics
// kinds General and Sized, engine.hpp): its species' mass, radius, moment of
// inertia and kick amplitude, each pair's restitution, and the disks' spins.
// Everything per disk is indexed by slot, like the engine's own arrays, and
// follows the storage order (permute). The paper's gas keeps none of it: one
// kind, no per-disk arrays, no spins.
#pragma once

#include <cstdint>
#include <vector>

#include "collision/collision_rule.hpp"
#include "species/species.hpp"

namespace gg {

class DiskKinds {
public:
    struct Kind {
        double mass = 1.0;
        double radius = 0.0;
        double inertia = 0.5;  // q = I / (m r^2)
        double amplitude = 0.0;
    };

    // From a mixture's table (species by id, put into slots by slot_of), or
    // for n disks alike (mass, diameter, q, amplitude); spins kept if the
    // model is rough or `rough_walls`.
    void build(int32_t n, const SpeciesTable& table, double mass, double diameter, double inertia, double amplitude,
               const CollisionModel& model, const std::vector<int32_t>& slot_of, bool rough_walls);
    // The pairs' restitutions under a new model (pairs without their own
    // value follow its restitution); spins start at 0 for a model that is
    // the first to be rough.
    void set_model(const CollisionModel& model, const SpeciesTable& table);

    int32_t count() const { return static_cast<int32_t>(kinds_.size()); }
    int32_t species(int32_t slot) const { return species_.empty() ? 0 : species_[static_cast<size_t>(slot)]; }
    const Kind& of(int32_t slot) const { return kinds_[static_cast<size_t>(species(slot))]; }
    const Kind& kind(int32_t s) const { return kinds_[static_cast<size_t>(s)]; }
    bool equal_masses() const { return equal_masses_; }
    // Per slot; kept only where diameters differ (Physics::Sized).
    const double* radii() const { return radius_.data(); }
    double pair_restitution(int32_t slot_i, int32_t slot_j) const {
        return restitution_[static_cast<size_t>(species(slot_i)) * kinds_.size() + static_cast<size_t>(species(slot_j))];
    }

    bool has_spin() const { return !spin_.empty(); }
    std::vector<double>& spins() { return spin_; }
    const std::vector<double>& spins() const { return spin_; }
    void set_spins(std::vector<double> w) { spin_ = std::move(w); }

    // Per-slot arrays follow a renumbering: new slot k holds old slot old_of[k].
    void permute(const std::vector<int32_t>& old_of);

private:
    std::vector<Kind> kinds_;
    std::vector<double> restitution_;  // S x S, resolved
    bool equal_masses_ = true;
    int32_t n_ = 0;
    std::vector<int32_t> species_;  // per slot; empty without a mixture
    std::vector<double> radius_;    // per slot; empty unless diameters differ
    std::vector<double> spin_;      // per slot; empty unless some model was rough
};

}  // namespace gg
