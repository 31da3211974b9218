// SPDX-License-Identifier: GPL-3.0-or-later
#include "replica/trajectory_recorder.hpp"

#include <cstring>
#include <string>
#include <stdexcept>
#include <vector>

#include "base/trajectory.hpp"
#include "replica/sim_io.hpp"

namespace ggp {

struct TrajectoryRecorder::Frames {
    std::vector<std::unique_ptr<TrajectoryWriter>> writers;
    std::vector<bool> xyz;  // which writer is the XYZ one (its position is bytes)
    int64_t seen = 0;       // frames delivered so far (the frame index)
    int64_t skip = 0;       // frames already in the files (a resume replays them)
    int64_t n = 0;
    bool velocities = true;
    std::vector<double> xy, v;
    std::string error;
    gg_observer_id id = 0;
};

namespace {

extern "C" int32_t on_frame(void* user, const gg_sim* sim, const gg_sample_event* ev) {
    auto* t = static_cast<TrajectoryRecorder::Frames*>(user);
    const int64_t k = t->seen++;
    if (k < t->skip) return GG_CONTINUE;
    try {
        const int64_t len = 2 * t->n;
        t->xy.resize(static_cast<size_t>(len));
        t->v.resize(static_cast<size_t>(len));
        if (gg_sim_get_positions(sim, t->xy.data(), len) != GG_OK ||
            (t->velocities && gg_sim_get_velocities(sim, GG_FRAME_LAB, t->v.data(), len) != GG_OK))
            throw std::runtime_error(gg_sim_last_error(sim));
        gg_stats s;
        std::memset(&s, 0, sizeof s);
        s.struct_size = sizeof s;
        gg_sim_get_stats(sim, &s);
        for (auto& w : t->writers) w->frame(k, ev->time, s.collisions, t->xy.data(), t->v.data());
        return GG_CONTINUE;
    } catch (const std::exception& e) {
        t->error = std::string("trajectory: ") + e.what();
        return 2;  // neither continue nor stop: the advance call fails
    }
}

// The kinds of sim's disks, named as the scene names its species.
DiskKinds kinds_of(const gg_sim* sim, const gg_config& config, const std::vector<SpeciesSpec>& species) {
    int32_t count = 1;
    check(gg_sim_get_species_count(sim, &count), "species count", sim);
    if (count <= 1) return one_kind(config);
    DiskKinds k;
    for (int32_t s = 0; s < count; ++s) {
        gg_species_info info;
        gg_species_info_init(&info, sizeof info);
        check(gg_sim_get_species_info(sim, s, &info), "species", sim);
        const size_t i = static_cast<size_t>(s);
        k.names.push_back(i < species.size() ? species[i].name : "species" + std::to_string(s));
        k.radius.push_back(0.5 * info.diameter);
        k.mass.push_back(info.mass);
    }
    k.species.resize(static_cast<size_t>(config.n_particles));
    check(gg_sim_get_species(sim, k.species.data(), config.n_particles), "species", sim);
    return k;
}

}  // namespace

TrajectoryRecorder::TrajectoryRecorder(const TrajectorySpec& spec, const gg_config& config,
                                       const std::vector<SpeciesSpec>& species, const gg_sim* sim,
                                       const std::string& dir, int64_t xyz_keep, int64_t h5md_keep,
                                       int64_t frames_seen, int64_t skip)
    : spec_(spec), f_(std::make_unique<Frames>()) {
    const DiskKinds kinds = kinds_of(sim, config, species);
    f_->n = config.n_particles;
    f_->velocities = spec.velocities;
    f_->seen = frames_seen;
    f_->skip = skip;
    if (spec.xyz) {
        f_->writers.push_back(open_xyz(dir + "/trajectory.xyz", config, kinds, spec.velocities, xyz_keep));
        f_->xyz.push_back(true);
    }
    if (spec.h5md) {
        f_->writers.push_back(open_h5md(dir + "/trajectory.h5", config, kinds, spec.velocities, h5md_keep));
        f_->xyz.push_back(false);
    }
}

TrajectoryRecorder::~TrajectoryRecorder() = default;

void TrajectoryRecorder::attach(gg_sim* sim, Phase p) {
    if (f_->id != 0 || !records_in(spec_.during, p)) return;
    gg_observer_def def;
    gg_observer_def_default(&def, sizeof def);
    def.user_data = f_.get();
    def.sample_interval = spec_.interval;
    check(gg_sim_observe_samples(sim, &def, on_frame, &f_->id), "trajectory observer", sim);
}

void TrajectoryRecorder::detach_after(gg_sim* sim, Phase p) {
    if (f_->id <= 0 || p != Phase::burn_in || spec_.during != During::burn_in) return;
    check(gg_sim_remove_observer(sim, f_->id), "trajectory observer", sim);
    f_->id = -1;  // done for good
}

int64_t TrajectoryRecorder::frames() const { return f_->seen; }

const std::string& TrajectoryRecorder::error() const { return f_->error; }

void TrajectoryRecorder::sync(Position& p) {
    for (size_t i = 0; i < f_->writers.size(); ++i) {
        const int64_t pos = f_->writers[i]->sync();
        (f_->xyz[i] ? p.xyz_bytes : p.h5md_frames) = pos;
    }
}

void TrajectoryRecorder::close() {
    for (auto& w : f_->writers) w->sync();
    f_->writers.clear();
}

}  // namespace ggp
