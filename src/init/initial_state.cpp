// SPDX-License-Identifier: GPL-3.0-or-later
#include "init/initial_state.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/cell_grid.hpp"

namespace gg {

bool place_random(double L, double sigma, int32_t n, Xoshiro256pp& rng, std::vector<Vec>& out,
                  std::string& why, const WallBand& walls) {
    return place_random_sized(L, std::vector<double>(static_cast<size_t>(n), sigma), rng, out, why, walls);
}

int32_t find_wall_overlap(double L, const std::vector<double>& d, const std::vector<Vec>& r, const WallBand& walls,
                          double tolerance) {
    for (size_t i = 0; i < r.size(); ++i) {
        const double a = 0.5 * d[i] * (1.0 - tolerance);
        for (size_t k = 0; k < kDim; ++k)
            if (walls.walled[k] && !(r[i][k] >= a + walls.low[k] && r[i][k] <= L - a - walls.high[k]))
                return static_cast<int32_t>(i);
    }
    return -1;
}

bool place_random_sized(double L, const std::vector<double>& d, Xoshiro256pp& rng, std::vector<Vec>& out,
                        std::string& why, const WallBand& walls) {
    constexpr int kAttempts = 100000;
    const int32_t n = static_cast<int32_t>(d.size());
    const double largest = *std::max_element(d.begin(), d.end());
    CellGrid grid(L, largest, n);
    std::vector<int32_t> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int32_t a, int32_t b) { return d[a] > d[b]; });
    out.assign(static_cast<size_t>(n), Vec{});
    for (const int32_t i : order) {
        bool placed = false;
        for (int attempt = 0; attempt < kAttempts && !placed; ++attempt) {
            Vec r;
            for (size_t k = 0; k < kDim; ++k) {
                const double lo = 0.5 * d[i] + walls.low[k], span = L - d[i] - walls.low[k] - walls.high[k];
                r[k] = walls.walled[k] ? lo + span * rng.uniform() : wrap_coordinate(L * rng.uniform(), L);
            }
            const CellGrid::Coord c = grid.coord_of(r);
            bool free = true;
            grid.for_each_neighbour(c, [&](int32_t j, const Vec& shift) {
                const double s = 0.5 * (d[i] + d[j]);
                if (free && norm2(out[j] + shift - r) < s * s) free = false;
            });
            if (free) {
                out[i] = r;
                grid.insert(i, c);
                placed = true;
            }
        }
        if (!placed) {
            why = "random placement found no room for disk " + std::to_string(i) + " of " + std::to_string(n) +
                  " after " + std::to_string(kAttempts) +
                  " attempts; use init_positions = GG_INIT_COMPRESSED (or a lattice, GG_INIT_HEX_LATTICE) for "
                  "dense systems";
            return false;
        }
    }
    return true;
}

bool place_square_lattice(double L, double sigma, int32_t n, std::vector<Vec>& out,
                          std::string& why) {
    const int64_t side = static_cast<int64_t>(std::ceil(std::sqrt(static_cast<double>(n)) - 1e-9));
    const int64_t s = side * side < n ? side + 1 : side;
    const double a = L / static_cast<double>(s);
    if (a < sigma) {
        why = "a square lattice of " + std::to_string(s) + "^2 sites has spacing " +
              std::to_string(a) + " < diameter " + std::to_string(sigma);
        return false;
    }
    out.assign(static_cast<size_t>(n), Vec{});
    for (int32_t i = 0; i < n; ++i) {
        out[i][0] = (static_cast<double>(i % s) + 0.5) * a;
        out[i][1] = (static_cast<double>(i / s) + 0.5) * a;
    }
    return true;
}

bool place_hex_lattice(double L, double sigma, int32_t n, std::vector<Vec>& out, std::string& why) {
    int64_t best_nx = 0, best_ny = 0;
    double best_d = 0.0;
    const int64_t limit = static_cast<int64_t>(std::sqrt(2.0 * n)) + 2;
    for (int64_t nx = 1; nx <= limit; ++nx) {
        int64_t ny = (n + nx - 1) / nx;
        if (ny % 2) ++ny;
        if (ny < 2) ny = 2;
        const double a = L / static_cast<double>(nx), h = L / static_cast<double>(ny);
        const double d = std::min({a, std::hypot(0.5 * a, h), 2.0 * h});
        if (d > best_d) {
            best_d = d;
            best_nx = nx;
            best_ny = ny;
        }
    }
    if (best_d < sigma) {
        why = "the densest triangular lattice for " + std::to_string(n) +
              " disks has spacing " + std::to_string(best_d) + " < diameter " +
              std::to_string(sigma) + " (lattice " + std::to_string(best_nx) + " x " +
              std::to_string(best_ny) + ")";
        return false;
    }
    const double a = L / static_cast<double>(best_nx), h = L / static_cast<double>(best_ny);
    out.assign(static_cast<size_t>(n), Vec{});
    for (int32_t i = 0; i < n; ++i) {
        const int64_t row = i / best_nx, col = i % best_nx;
        out[i][0] = wrap_coordinate((static_cast<double>(col) + 0.25 + 0.5 * static_cast<double>(row % 2)) * a, L);
        out[i][1] = (static_cast<double>(row) + 0.5) * h;
    }
    return true;
}

