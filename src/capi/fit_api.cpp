// SPDX-License-Identifier: GPL-3.0-or-later
// gg_fit_collision_rate and gg_fit_power_law: fits over sets of runs.
#include <cmath>
#include <string>
#include <vector>

#include "analysis/fit.hpp"
#include "capi/error_state.hpp"
#include "capi/struct_sizes.hpp"
#include "granulargas/measure.h"

namespace {

using gg::fail;
using gg::Failure;
using gg::ok;

Failure read_points(const char* fn, const double* x, const double* y, const double* err, int64_t n,
                    int64_t min_n, const gg_fit* out, std::vector<double>& xs, std::vector<double>& ys,
                    std::vector<double>& es) {
    const std::string f = std::string(fn) + ": ";
    if (!x || !y || !out) return fail(GG_ERR_NULL_POINTER, f + "x, y and out must not be NULL");
    Failure fs = gg::check_size<gg_fit>(out->struct_size, f + "out->struct_size");
    if (fs.status != GG_OK) return fs;
    if (n < min_n)
        return fail(GG_ERR_NOT_ENOUGH_DATA, f + std::to_string(n) + " points; need at least " + std::to_string(min_n));
    for (int64_t i = 0; i < n; ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || (err && !std::isfinite(err[i])))
            return fail(GG_ERR_NOT_FINITE, f + "point " + std::to_string(i) + " is not finite");
        if (err && !(err[i] > 0))
            return fail(GG_ERR_OUT_OF_RANGE, f + "error " + std::to_string(i) + " must be > 0");
        xs.push_back(x[i]);
        ys.push_back(y[i]);
        if (err) es.push_back(err[i]);
    }
    return ok();
}

Failure report(const char* fn, const gg::analysis::FitResult& r, gg_fit* out) {
    if (!r.ok)
        return fail(r.degenerate ? GG_ERR_NOT_ENOUGH_DATA : GG_ERR_FIT_FAILED, std::string(fn) + ": " + r.why);
    gg_fit fit{};
    fit.n_params = static_cast<int32_t>(r.params.size());
    for (size_t k = 0; k < r.params.size(); ++k) {
        fit.params[k] = r.params[k];
        fit.errors[k] = r.errors[k];
    }
    fit.chi2_dof = r.chi2_dof;
    fit.dof = r.dof;
    gg::narrow(out, out->struct_size, fit);
    return ok();
}

}  // namespace

extern "C" {

GG_API gg_status gg_fit_init(gg_fit* fit, uint32_t struct_size) {
    return gg::guard(nullptr, [&]() -> Failure {
        if (!fit) return fail(GG_ERR_NULL_POINTER, "gg_fit_init: fit is NULL");
        Failure f = gg::check_size<gg_fit>(struct_size, "gg_fit_init: struct_size");
        if (f.status != GG_OK) return f;
        gg::narrow(fit, struct_size, gg_fit{});
        return ok();
    });
}

GG_API gg_status gg_fit_collision_rate(const double* eps, const double* gamma, const double* gamma_err,
                                       int64_t n, gg_fit* out) {
    return gg::guard(nullptr, [&]() -> Failure {
        const char* fn = "gg_fit_collision_rate";
        std::vector<double> x, y, e;
        Failure f = read_points(fn, eps, gamma, gamma_err, n, 4, out, x, y, e);
        if (f.status != GG_OK) return f;
        for (size_t i = 0; i < x.size(); ++i)
            if (!(x[i] >= 0 && x[i] < 1))
                return fail(GG_ERR_OUT_OF_RANGE, std::string(fn) + ": eps[" + std::to_string(i) +
                                                     "] = " + std::to_string(x[i]) + " is outside [0, 1)");
        // Start: for c = 1/2 the model is linear in gamma0, gamma1.
        std::vector<double> u(x.size());
        for (size_t i = 0; i < x.size(); ++i) u[i] = 1.0 / std::sqrt(1.0 - x[i]);
        const gg::analysis::FitResult line = gg::analysis::fit_line(u, y, e);
        const double g0 = line.ok ? line.params[0] : y.front();
        const double g1 = line.ok ? line.params[1] : 0.0;
        const gg::analysis::Model model = [](double eps_, const double* p) {
            return p[0] + p[1] / std::pow(1.0 - eps_, p[2]);
        };
        return report(fn, gg::analysis::fit_nonlinear(model, x, y, e, {g0, g1, 0.5}), out);
    });
}

GG_API gg_status gg_fit_power_law(const double* x, const double* y, const double* y_err, int64_t n,
                                  gg_fit* out) {
    return gg::guard(nullptr, [&]() -> Failure {
        const char* fn = "gg_fit_power_law";
        std::vector<double> xs, ys, es;
        Failure f = read_points(fn, x, y, y_err, n, 3, out, xs, ys, es);
        if (f.status != GG_OK) return f;
        for (size_t i = 0; i < xs.size(); ++i)
            if (!(xs[i] > 0 && ys[i] > 0))
                return fail(GG_ERR_OUT_OF_RANGE, std::string(fn) + ": point " + std::to_string(i) +
                                                     " is not in the positive quadrant");
        return report(fn, gg::analysis::fit_power_law(xs, ys, es), out);
    });
}

}  // extern "C"
