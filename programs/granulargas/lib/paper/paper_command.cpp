// SPDX-License-Identifier: GPL-3.0-or-later
#include "paper/paper.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "base/atomic_file.hpp"
#include "base/cli.hpp"
#include "base/interrupt.hpp"
#include "base/output_folder.hpp"
#include "base/pool.hpp"
#include "base/program.hpp"
#include "base/python.hpp"
#include "paper/plan.hpp"
#include "run/run_folder.hpp"
#include "sweep/sweep.hpp"

namespace ggp {
namespace fs = std::filesystem;

namespace {

using Json = nlohmann::ordered_json;

const char* kPaperHelp = R"(Usage: granulargas paper [options]

Reproduces every figure of Peng & Ohta (Figs. 1-11, Fig. 6's 75 systems and
Fig. 2's restitution sweep included). The plan is a list of sweep files of the
program's own format (share/granulargas/paper: plan.toml, quick.toml, and their
sweeps and scenes; `granulargas sweep FILE` runs one alone). Their runs go on
all cores (and MPI ranks under mpirun), costliest first, into DIR/CAMPAIGN/ with
the outputs of `granulargas sweep`; then the report: a table of every headline
quantity (the paper's value, ours +- the error over independent seeds, kinetic
theory where it exists, a verdict), its figures, and with --quick each headline
number checked against its band (bands.json beside the plan, derived by the
full run from the scatter of its own seeds of the same configuration). An
interrupted or extended run continues: runs finished with the same scene are
kept.

Options:
  -o, --output DIR   folder (default: paper, or paper-quick with --quick)
  -j, --threads N    runs at a time per rank (default: all cores)
      --quick        the short plan (CI, about 12 s of CPU), with the bands;
                     exit status 5 if a headline number is outside its band,
                     1 if a band is not of its runs' configuration
      --plan FILE    another plan (a copy of plan.toml with other campaigns; its
                     report = "MODULE" names the analysis that writes its report)
      --doc FILE     write the report to FILE (its figures beside it, in
                     FILE's stem as a folder), e.g. --doc docs/reproduction.md
      --no-report    run the plan only
      --check        read the plan and every sweep, print them, run nothing
  -q, --quiet        no progress line
  -h, --help         this text

The report is a module of the program's Python package (the plan's report,
granulargas_analysis.paper by default: numpy, and matplotlib for --doc's
figures), run by $GRANULARGAS_PYTHON or the first python3 on PATH that has
them. Energies are per disk with the paper's m = 2.

Exit status: 0 success; 1 a run or the report failed; 2 bad command line, plan or
sweep; 3 interrupted (the same command continues); 5 (--quick) a headline
number outside its band.
)";

// Every campaign's sweep, expanded into DIR/NAME/runs/.
std::vector<SweepBatch> load_batches(const Plan& plan, const std::string& dir) {
    std::vector<SweepBatch> batches(plan.campaigns.size());
    for (size_t i = 0; i < plan.campaigns.size(); ++i) {
        const Campaign& c = plan.campaigns[i];
        SweepBatch& b = batches[i];
        b.sweep = load_sweep(c.sweep);
        b.sweep.directory = (fs::path(dir) / c.name).string();
        b.runs = expand(b.sweep);
        b.cost = c.cost;
    }
    return batches;
}

void print_plan(const Plan& plan, const std::vector<SweepBatch>& batches) {
    size_t runs = 0;
    double cost = 0;
    for (size_t i = 0; i < batches.size(); ++i) {
        const Campaign& c = plan.campaigns[i];
        std::printf("%-20s %4zu runs  %8.1f CPU s  %s\n", c.name.c_str(), batches[i].runs.size(),
                    c.cost * static_cast<double>(batches[i].runs.size()), c.sweep.c_str());
        runs += batches[i].runs.size();
        cost += c.cost * static_cast<double>(batches[i].runs.size());
    }
    std::printf("%zu campaigns, %zu runs, about %.0f CPU s (the plan's costs); report: %s\n", batches.size(), runs,
                cost, plan.report.c_str());
}

// paper.json: the plan, each campaign's runs and CPU time, and one entry
// per session that ran something (its runs, elapsed time, threads, ranks).
void write_record(const std::string& dir, const Plan& plan, std::vector<SweepBatch>& batches, const Json& session) {
    Json old;
    Json sessions = read_json(dir + "/paper.json", old) && old.contains("sessions") ? old["sessions"] : Json::array();
    if (session["runs"].get<size_t>() > 0) sessions.push_back(session);
    Json campaigns = Json::array();
    for (size_t i = 0; i < batches.size(); ++i) {
        const Tally t = tally(batches[i]);
        double cpu = 0, wall = 0;
        for (const RunRecord& r : batches[i].records) {
            cpu += r.cpu_seconds;
            wall += r.wall_seconds;
        }
        campaigns.push_back({{"name", plan.campaigns[i].name}, {"sweep", plan.campaigns[i].sweep},
                             {"runs", batches[i].runs.size()}, {"finished", t.finished}, {"failed", t.failed},
                             {"cpu_seconds", cpu}, {"wall_seconds", wall}});
    }
    write_json_atomic(dir + "/paper.json", {{"program", program_json()}, {"plan", plan.source},
                                            {"campaigns", campaigns}, {"sessions", sessions}});
}

// Each campaign's sweep outputs, and paper.json; the exit status.
int finish_runs(const std::string& dir, const Plan& plan, std::vector<SweepBatch>& batches, Json session, bool quiet) {
    size_t interrupted = 0, failed = 0, ran = 0;
    double cpu = 0;
    for (SweepBatch& b : batches) {
        const Tally t = tally(b);
        interrupted += t.interrupted;
        failed += t.failed;
        ran += b.todo.size();
        for (size_t i : b.todo) cpu += b.records[i].cpu_seconds;
    }
    session["runs"] = ran;
    session["cpu_seconds"] = cpu;
    try {
        if (interrupted == 0)
            for (SweepBatch& b : batches) write_sweep_outputs(b.sweep, b.runs, b.records, b.sweep.directory, session, false);
        write_record(dir, plan, batches, session);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "granulargas paper: writing the outputs: %s\n", e.what());
        return kExitFailed;
    }
    if (!quiet)
        std::fprintf(stderr, "granulargas paper: %zu runs in %s, %s CPU%s\n", ran,
                     format_duration(session["wall_seconds"].get<double>()).c_str(), format_duration(cpu).c_str(),
                     failed ? (" (" + std::to_string(failed) + " failed)").c_str() : "");
    if (interrupted > 0 && g_interrupt.load()) {
        std::fprintf(stderr, "granulargas paper: interrupted; the same command continues\n");
        return kExitInterrupted;
    }
    return failed || interrupted ? kExitFailed : kExitOk;
}

