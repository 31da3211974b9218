// SPDX-License-Identifier: GPL-3.0-or-later
// The output folder of a run or a sweep has one owner: the process that
// claims it holds an exclusive lock on DIR/.granulargas.lock (flock(2),
// released when the process ends however it ends) for as long as it
// writes, and a second writer is refused, naming the first. A folder is
// claimed only when it is new or empty, or with --resume (the same run's
// folder) or --force (replace what a run writes there); links inside it are
// never written through. The rules are in docs/program_guarantees.md.
#pragma once

#include <stdexcept>
#include <string>

namespace ggp {

// Why a folder cannot be claimed; the message names the folder and what to do.
struct FolderError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

enum class Claim {
    fresh,   // new or empty
    resume,  // --resume: the folder exists (the caller checks it is the same run's)
    force    // --force: may hold other files; the caller clears what it replaces
};

class OutputFolder {
public:
    // Creates `dir` when it is missing (parents too), locks it, checks it
    // against `how`. `command` (the command line) is written into the lock
    // file for the message a second writer gets. Throws FolderError.
    OutputFolder(const std::string& dir, Claim how, const std::string& command);
    ~OutputFolder();
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;

    const std::string& dir() const { return dir_; }

private:
    std::string dir_;
    int fd_ = -1;
};

// The name of the lock file inside an output folder.
extern const char* const kLockName;

// Paths a scene or sweep file may name for its output (output.directory,
// sweep.directory): relative, below the working directory (no ".."
// component), no control characters. "" when allowed, else why not.
// (-o on the command line may name any folder.)
std::string output_path_problem(const std::string& path);

// A name that becomes a folder (a scene's or a sweep's): not empty, no '/',
// not "." or "..", no control characters. "" when allowed, else why not.
std::string folder_name_problem(const std::string& name);

}  // namespace ggp
