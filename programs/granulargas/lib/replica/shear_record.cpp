// SPDX-License-Identifier: GPL-3.0-or-later
#include "replica/shear_record.hpp"

#include <cmath>
#include <string>

#include "replica/sim_io.hpp"

namespace ggp {

namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kComponents[4] = {"xx", "xy", "yx", "yy"};

gg_shear_stress read_stress(const gg_sim* sim) {
    gg_shear_stress s;
    gg_shear_stress_init(&s, sizeof s);
    check(gg_sim_get_shear_stress(sim, &s), "reading the shear stress", sim);
    return s;
}

}  // namespace

void ShearRecord::attach(gg_sim* sim) {
    if (!sheared(sc_)) return;
    check(gg_sim_reset_shear_stress(sim), "starting the shear stress average", sim);
    work0_ = read_stress(sim).work;
    gg_observer_def def;
    gg_observer_def_default(&def, sizeof def);
    def.user_data = this;
    def.sample_interval = sc_.shear_interval;
    check(gg_sim_observe_samples(sim, &def, &ShearRecord::on_sample, &observer_), "sampling the shear stress", sim);
}

int32_t ShearRecord::on_sample(void* self, const gg_sim* sim, const gg_sample_event* /*sample*/) {
    ShearRecord& r = *static_cast<ShearRecord*>(self);
    gg_shear_stress s;
    gg_shear_stress_init(&s, sizeof s);
    const gg_status st = gg_sim_get_shear_stress(sim, &s);
    if (st != GG_OK) {
        r.failed_ = st;
        return GG_STOP;
    }
    for (int a = 0; a < 4; ++a) r.kinetic_[a] += s.kinetic[a];
    r.temperature_ += s.temperature;
    ++r.samples_;
    return GG_CONTINUE;
}

MeasureResult ShearRecord::finish(gg_sim* sim, const gg_config& c) {
    MeasureResult m;
    m.name = m.kind = kShearRecord;
    if (observer_ > 0) check(gg_sim_remove_observer(sim, observer_), "removing the shear sampler", sim);
    observer_ = 0;
    if (failed_ != GG_OK) throw ReplicaFailure(std::string("sampling the shear stress: ") + gg_status_string(failed_));
    const gg_shear_stress s = read_stress(sim);
    auto put = [&](const std::string& name, double v) {
        m.order.push_back(name);
        m.values[name] = {v};
    };
    const double k = samples_ > 0 ? 1.0 / static_cast<double>(samples_) : NAN;
    double P[4];
    for (int a = 0; a < 4; ++a) P[a] = kinetic_[a] * k + s.collisional[a];
    const double T = temperature_ * k, gamma = s.shear_rate, L = c.box_length, sigma = c.diameter, mass = c.mass;
    const double n = static_cast<double>(c.n_particles) / (L * L);
    const double p = 0.5 * (P[0] + P[3]);
    // nu = p / eta_0 of the Boltzmann gas, eta_0 = sqrt(m T / pi) / (2 sigma) (docs/shear.md).
    const double nu = 2.0 * std::sqrt(kPi) * n * sigma * std::sqrt(T / mass);
    const double span = s.time - s.since;
    put("T", T);
    put("T_star", T / (mass * sigma * sigma * gamma * gamma));
    for (int a = 0; a < 4; ++a) put(std::string("P_") + kComponents[a], P[a]);
    for (int a = 0; a < 4; ++a) put(std::string("kinetic_") + kComponents[a], kinetic_[a] * k);
    for (int a = 0; a < 4; ++a) put(std::string("collisional_") + kComponents[a], s.collisional[a]);
    put("p", p);
    put("stress_ratio", -P[1] / p);
    put("a_star", gamma / nu);
    put("eta_star", -P[1] / (p * gamma / nu));
    put("P_yx_from_work", span > 0 ? -(s.work - work0_) / (gamma * L * L * span) : NAN);
    put("span", span);
    put("collisions", static_cast<double>(s.collisions));
    put("samples", static_cast<double>(samples_));
    if (samples_ == 0)  // a run shorter than shear.interval: no kinetic stress, nothing derived from it
        for (const std::string& name : m.order)
            if (name.rfind("collisional_", 0) != 0 && name != "P_yx_from_work" && name != "span" &&
                name != "collisions" && name != "samples") {
                m.values.erase(name);
                m.unavailable[name] = "no sample of the kinetic stress: the run is shorter than shear.interval";
            }
    return m;
}

}  // namespace ggp
