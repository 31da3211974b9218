// SPDX-License-Identifier: GPL-3.0-or-later
// Typed readers of scene values: each checks the TOML node's type and range
// and, when it refuses, throws a SceneError that names the key and the
// node's position (or, for a value copied into a table built from pieces,
// the position the SourceMap of the current parse recorded).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "base/atomic_file.hpp"
#include "scene/scene.hpp"

namespace ggp {

// The shortest text that reads back to the same double.
inline std::string num(double x) { return shortest(x); }
std::string join(const std::vector<std::string>& v, const char* sep = ", ");

// Throws SceneError "WHERE KEY: what".
[[noreturn]] void fail_at(const toml::source_region& r, const std::string& key, const std::string& what);

// While one exists, fail_at() finds the positions of values without one
// in `sources` (the parse of a sweep's expanded point).
class SourcesInUse {
public:
    explicit SourcesInUse(const SourceMap* sources);
    ~SourcesInUse();
    SourcesInUse(const SourcesInUse&) = delete;
    SourcesInUse& operator=(const SourcesInUse&) = delete;

private:
    const SourceMap* saved_;
};

double read_real(const toml::node& n, const std::string& key);
int64_t read_integer(const toml::node& n, const std::string& key);
bool read_bool(const toml::node& n, const std::string& key);
std::string read_string(const toml::node& n, const std::string& key);
std::string read_choice(const toml::node& n, const std::string& key, const std::vector<std::string>& choices);
// x in the interval, printed as in the documentation when it is not.
double real_in(const toml::node& n, const std::string& key, double lo, double hi, bool lo_open, bool hi_open,
               bool allow_nan = false);
int64_t integer_in(const toml::node& n, const std::string& key, int64_t lo, int64_t hi);
During read_during(const toml::node& n, const std::string& key);

// NaN and infinities as JSON null.
nlohmann::ordered_json nan_null(double x);

}  // namespace ggp
