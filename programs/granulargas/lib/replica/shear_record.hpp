// SPDX-License-Identifier: GPL-3.0-or-later
// The stress of a sheared scene over its run (docs/program.md, [shear]):
// the kinetic stress and the temperature sampled every shear.interval
// (gg_sim_get_shear_stress from a sample observer), the collisional stress
// averaged by the library over the whole run (gg_sim_reset_shear_stress at
// its start), and the reduced quantities of docs/shear.md. Its result is a
// measurement record named kShearRecord, of the kind of the same name.
#pragma once

#include <cstdint>

#include "granulargas/granulargas.h"
#include "replica/results.hpp"
#include "scene/scene.hpp"

namespace ggp {

class ShearRecord {
public:
    explicit ShearRecord(const Scene& scene) : sc_(scene) {}
    ~ShearRecord() = default;
    ShearRecord(const ShearRecord&) = delete;
    ShearRecord& operator=(const ShearRecord&) = delete;

    // At the start of the run: a new collisional average and the sampler.
    // Does nothing for an unsheared scene.
    void attach(gg_sim* sim);
    // At the end of the run: removes the sampler; the record of the run.
    MeasureResult finish(gg_sim* sim, const gg_config& config);

private:
    static int32_t on_sample(void* self, const gg_sim* sim, const gg_sample_event* sample);

    const Scene& sc_;
    gg_observer_id observer_ = 0;
    double work0_ = 0;          // the boundary's work at the run's start
    double kinetic_[4] = {0, 0, 0, 0};  // sums over the samples
    double temperature_ = 0;
    int64_t samples_ = 0;
    gg_status failed_ = GG_OK;  // a sample's read that failed (reported, never silent)
};

}  // namespace ggp
