// SPDX-License-Identifier: GPL-3.0-or-later
#include "base/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <unistd.h>

#include "common/regular_file.hpp"

namespace ggp {

std::string shortest(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

void write_file_atomic(const std::string& path, const std::string& text) {
    // A name of this process's own, created exclusively (never through a
    // link left there), removed again whatever fails: the file at `path`
    // is the old one or the new one, whole.
    static std::atomic<unsigned> serial{0};
    const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(serial++);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(tmp + ": " + std::strerror(errno));
    auto fail = [&](const std::string& what) {
        const std::string why = std::strerror(errno);
        ::close(fd);
        ::unlink(tmp.c_str());
        throw std::runtime_error(what + ": " + why);
    };
    size_t done = 0;
    while (done < text.size()) {
        const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) fail(path);
        done += static_cast<size_t>(w);
    }
    if (::fsync(fd) != 0) fail(path);
    if (::close(fd) != 0) {
        const std::string why = std::strerror(errno);
        ::unlink(tmp.c_str());
        throw std::runtime_error(path + ": " + why);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        ::unlink(tmp.c_str());
        throw std::runtime_error(path + ": " + why);
    }
}

void write_json_atomic(const std::string& path, const nlohmann::ordered_json& j) { write_file_atomic(path, j.dump(1) + "\n"); }

bool read_json(const std::string& path, nlohmann::ordered_json& out) {
    std::string text;
    if (!read_text(path, text)) return false;
    out = nlohmann::ordered_json::parse(text, nullptr, false);
    return !out.is_discarded();
}

bool read_text(const std::string& path, std::string& out) {
    std::vector<unsigned char> bytes;
    if (!gg::read_regular_file(path, UINT64_MAX, bytes).empty()) return false;
    out.assign(bytes.begin(), bytes.end());
    return true;
}

std::vector<unsigned char> read_file(const std::string& path) {
    std::vector<unsigned char> bytes;
    const std::string problem = gg::read_regular_file(path, UINT64_MAX, bytes);
    if (!problem.empty()) throw std::runtime_error(problem);
    return bytes;
}

nlohmann::ordered_json number(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr); }
double number_from(const nlohmann::ordered_json& j) { return j.is_null() ? NAN : j.get<double>(); }

}  // namespace ggp
