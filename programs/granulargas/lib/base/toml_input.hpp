// SPDX-License-Identifier: GPL-3.0-or-later
// Reading TOML the program is given (scene and sweep files, --set values)
// without being crashed or stalled by it: a regular file only (never a
// device, pipe or folder), at most kMaxTomlBytes, and nesting at most
// kMaxTomlDepth levels deep, checked by a scan of the text before toml++
// parses it (toml++ recurses once per level of dotted keys and table
// headers, and a document 50,000 levels deep overflows the stack). The scan
// also refuses non-ASCII characters outside strings and comments, which
// TOML allows nowhere else and on some of which toml++ 3.3's whitespace
// test reaches __builtin_unreachable() (undefined behaviour), and for the
// same reason a non-ASCII character after a backslash in a basic string.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include <toml++/toml.h>

namespace ggp {

// A bad scene or sweep: the message starts with "FILE:LINE:COLUMN: KEY: ".
struct SceneError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// "file:line:col: " of a node, or "" if it has no source.
std::string where(const toml::source_region& r);

// Largest scene or sweep file read.
constexpr std::uint64_t kMaxTomlBytes = std::uint64_t{64} << 20;
// Deepest nesting accepted: table header components, dotted-key
// components, arrays and inline tables, counted together along a path.
// The program's own scenes need at most 5.
constexpr int kMaxTomlDepth = 64;

// Where a document first nests deeper than `limit` (the key or bracket
// that does) or has a non-ASCII character outside a string or comment (or
// after a backslash and blanks in a basic string):
// 1-based line and column and why, or line 0 when neither. A scan of the
// text that does not parse it: malformed TOML is left to the parser, but no
// TOML, well-formed or not, gets past.
struct ScanProblem {
    std::size_t line = 0, column = 0;
    std::string why;
};
ScanProblem scan_toml(std::string_view text, int limit);

// Reads and parses a file; throws SceneError "PATH: why" or
// "PATH:LINE:COLUMN: why" (what = "a scene", "a sweep" in the messages).
toml::table parse_toml_file(const std::string& path);
// Parses text that came from `source` ("--set", a file name), with the
// same bound on nesting; throws SceneError "SOURCE:LINE:COLUMN: why".
toml::table parse_toml_text(std::string_view text, const std::string& source);

// One --set argument, KEY=VALUE in TOML syntax: one key and one value on one
// line (a line break would let it set other keys and whole tables).
// Throws SceneError.
toml::table parse_set(const std::string& arg);

}  // namespace ggp
