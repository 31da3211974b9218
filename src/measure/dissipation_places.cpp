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
        const int64_t n = static_cast<int64_t>(x_.size());
        if (n < def_.segment_length) {
            const std::string why = std::to_string(n) + " places, fewer than segment_length = " +
                                    std::to_string(def_.segment_length);
            for (const char* name : {"frequency", "power", "log_frequency", "log_power", "log_power_error",
                                     "alpha", "alpha_error"})
                out.unavailable(name, GG_ERR_NOT_ENOUGH_DATA, why);
            return;
        }
        analysis::SpectrumAverage avg;
        avg.add(analysis::welch(x_.data(), n, def_.segment_length, def_.window, 1.0));
        avg.add(analysis::welch(y_.data(), n, def_.segment_length, def_.window, 1.0));
        const analysis::Spectrum s = avg.result();
        out.set("frequency", s.frequency);
        out.set("power", s.power);

        const analysis::LogBins b = analysis::log_bin(s.frequency, s.power, def_.bins);
        // Each Welch ordinate is an average of `segments` (x and y together)
        // periodogram values, each exponentially distributed (relative
        // standard deviation 1), so a bin mean of `count` ordinates has the
        // relative error 1 / sqrt(count * segments) if they are independent.
        // Not the scatter within the bin: with two or three ordinates that
        // scatter is itself so noisy that a lucky bin would dominate the
        // weighted fit. Overlapping segments and the window's leakage
        // correlate neighbouring ordinates, which this ignores; the fit's
        // chi^2 sees it, and alpha_error is scaled up by it (below).
        std::vector<double> err(b.y.size());
        for (size_t i = 0; i < b.y.size(); ++i)
            err[i] = b.y[i] / std::sqrt(static_cast<double>(b.count[i]) * static_cast<double>(s.segments));
        out.set("log_frequency", b.x);
        out.set("log_power", b.y);
        out.set("log_power_error", err);

        std::vector<double> f, p, e;
        analysis::select_range(b.x, b.y, err, def_.fit_min, def_.fit_max, f, p, e);
        // fit_power_law gives {c, lambda} with P = c f^lambda: alpha = -lambda.
        analysis::FitResult r = analysis::fit_power_law(f, p, e);
        if (r.ok) {
            // Birge ratio: the errors above are a lower bound (correlated
            // ordinates), so a chi^2 per degree of freedom above 1 widens
            // the error; one below 1 does not narrow it.
            const double scale = r.chi2_dof > 1 ? std::sqrt(r.chi2_dof) : 1.0;
            r.params = {-r.params[1]};
            r.errors = {r.errors[1] * scale};
        }
        report_fit(out, r, {"alpha"});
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
