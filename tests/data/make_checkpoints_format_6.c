/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writes the format-6 checkpoints with which test_checkpoint checks that a
   checkpoint of the format the library wrote before format 7 (0.3.0 and
   main up to 47d4355) still loads and continues as the library that wrote
   it continued, bit for bit, and prints that continuation (the table in
   test_checkpoint.c). Built once against the headers and library of commit
   47d4355 (format 6), not part of the build:
     cc -std=c99 -I<47d4355>/include -I<47d4355 build>/include \
        tests/data/make_checkpoints_format_6.c -L<47d4355 build> -lgranulargas \
        -Wl,-rpath,<47d4355 build> -o make_checkpoints && ./make_checkpoints DIR
   Two scenes, each saved mid-run and then continued:
   - driven: the Fig. 1 regime (256 disks, phi = 0.16, m = 2, T = 0.002,
     dV = 0.001) at R = 0.1, saved between two kicks while the near list is
     in use;
   - rough: driven rough disks (beta = 0.4, R = 0.9, 128 disks at
     phi = 0.3), whose spins format 6 added. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "granulargas/granulargas.h"

static uint64_t fnv1a(const void* p, size_t n, uint64_t h) {
    const unsigned char* b = (const unsigned char*)p;
    for (size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 0x100000001b3ULL;
    return h;
}

static int finish(const char* name, gg_sim* sim) {
    gg_stats s;
    gg_stats_init(&s, sizeof s);
    if (gg_sim_get_stats(sim, &s) != GG_OK) return 1;
    double a[2 * 256];
    const int64_t len = 2 * s.n_particles;
    uint64_t h = 0xcbf29ce484222325ULL;
    if (gg_sim_get_positions(sim, a, len) != GG_OK) return 1;
    h = fnv1a(a, sizeof(double) * (size_t)len, h);
    if (gg_sim_get_velocities(sim, GG_FRAME_LAB, a, len) != GG_OK) return 1;
    h = fnv1a(a, sizeof(double) * (size_t)len, h);
    printf("    {\"%s\", %lld, %lld, %lld, %lld, %lld, %lld, %a, 0x%016llxULL},\n", name,
           (long long)s.collisions, (long long)s.kicks, (long long)s.cell_crossings,
           (long long)s.stale_events, (long long)s.roundoff_contacts, (long long)s.repeat_collisions,
           s.kinetic_energy, (unsigned long long)h);
    gg_sim_destroy(sim);
    return 0;
}

static int scene(const char* dir, const char* name, const gg_config* c, double t_save, int64_t collisions_save,
                 double t_end, int64_t collisions_more) {
    gg_sim* sim = NULL;
    if (gg_sim_create(c, &sim) != GG_OK) return 1;
    if (t_save > 0.0 && gg_sim_advance_until(sim, t_save) != GG_OK) return 1;
    if (collisions_save > 0 && gg_sim_advance_collisions(sim, collisions_save) != GG_OK) return 1;
    char path[4096];
    snprintf(path, sizeof path, "%s/checkpoint_format_6_%s.ggckpt", dir, name);
    if (gg_sim_save_file(sim, path) != GG_OK) return 1;
    if (t_end > 0.0 && gg_sim_advance_until(sim, t_end) != GG_OK) return 1;
    if (collisions_more > 0 && gg_sim_advance_collisions(sim, collisions_more) != GG_OK) return 1;
    return finish(name, sim);
}

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    gg_config c;
    gg_config_default(&c, sizeof c);
    c.n_particles = 256;
    c.restitution = 0.1;
    c.mass = 2.0;
    c.init_kT = 1.2e-3;
    c.seed = 11;
    if (scene(argv[1], "driven", &c, 2.0011, 0, 4.0, 0)) return 1;

    gg_config_default(&c, sizeof c);
    c.n_particles = 128;
    c.area_fraction = 0.3;
    c.restitution = 0.9;
    c.tangential_restitution = 0.4;
    c.seed = 5;
    if (scene(argv[1], "rough", &c, 1.0003, 0, 3.0, 0)) return 1;
    return 0;
}
