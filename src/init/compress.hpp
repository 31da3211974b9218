// SPDX-License-Identifier: GPL-3.0-or-later
// Initial positions for dense gases where random addition finds no room
// (GG_INIT_COMPRESSED), of one diameter or several.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/vec.hpp"
#include "init/initial_state.hpp"
#include "rng/xoshiro256pp.hpp"

namespace gg {

// Compression (docs/mixtures.md, "Initial positions"): uniformly random
// positions at the final area fraction, then the overlaps removed by
// minimising the soft-disk energy sum over overlapping pairs of
// (1 - r / s_ij)^2 / 2, s_ij the pair's contact distance inflated by
// kCompressMargin, with FIRE (Bitzek, Koskinen, Gaehler, Moseler and Gumbsch,
// PRL 97, 170201, 2006), until no pair of inflated disks overlaps: every
// pair is then at least kCompressMargin of its contact distance apart. False
// (and why) if that does not happen within kCompressSteps steps (at area
// fractions near jamming, about 0.84 for a bidisperse 1:1.4 mixture).
inline constexpr double kCompressMargin = 1e-4;
inline constexpr int64_t kCompressSteps = 200000;
bool place_compressed(double L, const std::vector<double>& d, Xoshiro256pp& rng, std::vector<Vec>& out,
                      std::string& why);

}  // namespace gg
