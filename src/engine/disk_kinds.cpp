// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/disk_kinds.hpp"

namespace gg {

void DiskKinds::build(int32_t n, const SpeciesTable& table, double mass, double diameter, double inertia,
                      double amplitude, const CollisionModel& model, const std::vector<int32_t>& slot_of,
                      bool rough_walls) {
    n_ = n;
    kinds_.clear();
    species_.clear();
    radius_.clear();
    if (table.empty()) {
        kinds_.push_back(Kind{mass, 0.5 * diameter, inertia, amplitude});
    } else {
        for (const Species& s : table.species) kinds_.push_back(Kind{s.mass, 0.5 * s.diameter, s.inertia, s.kick_amplitude});
        species_.assign(static_cast<size_t>(n), 0);
        for (int32_t id = 0; id < n; ++id)
            species_[static_cast<size_t>(slot_of[static_cast<size_t>(id)])] = table.of_disk[static_cast<size_t>(id)];
        if (table.sized()) {
            radius_.resize(static_cast<size_t>(n));
            for (int32_t k = 0; k < n; ++k) radius_[static_cast<size_t>(k)] = of(k).radius;
        }
    }
    equal_masses_ = true;
    for (const Kind& k : kinds_) equal_masses_ = equal_masses_ && k.mass == kinds_.front().mass;
    spin_.clear();
    if (rough_walls) spin_.assign(static_cast<size_t>(n), 0.0);
    set_model(model, table);
}

void DiskKinds::set_model(const CollisionModel& model, const SpeciesTable& table) {
    const size_t s = kinds_.size();
    restitution_.assign(s * s, model.restitution);
    if (!table.empty())
        for (size_t a = 0; a < s; ++a)
            for (size_t b = 0; b < s; ++b)
                restitution_[a * s + b] = table.pair_restitution(static_cast<int32_t>(a), static_cast<int32_t>(b),
                                                                 model.restitution);
    if (is_rough(model) && spin_.empty()) spin_.assign(static_cast<size_t>(n_), 0.0);
}

void DiskKinds::permute(const std::vector<int32_t>& old_of) {
    auto follow = [&](auto& v) {
        if (v.empty()) return;
        auto copy = v;
        for (size_t to = 0; to < v.size(); ++to) v[to] = copy[static_cast<size_t>(old_of[to])];
    };
    follow(species_);
    follow(radius_);
    follow(spin_);
}

}  // namespace gg
