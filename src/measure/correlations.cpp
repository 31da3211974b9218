// SPDX-License-Identifier: GPL-3.0-or-later
// Fig. 7: real-space correlations of the coarse-grained number, momentum and
// kinetic-energy fields, eqs. (13)-(17) of Peng & Ohta.
//
// Each sample is binned onto an M x M grid of cells (side a = L / M, about
// cell_size sigma); the periodic autocorrelations C_ff(R) = (1/N) sum_c
// df(c) df(c + R) and the momentum tensor C_ab(R) come from one FFTW r2c
// transform per field and one c2r per product (Wiener-Khinchin), so a sample
// costs O(N + M^2 log M). The tensor is projected on the displacement
// direction (C_par) and its normal (C_perp) per displacement vector before
// the radial average, because the projection depends on the direction.
#include <cmath>
#include <limits>
#include <vector>

#include "analysis/block_accumulator.hpp"
#include "analysis/fftw_plan.hpp"
#include "measure/kinds.hpp"

namespace gg::measure {
namespace {

// A grid of M^2 cells with M beyond this is not coarse-graining any more and
// would cost M^2 doubles per field.
constexpr int64_t kMaxCells = 4096;
constexpr int kFields = 4;  // number, momentum x, momentum y, energy
const char* const kNames[kFields] = {"C_rhorho", "C_par", "C_perp", "C_ee"};

class Correlations final : public Measurement {
public:
    Correlations(const gg_measure_def& def, const SimInfo& sim, int64_t m)
        : Measurement(def, sim),
          m_(m),
          half_(m / 2 + 1),
          grid_(static_cast<size_t>(m * m)),
          out_(static_cast<size_t>(m * m)),
          spec_(static_cast<size_t>(m * half_)),
          prod_(static_cast<size_t>(m * half_)),
          fields_(static_cast<size_t>(kFields * m * half_)),
          r2c_([&] {
              return fftw_plan_dft_r2c_2d(static_cast<int>(m), static_cast<int>(m), grid_.data(),
                                          spec_.data(), FFTW_ESTIMATE);
          }),
          c2r_([&] {
              return fftw_plan_dft_c2r_2d(static_cast<int>(m), static_cast<int>(m), prod_.data(),
                                          out_.data(), FFTW_ESTIMATE);
          }),
          acc_(1, def.blocks) {
        const double a = sim.box / static_cast<double>(m);
        // Bins are centred on multiples of the width so that bin 0 holds
        // R = 0 alone (where C_par and C_perp are defined differently) as
        // long as the width exceeds half a cell.
        const int64_t nb = def.bins > 0 ? def.bins : m / 2;
        const double width = nb > 0 ? 0.5 * sim.box / static_cast<double>(nb) : sim.box;
        std::vector<int64_t> count(static_cast<size_t>(nb + 1), 0);
        bin_of_.assign(static_cast<size_t>(m * m), -1);
        rx2_.assign(bin_of_.size(), 0.5);
        rxy_.assign(bin_of_.size(), 0.0);
        for (int64_t i = 0; i < m; ++i)
            for (int64_t j = 0; j < m; ++j) {
                const double dx = static_cast<double>(i > m / 2 ? i - m : i);
                const double dy = static_cast<double>(j > m / 2 ? j - m : j);
                const double len = std::sqrt(dx * dx + dy * dy);
                const auto b = static_cast<int64_t>(std::floor(len * a / width + 0.5));
                if (b > nb) continue;
                const size_t c = static_cast<size_t>(i * m + j);
                bin_of_[c] = b;
                if (len > 0) {
                    rx2_[c] = dx * dx / (len * len);
                    rxy_[c] = dx * dy / (len * len);
                }
                ++count[static_cast<size_t>(b)];
            }
        // Empty bins (possible with many user bins) are left out of the
        // results rather than reported as NaN.
        slot_.assign(count.size(), -1);
        for (size_t b = 0; b < count.size(); ++b)
            if (count[b] > 0) {
                slot_[b] = static_cast<int64_t>(r_.size());
                r_.push_back(static_cast<double>(b) * width / sim.sigma);
                inv_count_.push_back(1.0 / static_cast<double>(count[b]));
            }
        cell_sigma_ = a / sim.sigma;
        acc_ = analysis::BlockAccumulator(kFields * r_.size(), def.blocks);
        profile_.assign(kFields * r_.size(), 0.0);
    }

