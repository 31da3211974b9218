// SPDX-License-Identifier: GPL-3.0-or-later
// The replica's trajectory: a sample observer that writes every frame to
// the XYZ and H5MD writers (base/trajectory.hpp), attached for the phases
// `trajectory.during` names, and reopened at a checkpoint on resume.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "replica/position.hpp"
#include "scene/scene.hpp"

namespace ggp {

class TrajectoryRecorder {
public:
    // Opens the files in dir for sim's disks (the scene's `species` name
    // them; sim is only read here). keep >= 0: the files hold a trajectory of
    // which that much (XYZ bytes, H5MD frames) is kept; frames_seen: frames
    // delivered before (the next frame's index); skip: frames a replay
    // delivers again, already in the files.
    TrajectoryRecorder(const TrajectorySpec& spec, const gg_config& config, const std::vector<SpeciesSpec>& species,
                       const gg_sim* sim, const std::string& dir, int64_t xyz_keep, int64_t h5md_keep,
                       int64_t frames_seen, int64_t skip);
    ~TrajectoryRecorder();
    TrajectoryRecorder(const TrajectoryRecorder&) = delete;
    TrajectoryRecorder& operator=(const TrajectoryRecorder&) = delete;

    // Registers the observer when phase p is one it records.
    void attach(gg_sim* sim, Phase p);
    // After the burn-in: removes it when it recorded the burn-in only.
    void detach_after(gg_sim* sim, Phase p);
    // Frames delivered so far.
    int64_t frames() const;
    // Why the last frame could not be written ("" if it was).
    const std::string& error() const;
    // Makes the files durable and records their resume positions in p.
    void sync(Position& p);
    // Makes the files durable and closes them.
    void close();

    struct Frames;  // what the observer sees (trajectory_recorder.cpp)

private:
    TrajectorySpec spec_;
    std::unique_ptr<Frames> f_;
};

}  // namespace ggp
