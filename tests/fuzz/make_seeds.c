/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writes the initial fuzzing corpora: valid configurations, states and
   checkpoints of small scenes (free and driven, each engine feature on in
   some: rotation policies, R < 1, the TC model, Poisson and Gaussian kicks,
   a free centre of mass), saved mid-run so that the calendar, the cell lists
   and the pending events are non-trivial; and each driven checkpoint again
   with its times forged (the checksum recomputed): the next kick at 1e10 and
   at DBL_MAX, the clock past the next kick, the epoch before the last kick.
   Usage: make_seeds CORPUS_DIR (writes CORPUS_DIR/{config,checkpoint,state}/
   seed_NN and CORPUS_DIR/checkpoint/time_NN_F). */
#include <float.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "granulargas/granulargas.h"

static void write_named(const char* path, const void* p, size_t n) {
    FILE* f = fopen(path, "wb");
    if (!f || fwrite(p, 1, n, f) != n) perror(path);
    if (f) fclose(f);
}

static void write_file(const char* dir, const char* sub, int k, const void* p, size_t n) {
    char path[512];
    snprintf(path, sizeof path, "%s/%s/seed_%02d", dir, sub, k);
    write_named(path, p, n);
}

/* The format's checksum: FNV-1a 64 over bytes 0..31, then the payload from 40. */
static void reseal(unsigned char* p, size_t size) {
    uint64_t h = 0xcbf29ce484222325ULL;
    for (size_t k = 0; k < size; ++k)
        if (k < 32 || k >= 40) h = (h ^ p[k]) * 0x100000001b3ULL;
    memcpy(p + 32, &h, sizeof h);
}

/* Checkpoint k with one of its times (the clock, the next kick, the epoch at
   byte 168, 176, 184) forged. */
static void write_forged_times(const char* dir, int k, const unsigned char* buf, size_t n, double period) {
    double now, next;
    memcpy(&now, buf + 168, sizeof now);
    memcpy(&next, buf + 176, sizeof next);
    const struct {
        int at;
        double t;
    } forged[] = {{176, 1e10}, {176, DBL_MAX}, {168, next + period}, {184, now - 10.0 * period}};
    static unsigned char copy[1 << 20];
    for (size_t f = 0; f < sizeof forged / sizeof forged[0]; ++f) {
        memcpy(copy, buf, n);
        memcpy(copy + forged[f].at, &forged[f].t, sizeof forged[f].t);
        reseal(copy, n);
        char path[512];
        snprintf(path, sizeof path, "%s/checkpoint/time_%02d_%zu", dir, k, f);
        write_named(path, copy, n);
    }
}

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    for (int k = 0; k < 9; ++k) {
        gg_config c;
        gg_config_default(&c, sizeof c);
        c.n_particles = 8 << (k % 4); /* up to 64 disks: small corpus entries */
        c.restitution = 0.2 * (k % 6);
        c.drive = k % 3;
        c.init_positions = k % 3;
        c.rotation_policy = k % 3;
        c.seed = (uint64_t)k;
        if (k == 6) c.tc_time = 1e-4;                /* the TC model */
        if (k == 7) c.kick_distribution = GG_KICK_GAUSSIAN;
        if (k == 8) c.com_policy = GG_COM_FREE;
        if (c.drive == GG_DRIVE_NONE) c.init_kT = 0.1;
        write_file(argv[1], "config", k, &c, sizeof c);
        gg_sim* sim = NULL;
        if (gg_sim_create(&c, &sim) != GG_OK) continue;
        gg_sim_advance_events(sim, 50 + 20 * k);
        static unsigned char buf[1 << 20];
        int64_t n = 0;
        if (gg_sim_save_buffer(sim, buf, sizeof buf, &n) == GG_OK) {
            write_file(argv[1], "checkpoint", k, buf, (size_t)n);
            if (c.drive != GG_DRIVE_NONE) write_forged_times(argv[1], k, buf, (size_t)n, c.kick_period);
        }
        gg_sim_destroy(sim);
    }
    for (int k = 0; k < 3; ++k) { /* 16 disks on a lattice, random-ish velocities */
        double state[64];
        for (int i = 0; i < 16; ++i) {
            state[2 * i] = 0.125 + 0.25 * (i % 4);
            state[2 * i + 1] = 0.125 + 0.25 * (i / 4);
            state[32 + 2 * i] = 0.01 * ((i * 7 + k) % 5 - 2);
            state[32 + 2 * i + 1] = 0.01 * ((i * 3 + k) % 5 - 2);
        }
        write_file(argv[1], "state", k, state, sizeof state);
    }
    return 0;
}
