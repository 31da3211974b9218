// SPDX-License-Identifier: GPL-3.0-or-later
// A scene's mixture: the [[species]] list read, written back, documented,
// and turned into the library's gg_mixture.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "scene/scene.hpp"

namespace ggp {

// Reads table["species"] into s.species (counts resolved); throws SceneError
// naming species[i].key. Needs s.config.n_particles and s.checkpoint_file.
void read_species(const toml::table& table, Scene& s);

// The scene's species as a gg_mixture whose arrays this object owns.
struct MixtureArrays {
    explicit MixtureArrays(const Scene& s);
    MixtureArrays(const MixtureArrays&) = delete;
    MixtureArrays& operator=(const MixtureArrays&) = delete;
    gg_mixture mixture{};
    std::vector<int64_t> counts;
    std::vector<double> diameters, masses, inertia, kicks, restitution;
};

// The species key ("diameter", ...) of a gg_mixture field the library names; "" if none.
std::string species_key_of_field(const std::string& field);

nlohmann::ordered_json species_to_json(const Scene& s);
toml::array species_to_toml(const Scene& s);
std::vector<KeyDoc> species_key_docs();

}  // namespace ggp
