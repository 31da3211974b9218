// SPDX-License-Identifier: GPL-3.0-or-later
// The kick's passes over the disks split over a pool of threads, each
// giving the one-thread pass's bits (docs/parallel.md, "The threaded
// engine"):
// - the uniform kick over ranges of disks that start at multiples of
//   kKickLanes, each range's four lanes jumped ahead to where the serial
//   pass has them (rng/xoshiro_jump.hpp); the first range sums as the serial
//   pass does, the others store their gains, and the serial pass's running
//   sums are then continued over them in slot order, range after range,
//   each by its own task (a sum of rounded terms depends on its order, and
//   the serial order is the one the paper's scenes have always had); then,
//   in the same run of the pool, the removal of the mean velocity;
// - the removal of the mean velocity alone (after any other kick: Gaussian
//   increments, or several kinds of disk), disk by disk;
// - the near list's pair scan after a kick: each range of pairs collects the
//   pairs that meet before the horizon, and one thread enters them in pair
//   order, exactly as the serial scan would;
// - a new near list's search for pairs, over rows of bins
//   (NearList::build), its pairs concatenated in row order.
// The events between kicks run by independent groups (engine_groups.cpp).
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>

#include "collision/contact_time.hpp"
#include "engine/engine.hpp"
#include "engine/engine_threads.hpp"
#include "engine/kick_pass.hpp"

