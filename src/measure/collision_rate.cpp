// SPDX-License-Identifier: GPL-3.0-or-later
// Fig. 2: the collision count C(t) and the collision rate with a block error.
// At most `capacity` points of C(t) are kept: beyond, neighbours are
// averaged in pairs (analysis/merging_store.hpp).
#include <cmath>
#include <vector>

#include "analysis/merging_store.hpp"
#include "measure/kinds.hpp"

namespace gg::measure {
namespace {

class CollisionRate final : public Measurement {
public:
    CollisionRate(const gg_measure_def& def, const SimInfo& sim)
        : Measurement(def, sim), series_(def.capacity, {0.0, 0.0}) {}

    Streams streams() const override { return Streams{true, false, true}; }
    std::vector<std::string> names() const override {
        return {"time", "count", "rate", "rate_error", "rate_per_particle", "rate_per_particle_error"};
    }

    void on_collisions(const gg_collision_event*, int64_t count) override { collisions_ += count; }

    void on_sample(double time, const double*, const double*) override {
        series_.add({time, static_cast<double>(collisions_)});
    }

    void reset() override {
        collisions_ = 0;
        series_.clear();
    }

    void compute(ResultSet& out) const override {
        std::vector<double> times, counts;
        unpack(series_, times, counts);
        out.set("time", times);
        out.set("count", counts);
        // Rates of the successive sampling intervals; their block averages
        // give the rate and its error (the intervals are correlated).
        std::vector<double> rates;
        for (size_t i = 1; i < times.size(); ++i)
            rates.push_back((counts[i] - counts[i - 1]) / (times[i] - times[i - 1]));
        const analysis::Estimate e = analysis::block_mean(rates, def_.blocks);
        const std::string why = std::to_string(rates.size()) + " sampling intervals, fewer than blocks = " +
                                std::to_string(def_.blocks);
        report_estimate(out, "rate", e, why);
        const double per = 2.0 / static_cast<double>(sim_.n);
        report_estimate(out, "rate_per_particle", analysis::Estimate{e.value * per, e.error * per}, why);
    }

private:
    int64_t collisions_ = 0;
    SeriesStore series_;  // (time, collisions so far)
};

void defaults(gg_measure_def&) {}

Failure make(const gg_measure_def& d, const SimInfo& s, std::unique_ptr<Measurement>& out) {
    if (Failure f = require_series_capacity(d); f.failed()) return f;
    out = std::make_unique<CollisionRate>(d, s);
    return ok();
}

}  // namespace

const KindEntry kCollisionRateKind{GG_MEASURE_COLLISION_RATE, "collision rate", defaults, make};

}  // namespace gg::measure
