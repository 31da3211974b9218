// SPDX-License-Identifier: GPL-3.0-or-later
// Fig. 5: the velocity distribution (histograms of v^2 and of the
// components) and its moments: the granular temperature T_g = <v^2>, the
// component kurtosis and the 2D Sonine coefficient a2.
#include <gsl/gsl_histogram.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "analysis/gsl_guard.hpp"
#include "analysis/merging_store.hpp"
#include "measure/kinds.hpp"

namespace gg::measure {
namespace {

// The per-sample sums the moments are made of.
enum Quantity { kSumV2 = 0, kSumV4, kSumComponent4, kCount, kQuantities };

using Sums = std::vector<double>;

double temperature(const Sums& s) { return s[kSumV2] / s[kCount]; }
// Two components per disk: <v_a^2> = S2 / (2 n), <v_a^4> = S4c / (2 n).
double kurtosis(const Sums& s) { return s[kSumComponent4] * 2.0 * s[kCount] / (s[kSumV2] * s[kSumV2]); }
double sonine_a2(const Sums& s) {
    const double m2 = s[kSumV2] / s[kCount];
    return s[kSumV4] / s[kCount] / (2.0 * m2 * m2) - 1.0;
}

struct HistogramDeleter {
    void operator()(gsl_histogram* h) const { gsl_histogram_free(h); }
};
using Histogram = std::unique_ptr<gsl_histogram, HistogramDeleter>;

Histogram uniform_histogram(size_t bins, double lo, double hi) {
    Histogram h(gsl_histogram_alloc(bins));
    if (!h) throw std::bad_alloc();
    // Cannot fail: bins >= 1 and lo < hi are checked by the caller.
    gsl_histogram_set_ranges_uniform(h.get(), lo, hi);
    return h;
}

std::vector<double> edges(const gsl_histogram* h) { return std::vector<double>(h->range, h->range + h->n + 1); }
std::vector<double> counts(const gsl_histogram* h) { return std::vector<double>(h->bin, h->bin + h->n); }

class Velocity final : public Measurement {
public:
    Velocity(const gg_measure_def& def, const SimInfo& sim)
        : Measurement(def, sim), entries_(def.capacity, Sums(kQuantities, 0.0)) {
        analysis::disable_gsl_abort();
        reset();
    }

    Streams streams() const override { return Streams{false, false, true}; }
    std::vector<std::string> names() const override {
        return {"v2_edges", "v2_counts", "v_edges",  "vx_counts",   "vy_counts",      "v2_overflow",
                "v_overflow", "T_g",     "T_g_error", "kurtosis", "kurtosis_error", "a2",
                "a2_error"};
    }

    void on_sample(double, const double*, const double* v) override {
        const int64_t n = sim_.n;
        Sums s(kQuantities, 0.0);
        for (int64_t k = 0; k < n; ++k) {
            const double vx = v[2 * k], vy = v[2 * k + 1];
            const double v2 = vx * vx + vy * vy;
            s[kSumV2] += v2;
            s[kSumV4] += v2 * v2;
            s[kSumComponent4] += vx * vx * vx * vx + vy * vy * vy * vy;
        }
        s[kCount] = static_cast<double>(n);
        // What can run out of memory first, so that a sample is taken whole
        // or not at all.
        const double mean_v2 = s[kSumV2] / static_cast<double>(n);
        make_histograms(mean_v2);
        entries_.add(s);
        ++samples_;
        // The documented sum order (users can reproduce T_g bit for bit):
        // disks in index order within a sample, then samples in time order.
        for (int q = 0; q < kQuantities; ++q) total_[q] += s[q];
        histogram(v);
    }

    void reset() override {
        samples_ = 0;
        total_.assign(kQuantities, 0.0);
        entries_.clear();
        v2_.reset();
        vx_.reset();
        vy_.reset();
        v2_overflow_ = v_overflow_ = 0;
        resting_samples_ = 0;
    }

    void compute(ResultSet& out) const override {
        if (v2_) {
            out.set("v2_edges", edges(v2_.get()));
            out.set("v2_counts", counts(v2_.get()));
            out.set("v_edges", edges(vx_.get()));
            out.set("vx_counts", counts(vx_.get()));
            out.set("vy_counts", counts(vy_.get()));
            out.scalar("v2_overflow", static_cast<double>(v2_overflow_));
            out.scalar("v_overflow", static_cast<double>(v_overflow_));
        } else {
            const std::string why = samples_ == 0 ? "no samples yet"
                                                  : "all disks at rest so far: the automatic range "
                                                    "(10 <v^2>) is not set yet";
            for (const char* name : {"v2_edges", "v2_counts", "v_edges", "vx_counts", "vy_counts",
                                     "v2_overflow", "v_overflow"})
                out.unavailable(name, GG_ERR_NOT_ENOUGH_DATA, why);
        }
        moments(out);
    }

private:
    // The histograms, once the range is known (all three or none).
    void make_histograms(double mean_v2) {
        if (v2_ || (!(mean_v2 > 0) && def_.range_max == 0)) return;
        const double hi = def_.range_max > 0 ? def_.range_max : 10.0 * mean_v2;
        const double c = std::sqrt(hi);
        const size_t bins = static_cast<size_t>(def_.bins);
        Histogram v2 = uniform_histogram(bins, 0.0, hi);
        Histogram vx = uniform_histogram(bins, -c, c);
        Histogram vy = uniform_histogram(bins, -c, c);
        v2_ = std::move(v2);
        vx_ = std::move(vx);
        vy_ = std::move(vy);
    }