    Streams streams() const override { return Streams{false, false, true}; }
    std::vector<std::string> names() const override {
        std::vector<std::string> n{"r"};
        for (const char* f : kNames) {
            n.emplace_back(f);
            n.emplace_back(std::string(f) + "_error");
        }
        n.emplace_back("cell_size");
        return n;
    }

    // The coarse-grained fields (number, momentum, energy per cell, the
    // number's and energy's means removed) and their Fourier transforms.
    void transform_fields(const double* xy, const double* v) {
        const int64_t m = m_, cells = m * m;
        const double inv_a = static_cast<double>(m) / sim_.box;
        std::vector<double>& f = field_values_;
        f.assign(static_cast<size_t>(kFields * cells), 0.0);
        double energy = 0;
        for (int64_t p = 0; p < sim_.n; ++p) {
            int64_t cx = static_cast<int64_t>(xy[2 * p] * inv_a);
            int64_t cy = static_cast<int64_t>(xy[2 * p + 1] * inv_a);
            // x < L can still round to cell M.
            if (cx >= m) cx = m - 1;
            if (cy >= m) cy = m - 1;
            const size_t c = static_cast<size_t>(cx * m + cy);
            const double vx = v[2 * p], vy = v[2 * p + 1];
            const double e = 0.5 * sim_.mass * (vx * vx + vy * vy);
            f[c] += 1;
            f[static_cast<size_t>(cells) + c] += vx;
            f[static_cast<size_t>(2 * cells) + c] += vy;
            f[static_cast<size_t>(3 * cells) + c] += e;
            energy += e;
        }
        const double mean_n = static_cast<double>(sim_.n) / static_cast<double>(cells);
        const double mean_e = energy / static_cast<double>(cells);
        for (int64_t c = 0; c < cells; ++c) {
            f[static_cast<size_t>(c)] -= mean_n;
            f[static_cast<size_t>(3 * cells + c)] -= mean_e;
        }
        const size_t nk = static_cast<size_t>(m * half_);
        for (int q = 0; q < kFields; ++q) {
            for (int64_t c = 0; c < cells; ++c) grid_[static_cast<size_t>(c)] = f[static_cast<size_t>(q * cells + c)];
            fftw_execute(r2c_.get());
            for (size_t k = 0; k < nk; ++k) {
                fields_[q * nk + k][0] = spec_[k][0];
                fields_[q * nk + k][1] = spec_[k][1];
            }
        }
    }

    void on_sample(double, const double* xy, const double* v) override {
        const int64_t m = m_, cells = m * m;
        const size_t nk = static_cast<size_t>(m * half_);
        transform_fields(xy, v);
        // Normalisation: c2r gives M^2 sum_c f(c) g(c + R); C has 1/N.
        const double norm = 1.0 / (static_cast<double>(cells) * static_cast<double>(sim_.n));
        std::fill(profile_.begin(), profile_.end(), 0.0);
        const size_t nr = r_.size();
        auto correlate = [&](int a, int b) {
            for (size_t k = 0; k < nk; ++k) {
                const double ar = fields_[a * nk + k][0], ai = fields_[a * nk + k][1];
                const double br = fields_[b * nk + k][0], bi = fields_[b * nk + k][1];
                prod_[k][0] = ar * br + ai * bi;  // conj(A) B
                prod_[k][1] = ar * bi - ai * br;
            }
            fftw_execute(c2r_.get());
        };
        auto add_scalar = [&](size_t which) {
            for (int64_t c = 0; c < cells; ++c) {
                const int64_t b = bin_of_[static_cast<size_t>(c)];
                if (b < 0) continue;
                profile_[which * nr + static_cast<size_t>(slot_[static_cast<size_t>(b)])] +=
                    out_[static_cast<size_t>(c)] * norm;
            }
        };
        correlate(0, 0);
        add_scalar(0);
        correlate(3, 3);
        add_scalar(3);
        correlate(1, 1);
        cxx_.assign(out_.data(), out_.data() + cells);
        correlate(2, 2);
        cyy_.assign(out_.data(), out_.data() + cells);
        correlate(1, 2);
        for (int64_t i = 0; i < m; ++i)
            for (int64_t j = 0; j < m; ++j) {
                const size_t c = static_cast<size_t>(i * m + j);
                const int64_t b = bin_of_[c];
                if (b < 0) continue;
                // C_yx(R) = C_xy(-R) for real fields.
                const size_t neg = static_cast<size_t>(((m - i) % m) * m + (m - j) % m);
                const double xx = cxx_[c] * norm, yy = cyy_[c] * norm;
                const double sym = (out_[c] + out_[neg]) * norm;
                const double rx2 = rx2_[c], ry2 = 1.0 - rx2_[c], rxy = rxy_[c];
                const size_t s = static_cast<size_t>(slot_[static_cast<size_t>(b)]);
                if (c == 0) {
                    profile_[nr + s] += 0.5 * (xx + yy);
                    profile_[2 * nr + s] += 0.5 * (xx + yy);
                } else {
                    profile_[nr + s] += rx2 * xx + ry2 * yy + rxy * sym;
                    profile_[2 * nr + s] += ry2 * xx + rx2 * yy - rxy * sym;
                }
            }
        for (int q = 0; q < kFields; ++q)
            for (size_t s = 0; s < nr; ++s) profile_[q * nr + s] *= inv_count_[s];
        acc_.add(profile_.data());
    }

