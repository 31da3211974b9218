// SPDX-License-Identifier: GPL-3.0-or-later
// A double as messages print it: 17 significant digits, so that the value
// named is the value that was refused.
#pragma once

#include <sstream>
#include <string>

namespace gg {

inline std::string number_text(double x) {
    std::ostringstream s;
    s.precision(17);
    s << x;
    return s.str();
}

}  // namespace gg
