// SPDX-License-Identifier: GPL-3.0-or-later
#include "replica/measure_set.hpp"

#include <cmath>

#include "replica/sim_io.hpp"

namespace ggp {

double interval_in_time(const MeasureSpec& spec, int64_t n_particles, int64_t collisions, double time) {
    if (!spec.interval_collisions) return spec.def.interval;
    // Collisions per disk per unit time, 2 C / (N t).
    const double per_disk_rate = 2.0 * static_cast<double>(collisions) / static_cast<double>(n_particles) / time;
    return spec.def.interval / per_disk_rate;
}

MeasureSet::~MeasureSet() {
    for (Active& a : active_) gg_measure_destroy(a.m);
}

void MeasureSet::attach(gg_sim* sim, Phase p, double t0, const Counters& since, int64_t n0) {
    const gg_config config = read_config(sim);
    for (size_t i = 0; i < sc_.measures.size(); ++i) {
        const MeasureSpec& spec = sc_.measures[i];
        const bool now = p == Phase::burn_in ? (spec.during == During::burn_in || spec.during == During::all)
                                             : spec.during == During::run;
        if (!now) continue;
        gg_measure_def d = spec.def;
        d.start = spec.start_given ? t0 + spec.def.start : NAN;
        d.stop = std::isinf(spec.def.stop) ? spec.def.stop : t0 + spec.def.stop;
        d.interval = interval_in_time(spec, config.n_particles, since.collisions - n0, since.time - t0);
        if (!spec.particles.empty()) {
            d.particles = spec.particles.data();
            d.particle_count = static_cast<int64_t>(spec.particles.size());
        } else {
            d.particles = nullptr;
        }
        gg_measure* m = nullptr;
        check(gg_measure_create(sim, &d, &m), "measurement \"" + spec.name + "\"", sim);
        active_.push_back({i, m});
    }
}

std::vector<MeasureResult> MeasureSet::finish_burn_in() {
    std::vector<MeasureResult> out;
    std::vector<Active> keep;
    for (Active& a : active_) {
        const MeasureSpec& spec = sc_.measures[a.spec];
        if (spec.during == During::burn_in) {
            check(gg_measure_detach(a.m), "detaching \"" + spec.name + "\"");
            out.push_back(read_results(a.m, spec));
            gg_measure_destroy(a.m);
        } else {
            keep.push_back(a);
        }
    }
    active_ = keep;
    return out;
}

std::vector<MeasureResult> MeasureSet::finish(const std::vector<MeasureResult>& burn_in) {
    std::vector<MeasureResult> all = burn_in;
    for (Active& a : active_) {
        all.push_back(read_results(a.m, sc_.measures[a.spec]));
        gg_measure_destroy(a.m);
    }
    active_.clear();
    std::vector<MeasureResult> ordered;
    for (const MeasureSpec& s : sc_.measures)
        for (const MeasureResult& r : all)
            if (r.name == s.name) ordered.push_back(r);
    return ordered;
}

}  // namespace ggp
