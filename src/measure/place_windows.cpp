// SPDX-License-Identifier: GPL-3.0-or-later
// Figs. 3 and 4 as the paper measures them: the places of consecutive
// windows of `capacity` collisions (the paper's 20480), each window's
// spectrum exponent alpha (place_spectrum.hpp: what
// GG_MEASURE_DISSIPATION_PLACES gives for those places), and how clustered
// the places are: the index of dispersion var(n) / mean(n) of the window's
// place counts on a grid of M x M cells of the box (M = floor(L / (cell_size
// sigma)); 1 for independent uniform places), next to the same index for
// the disks themselves at every sample.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "measure/kinds.hpp"
#include "measure/place_spectrum.hpp"

namespace gg::measure {
namespace {

constexpr int64_t kMaxWindow = int64_t{1} << 24;
constexpr int64_t kMaxCells = 4096;
// Per-window values kept (the means go on over every window).
constexpr size_t kMaxStoredWindows = size_t{1} << 20;

// Mean and standard error of the mean of a stream of values.
struct Running {
    int64_t n = 0;
    double sum = 0, sum2 = 0;
    void add(double v) {
        ++n;
        sum += v;
        sum2 += v * v;
    }
    void report(ResultSet& out, const std::string& name, const std::string& what) const {
        if (n == 0) {
            out.unavailable(name, GG_ERR_NOT_ENOUGH_DATA, "no " + what + " yet");
            out.unavailable(name + "_error", GG_ERR_NOT_ENOUGH_DATA, "no " + what + " yet");
            return;
        }
        const double mean = sum / static_cast<double>(n);
        out.scalar(name, mean);
        if (n < 2) {
            out.unavailable(name + "_error", GG_ERR_NOT_ENOUGH_DATA, "one " + what + ": no spread");
            return;
        }
        const double var = std::max(0.0, sum2 / static_cast<double>(n) - mean * mean);
        out.scalar(name + "_error", std::sqrt(var / static_cast<double>(n - 1)));
    }
};

class PlaceWindows final : public Measurement {
public:
    PlaceWindows(const gg_measure_def& d, const SimInfo& s, int64_t m)
        : Measurement(d, s), m_(m), cell_(static_cast<size_t>(m * m)) {
        x_.reserve(static_cast<size_t>(d.capacity));
        y_.reserve(static_cast<size_t>(d.capacity));
    }

    Streams streams() const override { return Streams{true, false, true}; }
    std::vector<std::string> names() const override {
        return {"window_time", "window_alpha", "window_alpha_error", "window_dispersion", "windows", "alpha",
                "alpha_error", "dispersion", "dispersion_error", "cells", "disk_dispersion",
                "disk_dispersion_error"};
    }

    void on_collisions(const gg_collision_event* ev, int64_t count) override {
        for (int64_t k = 0; k < count; ++k) {
            x_.push_back(ev[k].x);
            y_.push_back(ev[k].y);
            if (static_cast<int64_t>(x_.size()) == def_.capacity) close_window(ev[k].time);
        }
    }

    void on_sample(double, const double* xy, const double*) override {
        x_scratch_.resize(static_cast<size_t>(sim_.n));
        y_scratch_.resize(static_cast<size_t>(sim_.n));
        for (int64_t i = 0; i < sim_.n; ++i) {
            x_scratch_[static_cast<size_t>(i)] = xy[2 * i];
            y_scratch_[static_cast<size_t>(i)] = xy[2 * i + 1];
        }
        disks_.add(dispersion(x_scratch_, y_scratch_));
    }

    void reset() override {
        x_.clear();
        y_.clear();
        time_.clear();
        alpha_.clear();
        alpha_error_.clear();
        dispersion_.clear();
        windows_ = 0;
        alpha_all_ = dispersion_all_ = disks_ = Running{};
    }

