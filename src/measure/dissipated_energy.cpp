// SPDX-License-Identifier: GPL-3.0-or-later
// Fig. 10: the distribution of the energy dissipated per collision on fixed
// logarithmic bins, its power-law fit, and the paper's cutoff Delta.
//
// The histogram is an offset array keyed by the bin index k of the edges
// 10^(k / bins), not a gsl_histogram: GSL wants the range before the first
// event and finds a bin by bisection, while dE spans decades that are only
// known afterwards; here a bin is one log10 and an index, and the array
// grows (amortised) to the occupied range.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "measure/kinds.hpp"

namespace gg::measure {
namespace {

constexpr int64_t kMaxCapacity = int64_t{1} << 28;
// The automatic fit range starts at the first bin with this many counts: a
// power law fitted in log-log is biased by bins whose log count is noisy
// (relative Poisson error 1/sqrt(10) = 0.32 at the threshold).
constexpr int64_t kMinFitCount = 10;
// The automatic fit ends at Delta / kCutoffMargin, found in at most
// kMaxRounds refits.
constexpr double kCutoffMargin = 10;
constexpr int kMaxRounds = 20;

class DissipatedEnergy final : public Measurement {
public:
    DissipatedEnergy(const gg_measure_def& d, const SimInfo& s)
        : Measurement(d, s), start_(std::isnan(d.start) ? s.created_at : d.start) {}

    Streams streams() const override { return Streams{true, true, false}; }
    std::vector<std::string> names() const override {
        return {"dE",          "density",      "density_error", "counts",     "zero_count",
                "collisions",  "series_time",  "series_dE",     "mu",         "mu_error",
                "amplitude",   "amplitude_error", "rate",       "input_rate", "total_dissipated",
                "total_injected", "cutoff"};
    }

    void on_collisions(const gg_collision_event* ev, int64_t count) override {
        for (int64_t q = 0; q < count; ++q) {
            const double de = ev[q].energy_dissipated;
            // Each collision is taken whole or not at all: what can run out
            // of memory comes first (add() changes the counts last).
            const bool keep = static_cast<int64_t>(series_time_.size()) < def_.capacity;
            if (keep) {
                analysis::make_room(series_time_, 1);
                analysis::make_room(series_de_, 1);
            }
            // dE = 0 (R = 1, or an elastic TC-model collision) has no log
            // bin; a simulation never gives a negative or non-finite dE,
            // fed data might, and those are counted with the zeros.
            const bool binned = de > 0 && std::isfinite(de);
            if (binned) add(static_cast<int64_t>(std::floor(std::log10(de) * static_cast<double>(def_.bins))));
            if (keep) {
                series_time_.push_back(ev[q].time);
                series_de_.push_back(de);
            }
            ++collisions_;
            if (binned)
                total_dissipated_ += de;
            else
                ++zero_count_;
        }
        if (count > 0) last_ = std::max(last_, ev[count - 1].time);
    }

    void on_kicks(const gg_kick_event* ev, int64_t count) override {
        for (int64_t q = 0; q < count; ++q) total_injected_ += ev[q].energy_injected;
        if (count > 0) last_ = std::max(last_, ev[count - 1].time);
    }

    void reset() override {
        counts_.clear();
        k0_ = 0;
        collisions_ = zero_count_ = 0;
        total_dissipated_ = total_injected_ = 0;
        series_time_.clear();
        series_de_.clear();
        // Restart the window at the last event seen: it is the best lower
        // bound of "now" a measurement without samples has.
        if (last_ > start_) start_ = last_;
    }

