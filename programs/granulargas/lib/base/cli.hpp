// SPDX-License-Identifier: GPL-3.0-or-later
// The options of the program's commands, parsed one way for all of them:
// each command says which it takes; any other, a missing value or a bad
// number ends the program with exit status 2 and a message.
#pragma once

#include <string>
#include <vector>

namespace ggp {

struct Options {
    std::string file;            // the one positional argument (scene or sweep file)
    std::string output;          // -o, --output
    int threads = 0;             // -j, --threads
    bool resume = false, force = false, quiet = false, no_figures = false, check = false;
    double interrupt_at = -1;    // --interrupt-at
    std::vector<std::string> sets;  // -s, --set
    bool quick = false, no_report = false;  // paper
    std::string doc;                        // paper --doc
    std::string plan;                       // paper --plan
    std::string command;                    // the whole command line
};

// Which options a command takes (all take -h/--help, which prints `help`
// and exits 0).
enum Takes : unsigned {
    kOutput = 1, kThreads = 2, kResume = 4, kForce = 8, kQuiet = 16, kNoFigures = 32, kCheck = 64,
    kInterruptAt = 128, kSet = 256, kFile = 512, kPaper = 1024
};

// argv[first..] of `granulargas COMMAND`.
Options parse_options(int argc, char** argv, int first, const char* command, const char* help, unsigned takes);

}  // namespace ggp
