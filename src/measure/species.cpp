// SPDX-License-Identifier: GPL-3.0-or-later
// Beyond the paper: the measurements of a mixture or of rough disks per
// species (GG_MEASURE_SPECIES, docs/measurements_kinds.md). At every sample, per
// species: the partial temperatures T_s = m_s <v^2> / 2 and
// T_rot,s = I_s <w^2> (2D, one rotational degree of freedom), the moments
// of a2 = <v^4> / (2 <v^2>^2) - 1, the collisions per pair of species since
// the last sample, and the distribution of c = |v| / sqrt(2 T_s / m_s)
// (scaled by the sample's own temperature, so that a cooling gas keeps one
// histogram). Means and errors over the samples from fit_min on: block
// jackknife over `blocks` blocks of samples.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "analysis/merging_store.hpp"
#include "analysis/statistics.hpp"
#include "measure/kinds.hpp"

namespace gg::measure {
namespace {

using Entry = std::vector<double>;

// Layout of one sample's entry: time, interval, then per species (kPer
// values) and per ordered pair of species the collisions in the interval.
enum : size_t { kTime = 0, kInterval, kHead };
enum : size_t { kE2 = 0, kV2, kV4, kW2, kDisks, kPer };

class SpeciesMeasure final : public Measurement {
public:
    SpeciesMeasure(const gg_measure_def& def, const SimInfo& sim)
        : Measurement(def, sim),
          s_(static_cast<size_t>(sim.species_count)),
          width_(kHead + kPer * s_ + s_ * s_),
          entries_(def.capacity, Entry(width_, 0.0)),
          counts_(s_ * s_, 0.0),
          histogram_(s_ * static_cast<size_t>(def.bins), 0.0),
          disks_(s_, 0.0) {
        for (const int32_t k : sim.species) disks_[static_cast<size_t>(k)] += 1.0;
        reset();
    }

    Streams streams() const override { return Streams{true, false, true}; }
    bool wants_spins() const override { return true; }
    std::vector<std::string> names() const override {
        return {"time",       "T",          "T_rot",   "T_mean",  "T_mean_error",   "T_rot_mean",
                "T_rot_mean_error", "T_ratio", "T_ratio_error", "a2", "a2_error", "collision_rate",
                "collision_rate_error", "c_edges", "c_density"};
    }

    // Events naming no disk of the system (a detached measurement is fed
    // whatever the caller has) are not counted.
    void on_collisions(const gg_collision_event* ev, int64_t count) override {
        for (int64_t k = 0; k < count; ++k) {
            if (ev[k].i < 0 || ev[k].i >= sim_.n || ev[k].j < 0 || ev[k].j >= sim_.n) continue;
            const size_t a = static_cast<size_t>(sim_.species[static_cast<size_t>(ev[k].i)]);
            const size_t b = static_cast<size_t>(sim_.species[static_cast<size_t>(ev[k].j)]);
            counts_[a * s_ + b] += 1.0;
            if (a != b) counts_[b * s_ + a] += 1.0;
        }
    }
    void on_spins(const double* w) override { spins_.assign(w, w + sim_.n); }
    void on_sample(double time, const double*, const double* v) override;

    void reset() override {
        entries_.clear();
        std::fill(counts_.begin(), counts_.end(), 0.0);
        std::fill(histogram_.begin(), histogram_.end(), 0.0);
        histogram_samples_ = 0;
        last_time_ = std::isnan(def_.start) ? sim_.created_at : def_.start;
    }
    void compute(ResultSet& out) const override;

private:
    size_t per(size_t s, size_t q) const { return kHead + kPer * s + q; }
    size_t pair(size_t a, size_t b) const { return kHead + kPer * s_ + a * s_ + b; }
    double range() const { return def_.range_max > 0 ? def_.range_max : 4.0; }
    void series(ResultSet& out) const;
    void means(ResultSet& out, const std::vector<std::vector<double>>& blocks) const;

