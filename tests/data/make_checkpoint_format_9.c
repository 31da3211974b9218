/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writes the format-9 checkpoint with which test_keyed_rotation checks that
   a checkpoint of the format before rotation_draws (main up to bd1e03e)
   loads with the stream's rotation draws and continues as the library that
   wrote it continued, bit for bit, and prints that continuation (the
   numbers in test_keyed_rotation.c). Built once against the headers and
   library of commit bd1e03e (format 9), not part of the build:
     cc -std=c99 -I<bd1e03e>/include -I<bd1e03e build>/include \
        tests/data/make_checkpoint_format_9.c -L<bd1e03e build> -lgranulargas \
        -Wl,-rpath,<bd1e03e build> -o make_checkpoint && ./make_checkpoint DIR
   The scene: the paper's driven gas at small R, where the rotation stream
   is drawn from often: N = 256, R = 0.1, rotate anyway, seed 31; saved at
   t = 1, continued to t = 2. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "granulargas/granulargas.h"

static uint64_t fnv1a(const void* p, size_t n, uint64_t h) {
    const unsigned char* b = (const unsigned char*)p;
    for (size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 0x100000001b3ULL;
    return h;
}

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    gg_config c;
    gg_config_default(&c, sizeof c);
    c.n_particles = 256;
    c.restitution = 0.1;
    c.seed = 31;
    gg_sim* sim = NULL;
    if (gg_sim_create(&c, &sim) != GG_OK || gg_sim_advance_time(sim, 1.0) != GG_OK) return 1;
    char path[1024];
    snprintf(path, sizeof path, "%s/checkpoint_format_9_rotating.ggckpt", argv[1]);
    if (gg_sim_save_file(sim, path) != GG_OK) return 1;
    if (gg_sim_advance_until(sim, 2.0) != GG_OK) return 1;
    gg_stats s;
    gg_stats_init(&s, sizeof s);
    if (gg_sim_get_stats(sim, &s) != GG_OK) return 1;
    double a[512];
    uint64_t h = 0xcbf29ce484222325ULL;
    if (gg_sim_get_positions(sim, a, 512) != GG_OK) return 1;
    h = fnv1a(a, sizeof a, h);
    if (gg_sim_get_velocities(sim, GG_FRAME_LAB, a, 512) != GG_OK) return 1;
    h = fnv1a(a, sizeof a, h);
    printf("collisions %lld, kicks %lld, state %016llx\n", (long long)s.collisions, (long long)s.kicks,
           (unsigned long long)h);
    gg_sim_destroy(sim);
    return 0;
}
