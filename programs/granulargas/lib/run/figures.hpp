// SPDX-License-Identifier: GPL-3.0-or-later
// The figures of a run or sweep folder: PNGs drawn by the program's Python
// package (granulargas_analysis.plot, matplotlib), never required.
#pragma once

#include <string>
#include <vector>

namespace ggp {

// Draws the figures of a run ("run") or sweep ("sweep") folder; returns the
// PNG files written, or an empty list and the reason in `note`.
std::vector<std::string> draw_figures(const std::string& dir, const std::string& what, std::string& note);

}  // namespace ggp
