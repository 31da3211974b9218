// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's sweep-level fits, one per group of the axes a fit does not
// vary: Fig. 2(b)'s collision rate against eps = 1 - R^2 (gg_fit_collision_rate)
// and Fig. 6's T_g against zeta (gg_fit_power_law). Each point is the mean
// over its seeds with their standard error (or, with one seed, the
// measurement's own block error).
#include <cmath>
#include <map>
#include <set>

#include "base/atomic_file.hpp"
#include "granulargas/measure.h"
#include "sweep/sweep.hpp"

namespace ggp {

namespace {

using Json = nlohmann::ordered_json;

// One point of a fit: the values of its seeds.
struct Point {
    std::vector<double> values;  // per seed
    std::vector<double> errors;  // the measurement's own error, per seed
};

Json group_key(const RunRecord& r, const std::set<std::string>& varied) {
    Json g = Json::object();
    for (const auto& [k, v] : r.params)
        if (!varied.count(k)) g[k] = v;
    return g;
}

void mean_error(const Point& p, double& mean, double& err, std::string& from) {
    double s = 0;
    for (double v : p.values) s += v;
    mean = s / static_cast<double>(p.values.size());
    if (p.values.size() >= 2) {
        double ss = 0;
        for (double v : p.values) ss += (v - mean) * (v - mean);
        err = std::sqrt(ss / static_cast<double>(p.values.size() - 1) / static_cast<double>(p.values.size()));
        from = "seeds";
    } else {
        err = p.errors.empty() ? NAN : p.errors[0];
        from = "blocks within one run";
    }
}

Json fit_json(const gg_fit& f, const std::vector<std::string>& names) {
    Json p = Json::object(), e = Json::object();
    for (size_t i = 0; i < names.size(); ++i) {
        p[names[i]] = number(f.params[i]);
        e[names[i]] = number(f.errors[i]);
    }
    return Json{{"params", p}, {"errors", e}, {"chi2_dof", number(f.chi2_dof)}, {"dof", f.dof}};
}

bool all_positive(const std::vector<double>& err) {
    for (double e : err)
        if (!(std::isfinite(e) && e > 0)) return false;
    return true;
}

// The scalar `key` (and its error) of every finished run, grouped.
struct Grouped {
    std::map<std::string, std::map<std::string, Point>> groups;  // group -> point -> seeds
    std::map<std::string, Json> group_json;
    std::map<std::string, double> x;                             // group + point -> abscissa
};

// Fig. 2(b): gamma(eps) = gamma0 + gamma1 / (1 - eps)^c over R.
void collision_rate_fits(const MeasureSpec& m, const std::set<std::string>& axes, const std::vector<RunRecord>& records,
                         Json& fits) {
    Json entry{{"fit", "collision_rate"},
               {"paper", "Fig. 2(b), eq. (8): gamma = gamma0 + gamma1 / (1 - eps)^c, eps = 1 - R^2"},
               {"measurement", m.name}};
    if (!axes.count("system.restitution")) {
        entry["skipped"] = "system.restitution is not varied by the sweep";
        fits.push_back(entry);
        return;
    }
    Grouped g;
    for (const RunRecord& r : records) {
        if (r.status != Status::finished) continue;
        auto it = r.scalars.find(m.name + ".rate");
        if (it == r.scalars.end() || !std::isfinite(it->second)) continue;
        const Json gj = group_key(r, {"system.restitution"});
        const std::string gk = gj.dump(), pk = shortest(r.config.restitution);
        g.group_json[gk] = gj;
        g.x[gk + pk] = r.config.restitution;
        Point& p = g.groups[gk][pk];
        p.values.push_back(it->second);
        auto e = r.scalars.find(m.name + ".rate_error");
        p.errors.push_back(e == r.scalars.end() ? NAN : e->second);
    }
    for (auto& [gk, pts] : g.groups) {
        // In the order of R.
        std::map<double, const Point*> by_r;
        for (auto& [pk, p] : pts) by_r[g.x[gk + pk]] = &p;
        Json f = entry;
        f["group"] = g.group_json[gk];
        std::vector<double> eps, gamma, err;
        Json data = Json::array();
        std::string from;
        for (const auto& [R, p] : by_r) {
            double mean, e;
            mean_error(*p, mean, e, from);
            data.push_back({{"R", R}, {"eps", 1 - R * R}, {"gamma", mean}, {"error", number(e)}, {"seeds", p->values.size()}});
            if (1 - R * R >= 1.0) continue;  // R = 0: eps = 1 is outside the fit's domain
            eps.push_back(1 - R * R);
            gamma.push_back(mean);
            err.push_back(e);
        }
        f["data"] = data;
        f["error_from"] = from;
        if (eps.size() < 4) {
            f["skipped"] = "needs at least 4 values of R with 0 < R (has " + std::to_string(eps.size()) + ")";
        } else {
            gg_fit out;
            out.struct_size = sizeof out;
            const gg_status st = gg_fit_collision_rate(eps.data(), gamma.data(), all_positive(err) ? err.data() : nullptr,
                                                       static_cast<int64_t>(eps.size()), &out);
            if (st == GG_OK) f["result"] = fit_json(out, {"gamma0", "gamma1", "c"});
            else f["skipped"] = std::string("fit failed: ") + gg_last_error();
        }
        fits.push_back(f);
    }
}

// The T_g of the scene: the velocity measurement's, or 2 E / m from an
// energy measurement's mean when there is no velocity measurement.
bool temperature_source(const Scene& scene, const MeasureSpec& m) {
    if (m.kind == "velocity") return true;
    if (m.kind != "energy" || m.during == During::burn_in) return false;
    for (const MeasureSpec& o : scene.measures)
        if (o.kind == "velocity") return false;
    return true;
}

// Fig. 6: T_g = c0 zeta^lambda, zeta = (dV^2 / T) / (1 - R^2).
void temperature_fits(const MeasureSpec& m, const std::set<std::string>& axes, const std::vector<RunRecord>& records,
                      Json& fits) {
    Json entry{{"fit", "temperature_scaling"},
               {"paper", "Fig. 6, eq. (9): T_g = c0 zeta^lambda, zeta = (dV^2/T) / (1 - R^2)"},
               {"measurement", m.name},
               {"T_g", m.kind == "velocity" ? "T_g = <v^2> of the velocity measurement"
                                            : "T_g = 2 E / m from the energy measurement's mean"}};
    const std::set<std::string> varied{"drive.amplitude", "drive.period", "system.restitution"};
    bool any = false;
    for (const std::string& v : varied) any = any || axes.count(v);
    if (!any) {
        entry["skipped"] = "none of drive.amplitude, drive.period, system.restitution is varied";
        fits.push_back(entry);
        return;
    }
    Grouped g;
    for (const RunRecord& r : records) {
        if (r.status != Status::finished) continue;
        const std::string key = m.kind == "velocity" ? m.name + ".T_g" : m.name + ".mean";
        auto it = r.scalars.find(key);
        if (it == r.scalars.end() || !std::isfinite(it->second)) continue;
        const double scale = m.kind == "velocity" ? 1.0 : 2.0 / r.config.mass;
        const double R = r.config.restitution;
        if (R >= 1.0) continue;
        const Json gj = group_key(r, varied);
        const std::string gk = gj.dump();
        g.group_json[gk] = gj;
        Json pk = Json::object();
        for (const auto& [k, v] : r.params)
            if (varied.count(k)) pk[k] = v;
        Point& p = g.groups[gk][pk.dump()];
        g.x[gk + pk.dump()] = r.config.kick_amplitude * r.config.kick_amplitude / r.config.kick_period / (1 - R * R);
        p.values.push_back(it->second * scale);
        auto e = r.scalars.find(key + "_error");
        p.errors.push_back(e == r.scalars.end() ? NAN : e->second * scale);
    }
    for (auto& [gk, pts] : g.groups) {
        Json f = entry;
        f["group"] = g.group_json[gk];
        std::vector<double> x, y, err;
        Json data = Json::array();
        std::string from;
        for (auto& [pk, p] : pts) {
            double mean, e;
            mean_error(p, mean, e, from);
            const double z = g.x[gk + pk];
            data.push_back({{"point", Json::parse(pk)}, {"zeta", z}, {"T_g", mean}, {"error", number(e)},
                            {"seeds", p.values.size()}});
            x.push_back(z);
            y.push_back(mean);
            err.push_back(e);
        }
        f["data"] = data;
        f["error_from"] = from;
        if (std::set<double>(x.begin(), x.end()).size() < 3) {
            f["skipped"] = "needs at least 3 distinct zeta (has " + std::to_string(std::set<double>(x.begin(), x.end()).size()) + ")";
        } else {
            gg_fit out;
            out.struct_size = sizeof out;
            const gg_status st = gg_fit_power_law(x.data(), y.data(), all_positive(err) ? err.data() : nullptr,
                                                  static_cast<int64_t>(x.size()), &out);
            if (st == GG_OK) f["result"] = fit_json(out, {"c0", "lambda"});
            else f["skipped"] = std::string("fit failed: ") + gg_last_error();
        }
        fits.push_back(f);
    }
}

}  // namespace

Json sweep_fits(const Sweep& sweep, const std::vector<SweepRun>& runs, const std::vector<RunRecord>& records) {
    Json fits = Json::array();
    std::set<std::string> axes;
    for (const Axis& a : sweep.grid) axes.insert(a.key);
    for (const toml::table* t : sweep.points) {
        std::vector<std::pair<std::string, const toml::node*>> l;
        leaves(*t, "", l);
        for (const auto& kv : l) axes.insert(kv.first);
    }
    const Scene& scene = runs.front().scene;
    for (const MeasureSpec& m : scene.measures) {
        if (m.kind == "collision_rate") collision_rate_fits(m, axes, records, fits);
        if (temperature_source(scene, m)) temperature_fits(m, axes, records, fits);
    }
    return fits;
}

}  // namespace ggp
