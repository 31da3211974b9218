// SPDX-License-Identifier: GPL-3.0-or-later
// Fig. 11: trajectories of marked disks, unwrapped across the periodic box,
// with and without the centre-of-mass displacement; their mean-square
// displacement, power spectrum and the spectrum's power-law slopes; and the
// centre-of-mass displacement itself (the walk the kicks drive when the
// centre of mass is free).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "analysis/msd.hpp"
#include "analysis/spectrum.hpp"
#include "measure/kinds.hpp"

namespace gg::measure {
namespace {

class Tracers final : public Measurement {
public:
    Tracers(const gg_measure_def& d, const SimInfo& s, std::vector<int64_t> tracers)
        : Measurement(d, s), tracers_(std::move(tracers)) {
        def_.particles = nullptr;  // the caller's array is gone after make()
        const size_t n2 = static_cast<size_t>(2 * sim_.n);
        first_.resize(n2);
        prev_.resize(n2);
        image_.resize(n2);
    }

    Streams streams() const override { return Streams{false, false, true}; }
    std::vector<std::string> names() const override {
        return {"time",          "x",
                "y",             "x_com",
                "y_com",         "lag",
                "msd",           "msd_com",
                "frequency",     "S",
                "S_com",         "slope_low",
                "slope_low_error", "slope_high",
                "slope_high_error", "slope_low_com",
                "slope_low_com_error", "slope_high_com",
                "slope_high_com_error", "fit_range_low",
                "fit_range_high", "unwrap_warnings",
                "com_x",         "com_y"};
    }

    // Positions only (always the lab frame: def.frame concerns velocities).
    void on_sample(double time, const double* xy, const double*) override {
        if (static_cast<int64_t>(time_.size()) >= def_.capacity) return;  // full: stop recording
        // Room first: a sample is taken whole or not at all.
        analysis::make_room(time_, 1);
        analysis::make_room(com_, 2);
        analysis::make_room(track_, 2 * tracers_.size());
        const int64_t n2 = 2 * sim_.n;
        const double box = sim_.box, half = 0.5 * box, quarter = 0.25 * box;
        if (time_.empty()) {
            std::copy(xy, xy + n2, first_.begin());
            std::fill(image_.begin(), image_.end(), 0);
        } else {
            // The minimum-image step decides whether a disk crossed the
            // boundary; positions are then wrapped + L * image count, so
            // the unwrapped value carries one rounding, not a growing sum.
            for (int64_t k = 0; k < n2; k += 2) {
                bool suspicious = false;
                for (int64_t a = k; a < k + 2; ++a) {
                    double d = xy[a] - prev_[a];
                    if (d > half) {
                        --image_[a];
                        d -= box;
                    } else if (d < -half) {
                        ++image_[a];
                        d += box;
                    }
                    suspicious = suspicious || std::fabs(d) > quarter;
                }
                if (suspicious) ++warnings_;
            }
        }
        std::copy(xy, xy + n2, prev_.begin());
        // Centre-of-mass displacement: the image counts are summed as
        // integers, so only the in-box differences carry round-off.
        double s[2] = {0, 0};
        int64_t img[2] = {0, 0};
        for (int64_t k = 0; k < n2; ++k) {
            s[k & 1] += xy[k] - first_[k];
            img[k & 1] += image_[k];
        }
        const double n = static_cast<double>(sim_.n);
        com_.push_back((s[0] + box * static_cast<double>(img[0])) / n);
        com_.push_back((s[1] + box * static_cast<double>(img[1])) / n);
        for (int64_t j : tracers_)
            for (int64_t a = 2 * j; a < 2 * j + 2; ++a)
                track_.push_back(xy[a] + box * static_cast<double>(image_[a]));
        time_.push_back(time);
    }

    void reset() override {
        time_.clear();
        track_.clear();
        com_.clear();
        warnings_ = 0;
    }

