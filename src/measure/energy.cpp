// SPDX-License-Identifier: GPL-3.0-or-later
// Fig. 1: the energy per particle as a time series, and its relaxation fit
// E(t) = E_inf + A exp(-(t - t_first) / tau), reported only where the
// energy relaxes (reject_unresolved()). At most `capacity` points are
// kept: beyond, neighbours are averaged in pairs (analysis/merging_store.hpp).
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "analysis/merging_store.hpp"
#include "measure/kinds.hpp"

namespace gg::measure {
namespace {

class Energy final : public Measurement {
public:
    Energy(const gg_measure_def& def, const SimInfo& sim) : Measurement(def, sim), series_(def.capacity, {0.0, 0.0}) {}

    Streams streams() const override { return Streams{false, false, true}; }
    std::vector<std::string> names() const override {
        return {"time", "energy", "mean", "mean_error", "E_inf", "E_inf_error", "A", "A_error",
                "tau", "tau_error", "fit_residual_rms"};
    }

    void on_sample(double time, const double*, const double* v) override {
        double sum = 0;
        for (int64_t k = 0; k < 2 * sim_.n; ++k) sum += v[k] * v[k];
        series_.add({time, 0.5 * sim_.mass * sum / static_cast<double>(sim_.n)});
    }

    void reset() override { series_.clear(); }

    void compute(ResultSet& out) const override {
        std::vector<double> times, energies;
        unpack(series_, times, energies);
        out.set("time", times);
        out.set("energy", energies);
        std::vector<double> steady;
        for (size_t i = 0; i < times.size(); ++i)
            if (std::isnan(def_.fit_min) || times[i] >= def_.fit_min) steady.push_back(energies[i]);
        report_estimate(out, "mean", analysis::block_mean(steady, def_.blocks),
                        std::to_string(steady.size()) + " samples at t >= fit_min, fewer than blocks = " +
                            std::to_string(def_.blocks));
        fit(out, times, energies);
    }

private:
    void fit(ResultSet& out, const std::vector<double>& times, const std::vector<double>& energies) const {
        std::vector<double> t, e, none;
        analysis::select_range(times, energies, none, def_.fit_min, def_.fit_max, t, e, none);
        analysis::FitResult r;
        if (t.size() > 3) {
            const double t0 = t.front();
            for (double& x : t) x -= t0;
            // Start: E_inf from the last quarter, A from the first point,
            // tau from where the excess has dropped to 1/e.
            const size_t q = t.size() - t.size() / 4;
            double tail = 0;
            for (size_t i = q; i < t.size(); ++i) tail += e[i];
            tail /= static_cast<double>(t.size() - q);
            const double a0 = e.front() - tail;
            double tau0 = t.back() / 4;
            for (size_t i = 0; i < t.size(); ++i)
                if (std::fabs(e[i] - tail) < std::fabs(a0) / M_E) {
                    tau0 = std::max(t[i], t[1]);
                    break;
                }
            const analysis::Model model = [](double x, const double* p) {
                return p[0] + p[1] * std::exp(-x / p[2]);
            };
            r = analysis::fit_nonlinear(model, t, e, {}, {tail, a0, tau0});
            reject_unresolved(r);
        } else {
            r.why = std::to_string(t.size()) + " samples in the fit range; need at least 4";
            r.degenerate = true;
        }
        report_fit(out, r, {"E_inf", "A", "tau"});
        if (r.ok)
            out.scalar("fit_residual_rms", std::sqrt(r.chi2_dof));
        else
            out.unavailable("fit_residual_rms", r.degenerate ? GG_ERR_NOT_ENOUGH_DATA : GG_ERR_FIT_FAILED, r.why);
    }

    // A fit describes its data only when the data relax: the amplitude A
    // and the time constant tau are both at least kResolved standard errors
    // from zero. A window where the energy is flat (a steady state) gives a
    // tau that is as large as its error and an E_inf far from the data
    // (tau = 59850 +- 59851 on 100 time units of the Fig. 1 steady state);
    // such a fit is reported as failed, with its numbers in the reason.
    static void reject_unresolved(analysis::FitResult& r) {
        if (!r.ok) return;
        const double a = r.params[1], sa = r.errors[1], tau = r.params[2], st = r.errors[2];
        if (std::fabs(a) >= kResolved * sa && tau >= kResolved * st) return;
        char why[256];
        std::snprintf(why, sizeof why,
                      "the fit does not describe the data: A = %.3g +- %.2g, tau = %.3g +- %.2g; a relaxation "
                      "needs both at least %g standard errors from 0 (the energy does not relax in this range)",
                      a, sa, tau, st, kResolved);
        r.ok = false;
        r.why = why;
    }
    static constexpr double kResolved = 2.0;

    SeriesStore series_;  // (time, energy per disk)
};

void defaults(gg_measure_def&) {}

Failure make(const gg_measure_def& d, const SimInfo& s, std::unique_ptr<Measurement>& out) {
    if (Failure f = require_fit_range(d.fit_min, d.fit_max, "fit_min", "fit_max"); f.failed()) return f;
    if (Failure f = require_series_capacity(d); f.failed()) return f;
    out = std::make_unique<Energy>(d, s);
    return ok();
}

}  // namespace

const KindEntry kEnergyKind{GG_MEASURE_ENERGY, "energy", defaults, make};

}  // namespace gg::measure
