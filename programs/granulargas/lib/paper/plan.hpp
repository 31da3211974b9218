// SPDX-License-Identifier: GPL-3.0-or-later
// The plan of `granulargas paper`: a TOML file of [[campaign]]s, each a
// sweep file of the program's own format (share/granulargas/paper:
// plan.toml, and quick.toml for --quick), run into a folder of its name.
#pragma once

#include <string>
#include <vector>

namespace ggp {

struct Campaign {
    std::string name;   // its folder under the paper's folder
    std::string sweep;  // the sweep file (resolved against the plan's folder)
    double cost = 1;    // CPU seconds per run, for the order (costliest first)
};

struct Plan {
    std::string source;  // the plan file
    // The module of the program's Python package that writes the plan's
    // report (`report = "..."` at the top of the plan).
    std::string report = "granulargas_analysis.paper";
    std::vector<Campaign> campaigns;
};

// Reads a plan ([[campaign]] tables and an optional report = "MODULE"); throws SceneError "FILE:LINE:COLUMN: KEY: what" on a bad one.
Plan load_plan(const std::string& path);

// The installed plan: share/granulargas/paper/plan.toml, or quick.toml;
// "" when the program's share folder is not there.
std::string installed_plan(bool quick);

}  // namespace ggp