    void reset() override { acc_.clear(); }

    void compute(ResultSet& out) const override {
        out.set("r", r_);
        out.scalar("cell_size", cell_sigma_);
        const size_t nr = r_.size();
        std::vector<double> mean, error;
        const bool have_errors = acc_.estimate(mean, error);
        if (!have_errors && !acc_.mean_all(mean)) {
            for (const char* f : kNames) {
                out.unavailable(f, GG_ERR_NOT_ENOUGH_DATA, "no samples yet");
                out.unavailable(std::string(f) + "_error", GG_ERR_NOT_ENOUGH_DATA, "no samples yet");
            }
            return;
        }
        for (int q = 0; q < kFields; ++q) {
            const auto from = static_cast<std::ptrdiff_t>(q * nr), to = static_cast<std::ptrdiff_t>((q + 1) * nr);
            out.set(kNames[q], std::vector<double>(mean.begin() + from, mean.begin() + to));
            if (have_errors)
                out.set(std::string(kNames[q]) + "_error",
                        std::vector<double>(error.begin() + from, error.begin() + to));
            else
                out.unavailable(std::string(kNames[q]) + "_error", GG_ERR_NOT_ENOUGH_DATA,
                                std::to_string(acc_.samples()) + " samples, fewer than blocks = " +
                                    std::to_string(def_.blocks));
        }
    }

private:
    int64_t m_, half_;
    analysis::FftwBuffer<double> grid_, out_;
    analysis::FftwBuffer<fftw_complex> spec_, prod_, fields_;
    analysis::FftwPlan r2c_, c2r_;
    analysis::BlockAccumulator acc_;
    std::vector<int64_t> bin_of_, slot_;
    std::vector<double> rx2_, rxy_, r_, inv_count_, profile_;
    std::vector<double> field_values_, cxx_, cyy_;  // per-sample scratch, kept to avoid reallocation
    double cell_sigma_ = 0;
};

void defaults(gg_measure_def& d) { d.bins = 0; }

Failure make(const gg_measure_def& d, const SimInfo& s, std::unique_ptr<Measurement>& out) {
    if (Failure f = first_failure({require_positive(d.cell_size, "cell_size"),
                                   require_range_count(d.bins, 0, 1000000, "bins")});
        f.failed())
        return f;
    const double cells = std::floor(s.box / (d.cell_size * s.sigma));
    if (cells > static_cast<double>(kMaxCells))
        return fail(GG_ERR_OUT_OF_RANGE, "cell_size = " + std::to_string(d.cell_size) + " sigma gives more than " +
                                             std::to_string(kMaxCells) + " cells per side",
                    "cell_size");
    const int64_t m = cells < 1 ? 1 : static_cast<int64_t>(cells);
    out = std::make_unique<Correlations>(d, s, m);
    return ok();
}

}  // namespace

const KindEntry kCorrelationsKind{GG_MEASURE_CORRELATIONS, "correlations", defaults, make};

}  // namespace gg::measure
