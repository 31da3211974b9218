// SPDX-License-Identifier: GPL-3.0-or-later
// The struct_size of every versioned public struct in each release: a host
// built against any released header passes its own size, and the library
// reads and writes only that many bytes (docs/abi.md). Appending a field to
// one of these structs means adding its new size here, last.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "capi/error_state.hpp"
#include "granulargas/measure.h"

namespace gg {

template <class T>
struct Released;

// gg_config's sizes by what each appended (the first released in 0.1, the
// second in 0.3; walls, threads and shear on the way to 0.4).
constexpr uint32_t kConfigSize01 = 128, kConfigSize03 = 160, kConfigSizeWalls = 232, kConfigSizeThreads = 240,
                   kConfigSizeShear = 248, kConfigSizeRoughWalls = 256;

// Sizes in release order (0.1, then each release that appended a field);
// the last is this library's sizeof. `fill` names the call that sets it.
template <>
struct Released<gg_config> {
    static constexpr uint32_t sizes[] = {128, 160, 232, 240, 248, 256};  // kConfigSize01 .. kConfigSizeRoughWalls
    // 0.3: tangential_restitution .. inertia; 0.4: boundary_x .. vibration_phase, then threads, then shear_rate,
    // then wall_tangential_restitution
    static constexpr const char* name = "gg_config";
    static constexpr const char* fill = "gg_config_default()";
};
template <>
struct Released<gg_stats> {
    static constexpr uint32_t sizes[] = {112, 120, 128, 160, 168};
    // 0.2: repeat_collisions; 0.3: rotational_energy; 0.4: wall_collisions .. potential_energy, then energy_injected_shear
    static constexpr const char* name = "gg_stats";
    static constexpr const char* fill = "gg_stats_init()";
};
template <>
struct Released<gg_shear_stress> {
    static constexpr uint32_t sizes[] = {128};  // since 0.4
    static constexpr const char* name = "gg_shear_stress";
    static constexpr const char* fill = "gg_shear_stress_init()";
};
template <>
struct Released<gg_observer_def> {
    static constexpr uint32_t sizes[] = {40};
    static constexpr const char* name = "gg_observer_def";
    static constexpr const char* fill = "gg_observer_def_default()";
};
template <>
struct Released<gg_collision_model> {
    static constexpr uint32_t sizes[] = {40, 64};  // since 0.2; 0.3: tangential_restitution .. viscoelastic_delta
    static constexpr const char* name = "gg_collision_model";
    static constexpr const char* fill = "gg_collision_model_default()";
};
template <>
struct Released<gg_mixture> {
    static constexpr uint32_t sizes[] = {64};  // since 0.3
    static constexpr const char* name = "gg_mixture";
    static constexpr const char* fill = "gg_mixture_default()";
};
template <>
struct Released<gg_species_info> {
    static constexpr uint32_t sizes[] = {48};  // since 0.3
    static constexpr const char* name = "gg_species_info";
    static constexpr const char* fill = "gg_species_info_init()";
};
template <>
struct Released<gg_collision_record> {
    static constexpr uint32_t sizes[] = {224};  // since 0.3; record_size of gg_sim_observe_collision_records
    static constexpr const char* name = "gg_collision_record";
    static constexpr const char* fill = "sizeof(gg_collision_record)";
};
template <>
struct Released<gg_wall_event> {
    static constexpr uint32_t sizes[] = {88, 128};  // since 0.4; record_size of gg_sim_observe_wall_collisions
    // 128: tangential_velocity_before .. tangential_restitution (rough walls)
    static constexpr const char* name = "gg_wall_event";
    static constexpr const char* fill = "sizeof(gg_wall_event)";
};
template <>
struct Released<gg_measure_def> {
    static constexpr uint32_t sizes[] = {144, 152, 160};  // 0.3: repeat_window; 0.4: axis
    static constexpr const char* name = "gg_measure_def";
    static constexpr const char* fill = "gg_measure_def_default()";
};
template <>
struct Released<gg_fit> {
    static constexpr uint32_t sizes[] = {88};
    static constexpr const char* name = "gg_fit";
    static constexpr const char* fill = "gg_fit_init()";
};

static_assert(Released<gg_config>::sizes[0] == kConfigSize01 && Released<gg_config>::sizes[1] == kConfigSize03 &&
                  Released<gg_config>::sizes[2] == kConfigSizeWalls && Released<gg_config>::sizes[3] == kConfigSizeThreads &&
                  Released<gg_config>::sizes[4] == kConfigSizeShear && Released<gg_config>::sizes[5] == kConfigSizeRoughWalls,
              "gg_config's sizes are the named ones");

// Every released size ends at a field of today's layout.
static_assert(offsetof(gg_stats, repeat_collisions) == 112, "gg_stats of 0.1 ends at roundoff_contacts");
static_assert(offsetof(gg_stats, rotational_energy) == 120, "gg_stats of 0.2 ends at repeat_collisions");
static_assert(offsetof(gg_config, tangential_restitution) == 128, "gg_config of 0.1 ends at tc_time");
static_assert(offsetof(gg_config, boundary_x) == 160, "gg_config of 0.3 ends at inertia");
static_assert(offsetof(gg_config, threads) == kConfigSizeWalls, "gg_config's walls end at vibration_phase");
static_assert(offsetof(gg_config, shear_rate) == kConfigSizeThreads, "gg_config's threads end at rotation_draws");
static_assert(offsetof(gg_config, wall_tangential_restitution) == kConfigSizeShear, "gg_config's shear ends at shear_rate");
static_assert(offsetof(gg_wall_event, tangential_velocity_before) == 88, "gg_wall_event of 88 bytes ends at energy_injected");
static_assert(offsetof(gg_stats, wall_collisions) == 128, "gg_stats of 0.3 ends at rotational_energy");
static_assert(offsetof(gg_stats, energy_injected_shear) == 160, "gg_stats's walls end at potential_energy");
static_assert(offsetof(gg_collision_model, tangential_restitution) == 40, "gg_collision_model of 0.2 ends at tc_time");
static_assert(offsetof(gg_measure_def, repeat_window) == 144, "gg_measure_def of 0.2 ends at fit2_max");
static_assert(offsetof(gg_measure_def, axis) == 152, "gg_measure_def of 0.3 ends at repeat_window");

template <class T>
constexpr bool size_is_current() {
    constexpr size_t n = sizeof(Released<T>::sizes) / sizeof(uint32_t);
    return Released<T>::sizes[n - 1] == sizeof(T);
}
static_assert(size_is_current<gg_config>() && size_is_current<gg_stats>() &&
                  size_is_current<gg_observer_def>() && size_is_current<gg_collision_model>() &&
                  size_is_current<gg_measure_def>() && size_is_current<gg_fit>() &&
                  size_is_current<gg_mixture>() && size_is_current<gg_species_info>() &&
                  size_is_current<gg_collision_record>() && size_is_current<gg_shear_stress>() &&
                  size_is_current<gg_wall_event>(),
              "a struct grew: append its new size to Released<>");

template <class T>
bool known_size(uint32_t size) {
    for (uint32_t s : Released<T>::sizes)
        if (s == size) return true;
    return false;
}

// GG_ERR_STRUCT_SIZE naming `what` (for example "gg_sim_get_stats:
// out->struct_size") unless `size` is a released size of T.
template <class T>
Failure check_size(uint32_t size, const std::string& what) {
    if (known_size<T>(size)) return ok();
    std::string known;
    for (uint32_t s : Released<T>::sizes) known += (known.empty() ? "" : ", ") + std::to_string(s);
    return fail(GG_ERR_STRUCT_SIZE,
                what + " = " + std::to_string(size) + " is not a size " + Released<T>::name +
                    " had in any release (known: " + known + " bytes); fill it with " + Released<T>::fill,
                "struct_size");
}

// An input of a released size as this library's struct: the caller's bytes
// over `defaults` (the fields an older caller does not have).
template <class T>
T widen(const T& in, T defaults) {
    std::memcpy(&defaults, &in, in.struct_size);
    defaults.struct_size = sizeof(T);
    return defaults;
}

// Writes `full` into a caller's struct of a released `size`: only its bytes,
// with struct_size = size.
template <class T>
void narrow(T* out, uint32_t size, T full) {
    full.struct_size = size;
    std::memcpy(out, &full, size);
}

}  // namespace gg
