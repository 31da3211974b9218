// SPDX-License-Identifier: GPL-3.0-or-later
// The groups of a window (src/parallel/window_groups.hpp) in the engine's
// driven scenes, measured (not a test): how large they get, what forming
// them costs against the kick and the window's events, and what that
// predicts for a threaded engine (docs/parallel.md).
//
// Each scene is run to its steady state; then, at a number of kicks, the
// state just after the kick is read through the C API and grouped for
// windows of T, T/2, T/4 and T/8 (the first window of each length after the
// kick); the period's collisions are logged by an observer and attributed
// to the groups post hoc. CPU times (this thread): the kick (the engine's
// advance across it, 2 delta = 2e-6 T), the period's events (the advance
// from just after one kick to just before the next, a batched observer
// attached), and forming the groups.
//
// Prediction for p cores, per period, with the groups formed serially at
// every window (T / tau formations) and the kick split over the cores:
//   t_p = (T / tau) t_form + t_kick / p + t_events max(share, 1 / p),
// share the largest group's part of its window's collisions (the critical
// path of the window, taken as the same for each window of the period);
// speed-up t_1 / t_p, t_1 = t_kick + t_events. A second column with the
// formation split over the cores too. The kick's memory traffic per core
// (64 bytes per disk: the 32-byte record read and written) at its measured
// speed, beside this core's stream copy bandwidth.
//
// Usage: gg_bench_groups [--large] [--scene NAME]
//   scenes: wide-N (Fig. 1 system, L^2 = N / 1024, phi = 0.16, m = 2,
//   R = 0.8, T = 0.002, dV = 0.001), unit-N (the same drive in the unit
//   box), dense-N[-PHI] (wide, phi = 0.5 or PHI), hard-N-DV (wide, kick amplitude DV),
//   sticky-N (wide, phi = 0.3, R = 0.1). Default: the lot at N = 10^4 and
//   10^5; --large adds N = 10^6.
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "granulargas/granulargas.h"
#include "parallel/pair_search.hpp"
#include "parallel/seeded_groups.hpp"
#include "parallel/window_groups.hpp"
#include "window_probe.hpp"

