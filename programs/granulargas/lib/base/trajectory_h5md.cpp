// SPDX-License-Identifier: GPL-3.0-or-later
// H5MD 1.1 trajectories through HDF5's C library (Debian's libhdf5-dev).
#include <hdf5.h>

#include <atomic>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/trajectory.hpp"

namespace ggp {
namespace {

// The H5MD 1.1 layout: /h5md (version, author, creator), one particle group
// /particles/all with box (dimension 2, periodic, fixed edges), position and
// velocity as time-dependent elements (step, time, value[frame][N][2]), the
// disks' species, mass and radius as fixed datasets (the species' names in
// /parameters/species_names); the collision count per frame in
// /observables/collisions; the configuration in /parameters.
struct H5 {
    hid_t id = -1;
    herr_t (*close)(hid_t) = nullptr;
    H5() = default;
    H5(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
    H5(const H5&) = delete;
    H5& operator=(const H5&) = delete;
    H5(H5&& o) noexcept : id(o.id), close(o.close) { o.id = -1; }
    H5& operator=(H5&& o) noexcept {
        reset();
        id = o.id;
        close = o.close;
        o.id = -1;
        return *this;
    }
    ~H5() { reset(); }
    void reset() {
        if (id >= 0 && close) close(id);
        id = -1;
    }
    operator hid_t() const { return id; }
};

hid_t check(hid_t id, const std::string& what) {
    if (id < 0) throw std::runtime_error("HDF5: " + what + " failed");
    return id;
}
void check(herr_t e, const std::string& what, int) {
    if (e < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

void attr_string(hid_t obj, const char* name, const std::string& value) {
    H5 type(check(H5Tcopy(H5T_C_S1), "H5Tcopy"), H5Tclose);
    check(H5Tset_size(type, value.size() + 1), "H5Tset_size", 0);
    check(H5Tset_strpad(type, H5T_STR_NULLTERM), "H5Tset_strpad", 0);
    H5 space(check(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose);
    H5 a(check(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), std::string("attribute ") + name), H5Aclose);
    check(H5Awrite(a, type, value.c_str()), "H5Awrite", 0);
}

void attr_strings(hid_t obj, const char* name, const std::vector<std::string>& values) {
    size_t len = 1;
    for (const auto& v : values) len = std::max(len, v.size() + 1);
    std::vector<char> buf(len * values.size(), '\0');
    for (size_t i = 0; i < values.size(); ++i) std::memcpy(&buf[i * len], values[i].data(), values[i].size());
    H5 type(check(H5Tcopy(H5T_C_S1), "H5Tcopy"), H5Tclose);
    check(H5Tset_size(type, len), "H5Tset_size", 0);
    check(H5Tset_strpad(type, H5T_STR_NULLTERM), "H5Tset_strpad", 0);
    const hsize_t dims[1] = {values.size()};
    H5 space(check(H5Screate_simple(1, dims, nullptr), "H5Screate_simple"), H5Sclose);
    H5 a(check(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), std::string("attribute ") + name), H5Aclose);
    check(H5Awrite(a, type, buf.data()), "H5Awrite", 0);
}

template <class T>
void attr_scalar(hid_t obj, const char* name, hid_t type, T value) {
    H5 space(check(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose);
    H5 a(check(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), std::string("attribute ") + name), H5Aclose);
    check(H5Awrite(a, type, &value), "H5Awrite", 0);
}

H5 group(hid_t parent, const char* name) {
    return H5(check(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), std::string("group ") + name),
              H5Gclose);
}

// A fixed dataset, written once.
void fixed_dataset(hid_t parent, const char* name, hid_t type, const std::vector<hsize_t>& dims, const void* data) {
    H5 space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "H5Screate_simple"), H5Sclose);
    H5 dcpl(check(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate"), H5Pclose);
    check(H5Pset_obj_track_times(dcpl, 0), "H5Pset_obj_track_times", 0);
    H5 d(check(H5Dcreate2(parent, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), std::string("dataset ") + name),
         H5Dclose);
    check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dwrite", 0);
}

// An extensible dataset with `frame_dims` per frame (none for a scalar per frame).
void growing_dataset(hid_t parent, const char* name, hid_t type, const std::vector<hsize_t>& frame_dims,
                     const char* unit) {
    std::vector<hsize_t> dims{0}, max{H5S_UNLIMITED}, chunk{1};
    for (hsize_t d : frame_dims) {
        dims.push_back(d);
        max.push_back(d);
        chunk.push_back(d);
    }
    if (frame_dims.empty()) chunk[0] = 1024;
    H5 space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max.data()), "H5Screate_simple"), H5Sclose);
    H5 dcpl(check(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate"), H5Pclose);
    check(H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data()), "H5Pset_chunk", 0);
    check(H5Pset_obj_track_times(dcpl, 0), "H5Pset_obj_track_times", 0);
    H5 d(check(H5Dcreate2(parent, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), std::string("dataset ") + name),
         H5Dclose);
    if (unit) attr_string(d, "unit", unit);
}

// The dimensions of dataset d (path names it in a message).
std::vector<hsize_t> extent(hid_t d, const std::string& path) {
    H5 space(check(H5Dget_space(d), "H5Dget_space"), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank < 1) throw std::runtime_error("HDF5: the rank of " + path + " is unknown");
    std::vector<hsize_t> dims(static_cast<size_t>(rank));
    check(H5Sget_simple_extent_dims(space, dims.data(), nullptr), "the extent of " + path, 0);
    return dims;
}

// Appends one frame at index `at` to an extensible dataset.
void append(hid_t file, const std::string& path, hid_t type, hsize_t at, const void* data) {
    H5 d(check(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "open " + path), H5Dclose);
    std::vector<hsize_t> dims = extent(d, path);
    const int rank = static_cast<int>(dims.size());
    dims[0] = at + 1;
    check(H5Dset_extent(d, dims.data()), "extend " + path, 0);
    H5 fspace(check(H5Dget_space(d), "H5Dget_space"), H5Sclose);
    std::vector<hsize_t> start(static_cast<size_t>(rank), 0), count = dims;
    start[0] = at;
    count[0] = 1;
    check(H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), "select", 0);
    H5 mspace(check(H5Screate_simple(rank, count.data(), nullptr), "H5Screate_simple"), H5Sclose);
    check(H5Dwrite(d, type, mspace, fspace, H5P_DEFAULT, data), "write " + path, 0);
}

