// SPDX-License-Identifier: GPL-3.0-or-later
// Figs. 8 and 9: structure factors of density and velocity, eq. (18) of Peng
// & Ohta with the self term dropped, radially averaged, with the power-law
// and small-k fits and the subtraction of an elastic baseline.
//
// rho_k = sum_j exp(-i k.r_j) and V_k = sum_j v_j exp(-i k.r_j) are direct
// sums over the disks, not FFTs: an FFT needs the disks deposited on a grid,
// which aliases wave vectors beyond the grid's Nyquist limit into the ones
// wanted and smears the rest by the deposit's window; the direct sum is exact
// for every k = (2 pi / L)(n_x, n_y). The phases come from recurrences,
// exp(-i k0 x)^n_x by repeated complex multiplication (one cos and sin per
// disk and axis per sample), so the cost is N complex multiply-adds per wave
// vector and the round-off grows only linearly with n. Only the half plane
// n_x > 0 or (n_x = 0, n_y > 0) is computed: rho_-k = conj(rho_k).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "analysis/block_accumulator.hpp"
#include "measure/kinds.hpp"

namespace gg::measure {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Row {
    int64_t nx, ny_max;  // modes n_y in [-ny_max, ny_max] (n_x = 0: [1, ny_max])
    size_t first;        // index of the row's first mode
};

class Structure final : public Measurement {
public:
    Structure(const gg_measure_def& def, const SimInfo& sim, double kmax)
        : Measurement(def, sim), k0_(2.0 * M_PI / sim.box), acc_(1, def.blocks) {
        const double q = kmax / k0_;
        // Slack so that range_max = k0 * n includes |k| = k0 * n exactly.
        const auto n2_max = static_cast<int64_t>(std::floor(q * q * (1 + 1e-12)));
        const auto n_max = static_cast<int64_t>(std::floor(std::sqrt(static_cast<double>(n2_max))));
        const bool automatic = def.bins == 0;
        const int64_t nb = automatic ? std::max<int64_t>(1, n_max) : def.bins;
        const double width = automatic ? k0_ : kmax / static_cast<double>(nb);
        std::vector<int64_t> count(static_cast<size_t>(nb), 0);
        std::vector<double> ksum(static_cast<size_t>(nb), 0.0);
        size_t index = 0;
        for (int64_t nx = 0; nx <= n_max; ++nx) {
            int64_t h = static_cast<int64_t>(std::floor(std::sqrt(static_cast<double>(n2_max - nx * nx))));
            while (nx * nx + h * h > n2_max) --h;
            while (nx * nx + (h + 1) * (h + 1) <= n2_max) ++h;
            if (nx == 0 && h < 1) continue;
            rows_.push_back(Row{nx, h, index});
            for (int64_t ny = (nx == 0 ? 1 : -h); ny <= h; ++ny, ++index) {
                const int64_t n2 = nx * nx + ny * ny;
                const double k = k0_ * std::sqrt(static_cast<double>(n2));
                int64_t b;
                if (automatic) {
                    // Bin b holds n in (b, b + 1], decided in integers.
                    b = static_cast<int64_t>(std::floor(std::sqrt(static_cast<double>(n2))));
                    while (b * b > n2) --b;
                    while ((b + 1) * (b + 1) <= n2) ++b;
                    if (b * b == n2) --b;
                } else {
                    b = static_cast<int64_t>(std::ceil(k / width)) - 1;
                }
                b = std::min<int64_t>(std::max<int64_t>(b, 0), nb - 1);
                mode_bin_.push_back(b);
                ++count[static_cast<size_t>(b)];
                ksum[static_cast<size_t>(b)] += k;
            }
        }
        slot_.assign(static_cast<size_t>(nb), -1);
        for (size_t b = 0; b < count.size(); ++b)
            if (count[b] > 0) {
                slot_[b] = static_cast<int64_t>(k_.size());
                k_.push_back(ksum[b] / static_cast<double>(count[b]));
                // Both k and -k are wave vectors of the bin.
                modes_.push_back(2.0 * static_cast<double>(count[b]));
                inv_count_.push_back(1.0 / static_cast<double>(count[b]));
            }
        for (int64_t& b : mode_bin_) b = slot_[static_cast<size_t>(b)];
        const size_t nm = mode_bin_.size();
        rho_.resize(2 * nm);
        vx_.resize(2 * nm);
        vy_.resize(2 * nm);
        acc_ = analysis::BlockAccumulator(2 * k_.size(), def.blocks);
        profile_.resize(2 * k_.size());
    }

