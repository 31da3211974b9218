// SPDX-License-Identifier: GPL-3.0-or-later
// Trajectory files: extended XYZ (one frame after another, text; OVITO and
// ASE read it; trajectory_xyz.cpp) and H5MD 1.1 (HDF5, Debian's
// libhdf5-dev; trajectory_h5md.cpp). Both can be reopened at a checkpoint:
// the frames after it are cut off and writing goes on, so a resumed run
// writes the same file as an uninterrupted one.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "granulargas/granulargas.h"

namespace ggp {

// What the disks are, written once per file: each species' name, radius
// and mass, and each disk's species. One species: {"A"}, sigma / 2 and m.
struct DiskKinds {
    std::vector<std::string> names;
    std::vector<double> radius, mass;
    std::vector<int32_t> species;  // N entries
    bool mixture() const { return names.size() > 1; }
};

// sigma of `config`: its diameter, or the one its area fraction gives.
double diameter_of(const gg_config& config);

// The kinds of a gas of one species described by `config`.
DiskKinds one_kind(const gg_config& config);

class TrajectoryWriter {
public:
    virtual ~TrajectoryWriter() = default;
    // One frame: `index` counts frames from 0, `time` is the simulated time,
    // xy and v hold 2 N values (v may be null when velocities are off).
    virtual void frame(int64_t index, double time, int64_t collisions, const double* xy, const double* v) = 0;
    // Makes everything written so far durable; returns the file's
    // resume position (XYZ: bytes; H5MD: frames).
    virtual int64_t sync() = 0;
};

// Opens `path`; with keep >= 0 the file already holds a trajectory of which
// the first `keep` (H5MD: frames; XYZ: bytes) are kept, the rest cut off.
// Throws std::runtime_error with the reason.
std::unique_ptr<TrajectoryWriter> open_xyz(const std::string& path, const gg_config& config, const DiskKinds& kinds,
                                           bool velocities, int64_t keep);
std::unique_ptr<TrajectoryWriter> open_h5md(const std::string& path, const gg_config& config, const DiskKinds& kinds,
                                            bool velocities, int64_t keep);

// Shuts HDF5 down at the end of the program, once every writer is gone,
// unless a file could not be closed (a full disk): HDF5 1.10 crashes
// closing such a file again, so it is then left to the operating system.
// HDF5's own exit handler is never installed.
void finish_hdf5();

// Refuses (std::runtime_error) a path that is a symbolic link: a
// trajectory is never written through one.
void refuse_link(const std::string& path);

}  // namespace ggp