void shrink(hid_t file, const std::string& path, hsize_t frames) {
    H5 d(check(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "open " + path), H5Dclose);
    std::vector<hsize_t> dims = extent(d, path);
    if (dims[0] < frames) throw std::runtime_error(path + " holds " + std::to_string(dims[0]) +
                                                   " frames, fewer than the checkpoint's " + std::to_string(frames));
    dims[0] = frames;
    check(H5Dset_extent(d, dims.data()), "cut back " + path, 0);
}

// Debian's HDF5 is not built thread-safe: every call goes through one lock
// (sweeps write trajectories from several threads).
std::mutex& h5_lock() {
    static std::mutex m;
    return m;
}

// HDF5 1.10 cannot close a file whose last flush fails (a full disk): the
// identifier stays, half torn down, and closing it again, as the library's
// own exit handler does, crashes (SIGSEGV in H5F__close_cb). So that
// handler is never installed (H5dont_atexit(), before any other HDF5
// call), a failed close is remembered, and finish_hdf5() shuts the library
// down only when every file closed.
std::atomic<bool> g_unclosed_file{false};

void start_hdf5() {
    static std::once_flag once;
    std::call_once(once, [] {
        H5dont_atexit();
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by status, not printed
    });
}

herr_t close_file(hid_t id) {
    const herr_t e = H5Fclose(id);
    if (e < 0) g_unclosed_file = true;
    return e;
}

class H5mdWriter final : public TrajectoryWriter {
public:
    H5mdWriter(const std::string& path, const gg_config& c, const DiskKinds& kinds, bool velocities, int64_t keep)
        : path_(path), n_(c.n_particles), velocities_(velocities) {
        std::lock_guard<std::mutex> lock(h5_lock());
        start_hdf5();
        // A half-made file is closed here, under the lock (members would be
        // destroyed after it is released).
        try {
            if (keep >= 0) {
                reopen(keep);
            } else {
                refuse_link(path);
                create(c, kinds);
            }
        } catch (...) {
            file_.reset();
            throw;
        }
    }

