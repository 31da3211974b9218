// SPDX-License-Identifier: GPL-3.0-or-later
// Trajectory files: extended XYZ (one frame after another, text; OVITO and
// ASE read it) and H5MD 1.1 (HDF5, Debian's libhdf5-dev). Both can be
// reopened at a checkpoint: the frames after it are cut off and writing
// goes on, so a resumed run writes the same file as an uninterrupted one.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "granulargas/granulargas.h"

namespace ggp {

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
std::unique_ptr<TrajectoryWriter> open_xyz(const std::string& path, const gg_config& config, bool velocities,
                                           int64_t keep);
std::unique_ptr<TrajectoryWriter> open_h5md(const std::string& path, const gg_config& config, bool velocities,
                                            int64_t keep);

// Shuts HDF5 down at the end of the program, once every writer is gone,
// unless a file could not be closed (a full disk): HDF5 1.10 crashes
// closing such a file again, so it is then left to the operating system.
// HDF5's own exit handler is never installed.
void finish_hdf5();

}  // namespace ggp
