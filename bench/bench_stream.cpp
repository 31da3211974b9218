// SPDX-License-Identifier: GPL-3.0-or-later
// The memory bandwidth ceiling of the threaded kick (docs/parallel.md,
// "Bandwidth"): a STREAM-like triad a[i] = b[i] + s c[i] over three arrays
// of doubles, and the mean pass's own access, v -= mean over 32-byte disk
// records (engine/motion.hpp), on 1 and 2 tasks of the engine's thread pool
// (parallel/thread_pool.hpp), for working sets inside the caches and far
// beyond. Bandwidth counts the bytes the kernel names (triad 24 per element,
// records 32 read and 32 written per disk; no write-allocate traffic), as
// STREAM does. Repetitions alternate between the task counts; medians and
// the spread (smallest, largest) of the repetitions.
//
//   gg_bench_stream [--reps R] [--json FILE] MB...
//
// Defaults: R = 21, MB (the working set) = 3 24 96 384.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "engine/motion.hpp"
#include "parallel/thread_pool.hpp"

namespace {

double now() {
    timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Spread {
    double median, low, high;
};
Spread spread(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return {n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]), v.front(), v.back()};
}

// GB/s of `pass` over `items` on pools of 1 and 2, `reps` alternating runs
// each (after one untimed run of each), each run long enough to time (the
// pass repeated to at least 20 ms).
template <class Pass>
void measure(const char* kernel, double mb, int64_t items, double bytes_per_item, int reps, Pass pass, FILE* json,
             bool& first) {
    gg::ThreadPool one(1), two(2);
    gg::ThreadPool* pools[2] = {&one, &two};
    const auto run = [&](gg::ThreadPool& pool) {
        const int tasks = pool.size();
        pool.run([&](int t) { pass(items * t / tasks, items * (t + 1) / tasks); });
    };
    int inner = 1;
    for (;;) {
        const double t0 = now();
        for (int k = 0; k < inner; ++k) run(one);
        if (now() - t0 > 0.02) break;
        inner *= 2;
    }
    run(two);
    std::vector<double> gbs[2];
    for (int r = 0; r < reps; ++r)
        for (int s = 0; s < 2; ++s) {
            const int p = (s + r) % 2;
            const double t0 = now();
            for (int k = 0; k < inner; ++k) run(*pools[p]);
            const double t = (now() - t0) / inner;
            gbs[p].push_back(bytes_per_item * static_cast<double>(items) / t * 1e-9);
        }
    const Spread a = spread(gbs[0]), b = spread(gbs[1]);
    std::printf("%-8s %8.1f MB: 1 task %6.1f GB/s (%.1f-%.1f), 2 tasks %6.1f GB/s (%.1f-%.1f): %.2fx\n", kernel, mb,
                a.median, a.low, a.high, b.median, b.low, b.high, b.median / a.median);
    std::fflush(stdout);
    if (json)
        std::fprintf(json,
                     "%s\n  {\"kernel\": \"%s\", \"mb\": %.1f, \"gbs1\": %.2f, \"gbs1_low\": %.2f, \"gbs1_high\": %.2f, "
                     "\"gbs2\": %.2f, \"gbs2_low\": %.2f, \"gbs2_high\": %.2f}",
                     first ? "" : ",", kernel, mb, a.median, a.low, a.high, b.median, b.low, b.high);
    first = false;
}

}  // namespace

int main(int argc, char** argv) {
    int reps = 21;
    const char* json_path = nullptr;
    std::vector<double> sizes;
    for (int a = 1; a < argc; ++a) {
        const bool more = a + 1 < argc;
        if (!std::strcmp(argv[a], "--reps") && more)
            reps = std::atoi(argv[++a]);
        else if (!std::strcmp(argv[a], "--json") && more)
            json_path = argv[++a];
        else if (std::atof(argv[a]) > 0.0)
            sizes.push_back(std::atof(argv[a]));
        else {
            std::fprintf(stderr, "usage: gg_bench_stream [--reps R] [--json FILE] MB...\n");
            return 2;
        }
    }
    if (reps < 1) return 2;
    if (sizes.empty()) sizes = {3, 24, 96, 384};
    FILE* json = json_path ? std::fopen(json_path, "w") : nullptr;
    if (json_path && !json) {
        std::perror(json_path);
        return 1;
    }
    if (json) std::fprintf(json, "[");
    bool first = true;
    for (const double mb : sizes) {
        const int64_t n = static_cast<int64_t>(mb * 1e6 / 24.0);
        std::vector<double> x(static_cast<size_t>(n), 0.0), y(static_cast<size_t>(n), 1.0), z(static_cast<size_t>(n), 2.0);
        double* const a = x.data();
        const double* const b = y.data();
        const double* const c = z.data();
        measure("triad", mb, n, 24.0, reps,
                [&](int64_t lo, int64_t hi) {
                    for (int64_t i = lo; i < hi; ++i) a[i] = b[i] + 0.5 * c[i];
                },
                json, first);
    }
    for (const double mb : sizes) {
        const int64_t n = static_cast<int64_t>(mb * 1e6 / 32.0);
        std::vector<gg::Motion> disks(static_cast<size_t>(n));
        gg::Motion* const d = disks.data();
        const gg::Vec mean{1e-300, -1e-300};
        measure("records", mb, n, 64.0, reps,
                [&](int64_t lo, int64_t hi) {
                    for (int64_t i = lo; i < hi; ++i) d[i].v -= mean;
                },
                json, first);
    }
    if (json) {
        std::fprintf(json, "\n]\n");
        std::fclose(json);
    }
    return 0;
}
