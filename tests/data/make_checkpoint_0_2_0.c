/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writes checkpoint_0_2_0.ggckpt, the format-3 checkpoint with which
   test_checkpoint checks that what 0.2.0 wrote is still read, and prints
   what the run that wrote it did next. Built once against the 0.2.0 headers
   and library (commit 305805e), not part of the build:
     cc -std=c99 -Iinclude -I<0.2.0 build>/include tests/data/make_checkpoint_0_2_0.c \
        -L<0.2.0 build> -lgranulargas -o make_checkpoint && ./make_checkpoint DIR
   The scene: 256 disks, phi = 0.16, R = 0.1 (immediate repeats, so that
   their partners are stored), m = 2, the defaults otherwise, seed 11,
   saved at t = 1, then run to t = 2. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "granulargas/granulargas.h"

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    gg_config c;
    gg_config_default(&c, sizeof c);
    c.n_particles = 256;
    c.seed = 11;
    c.restitution = 0.1;
    c.mass = 2.0;
    gg_sim* sim = NULL;
    if (gg_sim_create(&c, &sim) != GG_OK || gg_sim_advance_until(sim, 1.0) != GG_OK) return 1;
    char path[4096];
    snprintf(path, sizeof path, "%s/checkpoint_0_2_0.ggckpt", argv[1]);
    if (gg_sim_save_file(sim, path) != GG_OK) return 1;
    gg_stats s;
    gg_stats_init(&s, sizeof s);
    gg_sim_get_stats(sim, &s);
    printf("at t = 1: collisions %lld, repeats %lld, kicks %lld\n", (long long)s.collisions,
           (long long)s.repeat_collisions, (long long)s.kicks);
    gg_sim_destroy(sim);
    return 0;
}
