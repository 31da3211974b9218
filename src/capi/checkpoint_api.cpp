// SPDX-License-Identifier: GPL-3.0-or-later
// The C shims for checkpoints: buffers, files, and loading that either
// yields a complete simulation or none.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "capi/error_state.hpp"
#include "capi/sim_handle.hpp"
#include "checkpoint/checkpoint_format.hpp"
#include "checkpoint/state_fields.hpp"
#include "config/mixture.hpp"
#include "common/regular_file.hpp"

namespace {

using gg::fail;
using gg::Failure;
using gg::ok;

// The configuration a checkpoint of sim records.
gg_config saved_config(const gg_sim* sim) {
    gg_config c;
    gg::describe_config(sim->engine.params(), sim->init, c);
    return c;
}

std::vector<unsigned char> encode(const gg_sim* sim) {
    return gg::write_checkpoint(saved_config(sim), sim->engine);
}

size_t encoded_size(const gg_sim* sim) { return gg::checkpoint_size(saved_config(sim), sim->engine); }

// What the archive cannot see: values the interface would have refused.
std::string loaded_values_problem(const gg::Engine& e) {
    // The rule the engine keeps every state within (engine/speed_guard.cpp).
    if (const std::string why = e.first_past_limit(); !why.empty()) return "beyond the speed limit: " + why;
    if (!std::isfinite(e.kinetic_energy()) || !std::isfinite(e.rotational_energy()) || !std::isfinite(e.energy_injected()) ||
        !std::isfinite(e.energy_dissipated()) || !std::isfinite(e.initial_kinetic_energy()))
        return "an energy is not finite";
    return "";
}

// The parameters of a checkpoint's configuration and mixture, checked as
// gg_sim_create and gg_sim_create_mixture check them.
Failure decode_params(const gg_config& c, const gg::SavedMixture& saved, gg::EngineParams& p, gg::InitSpec& init) {
    const size_t s = saved.diameters.size();
    if (s == 0) {
        if (!saved.masses.empty() || !saved.inertia.empty() || !saved.amplitudes.empty() ||
            !saved.restitution.empty() || !saved.species.empty())
            return fail(GG_ERR_CHECKPOINT, "checkpoint holds part of a mixture");
        return gg::translate_config(c, p, init);
    }
    if (saved.masses.size() != s || saved.inertia.size() != s || saved.amplitudes.size() != s ||
        saved.restitution.size() != s * s || saved.species.size() != static_cast<size_t>(std::max<int64_t>(c.n_particles, 0)) ||
        s > static_cast<size_t>(GG_MAX_SPECIES))
        return fail(GG_ERR_CHECKPOINT, "checkpoint holds a mixture whose tables do not fit its species and disks");
    gg_mixture m;
    gg::fill_default_mixture(m);
    m.species_count = static_cast<int32_t>(s);
    m.diameters = saved.diameters.data();
    m.masses = saved.masses.data();
    m.inertia = saved.inertia.data();
    m.kick_amplitudes = saved.amplitudes.data();
    m.restitution = saved.restitution.data();
    m.species = saved.species.data();
    gg::MixtureShape shape;
    Failure f = gg::check_mixture(c, m, shape);
    if (!f.failed()) f = gg::translate_config(c, p, init, &shape);
    if (!f.failed()) gg::apply_mixture(c, m, p);
    return f;
}

Failure decode(const unsigned char* data, size_t size, gg_sim** out) {
    gg_config defaults, c;
    gg::fill_default_config(defaults);
    gg::SavedMixture mixture;
    const unsigned char* rest = nullptr;
    size_t rest_size = 0;
    uint32_t version = 0;
    Failure f = gg::read_checkpoint_header(data, size, defaults, c, mixture, rest, rest_size, version);
    if (f.status != GG_OK) return f;
    gg::EngineParams p;
    gg::InitSpec init;
    f = decode_params(c, mixture, p, init);
    if (f.status != GG_OK) {
        f.message = "checkpoint holds an invalid configuration: " + f.message;
        f.field = "";  // not a field of the caller's
        return f;
    }
    // Before allocating N disks: are their bytes there at all?
    f = gg::check_state_size(rest_size, version, p.n);
    if (f.status != GG_OK) return f;
    auto sim = std::make_unique<gg_sim>(p, init);
    f = gg::read_engine_state(rest, rest_size, version, sim->engine);
    if (f.status != GG_OK) return f;
    const std::string problem = loaded_values_problem(sim->engine);
    if (!problem.empty()) return fail(GG_ERR_CHECKPOINT, "checkpoint state inconsistent: " + problem);
    *out = sim.release();
    return ok();
}

std::string why() { return std::strerror(errno); }

// Reads a whole regular file: at most its size, and never from a device or
// a pipe (which may not end, or block).
Failure read_file(const char* fn, const char* path, std::vector<unsigned char>& bytes) {
    const std::string problem = gg::read_regular_file(path, UINT64_MAX, bytes);
    if (!problem.empty()) return fail(GG_ERR_IO, std::string(fn) + ": " + problem);
    return ok();
}

std::string directory_of(const std::string& path) {
    const size_t slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

// The file a save to `path` replaces: path itself, or the end of its chain
// of symbolic links. Refused when it exists and is not a regular file.
Failure destination(const char* fn, const std::string& path, std::string& dest) {
    dest = path;
    for (int hops = 0;; ++hops) {
        struct stat st;
        if (::lstat(dest.c_str(), &st) != 0) {
            if (errno == ENOENT) return ok();  // a new file (its directory must exist)
            return fail(GG_ERR_IO, std::string(fn) + ": cannot stat " + dest + ": " + why());
        }
        if (S_ISREG(st.st_mode)) return ok();
        if (!S_ISLNK(st.st_mode))
            return fail(GG_ERR_IO, std::string(fn) + ": " + dest +
                                       " exists and is not a regular file; it is left untouched");
        if (hops >= 40) return fail(GG_ERR_IO, std::string(fn) + ": too many symbolic links at " + path);
        std::vector<char> target(static_cast<size_t>(st.st_size > 0 ? st.st_size : 255) + 1);
        const ssize_t n = ::readlink(dest.c_str(), target.data(), target.size());
        if (n < 0 || static_cast<size_t>(n) >= target.size())
            return fail(GG_ERR_IO, std::string(fn) + ": cannot read the link " + dest);
        const std::string to(target.data(), static_cast<size_t>(n));
        dest = !to.empty() && to[0] == '/' ? to : directory_of(dest) + "/" + to;
    }
}

bool write_all(int fd, const unsigned char* p, size_t n) {
    while (n > 0) {
        const ssize_t w = ::write(fd, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return false;
        p += w;
        n -= static_cast<size_t>(w);
    }
    return true;
}

Failure save_file(const gg_sim* sim, const char* path) {
    const char* fn = "gg_sim_save_file";
    std::string dest;
    Failure f = destination(fn, path, dest);
    if (f.status != GG_OK) return f;
    const std::vector<unsigned char> bytes = encode(sim);
    // A name of our own next to the destination, created exclusively (never
    // through a link someone left there).
    static std::atomic<unsigned> serial{0};
    std::string tmp;
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        tmp = dest + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(serial++);
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) return fail(GG_ERR_IO, std::string(fn) + ": cannot create " + tmp + ": " + why());
    const bool wrote = write_all(fd, bytes.data(), bytes.size()) && ::fsync(fd) == 0;
    const std::string write_error = why();
    const bool closed = ::close(fd) == 0;
    if (!wrote || !closed) {
        ::unlink(tmp.c_str());
        return fail(GG_ERR_IO, std::string(fn) + ": writing " + tmp + " failed: " + write_error);
    }
    if (::rename(tmp.c_str(), dest.c_str()) != 0) {
        const std::string reason = why();
        ::unlink(tmp.c_str());
        return fail(GG_ERR_IO, std::string(fn) + ": cannot rename " + tmp + " to " + dest + ": " + reason);
    }
    // The rename itself is durable once the directory is.
    const int dir = ::open(directory_of(dest).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir < 0) return fail(GG_ERR_IO, std::string(fn) + ": cannot open the directory of " + dest + ": " + why());
    const bool synced = ::fsync(dir) == 0;
    const std::string sync_error = why();
    ::close(dir);
    if (!synced)
        return fail(GG_ERR_IO, std::string(fn) + ": flushing the directory of " + dest + " failed: " + sync_error);
    return ok();
}

gg_status create_from_buffer(const void* buffer, int64_t size, gg_sim** out, const char* fn) {
    if (out) *out = nullptr;
    return gg::guard(nullptr, [&]() -> Failure {
        if (!out || !buffer) return fail(GG_ERR_NULL_POINTER, std::string(fn) + ": buffer or out is NULL");
        if (size < 0) return fail(GG_ERR_ARRAY_LENGTH, std::string(fn) + ": size < 0");
        return decode(static_cast<const unsigned char*>(buffer), static_cast<size_t>(size), out);
    });
}

gg_status create_from_file(const char* path, gg_sim** out, const char* fn) {
    if (out) *out = nullptr;
    return gg::guard(nullptr, [&]() -> Failure {
        if (!path || !out) return fail(GG_ERR_NULL_POINTER, std::string(fn) + ": path or out is NULL");
        std::vector<unsigned char> bytes;
        Failure f = read_file(fn, path, bytes);
        if (f.status != GG_OK) return f;
        return decode(bytes.data(), bytes.size(), out);
    });
}

}  // namespace

extern "C" {

GG_API gg_status gg_sim_checkpoint_size(const gg_sim* sim, int64_t* size) {
    return gg::guard_sim(sim, "gg_sim_checkpoint_size", [&]() -> Failure {
        if (!size) return fail(GG_ERR_NULL_POINTER, "gg_sim_checkpoint_size: size is NULL");
        *size = static_cast<int64_t>(encoded_size(sim));
        return ok();
    });
}

GG_API gg_status gg_sim_save_buffer(const gg_sim* sim, void* buffer, int64_t capacity,
                                    int64_t* written) {
    return gg::guard_sim(sim, "gg_sim_save_buffer", [&]() -> Failure {
        if (!buffer) return fail(GG_ERR_NULL_POINTER, "gg_sim_save_buffer: buffer is NULL");
        const size_t need = encoded_size(sim);
        if (capacity < static_cast<int64_t>(need))
            return fail(GG_ERR_ARRAY_LENGTH, "gg_sim_save_buffer: capacity " + std::to_string(capacity) +
                                                 " < checkpoint size " + std::to_string(need));
        const std::vector<unsigned char> bytes = encode(sim);
        std::memcpy(buffer, bytes.data(), bytes.size());
        if (written) *written = static_cast<int64_t>(bytes.size());
        return ok();
    });
}

GG_API gg_status gg_sim_create_from_buffer(const void* buffer, int64_t size, gg_sim** out) {
    return create_from_buffer(buffer, size, out, "gg_sim_create_from_buffer");
}

GG_API gg_status gg_sim_load_buffer(const void* buffer, int64_t size, gg_sim** out) {
    return create_from_buffer(buffer, size, out, "gg_sim_load_buffer");
}

GG_API gg_status gg_sim_save_file(const gg_sim* sim, const char* path) {
    return gg::guard_sim(sim, "gg_sim_save_file", [&]() -> Failure {
        if (!path) return fail(GG_ERR_NULL_POINTER, "gg_sim_save_file: path is NULL");
        return save_file(sim, path);
    });
}

GG_API gg_status gg_sim_create_from_file(const char* path, gg_sim** out) {
    return create_from_file(path, out, "gg_sim_create_from_file");
}

GG_API gg_status gg_sim_load_file(const char* path, gg_sim** out) {
    return create_from_file(path, out, "gg_sim_load_file");
}

}  // extern "C"
