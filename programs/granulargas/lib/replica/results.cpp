// SPDX-License-Identifier: GPL-3.0-or-later
#include "replica/results.hpp"

#include <cmath>

#include "replica/tables.hpp"

namespace ggp {

const char* status_name(Status s) {
    return s == Status::finished ? "finished" : s == Status::interrupted ? "interrupted" : "failed";
}

Status status_from(const std::string& s) {
    return s == "finished" ? Status::finished : s == "interrupted" ? Status::interrupted : Status::failed;
}

std::map<std::string, double> ReplicaResult::scalars() const {
    std::map<std::string, double> s;
    for (const MeasureResult& m : measures) {
        for (const std::string& name : m.order) {
            auto it = m.values.find(name);
            const std::string key = m.name + "." + name;
            if (it == m.values.end()) {
                if (m.unavailable.count(name) && is_scalar_name(m.kind, name)) s[key] = NAN;
                continue;
            }
            if (it->second.size() == 1) s[key] = it->second[0];
            else if (it->second.size() == 2 && is_range_name(m.kind, name)) {
                s[key + "_min"] = it->second[0];
                s[key + "_max"] = it->second[1];
            }
        }
    }
    return s;
}

}  // namespace ggp
