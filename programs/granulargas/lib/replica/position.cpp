// SPDX-License-Identifier: GPL-3.0-or-later
#include "replica/position.hpp"

namespace ggp {

const char* phase_name(Phase p) { return p == Phase::burn_in ? "burn_in" : p == Phase::run ? "run" : "done"; }

Phase phase_from(const std::string& s) {
    if (s == "burn_in") return Phase::burn_in;
    if (s == "run") return Phase::run;
    return Phase::done;
}

bool records_in(During d, Phase p) {
    return d == During::all || (p == Phase::burn_in ? d == During::burn_in : d == During::run);
}

nlohmann::ordered_json position_json(const Position& p) {
    return {{"phase", phase_name(p.phase)}, {"target_time", p.target_time}, {"collisions", p.collisions},
            {"time", p.time},          {"frames", p.frames},           {"xyz_bytes", p.xyz_bytes},
            {"h5md_frames", p.h5md_frames}};
}

Position position_from(const nlohmann::ordered_json& j) {
    Position p;
    p.phase = phase_from(j.at("phase").get<std::string>());
    p.target_time = j.at("target_time").get<double>();
    p.collisions = j.at("collisions").get<int64_t>();
    p.time = j.at("time").get<double>();
    p.frames = j.at("frames").get<int64_t>();
    p.xyz_bytes = j.at("xyz_bytes").get<int64_t>();
    p.h5md_frames = j.at("h5md_frames").get<int64_t>();
    return p;
}

}  // namespace ggp
