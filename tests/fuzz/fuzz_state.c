/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: any bytes as positions and velocities of 16 disks,
   then a collision model and a range of disks. Setting them must either be
   refused with a status or leave a state that runs and validates; a range
   is read or refused. */
#include <stdint.h>
#include <string.h>

#include "fuzz_bounds.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static gg_sim* sim = NULL;
    if (!sim) {
        gg_config c;
        gg_config_default(&c, sizeof c);
        c.n_particles = 16;
        c.area_fraction = 0.0;
        c.diameter = 0.1;
        if (gg_sim_create(&c, &sim) != GG_OK) __builtin_trap();
    }
    double xy[32] = {0}, v[32] = {0};
    const size_t half = size / 2;
    memcpy(xy, data, half < sizeof xy ? half : sizeof xy);
    memcpy(v, data + half, size - half < sizeof v ? size - half : sizeof v);
    gg_sim* copy = NULL;
    int64_t bytes = 0;
    if (gg_sim_checkpoint_size(sim, &bytes) != GG_OK) __builtin_trap();
    uint8_t buffer[16384];
    if (bytes > (int64_t)sizeof buffer || gg_sim_save_buffer(sim, buffer, bytes, NULL) != GG_OK ||
        gg_sim_load_buffer(buffer, bytes, &copy) != GG_OK)
        __builtin_trap();
    const gg_status sp = gg_sim_set_positions(copy, xy, 32);
    const gg_status sv = gg_sim_set_velocities(copy, v, 32);
    (void)sp;
    (void)sv;
    /* The bytes after the state: a collision model and a range. */
    const size_t used = 2 * sizeof xy < size ? 2 * sizeof xy : size;
    gg_collision_model m;
    m.struct_size = sizeof m;
    if (gg_sim_get_collision_model(copy, &m) != GG_OK) __builtin_trap();
    const size_t model_bytes = size - used < sizeof m - 8 ? size - used : sizeof m - 8;
    memcpy((unsigned char*)&m + 8, data + used, model_bytes);
    const gg_status sm = gg_sim_set_collision_model(copy, &m);
    if (sm != GG_OK && sm != GG_ERR_NOT_FINITE && sm != GG_ERR_OUT_OF_RANGE && sm != GG_ERR_INVALID_ARGUMENT)
        __builtin_trap();
    int64_t range[2] = {0, 0};
    const size_t rest = size - used - model_bytes;
    memcpy(range, data + used + model_bytes, rest < sizeof range ? rest : sizeof range);
    double rx[32], rv[32];
    const int64_t first = range[0], count = range[1];
    const gg_status sr = gg_sim_get_disks(copy, first, count, (int32_t)(first & 1), rx, rv,
                                          count >= 0 && count <= 16 ? 2 * count : 0);
    const int in_range = first >= 0 && count >= 0 && first <= 16 && count <= 16 - first;
    if (in_range ? sr != GG_OK : sr == GG_OK) __builtin_trap();
    const gg_status st = run_bounded_observed(copy, (int)(size % 2));
    if (!gg_fuzz_run_ended_well(copy, st)) __builtin_trap();
    if (gg_sim_validate(copy, NULL) != GG_OK) __builtin_trap();
    gg_sim_destroy(copy);
    return 0;
}
