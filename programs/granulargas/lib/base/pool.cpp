// SPDX-License-Identifier: GPL-3.0-or-later
#include "base/pool.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sys/ioctl.h>
#include <unistd.h>

namespace ggp {

int default_threads(int requested) {
    if (requested > 0) return requested;
    int cores = static_cast<int>(std::thread::hardware_concurrency());
    if (cores < 1) cores = 1;
    // Ranks started by mpirun on the same node share its cores.
    if (const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE")) {
        const int ranks = std::atoi(local);
        if (ranks > 1) cores = std::max(1, cores / ranks);
    }
    return cores;
}

ThreadPool::ThreadPool(int threads) {
    for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { loop(); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> l(mu_);
        stop_ = true;
    }
    cv_.notify_all();
    for (auto& t : workers_) t.join();
}

void ThreadPool::submit(std::function<void()> task) {
    {
        std::lock_guard<std::mutex> l(mu_);
        queue_.push_back(std::move(task));
    }
    cv_.notify_one();
}

size_t ThreadPool::pending() const {
    std::lock_guard<std::mutex> l(mu_);
    return queue_.size() + running_;
}

bool ThreadPool::wait_idle(double timeout_seconds) {
    std::unique_lock<std::mutex> l(mu_);
    return idle_cv_.wait_for(l, std::chrono::duration<double>(timeout_seconds),
                             [this] { return queue_.empty() && running_ == 0; });
}

void ThreadPool::loop() {
    for (;;) {
        std::function<void()> task;
        {
            std::unique_lock<std::mutex> l(mu_);
            cv_.wait(l, [this] { return stop_ || !queue_.empty(); });
            if (queue_.empty()) return;  // stopping
            task = std::move(queue_.front());
            queue_.pop_front();
            ++running_;
        }
        task();
        {
            std::lock_guard<std::mutex> l(mu_);
            --running_;
        }
        idle_cv_.notify_all();
    }
}

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)) {}
ProgressLine::~ProgressLine() { clear(); }

void ProgressLine::show(const std::string& text) {
    if (!enabled_) return;
    struct winsize w {};
    size_t width = 100;
    if (ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 10) width = w.ws_col - 1;
    const std::string line = text.size() > width ? text.substr(0, width) : text;
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
    std::fflush(stderr);
    shown_ = true;
}

void ProgressLine::clear() {
    if (!enabled_ || !shown_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
}

std::string format_duration(double s) {
    if (!std::isfinite(s) || s < 0) return "?";
    char buf[32];
    const long t = std::lround(s);
    if (t < 60) std::snprintf(buf, sizeof buf, "%ld s", t);
    else if (t < 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
    else std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    return buf;
}

}  // namespace ggp
