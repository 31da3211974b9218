// SPDX-License-Identifier: GPL-3.0-or-later
// Files of a run: JSON records (read and written with nlohmann-json), the
// CSV tables of each measurement (their columns and units), atomic writes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner.hpp"

namespace ggp {

// ---- plain I/O ---------------------------------------------------------------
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

nlohmann::ordered_json measure_to_json(const MeasureResult& m, bool arrays = true);
MeasureResult measure_from_json(const nlohmann::ordered_json& j);
nlohmann::ordered_json counters_to_json(const Counters& c);
Counters counters_from_json(const nlohmann::ordered_json& j);
nlohmann::ordered_json config_to_json(const gg_config& c);

// ---- the tables of a measurement kind ------------------------------------------
struct Column {
    std::string result;  // library result name
    std::string header;  // CSV column name
    std::string unit;
};
struct Table {
    std::string suffix;  // "" = the measurement's main table, else "<name>_<suffix>.csv"
    std::vector<Column> columns;
    // How rows are formed: "rows" = column k of row i is result[k][i];
    // "edges" = first result is bin edges (n + 1) written as low, high;
    // "snapshots" / "tracers" = per-disk or per-tracer blocks.
    std::string shape = "rows";
};
const std::vector<Table>& tables_of(const std::string& kind);
// Unit of a scalar result ("" if unknown).
std::string scalar_unit(const std::string& kind, const std::string& result);
bool is_scalar_name(const std::string& kind, const std::string& result);
// Results of two values (a fit range), reported as _min and _max.
bool is_range_name(const std::string& kind, const std::string& result);

// Writes every table of one measurement over all replicas (the first
// column is the replica); returns the files written (names only).
std::vector<std::string> write_measure_tables(const std::string& dir, const std::string& name,
                                              const std::string& kind,
                                              const std::vector<const MeasureResult*>& replicas);

}  // namespace ggp