    Streams streams() const override { return Streams{false, false, true}; }
    std::vector<std::string> names() const override {
        return {"k",     "modes",       "S_rho", "S_rho_error", "S_v", "S_v_error", "S_rho_raw",
                "S_rho_raw_error", "S_v_raw", "S_v_raw_error", "beta1", "beta1_error", "beta2",
                "beta2_error", "s0", "s0_error", "s1", "s1_error", "beta1_chi2_dof", "beta2_chi2_dof",
                "s_chi2_dof"};
    }

    void on_sample(double, const double* xy, const double* v) override {
        const int64_t n = sim_.n;
        ex_.resize(static_cast<size_t>(2 * n));
        ey_.resize(static_cast<size_t>(2 * n));
        a_.resize(static_cast<size_t>(2 * n));
        double v2 = 0;
        for (int64_t j = 0; j < n; ++j) {
            const size_t u = static_cast<size_t>(2 * j);
            const double px = k0_ * xy[u], py = k0_ * xy[u + 1];
            ex_[u] = std::cos(px);
            ex_[u + 1] = -std::sin(px);
            ey_[u] = std::cos(py);
            ey_[u + 1] = -std::sin(py);
            a_[u] = 1;
            a_[u + 1] = 0;
            v2 += v[u] * v[u] + v[u + 1] * v[u + 1];
        }
        b_.resize(static_cast<size_t>(2 * n));
        for (const Row& row : rows_) {
            // The row's index of n_y = 0 (virtual for the n_x = 0 row).
            const size_t zero = row.nx == 0 ? row.first - 1 : row.first + static_cast<size_t>(row.ny_max);
            if (row.nx > 0) {
                for (int64_t j = 0; j < n; ++j) {
                    const size_t u = static_cast<size_t>(2 * j);
                    const double t = a_[u] * ex_[u] - a_[u + 1] * ex_[u + 1];
                    a_[u + 1] = a_[u] * ex_[u + 1] + a_[u + 1] * ex_[u];
                    a_[u] = t;
                }
                sum_mode(zero, a_.data(), v, n);
            }
            // Mode by mode with the disks innermost: the six sums stay in
            // registers; each mode's sum runs over j = 0 .. N-1 in order.
            for (int sign = 1; sign >= (row.nx > 0 ? -1 : 1); sign -= 2) {
                std::copy(a_.begin(), a_.end(), b_.begin());
                for (int64_t ny = 1; ny <= row.ny_max; ++ny) {
                    if (sign > 0)
                        for (int64_t j = 0; j < n; ++j) {
                            const size_t u = static_cast<size_t>(2 * j);
                            const double t = b_[u] * ey_[u] - b_[u + 1] * ey_[u + 1];
                            b_[u + 1] = b_[u] * ey_[u + 1] + b_[u + 1] * ey_[u];
                            b_[u] = t;
                        }
                    else
                        for (int64_t j = 0; j < n; ++j) {  // times conj(exp(-i k0 y))
                            const size_t u = static_cast<size_t>(2 * j);
                            const double t = b_[u] * ey_[u] + b_[u + 1] * ey_[u + 1];
                            b_[u + 1] = b_[u + 1] * ey_[u] - b_[u] * ey_[u + 1];
                            b_[u] = t;
                        }
                    sum_mode(sign > 0 ? zero + static_cast<size_t>(ny) : zero - static_cast<size_t>(ny), b_.data(),
                             v, n);
                }
            }
        }
        const double inv_n = 1.0 / static_cast<double>(n);
        const double self_v = v2 * inv_n;
        const size_t nb = k_.size();
        std::fill(profile_.begin(), profile_.end(), 0.0);
        for (size_t m = 0; m < mode_bin_.size(); ++m) {
            const size_t s = static_cast<size_t>(mode_bin_[m]);
            const double r2 = rho_[2 * m] * rho_[2 * m] + rho_[2 * m + 1] * rho_[2 * m + 1];
            const double w2 = vx_[2 * m] * vx_[2 * m] + vx_[2 * m + 1] * vx_[2 * m + 1] +
                              vy_[2 * m] * vy_[2 * m] + vy_[2 * m + 1] * vy_[2 * m + 1];
            profile_[s] += r2 * inv_n - 1.0;
            profile_[nb + s] += w2 * inv_n - self_v;
        }
        for (size_t s = 0; s < nb; ++s) {
            profile_[s] *= inv_count_[s];
            profile_[nb + s] *= inv_count_[s];
        }
        acc_.add(profile_.data());
    }