    void compute(ResultSet& out) const override {
        const size_t ns = time_.size(), nc = tracers_.size();
        out.set("time", time_);
        out.scalar("unwrap_warnings", static_cast<double>(warnings_));
        // Results are row-major, one row of n_s per tracer.
        std::vector<double> x(nc * ns), y(nc * ns), xc(nc * ns), yc(nc * ns);
        for (size_t s = 0; s < ns; ++s)
            for (size_t j = 0; j < nc; ++j) {
                const double tx = track_[s * 2 * nc + 2 * j], ty = track_[s * 2 * nc + 2 * j + 1];
                x[j * ns + s] = tx;
                y[j * ns + s] = ty;
                xc[j * ns + s] = tx - com_[2 * s];
                yc[j * ns + s] = ty - com_[2 * s + 1];
            }
        const double dt = ns >= 2 ? (time_.back() - time_.front()) / static_cast<double>(ns - 1) : 0.0;
        msd(out, x, y, xc, yc, ns, dt);
        spectra(out, x, y, xc, yc, ns, dt);
        out.set("x", std::move(x));
        out.set("y", std::move(y));
        out.set("x_com", std::move(xc));
        out.set("y_com", std::move(yc));
        // The centre of mass's own walk (its displacement since the first
        // sample), which the tracers' _com results have removed.
        std::vector<double> cx(ns), cy(ns);
        for (size_t s = 0; s < ns; ++s) {
            cx[s] = com_[2 * s];
            cy[s] = com_[2 * s + 1];
        }
        out.set("com_x", std::move(cx));
        out.set("com_y", std::move(cy));
    }

private:
    void msd(ResultSet& out, const std::vector<double>& x, const std::vector<double>& y,
             const std::vector<double>& xc, const std::vector<double>& yc, size_t ns, double dt) const {
        const int64_t lags = static_cast<int64_t>(ns / 2);
        if (lags < 1 || !(dt > 0)) {
            const std::string why = std::to_string(ns) + " samples; the MSD needs at least 2 at distinct times";
            for (const char* name : {"lag", "msd", "msd_com"}) out.unavailable(name, GG_ERR_NOT_ENOUGH_DATA, why);
            return;
        }
        std::vector<double> lag(static_cast<size_t>(lags));
        for (int64_t k = 1; k <= lags; ++k) lag[static_cast<size_t>(k - 1)] = static_cast<double>(k) * dt;
        auto average = [&](const std::vector<double>& a, const std::vector<double>& b) {
            std::vector<double> sum;
            for (size_t j = 0; j < tracers_.size(); ++j) {
                analysis::msd_add(a.data() + j * ns, static_cast<int64_t>(ns), lags, sum);
                analysis::msd_add(b.data() + j * ns, static_cast<int64_t>(ns), lags, sum);
            }
            // |dr|^2 = dx^2 + dy^2, averaged over tracers; lag 0 dropped.
            std::vector<double> r(sum.begin() + 1, sum.end());
            for (double& v : r) v /= static_cast<double>(tracers_.size());
            return r;
        };
        out.set("lag", std::move(lag));
        out.set("msd", average(x, y));
        out.set("msd_com", average(xc, yc));
    }

    void spectra(ResultSet& out, const std::vector<double>& x, const std::vector<double>& y,
                 const std::vector<double>& xc, const std::vector<double>& yc, size_t ns, double dt) const {
        const int64_t seg = def_.segment_length == 0 ? static_cast<int64_t>(ns) : def_.segment_length;
        static const char* const fits[] = {"slope_low",     "slope_low_error",     "slope_high",
                                           "slope_high_error", "slope_low_com",   "slope_low_com_error",
                                           "slope_high_com", "slope_high_com_error", "fit_range_low",
                                           "fit_range_high"};
        if (seg < 4 || static_cast<int64_t>(ns) < seg || !(dt > 0)) {
            const std::string why = std::to_string(ns) + " samples; the spectrum needs at least " +
                                    std::to_string(std::max<int64_t>(seg, 4)) + " (segment_length)";
            for (const char* name : {"frequency", "S", "S_com"}) out.unavailable(name, GG_ERR_NOT_ENOUGH_DATA, why);
            for (const char* name : fits) out.unavailable(name, GG_ERR_NOT_ENOUGH_DATA, why);
            return;
        }
        auto average = [&](const std::vector<double>& a, const std::vector<double>& b) {
            analysis::SpectrumAverage avg;
            for (size_t j = 0; j < tracers_.size(); ++j) {
                avg.add(analysis::welch(a.data() + j * ns, static_cast<int64_t>(ns), seg, def_.window, dt));
                avg.add(analysis::welch(b.data() + j * ns, static_cast<int64_t>(ns), seg, def_.window, dt));
            }
            return avg.result();
        };
        const analysis::Spectrum s = average(x, y), sc = average(xc, yc);
        // Automatic ranges: the lowest decade above the first bin (which the
        // window's main lobe couples to the removed mean) and the decade
        // ending at half the Nyquist frequency (the top bins are aliased).
        const double f1 = s.frequency.front(), nyquist = 0.5 / dt;
        const double lo_min = std::isnan(def_.fit_min) ? 2 * f1 : def_.fit_min;
        const double lo_max = std::isnan(def_.fit_max) ? 20 * f1 : def_.fit_max;
        const double hi_max = std::isnan(def_.fit2_max) ? 0.5 * nyquist : def_.fit2_max;
        const double hi_min = std::isnan(def_.fit2_min) ? 0.1 * hi_max : def_.fit2_min;
        out.set("fit_range_low", {lo_min, lo_max});
        out.set("fit_range_high", {hi_min, hi_max});
        slope(out, s, lo_min, lo_max, "slope_low");
        slope(out, s, hi_min, hi_max, "slope_high");
        slope(out, sc, lo_min, lo_max, "slope_low_com");
        slope(out, sc, hi_min, hi_max, "slope_high_com");
        out.set("frequency", s.frequency);
        out.set("S", s.power);
        out.set("S_com", sc.power);
    }

