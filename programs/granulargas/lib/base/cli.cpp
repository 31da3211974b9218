// SPDX-License-Identifier: GPL-3.0-or-later
#include "base/cli.hpp"

#include <cstdio>
#include <cstdlib>

#include "base/program.hpp"

namespace ggp {

namespace {

[[noreturn]] void usage_error(const std::string& what, const char* command) {
    std::fprintf(stderr, "granulargas %s: %s\nTry 'granulargas %s --help'.\n", command, what.c_str(), command);
    std::exit(kExitUsage);
}

int threads_of(const std::string& t, const char* command) {
    char* end = nullptr;
    const long n = std::strtol(t.c_str(), &end, 10);
    if (end == t.c_str() || *end || n < 1 || n > 4096)
        usage_error("--threads: \"" + t + "\" is not a number of threads in [1, 4096]", command);
    return static_cast<int>(n);
}

double time_of(const std::string& t, const char* command) {
    char* end = nullptr;
    const double x = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end || !(x >= 0)) usage_error("--interrupt-at: \"" + t + "\" is not a time >= 0", command);
    return x;
}

// A flag without a value; false when s is none of those `takes` allows.
bool flag(const std::string& s, unsigned takes, Options& o) {
    if ((takes & kResume) && s == "--resume") return o.resume = true;
    if ((takes & kForce) && s == "--force") return o.force = true;
    if ((takes & kQuiet) && (s == "-q" || s == "--quiet")) return o.quiet = true;
    if ((takes & kNoFigures) && s == "--no-figures") return o.no_figures = true;
    if ((takes & kCheck) && s == "--check") return o.check = true;
    if ((takes & kPaper) && s == "--quick") return o.quick = true;
    if ((takes & kPaper) && s == "--no-report") return o.no_report = true;
    return false;
}

}  // namespace

Options parse_options(int argc, char** argv, int first, const char* command, const char* help, unsigned takes) {
    Options o;
    for (int i = 0; i < argc; ++i) o.command += (i ? " " : "") + std::string(argv[i]);
    for (int i = first; i < argc; ++i) {
        const std::string s = argv[i];
        // "--opt=VALUE", or "-o VALUE" / "--opt VALUE".
        const std::string opt = s.rfind("--", 0) == 0 ? s.substr(0, s.find('=')) : s;
        auto value = [&]() -> std::string {
            if (opt != s) return s.substr(opt.size() + 1);
            if (i + 1 >= argc) usage_error(opt + " needs a value", command);
            return argv[++i];
        };
        if (s == "-h" || s == "--help") {
            std::fputs(help, stdout);
            std::exit(kExitOk);
        } else if (flag(s, takes, o)) {
        } else if ((takes & kOutput) && (opt == "-o" || opt == "--output")) {
            o.output = value();
            if (o.output.empty()) usage_error("--output needs a folder", command);
        } else if ((takes & kThreads) && (opt == "-j" || opt == "--threads")) {
            o.threads = threads_of(value(), command);
        } else if ((takes & kSet) && (opt == "-s" || opt == "--set")) {
            o.sets.push_back(value());
        } else if ((takes & kInterruptAt) && opt == "--interrupt-at") {
            o.interrupt_at = time_of(value(), command);
        } else if ((takes & kPaper) && opt == "--doc") {
            o.doc = value();
        } else if ((takes & kPaper) && opt == "--plan") {
            o.plan = value();
        } else if (!s.empty() && s[0] == '-') {
            usage_error("unknown option " + s, command);
        } else if (!(takes & kFile)) {
            usage_error("unexpected argument \"" + s + "\"", command);
        } else if (o.file.empty()) {
            o.file = s;
        } else {
            usage_error("one file at most (got \"" + o.file + "\" and \"" + s + "\")", command);
        }
    }
    return o;
}

}  // namespace ggp