    void reset() override { acc_.clear(); }

    void sum_mode(size_t m, const double* e, const double* v, int64_t n) {
        double rr = 0, ri = 0, xr = 0, xi = 0, yr = 0, yi = 0;
        for (int64_t j = 0; j < n; ++j) {
            const size_t u = static_cast<size_t>(2 * j);
            rr += e[u];
            ri += e[u + 1];
            xr += v[u] * e[u];
            xi += v[u] * e[u + 1];
            yr += v[u + 1] * e[u];
            yi += v[u + 1] * e[u + 1];
        }
        rho_[2 * m] = rr;
        rho_[2 * m + 1] = ri;
        vx_[2 * m] = xr;
        vx_[2 * m + 1] = xi;
        vy_[2 * m] = yr;
        vy_[2 * m + 1] = yi;
    }

    // Current raw means and errors (errors NaN with fewer samples than
    // blocks); false without samples.
    bool raw(std::vector<double>& mean, std::vector<double>& error) const {
        if (acc_.estimate(mean, error)) return true;
        if (!acc_.mean_all(mean)) return false;
        error.assign(mean.size(), kNaN);
        return true;
    }

    Failure set_baseline(const Measurement* other) override {
        if (!other) {
            has_baseline_ = false;
            return ok();
        }
        const auto* b = dynamic_cast<const Structure*>(other);
        if (!b) return fail(GG_ERR_INVALID_ARGUMENT, "the baseline is not a structure-factor measurement");
        if (b->k_ != k_ || b->modes_ != modes_)
            return fail(GG_ERR_INVALID_ARGUMENT,
                        "the baseline has other k bins (it needs the same L, range_max and bins)");
        std::vector<double> mean, error;
        if (!b->raw(mean, error)) return fail(GG_ERR_NOT_ENOUGH_DATA, "the baseline has no samples");
        base_mean_ = std::move(mean);
        base_error_ = std::move(error);
        has_baseline_ = true;
        return ok();
    }

    void compute(ResultSet& out) const override {
        out.set("k", k_);
        out.set("modes", modes_);
        const size_t nb = k_.size();
        std::vector<double> mean, error;
        if (!raw(mean, error)) {
            for (const std::string& name : names())
                if (name != "k" && name != "modes") out.unavailable(name, GG_ERR_NOT_ENOUGH_DATA, "no samples yet");
            return;
        }
        const std::string few = std::to_string(acc_.samples()) + " samples, fewer than blocks = " +
                                std::to_string(def_.blocks);
        auto part = [&](const std::vector<double>& x, size_t q) {
            return std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(q * nb),
                                       x.begin() + static_cast<std::ptrdiff_t>((q + 1) * nb));
        };
        auto put = [&](const std::string& name, const std::vector<double>& m, const std::vector<double>& e,
                       const std::string& why) {
            out.set(name, m);
            if (std::any_of(e.begin(), e.end(), [](double x) { return std::isnan(x); }))
                out.unavailable(name + "_error", GG_ERR_NOT_ENOUGH_DATA, why);
            else
                out.set(name + "_error", e);
        };
        std::vector<double> s[2], se[2];
        const char* raw_names[2] = {"S_rho_raw", "S_v_raw"};
        const char* names[2] = {"S_rho", "S_v"};
        for (size_t q = 0; q < 2; ++q) {
            s[q] = part(mean, q);
            se[q] = part(error, q);
            put(raw_names[q], s[q], se[q], few);
            if (has_baseline_) {
                const std::vector<double> bm = part(base_mean_, q), be = part(base_error_, q);
                for (size_t i = 0; i < nb; ++i) {
                    s[q][i] -= bm[i];
                    se[q][i] = std::hypot(se[q][i], be[i]);
                }
            }
            put(names[q], s[q], se[q], few + " (here or in the baseline)");
        }
        fits(out, s, se);
    }

private:
    void fits(ResultSet& out, const std::vector<double> (&s)[2], const std::vector<double> (&se)[2]) const {
        const double lo = std::isnan(def_.fit_min) ? k0_ : def_.fit_min;
        const double hi = std::isnan(def_.fit_max) ? 100.0 / sim_.box : def_.fit_max;
        const char* beta_names[2] = {"beta1", "beta2"};
        for (size_t q = 0; q < 2; ++q) {
            analysis::FitResult r = weighted(s[q], se[q], lo, hi, [](auto& x, auto& y, auto& e) {
                return analysis::fit_power_law(x, y, e);
            });
            if (r.ok) {
                r.params = {-r.params[1]};
                r.errors = {r.errors[1]};
            }
            report_fit(out, r, {beta_names[q]});
            chi2(out, std::string(beta_names[q]) + "_chi2_dof", r);
        }
        analysis::FitResult r = weighted(s[0], se[0], lo, hi, [](auto& x, auto& y, auto& e) {
            for (double& k : x) k *= k;
            return analysis::fit_line(x, y, e);
        });
        if (r.ok) r.params[0] = -r.params[0];
        report_fit(out, r, {"s0", "s1"});
        chi2(out, "s_chi2_dof", r);
    }

