// SPDX-License-Identifier: GPL-3.0-or-later
// Work on all cores: a fixed set of worker threads, each running one task
// (one simulation handle) at a time, and a terminal progress line.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace ggp {

// Threads to use: `requested` if > 0, else every core (or, under MPI, the
// cores of this node divided by the ranks on it).
int default_threads(int requested);

class ThreadPool {
public:
    explicit ThreadPool(int threads);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    void submit(std::function<void()> task);
    // Tasks queued or running.
    size_t pending() const;
    int threads() const { return static_cast<int>(workers_.size()); }
    // Waits until every submitted task has finished (or the timeout passed);
    // true when idle.
    bool wait_idle(double timeout_seconds);

private:
    void loop();
    mutable std::mutex mu_;
    std::condition_variable cv_, idle_cv_;
    std::deque<std::function<void()>> queue_;
    size_t running_ = 0;
    bool stop_ = false;
    std::vector<std::thread> workers_;
};

// One line on a terminal, rewritten in place (stderr); nothing otherwise.
class ProgressLine {
public:
    explicit ProgressLine(bool enabled);
    ~ProgressLine();
    bool enabled() const { return enabled_; }
    void show(const std::string& text);
    void clear();

private:
    bool enabled_;
    bool shown_ = false;
};

// "1:02:03", "4:05", "12 s".
std::string format_duration(double seconds);

}  // namespace ggp