namespace gg {

namespace {

// A pass may split only where each task gets at least this many disks (or
// listed pairs, about 0.6 per disk in the Fig. 1 regime): below, waking the
// pool and moving the disks between the cores' caches cost more than the
// pass saves. Measured (docs/parallel.md, "Where two threads pay"): with
// every pass split, two threads ran 0.16, 0.30, 0.59 and 0.81 times as fast
// as one at N = 10^4, 3 x 10^4, 10^5 and 3 x 10^5, and 1.28 times at 10^6
// (medians of 5 blocks, this shared machine); by the CPU critical path, as
// on two dedicated cores, 0.42, 0.81, 0.99, 1.03 and 1.29. Above it the
// passes split where timing says they are faster (SplitTuner).
constexpr int32_t kMinDisksPerTask = 1 << 15;

// GRANULARGAS_SPLIT_THRESHOLD, read once as the library loads: a whole
// number of disks per thread in [0, 2^30] from which every pool's passes
// split, untuned (set_default_split_threshold for hosts that cannot call
// it: the bindings' tests, so that their 1-against-2-thread comparisons
// split at test sizes). Anything else leaves the library's own threshold.
struct SplitDefault {
    int32_t min_disks;
    bool tuned;
};
SplitDefault split_default_from_environment() {
    const char* s = std::getenv("GRANULARGAS_SPLIT_THRESHOLD");
    if (!s || *s < '0' || *s > '9') return {kMinDisksPerTask, true};
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(s, &end, 10);
    if (errno != 0 || *end != '\0' || v > (1LL << 30)) return {kMinDisksPerTask, true};
    return {static_cast<int32_t>(v), false};
}
const SplitDefault kSplitDefault = split_default_from_environment();
std::atomic<int32_t> default_min_disks{kSplitDefault.min_disks};
std::atomic<bool> default_tuned{kSplitDefault.tuned};

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace


Engine::Threads::Threads(int32_t n, bool split)
    : pool(n), min_disks(split ? 0 : default_min_disks.load()), tuned(!split && default_tuned.load()) {}

void Engine::ThreadsDeleter::operator()(Threads* t) const { delete t; }

void Engine::set_threads(int32_t threads, bool split) {
    if (threads <= 1 && !split) {
        threads_.reset();
        return;
    }
    threads_.reset(new Threads(std::max(threads, 1), split));
}

int32_t Engine::threads() const { return threads_ ? threads_->pool.size() : 1; }

void Engine::set_split_threshold(int32_t disks_per_task) {
    if (!threads_) return;
    threads_->min_disks = std::max(disks_per_task, 0);
    threads_->tuned = false;
}

void Engine::set_default_split_threshold(int32_t disks_per_task) {
    default_min_disks.store(std::max(disks_per_task, 0));
    default_tuned.store(false);
}

// Whether this kick's passes split: above the threshold, and (tuned) in the
// mode the tuner gives this kick. The tuner is given whole periods, kick to
// kick (the window's events, by groups where the passes split, included),
// so that it judges what the mode costs in all: the period the last kick
// opened ends here.
void Engine::begin_kick_passes() {
    Threads& th = *threads_;
    const Clock::time_point start = Clock::now();
    if (th.timing) th.tuner.record(std::chrono::duration<double>(start - th.kick_start).count());
    const bool above = int64_t{params_.n} >= int64_t{th.min_disks} * th.pool.size();
    th.timing = above && th.tuned && th.pool.size() > 1;
    th.split_now = above && (!th.timing || th.tuner.split());
    th.groups_now = above && (!th.timing || th.tuner.groups());
    th.kick_start = start;
}

// A run that returns leaves its last period untimed: the host's time
// between runs is not the mode's.
void Engine::end_timed_period() {
    if (threads_) threads_->timing = false;
}

Engine::PhaseTimes Engine::phase_times() const {
    if (!threads_) return PhaseTimes{};
    PhaseTimes t = threads_->times;
    t.critical_cpu = threads_->pool.critical_seconds();
    t.caller_cpu = threads_->pool.caller_seconds();
    t.runs = threads_->pool.runs();
    t.wakeups = threads_->pool.wakeups();
    t.trials = threads_->tuner.trials();
    t.trials_split = threads_->tuner.chosen();
    t.trials_groups = threads_->tuner.chosen_groups();
    return t;
}

bool Engine::split_kick() const { return threads_->split_now; }

// The uniform kick over ranges, in one run of the pool; returns what
// kick_all returns. Range 0 sums as the serial pass does; every later range
// stores its gains, and its own task continues the running sums over them
// once the chain has passed the ranges before it (on data in its own
// core's caches, in slot order: the serial sums). With remove_mean (the
// plain gas's centre of mass removed: apply_kick) every task then takes the
// mean, plain_mean of the whole chain's sums, from its own range's disks.
double Engine::kick_split(Vec& vsum, double& fastest2, bool remove_mean) {
    Threads& th = *threads_;
    const int32_t tasks = th.pool.size(), n = params_.n;
    if (th.chunk_n != n) {
        // Ranges of whole groups of four; every range but the last full
        // (the last may be short, or empty for a few disks on many tasks).
        th.chunk = ((n + tasks - 1) / tasks + kKickLanes - 1) / kKickLanes * kKickLanes;
        th.jump = std::make_unique<XoshiroJump>(static_cast<uint64_t>(th.chunk / kKickLanes) * 2);
        th.terms.assign(2 * static_cast<size_t>(n), 0.0);
        th.fastest.assign(static_cast<size_t>(tasks), 0.0);
        th.chunk_n = n;
    }
    const int32_t chunk = th.chunk;
    const auto begin = [&](int t) { return std::min(n, t * chunk); };
    const double dt = now_ - epoch_;
    Xoshiro256pp* const gens[kKickLanes] = {&rng_.kicks, &rng_.kick_lanes[0], &rng_.kick_lanes[1],
                                            &rng_.kick_lanes[2]};
    std::vector<XoshiroLanes> lanes(static_cast<size_t>(tasks), XoshiroLanes(gens));
    for (int t = 1; t < tasks; ++t) {
        uint64_t (&w)[4][kKickLanes] = lanes[static_cast<size_t>(t)].words();
        const uint64_t (&prev)[4][kKickLanes] = lanes[static_cast<size_t>(t - 1)].words();
        for (int l = 0; l < kKickLanes; ++l) {
            const XoshiroJump::State s = th.jump->apply({prev[0][l], prev[1][l], prev[2][l], prev[3][l]});
            for (int k = 0; k < 4; ++k) w[k][l] = s[static_cast<size_t>(k)];
        }
    }
    double* const disks = motion_.data()->r.c.data();
    const double amplitude = params_.drive.amplitude;
    KickPartials p;                  // the chain's running sums, written by one task at a time
    std::atomic<int> reached{0};     // the ranges the chain has passed
    const Clock::time_point t0 = Clock::now();
    Clock::time_point own = t0, chained = t0;  // task 0's range kicked; the chain's end
    th.pool.run([&](int t) {
        const int32_t b = begin(t), e = begin(t + 1);
        XoshiroLanes& lane = lanes[static_cast<size_t>(t)];
        if (t == 0) {
            kick_pass_uniform_partial(disks, e, dt, amplitude, lane, p);
            own = Clock::now();
        } else {
            double* const terms = th.terms.data() + 2 * static_cast<int64_t>(b);
            double& f = th.fastest[static_cast<size_t>(t)];
            kick_pass_uniform_terms(disks + 4 * static_cast<int64_t>(b), e - b, dt, amplitude, lane, terms, f);
            ThreadPool::wait_until(reached, t);
            kick_sums_continue(disks, th.terms.data(), b, e, p);
            p.fastest2 = p.fastest2 < f ? f : p.fastest2;
        }
        reached.store(t + 1, std::memory_order_release);
        if (!remove_mean) return;
        ThreadPool::wait_until(reached, tasks);
        if (t == 0) chained = Clock::now();
        KickSums sums;
        kick_sums(p, sums);
        const Vec mean = plain_mean(Vec{sums.vsum[0], sums.vsum[1]});
        for (int32_t k = b; k < e; ++k) motion_[static_cast<size_t>(k)].v -= mean;
    });
    const Clock::time_point t1 = Clock::now();
    th.times.kick += std::chrono::duration<double>(own - t0).count();
    if (remove_mean) {
        th.times.sums += std::chrono::duration<double>(chained - own).count();
        th.times.mean += std::chrono::duration<double>(t1 - chained).count();
    } else {
        th.times.sums += std::chrono::duration<double>(t1 - own).count();
    }
    ++th.times.kicks;
    // The lanes of the range with the last disk (ranges past it, empty when
    // a pool of many splits a few disks, were jumped past the end).
    lanes[static_cast<size_t>((n - 1) / chunk)].store(gens);
    epoch_ = now_;
    KickSums sums;
    kick_sums(p, sums);
    vsum[0] = sums.vsum[0];
    vsum[1] = sums.vsum[1];
    fastest2 = sums.fastest2;
    return sums.gain[0] + sums.gain[1];
}

// v -= mean for every disk (the epoch is now_), over the pool's ranges of
// disks (the kick's passes split: apply_kick removes it inline otherwise).
void Engine::subtract_mean(const Vec& mean) {
    const Clock::time_point t0 = Clock::now();
    for_ranges(&threads_->pool, params_.n, [&](int64_t b, int64_t e) {
        for (int64_t k = b; k < e; ++k) motion_[static_cast<size_t>(k)].v -= mean;
    });
    threads_->times.mean += since(t0);
}

// The pool for a near list's build, or null where the disks are too few.
ThreadPool* Engine::list_pool() { return split_kick() ? &threads_->pool : nullptr; }

bool Engine::split_scan() const {
    const size_t min_pairs = static_cast<size_t>(threads_->min_disks) / 2;
    return threads_->split_now && near_.pairs().size() >= min_pairs * static_cast<size_t>(threads_->pool.size());
}

// predict_window_listed_of's scan of the near list, over ranges of pairs;
// the meetings are then noted in pair order (note_pair, the serial scan's
// order) and filed.
template <bool Sized>
void Engine::scan_listed_split(double t, double horizon, double reach2) {
    Threads& th = *threads_;
    const int tasks = th.pool.size();
    th.hits.resize(static_cast<size_t>(tasks));
    const std::vector<NearList::Pair>& pairs = near_.pairs();
    const size_t count = pairs.size();
    Clock::time_point t0 = Clock::now();
    th.pool.run([&](int task) {
        std::vector<PairMeeting>& hits = th.hits[static_cast<size_t>(task)];
        hits.clear();
        const size_t b = count * static_cast<size_t>(task) / static_cast<size_t>(tasks);
        const size_t e = count * static_cast<size_t>(task + 1) / static_cast<size_t>(tasks);
        const Motion* m = motion_.data();
        const Vec* image = near_.images().data();
        scan_pairs_ahead(pairs.data(), m, b, e, count, [&](size_t k) GG_ALWAYS_INLINE_LAMBDA {
            const NearList::Pair& q = pairs[k];
            const Motion& a = m[q.i];
            const Motion& o = m[q.j];
            const Vec dr = o.r + image[k] - a.r;
            const double c = norm2(dr) - contact2<Sized>(q.i, q.j);
            const double closing = -dot(dr, o.v - a.v);
            if (c > closing * reach2) return;
            const double tc = t + contact_time(dr, a.v, o.v, contact2<Sized>(q.i, q.j));
            if (tc < horizon) hits.push_back(PairMeeting{q.i, q.j, tc});
        });
    });
    th.times.scan += since(t0);
    ++th.times.scans;
    t0 = Clock::now();
    for (const std::vector<PairMeeting>& hits : th.hits) note_meetings(hits.data(), hits.size());
    th.times.merge += since(t0);
    if (!defer_filing_) file_with_event();
}

template void Engine::scan_listed_split<true>(double, double, double);
template void Engine::scan_listed_split<false>(double, double, double);

void Engine::plan_window_timed(double speed, double span) {
    const Clock::time_point t0 = Clock::now();
    plan_window(speed, span);
    threads_->times.list += since(t0);
}

void Engine::file_with_event() { file_listed(with_event_); }

// Files the disks a listed kick's predictions gave an event.
void Engine::file_listed(const std::vector<int32_t>& with_event) {
    const Clock::time_point t0 = Clock::now();
    calendar_.clear();
    for (const int32_t i : with_event) calendar_.set(i, pending_[i].time());
    threads_->times.filing += since(t0);
}

}  // namespace gg