    // S ~ f^slope, unweighted on the log bins in [lo, hi]: each bin counts
    // once, so the many high-frequency points do not outvote the few low
    // ones; the error comes from the residual scatter about the line.
    void slope(ResultSet& out, const analysis::Spectrum& s, double lo, double hi, const std::string& name) const {
        const analysis::LogBins b = analysis::log_bin(s.frequency, s.power, def_.bins);
        std::vector<double> f, p, none;
        analysis::select_range(b.x, b.y, none, lo, hi, f, p, none);
        analysis::FitResult r = analysis::fit_power_law(f, p, {});
        if (r.ok) {
            r.params = {r.params[1]};
            r.errors = {r.errors[1]};
        } else {
            r.why = "frequencies [" + std::to_string(lo) + ", " + std::to_string(hi) + "]: " + r.why;
        }
        report_fit(out, r, {name});
    }

    std::vector<int64_t> tracers_;
    std::vector<double> first_, prev_;  // 2 N: first and previous sample (wrapped)
    std::vector<int64_t> image_;        // 2 N: boundary crossings since the first sample
    std::vector<double> time_;
    std::vector<double> track_;  // per sample: x, y unwrapped per tracer
    std::vector<double> com_;    // per sample: centre-of-mass displacement x, y
    int64_t warnings_ = 0;
};

void defaults(gg_measure_def& d) {
    d.interval = 0.01;
    d.segment_length = 0;
    d.capacity = 1 << 16;
    d.bins = 10;
    d.particle_count = 16;
}

Failure make(const gg_measure_def& d, const SimInfo& s, std::unique_ptr<Measurement>& out) {
    if (Failure f = first_failure(
            {require_positive(d.interval, "interval"), require_range_count(d.particle_count, 1, s.n, "particle_count"),
             require_range_count(d.capacity, 4, int64_t{1} << 28, "capacity"),
             d.segment_length != 0 ? require_range_count(d.segment_length, 4, d.capacity, "segment_length") : ok(),
             require_range_count(d.bins, 1, 1000, "bins"),
             require_fit_range(d.fit_min, d.fit_max, "fit_min", "fit_max"),
             require_fit_range(d.fit2_min, d.fit2_max, "fit2_min", "fit2_max")});
        f.failed())
        return f;
    std::vector<int64_t> tracers(static_cast<size_t>(d.particle_count));
    for (int64_t k = 0; k < d.particle_count; ++k)
        tracers[static_cast<size_t>(k)] = d.particles ? d.particles[k] : k * s.n / d.particle_count;
    if (d.particles) {
        for (int64_t k = 0; k < d.particle_count; ++k)
            if (tracers[static_cast<size_t>(k)] < 0 || tracers[static_cast<size_t>(k)] >= s.n)
                return fail(GG_ERR_OUT_OF_RANGE, "particles[" + std::to_string(k) + "] = " +
                                                     std::to_string(tracers[static_cast<size_t>(k)]) +
                                                     " is not a disk index in [0, " + std::to_string(s.n) + ")",
                            "particles");
        std::vector<int64_t> sorted = tracers;
        std::sort(sorted.begin(), sorted.end());
        const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
        if (dup != sorted.end())
            return fail(GG_ERR_INVALID_ARGUMENT, "particles lists disk " + std::to_string(*dup) + " more than once",
                        "particles");
    }
    out = std::make_unique<Tracers>(d, s, std::move(tracers));
    return ok();
}

}  // namespace

const KindEntry kTracersKind{GG_MEASURE_TRACERS, "tracers", defaults, make};

}  // namespace gg::measure