    void histogram(const double* v) {
        const int64_t n = sim_.n;
        if (!v2_) {
            ++resting_samples_;  // binned once the range is known
            return;
        }
        if (resting_samples_ > 0) {
            const double rest = static_cast<double>(resting_samples_ * n);
            gsl_histogram_accumulate(v2_.get(), 0.0, rest);
            gsl_histogram_accumulate(vx_.get(), 0.0, rest);
            gsl_histogram_accumulate(vy_.get(), 0.0, rest);
            resting_samples_ = 0;
        }
        for (int64_t k = 0; k < n; ++k) {
            const double vx = v[2 * k], vy = v[2 * k + 1];
            // GSL_EDOM (outside [lo, hi)) is the only failure: an overflow.
            if (gsl_histogram_increment(v2_.get(), vx * vx + vy * vy) != GSL_SUCCESS) ++v2_overflow_;
            if (gsl_histogram_increment(vx_.get(), vx) != GSL_SUCCESS) ++v_overflow_;
            if (gsl_histogram_increment(vy_.get(), vy) != GSL_SUCCESS) ++v_overflow_;
        }
    }

    void moments(ResultSet& out) const {
        struct Moment {
            const char* name;
            double (*f)(const Sums&);
        };
        const Moment list[] = {{"T_g", temperature}, {"kurtosis", kurtosis}, {"a2", sonine_a2}};
        const auto blocks = analysis::group_blocks(entries_.entries(), def_.blocks);
        const std::string why = std::to_string(entries_.entries().size()) + " stored sample sums (" +
                                std::to_string(samples_) + " samples), fewer than blocks = " +
                                std::to_string(def_.blocks);
        const bool moving = total_[kSumV2] > 0;
        for (const Moment& m : list) {
            const std::string err = std::string(m.name) + "_error";
            if (samples_ == 0 || (!moving && m.f != temperature)) {
                const char* reason = samples_ == 0 ? "no samples yet" : "all disks at rest: the ratio is undefined";
                out.unavailable(m.name, GG_ERR_NOT_ENOUGH_DATA, reason);
                out.unavailable(err, GG_ERR_NOT_ENOUGH_DATA, reason);
                continue;
            }
            // The value is over all samples; the blocks (which drop the
            // first entries that do not fill a block) give only the error.
            out.scalar(m.name, m.f(total_));
            const double e = blocks.empty() ? std::numeric_limits<double>::quiet_NaN()
                                            : analysis::jackknife(blocks, m.f).error;
            if (std::isfinite(e))
                out.scalar(err, e);
            else
                out.unavailable(err, GG_ERR_NOT_ENOUGH_DATA,
                                blocks.empty() ? why : "a block has all disks at rest");
        }
    }

    int64_t samples_ = 0;
    Sums total_;
    // Per-sample sums in `capacity` entries at most (blocks stay equally
    // weighted as they merge).
    analysis::MergingStore<Sums> entries_;
    Histogram v2_, vx_, vy_;
    int64_t v2_overflow_ = 0, v_overflow_ = 0;
    int64_t resting_samples_ = 0;
};

void defaults(gg_measure_def& d) {
    d.bins = 50;
    d.range_max = 0;
    // Four doubles per stored entry: 1 MiB of sample sums at most.
    d.capacity = 1 << 15;
}

Failure make(const gg_measure_def& d, const SimInfo& s, std::unique_ptr<Measurement>& out) {
    // Three histograms of bins doubles (plus edges): 48 MB at the cap.
    if (Failure f = require_range_count(d.bins, 1, 1000000, "bins"); f.failed()) return f;
    if (!std::isfinite(d.range_max)) return fail(GG_ERR_NOT_FINITE, "range_max is not finite", "range_max");
    if (d.range_max < 0)
        return fail(GG_ERR_OUT_OF_RANGE, "range_max = " + std::to_string(d.range_max) + " must be >= 0 (0 = automatic)",
                    "range_max");
    // Merging halves the stored entries: at least `blocks` must remain
    // (blocks itself is checked after make(), hence the clamp).
    const int64_t blocks = std::min<int64_t>(std::max<int64_t>(d.blocks, 2), 1000000);
    if (Failure f = require_range_count(d.capacity, 2 * blocks, int64_t(1) << 30, "capacity"); f.failed()) return f;
    out = std::make_unique<Velocity>(d, s);
    return ok();
}

}  // namespace

const KindEntry kVelocityKind{GG_MEASURE_VELOCITY, "velocity", defaults, make};

}  // namespace gg::measure
