// SPDX-License-Identifier: GPL-3.0-or-later
#include "base/state_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "common/regular_file.hpp"

namespace ggp {

namespace {

struct Bad : std::runtime_error {
    Bad(const std::string& path, const std::string& what) : std::runtime_error(path + ": " + what + " (initial.file)") {}
};

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> cells(std::string_view line) {
    std::vector<std::string_view> out;
    for (;;) {
        const size_t comma = line.find(',');
        out.push_back(trim(line.substr(0, comma)));
        if (comma == std::string_view::npos) return out;
        line.remove_prefix(comma + 1);
    }
}

// A cell that is a finite number and nothing else ("0.05junk" is not).
bool number(std::string_view cell, double& x) {
    const std::string s(cell);
    char* end = nullptr;
    x = std::strtod(s.c_str(), &end);
    return !s.empty() && end == s.c_str() + s.size() && std::isfinite(x);
}

}  // namespace

std::uint64_t max_state_file_bytes(std::int64_t n) { return static_cast<std::uint64_t>(n) * 1024 + 65536; }

void read_state_file(const std::string& path, std::int64_t n, bool want_v, std::vector<double>& xy,
                     std::vector<double>& v, std::vector<double>& w) {
    std::vector<unsigned char> bytes;
    const std::string problem = gg::read_regular_file(path, max_state_file_bytes(n), bytes);
    if (!problem.empty()) throw Bad(path, problem);
    std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    auto next_line = [&](std::string_view& line) {
        if (text.empty()) return false;
        const size_t nl = text.find('\n');
        line = text.substr(0, nl);
        text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
        return true;
    };
    std::string_view line;
    if (!next_line(line)) throw Bad(path, "empty");
    std::vector<std::string> names;
    for (std::string_view c : cells(line)) {
        const size_t unit = c.find('[');
        names.emplace_back(trim(c.substr(0, unit)));
        if (std::count(names.begin(), names.end(), names.back()) > 1)
            throw Bad(path, "column \"" + names.back() + "\" appears twice in the header");
    }
    auto col = [&](const char* name) -> size_t {
        auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) throw Bad(path, std::string("no column \"") + name + "\" in the header");
        return static_cast<size_t>(it - names.begin());
    };
    const size_t cx = col("x"), cy = col("y");
    const size_t cvx = want_v ? col("vx") : 0, cvy = want_v ? col("vy") : 0;
    const bool want_w = want_v && std::find(names.begin(), names.end(), "w") != names.end();
    const size_t cw = want_w ? col("w") : 0;
    xy.clear();
    v.clear();
    w.clear();
    std::int64_t row = 0;
    while (next_line(line)) {
        if (trim(line).empty()) continue;
        if (++row > n) throw Bad(path, "more than system.n_particles = " + std::to_string(n) + " rows");
        const std::vector<std::string_view> c = cells(line);
        if (c.size() != names.size())
            throw Bad(path, "row " + std::to_string(row) + " has " + std::to_string(c.size()) + " cells, the header " +
                                std::to_string(names.size()));
        auto get = [&](size_t i) {
            double x = 0;
            if (!number(c[i], x))
                throw Bad(path, "row " + std::to_string(row) + ", column \"" + names[i] + "\": \"" + std::string(c[i]) +
                                    "\" is not a finite number");
            return x;
        };
        xy.push_back(get(cx));
        xy.push_back(get(cy));
        if (want_v) {
            v.push_back(get(cvx));
            v.push_back(get(cvy));
        }
        if (want_w) w.push_back(get(cw));
    }
    if (row != n)
        throw Bad(path, std::to_string(row) + " disks, but system.n_particles = " + std::to_string(n));
}

}  // namespace ggp
