// SPDX-License-Identifier: GPL-3.0-or-later
#include "measure/place_spectrum.hpp"

#include <cmath>
#include <cstdint>

namespace gg::measure {

PlaceSpectrum place_spectrum(const gg_measure_def& def, const std::vector<double>& x, const std::vector<double>& y) {
    PlaceSpectrum p;
    const int64_t n = static_cast<int64_t>(x.size());
    if (n < def.segment_length) {
        p.why = std::to_string(n) + " places, fewer than segment_length = " + std::to_string(def.segment_length);
        return p;
    }
    analysis::SpectrumAverage avg;
    avg.add(analysis::welch(x.data(), n, def.segment_length, def.window, 1.0));
    avg.add(analysis::welch(y.data(), n, def.segment_length, def.window, 1.0));
    p.welch = avg.result();
    p.bins = analysis::log_bin(p.welch.frequency, p.welch.power, def.bins);
    // Each Welch ordinate is an average of `segments` (x and y together)
    // periodogram values, each exponentially distributed (relative
    // standard deviation 1), so a bin mean of `count` ordinates has the
    // relative error 1 / sqrt(count * segments) if they are independent.
    // Not the scatter within the bin: with two or three ordinates that
    // scatter is itself so noisy that a lucky bin would dominate the
    // weighted fit. Overlapping segments and the window's leakage
    // correlate neighbouring ordinates, which this ignores; the fit's
    // chi^2 sees it, and alpha_error is scaled up by it (below).
    p.bin_error.resize(p.bins.y.size());
    for (size_t i = 0; i < p.bins.y.size(); ++i)
        p.bin_error[i] =
            p.bins.y[i] / std::sqrt(static_cast<double>(p.bins.count[i]) * static_cast<double>(p.welch.segments));

    std::vector<double> f, pw, e;
    analysis::select_range(p.bins.x, p.bins.y, p.bin_error, def.fit_min, def.fit_max, f, pw, e);
    // fit_power_law gives {c, lambda} with P = c f^lambda: alpha = -lambda.
    p.alpha = analysis::fit_power_law(f, pw, e);
    if (p.alpha.ok) {
        // Birge ratio: the errors above are a lower bound (correlated
        // ordinates), so a chi^2 per degree of freedom above 1 widens the
        // error; one below 1 does not narrow it.
        const double scale = p.alpha.chi2_dof > 1 ? std::sqrt(p.alpha.chi2_dof) : 1.0;
        p.alpha.params = {-p.alpha.params[1]};
        p.alpha.errors = {p.alpha.errors[1] * scale};
    }
    p.ok = true;
    return p;
}

}  // namespace gg::measure