    size_t s_, width_;
    analysis::MergingStore<Entry> entries_;
    std::vector<double> counts_;     // collisions per ordered pair since the last sample
    std::vector<double> spins_;      // the spins of the coming sample
    std::vector<double> histogram_;  // S x bins counts of c
    int64_t histogram_samples_ = 0;
    std::vector<double> disks_;      // disks per species
    double last_time_ = 0.0;
};

void SpeciesMeasure::on_sample(double time, const double*, const double* v) {
    Entry e(width_, 0.0);
    e[kTime] = time;
    e[kInterval] = time - last_time_;
    for (int64_t k = 0; k < sim_.n; ++k) {
        const size_t s = static_cast<size_t>(sim_.species[static_cast<size_t>(k)]);
        const double v2 = v[2 * k] * v[2 * k] + v[2 * k + 1] * v[2 * k + 1];
        e[per(s, kE2)] += sim_.species_mass[s] * v2;
        e[per(s, kV2)] += v2;
        e[per(s, kV4)] += v2 * v2;
        if (!spins_.empty()) e[per(s, kW2)] += sim_.species_inertia[s] * spins_[static_cast<size_t>(k)] * spins_[static_cast<size_t>(k)];
        e[per(s, kDisks)] += 1.0;
    }
    for (size_t q = 0; q < s_ * s_; ++q) e[kHead + kPer * s_ + q] = counts_[q];
    // The scaled speeds, by the sample's own mean v^2 of each species.
    const size_t bins = static_cast<size_t>(def_.bins);
    std::vector<double> h(histogram_.size(), 0.0);
    for (int64_t k = 0; k < sim_.n; ++k) {
        const size_t s = static_cast<size_t>(sim_.species[static_cast<size_t>(k)]);
        const double mean_v2 = e[per(s, kV2)] / e[per(s, kDisks)];
        if (!(mean_v2 > 0.0)) continue;
        const double c = std::sqrt((v[2 * k] * v[2 * k] + v[2 * k + 1] * v[2 * k + 1]) / mean_v2);
        const double x = c / range() * static_cast<double>(bins);
        if (x < static_cast<double>(bins)) h[s * bins + static_cast<size_t>(x)] += 1.0;
    }
    entries_.add(e);  // what can run out of memory: the sample is taken whole or not at all
    for (size_t q = 0; q < h.size(); ++q) histogram_[q] += h[q];
    ++histogram_samples_;
    std::fill(counts_.begin(), counts_.end(), 0.0);
    last_time_ = time;
}

void SpeciesMeasure::series(ResultSet& out) const {
    const auto& es = entries_.entries();
    const double stride = static_cast<double>(entries_.stride());
    std::vector<double> time, t, t_rot;
    for (const Entry& e : es) {
        time.push_back(e[kTime] / stride);
        for (size_t s = 0; s < s_; ++s) {
            const double n = e[per(s, kDisks)];
            t.push_back(n > 0 ? 0.5 * e[per(s, kE2)] / n : std::nan(""));
            t_rot.push_back(n > 0 ? e[per(s, kW2)] / n : std::nan(""));
        }
    }
    out.set("time", time);
    out.set("T", t);
    out.set("T_rot", t_rot);
}

void SpeciesMeasure::means(ResultSet& out, const std::vector<std::vector<double>>& blocks) const {
    const std::string why = "fewer samples at t >= fit_min than blocks = " + std::to_string(def_.blocks);
    std::vector<std::string> names = {"T_mean", "T_rot_mean", "T_ratio", "a2"};
    std::vector<std::vector<analysis::Estimate>> est(names.size());
    for (size_t s = 0; s < s_; ++s) {
        const auto temp = [&](const std::vector<double>& x, size_t k) { return 0.5 * x[per(k, kE2)] / x[per(k, kDisks)]; };
        est[0].push_back(analysis::jackknife(blocks, [&](const std::vector<double>& x) { return temp(x, s); }));
        est[1].push_back(analysis::jackknife(
            blocks, [&](const std::vector<double>& x) { return x[per(s, kW2)] / x[per(s, kDisks)]; }));
        est[2].push_back(analysis::jackknife(blocks, [&](const std::vector<double>& x) { return temp(x, s) / temp(x, 0); }));
        est[3].push_back(analysis::jackknife(blocks, [&](const std::vector<double>& x) {
            const double m2 = x[per(s, kV2)] / x[per(s, kDisks)];
            return x[per(s, kV4)] / x[per(s, kDisks)] / (2.0 * m2 * m2) - 1.0;
        }));
    }
    std::vector<analysis::Estimate> rates;
    for (size_t a = 0; a < s_; ++a)
        for (size_t b = 0; b < s_; ++b)
            rates.push_back(analysis::jackknife(blocks, [&](const std::vector<double>& x) {
                return (a == b ? 2.0 : 1.0) * x[pair(a, b)] / (disks_[a] * x[kInterval]);
            }));
    est.push_back(rates);
    names.push_back("collision_rate");
    for (size_t k = 0; k < names.size(); ++k) {
        std::vector<double> value, error;
        bool have_error = true;
        for (const analysis::Estimate& e : est[k]) {
            value.push_back(e.value);
            error.push_back(e.error);
            have_error = have_error && !std::isnan(e.error);
        }
        out.set(names[k], value);
        if (have_error)
            out.set(names[k] + "_error", error);
        else
            out.unavailable(names[k] + "_error", GG_ERR_NOT_ENOUGH_DATA, why);
    }
}

void SpeciesMeasure::compute(ResultSet& out) const {
    series(out);
    std::vector<std::vector<double>> selected;
    for (const Entry& e : entries_.entries())
        if (std::isnan(def_.fit_min) || e[kTime] / static_cast<double>(entries_.stride()) >= def_.fit_min)
            selected.push_back(e);
    const std::string why = std::to_string(selected.size()) + " samples at t >= fit_min";
    if (selected.empty()) {
        for (const char* name : {"T_mean", "T_rot_mean", "T_ratio", "a2", "collision_rate"}) {
            out.unavailable(name, GG_ERR_NOT_ENOUGH_DATA, why);
            out.unavailable(std::string(name) + "_error", GG_ERR_NOT_ENOUGH_DATA, why);
        }
    } else {
        const int64_t blocks = std::min<int64_t>(def_.blocks, static_cast<int64_t>(selected.size()));
        means(out, analysis::group_blocks(selected, blocks < 2 ? 1 : blocks));
    }
    const size_t bins = static_cast<size_t>(def_.bins);
    std::vector<double> edges(bins + 1), density(histogram_.size(), 0.0);
    const double width = range() / static_cast<double>(bins);
    for (size_t k = 0; k <= bins; ++k) edges[k] = width * static_cast<double>(k);
    for (size_t s = 0; s < s_; ++s)
        for (size_t k = 0; k < bins; ++k)
            if (histogram_samples_ > 0 && disks_[s] > 0)
                density[s * bins + k] =
                    histogram_[s * bins + k] / (width * disks_[s] * static_cast<double>(histogram_samples_));
    out.set("c_edges", edges);
    out.set("c_density", density);
}

void defaults(gg_measure_def& d) {
    d.bins = 40;
    d.range_max = 4.0;
    d.capacity = 1 << 16;
}

Failure make(const gg_measure_def& d, const SimInfo& s, std::unique_ptr<Measurement>& out) {
    if (Failure f = require_range_count(d.bins, 1, 1 << 16, "bins"); f.failed()) return f;
    if (!(d.range_max >= 0) || !std::isfinite(d.range_max))
        return fail(GG_ERR_OUT_OF_RANGE, "range_max = " + std::to_string(d.range_max) + " must be finite and >= 0");
    if (Failure f = require_fit_range(d.fit_min, d.fit_max, "fit_min", "fit_max"); f.failed()) return f;
    // Each sample keeps 2 + 5 S + S^2 doubles: the capacity bounds them to 2^27 doubles.
    const int64_t width = 2 + 5 * int64_t{s.species_count} + int64_t{s.species_count} * s.species_count;
    if (Failure f = require_range_count(d.capacity, 4, std::max<int64_t>(4, (int64_t{1} << 27) / width), "capacity");
        f.failed())
        return f;
    out = std::make_unique<SpeciesMeasure>(d, s);
    return ok();
}

}  // namespace

const KindEntry kSpeciesKind{GG_MEASURE_SPECIES, "species", defaults, make};

}  // namespace gg::measure
