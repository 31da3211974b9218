// SPDX-License-Identifier: GPL-3.0-or-later
#include "base/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

namespace ggp {
namespace fs = std::filesystem;

const char* const kLockName = ".granulargas.lock";

namespace {

bool has_control(const std::string& s) {
    for (unsigned char c : s)
        if (c < 0x20 || c == 0x7f) return true;
    return false;
}

// The other writer, as its lock file describes it.
std::string holder(int fd) {
    char buf[512];
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    std::string s(buf, n > 0 ? static_cast<size_t>(n) : 0);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\0')) s.pop_back();
    return s.empty() ? "a process that has not said which" : s;
}

// What a folder that is not empty holds, in a few words.
std::string contents(const std::string& dir, const std::vector<std::string>& names) {
    for (const char* record : {"run.json", "sweep.json"})
        for (const std::string& n : names)
            if (n == record)
                return std::string(record[0] == 'r' ? "a run" : "a sweep") + " (" + record + ")";
    std::string list;
    for (size_t k = 0; k < names.size() && k < 3; ++k) list += (k ? ", " : "") + names[k];
    if (names.size() > 3) list += ", ...";
    (void)dir;
    return std::to_string(names.size()) + (names.size() == 1 ? " entry (" : " entries (") + list + ")";
}

// The first symbolic link inside dir (not following any), or "".
std::string first_link(const std::string& dir) {
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
         !ec && it != end; it.increment(ec))
        if (it->is_symlink(ec)) return it->path().string();
    return "";
}

// Entries of dir but the lock file; "" or why it cannot be listed.
std::string list(const std::string& dir, std::vector<std::string>& names) {
    std::error_code ec;
    names.clear();
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
        if (e.path().filename() != kLockName) names.push_back(e.path().filename().string());
    return ec ? "cannot list " + dir + ": " + ec.message() : "";
}

// Opens (create: or creates) the lock file and takes the lock without
// waiting: the descriptor, or -1 with `why` set.
int lock(const std::string& dir, bool create, std::string& why) {
    const std::string path = dir + "/" + kLockName;
    // Never through a link, never a pipe or device planted there.
    const int fd = ::open(path.c_str(), O_RDWR | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | (create ? O_CREAT : 0), 0644);
    if (fd < 0) {
        why = "cannot open the lock file " + path + ": " + std::strerror(errno);
        return -1;
    }
    struct stat st;
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        why = path + " is not a regular file";
    } else if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        why = dir + " is being written by another granulargas (" + holder(fd) +
              "); one folder has one writer: wait until it ends, or write elsewhere with -o";
    } else {
        return fd;
    }
    ::close(fd);
    return -1;
}

std::string occupied(const std::string& dir, const std::vector<std::string>& names) {
    return dir + " already holds " + contents(dir, names) +
           ", and granulargas does not replace it unasked: --resume continues an interrupted run there, "
           "--force replaces what a run writes there, -o writes elsewhere";
}

}  // namespace

OutputFolder::OutputFolder(const std::string& dir, Claim how, const std::string& command) : dir_(dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);  // through links in the path: the path is the user's choice
    if (ec) throw FolderError("cannot create " + dir + ": " + ec.message());
    if (!fs::is_directory(dir, ec)) throw FolderError(dir + " is not a folder");
    std::vector<std::string> names;
    std::string why = list(dir, names);
    if (!why.empty()) throw FolderError(why);
    if (how == Claim::fresh && !names.empty()) {
        // Refused without a trace; busy when its writer is still at work.
        if (fs::is_regular_file(fs::symlink_status(dir + "/" + kLockName, ec))) {
            const int fd = lock(dir, false, why);
            if (fd < 0) throw FolderError(why);
            ::close(fd);
        }
        throw FolderError(occupied(dir, names));
    }
    fd_ = lock(dir, true, why);
    if (fd_ < 0) throw FolderError(why);
    auto refuse = [&](const std::string& reason) {
        ::close(fd_);
        fd_ = -1;
        throw FolderError(reason);
    };
    // Another process may have written between the look and the lock.
    why = list(dir, names);
    if (!why.empty()) refuse(why);
    if (how == Claim::fresh && !names.empty()) refuse(occupied(dir, names));
    if (how != Claim::fresh) {
        const std::string link = first_link(dir);
        if (!link.empty())
            refuse(link + " is a symbolic link; granulargas does not write through links inside its output "
                          "folder: remove it, or write elsewhere with -o");
    }
    // Who writes here, for a second writer's message.
    const std::string me = "pid " + std::to_string(::getpid()) + ": " + command + "\n";
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size()))
        refuse("cannot write the lock file " + dir + "/" + kLockName + ": " + std::strerror(errno));
}

OutputFolder::~OutputFolder() {
    if (fd_ >= 0) ::close(fd_);  // and with it the lock
}

std::string output_path_problem(const std::string& path) {
    if (has_control(path)) return "holds a control character";
    const fs::path p(path);
    if (p.is_absolute())
        return "is an absolute path; a scene or sweep file may place its output only below the working "
               "directory (-o on the command line may name any folder)";
    for (const fs::path& part : p)
        if (part == "..")
            return "leaves the working directory (a \"..\" component); a scene or sweep file may place its "
                   "output only below it (-o on the command line may name any folder)";
    return "";
}

std::string folder_name_problem(const std::string& name) {
    if (name.empty()) return "must be a non-empty name";
    if (name.find('/') != std::string::npos) return "must be a name without '/' (it names a folder)";
    if (name == "." || name == "..") return "must be a name other than \".\" and \"..\" (it names a folder)";
    if (has_control(name)) return "holds a control character";
    return "";
}

}  // namespace ggp
