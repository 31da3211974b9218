// SPDX-License-Identifier: GPL-3.0-or-later
// Initial configurations and the overlap test shared with state validation.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/vec.hpp"
#include "rng/xoshiro256pp.hpp"

namespace gg {

// Random sequential addition. Returns false (and says why) if some disk found
// no free place within a fixed number of attempts. Of disks of diameters d
// (by id): the largest first.
// The walls of the box: on an axis with walls (walled[k]) each centre lies
// a radius, and low[k] (high[k]) more, clear of the wall at 0 (at L):
// random placement draws it there.
struct WallBand {
    std::array<bool, kDim> walled{false, false};
    std::array<double, kDim> low{0.0, 0.0}, high{0.0, 0.0};
};
bool place_random(double L, double sigma, int32_t n, Xoshiro256pp& rng, std::vector<Vec>& out,
                  std::string& why, const WallBand& walls = {});
bool place_random_sized(double L, const std::vector<double>& d, Xoshiro256pp& rng, std::vector<Vec>& out,
                        std::string& why, const WallBand& walls = {});

// Square lattice with ceil(sqrt(n)) sites a side, filled row by row.
bool place_square_lattice(double L, double sigma, int32_t n, std::vector<Vec>& out,
                          std::string& why);

// Triangular lattice: ny rows (even, for periodicity) of nx sites, odd rows
// shifted by half a spacing; nx is chosen to maximise the closest distance.
bool place_hex_lattice(double L, double sigma, int32_t n, std::vector<Vec>& out, std::string& why);

// Gaussian velocities with zero total momentum and kinetic energy exactly
// n kT (2D); all zero if kT == 0 or n == 1.
std::vector<Vec> maxwell_velocities(int32_t n, double kT, double mass, Xoshiro256pp& rng);

// The same for disks of masses m (by id): each component of disk i of
// variance kT / m_i, the total momentum removed, the kinetic energy exactly
// n kT.
std::vector<Vec> maxwell_velocities_mixed(const std::vector<double>& m, double kT, Xoshiro256pp& rng);

// Gaussian angular velocities of temperature kT: disk i's of variance kT / I_i.
std::vector<double> maxwell_spins(const std::vector<double>& inertia, double kT, Xoshiro256pp& rng);

// The first disk (by id) of diameter d whose centre is closer than
// d (1 - tolerance) / 2 to a wall of a walled axis (its band), or -1.
int32_t find_wall_overlap(double L, const std::vector<double>& d, const std::vector<Vec>& r, const WallBand& walls,
                          double tolerance);

// The first pair (i < j) closer than sigma (1 - tolerance), or {-1, -1}.
struct OverlapPair {
    int32_t i = -1, j = -1;
    double distance = 0.0;
};
OverlapPair find_overlap(double L, double sigma, const std::vector<Vec>& r, double tolerance,
                         double shear_offset = 0.0);
// The first pair (i < j) closer than (d_i + d_j) / 2 (1 - tolerance), or {-1, -1}.
// shear_offset: a Lees-Edwards box whose image above is shifted by it
// along x (docs/shear.md); pairs across y = L then meet as j's shifted
// image (and i, j are any order). 0 is the periodic box.
OverlapPair find_overlap_sized(double L, const std::vector<double>& d, const std::vector<Vec>& r, double tolerance,
                               double shear_offset = 0.0);

}  // namespace gg
