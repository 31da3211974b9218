/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writes checkpoint_0_1_0.ggckpt, the format-1 checkpoint with which
   test_checkpoint checks that 0.1.0's layout is refused by name, and prints
   what the run that wrote it did next. Built once against
   the 0.1.0 headers and library (commit 396e6d9), not part of the build:
     cc -std=c99 -Itests/abi/v0_1_0 tests/data/make_checkpoint_0_1_0.c \
        -L<0.1.0 build> -lgranulargas -o make_checkpoint && ./make_checkpoint DIR
   The scene: 64 disks, phi = 0.4, R = 0.5, the defaults otherwise (rotate anyway),
   seed 5, saved at t = 1, then run to t = 3. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "granulargas/granulargas.h"

static uint64_t fnv(const void* p, size_t n, uint64_t h) {
    const unsigned char* c = (const unsigned char*)p;
    for (size_t k = 0; k < n; ++k) h = (h ^ c[k]) * 0x100000001b3ULL;
    return h;
}

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    gg_config c;
    gg_config_default(&c, sizeof c);
    c.n_particles = 64;
    c.seed = 5;
    c.area_fraction = 0.4;
    c.restitution = 0.5;
    gg_sim* sim = NULL;
    if (gg_sim_create(&c, &sim) != GG_OK || gg_sim_advance_until(sim, 1.0) != GG_OK) return 1;
    char path[4096];
    snprintf(path, sizeof path, "%s/checkpoint_0_1_0.ggckpt", argv[1]);
    if (gg_sim_save_file(sim, path) != GG_OK) return 1;
    if (gg_sim_advance_until(sim, 3.0) != GG_OK) return 1;
    double xy[128], v[128];
    gg_sim_get_positions(sim, xy, 128);
    gg_sim_get_velocities(sim, GG_FRAME_LAB, v, 128);
    gg_stats s;
    s.struct_size = sizeof s;
    gg_sim_get_stats(sim, &s);
    uint64_t h = fnv(xy, sizeof xy, 0xcbf29ce484222325ULL);
    h = fnv(v, sizeof v, h);
    printf("at t = 3: collisions %lld, kicks %lld, state hash 0x%016llx\n", (long long)s.collisions,
           (long long)s.kicks, (unsigned long long)h);
    gg_sim_destroy(sim);
    return 0;
}