    // The weighted fits' errors are not scaled by it: a value well above 1
    // says the model or the error bars do not describe the bins.
    static void chi2(ResultSet& out, const std::string& name, const analysis::FitResult& r) {
        if (r.ok)
            out.scalar(name, r.chi2_dof);
        else
            out.unavailable(name, r.degenerate ? GG_ERR_NOT_ENOUGH_DATA : GG_ERR_FIT_FAILED, r.why);
    }

    template <class Fit>
    analysis::FitResult weighted(const std::vector<double>& y, const std::vector<double>& e, double lo,
                                 double hi, Fit fit) const {
        analysis::FitResult r;
        std::vector<double> xs, ys, es;
        analysis::select_range(k_, y, e, lo, hi, xs, ys, es);
        if (std::any_of(es.begin(), es.end(), [](double x) { return !(x > 0); })) {
            r.degenerate = true;
            r.why = "the fits are weighted and need error bars > 0 in the fit range (more samples than blocks)";
            return r;
        }
        return fit(xs, ys, es);
    }

    double k0_;
    std::vector<Row> rows_;
    std::vector<int64_t> mode_bin_, slot_;
    std::vector<double> k_, modes_, inv_count_;
    analysis::BlockAccumulator acc_;
    std::vector<double> rho_, vx_, vy_, ex_, ey_, a_, b_, profile_;  // per-sample scratch
    bool has_baseline_ = false;
    std::vector<double> base_mean_, base_error_;
};

void defaults(gg_measure_def& d) { d.bins = 0; }

Failure make(const gg_measure_def& d, const SimInfo& s, std::unique_ptr<Measurement>& out) {
    if (Failure f = first_failure({require_range_count(d.bins, 0, 1000000, "bins"),
                                   require_fit_range(d.fit_min, d.fit_max, "fit_min", "fit_max")});
        f.failed())
        return f;
    if (!std::isfinite(d.range_max)) return fail(GG_ERR_NOT_FINITE, "range_max is not finite", "range_max");
    if (d.range_max < 0) return fail(GG_ERR_OUT_OF_RANGE, "range_max must be >= 0 (0 = automatic)", "range_max");
    const double k0 = 2.0 * M_PI / s.box;
    // Automatic: the first 20 shells (k up to 40 pi / L, past the paper's
    // fit range k <= 100 for L = 1), or 2 pi / sigma if that is smaller.
    // All wave vectors up to 2 pi / sigma cost 20-40 times more per sample.
    const double kmax = d.range_max > 0 ? d.range_max : std::min(2.0 * M_PI / s.sigma, 20.0 * k0);
    if (kmax < k0 * (1 - 1e-12))
        return fail(GG_ERR_OUT_OF_RANGE, "range_max = " + std::to_string(kmax) +
                                             " is below the smallest wave vector 2 pi / L = " + std::to_string(k0),
                    "range_max");
    // Half-plane wave vectors, about pi q^2 / 2: each holds six doubles.
    const double q = kmax / k0;
    if (d.capacity < 1) return fail(GG_ERR_OUT_OF_RANGE, "capacity must be >= 1", "capacity");
    if (0.5 * M_PI * q * q > static_cast<double>(d.capacity))
        return fail(GG_ERR_OUT_OF_RANGE, "range_max = " + std::to_string(kmax) + " gives about " +
                                             std::to_string(0.5 * M_PI * q * q) +
                                             " wave vectors, more than capacity = " + std::to_string(d.capacity),
                    "range_max");
    out = std::make_unique<Structure>(d, s, kmax);
    return ok();
}

}  // namespace

const KindEntry kStructureKind{GG_MEASURE_STRUCTURE, "structure", defaults, make};

}  // namespace gg::measure
