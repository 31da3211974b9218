// SPDX-License-Identifier: GPL-3.0-or-later
// A caller's gg_mixture: defaults, validation, and the species table of the
// engine's parameters (species/species.hpp).
#pragma once

#include "common/failure.hpp"
#include "config/config.hpp"
#include "granulargas/granulargas.h"

namespace gg {

void fill_default_mixture(gg_mixture& m);

// Checks every field of `m` (this library's layout) against the
// configuration `c` and fills `shape` (config/config.hpp) for
// translate_config. A failure names its gg_mixture member.
Failure check_mixture(const gg_config& c, const gg_mixture& m, MixtureShape& shape);

// After translate_config(c, p, init, &shape) succeeded: the species table
// in absolute units, p.diameter the largest diameter, p.mass the unit.
void apply_mixture(const gg_config& c, const gg_mixture& m, EngineParams& p);

}  // namespace gg
