// SPDX-License-Identifier: GPL-3.0-or-later
// initial.file: disk positions (and velocities, and spins) as CSV, read
// strictly: a header naming the columns x, y (vx, vy; w optional) once each
// (a " [unit]" suffix is allowed), then one row per disk with as many cells
// as the header, each cell a finite number and nothing else.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ggp {

// Largest initial.file read: 1 KiB per disk and 64 KiB.
std::uint64_t max_state_file_bytes(std::int64_t n);

// Fills xy (and v when want_v) with 2 n values, and w with n spins when
// want_v and the header has a column w (else w is empty); throws
// std::runtime_error naming the file, the row and what is wrong.
void read_state_file(const std::string& path, std::int64_t n, bool want_v, std::vector<double>& xy,
                     std::vector<double>& v, std::vector<double>& w);

}  // namespace ggp