int report(const Options& a, const std::string& dir, const std::string& plan, const std::string& module) {
    const PythonChoice py = find_python(a.doc.empty() ? std::vector<std::string>{"numpy"}
                                                      : std::vector<std::string>{"numpy", "matplotlib"});
    if (py.interpreter.empty()) {
        std::fprintf(stderr, "granulargas paper: the report needs Python: %s\n", py.problem.c_str());
        return kExitFailed;
    }
    std::vector<std::string> args{"report", dir, "--plan", plan, "--exe", self_executable()};
    if (a.quick) args.push_back("--quick");
    if (!a.doc.empty()) {
        args.push_back("--doc");
        args.push_back(a.doc);
    }
    const int st = run_python_module(py.interpreter, module, args, "");
    return st == kExitOk || st == kExitBand ? st : kExitFailed;
}

}  // namespace

int cmd_paper(int argc, char** argv) {
    const Options a = parse_options(argc, argv, 2, "paper", kPaperHelp, kOutput | kThreads | kQuiet | kPaper | kCheck);
    const std::string dir = !a.output.empty() ? a.output : a.quick ? "paper-quick" : "paper";
    const std::string plan_file = !a.plan.empty() ? a.plan : installed_plan(a.quick);
    MpiSession mpi(&argc, &argv);
    const bool lead = mpi.coordinator();
    Plan plan;
    std::vector<SweepBatch> batches;
    try {
        if (!mpi.problem().empty()) throw SceneError(mpi.problem());
        if (plan_file.empty()) throw SceneError("the plan (share/granulargas/paper) is not installed with the program");
        plan = load_plan(plan_file);
        batches = load_batches(plan, dir);
    } catch (const SceneError& e) {
        if (lead) std::fprintf(stderr, "granulargas paper: %s\n", e.what());
        return kExitUsage;
    }
    if (a.check) {
        if (lead) print_plan(plan, batches);
        return kExitOk;
    }
    std::unique_ptr<OutputFolder> folder;
    if (lead) {
        try {
            std::error_code ec;
            folder = std::make_unique<OutputFolder>(dir, fs::is_directory(dir, ec) ? Claim::resume : Claim::fresh, a.command);
        } catch (const FolderError& e) {
            std::fprintf(stderr, "granulargas paper: %s\n", e.what());
            return kExitUsage;  // the other ranks get no runs and end
        }
        for (SweepBatch& b : batches) {
            std::error_code ec;
            fs::create_directories(b.sweep.output_directory() + "/runs", ec);
            find_todo(b, true);
        }
    }
    RunSettings s;
    s.threads = default_threads(a.threads);
    s.resume = true;
    s.quiet = a.quiet;
    s.label = "granulargas paper";
    install_signal_handlers();
    const auto wall0 = std::chrono::steady_clock::now();
    run_sweeps(mpi, batches, s);
    if (!lead) return kExitOk;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const Json session{{"wall_seconds", wall}, {"threads_per_rank", s.threads}, {"ranks", mpi.size()}, {"command", a.command}};
    const int st = finish_runs(dir, plan, batches, session, a.quiet);
    if (st != kExitOk || a.no_report) return st;
    return report(a, dir, plan_file, plan.report);
}

}  // namespace ggp
