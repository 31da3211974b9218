// SPDX-License-Identifier: GPL-3.0-or-later
// The spectrum of collision places against collision number (Figs. 3(b)
// and 4) and its exponent alpha, shared by the whole-record kind
// (dissipation_places.cpp) and the windowed one (place_windows.cpp), so
// that a window's alpha is what GG_MEASURE_DISSIPATION_PLACES gives for the
// same places.
#pragma once

#include <string>
#include <vector>

#include "analysis/fit.hpp"
#include "analysis/spectrum.hpp"
#include "granulargas/measure.h"

namespace gg::measure {

struct PlaceSpectrum {
    bool ok = false;
    std::string why;                           // !ok: fewer places than def.segment_length
    analysis::Spectrum welch;                  // x and y averaged
    analysis::LogBins bins;                    // log-binned, def.bins per decade
    std::vector<double> bin_error;             // relative error of each bin mean (below)
    analysis::FitResult alpha;                 // params {alpha}, errors {alpha_error}
};

// Welch spectra of x and y (def.segment_length, def.window), log-binned
// and fitted with P ~ f^-alpha on [def.fit_min, def.fit_max].
PlaceSpectrum place_spectrum(const gg_measure_def& def, const std::vector<double>& x, const std::vector<double>& y);

}  // namespace gg::measure
