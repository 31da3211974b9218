// SPDX-License-Identifier: GPL-3.0-or-later
// Building a simulation from a widened configuration and, for a mixture,
// a widened gg_mixture (capi/sim_create.cpp).
#pragma once

#include <memory>

#include "capi/sim_handle.hpp"

namespace gg {

Failure build_sim(const gg_config& c, const gg_mixture* mixture, std::unique_ptr<gg_sim>& out);

}  // namespace gg
