// SPDX-License-Identifier: GPL-3.0-or-later
// Beyond the paper: profiles along a walled axis (GG_MEASURE_PROFILE,
// docs/measurements_kinds.md), for gases in gravity and vibrated beds, and the
// velocity profile of a sheared gas. The axis z is the caller's
// (gg_measure_def::axis), else the one gravity acts along, else the walled
// one (y if both are), else the gradient y of Lees-Edwards shear (u_t is
// then the flow velocity u_x(y)).
// At every sample each disk adds to its slice of z: a count, its mass m,
// its momentum m v and m v^2; the centre of mass height (mass-weighted,
// every disk) and its square are kept per sample. The slices' time
// averages then give the number density n(z), the mean velocity
// u(z) = sum m v / sum m and the temperature of the motion relative to it,
// T(z) = (sum m v^2 - |sum m v|^2 / sum m) / (2 count) (2D, k_B = 1: the
// kinetic energy per disk of the peculiar motion), each disk weighted with
// its own species' mass. Errors: block jackknife over `blocks` blocks of
// samples from fit_min on (the first block takes the samples that do not
// divide evenly).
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

// One sample's entry: its time, 1 (merged entries count their samples),
// the centre of mass height and its square, then kPer sums per slice.
enum : size_t { kTime = 0, kSamples, kCom, kCom2, kHead };
enum : size_t { kCount = 0, kMass, kPz, kPt, kMv2, kPer };

// The profile's axis: 0 (x) or 1 (y), the caller's `chosen` one if it is
// one of them, or -1 when the scene has no walled axis, no gravity and no
// shear to choose from.
int profile_axis(const SimInfo& s, int32_t chosen) {
    if (chosen == 0 || chosen == 1) return chosen;
    if (s.gravity[1] != 0.0) return 1;
    if (s.gravity[0] != 0.0) return 0;
    if (s.boundary[1] == GG_BOUNDARY_WALLS) return 1;
    if (s.boundary[0] == GG_BOUNDARY_WALLS) return 0;
    if (s.shear_rate > 0.0) return 1;
    return -1;
}

class ProfileMeasure final : public Measurement {
public:
    ProfileMeasure(const gg_measure_def& def, const SimInfo& sim)
        : Measurement(def, sim),
          axis_(static_cast<size_t>(profile_axis(sim, def.axis))),
          bins_(static_cast<size_t>(def.bins)),
          lo_(def.range_max > 0 ? def.range_min : 0.0),
          hi_(def.range_max > 0 ? def.range_max : sim.box),
          entries_(def.capacity, Entry(kHead + kPer * bins_, 0.0)) {}

    Streams streams() const override { return Streams{false, false, true}; }
    std::vector<std::string> names() const override {
        return {"axis",      "z_edges",       "density",     "density_error",  "u_z",
                "u_z_error", "u_t",           "u_t_error",   "T",              "T_error",
                "T_mean",    "T_mean_error",  "com_height",  "com_height_error", "com_fluctuation",
                "com_fluctuation_error", "samples", "time", "com_series"};
    }
    void on_sample(double time, const double* xy, const double* v) override;
    void reset() override { entries_.clear(); }
    void compute(ResultSet& out) const override;

private:
    size_t at(size_t bin, size_t q) const { return kHead + kPer * bin + q; }
    double width() const { return (hi_ - lo_) / static_cast<double>(bins_); }
    double mass(int64_t k) const { return sim_.species_mass[static_cast<size_t>(sim_.species[static_cast<size_t>(k)])]; }
    void profiles(ResultSet& out, const std::vector<std::vector<double>>& blocks) const;
    void centre(ResultSet& out, const std::vector<std::vector<double>>& blocks) const;

    size_t axis_, bins_;
    double lo_, hi_;
    analysis::MergingStore<Entry> entries_;
};