    ~H5mdWriter() override {
        std::lock_guard<std::mutex> lock(h5_lock());
        file_.reset();
    }

private:
    void reopen(int64_t keep) {
        refuse_link(path_);
        file_ = H5(check(H5Fopen(path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "open " + path_), close_file);
        for (const std::string& p : paths()) shrink(file_, p, static_cast<hsize_t>(keep));
        frames_ = keep;
    }

    void create(const gg_config& c, const DiskKinds& kinds) {
        H5 fcpl(check(H5Pcreate(H5P_FILE_CREATE), "H5Pcreate"), H5Pclose);
        file_ = H5(check(H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT), "create " + path_), close_file);
        {
            H5 h5md = group(file_, "h5md");
            const int version[2] = {1, 1};
            const hsize_t two[1] = {2};
            H5 space(check(H5Screate_simple(1, two, nullptr), "H5Screate_simple"), H5Sclose);
            H5 a(check(H5Acreate2(h5md, "version", H5T_NATIVE_INT, space, H5P_DEFAULT, H5P_DEFAULT), "version"), H5Aclose);
            check(H5Awrite(a, H5T_NATIVE_INT, version), "H5Awrite", 0);
            H5 author = group(h5md, "author");
            attr_string(author, "name", "granulargas user");
            H5 creator = group(h5md, "creator");
            attr_string(creator, "name", "granulargas");
            attr_string(creator, "version", gg_version_string());
        }
        H5 particles = group(file_, "particles");
        H5 all = group(particles, "all");
        {
            H5 box = group(all, "box");
            attr_scalar<int>(box, "dimension", H5T_NATIVE_INT, 2);
            attr_strings(box, "boundary", {"periodic", "periodic"});
            const double edges[2] = {c.box_length, c.box_length};
            fixed_dataset(box, "edges", H5T_NATIVE_DOUBLE, {2}, edges);
        }
        std::vector<double> mass, radius;
        for (int32_t s : kinds.species) {
            mass.push_back(kinds.mass[static_cast<size_t>(s)]);
            radius.push_back(kinds.radius[static_cast<size_t>(s)]);
        }
        const std::vector<hsize_t> each{static_cast<hsize_t>(n_)};
        fixed_dataset(all, "species", H5T_NATIVE_INT32, each, kinds.species.data());
        fixed_dataset(all, "mass", H5T_NATIVE_DOUBLE, each, mass.data());
        fixed_dataset(all, "radius", H5T_NATIVE_DOUBLE, each, radius.data());
        auto element = [&](hid_t parent, const char* name, const std::vector<hsize_t>& dims, hid_t type,
                           const char* unit) {
            H5 g = group(parent, name);
            growing_dataset(g, "step", H5T_NATIVE_INT64, {}, nullptr);
            growing_dataset(g, "time", H5T_NATIVE_DOUBLE, {}, "time");
            growing_dataset(g, "value", type, dims, unit);
        };
        const std::vector<hsize_t> per{static_cast<hsize_t>(n_), 2};
        element(all, "position", per, H5T_NATIVE_DOUBLE, "length");
        if (velocities_) element(all, "velocity", per, H5T_NATIVE_DOUBLE, "length/time");
        H5 obs = group(file_, "observables");
        element(obs, "collisions", {}, H5T_NATIVE_INT64, nullptr);
        H5 par = group(file_, "parameters");
        attr_scalar<int64_t>(par, "n_particles", H5T_NATIVE_INT64, c.n_particles);
        attr_scalar<double>(par, "box_length", H5T_NATIVE_DOUBLE, c.box_length);
        attr_scalar<double>(par, "diameter", H5T_NATIVE_DOUBLE, diameter_of(c));
        attr_scalar<double>(par, "mass", H5T_NATIVE_DOUBLE, c.mass);
        attr_scalar<double>(par, "restitution", H5T_NATIVE_DOUBLE, c.restitution);
        attr_scalar<double>(par, "kick_period", H5T_NATIVE_DOUBLE, c.kick_period);
        attr_scalar<double>(par, "kick_amplitude", H5T_NATIVE_DOUBLE, c.kick_amplitude);
        attr_scalar<uint64_t>(par, "seed", H5T_NATIVE_UINT64, c.seed);
        attr_strings(par, "species_names", kinds.names);
    }

public:
    void frame(int64_t index, double time, int64_t collisions, const double* xy, const double* v) override {
        std::lock_guard<std::mutex> lock(h5_lock());
        const hsize_t at = static_cast<hsize_t>(frames_);
        for (const char* el : {"/particles/all/position", "/particles/all/velocity", "/observables/collisions"}) {
            if (!velocities_ && std::strstr(el, "velocity")) continue;
            const std::string e(el);
            append(file_, e + "/step", H5T_NATIVE_INT64, at, &index);
            append(file_, e + "/time", H5T_NATIVE_DOUBLE, at, &time);
        }
        append(file_, "/particles/all/position/value", H5T_NATIVE_DOUBLE, at, xy);
        if (velocities_) append(file_, "/particles/all/velocity/value", H5T_NATIVE_DOUBLE, at, v);
        append(file_, "/observables/collisions/value", H5T_NATIVE_INT64, at, &collisions);
        ++frames_;
    }

    int64_t sync() override {
        std::lock_guard<std::mutex> lock(h5_lock());
        check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush " + path_, 0);
        return frames_;
    }

private:
    std::vector<std::string> paths() const {
        std::vector<std::string> p;
        for (const char* el : {"/particles/all/position", "/particles/all/velocity", "/observables/collisions"}) {
            if (!velocities_ && std::strstr(el, "velocity")) continue;
            for (const char* d : {"/step", "/time", "/value"}) p.push_back(std::string(el) + d);
        }
        return p;
    }
    std::string path_;
    int64_t n_;
    bool velocities_;
    H5 file_;
    int64_t frames_ = 0;
};

}  // namespace

void finish_hdf5() {
    std::lock_guard<std::mutex> lock(h5_lock());
    if (!g_unclosed_file) H5close();
}

std::unique_ptr<TrajectoryWriter> open_h5md(const std::string& path, const gg_config& config, const DiskKinds& kinds,
                                            bool velocities, int64_t keep) {
    return std::make_unique<H5mdWriter>(path, config, kinds, velocities, keep);
}

}  // namespace ggp
