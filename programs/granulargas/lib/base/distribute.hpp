// SPDX-License-Identifier: GPL-3.0-or-later
// Independent tasks over the worker threads of this process and, when the
// program runs under mpirun (and was built with MPI), over every rank: rank
// 0 hands out task indices one at a time to whichever thread is free, so
// long and short runs balance; results come back to rank 0 as text.
// Which thread or rank ran a task never changes its result.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace ggp {

// MPI when started by mpirun: initialised here, finalised at destruction.
class MpiSession {
public:
    MpiSession(int* argc, char*** argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    int rank() const { return rank_; }
    int size() const { return size_; }
    bool coordinator() const { return rank_ == 0; }
    // Non-empty when mpirun started several ranks but MPI is not built in.
    const std::string& problem() const { return problem_; }
    static bool built_with_mpi();

private:
    int rank_ = 0, size_ = 1;
    bool active_ = false;
    std::string problem_;
};

// Runs work(i) for every i of `todo` (read on rank 0 only; other ranks ask
// it). on_result(i, text) is called on rank 0's calling thread for every
// finished task; tick() about five times a second there (progress). A
// work() that returns "" did not run (interrupted before it started).
void run_tasks(const MpiSession& mpi, const std::vector<size_t>& todo, int threads,
               const std::function<std::string(size_t)>& work,
               const std::function<void(size_t, const std::string&)>& on_result, const std::function<void()>& tick);

}  // namespace ggp
