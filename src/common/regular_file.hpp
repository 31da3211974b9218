// SPDX-License-Identifier: GPL-3.0-or-later
// Reading a whole input file without being fooled by it: only a regular
// file is read (never a device, which may not end, a pipe, which may
// block, or a folder), at most its size as it was when opened, and at most
// a bound. The library reads checkpoints with it; the program compiles the
// same source for every file it reads (scenes, sweeps, initial states, its
// own records).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gg {

// Reads `path` into `bytes`. Returns "" on success, else why not, naming
// the path: "cannot open P: ...", "P is not a regular file", "P is larger
// than N bytes", "reading P failed: ...". Only std::bad_alloc is thrown.
std::string read_regular_file(const std::string& path, std::uint64_t max_bytes, std::vector<unsigned char>& bytes);

}  // namespace gg
