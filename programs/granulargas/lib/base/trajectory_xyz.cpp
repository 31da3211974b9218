// SPDX-License-Identifier: GPL-3.0-or-later
// Extended XYZ. Each frame: the number of disks, then a comment line of
// key=value pairs (the extended XYZ convention: Lattice, Properties, pbc,
// Time), then one line per disk: species, position, velocity, radius (and,
// for a mixture, mass). Disks are 3D points with z = 0 in a box of height 1
// whose third direction is not periodic, which is how OVITO shows a 2D
// system.
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "base/atomic_file.hpp"  // shortest
#include "base/trajectory.hpp"

namespace ggp {
namespace {

// A species name as one whitespace-free token of the species column.
std::string token(const std::string& name) {
    std::string t = name.empty() ? "_" : name;
    for (char& ch : t)
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || std::strchr("_.+-", ch))) ch = '_';
    return t;
}

class XyzWriter final : public TrajectoryWriter {
public:
    XyzWriter(const std::string& path, const gg_config& c, const DiskKinds& kinds, bool velocities, int64_t keep)
        : path_(path), n_(c.n_particles), velocities_(velocities), species_(kinds.species) {
        // Never through a link (O_NOFOLLOW): one left in the folder is refused.
        const int flags = O_WRONLY | O_CLOEXEC | O_NOFOLLOW | (keep >= 0 ? O_APPEND : O_CREAT | O_TRUNC);
        const int fd = ::open(path.c_str(), flags, 0644);
        if (fd < 0) throw std::runtime_error(path + ": " + std::strerror(errno));
        if (keep >= 0 && ::ftruncate(fd, static_cast<off_t>(keep)) != 0) {
            const std::string why = std::strerror(errno);
            ::close(fd);
            throw std::runtime_error(path + ": cannot cut back to the checkpoint: " + why);
        }
        f_ = ::fdopen(fd, keep >= 0 ? "ab" : "wb");
        if (!f_) {
            const std::string why = std::strerror(errno);
            ::close(fd);
            throw std::runtime_error(path + ": " + why);
        }
        // A stream opened for appending is positioned at the end only by its
        // first write: until then ftell() says 0, and a checkpoint taken
        // before the next frame (a resume that re-ran to a checkpoint whose
        // frames are all in the file) would record 0 bytes to keep.
        if (keep >= 0 && std::fseek(f_, 0, SEEK_END) != 0) {
            const std::string why = std::strerror(errno);
            std::fclose(f_);
            throw std::runtime_error(path + ": " + why);
        }
        const std::string L = shortest(c.box_length);
        header_ = "Lattice=\"" + L + " 0 0 0 " + L + " 0 0 0 1\" Properties=species:S:1:pos:R:3" +
                  std::string(velocities ? ":velo:R:3" : "") + ":radius:R:1" +
                  std::string(kinds.mixture() ? ":mass:R:1" : "") + " pbc=\"T T F\"";
        for (size_t s = 0; s < kinds.names.size(); ++s) {
            head_.push_back(kinds.mixture() ? token(kinds.names[s]) + " " : "A ");
            tail_.push_back(" " + shortest(kinds.radius[s]) + (kinds.mixture() ? " " + shortest(kinds.mass[s]) : "") +
                            "\n");
        }
    }
    ~XyzWriter() override {
        if (f_) std::fclose(f_);
    }

    void frame(int64_t index, double time, int64_t collisions, const double* xy, const double* v) override {
        std::string s;
        s.reserve(static_cast<size_t>(n_) * 80 + 256);
        s += std::to_string(n_) + "\n" + header_ + " Time=" + shortest(time) + " Frame=" + std::to_string(index) +
             " Collisions=" + std::to_string(collisions) + "\n";
        for (int64_t i = 0; i < n_; ++i) {
            const size_t k = static_cast<size_t>(species_[static_cast<size_t>(i)]);
            s += head_[k];
            s += shortest(xy[2 * i]);
            s += ' ';
            s += shortest(xy[2 * i + 1]);
            s += " 0";
            if (velocities_) {
                s += ' ';
                s += shortest(v[2 * i]);
                s += ' ';
                s += shortest(v[2 * i + 1]);
                s += " 0";
            }
            s += tail_[k];
        }
        if (std::fwrite(s.data(), 1, s.size(), f_) != s.size())
            throw std::runtime_error(path_ + ": " + std::strerror(errno));
    }

    int64_t sync() override {
        if (std::fflush(f_) != 0 || fsync(fileno(f_)) != 0)
            throw std::runtime_error(path_ + ": " + std::strerror(errno));
        const long pos = std::ftell(f_);
        if (pos < 0) throw std::runtime_error(path_ + ": " + std::strerror(errno));
        return pos;
    }

private:
    std::string path_;
    int64_t n_;
    bool velocities_;
    std::vector<int32_t> species_;
    std::FILE* f_ = nullptr;
    std::string header_;
    std::vector<std::string> head_, tail_;  // per species: before the position, after the velocity
};

}  // namespace

std::unique_ptr<TrajectoryWriter> open_xyz(const std::string& path, const gg_config& config, const DiskKinds& kinds,
                                           bool velocities, int64_t keep) {
    return std::make_unique<XyzWriter>(path, config, kinds, velocities, keep);
}

}  // namespace ggp
