// SPDX-License-Identifier: GPL-3.0-or-later
#include "base/distribute.hpp"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>
#include <utility>

#ifdef GG_WITH_MPI
#include <mpi.h>
#endif

#include "base/pool.hpp"
#include "base/interrupt.hpp"

namespace ggp {

namespace {

// Rank-count of the launcher, or 1 when not started by mpirun.
int launched_ranks() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
        if (const char* s = std::getenv(v)) return std::max(1, std::atoi(s));
    return std::getenv("PMIX_RANK") ? 2 : 1;
}

// Results of local workers, collected for the thread that talks to MPI.
struct Inbox {
    std::mutex mu;
    std::vector<std::pair<size_t, std::string>> items;
    void put(size_t i, std::string s) {
        std::lock_guard<std::mutex> l(mu);
        items.emplace_back(i, std::move(s));
    }
    std::vector<std::pair<size_t, std::string>> take() {
        std::lock_guard<std::mutex> l(mu);
        std::vector<std::pair<size_t, std::string>> out;
        out.swap(items);
        return out;
    }
};

void submit(ThreadPool& pool, Inbox& inbox, const std::function<std::string(size_t)>& work, size_t i) {
    pool.submit([&pool, &inbox, &work, i] {
        (void)pool;
        std::string r = g_interrupt.load() ? std::string() : work(i);
        inbox.put(i, std::move(r));
    });
}

void run_local(const std::vector<size_t>& todo, int threads, const std::function<std::string(size_t)>& work,
               const std::function<void(size_t, const std::string&)>& on_result, const std::function<void()>& tick) {
    Inbox inbox;
    ThreadPool pool(threads);
    for (size_t i : todo) submit(pool, inbox, work, i);
    for (;;) {
        const bool idle = pool.wait_idle(0.2);
        for (auto& [i, r] : inbox.take()) on_result(i, r);
        tick();
        if (idle) break;
    }
}

#ifdef GG_WITH_MPI
enum Tag { kRequest = 1, kTask = 2, kResult = 3, kDone = 4 };

void send_result(size_t i, const std::string& r) {
    std::string msg = std::to_string(i) + "\n" + r;
    MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
}

std::pair<size_t, std::string> recv_result(const MPI_Status& st) {
    int n = 0;
    MPI_Get_count(&st, MPI_CHAR, &n);
    std::string msg(static_cast<size_t>(n), '\0');
    MPI_Recv(msg.data(), n, MPI_CHAR, st.MPI_SOURCE, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const size_t nl = msg.find('\n');
    return {static_cast<size_t>(std::stoull(msg.substr(0, nl))), msg.substr(nl + 1)};
}

using Work = std::function<std::string(size_t)>;
using OnResult = std::function<void(size_t, const std::string&)>;

// One message from another rank: a request for a task (answered with the
// next one, or -1), a result, or a rank that is done. False when none waits.
bool serve_one(const std::vector<size_t>& todo, size_t& next, int& done_ranks, const OnResult& on_result) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) return false;
    if (st.MPI_TAG == kRequest) {
        int64_t dummy = 0;
        MPI_Recv(&dummy, 1, MPI_INT64_T, st.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        int64_t task = -1;
        if (next < todo.size() && !g_interrupt.load()) task = static_cast<int64_t>(todo[next++]);
        MPI_Send(&task, 1, MPI_INT64_T, st.MPI_SOURCE, kTask, MPI_COMM_WORLD);
    } else if (st.MPI_TAG == kResult) {
        auto [i, r] = recv_result(st);
        on_result(i, r);
    } else if (st.MPI_TAG == kDone) {
        int64_t dummy = 0;
        MPI_Recv(&dummy, 1, MPI_INT64_T, st.MPI_SOURCE, kDone, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        ++done_ranks;
    }
    return true;
}

// Rank 0: hands out the tasks, to its own threads and to the other ranks,
// and collects every result.
void coordinate(const MpiSession& mpi, const std::vector<size_t>& todo, int threads, const Work& work,
                const OnResult& on_result, const std::function<void()>& tick) {
    Inbox inbox;
    ThreadPool pool(threads);
    auto last_tick = std::chrono::steady_clock::now();
    size_t next = 0;
    int done_ranks = 0;
    for (;;) {
        bool busy = false;
        while (static_cast<int>(pool.pending()) < threads && next < todo.size() && !g_interrupt.load()) {
            submit(pool, inbox, work, todo[next++]);
            busy = true;
        }
        busy = serve_one(todo, next, done_ranks, on_result) || busy;
        for (auto& [i, r] : inbox.take()) {
            on_result(i, r);
            busy = true;
        }
        if (std::chrono::steady_clock::now() - last_tick > std::chrono::milliseconds(200)) {
            tick();
            last_tick = std::chrono::steady_clock::now();
        }
        const bool no_more = next >= todo.size() || g_interrupt.load();
        if (no_more && pool.pending() == 0 && done_ranks == mpi.size() - 1) {
            for (auto& [i, r] : inbox.take()) on_result(i, r);
            break;
        }
        if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    tick();
}

// Another rank: asks rank 0 for tasks while a thread is free, sends back
// each result, and says when it is done.
void serve(int threads, const Work& work) {
    Inbox inbox;
    ThreadPool pool(threads);
    int outstanding = 0;
    bool no_more = false;
    for (;;) {
        bool busy = false;
        const int in_flight = static_cast<int>(pool.pending());
        if (!no_more && !g_interrupt.load() && in_flight + outstanding < threads) {
            int64_t dummy = 0;
            MPI_Send(&dummy, 1, MPI_INT64_T, 0, kRequest, MPI_COMM_WORLD);
            ++outstanding;
            busy = true;
        }
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(0, kTask, MPI_COMM_WORLD, &flag, &st);
        if (flag) {
            int64_t task = -1;
            MPI_Recv(&task, 1, MPI_INT64_T, 0, kTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            --outstanding;
            busy = true;
            if (task < 0) no_more = true;
            else submit(pool, inbox, work, static_cast<size_t>(task));
        }
        for (auto& [i, r] : inbox.take()) {
            send_result(i, r);
            busy = true;
        }
        if ((no_more || g_interrupt.load()) && outstanding == 0 && pool.pending() == 0) {
            for (auto& [i, r] : inbox.take()) send_result(i, r);
            int64_t dummy = 0;
            MPI_Send(&dummy, 1, MPI_INT64_T, 0, kDone, MPI_COMM_WORLD);
            break;
        }
        if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
}

void run_mpi(const MpiSession& mpi, const std::vector<size_t>& todo, int threads, const Work& work,
             const OnResult& on_result, const std::function<void()>& tick) {
    if (mpi.coordinator())
        coordinate(mpi, todo, threads, work, on_result, tick);
    else
        serve(threads, work);
}
#endif

}  // namespace

bool MpiSession::built_with_mpi() {
#ifdef GG_WITH_MPI
    return true;
#else
    return false;
#endif
}

MpiSession::MpiSession(int* argc, char*** argv) {
    const int ranks = launched_ranks();
#ifdef GG_WITH_MPI
    if (ranks > 1) {
        int provided = 0;
        MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
        active_ = true;
    }
#else
    (void)argc;
    (void)argv;
    if (ranks > 1)
        problem_ = "started by mpirun with " + std::to_string(ranks) +
                   " ranks, but this granulargas was built without MPI (cmake -DGG_WITH_MPI=ON); "
                   "each rank would run the whole sweep";
#endif
}

MpiSession::~MpiSession() {
#ifdef GG_WITH_MPI
    if (active_) MPI_Finalize();
#endif
}

void run_tasks(const MpiSession& mpi, const std::vector<size_t>& todo, int threads,
               const std::function<std::string(size_t)>& work,
               const std::function<void(size_t, const std::string&)>& on_result, const std::function<void()>& tick) {
#ifdef GG_WITH_MPI
    if (mpi.size() > 1) {
        run_mpi(mpi, todo, threads, work, on_result, tick);
        return;
    }
#else
    (void)mpi;
#endif
    run_local(todo, threads, work, on_result, tick);
}

}  // namespace ggp