std::vector<Vec> maxwell_velocities(int32_t n, double kT, double mass, Xoshiro256pp& rng) {
    std::vector<Vec> v(static_cast<size_t>(n));
    if (kT <= 0.0 || n < 2) return v;
    const double s = std::sqrt(kT / mass);
    Vec mean;
    for (Vec& w : v) {
        for (int d = 0; d < kDim; ++d) w[d] = s * rng.normal();
        mean += w;
    }
    mean *= 1.0 / n;
    double sum2 = 0.0;
    for (Vec& w : v) {
        w -= mean;
        sum2 += norm2(w);
    }
    if (sum2 > 0.0) {
        const double scale = std::sqrt(2.0 * n * kT / (mass * sum2));
        for (Vec& w : v) w *= scale;
    }
    return v;
}

std::vector<Vec> maxwell_velocities_mixed(const std::vector<double>& m, double kT, Xoshiro256pp& rng) {
    const size_t n = m.size();
    std::vector<Vec> v(n);
    if (kT <= 0.0 || n < 2) return v;
    Vec p;
    double total = 0.0;
    for (size_t i = 0; i < n; ++i) {
        const double s = std::sqrt(kT / m[i]);
        for (int d = 0; d < kDim; ++d) v[i][d] = s * rng.normal();
        p += m[i] * v[i];
        total += m[i];
    }
    const Vec mean = p * (1.0 / total);
    double energy = 0.0;
    for (size_t i = 0; i < n; ++i) {
        v[i] -= mean;
        energy += 0.5 * m[i] * norm2(v[i]);
    }
    if (energy > 0.0) {
        const double scale = std::sqrt(static_cast<double>(n) * kT / energy);
        for (Vec& w : v) w *= scale;
    }
    return v;
}

std::vector<double> maxwell_spins(const std::vector<double>& inertia, double kT, Xoshiro256pp& rng) {
    std::vector<double> w(inertia.size(), 0.0);
    if (kT <= 0.0) return w;
    for (size_t i = 0; i < w.size(); ++i) w[i] = std::sqrt(kT / inertia[i]) * rng.normal();
    return w;
}

OverlapPair find_overlap(double L, double sigma, const std::vector<Vec>& r, double tolerance, double shear_offset) {
    return find_overlap_sized(L, std::vector<double>(r.size(), sigma), r, tolerance, shear_offset);
}

// Sheared (shear_offset != 0): the grid's pairs within the box, then each
// disk of the top rows against the images above it, the bottom rows
// shifted by the offset: the columns whose images lie within the block of
// i's own column, one more on each side for the offset's fraction of a cell.
OverlapPair find_overlap_sized(double L, const std::vector<double>& d, const std::vector<Vec>& r, double tolerance,
                               double shear_offset) {
    const int32_t n = static_cast<int32_t>(r.size());
    const double largest = *std::max_element(d.begin(), d.end());
    const bool sheared = shear_offset != 0.0;
    CellGrid grid(L, largest, n);
    for (int32_t i = 0; i < n; ++i) grid.insert(i, grid.coord_of(r[i]));
    OverlapPair found;
    const auto test = [&](int32_t i, int32_t j, const Vec& shift) {
        const double limit = 0.5 * (d[i] + d[j]) * (1.0 - tolerance);
        const double d2 = norm2(r[j] + shift - r[i]);
        if (d2 < limit * limit) found = i < j ? OverlapPair{i, j, std::sqrt(d2)} : OverlapPair{j, i, std::sqrt(d2)};
    };
    for (int32_t i = 0; i < n && found.i < 0; ++i) {
        grid.for_each_neighbour(grid.coord(i), [&](int32_t j, const Vec& shift) {
            if (found.i >= 0 || j <= i || (sheared && shift[1] != 0.0)) return;
            test(i, j, shift);
        });
    }
    if (!sheared) return found;
    const int32_t m = grid.cells_per_side(), k = grid.layers();
    const double cs = grid.cell_size();
    Vec shift;
    shift[0] = shear_offset;
    shift[1] = L;
    for (int32_t i = 0; i < n && found.i < 0; ++i) {
        const CellGrid::Coord c = grid.coord(i);
        if (c[1] + k < m) continue;
        const int32_t cx = static_cast<int32_t>(std::floor((r[i][0] - shear_offset) / cs));
        for (int32_t cy = std::max(0, c[1] - m + 1); cy <= std::min(m - 1, c[1] + k - m) && found.i < 0; ++cy)
            grid.for_each_in_row(cy, cx - k - 1, cx + k + 1, shift, [&](int32_t j, const Vec& s) {
                if (found.i < 0 && j != i) test(i, j, s);
            });
    }
    return found;
}

}  // namespace gg
