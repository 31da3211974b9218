// SPDX-License-Identifier: GPL-3.0-or-later
#include "paper/plan.hpp"

#include <cctype>
#include <filesystem>
#include <set>

#include "base/output_folder.hpp"
#include "base/python.hpp"
#include "base/toml_input.hpp"
#include "scene/values.hpp"

namespace ggp {
namespace fs = std::filesystem;

namespace {

Campaign read_campaign(const toml::table& t, const std::string& base, const std::string& dir) {
    Campaign c;
    for (const auto& [k, v] : t) {
        const std::string key(k.str()), path = base + "." + key;
        if (key == "name") {
            c.name = read_string(v, path);
            const std::string problem = folder_name_problem(c.name);
            if (!problem.empty()) fail_at(v.source(), path, "\"" + c.name + "\" " + problem);
        } else if (key == "sweep") {
            const std::string f = read_string(v, path);
            c.sweep = fs::path(f).is_absolute() ? f : (fs::path(dir) / f).lexically_normal().string();
        } else if (key == "cost") {
            c.cost = real_in(v, path, 0, 1e12, true, false);
        } else {
            fail_at(k.source(), path, "unknown key; a campaign has name, sweep and cost");
        }
    }
    if (c.name.empty() || c.sweep.empty()) fail_at(t.source(), base, "a campaign needs name and sweep");
    return c;
}

// A dotted Python module name: identifiers of letters, digits and _ joined by '.'.
bool module_name(const std::string& m) {
    bool start = true;
    for (const char ch : m) {
        const bool letter = std::isalpha(static_cast<unsigned char>(ch)) || ch == '_';
        if (ch == '.' && !start) {
            start = true;
        } else if (letter || (!start && std::isdigit(static_cast<unsigned char>(ch)))) {
            start = false;
        } else {
            return false;
        }
    }
    return !m.empty() && !start;
}

}  // namespace

Plan load_plan(const std::string& path) {
    Plan p;
    p.source = path;
    const toml::table t = parse_toml_file(path);
    const std::string dir = fs::path(path).parent_path().string();
    std::set<std::string> names;
    for (const auto& [k, v] : t) {
        if (std::string(k.str()) == "report") {
            p.report = read_string(v, "report");
            if (!module_name(p.report))
                fail_at(v.source(), "report", "\"" + p.report + "\" is not a Python module name (granulargas_analysis.paper)");
            continue;
        }
        if (std::string(k.str()) != "campaign" || !v.as_array())
            fail_at(k.source(), std::string(k.str()),
                    "unknown key; a plan is a list of [[campaign]] tables and an optional report");
        size_t i = 0;
        for (const toml::node& e : *v.as_array()) {
            const std::string base = "campaign[" + std::to_string(i++) + "]";
            if (!e.as_table()) fail_at(e.source(), base, "expected a table");
            Campaign c = read_campaign(*e.as_table(), base, dir);
            if (!names.insert(c.name).second) fail_at(e.source(), base + ".name", "\"" + c.name + "\" is used twice");
            p.campaigns.push_back(c);
        }
    }
    if (p.campaigns.empty()) throw SceneError(path + ": the plan has no [[campaign]]");
    return p;
}

std::string installed_plan(bool quick) {
    const std::string share = share_dir();
    return share.empty() ? "" : share + "/paper/" + (quick ? "quick.toml" : "plan.toml");
}

}  // namespace ggp
