// SPDX-License-Identifier: GPL-3.0-or-later
#include "run/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "replica/tables.hpp"

namespace ggp {

std::vector<std::string> scalar_keys(const Scene& scene, const std::vector<ReplicaResult>& reps) {
    std::vector<std::map<std::string, double>> all;
    for (const ReplicaResult& r : reps) all.push_back(r.scalars());
    std::vector<std::string> keys;
    std::set<std::string> seen;
    for (const auto& [mname, kind] : output_measures(scene))
        for (const ReplicaResult& r : reps)
            for (const MeasureResult& mr : r.measures) {
                if (mr.name != mname) continue;
                for (const std::string& name : mr.order)
                    for (const std::string& k : {mname + "." + name, mname + "." + name + "_min", mname + "." + name + "_max"}) {
                        bool has = false;
                        for (const auto& s : all) has = has || s.count(k);
                        if (has && seen.insert(k).second) keys.push_back(k);
                    }
            }
    return keys;
}

namespace {

// The mean of v and its error over replicas; with one replica, the
// measurement's own error from the `key + "_error"` result.
Estimate estimate(const std::string& key, const std::vector<std::map<std::string, double>>& all) {
    Estimate e;
    std::vector<double> v;
    for (const auto& s : all) {
        auto it = s.find(key);
        if (it != s.end() && std::isfinite(it->second)) v.push_back(it->second);
    }
    e.n = static_cast<int64_t>(v.size());
    e.mean = e.error = NAN;
    e.error_from = "none";
    if (v.empty()) return e;
    double sum = 0;
    for (double x : v) sum += x;
    e.mean = sum / static_cast<double>(v.size());
    if (v.size() >= 2) {
        double ss = 0;
        for (double x : v) ss += (x - e.mean) * (x - e.mean);
        e.error = std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
        e.error_from = "replicas";
        return e;
    }
    for (const auto& s : all) {
        auto it = s.find(key + "_error");
        if (it != s.end() && std::isfinite(it->second)) {
            e.error = it->second;
            e.error_from = "blocks within one replica";
        }
    }
    return e;
}

// Why the first replica that lacks measurement mname's result rname lacks it.
std::string reason_unavailable(const std::vector<ReplicaResult>& reps, const std::string& mname, const std::string& rname) {
    for (const ReplicaResult& r : reps)
        for (const MeasureResult& m : r.measures)
            if (m.name == mname)
                if (auto it = m.unavailable.find(rname); it != m.unavailable.end()) return it->second;
    return "";
}

}  // namespace

std::vector<std::pair<std::string, Estimate>> summarise(const Scene& scene, const std::vector<ReplicaResult>& reps) {
    std::vector<ReplicaResult> finished;
    for (const ReplicaResult& r : reps)
        if (r.status == Status::finished) finished.push_back(r);
    std::vector<std::map<std::string, double>> all;
    for (const ReplicaResult& r : finished) all.push_back(r.scalars());
    std::vector<std::pair<std::string, Estimate>> out;
    for (const std::string& k : scalar_keys(scene, finished)) {
        if (k.size() > 6 && k.compare(k.size() - 6, 6, "_error") == 0) continue;
        Estimate e = estimate(k, all);
        const std::string mname = k.substr(0, k.find('.'));
        const std::string rname = k.substr(k.find('.') + 1);
        for (const auto& [name, kind] : output_measures(scene))
            if (name == mname) e.unit = scalar_unit(kind, rname);
        if (e.n == 0) e.note = reason_unavailable(finished, mname, rname);
        out.emplace_back(k, e);
    }
    return out;
}

std::string plus_minus(double v, double e) {
    char buf[96];
    if (!std::isfinite(v)) return "unavailable";
    if (!std::isfinite(e) || e <= 0) {
        std::snprintf(buf, sizeof buf, "%.5g", v);
        return buf;
    }
    // The error to two significant digits, the value to the same place.
    const int ev = v != 0 ? static_cast<int>(std::floor(std::log10(std::fabs(v)))) : 0;
    const int ee = static_cast<int>(std::floor(std::log10(e)));
    const int decimals = std::clamp(ev - ee + 1, 0, 12);
    if (ev >= -2 && ev <= 4) {
        const int d = std::clamp(1 - ee, 0, 12);
        std::snprintf(buf, sizeof buf, "%.*f ± %.*f", d, v, d, e);
    } else {
        const double scale = std::pow(10.0, ev);
        std::snprintf(buf, sizeof buf, "(%.*f ± %.*f)e%+03d", decimals, v / scale, decimals, e / scale, ev);
    }
    return buf;
}

}  // namespace ggp
