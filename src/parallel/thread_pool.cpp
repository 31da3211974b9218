// SPDX-License-Identifier: GPL-3.0-or-later
#include "parallel/thread_pool.hpp"

#include <time.h>

#include <algorithm>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace gg {

namespace {

void relax() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#else
    std::this_thread::yield();
#endif
}

// Spins until done() or kSpin has passed; whether done() became true.
template <class Done>
bool spin_until(Done&& done) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point until = Clock::now() + ThreadPool::kSpin;
    for (;;) {
        for (int k = 0; k < 64; ++k) {
            if (done()) return true;
            relax();
        }
        if (Clock::now() >= until) return done();
    }
}

}  // namespace

void ThreadPool::wait_until(const std::atomic<int>& count, int value) {
    for (int k = 0; count.load(std::memory_order_acquire) < value; ++k) {
        if (k < (1 << 16))
            relax();
        else
            std::this_thread::yield();  // the task waited for has no core of its own
    }
}

double ThreadPool::thread_cpu() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

ThreadPool::ThreadPool(int size) : size_(size < 1 ? 1 : size), cpu_(static_cast<size_t>(size_), 0.0) {
    workers_.reserve(static_cast<size_t>(size_ - 1));
    for (int t = 1; t < size_; ++t) workers_.emplace_back([this, t] { work(t); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    start_.notify_all();
    for (std::thread& w : workers_) w.join();
}

// The workers spinning see the new generation at once; those asleep are
// woken. A worker reads task_ after it sees the generation (release and
// acquire), and its cpu_ entry is read after its decrement of running_.
void ThreadPool::run(const std::function<void(int)>& task) {
    ++runs_;
    if (size_ > 1) {
        bool asleep;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            task_ = &task;
            running_.store(size_ - 1, std::memory_order_relaxed);
            generation_.fetch_add(1, std::memory_order_release);
            asleep = sleepers_ > 0;
        }
        if (asleep) {
            ++wakeups_;
            start_.notify_all();
        }
    }
    const double c0 = thread_cpu();
    task(0);
    cpu_[0] = thread_cpu() - c0;
    caller_ += cpu_[0];
    if (size_ > 1) {
        const auto finished = [this] { return running_.load(std::memory_order_acquire) == 0; };
        if (!spin_until(finished)) {
            std::unique_lock<std::mutex> lock(mutex_);
            done_.wait(lock, finished);
        }
        task_ = nullptr;
    }
    critical_ += *std::max_element(cpu_.begin(), cpu_.end());
}

void ThreadPool::work(int t) {
    uint64_t seen = 0;
    for (;;) {
        const auto started = [&] { return generation_.load(std::memory_order_acquire) != seen; };
        if (!spin_until(started)) {
            std::unique_lock<std::mutex> lock(mutex_);
            ++sleepers_;
            start_.wait(lock, [&] { return stop_ || started(); });
            --sleepers_;
            if (stop_) return;
        }
        seen = generation_.load(std::memory_order_acquire);
        const std::function<void(int)>* task = task_;
        const double c0 = thread_cpu();
        (*task)(t);
        cpu_[static_cast<size_t>(t)] = thread_cpu() - c0;
        // The last worker out wakes the caller if it sleeps; under the mutex,
        // so that a caller between its test and its wait is not missed.
        if (running_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
            std::lock_guard<std::mutex> lock(mutex_);
            done_.notify_one();
        }
    }
}

}  // namespace gg
