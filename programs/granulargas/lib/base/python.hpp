// SPDX-License-Identifier: GPL-3.0-or-later
// The program's Python side (figures, the paper's report): its package
// (granulargas_analysis, and the granulargas binding it takes the library's
// fits from) lives in share/granulargas/python next to the program, found
// relative to the executable (installed: BIN/../share/granulargas; in the
// build tree: beside it), never in the source tree. The interpreter is
// found the way a user finds one: $GRANULARGAS_PYTHON, else the first
// `python3` along PATH that imports what the caller needs.
#pragma once

#include <string>
#include <vector>

namespace ggp {

// The program's share folder (paper plans, examples, the Python package),
// or "" when neither place has one.
std::string share_dir();
// This program's executable ("" when /proc does not say).
std::string self_executable();

struct PythonChoice {
    std::string interpreter;  // "" when none was found
    std::string problem;      // why not, and what to do
};
// $GRANULARGAS_PYTHON as given, else the first python3 on PATH that can
// import every module of `modules` (e.g. {"numpy", "matplotlib"}).
PythonChoice find_python(const std::vector<std::string>& modules);

// Runs `python -m MODULE ARGS...` with the program's Python package on
// PYTHONPATH and the library the program runs on as GRANULARGAS_LIBRARY;
// stdout and stderr to `log` (created), or inherited when log is "". The
// exit status (127: could not start; 128 + n: killed by signal n).
int run_python_module(const std::string& python, const std::string& module, const std::vector<std::string>& args,
                      const std::string& log);

}  // namespace ggp
