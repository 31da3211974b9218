// SPDX-License-Identifier: GPL-3.0-or-later
// The configuration's checks of one field at a time (config.cpp,
// boundary_checks.cpp).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "common/failure.hpp"
#include "common/number_text.hpp"
#include "granulargas/granulargas.h"

namespace gg {

// The checks of one field, each naming it in the message (after `prefix`,
// "config." or "model->") and as the failure's field; each returns true and
// sets f when the value fails.
struct FieldCheck {
    const char* prefix;
    Failure& f;

    bool not_finite(const char* name, double x) const {
        if (std::isfinite(x)) return false;
        f = fail(GG_ERR_NOT_FINITE, std::string(prefix) + name + " is " + number_text(x) + "; it must be a finite number",
                 name);
        return true;
    }
    bool out_of_range(const char* name, double x, bool ok, const std::string& range) const {
        if (ok) return false;
        f = fail(GG_ERR_OUT_OF_RANGE, std::string(prefix) + name + " = " + number_text(x) + " is outside " + range,
                 name);
        return true;
    }
    bool bad_enum(const char* name, int32_t x, int32_t count) const {
        if (x >= 0 && x < count) return false;
        f = fail(GG_ERR_OUT_OF_RANGE,
                 std::string(prefix) + name + " = " + std::to_string(x) + " is not one of the " + std::to_string(count) +
                     " defined values",
                 name);
        return true;
    }
};

}  // namespace gg
