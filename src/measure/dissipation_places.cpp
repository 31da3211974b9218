// SPDX-License-Identifier: GPL-3.0-or-later
// Figs. 3(b) and 4: where the collisions happen, and the power spectrum of
// the contact coordinates as series in the collision number.
//
// The paper takes the raw contact coordinates in [0, L); so do we. A
// periodic wrap is a jump of L between consecutive places, but consecutive
// collisions are anywhere in the box (the series is nearly white at high
// frequency), so such jumps are not special and unwrapping would be wrong:
// the coordinate of the next collision is not a continuation of the last.
#include <cmath>
#include <algorithm>
#include <string>
#include <vector>

#include "analysis/spectrum.hpp"
#include "measure/kinds.hpp"
#include "measure/place_spectrum.hpp"

namespace gg::measure {
namespace {

constexpr int64_t kMaxCapacity = int64_t{1} << 28;
constexpr int64_t kMaxSegment = int64_t{1} << 24;

class DissipationPlaces final : public Measurement {
public:
    DissipationPlaces(const gg_measure_def& d, const SimInfo& s) : Measurement(d, s) {
        // Reserve a first chunk only: most runs stop far below capacity.
        const size_t first = static_cast<size_t>(std::min<int64_t>(d.capacity, 1 << 16));
        time_.reserve(first);
        x_.reserve(first);
        y_.reserve(first);
    }

    Streams streams() const override { return Streams{true, false, false}; }
    std::vector<std::string> names() const override {
        return {"time",          "x",         "y",               "frequency", "power",
                "log_frequency", "log_power", "log_power_error", "alpha",     "alpha_error"};
    }

    void on_collisions(const gg_collision_event* ev, int64_t count) override {
        const int64_t room = def_.capacity - static_cast<int64_t>(time_.size());
        const int64_t n = std::min(count, room);
        if (n <= 0) return;
        for (std::vector<double>* a : {&time_, &x_, &y_}) analysis::make_room(*a, static_cast<size_t>(n));
        for (int64_t k = 0; k < n; ++k) {
            time_.push_back(ev[k].time);
            x_.push_back(ev[k].x);
            y_.push_back(ev[k].y);
        }
    }

    void reset() override {
        time_.clear();
        x_.clear();
        y_.clear();
    }

    void compute(ResultSet& out) const override {
        out.set("time", time_);
        out.set("x", x_);
        out.set("y", y_);
        const PlaceSpectrum p = place_spectrum(def_, x_, y_);
        if (!p.ok) {
            for (const char* name : {"frequency", "power", "log_frequency", "log_power", "log_power_error",
                                     "alpha", "alpha_error"})
                out.unavailable(name, GG_ERR_NOT_ENOUGH_DATA, p.why);
            return;
        }
        out.set("frequency", p.welch.frequency);
        out.set("power", p.welch.power);
        out.set("log_frequency", p.bins.x);
        out.set("log_power", p.bins.y);
        out.set("log_power_error", p.bin_error);
        report_fit(out, p.alpha, {"alpha"});
    }

private:
    std::vector<double> time_, x_, y_;
};

void defaults(gg_measure_def& d) {
    d.capacity = int64_t{1} << 22;
    d.segment_length = 2048;
    d.bins = 10;
}

Failure make(const gg_measure_def& d, const SimInfo& s, std::unique_ptr<Measurement>& out) {
    if (Failure f = first_failure({require_range_count(d.capacity, 1, kMaxCapacity, "capacity"),
                                   require_range_count(d.segment_length, 4, kMaxSegment, "segment_length"),
                                   require_range_count(d.bins, 1, 1000, "bins"),
                                   require_fit_range(d.fit_min, d.fit_max, "fit_min", "fit_max")});
        f.failed())
        return f;
    out = std::make_unique<DissipationPlaces>(d, s);
    return ok();
}

}  // namespace

const KindEntry kDissipationPlacesKind{GG_MEASURE_DISSIPATION_PLACES, "dissipation_places", defaults, make};

}  // namespace gg::measure
