// SPDX-License-Identifier: GPL-3.0-or-later
// gg_bench_threads: one driven simulation on 1 and on T threads
// (gg_config::threads), in the Fig. 1 regime with the box grown with N
// (as driven-wide-N-T in gg_bench): wall and CPU time per disk per period,
// measured in alternating blocks on one simulation (its trajectory does not
// depend on the thread count, so both see the same gas), the split kick's
// phases (engine/engine_threads.cpp), and what Amdahl's law predicts for
// more cores from the measured serial parts; and, since a shared machine's
// wall clock says little about two threads, the time the split blocks would
// take on dedicated cores from each thread's CPU time.
//
//   gg_bench_threads [--threads T] [--periods P] [--blocks K] [--warmup W]
//                    [--threshold D] [--rotation-off | --keyed] [--unit] [--amplitude A]
//                    [--json FILE] N...
//
// Defaults: T = 2, P = 200 periods per block, K = 4 blocks of each, W = 200
// periods before the first block, N = 10000 100000 1000000; D, the disks per
// thread at which the T-thread blocks split a pass, the engine's own.
// --rotation-off: the Fig. 1 system without the Deltour-Barrat rotation;
// --keyed: with its angles keyed by the collision (gg_config::
// rotation_draws). With either the windows' events run by independent
// groups where the passes split (engine_groups.cpp). --unit: the N disks
// in the unit box (phi = 0.16 kept: smaller disks, more collisions per
// disk), instead of the box grown with N. --amplitude: the kicks' dV
// (the Fig. 1 system's 0.001 by default; larger ones make the groups large).
// FILE gets every N's medians, spreads and phases as JSON, the input of
// bench/parallel_table.py (the tables of docs/parallel.md).
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "capi/sim_handle.hpp"
#include "granulargas/granulargas.h"
#include "support/wide_scene.h"

