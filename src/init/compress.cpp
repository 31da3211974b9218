// SPDX-License-Identifier: GPL-3.0-or-later
#include "init/compress.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/cell_grid.hpp"

namespace gg {

namespace {

// Soft-disk forces of the inflated disks at positions r (in [0, L)):
// f gets -grad E; returns the number of overlapping pairs.
int64_t overlap_forces(double L, const std::vector<double>& s, const std::vector<Vec>& r, std::vector<Vec>& f,
                       double largest) {
    const int32_t n = static_cast<int32_t>(r.size());
    CellGrid grid(L, largest, n);
    for (int32_t i = 0; i < n; ++i) grid.insert(i, grid.coord_of(r[i]));
    std::fill(f.begin(), f.end(), Vec{});
    int64_t overlaps = 0;
    grid.for_each_pair([&](int32_t i, int32_t j, const Vec& shift) {
        const Vec dr = r[j] + shift - r[i];
        const double c = 0.5 * (s[i] + s[j]);
        const double d2 = norm2(dr);
        if (!(d2 < c * c)) return;
        ++overlaps;
        const double dist = std::sqrt(d2);
        // E = (1 - dist / c)^2 / 2: the force on j is (1 - dist / c) / c along dr / dist.
        const Vec push = dist > 0.0 ? dr * ((1.0 - dist / c) / (c * dist)) : Vec{};
        f[j] += push;
        f[i] -= push;
    });
    return overlaps;
}

}  // namespace

bool place_compressed(double L, const std::vector<double>& d, Xoshiro256pp& rng, std::vector<Vec>& out,
                      std::string& why) {
    const int32_t n = static_cast<int32_t>(d.size());
    std::vector<double> s(d);
    for (double& x : s) x *= 1.0 + kCompressMargin;
    const double largest = *std::max_element(s.begin(), s.end());
    out.assign(static_cast<size_t>(n), Vec{});
    for (Vec& r : out)
        for (int k = 0; k < kDim; ++k) r[k] = wrap_coordinate(L * rng.uniform(), L);
    // FIRE with unit masses; in units of the largest inflated diameter c a
    // step is dt / c, started at 0.1 and at most 1 (forces are overlap / c^2).
    const double dt_max = largest;
    double dt = 0.1 * dt_max, alpha = 0.1;
    int64_t since_uphill = 0;
    std::vector<Vec> v(static_cast<size_t>(n)), f(static_cast<size_t>(n));
    for (int64_t step = 0; step < kCompressSteps; ++step) {
        if (overlap_forces(L, s, out, f, largest) == 0) return true;
        double power = 0.0, v2 = 0.0, f2 = 0.0;
        for (int32_t i = 0; i < n; ++i) {
            power += dot(f[i], v[i]);
            v2 += norm2(v[i]);
            f2 += norm2(f[i]);
        }
        if (power > 0.0) {
            const double mix = f2 > 0.0 ? alpha * std::sqrt(v2 / f2) : 0.0;
            for (int32_t i = 0; i < n; ++i) v[i] = (1.0 - alpha) * v[i] + mix * f[i];
            if (++since_uphill > 5) {
                dt = std::min(1.1 * dt, dt_max);
                alpha *= 0.99;
            }
        } else {
            std::fill(v.begin(), v.end(), Vec{});
            dt *= 0.5;
            alpha = 0.1;
            since_uphill = 0;
        }
        for (int32_t i = 0; i < n; ++i) {
            v[i] += f[i] * dt;
            Vec& r = out[i];
            r += v[i] * dt;
            for (int k = 0; k < kDim; ++k) r[k] = wrap_coordinate(r[k], L);
        }
    }
    why = "compression left disks overlapping after " + std::to_string(kCompressSteps) +
          " steps (the area fraction is near or past jamming)";
    return false;
}

}  // namespace gg
