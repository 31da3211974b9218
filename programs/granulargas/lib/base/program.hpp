// SPDX-License-Identifier: GPL-3.0-or-later
// What every command of the program shares: its exit codes and version.
#pragma once

#include <string>

#include "granulargas/granulargas.h"

namespace ggp {

// Exit codes of the program (docs/program.md).
enum ExitCode {
    kExitOk = 0,
    kExitFailed = 1,       // a simulation or an output failed
    kExitUsage = 2,        // bad command line, scene or sweep file
    kExitInterrupted = 3,  // SIGINT/SIGTERM: checkpoints written, --resume continues
    kExitSomeFailed = 4,   // a sweep finished, but some of its runs failed
    kExitBand = 5          // paper --quick: a headline number outside its band
};

// The program's version string (that of the library it was built with).
inline std::string program_version() { return gg_version_string(); }

}  // namespace ggp
