// SPDX-License-Identifier: GPL-3.0-or-later
#include "base/python.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <sstream>

#include "granulargas/granulargas.h"

extern char** environ;

namespace ggp {
namespace fs = std::filesystem;

namespace {

std::string exe_dir() { return fs::path(self_executable()).parent_path().string(); }

// The shared library gg_version_string() is in (the one this program runs on).
std::string library_file() {
    Dl_info info;
    if (dladdr(reinterpret_cast<void*>(&gg_version_string), &info) == 0 || !info.dli_fname) return "";
    std::error_code ec;
    const fs::path p = fs::canonical(info.dli_fname, ec);
    return ec ? std::string(info.dli_fname) : p.string();
}

// Runs argv with the extra environment; stdout/stderr to log ("" = inherit,
// "/dev/null" to discard). The exit status as run_python_module() gives it.
int spawn(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env, const std::string& log) {
    std::vector<std::string> env_strings;
    for (char** e = environ; *e; ++e) {
        const std::string s = *e;
        bool replaced = false;
        for (const std::string& x : extra_env) replaced = replaced || s.compare(0, x.find('=') + 1, x, 0, x.find('=') + 1) == 0;
        if (!replaced) env_strings.push_back(s);
    }
    env_strings.insert(env_strings.end(), extra_env.begin(), extra_env.end());
    std::vector<char*> envp, args;
    for (std::string& s : env_strings) envp.push_back(s.data());
    envp.push_back(nullptr);
    std::vector<std::string> a = argv;
    for (std::string& s : a) args.push_back(s.data());
    args.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    if (!log.empty()) {
        posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
    }
    pid_t pid = 0;
    const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), envp.data());
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) return 127;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return 127;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 127;
}

bool imports(const std::string& python, const std::vector<std::string>& modules) {
    std::string code = "import sys";
    for (const std::string& m : modules) code += "; import " + m;
    return spawn({python, "-c", code}, {}, "/dev/null") == 0;
}

// name itself when it has a '/', else the first executable of that name along PATH ("" if none).
std::string on_path(const std::string& name) {
    if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const std::string candidate = (fs::path(dir.empty() ? "." : dir) / name).string();
        if (access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return "";
}

}  // namespace

std::string self_executable() {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : p.string();
}

std::string share_dir() {
    const std::string dir = exe_dir();
    for (const fs::path& p : {fs::path(dir) / ".." / "share" / "granulargas", fs::path(dir) / "share" / "granulargas"}) {
        std::error_code ec;
        if (fs::is_directory(p / "python", ec)) return p.lexically_normal().string();
    }
    return "";
}

PythonChoice find_python(const std::vector<std::string>& modules) {
    if (const char* e = std::getenv("GRANULARGAS_PYTHON"); e && *e) {
        const std::string found = on_path(e);
        if (found.empty()) return {"", std::string("GRANULARGAS_PYTHON = ") + e + " is not an executable"};
        return {found, ""};
    }
    // Probing costs a Python start per candidate: once per process and set of modules.
    static std::mutex mu;
    static std::vector<std::pair<std::vector<std::string>, PythonChoice>> seen;
    std::lock_guard<std::mutex> lock(mu);
    for (const auto& [m, choice] : seen)
        if (m == modules) return choice;
    PythonChoice c;
    std::string tried;
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const std::string candidate = (fs::path(dir.empty() ? "." : dir) / "python3").string();
        if (access(candidate.c_str(), X_OK) != 0) continue;
        if (imports(candidate, modules)) {
            c.interpreter = candidate;
            break;
        }
        tried += (tried.empty() ? "" : ", ") + candidate;
    }
    if (c.interpreter.empty()) {
        std::string names;
        for (const std::string& m : modules) names += (names.empty() ? "" : " and ") + m;
        c.problem = "no python3 on PATH imports " + names + (tried.empty() ? "" : " (tried " + tried + ")") +
                    "; install them (Debian: apt-get install python3-numpy python3-matplotlib) or set "
                    "GRANULARGAS_PYTHON to an interpreter that has them";
    }
    seen.emplace_back(modules, c);
    return c;
}

int run_python_module(const std::string& python, const std::string& module, const std::vector<std::string>& args,
                      const std::string& log) {
    const std::string share = share_dir();
    std::string pythonpath = share.empty() ? "" : share + "/python";
    if (const char* old = std::getenv("PYTHONPATH"); old && *old) pythonpath += (pythonpath.empty() ? "" : ":") + std::string(old);
    std::vector<std::string> env{"PYTHONPATH=" + pythonpath, "PYTHONDONTWRITEBYTECODE=1"};
    const std::string lib = library_file();
    if (!lib.empty()) env.push_back("GRANULARGAS_LIBRARY=" + lib);
    std::vector<std::string> argv{python, "-m", module};
    argv.insert(argv.end(), args.begin(), args.end());
    return spawn(argv, env, log);
}

}  // namespace ggp
