// SPDX-License-Identifier: GPL-3.0-or-later
// The species of a mixture (docs/mixtures.md, "Species"): what
// each disk is. A species has a diameter, a mass, a moment of inertia
// q = I / (m r^2) and a kick amplitude; each pair of species has its own
// normal restitution. A gas of one kind of disk has no table: its diameter,
// mass and q are the scene's (EngineParams), which is the paper's gas.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace gg {

// Most species a mixture may have (GG_MAX_SPECIES).
inline constexpr int32_t kMaxSpecies = 64;

struct Species {
    double diameter = 0.0;        // absolute, a length
    double mass = 1.0;            // absolute
    double inertia = 0.5;         // q = I / (m r^2), (0, 1]; 1/2 for uniform disks
    double kick_amplitude = 0.0;  // dV of this species' kicks
    // The diameter and mass as the caller gave them, in units of the
    // configuration's (kept so that a checkpoint rebuilds the same bits).
    double relative_diameter = 1.0;
    double relative_mass = 1.0;
};

struct SpeciesTable {
    std::vector<Species> species;      // empty: no mixture
    // S x S, symmetric: each pair's normal restitution, or NaN where the
    // pair takes the collision model's restitution.
    std::vector<double> restitution;
    std::vector<int32_t> of_disk;      // the species of each disk, by id
    // The configuration's sigma, in units of which the caller gave the
    // diameters, and its mass, in units of which the masses
    // (gg_sim_get_config() reports them).
    double diameter_unit = 0.0;
    double mass_unit = 0.0;

    bool empty() const { return species.empty(); }
    int32_t count() const { return static_cast<int32_t>(species.size()); }
    double pair_restitution(int32_t a, int32_t b, double model) const {
        const double r = restitution[static_cast<size_t>(a) * species.size() + static_cast<size_t>(b)];
        return std::isnan(r) ? model : r;
    }
    double largest_diameter() const {
        double d = 0.0;
        for (const Species& s : species) d = s.diameter > d ? s.diameter : d;
        return d;
    }
    // Diameters differ: contact distances are per pair.
    bool sized() const {
        for (const Species& s : species)
            if (s.diameter != species.front().diameter) return true;
        return false;
    }
    // Some pair's own restitution is below 1.
    bool any_inelastic_pair() const {
        for (const double r : restitution)
            if (!std::isnan(r) && r != 1.0) return true;
        return false;
    }
    // A property of each disk, by id.
    template <class F>
    std::vector<double> by_disk(F&& property) const {
        std::vector<double> v(of_disk.size());
        for (size_t i = 0; i < v.size(); ++i) v[i] = property(species[static_cast<size_t>(of_disk[i])]);
        return v;
    }
    // Sum of the disks' areas.
    double disk_area() const {
        double a = 0.0;
        for (const int32_t s : of_disk) a += 0.25 * 3.14159265358979323846 * species[s].diameter * species[s].diameter;
        return a;
    }
    // The disks' area in units of d_ref^2 (see area_fraction()).
    double disk_area_in(double d_ref) const {
        double a = 0.0;
        for (const int32_t s : of_disk) {
            const double r = species[s].diameter / d_ref;
            a += 0.25 * 3.14159265358979323846 * r * r;
        }
        return a;
    }
    double smallest_diameter() const {
        double d = species.empty() ? 0.0 : species[0].diameter;
        for (const Species& s : species) d = d < s.diameter ? d : s.diameter;
        return d;
    }
};

}  // namespace gg
