// SPDX-License-Identifier: GPL-3.0-or-later
// A replica's results as JSON (nlohmann-json): the record a finished
// replica leaves in its checkpoints folder, and what travels between MPI
// ranks.
#pragma once

#include <nlohmann/json.hpp>

#include "replica/results.hpp"

namespace ggp {

nlohmann::ordered_json measure_to_json(const MeasureResult& m, bool arrays = true);
MeasureResult measure_from_json(const nlohmann::ordered_json& j);
nlohmann::ordered_json counters_to_json(const Counters& c);
Counters counters_from_json(const nlohmann::ordered_json& j);
nlohmann::ordered_json config_to_json(const gg_config& c);
gg_config config_from_json(const nlohmann::ordered_json& j);

// With arrays = false only the scalars, counters and status (what a sweep
// table and an MPI transfer need).
nlohmann::ordered_json replica_to_json(const ReplicaResult& r, bool arrays);
ReplicaResult replica_from_json(const nlohmann::ordered_json& j);

}  // namespace ggp
