// SPDX-License-Identifier: GPL-3.0-or-later
// The CSV tables of each measurement kind: their columns and units, and the
// units of the kind's scalar results.
#pragma once

#include <string>
#include <vector>

#include "replica/results.hpp"

namespace ggp {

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
    // "snapshots" / "tracers" = per-disk or per-tracer blocks; "species_series"
    // (time, then n_s x S), "species_values" (S), "species_pairs" (S x S),
    // "species_edges" (edges, then S x bins): a row per species (and sample,
    // pair or bin).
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
