// SPDX-License-Identifier: GPL-3.0-or-later
// granulargas: the program. `run` simulates a scene (TOML), `sweep` a grid
// of scenes on all cores and across MPI ranks, `defaults` prints every key.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "paper/paper.hpp"
#include "run/run.hpp"
#include "scene/scene.hpp"
#include "sweep/sweep.hpp"
#include "base/cli.hpp"
#include "base/interrupt.hpp"
#include "base/toml_input.hpp"
#include "base/trajectory.hpp"

namespace {

const char* kMainHelp = R"(granulargas - a driven granular gas of inelastic hard disks (Peng & Ohta)

Usage:
  granulargas run [SCENE.toml] [options]     simulate a scene (no file: the paper's Fig. 1 system)
  granulargas sweep SWEEP.toml [options]     a grid or list of scenes and seeds, on all cores
                                             (and across ranks under mpirun)
  granulargas paper [--quick] [options]      every figure of the paper reproduced (the plan's sweeps),
                                             with a report (docs/reproduction.md) and the headline
                                             numbers checked
  granulargas defaults [--keys]              print the default scene: every key, its default, its unit
                                             (--keys: one line per key, tab-separated)
  granulargas --help | -h                    this text; `granulargas run --help` and
                                             `granulargas sweep --help` for the options
  granulargas --version                      program and library versions

Every run writes a folder: one CSV per measurement (the header names columns
and units), results.csv and summary.csv, run.json (the resolved scene, seeds,
versions, counters, energy balance, wall time), PNG figures (matplotlib,
optional), trajectories (extended XYZ, H5MD) and checkpoints.

An output folder has one writer (a second granulargas writing there is
refused), and a folder that holds files is refused unless --resume or
--force; a full disk is exit status 1 with the files written so far whole
(--resume continues once there is space); one SIGINT or SIGTERM stops every
replica at its next event. docs/program_guarantees.md says all of it.

Exit status:
  0  success
  1  a simulation or an output failed (the message says why; a full disk too)
  2  bad command line, scene or sweep file (the message names the key and its line),
     or an output folder in use by another granulargas or holding other files
  3  interrupted by SIGINT or SIGTERM: checkpoints written; the same command with --resume continues
  4  a sweep finished, but some of its runs failed
  5  paper --quick: a headline number outside its band

Documentation: docs/program.md and docs/program_*.md (installed in share/doc/granulargas), man granulargas.
)";

const char* kRunHelp = R"(Usage: granulargas run [SCENE.toml] [options]

Simulates SCENE.toml (no file: the built-in scene, Peng & Ohta's Fig. 1 system:
N = 1024, phi = 0.16, R = 0.8, dV = 0.001, T = 0.002, m = 2, 8 replicas).
`granulargas defaults` prints every key with its default and unit.

Options:
  -o, --output DIR     output folder (default: output.directory, else the scene's name);
                       new or empty, one writer at a time
  -j, --threads N      worker threads, one replica each (default: all cores); with
                       run.replicas = 1, N threads for that one simulation's kicks
                       (the same results as on one thread)
  -s, --set KEY=VALUE  override a scene key, VALUE in TOML syntax (repeatable),
                       e.g. --set run.replicas=1 --set 'trajectory.formats=["xyz"]'
      --resume         continue an interrupted run in its folder: finished replicas
                       are kept, the others continue from their checkpoints
      --force          write into a folder that holds other files: what a run writes
                       there is replaced (without it such a folder is refused)
      --no-figures     do not draw the PNG figures
      --check          only read and check the scene, print it resolved (every key) and exit
  -q, --quiet          no progress line and no summary (errors still go to stderr)
      --interrupt-at T (testing) act as if SIGINT arrived at simulated time T after the start
  -h, --help           this text

SIGINT or SIGTERM stops every replica at its next event and writes checkpoints
(exit status 3); the same command with --resume continues.
Progress goes to stderr, on a terminal only: one line with the simulated time,
collisions per second, the current energy per disk and the time left. The summary
(steady energy with its error and mass convention, relaxation time, collision rate,
files and figures) goes to stdout. Exit status as in `granulargas --help`.
)";

const char* kSweepHelp = R"(Usage: granulargas sweep SWEEP.toml [options]

Runs every point of a sweep (a [grid] of scene keys, a list of [[point]]s, or both)
for every seed, one simulation per thread, on all cores; under mpirun the runs are
spread over the ranks (each rank uses its share of the node's cores). Writes one
folder per run (as `granulargas run` does) and, for the sweep, results.csv and
results.json (one row per run: parameters, seed, every scalar result, counters),
fits.json (the paper's sweep-level fits where the axes allow them: Fig. 2b, the
collision rate against eps = 1 - R^2; Fig. 6, T_g against zeta = (dV^2/T)/(1 - R^2)),
sweep.json and figures. An interrupted sweep resumes with --resume without redoing
finished runs; results do not depend on the number of threads or ranks.

Options:
  -o, --output DIR     output folder (default: sweep.directory, else the sweep's name)
  -j, --threads N      worker threads per rank (default: the cores of the node / ranks on it)
      --resume         continue an interrupted sweep
      --force          write into a folder that holds other files (else refused)
      --no-figures     do not draw figures
  -q, --quiet          no progress line and no summary
      --interrupt-at T (testing) each run acts as if SIGINT arrived at simulated time T
  -h, --help           this text
)";

// The scene's table with the --set overrides applied.
toml::table scene_table(const ggp::Options& a, std::string& source, ggp::SourceMap& sources) {
    toml::table t;
    if (!a.file.empty()) {
        source = a.file;
        if (!std::filesystem::exists(a.file)) throw ggp::SceneError(a.file + ": no such file");
        t = ggp::parse_toml_file(a.file);
    }
    for (const std::string& s : a.sets) {
        const toml::table one = ggp::parse_set(s);
        ggp::record_sources(one, "", sources);
        // Merge: tables into tables, values replace.
        std::function<void(toml::table&, const toml::table&)> merge = [&](toml::table& dst, const toml::table& src) {
            for (const auto& [k, v] : src) {
                if (v.is_table() && dst.get(k.str()) && dst.get(k.str())->is_table())
                    merge(*dst.get(k.str())->as_table(), *v.as_table());
                else
                    dst.insert_or_assign(k, v);
            }
        };
        merge(t, one);
    }
    return t;
}

int cmd_run(int argc, char** argv) {
    const ggp::Options a = ggp::parse_options(argc, argv, 2, "run", kRunHelp,
                                              ggp::kOutput | ggp::kThreads | ggp::kResume | ggp::kForce | ggp::kQuiet |
                                                  ggp::kNoFigures | ggp::kCheck | ggp::kInterruptAt | ggp::kSet |
                                                  ggp::kFile);
    ggp::Scene scene;
    try {
        std::string source;
        ggp::SourceMap sources;
        const toml::table t = scene_table(a, source, sources);
        if (a.file.empty()) {
            scene = ggp::parse_scene(t, "", "", "fig1", &sources);
            scene.builtin = a.sets.empty();
        } else {
            const std::filesystem::path p(a.file);
            scene = ggp::parse_scene(t, a.file, p.parent_path().string(), p.stem().string(), &sources);
        }
    } catch (const ggp::SceneError& e) {
        std::fprintf(stderr, "granulargas run: %s\n", e.what());
        return ggp::kExitUsage;
    }
    if (!a.output.empty()) scene.directory = a.output;
    if (a.check) {
        std::fputs(ggp::scene_to_toml(scene).c_str(), stdout);
        return ggp::kExitOk;
    }
    ggp::RunOptions opt;
    opt.threads = a.threads;
    opt.resume = a.resume;
    opt.force = a.force;
    opt.quiet = a.quiet;
    opt.figures = !a.no_figures;
    opt.interrupt_at = a.interrupt_at;
    opt.command = a.command;
    ggp::install_signal_handlers();
    const ggp::RunOutcome out = ggp::execute_run(scene, opt);
    if (out.exit_code == ggp::kExitOk && !a.quiet) std::fputs(ggp::describe_run(scene, out).c_str(), stdout);
    return out.exit_code;
}

int cmd_defaults(int argc, char** argv) {
    if (argc > 2 && std::string(argv[2]) == "--keys") {
        // One line per key: path, type, default, unit (for docs/program.md's check).
        for (const ggp::KeyDoc& k : ggp::scene_key_docs())
            std::printf("%s\t%s\t%s\t%s\n", k.path.c_str(), k.type.c_str(), k.def.c_str(), k.unit.c_str());
        return ggp::kExitOk;
    }
    std::printf("# The default scene of granulargas %s (Peng & Ohta's Fig. 1 system).\n"
                "# Every key with its default; a scene file needs only the keys it changes.\n"
                "# Units: length = the unit of system.box_length, time = that of drive.period,\n"
                "# mass = that of system.mass; energies are (1/2) m v^2.\n\n",
                ggp::program_version().c_str());
    std::string section;
    for (const ggp::KeyDoc& k : ggp::scene_key_docs()) {
        const size_t dot = k.path.find('.');
        const std::string sec = dot == std::string::npos ? "" : k.path.substr(0, dot);
        if (sec == "measure" || sec == "species") continue;
        if (sec != section) {
            std::printf("\n[%s]\n", sec.c_str());
            section = sec;
        }
        std::printf("# %s%s\n", k.doc.c_str(), k.unit.empty() ? "" : (" Unit: " + k.unit + ".").c_str());
        std::string def = k.def;
        if (k.path == "name") def = "\"fig1\"";
        if (k.path == "system.diameter") {
            std::printf("# diameter = 0.0\n");
            continue;
        }
        if (k.path == "output.directory") def = "\"\"";
        std::printf("%s = %s\n", dot == std::string::npos ? k.path.c_str() : k.path.substr(dot + 1).c_str(), def.c_str());
    }
    std::printf("\n# A mixture: one [[species]] table per species (none: every disk alike). Keys:\n");
    for (const ggp::KeyDoc& k : ggp::scene_key_docs())
        if (k.path.rfind("species.", 0) == 0)
            std::printf("#   %-15s %s (default: %s)%s\n", k.path.substr(8).c_str(), k.doc.c_str(), k.def.c_str(),
                        k.unit.empty() ? "" : (" Unit: " + k.unit + ".").c_str());
    std::printf("# e.g.\n# [[species]]\n# name = \"small\"\n# fraction = 0.5\n# [[species]]\n# name = \"large\"\n"
                "# fraction = 0.5\n# diameter = 1.4\n# mass = 2.0\n");
    std::printf("\n# Measurements: the default list (absent key `measure`) is these three;\n"
                "# `measure = []` attaches none. Keys a kind does not read are errors.\n");
    const ggp::Scene s;
    const std::string t = ggp::scene_to_toml(s);
    const size_t at = t.find("[[measure]]");
    if (at != std::string::npos) std::fputs(t.substr(at).c_str(), stdout);
    std::printf("\n# Kinds and the keys they read (defaults are the library's, gg_measure_def_default()):\n");
    for (const ggp::KindInfo& k : ggp::measure_kinds()) std::printf("#   %-18s %s\n#   %-18s keys: %s\n", k.name, k.what, "", k.keys);
    std::printf("# Every measurement also has: kind, name (default: the kind), during = \"run\" | \"burn_in\" | \"all\".\n");
    return ggp::kExitOk;
}

int dispatch(int argc, char** argv);

}  // namespace

int main(int argc, char** argv) {
    // Anything not handled where it happened (a folder that cannot be
    // written, memory): a message and status 1, never an abort.
    int status = ggp::kExitFailed;
    try {
        status = dispatch(argc, argv);
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "granulargas: out of memory: an allocation was refused (by the machine's memory, or by "
                             "a limit such as ulimit -v)\n");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "granulargas: %s\n", e.what());
    }
    ggp::finish_hdf5();
    return status;
}

namespace {

int dispatch(int argc, char** argv) {
    if (argc < 2) {
        std::fputs(kMainHelp, stderr);
        return ggp::kExitUsage;
    }
    const std::string cmd = argv[1];
    if (cmd == "-h" || cmd == "--help" || cmd == "help") {
        std::fputs(kMainHelp, stdout);
        return ggp::kExitOk;
    }
    if (cmd == "--version" || cmd == "-V") {
        std::printf("granulargas %s (library %s, ABI %s)\n", ggp::program_version().c_str(), gg_version_string(),
                    "0.x");
        return ggp::kExitOk;
    }
    if (cmd == "run") return cmd_run(argc, argv);
    if (cmd == "sweep") return ggp::cmd_sweep(argc, argv, kSweepHelp);
    if (cmd == "defaults") return cmd_defaults(argc, argv);
    if (cmd == "paper") return ggp::cmd_paper(argc, argv);
    std::fprintf(stderr, "granulargas: unknown command \"%s\"\n\n%s", cmd.c_str(), kMainHelp);
    return ggp::kExitUsage;
}

}  // namespace