    void compute(ResultSet& out) const override {
        out.set("window_time", time_);
        out.set("window_alpha", alpha_);
        out.set("window_alpha_error", alpha_error_);
        out.set("window_dispersion", dispersion_);
        out.scalar("windows", static_cast<double>(windows_));
        alpha_all_.report(out, "alpha", "window of " + std::to_string(def_.capacity) + " places with a fitted alpha");
        dispersion_all_.report(out, "dispersion", "window of " + std::to_string(def_.capacity) + " places");
        out.scalar("cells", static_cast<double>(m_));
        disks_.report(out, "disk_dispersion", "sample");
    }

private:
    void close_window(double time) {
        const PlaceSpectrum p = place_spectrum(def_, x_, y_);
        const bool fitted = p.ok && p.alpha.ok;
        const double alpha = fitted ? p.alpha.params[0] : NAN, error = fitted ? p.alpha.errors[0] : NAN;
        const double d = dispersion(x_, y_);
        if (time_.size() < kMaxStoredWindows) {
            time_.push_back(time);
            alpha_.push_back(alpha);
            alpha_error_.push_back(error);
            dispersion_.push_back(d);
        }
        ++windows_;
        if (fitted) alpha_all_.add(alpha);
        dispersion_all_.add(d);
        x_.clear();
        y_.clear();
    }

    // var / mean of the counts of (x, y) on the M x M cells of the box.
    double dispersion(const std::vector<double>& x, const std::vector<double>& y) const {
        std::fill(cell_.begin(), cell_.end(), 0);
        const double m = static_cast<double>(m_);
        for (size_t i = 0; i < x.size(); ++i) {
            // x < L can still round to cell M.
            const int64_t a = std::min(m_ - 1, static_cast<int64_t>(x[i] / sim_.box * m));
            const int64_t b = std::min(m_ - 1, static_cast<int64_t>(y[i] / sim_.box * m));
            ++cell_[static_cast<size_t>(a * m_ + b)];
        }
        const double cells = static_cast<double>(m_ * m_);
        const double mean = static_cast<double>(x.size()) / cells;
        double var = 0;
        for (int64_t c : cell_) var += (static_cast<double>(c) - mean) * (static_cast<double>(c) - mean);
        var /= cells - 1;
        return var / mean;
    }

    int64_t m_;
    mutable std::vector<int64_t> cell_;  // scratch of dispersion()
    std::vector<double> x_, y_;          // the current window's places
    std::vector<double> x_scratch_, y_scratch_;
    std::vector<double> time_, alpha_, alpha_error_, dispersion_;
    int64_t windows_ = 0;
    Running alpha_all_, dispersion_all_, disks_;
};

void defaults(gg_measure_def& d) {
    d.capacity = 20480;
    d.segment_length = 2048;
    d.bins = 10;
    d.cell_size = 10;
    d.interval = 1.0;
}

Failure make(const gg_measure_def& d, const SimInfo& s, std::unique_ptr<Measurement>& out) {
    if (Failure f = first_failure({require_range_count(d.segment_length, 4, kMaxWindow, "segment_length"),
                                   require_range_count(d.capacity, std::max<int64_t>(d.segment_length, 4), kMaxWindow,
                                                       "capacity"),
                                   require_range_count(d.bins, 1, 1000, "bins"),
                                   require_fit_range(d.fit_min, d.fit_max, "fit_min", "fit_max"),
                                   require_positive(d.cell_size, "cell_size")});
        f.failed())
        return f;
    const double cells = std::floor(s.box / (d.cell_size * s.sigma));
    if (cells < 2 || cells > static_cast<double>(kMaxCells))
        return fail(GG_ERR_OUT_OF_RANGE,
                    "cell_size = " + std::to_string(d.cell_size) + " sigma gives " + std::to_string(cells) +
                        " cells per side; the index of dispersion needs 2 to " + std::to_string(kMaxCells),
                    "cell_size");
    out = std::make_unique<PlaceWindows>(d, s, static_cast<int64_t>(cells));
    return ok();
}

}  // namespace

const KindEntry kPlaceWindowsKind{GG_MEASURE_PLACE_WINDOWS, "place_windows", defaults, make};

}  // namespace gg::measure
