// SPDX-License-Identifier: GPL-3.0-or-later
#include "common/regular_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace gg {

namespace {

std::string why() { return std::strerror(errno); }

// Closes on every way out, including std::bad_alloc.
struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

std::string read_regular_file(const std::string& path, std::uint64_t max_bytes, std::vector<unsigned char>& bytes) {
    // O_NONBLOCK: opening a pipe nobody writes to does not wait.
    const Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
    if (f.fd < 0) return "cannot open " + path + ": " + why();
    struct stat st;
    if (::fstat(f.fd, &st) != 0) return "cannot stat " + path + ": " + why();
    if (!S_ISREG(st.st_mode)) return path + " is not a regular file";
    const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
    if (size > max_bytes)
        return path + " is larger than " + std::to_string(max_bytes) + " bytes (" + std::to_string(size) + ")";
    bytes.resize(static_cast<size_t>(size));
    size_t got = 0;
    while (got < bytes.size()) {
        const ssize_t n = ::read(f.fd, bytes.data() + got, bytes.size() - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return "reading " + path + " failed: " + why();
        if (n == 0) break;  // shrank while being read: what is there is judged
        got += static_cast<size_t>(n);
    }
    bytes.resize(got);
    return "";
}

}  // namespace gg
