// SPDX-License-Identifier: GPL-3.0-or-later
// The tables behind a scene (inside the scene folder): every scene key and
// every measurement key, each with its type, unit, documentation, reader
// and writer. scene_keys.cpp has the scene's, measure_keys.cpp the
// measurements'.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "scene/scene.hpp"

namespace ggp {

struct Key {
    using Reader = std::function<void(Scene&, const toml::node&, const std::string&)>;
    using Writer = std::function<nlohmann::ordered_json(const Scene&)>;
    std::string path;  // "system.restitution"
    std::string type;
    std::string unit;
    std::string doc;
    Reader read;
    Writer write;
};
const std::vector<Key>& keys();
const Key* find_key(const std::string& path);  // nullptr if unknown
// Whether a key is written out (scene.toml, run.json) only when the scene
// sets it away from its default: the walls', gravity's and shear's keys and
// system.rotation_draws, so that the outputs of a scene without them (the
// paper's, whose bands hash its resolved scene) stay those it had before
// they existed.
bool default_when_periodic(const std::string& path);
// Whether key k is left out of scene s's written scene (see above).
bool left_out(const Key& k, const Scene& s);

struct MeasureKey {
    using Reader = std::function<void(MeasureSpec&, const toml::node&, const std::string&)>;
    using Writer = std::function<nlohmann::ordered_json(const MeasureSpec&)>;
    std::string name;  // "interval"
    std::string type;
    std::string unit;
    std::string doc;
    Reader read;
    Writer write;
};
const std::vector<MeasureKey>& measure_keys();
const MeasureKey* find_measure_key(const std::string& name);
// Whether a kind reads the measurement key (KindInfo::keys).
bool kind_reads(const KindInfo& kind, const std::string& key);

// A measurement of `kind` with the library's defaults.
MeasureSpec make_measure(const KindInfo& kind, const std::string& name, During during);
// The measurements of a scene without a `measure` key.
std::vector<MeasureSpec> default_measures();
// [[measure]] number `index`; `names` collects the names used so far.
MeasureSpec parse_measure(const toml::table& t, size_t index, std::set<std::string>& names);

// The node at a dotted path of t (t may be null), or nullptr.
const toml::node* find_path(const toml::table* t, const std::string& path);

}  // namespace ggp
