// SPDX-License-Identifier: GPL-3.0-or-later
#include "run/figures.hpp"

#include <filesystem>
#include <fstream>

#include "base/python.hpp"

namespace ggp {
namespace fs = std::filesystem;

std::vector<std::string> draw_figures(const std::string& dir, const std::string& what, std::string& note) {
    if (share_dir().empty()) {
        note = "figures skipped: the program's Python package (share/granulargas/python) is not installed with it";
        return {};
    }
    const PythonChoice py = find_python({"matplotlib"});
    if (py.interpreter.empty()) {
        note = "figures skipped: " + py.problem;
        return {};
    }
    std::error_code ec;
    fs::create_directories(dir + "/figures", ec);
    const std::string log = dir + "/figures/plot.log";
    const int status = run_python_module(py.interpreter, "granulargas_analysis.plot", {what, dir}, log);
    std::vector<std::string> pngs;
    std::ifstream l(log);
    std::string line, last;
    while (std::getline(l, line)) {
        if (line.rfind("wrote ", 0) == 0) pngs.push_back(line.substr(6));
        else if (!line.empty()) last = line;
    }
    if (status != 0) {
        note = "figures skipped: " +
               (status == 127 ? "cannot start " + py.interpreter
                              : last.empty() ? std::string("the plotter failed") : last) +
               " (see " + log + ")";
        return pngs;
    }
    fs::remove(log, ec);
    return pngs;
}

}  // namespace ggp
