// SPDX-License-Identifier: GPL-3.0-or-later
// The table of built-in measurement kinds and the checks they share.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "measure/kinds.hpp"

namespace gg::measure {

void common_defaults(gg_measure_def& d, int32_t kind) {
    d = gg_measure_def{};
    d.struct_size = sizeof(gg_measure_def);
    d.kind = kind;
    d.interval = 0.1;
    d.start = std::numeric_limits<double>::quiet_NaN();
    d.stop = std::numeric_limits<double>::infinity();
    d.frame = GG_FRAME_COM;
    d.window = GG_WINDOW_HANN;
    d.bins = 50;
    d.range_min = 0;
    d.range_max = 0;
    d.cell_size = 5;
    d.segment_length = 1024;
    d.capacity = 1 << 20;
    d.blocks = 16;
    d.particles = nullptr;
    d.particle_count = 16;
    d.fit_min = d.fit_max = d.fit2_min = d.fit2_max = std::numeric_limits<double>::quiet_NaN();
    d.repeat_window = 0;
    d.axis = -1;
}

const KindEntry* find_kind(int32_t kind) {
    static const KindEntry* const table[] = {
        &kEnergyKind,        &kCollisionRateKind, &kSnapshotsKind,
        &kDissipationPlacesKind, &kVelocityKind,  &kCorrelationsKind,
        &kStructureKind,     &kDissipatedEnergyKind, &kTracersKind,
        &kRepeatsKind,       &kPlaceWindowsKind,  &kSpeciesKind,
        &kProfileKind,
    };
    for (const KindEntry* e : table)
        if (e->kind == kind) return e;
    return nullptr;
}

void report_fit(ResultSet& out, const analysis::FitResult& r, const std::vector<std::string>& names) {
    const gg_status s = r.degenerate ? GG_ERR_NOT_ENOUGH_DATA : GG_ERR_FIT_FAILED;
    for (size_t k = 0; k < names.size(); ++k) {
        if (r.ok && k < r.params.size()) {
            out.scalar(names[k], r.params[k]);
            out.scalar(names[k] + "_error", r.errors[k]);
        } else {
            out.unavailable(names[k], s, r.why);
            out.unavailable(names[k] + "_error", s, r.why);
        }
    }
}

void report_estimate(ResultSet& out, const std::string& name, const analysis::Estimate& e,
                     const std::string& why) {
    if (std::isnan(e.value))
        out.unavailable(name, GG_ERR_NOT_ENOUGH_DATA, why);
    else
        out.scalar(name, e.value);
    if (std::isnan(e.error))
        out.unavailable(name + "_error", GG_ERR_NOT_ENOUGH_DATA, why);
    else
        out.scalar(name + "_error", e.error);
}

void unpack(const SeriesStore& s, std::vector<double>& time, std::vector<double>& value) {
    const auto& e = s.entries();
    const double stride = static_cast<double>(s.stride());
    time.resize(e.size());
    value.resize(e.size());
    for (size_t i = 0; i < e.size(); ++i) {
        time[i] = e[i][0] / stride;
        value[i] = e[i][1] / stride;
    }
}

Failure require_series_capacity(const gg_measure_def& d) {
    // blocks itself is checked after make(), hence the clamp.
    const int64_t blocks = std::min<int64_t>(std::max<int64_t>(d.blocks, 2), 1000000);
    return require_range_count(d.capacity, 2 * blocks, int64_t{1} << 30, "capacity");
}

Failure require_positive(double v, const char* field) {
    if (!std::isfinite(v)) return fail(GG_ERR_NOT_FINITE, std::string(field) + " is not finite", field);
    if (!(v > 0))
        return fail(GG_ERR_OUT_OF_RANGE, std::string(field) + " = " + std::to_string(v) + " must be > 0", field);
    return ok();
}

Failure require_range_count(int64_t v, int64_t lo, int64_t hi, const char* field) {
    if (v < lo || v > hi)
        return fail(GG_ERR_OUT_OF_RANGE,
                    std::string(field) + " = " + std::to_string(v) + " must be in [" + std::to_string(lo) + ", " +
                        std::to_string(hi) + "]",
                    field);
    return ok();
}

Failure require_fit_range(double lo, double hi, const char* lo_name, const char* hi_name) {
    if (std::isinf(lo) || std::isinf(hi))
        return fail(GG_ERR_NOT_FINITE, std::string(lo_name) + " and " + hi_name + " must be finite or NaN (automatic)",
                    std::isinf(lo) ? lo_name : hi_name);
    if (!std::isnan(lo) && !std::isnan(hi) && !(lo < hi))
        return fail(GG_ERR_INVALID_ARGUMENT,
                    std::string(lo_name) + " = " + std::to_string(lo) + " must be below " + hi_name + " = " +
                        std::to_string(hi),
                    lo_name);
    return ok();
}

}  // namespace gg::measure
