// SPDX-License-Identifier: GPL-3.0-or-later
// The configuration's boundaries: walls and gravity, the vibrating wall and
// Lees-Edwards shear (a part of translate_config's checks).
#pragma once

#include "common/failure.hpp"
#include "config/config.hpp"
#include "granulargas/granulargas.h"

namespace gg {

// Checks the boundary fields of `c` against the disks (shape, sigma) and
// the system's time scale tau (config.cpp's time_scale); a failure names
// its field.
Failure check_boundary(const gg_config& c, const MixtureShape& shape, double sigma, double tau);

}  // namespace gg