    void compute(ResultSet& out) const override {
        const double pd = static_cast<double>(def_.bins);
        const double total = static_cast<double>(collisions_);
        std::vector<double> de, density, density_err, counts;
        size_t lo = 0, hi = counts_.size();
        while (lo < hi && counts_[lo] == 0) ++lo;
        while (hi > lo && counts_[hi - 1] == 0) --hi;
        for (size_t i = lo; i < hi; ++i) {
            const double k = static_cast<double>(k0_ + static_cast<int64_t>(i));
            const double a = std::pow(10.0, k / pd), b = std::pow(10.0, (k + 1) / pd);
            const double c = static_cast<double>(counts_[i]);
            de.push_back(std::sqrt(a * b));
            density.push_back(c / (total * (b - a)));
            density_err.push_back(std::sqrt(c) / (total * (b - a)));
            counts.push_back(c);
        }
        out.set("dE", de);
        out.set("density", density);
        out.set("density_error", density_err);
        out.set("counts", counts);
        out.scalar("zero_count", static_cast<double>(zero_count_));
        out.scalar("collisions", total);
        out.set("series_time", series_time_);
        out.set("series_dE", series_de_);
        out.scalar("total_dissipated", total_dissipated_);
        out.scalar("total_injected", total_injected_);

        const double elapsed = last_ - start_;
        const bool timed = collisions_ > 0 && elapsed > 0;
        const std::string no_time = "no collision after the start of the window yet";
        if (timed) {
            out.scalar("rate", total / elapsed);
            out.scalar("input_rate", total_injected_ / elapsed);
        } else {
            out.unavailable("rate", GG_ERR_NOT_ENOUGH_DATA, no_time);
            out.unavailable("input_rate", GG_ERR_NOT_ENOUGH_DATA, no_time);
        }

        // NaN bounds: low, the lowest bin with kMinFitCount counts; high,
        // well below the cutoff Delta the fit implies (the distribution bends
        // down towards it), which needs the fit: start from the highest bin
        // with kMinFitCount counts, then refit up to Delta / kCutoffMargin
        // until the fitted bins stop changing.
        double fit_lo = def_.fit_min, fit_hi = def_.fit_max;
        for (size_t i = 0; i < de.size(); ++i)
            if (counts[i] >= static_cast<double>(kMinFitCount)) {
                if (std::isnan(def_.fit_min) && std::isnan(fit_lo)) fit_lo = de[i];
                if (std::isnan(def_.fit_max)) fit_hi = de[i];
            }
        const double in_rate = timed ? total_injected_ / elapsed : 0, rate = timed ? total / elapsed : 0;
        size_t used = 0;
        analysis::FitResult r = fit(de, density, density_err, fit_lo, fit_hi, used);
        std::string why_no_cutoff;
        double delta = cutoff(r, in_rate, rate, why_no_cutoff);
        for (int round = 0; round < kMaxRounds && std::isnan(def_.fit_max) && std::isfinite(delta); ++round) {
            size_t now = 0;
            analysis::FitResult next = fit(de, density, density_err, fit_lo, delta / kCutoffMargin, now);
            if (now == used) break;
            used = now;
            r = next;
            delta = cutoff(r, in_rate, rate, why_no_cutoff);
        }
        report_fit(out, r, {"mu", "amplitude"});
        if (!r.ok)
            out.unavailable("cutoff", r.degenerate ? GG_ERR_NOT_ENOUGH_DATA : GG_ERR_FIT_FAILED, r.why);
        else if (!timed)
            out.unavailable("cutoff", GG_ERR_NOT_ENOUGH_DATA, no_time);
        else if (std::isnan(delta))
            out.unavailable("cutoff", GG_ERR_FIT_FAILED, why_no_cutoff);
        else
            out.scalar("cutoff", delta);
    }

private:
    // P = c dE^lambda on the bins in [lo, hi], weighted by their Poisson
    // errors; params become {mu = -lambda, amplitude = c}. `used`: bins fitted.
    static analysis::FitResult fit(const std::vector<double>& de, const std::vector<double>& density,
                                   const std::vector<double>& err, double lo, double hi, size_t& used) {
        std::vector<double> fx, fy, fs;
        if (!std::isnan(lo) && !std::isnan(hi)) analysis::select_range(de, density, err, lo, hi, fx, fy, fs);
        used = fx.size();
        analysis::FitResult r = analysis::fit_power_law(fx, fy, fs);
        if (r.ok) {
            r.params = {-r.params[1], r.params[0]};
            r.errors = {r.errors[1], r.errors[0]};
        }
        return r;
    }

    // rate * int_0^Delta dE a dE^-mu d(dE) = input_rate, i.e.
    // Delta^(2 - mu) = (2 - mu) input_rate / (rate a); the integral
    // converges at 0 only for mu < 2. NaN (and why) when there is none.
    static double cutoff(const analysis::FitResult& r, double input_rate, double rate, std::string& why) {
        if (!r.ok || !(rate > 0)) return std::nan("");
        const double mu = r.params[0], a = r.params[1];
        const double rhs = (2 - mu) * input_rate / (rate * a);
        if (!(mu < 2) || !(rhs > 0)) {
            why = "mu = " + std::to_string(mu) + " >= 2 or no energy injected: the fitted power law "
                  "carries no finite input energy";
            return std::nan("");
        }
        return std::pow(rhs, 1 / (2 - mu));
    }

    void add(int64_t k) {
        if (counts_.empty()) {
            counts_.assign(1, 0);
            k0_ = k;
        } else if (k < k0_) {
            // Grow by at least a decade so a slowly widening range costs
            // amortised O(1) per event.
            const int64_t grow = std::max<int64_t>(k0_ - k, def_.bins);
            counts_.insert(counts_.begin(), static_cast<size_t>(grow), 0);
            k0_ -= grow;
        } else if (k - k0_ >= static_cast<int64_t>(counts_.size())) {
            const int64_t need = k - k0_ + 1 - static_cast<int64_t>(counts_.size());
            counts_.resize(counts_.size() + static_cast<size_t>(std::max<int64_t>(need, def_.bins)), 0);
        }
        ++counts_[static_cast<size_t>(k - k0_)];
    }

    double start_;
    double last_ = -HUGE_VAL;
    std::vector<int64_t> counts_;  // counts_[i]: bin k0_ + i
    int64_t k0_ = 0;
    int64_t collisions_ = 0, zero_count_ = 0;
    double total_dissipated_ = 0, total_injected_ = 0;
    std::vector<double> series_time_, series_de_;
};

void defaults(gg_measure_def& d) {
    d.capacity = 4096;
    d.bins = 10;
}

Failure make(const gg_measure_def& d, const SimInfo& s, std::unique_ptr<Measurement>& out) {
    if (Failure f = first_failure({require_range_count(d.capacity, 0, kMaxCapacity, "capacity"),
                                   require_range_count(d.bins, 1, 1000, "bins"),
                                   require_fit_range(d.fit_min, d.fit_max, "fit_min", "fit_max")});
        f.failed())
        return f;
    if ((!std::isnan(d.fit_min) && !(d.fit_min > 0)) || (!std::isnan(d.fit_max) && !(d.fit_max > 0)))
        return fail(GG_ERR_OUT_OF_RANGE, "fit_min and fit_max are energies and must be > 0 (or NaN)",
                    !std::isnan(d.fit_min) && !(d.fit_min > 0) ? "fit_min" : "fit_max");
    out = std::make_unique<DissipatedEnergy>(d, s);
    return ok();
}

}  // namespace

const KindEntry kDissipatedEnergyKind{GG_MEASURE_DISSIPATED_ENERGY, "dissipated_energy", defaults, make};

}  // namespace gg::measure
