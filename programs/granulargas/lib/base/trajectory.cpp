// SPDX-License-Identifier: GPL-3.0-or-later
#include "base/trajectory.hpp"

#include <cmath>
#include <stdexcept>
#include <sys/stat.h>

namespace ggp {

void refuse_link(const std::string& path) {
    struct stat st;
    if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
        throw std::runtime_error(path + " is a symbolic link; granulargas does not write through it");
}

double diameter_of(const gg_config& c) {
    if (c.diameter > 0) return c.diameter;
    return std::sqrt(4.0 * c.area_fraction * c.box_length * c.box_length /
                     (3.14159265358979323846 * static_cast<double>(c.n_particles)));
}

DiskKinds one_kind(const gg_config& c) {
    DiskKinds k;
    k.names = {"A"};
    k.radius = {0.5 * diameter_of(c)};
    k.mass = {c.mass};
    k.species.assign(static_cast<size_t>(c.n_particles), 0);
    return k;
}

}  // namespace ggp
