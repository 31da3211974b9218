// SPDX-License-Identifier: GPL-3.0-or-later
// Fig. 3(a): configuration snapshots (positions and velocities) every
// `interval`, at most `capacity` of them.
#include <string>
#include <vector>

#include "measure/kinds.hpp"

namespace gg::measure {
namespace {

class Snapshots final : public Measurement {
public:
    using Measurement::Measurement;

    Streams streams() const override { return Streams{false, false, true}; }
    std::vector<std::string> names() const override { return {"time", "positions", "velocities"}; }

    void on_sample(double time, const double* xy, const double* v) override {
        if (static_cast<int64_t>(time_.size()) >= def_.capacity) return;
        const size_t len = static_cast<size_t>(2 * sim_.n);
        analysis::make_room(time_, 1);
        analysis::make_room(positions_, len);
        analysis::make_room(velocities_, len);
        time_.push_back(time);
        positions_.insert(positions_.end(), xy, xy + len);
        velocities_.insert(velocities_.end(), v, v + len);
    }

    void reset() override {
        time_.clear();
        positions_.clear();
        velocities_.clear();
    }

    void compute(ResultSet& out) const override {
        out.set("time", time_);
        out.set("positions", positions_);
        out.set("velocities", velocities_);
    }

private:
    std::vector<double> time_, positions_, velocities_;
};

void defaults(gg_measure_def& d) { d.capacity = 16; }

Failure make(const gg_measure_def& d, const SimInfo& s, std::unique_ptr<Measurement>& out) {
    // Each snapshot holds 4 N doubles; the cap keeps the total below 2^31
    // doubles (16 GiB), well past any sensible request.
    const int64_t per = 4 * (s.n > 0 ? s.n : 1);
    const int64_t most = (int64_t(1) << 31) / per > 0 ? (int64_t(1) << 31) / per : 1;
    if (Failure f = require_range_count(d.capacity, 1, most, "capacity"); f.failed()) return f;
    out = std::make_unique<Snapshots>(d, s);
    return ok();
}

}  // namespace

const KindEntry kSnapshotsKind{GG_MEASURE_SNAPSHOTS, "snapshots", defaults, make};

}  // namespace gg::measure