void ProfileMeasure::on_sample(double time, const double* xy, const double* v) {
    Entry e(kHead + kPer * bins_, 0.0);
    const size_t across = 1 - axis_;
    double mz = 0.0, m_total = 0.0;
    for (int64_t k = 0; k < sim_.n; ++k) {
        const double m = mass(k), z = xy[2 * k + axis_];
        const double vz = v[2 * k + axis_], vt = v[2 * k + across];
        mz += m * z;
        m_total += m;
        const double x = (z - lo_) / width();
        if (!(x >= 0.0 && x < static_cast<double>(bins_))) continue;
        const size_t b = static_cast<size_t>(x);
        e[at(b, kCount)] += 1.0;
        e[at(b, kMass)] += m;
        e[at(b, kPz)] += m * vz;
        e[at(b, kPt)] += m * vt;
        e[at(b, kMv2)] += m * (vz * vz + vt * vt);
    }
    e[kTime] = time;
    e[kSamples] = 1.0;
    e[kCom] = mz / m_total;
    e[kCom2] = e[kCom] * e[kCom];
    entries_.add(e);  // what can run out of memory: the sample is taken whole or not at all
}

// An estimate per slice; a slice that no disk visited in some block has
// no value (NaN, documented) and no error.
void ProfileMeasure::profiles(ResultSet& out, const std::vector<std::vector<double>>& blocks) const {
    const double area = width() * sim_.box;  // the slice's area: the box is square
    const auto each = [&](const char* name, auto&& f) {
        std::vector<double> value(bins_), error(bins_);
        for (size_t b = 0; b < bins_; ++b) {
            const analysis::Estimate e = analysis::jackknife(blocks, [&](const std::vector<double>& x) { return f(x, b); });
            value[b] = e.value;
            error[b] = e.error;
        }
        out.set(name, value);
        out.set(std::string(name) + "_error", error);
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    each("density", [&](const std::vector<double>& x, size_t b) { return x[at(b, kCount)] / (x[kSamples] * area); });
    each("u_z", [&](const std::vector<double>& x, size_t b) {
        return x[at(b, kMass)] > 0 ? x[at(b, kPz)] / x[at(b, kMass)] : nan;
    });
    each("u_t", [&](const std::vector<double>& x, size_t b) {
        return x[at(b, kMass)] > 0 ? x[at(b, kPt)] / x[at(b, kMass)] : nan;
    });
    const auto peculiar = [&](const std::vector<double>& x, size_t b) {
        const double m = x[at(b, kMass)], pz = x[at(b, kPz)], pt = x[at(b, kPt)];
        return m > 0 ? x[at(b, kMv2)] - (pz * pz + pt * pt) / m : 0.0;
    };
    each("T", [&](const std::vector<double>& x, size_t b) {
        return x[at(b, kCount)] > 0 ? 0.5 * peculiar(x, b) / x[at(b, kCount)] : nan;
    });
    report_estimate(out, "T_mean", analysis::jackknife(blocks, [&](const std::vector<double>& x) {
                        double sum = 0.0, count = 0.0;
                        for (size_t b = 0; b < bins_; ++b) {
                            sum += peculiar(x, b);
                            count += x[at(b, kCount)];
                        }
                        return count > 0 ? 0.5 * sum / count : nan;
                    }),
                    "no disk in the profile's range");
}

void ProfileMeasure::centre(ResultSet& out, const std::vector<std::vector<double>>& blocks) const {
    const std::string why = "fewer samples at t >= fit_min than 2";
    report_estimate(out, "com_height",
                    analysis::jackknife(blocks, [](const std::vector<double>& x) { return x[kCom] / x[kSamples]; }),
                    why);
    report_estimate(out, "com_fluctuation", analysis::jackknife(blocks, [](const std::vector<double>& x) {
                        const double mean = x[kCom] / x[kSamples];
                        return std::sqrt(std::max(0.0, x[kCom2] / x[kSamples] - mean * mean));
                    }),
                    why);
}

void ProfileMeasure::compute(ResultSet& out) const {
    out.scalar("axis", static_cast<double>(axis_));
    std::vector<double> edges(bins_ + 1);
    for (size_t k = 0; k <= bins_; ++k) edges[k] = lo_ + width() * static_cast<double>(k);
    out.set("z_edges", edges);
    const double stride = static_cast<double>(entries_.stride());
    std::vector<double> time, com;
    std::vector<std::vector<double>> selected;
    double samples = 0.0;
    for (const Entry& e : entries_.entries()) {
        time.push_back(e[kTime] / stride);
        com.push_back(e[kCom] / stride);
        if (std::isnan(def_.fit_min) || e[kTime] / stride >= def_.fit_min) {
            selected.push_back(e);
            samples += e[kSamples];
        }
    }
    out.set("time", time);
    out.set("com_series", com);
    out.scalar("samples", samples);
    if (selected.empty()) {
        const std::string why = "no sample at t >= fit_min";
        for (const char* name : {"density", "u_z", "u_t", "T", "T_mean", "com_height", "com_fluctuation"}) {
            out.unavailable(name, GG_ERR_NOT_ENOUGH_DATA, why);
            out.unavailable(std::string(name) + "_error", GG_ERR_NOT_ENOUGH_DATA, why);
        }
        return;
    }
    const int64_t blocks = std::min<int64_t>(def_.blocks, static_cast<int64_t>(selected.size()));
    auto grouped = analysis::group_blocks(selected, blocks < 2 ? 1 : blocks);
    // The samples group_blocks leaves out (the first n mod blocks) join the
    // first block: every sample counts in the values.
    const size_t skip = selected.size() % grouped.size();
    for (size_t s = 0; s < skip; ++s)
        for (size_t q = 0; q < grouped[0].size(); ++q) grouped[0][q] += selected[s][q];
    profiles(out, grouped);
    centre(out, grouped);
}

void defaults(gg_measure_def& d) {
    d.frame = GG_FRAME_LAB;
    d.bins = 40;
    d.capacity = 1 << 12;
}

Failure make(const gg_measure_def& d, const SimInfo& s, std::unique_ptr<Measurement>& out) {
    if (d.axis < -1 || d.axis > 1)
        return fail(GG_ERR_OUT_OF_RANGE,
                    "axis = " + std::to_string(d.axis) + " must be 0 (x), 1 (y) or -1 (the scene's own)", "axis");
    if (profile_axis(s, d.axis) < 0)
        return fail(GG_ERR_INVALID_ARGUMENT,
                    "the scene has no walled axis, no gravity and no shear: a profile is taken along the axis of "
                    "gravity, else along a walled one (gg_config::boundary_x, boundary_y), else along the "
                    "gradient of the shear (gg_config::shear_rate), unless gg_measure_def::axis names one",
                    "kind");
    if (Failure f = require_range_count(d.bins, 1, 1 << 12, "bins"); f.failed()) return f;
    if (!std::isfinite(d.range_min) || !std::isfinite(d.range_max))
        return fail(GG_ERR_NOT_FINITE, "range_min and range_max must be finite", "range_min");
    if (d.range_max == 0.0 && d.range_min != 0.0)
        return fail(GG_ERR_OUT_OF_RANGE,
                    "range_min = " + std::to_string(d.range_min) + " needs a range_max (0: the whole box from 0)",
                    "range_min");
    if (d.range_max != 0.0 && !(d.range_min >= 0.0 && d.range_min < d.range_max && d.range_max <= s.box))
        return fail(GG_ERR_OUT_OF_RANGE,
                    "range [" + std::to_string(d.range_min) + ", " + std::to_string(d.range_max) +
                        ") must lie in [0, L = " + std::to_string(s.box) + "] (range_max = 0: the whole box)",
                    "range_max");
    if (Failure f = require_fit_range(d.fit_min, d.fit_max, "fit_min", "fit_max"); f.failed()) return f;
    // Each sample keeps 4 + 5 bins doubles: the capacity bounds them to 2^27 doubles.
    const int64_t width = 4 + 5 * d.bins;
    if (Failure f = require_range_count(d.capacity, 4, std::max<int64_t>(4, (int64_t{1} << 27) / width), "capacity");
        f.failed())
        return f;
    out = std::make_unique<ProfileMeasure>(d, s);
    return ok();
}

}  // namespace

const KindEntry kProfileKind{GG_MEASURE_PROFILE, "profile", defaults, make};

}  // namespace gg::measure
