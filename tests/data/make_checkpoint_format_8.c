/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writes the format-8 checkpoint with which test_rough_walls checks that a
   checkpoint of the format before rough walls (main up to 9ad607e) loads
   with smooth walls and continues as the library that wrote it continued,
   bit for bit, and prints that continuation (the numbers in
   test_rough_walls.c). Built once against the headers and library of
   commit 9ad607e (format 8), not part of the build:
     cc -std=c99 -I<9ad607e>/include -I<9ad607e build>/include \
        tests/data/make_checkpoint_format_8.c -L<9ad607e build> -lgranulargas \
        -Wl,-rpath,<9ad607e build> -o make_checkpoint && ./make_checkpoint DIR
   The scene: 150 rough disks (e = 0.9, beta = 0.2) in a closed box of
   walls with e_w = 0.8 under gravity g = -0.5 along y, the floor vibrating
   (A = 0.004, omega = 60), undriven; saved at t = 1, continued to t = 2. */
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
    c.n_particles = 150;
    c.area_fraction = 0.15;
    c.restitution = 0.9;
    c.tangential_restitution = 0.2;
    c.rotation_max = 0.0;
    c.drive = GG_DRIVE_NONE;
    c.init_kT = 0.5;
    c.seed = 29;
    c.boundary_x = GG_BOUNDARY_WALLS;
    c.boundary_y = GG_BOUNDARY_WALLS;
    c.wall_restitution = 0.8;
    c.wall_elastic_speed = 0.01;
    c.gravity_y = -0.5;
    c.vibrating_wall = GG_WALL_Y_LOW;
    c.vibration_amplitude = 0.004;
    c.vibration_frequency = 60.0;
    gg_sim* sim = NULL;
    if (gg_sim_create(&c, &sim) != GG_OK || gg_sim_advance_time(sim, 1.0) != GG_OK) return 1;
    char path[1024];
    snprintf(path, sizeof path, "%s/checkpoint_format_8_rough_bed.ggckpt", argv[1]);
    if (gg_sim_save_file(sim, path) != GG_OK) return 1;
    if (gg_sim_advance_until(sim, 2.0) != GG_OK) return 1;
    gg_stats s;
    gg_stats_init(&s, sizeof s);
    if (gg_sim_get_stats(sim, &s) != GG_OK) return 1;
    double a[300];
    uint64_t h = 0xcbf29ce484222325ULL;
    if (gg_sim_get_positions(sim, a, 300) != GG_OK) return 1;
    h = fnv1a(a, sizeof a, h);
    if (gg_sim_get_velocities(sim, GG_FRAME_LAB, a, 300) != GG_OK) return 1;
    h = fnv1a(a, sizeof a, h);
    if (gg_sim_get_angular_velocities(sim, a, 150) != GG_OK) return 1;
    h = fnv1a(a, 150 * sizeof a[0], h);
    printf("collisions %lld, wall collisions %lld, state 0x%016llxULL\n", (long long)s.collisions,
           (long long)s.wall_collisions, (unsigned long long)h);
    gg_sim_destroy(sim);
    return 0;
}
