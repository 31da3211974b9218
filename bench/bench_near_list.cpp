// SPDX-License-Identifier: GPL-3.0-or-later
// The near list's build (src/engine/near_list.cpp) on one thread and split
// over a pool: N random disks at area fraction phi stored in row-major cell
// order (as the engine's renumbering keeps them), skin in diameters; the
// median of the repeats, ms per build and ns per disk, for each phase.
// Usage: gg_bench_near_list [N [phi [skin [threads [repeats [bin_scale]]]]]]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/near_list.hpp"
#include "parallel/thread_pool.hpp"
#include "rng/xoshiro256pp.hpp"

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    const int32_t n = argc > 1 ? std::atoi(argv[1]) : 100000;
    const double phi = argc > 2 ? std::atof(argv[2]) : 0.16;
    const double skin = argc > 3 ? std::atof(argv[3]) : 0.57;
    const int threads = argc > 4 ? std::atoi(argv[4]) : 2;
    const int repeats = argc > 5 ? std::atoi(argv[5]) : 31;
    const double bin_scale = argc > 6 ? std::atof(argv[6]) : 1.0;
    const double length = 1.0, diameter = std::sqrt(4.0 * phi / (gg::kPi * n));
    gg::Xoshiro256pp g(11);
    std::vector<gg::Motion> disks(static_cast<size_t>(n));
    for (gg::Motion& d : disks)
        for (int k = 0; k < gg::kDim; ++k) d.r[k] = g.uniform();
    const int32_t cells = static_cast<int32_t>(length / diameter);  // the order the engine keeps
    const auto cell = [&](const gg::Motion& d) {
        return std::min(cells - 1, static_cast<int32_t>(d.r[1] * cells)) * cells +
               std::min(cells - 1, static_cast<int32_t>(d.r[0] * cells));
    };
    std::stable_sort(disks.begin(), disks.end(), [&](const gg::Motion& a, const gg::Motion& b) { return cell(a) < cell(b); });
    gg::ThreadPool pool(threads);
    for (const int t : {1, threads}) {
        gg::NearList list(n, length, diameter, true, 1.0, bin_scale);
        std::vector<double> ms;
        for (int r = 0; r < repeats; ++r) {
            const auto t0 = std::chrono::steady_clock::now();
            list.build(disks.data(), skin * diameter, t > 1 ? &pool : nullptr);
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        const double m = median(ms);
        std::printf("N = %d, phi = %.3f, skin %.2f d, %d thread%s: %.3f ms per build, %.1f ns per disk, %.3f pairs per disk\n",
                    n, phi, skin, t, t > 1 ? "s" : "", m, 1e6 * m / n, double(list.pairs().size()) / n);
    }
    return 0;
}
