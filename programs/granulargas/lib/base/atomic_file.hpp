// SPDX-License-Identifier: GPL-3.0-or-later
// The program's own files: written whole or not at all (a temporary file of
// this process, fsynced and renamed over the old one), read only when they
// are regular files, and doubles as the shortest text that reads back.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ggp {

// Shortest decimal text that reads back to the same double; "nan", "inf".
std::string shortest(double x);
// Writes to a temporary file next to path, fsyncs and renames it over path
// (replacing a link there, never writing through it); on failure the
// temporary file is removed and path is left as it was. Throws
// std::runtime_error.
void write_file_atomic(const std::string& path, const std::string& text);
void write_json_atomic(const std::string& path, const nlohmann::ordered_json& j);
// Files of the program's own folders, read only when they are regular
// files (a pipe or device planted there is refused, not waited on).
// False when the file is missing, not a regular file, or does not parse.
bool read_json(const std::string& path, nlohmann::ordered_json& out);
// False when missing or not a regular file.
bool read_text(const std::string& path, std::string& out);
// Throws std::runtime_error with the reason.
std::vector<unsigned char> read_file(const std::string& path);

// NaN and infinities are null in JSON; read back as NaN.
nlohmann::ordered_json number(double x);
double number_from(const nlohmann::ordered_json& j);

}  // namespace ggp