namespace {

double cpu_seconds() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Scene {
    std::string name;
    int64_t n;
    bool wide;
    double phi, amplitude, restitution;
};

gg_sim* create(const Scene& s) {
    gg_config c;
    gg_config_default(&c, sizeof c);
    c.n_particles = s.n;
    if (s.wide) c.box_length = std::sqrt(static_cast<double>(s.n) / 1024.0);
    c.area_fraction = s.phi;
    c.mass = 2.0;
    c.init_kT = 1.2e-3;
    c.kick_amplitude = s.amplitude;
    c.restitution = s.restitution;
    if (s.phi > 0.45) c.init_positions = GG_INIT_SQUARE_LATTICE;
    gg_sim* sim = nullptr;
    if (gg_sim_create(&c, &sim) != GG_OK) {
        std::fprintf(stderr, "gg_bench_groups: cannot create %s\n", s.name.c_str());
        std::exit(1);
    }
    return sim;
}

constexpr double kT = 0.002;
constexpr double kDelta = 1e-6 * kT;
constexpr double kFractions[] = {1.0, 0.5, 0.25, 0.125};
constexpr int kWindowsLengths = 4;

// Sums over the sampled kicks, per window length.
struct Sums {
    double groups = 0, largest = 0, grouped = 0, share = 0, passes = 0, searches = 0, form = 0;
    double collisions = 0, windows_with_events = 0, across = 0, biggest = 0;
    double seeds = 0, seeded = 0, uncovered = 0, differ = 0;  // the seeded formation
};

// The seeded formation of the same window: its CPU time (the seeds' apart:
// the engine's predictions at a kick find them), and whether its groups
// are the full formation's.
void seeded(const probe::State& st, double tau, const gg::parallel::NeighbourList& near, double fastest,
            const gg::parallel::WindowGroups& full, gg::parallel::SeededGrouper& grouper, Sums& s) {
    const gg::parallel::WindowDisks d = st.disks();
    double t0 = cpu_seconds();
    const std::vector<gg::parallel::Seed> seeds = gg::parallel::free_flight_seeds(d, tau, near);
    s.seeds += cpu_seconds() - t0;
    t0 = cpu_seconds();
    const gg::parallel::SparseGroups g = grouper.form(d, tau, seeds, near, fastest);
    s.seeded += cpu_seconds() - t0;
    if (!g.covered) {
        s.uncovered += 1;
        return;
    }
    int32_t multi = 0;
    for (int32_t size : full.group_size) multi += size > 1;
    s.differ += multi != g.groups() || full.largest() != std::max(1, g.largest());
}

void advance(gg_sim* sim, double t) {
    const gg_status s = gg_sim_advance_until(sim, t);
    if (s != GG_OK) {
        std::fprintf(stderr, "gg_bench_groups: advance failed: %s\n", gg_sim_last_error(sim));
        std::exit(1);
    }
}

// One period from just after kick k: groups of each window length, the
// period's events, then across kick k + 1. Adds to sums; returns the
// period's event and kick CPU times.
void one_period(gg_sim* sim, int64_t k, Sums (&sums)[kWindowsLengths], double& t_events, double& t_kick,
                double& t_near, gg::parallel::SeededGrouper& grouper) {
    probe::State st;
    if (!probe::read_state(sim, st)) std::exit(1);
    double fastest = 0.0;
    for (const gg::Vec& v : st.v) fastest = std::max(fastest, std::sqrt(norm2(v)));
    // The engine's near list stands in: every pair within 8 times the
    // fastest disk's travel over a period.
    const double t_list = cpu_seconds();
    const gg::parallel::NeighbourList near = gg::parallel::neighbours_within(st.disks(), 8.0 * fastest * kT);
    t_near += cpu_seconds() - t_list;
    gg::parallel::WindowGroups g[kWindowsLengths];
    for (int f = 0; f < kWindowsLengths; ++f) {
        const double tau = kFractions[f] * kT - 2 * kDelta;
        const double t0 = cpu_seconds();
        g[f] = gg::parallel::form_window_groups(st.disks(), tau);
        sums[f].form += cpu_seconds() - t0;
        seeded(st, tau, near, fastest, g[f], grouper, sums[f]);
    }
    probe::Log log;
    gg_observer_id id = 0;
    if (!probe::observe(sim, &log, &id)) std::exit(1);
    double t0 = cpu_seconds();
    advance(sim, static_cast<double>(k + 1) * kT - kDelta);
    t_events += cpu_seconds() - t0;
    gg_sim_remove_observer(sim, id);
    t0 = cpu_seconds();
    advance(sim, static_cast<double>(k + 1) * kT + kDelta);
    t_kick += cpu_seconds() - t0;
    const double start = static_cast<double>(k) * kT + kDelta;
    for (int f = 0; f < kWindowsLengths; ++f) {
        const probe::Attribution a = probe::attribute(log, g[f], start + kFractions[f] * kT - 2 * kDelta);
        Sums& s = sums[f];
        s.groups += g[f].groups();
        s.largest += g[f].largest();
        s.biggest = std::max(s.biggest, static_cast<double>(g[f].largest()));
        int64_t alone = 0;
        for (int32_t size : g[f].group_size) alone += size == 1;
        s.grouped += static_cast<double>(st.n - alone);
        s.passes += g[f].passes;
        s.searches += g[f].searches;
        s.collisions += static_cast<double>(a.collisions);
        s.across += static_cast<double>(a.across);
        if (a.collisions > 0) {
            s.share += static_cast<double>(a.most()) / static_cast<double>(a.collisions);
            s.windows_with_events += 1;
        }
    }
}

// This core's copy bandwidth, bytes per second (read + write), over 256 MiB.
double copy_bandwidth() {
    const size_t bytes = size_t{256} << 20;
    std::vector<char> a(bytes, 1), b(bytes, 0);
    double best = 0.0;
    for (int r = 0; r < 3; ++r) {
        const double t0 = cpu_seconds();
        std::memcpy(b.data(), a.data(), bytes);
        best = std::max(best, 2.0 * static_cast<double>(bytes) / (cpu_seconds() - t0));
        a[static_cast<size_t>(r)] = b[bytes - 1 - static_cast<size_t>(r)];
    }
    return best;
}

double speedup(double t1, double form, double kick, double events, double share, double p, bool form_split) {
    const double tp = (form_split ? form / p : form) + kick / p + events * std::max(share, 1.0 / p);
    return t1 / tp;
}

void print_scene(const Scene& s, int64_t periods, const Sums (&sums)[kWindowsLengths], double t_events,
                 double t_kick, double t_near, double bandwidth) {
    const double n = static_cast<double>(s.n), P = static_cast<double>(periods);
    const double kick = t_kick / P, events = t_events / P, t1 = kick + events;
    const double need = 64.0 * n / kick;  // bytes per second the kick streams
    for (int f = 0; f < kWindowsLengths; ++f) {
        const Sums& x = sums[f];
        const double form = x.seeded / P / kFractions[f];  // per period: the seeded formation, as the engine would
        const double share = x.windows_with_events > 0 ? x.share / x.windows_with_events : 0.0;
        std::printf("%s\t%lld\t%g\t%.3g\t%.4g\t%.4g\t%.3g\t%.3g\t%.3g\t%.2f\t%.2f\t%.3g\t%.3g\t%.3g\t%.3g\t%.3g"
                    "\t%.3g\t%.3g\t%g\t%g",
                    s.name.c_str(), static_cast<long long>(s.n), kFractions[f], x.collisions / P, x.groups / P / n,
                    x.largest / P, x.biggest / n, x.grouped / P / n, share, x.passes / P, x.searches / P,
                    1e9 * x.form / P / n, 1e9 * x.seeded / P / n, 1e9 * x.seeds / P / n, 1e9 * t_near / P / n,
                    1e9 * form / n, 1e9 * kick / n, 1e9 * events / n, x.uncovered, x.differ);
        for (double p : {2.0, 16.0, 64.0}) std::printf("\t%.2f", speedup(t1, form, kick, events, share, p, false));
        for (double p : {2.0, 16.0, 64.0}) std::printf("\t%.2f", speedup(t1, form, kick, events, share, p, true));
        std::printf("\t%.2g\t%.3g\t%.0f\n", x.across, need / 1e9, bandwidth / 1e9);
    }
    std::fflush(stdout);
}

void run_scene(const Scene& s, double bandwidth) {
    gg_sim* sim = create(s);
    const double n = static_cast<double>(s.n);
    // Warm-up: 2 time units, at most 2e8 disk-kicks (as gg_bench's driven cases).
    const auto warm = static_cast<int64_t>(std::min(2.0, 2e8 / n * kT) / kT);
    advance(sim, static_cast<double>(warm) * kT + kDelta);
    const int64_t periods = std::max<int64_t>(4, static_cast<int64_t>(4e6 / n));
    Sums sums[kWindowsLengths];
    double t_events = 0.0, t_kick = 0.0, t_near = 0.0;
    gg::parallel::SeededGrouper grouper;
    for (int64_t k = warm; k < warm + periods; ++k) one_period(sim, k, sums, t_events, t_kick, t_near, grouper);
    gg_sim_destroy(sim);
    print_scene(s, periods, sums, t_events, t_kick, t_near, bandwidth);
}

Scene scene_named(const std::string& name) {
    long long n = 0;
    double x = 0.0;
    if (std::sscanf(name.c_str(), "wide-%lld", &n) == 1) return {name, n, true, 0.16, 0.001, 0.8};
    if (std::sscanf(name.c_str(), "unit-%lld", &n) == 1) return {name, n, false, 0.16, 0.001, 0.8};
    if (std::sscanf(name.c_str(), "dense-%lld-%lf", &n, &x) == 2) return {name, n, true, x, 0.001, 0.8};
    if (std::sscanf(name.c_str(), "dense-%lld", &n) == 1) return {name, n, true, 0.5, 0.001, 0.8};
    if (std::sscanf(name.c_str(), "hard-%lld-%lf", &n, &x) == 2) return {name, n, true, 0.16, x, 0.8};
    if (std::sscanf(name.c_str(), "sticky-%lld", &n) == 1) return {name, n, true, 0.3, 0.001, 0.1};
    std::fprintf(stderr, "gg_bench_groups: unknown scene %s\n", name.c_str());
    std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
    bool large = false;
    std::vector<std::string> names;
    for (int k = 1; k < argc; ++k) {
        if (!std::strcmp(argv[k], "--large")) large = true;
        else if (!std::strcmp(argv[k], "--scene") && k + 1 < argc) names.emplace_back(argv[++k]);
        else {
            std::fprintf(stderr, "usage: %s [--large] [--scene NAME]...\n", argv[0]);
            return 2;
        }
    }
    if (names.empty()) {
        for (const char* n : {"10000", "100000"}) {
            for (const char* kind : {"wide-", "unit-", "dense-", "sticky-"}) names.push_back(kind + std::string(n));
            names.push_back("hard-" + std::string(n) + "-0.01");
        }
        if (large) names.insert(names.end(), {"wide-1000000", "unit-1000000"});
    }
    const double bandwidth = copy_bandwidth();
    std::printf("# granulargas %s: groups of a window (bench/bench_groups.cpp), CPU times of one thread\n",
                gg_version_string());
    std::printf("scene\tN\ttau/T\tcollisions_per_window\tgroups_per_disk\tlargest_mean\tlargest_max_share"
                "\tgrouped_share\tlargest_event_share\tpasses\tsearches\tfull_form_ns_per_disk\tseeded_form_ns_per_disk"
                "\tseeds_ns_per_disk\tnear_list_ns_per_disk\tseeded_form_ns_per_disk_per_period"
                "\tkick_ns_per_disk\tevents_ns_per_disk_per_period\tuncovered\tdiffer\tS2\tS16\tS64\tS2_form_split\tS16_form_split"
                "\tS64_form_split\tacross\tkick_GB_per_s\tcopy_GB_per_s\n");
    for (const std::string& name : names) run_scene(scene_named(name), bandwidth);
    return 0;
}
