// SPDX-License-Identifier: GPL-3.0-or-later
// Where a replica stands: the phase (burn-in, run) and, at a checkpoint,
// the position in the units the driver advances by, as saved in the
// checkpoint's JSON state.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

namespace ggp {

enum class Phase { burn_in, run, done };
const char* phase_name(Phase p);
Phase phase_from(const std::string& s);
// Whether what records `during` records in phase p.
bool records_in(During during, Phase p);

struct Position {
    Phase phase = Phase::burn_in;
    double target_time = 0;  // time mode: the advance_until() target reached
    int64_t collisions = 0;  // collision mode: absolute count reached
    double time = 0;
    int64_t frames = 0;      // trajectory frames written
    int64_t xyz_bytes = -1;
    int64_t h5md_frames = -1;
};

nlohmann::ordered_json position_json(const Position& p);
Position position_from(const nlohmann::ordered_json& j);

}  // namespace ggp
