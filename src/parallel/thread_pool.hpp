// SPDX-License-Identifier: GPL-3.0-or-later
// A small persistent pool of threads for the engine's passes over the disks
// (engine/engine_threads.cpp): run(f) calls f(0) .. f(size() - 1) at once,
// f(0) on the calling thread, and returns when all have returned. The work a
// task does must not depend on which thread runs it, so that the results are
// the same for every pool size. Every task of a run runs at once, each on
// its own thread, so a task may wait (wait_until) for what other tasks of
// the same run publish, as long as no task waits for one that waits for it
// before publishing (the split kick's chain: task t waits for t - 1's sums,
// then every task for the last's).
//
// Between runs a worker spins for a short while (kSpin) before it sleeps on
// a condition variable, and so does the caller waiting for the workers: the
// engine runs a few passes per kick, tens of microseconds apart, and waking
// a sleeping thread costs about 20 microseconds on this machine (measured:
// docs/parallel.md), as much as a pass over 10^4 disks.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace gg {

class ThreadPool {
public:
    // How long a thread spins for the next run (a worker) or for the
    // workers (the caller) before it sleeps.
    static constexpr std::chrono::microseconds kSpin{50};

    // `size` tasks per run (>= 1): size - 1 worker threads are started.
    explicit ThreadPool(int size);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return size_; }
    // Calls task(t) for t in [0, size()), task 0 on this thread; returns when
    // every call has returned. Not reentrant; tasks must not throw.
    void run(const std::function<void(int)>& task);
    // Within a run: returns once `count` is at least `value` (an acquire
    // load), spinning, then yielding the core. Only for what tasks publish
    // before they wait themselves (above): a cycle of waits never returns.
    static void wait_until(const std::atomic<int>& count, int value);

    // CPU seconds (each thread's own clock) summed over the runs so far: of
    // the slowest task of each run (the runs' critical path on dedicated
    // cores), and of task 0 (the calling thread's share).
    double critical_seconds() const { return critical_; }
    double caller_seconds() const { return caller_; }
    // The runs so far, and how many of them found some worker asleep.
    int64_t runs() const { return runs_; }
    int64_t wakeups() const { return wakeups_; }

private:
    void work(int t);
    static double thread_cpu();

    int size_;
    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable start_, done_;
    const std::function<void(int)>* task_ = nullptr;
    std::atomic<uint64_t> generation_{0};  // runs started (written under mutex_)
    std::atomic<int> running_{0};          // workers still in the current run
    int sleepers_ = 0;                     // workers waiting on start_ (under mutex_)
    bool stop_ = false;                    // under mutex_
    std::vector<double> cpu_;  // each task's CPU seconds in the current run
    double critical_ = 0.0, caller_ = 0.0;
    int64_t runs_ = 0, wakeups_ = 0;
};

// f(b, e) over [0, count) split into the pool's tasks' ranges, task t's
// [count t / T, count (t + 1) / T), in one run; or f(0, count) on this
// thread where pool is null. Each range's work must not depend on the
// others' (they run at once).
template <class F>
void for_ranges(ThreadPool* pool, int64_t count, F&& f) {
    if (!pool) {
        f(int64_t{0}, count);
        return;
    }
    const int64_t tasks = pool->size();
    pool->run([&](int t) { f(count * t / tasks, count * (t + 1) / tasks); });
}

}  // namespace gg