namespace {

double now(clockid_t clock) {
    timespec ts;
    clock_gettime(clock, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Block {
    double wall = 0.0, cpu = 0.0;  // seconds
    double main_cpu = 0.0;         // the calling thread's CPU seconds
    gg::Engine::PhaseTimes phases;
    // What the block would take on dedicated cores, waking aside: the
    // calling thread's CPU time outside the pool's runs plus the runs'
    // critical paths (each run as long as its slowest task's CPU time).
    double dedicated() const { return main_cpu - phases.caller_cpu + phases.critical_cpu; }
};

// P periods on `threads` threads (split: the split passes, even on one).
int32_t threshold = -1;  // --threshold, or -1: the engine's
FILE* json = nullptr;     // --json
bool rotation_off = false;  // --rotation-off
bool keyed = false;         // --keyed
bool unit_box = false;      // --unit
double amplitude = 0.0;     // --amplitude, or 0: the scene's own
bool json_first = true;

Block run_block(gg_sim* sim, int32_t threads, bool split, int periods, double period) {
    sim->engine.set_threads(threads, split);
    if (!split && threshold >= 0) sim->engine.set_split_threshold(threshold);
    Block b;
    const double w0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID), m0 = now(CLOCK_THREAD_CPUTIME_ID);
    if (gg_sim_advance_time(sim, periods * period) != GG_OK) {
        std::fprintf(stderr, "gg_bench_threads: %s\n", gg_sim_last_error(sim));
        std::exit(1);
    }
    b.wall = now(CLOCK_MONOTONIC) - w0;
    b.cpu = now(CLOCK_PROCESS_CPUTIME_ID) - c0;
    b.main_cpu = now(CLOCK_THREAD_CPUTIME_ID) - m0;
    b.phases = sim->engine.phase_times();
    return b;
}

// The windows' events by groups: their formation, events and merge.
double grouped(const gg::Engine::PhaseTimes& t) { return t.group_form + t.group_events + t.group_merge; }

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// "name": [median, smallest, largest]
void json_spread(const char* name, const std::vector<double>& v) {
    std::fprintf(json, ", \"%s\": [%.4g, %.4g, %.4g]", name, median(v), *std::min_element(v.begin(), v.end()),
                 *std::max_element(v.begin(), v.end()));
}

void json_phases(const char* name, const gg::Engine::PhaseTimes& t, double wall, double unit) {
    const double rest = wall - (t.kick + t.sums + t.mean + t.scan + t.merge + t.filing + t.list + grouped(t));
    std::fprintf(json,
                 ", \"%s\": {\"kick\": %.4g, \"sums\": %.4g, \"mean\": %.4g, \"scan\": %.4g, \"merge\": %.4g, "
                 "\"filing\": %.4g, \"list\": %.4g, \"group_form\": %.4g, \"group_events\": %.4g, "
                 "\"group_merge\": %.4g, \"windows_grouped\": %lld, \"windows_refused\": %lld, "
                 "\"windows_undone\": %lld, \"rest\": %.4g, \"total\": %.4g}",
                 name, t.kick * unit, t.sums * unit, t.mean * unit, t.scan * unit, t.merge * unit, t.filing * unit,
                 t.list * unit, t.group_form * unit, t.group_events * unit, t.group_merge * unit,
                 static_cast<long long>(t.windows_grouped), static_cast<long long>(t.windows_refused),
                 static_cast<long long>(t.windows_undone), rest * unit, wall * unit);
}

void bench(int64_t n, int32_t threads, int periods, int blocks, int warmup) {
    gg_config c = gg_wide_config(n, 1);
    if (rotation_off) c.rotation_max = 0.0;
    if (keyed) c.rotation_draws = GG_ROTATION_DRAWS_KEYED;
    if (unit_box) c.box_length = 1.0;
    if (amplitude > 0.0) c.kick_amplitude = amplitude;
    gg_sim* sim = nullptr;
    if (gg_sim_create(&c, &sim) != GG_OK) {
        std::fprintf(stderr, "gg_bench_threads: %s\n", gg_last_error());
        std::exit(1);
    }
    run_block(sim, 1, false, warmup, c.kick_period);
    const double unit = 1e9 / (static_cast<double>(n) * periods);  // s per block -> ns per disk per period
    std::vector<double> w1, w2, c1, c2, ratio;  // ratio: each pair of blocks' wall-clock speed-up
    int64_t trials = 0, trials_split = 0, trials_groups = 0;  // the T-thread blocks' tuner (engine/split_tuner.hpp)
    Block p1, p2;  // the phases, split on one and on T threads (the last block of each)
    for (int k = 0; k < blocks; ++k) {
        // Alternating order, so that a drift of the machine hits both alike.
        for (int s = 0; s < 2; ++s) {
            const bool many = (s + k) % 2 == 1;
            const Block b = run_block(sim, many ? threads : 1, false, periods, c.kick_period);
            (many ? w2 : w1).push_back(b.wall * unit);
            (many ? c2 : c1).push_back(b.cpu * unit);
            if (many) {
                trials += b.phases.trials;
                trials_split += b.phases.trials_split;
                trials_groups += b.phases.trials_groups;
            }
        }
        ratio.push_back(w1.back() / w2.back());
    }
    p1 = run_block(sim, 1, true, periods, c.kick_period);
    p2 = run_block(sim, threads, true, periods, c.kick_period);
    gg_stats st;
    gg_stats_init(&st, sizeof st);
    gg_sim_get_stats(sim, &st);
    std::printf("N = %lld (L = %.4g), %d x %d periods each, %.3g collisions per disk per period\n",
                static_cast<long long>(n), c.box_length, blocks, periods,
                static_cast<double>(st.collisions) / (static_cast<double>(n) * st.kicks));
    std::printf("  wall ns/disk/period: 1 thread %.3f, %d threads %.3f: speed-up %.3f (medians)\n", median(w1),
                threads, median(w2), median(w1) / median(w2));
    std::printf("  CPU  ns/disk/period: 1 thread %.3f, %d threads %.3f (all threads' CPU time)\n", median(c1),
                threads, median(c2));
    std::printf("  the tuner's trials on %d threads: %lld, %lld of them choosing the split (%lld with the groups)\n",
                threads, static_cast<long long>(trials), static_cast<long long>(trials_split),
                static_cast<long long>(trials_groups));
    const auto phases = [&](const char* what, const Block& b) {
        const gg::Engine::PhaseTimes& t = b.phases;
        const double rest = b.wall - (t.kick + t.sums + t.mean + t.scan + t.merge + t.filing + t.list + grouped(t));
        std::printf("  %s, wall ns/disk/period: kick %.3f, sums %.3f, mean %.3f, predictions' scan %.3f, "
                    "merge %.3f, filing %.3f, list builds %.3f, groups: forming %.3f, events %.3f, merge %.3f; "
                    "events and the rest %.3f; total %.3f\n",
                    what, t.kick * unit, t.sums * unit, t.mean * unit, t.scan * unit, t.merge * unit,
                    t.filing * unit, t.list * unit, t.group_form * unit, t.group_events * unit, t.group_merge * unit,
                    rest * unit, b.wall * unit);
        std::printf("    windows by groups %lld, refused %lld, undone %lld\n", static_cast<long long>(t.windows_grouped),
                    static_cast<long long>(t.windows_refused), static_cast<long long>(t.windows_undone));
        std::printf("    pool runs %lld, %lld of them waking a sleeping worker\n", static_cast<long long>(t.runs),
                    static_cast<long long>(t.wakeups));
        return rest;
    };
    const double rest1 = phases("split on 1 thread ", p1);
    phases(("split on " + std::to_string(threads) + " threads").c_str(), p2);
    std::printf("  on dedicated cores (CPU critical path, waking aside) ns/disk/period: 1 thread %.3f, %d threads "
                "%.3f: speed-up %.3f\n",
                p1.dedicated() * unit, threads, p2.dedicated() * unit, p1.dedicated() / p2.dedicated());
    // Amdahl from the one-task phases: kick, mean, scan and the groups'
    // events split; the rest (sums, merge, filing, list builds, forming and
    // merging the groups, the events of windows not run by groups) serial.
    const gg::Engine::PhaseTimes& t = p1.phases;
    const double par = t.kick + t.mean + t.scan + t.group_events;
    const double ser = t.sums + t.merge + t.filing + t.list + t.group_form + t.group_merge + rest1;
    std::printf("  serial fraction %.3f; Amdahl: S(2) = %.2f, S(16) = %.2f, S(64) = %.2f\n", ser / (par + ser),
                (par + ser) / (ser + par / 2), (par + ser) / (ser + par / 16), (par + ser) / (ser + par / 64));
    std::fflush(stdout);
    if (json) {
        std::fprintf(json, "%s\n  {\"n\": %lld, \"threads\": %d, \"threshold\": %d, \"blocks\": %d, \"periods\": %d",
                     json_first ? "" : ",", static_cast<long long>(n), threads, threshold, blocks, periods);
        json_spread("wall1", w1);
        json_spread("wall2", w2);
        json_spread("cpu1", c1);
        json_spread("cpu2", c2);
        json_spread("ratio", ratio);
        std::fprintf(json, ", \"trials\": %lld, \"trials_split\": %lld, \"trials_groups\": %lld",
                     static_cast<long long>(trials), static_cast<long long>(trials_split),
                     static_cast<long long>(trials_groups));
        std::fprintf(json, ", \"dedicated1\": %.4g, \"dedicated2\": %.4g", p1.dedicated() * unit, p2.dedicated() * unit);
        json_phases("phases1", p1.phases, p1.wall, unit);
        json_phases("phases2", p2.phases, p2.wall, unit);
        std::fprintf(json, "}");
        std::fflush(json);
        json_first = false;
    }
    gg_sim_destroy(sim);
}

}  // namespace

int main(int argc, char** argv) {
    int32_t threads = 2;
    int periods = 200, blocks = 4, warmup = 200;
    std::vector<int64_t> sizes;
    for (int a = 1; a < argc; ++a) {
        const bool more = a + 1 < argc;
        if (!std::strcmp(argv[a], "--threads") && more)
            threads = std::atoi(argv[++a]);
        else if (!std::strcmp(argv[a], "--periods") && more)
            periods = std::atoi(argv[++a]);
        else if (!std::strcmp(argv[a], "--blocks") && more)
            blocks = std::atoi(argv[++a]);
        else if (!std::strcmp(argv[a], "--warmup") && more)
            warmup = std::atoi(argv[++a]);
        else if (!std::strcmp(argv[a], "--threshold") && more)
            threshold = std::atoi(argv[++a]);
        else if (!std::strcmp(argv[a], "--rotation-off"))
            rotation_off = true;
        else if (!std::strcmp(argv[a], "--keyed"))
            keyed = true;
        else if (!std::strcmp(argv[a], "--unit"))
            unit_box = true;
        else if (!std::strcmp(argv[a], "--amplitude") && more)
            amplitude = std::atof(argv[++a]);
        else if (!std::strcmp(argv[a], "--json") && more) {
            json = std::fopen(argv[++a], "w");
            if (!json) {
                std::perror(argv[a]);
                return 1;
            }
            std::fprintf(json, "[");
        } else if (std::atoll(argv[a]) > 0)
            sizes.push_back(std::atoll(argv[a]));
        else {
            std::fprintf(stderr, "usage: gg_bench_threads [--threads T] [--periods P] [--blocks K] [--warmup W] "
                                 "[--threshold D] [--rotation-off | --keyed] [--unit] [--amplitude A] [--json FILE] N...\n");
            return 2;
        }
    }
    if (threads < 1 || threads > GG_MAX_THREADS || periods < 1 || blocks < 1 || warmup < 0) {
        std::fprintf(stderr, "gg_bench_threads: bad option value\n");
        return 2;
    }
    if (sizes.empty()) sizes = {10000, 100000, 1000000};
    for (const int64_t n : sizes) bench(n, threads, periods, blocks, warmup);
    if (json) {
        std::fprintf(json, "\n]\n");
        std::fclose(json);
    }
    return 0;
}
