// SPDX-License-Identifier: GPL-3.0-or-later
#include "scene/values.hpp"

#include <algorithm>
#include <cmath>

namespace ggp {

namespace {
thread_local const SourceMap* g_sources = nullptr;
}  // namespace

SourcesInUse::SourcesInUse(const SourceMap* sources) : saved_(g_sources) { g_sources = sources; }
SourcesInUse::~SourcesInUse() { g_sources = saved_; }

void fail_at(const toml::source_region& r, const std::string& key, const std::string& what) {
    if (!r.begin && g_sources) {
        // A value copied into this table: its position from the map, or that
        // of the nearest enclosing entry.
        std::string k = key;
        for (;;) {
            auto it = g_sources->find(k);
            if (it != g_sources->end()) throw SceneError(where(it->second) + key + ": " + what);
            const size_t cut = k.find_last_of(".[");
            if (cut == std::string::npos || cut == 0) break;
            k = k.substr(0, cut);
        }
    }
    throw SceneError(where(r) + key + ": " + what);
}

// ---- typed readers: each names the key and the node's position --------------

double read_real(const toml::node& n, const std::string& key) {
    if (auto v = n.as_floating_point()) return v->get();
    if (auto v = n.as_integer()) return static_cast<double>(v->get());
    fail_at(n.source(), key, std::string("expected a number, found ") + std::string(toml::impl::node_type_friendly_names[static_cast<int>(n.type())]));
}

int64_t read_integer(const toml::node& n, const std::string& key) {
    if (auto v = n.as_integer()) return v->get();
    if (auto v = n.as_floating_point()) {
        const double x = v->get();
        if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 9.0e15) return static_cast<int64_t>(x);
        fail_at(n.source(), key, "expected an integer, found " + num(x));
    }
    fail_at(n.source(), key, std::string("expected an integer, found ") + std::string(toml::impl::node_type_friendly_names[static_cast<int>(n.type())]));
}

bool read_bool(const toml::node& n, const std::string& key) {
    if (auto v = n.as_boolean()) return v->get();
    fail_at(n.source(), key, std::string("expected true or false, found ") + std::string(toml::impl::node_type_friendly_names[static_cast<int>(n.type())]));
}

std::string read_string(const toml::node& n, const std::string& key) {
    if (auto v = n.as_string()) return v->get();
    fail_at(n.source(), key, std::string("expected a string, found ") + std::string(toml::impl::node_type_friendly_names[static_cast<int>(n.type())]));
}

std::string join(const std::vector<std::string>& v, const char* sep) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
    return s;
}

std::string read_choice(const toml::node& n, const std::string& key, const std::vector<std::string>& choices) {
    const std::string s = read_string(n, key);
    if (std::find(choices.begin(), choices.end(), s) == choices.end())
        fail_at(n.source(), key, "\"" + s + "\" is not one of " + join(choices));
    return s;
}

// Range checks with the interval printed as in the documentation.
double real_in(const toml::node& n, const std::string& key, double lo, double hi, bool lo_open, bool hi_open,
               bool allow_nan) {
    const double x = read_real(n, key);
    if (std::isnan(x)) {
        if (allow_nan) return x;
        fail_at(n.source(), key, "nan is not allowed here");
    }
    const bool ok = (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    if (!ok)
        fail_at(n.source(), key,
                num(x) + " is outside " + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]"));
    return x;
}

int64_t integer_in(const toml::node& n, const std::string& key, int64_t lo, int64_t hi) {
    const int64_t x = read_integer(n, key);
    if (x < lo || x > hi)
        fail_at(n.source(), key, std::to_string(x) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
}

During read_during(const toml::node& n, const std::string& key) {
    const std::string s = read_choice(n, key, {"burn_in", "run", "all"});
    return s == "burn_in" ? During::burn_in : s == "all" ? During::all : During::run;
}

nlohmann::ordered_json nan_null(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr); }

}  // namespace ggp
