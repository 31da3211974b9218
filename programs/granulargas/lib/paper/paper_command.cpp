// SPDX-License-Identifier: GPL-3.0-or-later
#include "paper/paper.hpp"

#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "base/pool.hpp"

extern "C" {
// The job programs (programs/granulargas/paper/job_*.c): plain C hosts of
// the public API, one simulation each, key=value arguments, JSON on stdout.
int gg_job_policy_main(int argc, char** argv);
int gg_job_tg_main(int argc, char** argv);
int gg_job_relax_main(int argc, char** argv);
int gg_job_structure_main(int argc, char** argv);
int gg_job_tracers_main(int argc, char** argv);
int gg_job_correl_main(int argc, char** argv);
}

namespace fs = std::filesystem;

namespace ggp {
namespace {

const char* kPaperHelp = R"(Usage: granulargas paper [options]

Reproduces every figure of Peng & Ohta (Figs. 1-11, Fig. 6's 75 systems and
Fig. 2's restitution sweep included): runs the plan's simulations on all cores,
one process each (its CPU time measured on its own), then analyses them, draws
the figures and writes the reproduction report with a table of every headline
quantity: the paper's value, ours +- the error over independent seeds, kinetic
theory where it exists, and a verdict.

Options:
  -o, --output DIR   run folder (default: paper, or paper-quick with --quick);
                     jobs whose output exists there are not run again
  -j, --threads N    jobs at a time (default: all cores)
      --quick        the short plan (CI, about a minute of CPU): checks each
                     headline number against its stated band; exit 5 if one is outside
      --doc FILE     write the report to FILE (its figures beside it, in
                     FILE's stem as a folder), e.g. --doc docs/reproduction.md
      --no-report    run the jobs only
  -q, --quiet        no progress line
  -h, --help         this text

The plan and the analysis are share/granulargas/granulargas_paper.py (Debian's
/usr/bin/python3 with numpy and matplotlib). Energies are per disk with
the scene's mass; the paper's m is 2.

Exit status: 0 success; 1 a job or the analysis failed; 2 bad command line;
5 (--quick) a headline number outside its band.
)";

std::string self_exe() {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("granulargas") : p.string();
}

std::string paper_script() {
    if (const char* e = std::getenv("GRANULARGAS_PAPER_SCRIPT")) return e;
    const fs::path installed = fs::path(self_exe()).parent_path() / "../share/granulargas/granulargas_paper.py";
    std::error_code ec;
    if (fs::exists(installed, ec)) return installed.lexically_normal().string();
#ifdef GG_PAPER_SCRIPT_SOURCE
    if (fs::exists(GG_PAPER_SCRIPT_SOURCE, ec)) return GG_PAPER_SCRIPT_SOURCE;
#endif
    return "";
}

struct Job {
    std::string name;  // "campaign/run": its output is runs/<name>.json
    double cost = 0;   // CPU seconds expected (longest first)
    std::vector<std::string> argv;  // kind, key=value ...
};

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::string cur;
    std::istringstream in(s);
    while (std::getline(in, cur, sep))
        if (!cur.empty()) out.push_back(cur);
    return out;
}

// Runs argv with stdout to out_path, stderr to err_path; returns the exit
// code (-1: could not start) and the child's own CPU time (user + system).
int run_child(const std::vector<std::string>& argv, const std::string& out_path, const std::string& err_path,
              double& cpu) {
    cpu = 0;
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (out < 0 || err < 0) _exit(127);
        dup2(out, 1);
        dup2(err, 2);
        execv(args[0], args.data());
        _exit(127);
    }
    int status = 0;
    struct rusage ru;
    std::memset(&ru, 0, sizeof ru);
    if (wait4(pid, &status, 0, &ru) < 0) return -1;
    cpu = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

int cmd_paper_job(int argc, char** argv) {
    if (argc < 3) {
        std::cerr << "granulargas paper-job: usage: paper-job KIND key=value ...\n";
        return 2;
    }
    const std::string kind = argv[2];
    // The job programs read their arguments from argv[1] on.
    char** a = argv + 2;
    const int n = argc - 2;
    if (kind == "policy") return gg_job_policy_main(n, a);
    if (kind == "tg") return gg_job_tg_main(n, a);
    if (kind == "relax") return gg_job_relax_main(n, a);
    if (kind == "structure") return gg_job_structure_main(n, a);
    if (kind == "tracers") return gg_job_tracers_main(n, a);
    if (kind == "correl") return gg_job_correl_main(n, a);
    std::cerr << "granulargas paper-job: unknown kind '" << kind
              << "' (policy, tg, relax, structure, tracers, correl)\n";
    return 2;
}

int cmd_paper(int argc, char** argv) {
    bool quick = false, report = true, quiet = false;
    int threads = 0;
    std::string out, doc;
    for (int i = 2; i < argc; ++i) {
        const std::string s = argv[i];
        auto value = [&](const char* what) -> std::string {
            if (i + 1 >= argc) {
                std::cerr << "granulargas paper: " << s << " needs " << what << "\n";
                std::exit(2);
            }
            return argv[++i];
        };
        if (s == "-h" || s == "--help") {
            std::cout << kPaperHelp;
            return 0;
        } else if (s == "--quick") {
            quick = true;
        } else if (s == "--no-report") {
            report = false;
        } else if (s == "-q" || s == "--quiet") {
            quiet = true;
        } else if (s == "-o" || s == "--output") {
            out = value("a folder");
        } else if (s == "--doc") {
            doc = value("a file");
        } else if (s == "-j" || s == "--threads") {
            const std::string v = value("a number");
            char* end = nullptr;
            const long t = std::strtol(v.c_str(), &end, 10);
            if (!end || *end || t < 1 || t > 4096) {
                std::cerr << "granulargas paper: -j needs a positive integer, not '" << v << "'\n";
                return 2;
            }
            threads = static_cast<int>(t);
        } else {
            std::cerr << "granulargas paper: unknown option '" << s << "' (see granulargas paper --help)\n";
            return 2;
        }
    }
    if (out.empty()) out = quick ? "paper-quick" : "paper";
    const std::string script = paper_script();
    if (script.empty()) {
        std::cerr << "granulargas paper: granulargas_paper.py not found (set GRANULARGAS_PAPER_SCRIPT)\n";
        return 1;
    }
    std::error_code ec;
    fs::create_directories(fs::path(out) / "runs", ec);
    if (ec) {
        std::cerr << "granulargas paper: cannot create " << out << ": " << ec.message() << "\n";
        return 1;
    }
    const std::string python = "/usr/bin/python3";
    const std::string plan_path = (fs::path(out) / "plan.tsv").string();
    double cpu = 0;
    std::vector<std::string> plan_cmd{python, script, "plan"};
    if (quick) plan_cmd.push_back("--quick");
    if (run_child(plan_cmd, plan_path, plan_path + ".err", cpu) != 0) {
        std::ifstream e(plan_path + ".err");
        std::cerr << "granulargas paper: the plan failed: " << e.rdbuf() << "\n";
        return 1;
    }
    fs::remove(plan_path + ".err", ec);

    std::vector<Job> jobs;
    {
        std::ifstream in(plan_path);
        std::string line;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#') continue;
            const auto f = split(line, '\t');
            if (f.size() != 3) {
                std::cerr << "granulargas paper: bad plan line: " << line << "\n";
                return 1;
            }
            Job j;
            j.name = f[0];
            j.cost = std::atof(f[1].c_str());
            j.argv = split(f[2], ' ');
            jobs.push_back(j);
        }
    }
    // Longest first, so that the last job to start is a short one.
    std::stable_sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.cost > b.cost; });

    const std::string exe = self_exe();
    const std::string manifest = (fs::path(out) / "manifest.tsv").string();
    std::mutex mu;
    size_t done = 0, failed = 0, skipped = 0;
    double cpu_total = 0;
    const auto t0 = std::chrono::steady_clock::now();
    ProgressLine progress(!quiet && isatty(2));
    {
        ThreadPool pool(default_threads(threads));
        for (const Job& job : jobs) {
            const fs::path json = fs::path(out) / "runs" / (job.name + ".json");
            if (fs::exists(json, ec)) {
                ++skipped;
                continue;
            }
            fs::create_directories(json.parent_path(), ec);
            pool.submit([&, job, json] {
                std::vector<std::string> argv{exe, "paper-job"};
                argv.insert(argv.end(), job.argv.begin(), job.argv.end());
                const std::string tmp = json.string() + ".tmp", err = json.string() + ".err";
                const auto w0 = std::chrono::steady_clock::now();
                double c = 0;
                const int rc = run_child(argv, tmp, err, c);
                const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
                std::error_code e2;
                std::lock_guard<std::mutex> lock(mu);
                if (rc != 0) {
                    ++failed;
                    std::ifstream e(err);
                    std::cerr << "\ngranulargas paper: job " << job.name << " failed (exit " << rc << "): " << e.rdbuf()
                              << "\n";
                    fs::remove(tmp, e2);
                    return;
                }
                fs::remove(err, e2);
                fs::rename(tmp, json, e2);
                std::ofstream m(manifest, std::ios::app);
                std::string cmd;
                for (const auto& a : job.argv) cmd += (cmd.empty() ? "" : " ") + a;
                char buf[64];
                std::snprintf(buf, sizeof buf, "\t%.2f\t", wall);
                m << job.name << buf << cmd;
                std::snprintf(buf, sizeof buf, "\t%.2f\n", c);
                m << buf;
                ++done;
                cpu_total += c;
            });
        }
        const size_t todo = jobs.size() - skipped;
        while (!pool.wait_idle(1.0)) {
            std::lock_guard<std::mutex> lock(mu);
            const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            progress.show("paper: " + std::to_string(done + failed) + "/" + std::to_string(todo) + " jobs, " +
                          format_duration(cpu_total) + " CPU, " + format_duration(el) + " elapsed");
        }
        progress.clear();
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!quiet)
        std::cerr << "paper: " << done << " jobs run (" << skipped << " already done, " << failed << " failed) in "
                  << format_duration(elapsed) << ", " << format_duration(cpu_total) << " CPU\n";
    if (done > 0) {
        // This invocation's elapsed time and CPU time, for the report (a
        // resumed run keeps the first invocation's record as well).
        std::ofstream t((fs::path(out) / "timing.tsv").string(), std::ios::app);
        char buf[160];
        std::snprintf(buf, sizeof buf, "%zu\t%.1f\t%.1f\t%d\n", done, elapsed, cpu_total, default_threads(threads));
        t << buf;
    }
    if (failed) return 1;
    if (!report) return 0;
    setenv("GRANULARGAS_EXE", exe.c_str(), 1);
    std::vector<std::string> rep{python, script, "report", out};
    if (quick) rep.push_back("--quick");
    if (!doc.empty()) {
        rep.push_back("--doc");
        rep.push_back(doc);
    }
    std::vector<char*> args;
    for (auto& a : rep) args.push_back(a.data());
    args.push_back(nullptr);
    const pid_t pid = fork();
    if (pid < 0) return 1;
    if (pid == 0) {
        execv(args[0], args.data());
        _exit(127);
    }
    int status = 0;
    if (waitpid(pid, &status, 0) < 0) return 1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace ggp
